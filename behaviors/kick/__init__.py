"""The omnidirectional kick (Ferreira et al.): a computational part (`planner`) and an
execution part of five phases (`phases`, `omni_kick`), on the whole-body kinematics of `body`."""
