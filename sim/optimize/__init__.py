"""Kick parameter optimisation (issue 9): CMA-ES over Table 1, rollouts on a pool or Ray.

* `space`: the searched parameters, their bounds and normalised coordinates; placing a Table 1
  into a KickSpec for one direction.
* `rollout`: one rollout job (a full simulated kick) and its seed.
* `objective`: a rollout's cost and a candidate's objective.
* `runner`: the ask-evaluate-tell loop, its checkpoints and its summary.
* `report`: the convergence plot and the parameter file written.
"""
