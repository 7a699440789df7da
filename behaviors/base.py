"""The behavior interface and the manager that switches between behaviors at safe moments.

A behavior is started with its arguments, stepped once per 20 ms cycle with the agent's world
model, returns the 24 joint targets (rad, `agent.interface.JOINT_NAMES` order), reports when it is
done, and says whether it may be interrupted now.
"""
from __future__ import annotations

from abc import ABC, abstractmethod
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from world_model.world_model import WorldModel


class Behavior(ABC):
    """One skill. Subclasses implement `start` and `step`; `done` and `interruptible` default to
    a behavior that never ends by itself and may be left at any time."""

    name: str = "behavior"
    owns_head: bool = False  # True: the agent's head control leaves the head joints to it

    @abstractmethod
    def start(self, world: "WorldModel", **arguments) -> None:
        """Begin the behavior from the robot's current state."""

    @abstractmethod
    def step(self, world: "WorldModel") -> np.ndarray:
        """Joint targets (24,) rad for this cycle."""

    def done(self) -> bool:
        return False

    def interruptible(self) -> bool:
        return True


class BehaviorManager:
    """Runs one behavior at a time; a requested switch waits until the current behavior is
    interruptible (or done). Requesting the running behavior again with the same arguments is
    a no-op, so decision rules can request every cycle."""

    def __init__(self, behaviors: dict[str, Behavior], initial: str) -> None:
        self.behaviors = behaviors
        self.current_name = initial
        self._current_arguments: dict = {}
        self._started = False
        self._pending: tuple[str, dict] | None = None

    @property
    def current(self) -> Behavior:
        return self.behaviors[self.current_name]

    def request(self, name: str, **arguments) -> None:
        if name not in self.behaviors:
            raise KeyError(f"unknown behavior {name!r} (known: {sorted(self.behaviors)})")
        if (name, arguments) == (self.current_name, self._current_arguments) and self._started:
            self._pending = None
            return
        self._pending = (name, arguments)

    def step(self, world: "WorldModel") -> np.ndarray:
        if self._pending is not None and (not self._started or self.current.interruptible()
                                          or self.current.done()):
            self.current_name, self._current_arguments = self._pending
            self._pending = None
            self._started = False
        if not self._started:
            self.current.start(world, **self._current_arguments)
            self._started = True
        return self.current.step(world)
