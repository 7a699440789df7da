"""Shared fixtures: the shipped configs and a fresh PyBullet world per test."""
from __future__ import annotations

import numpy as np
import pytest

from agent.interface import JOINT_NAMES
from configs import CONFIG_DIR, load, preset_path
from configs.schema import AgentSpec, FieldSpec, SimSpec, StandSpec


@pytest.fixture(scope="session")
def sim_spec() -> SimSpec:
    return load(SimSpec, CONFIG_DIR / "sim.yaml")


@pytest.fixture(scope="session")
def quiet_sim_spec(sim_spec) -> SimSpec:
    """The simulation settings with every noise source off."""
    return sim_spec.model_copy(update={"sensors": sim_spec.sensors.model_copy(update={"enabled": False})})


@pytest.fixture(scope="session")
def spl_field() -> FieldSpec:
    return load(FieldSpec, preset_path("field", "spl"))


@pytest.fixture(scope="session")
def stand_spec() -> StandSpec:
    return load(StandSpec, CONFIG_DIR / "stand.yaml")


@pytest.fixture(scope="session")
def agent_spec() -> AgentSpec:
    return load(AgentSpec, CONFIG_DIR / "agent.yaml")


@pytest.fixture(scope="session")
def stand_angles(stand_spec) -> np.ndarray:
    return np.radians([stand_spec.posture_deg[n] for n in JOINT_NAMES])


@pytest.fixture
def world(spl_field, sim_spec):
    from sim.nao_urdf import load_body
    from sim.world import SimWorld

    w = SimWorld(spl_field, sim_spec, load_body(), seed=0)
    yield w
    w.close()


@pytest.fixture(scope="session")
def ray_local():
    """A real local Ray runtime on loopback with 2 CPUs, started here and stopped after; the
    tests' own modules are pickled by value, so its workers need not import them."""
    ray = pytest.importorskip("ray")
    import logging
    import sys

    for name in ("test_parallel", "test_optimize"):
        if name in sys.modules:
            ray.cloudpickle.register_pickle_by_value(sys.modules[name])
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False,
             logging_level=logging.WARNING, _node_ip_address="127.0.0.1",
             _system_config={"worker_niceness": 0})  # as sim.parallel's own local runtime
    yield ray
    ray.shutdown()
