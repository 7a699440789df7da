"""A decision for kick experiments: stand and look at the ball, then kick once."""
from __future__ import annotations

from dataclasses import dataclass, field

from behaviors.base import BehaviorManager
from world_model.world_model import WorldModel


@dataclass
class KickOnce:
    """Stand until the ball has been tracked for `settle_s`, then kick toward `direction_deg`
    (robot frame) with `distance_m` and `foot`; stand again afterwards."""

    direction_deg: float
    distance_m: float | None
    foot: str
    settle_s: float
    max_ball_sigma_m: float  # kick once the ball estimate is this certain
    kick_time_s: float | None = None  # when the kick was requested (agent time)
    _seen_since: float | None = field(default=None, repr=False)

    @property
    def ball_seen_since(self) -> float | None:
        """Agent time (s) since which the ball has been tracked without a break, or None."""
        return self._seen_since

    def decide(self, world: WorldModel, behaviors: BehaviorManager) -> None:
        if self.kick_time_s is not None:
            if behaviors.current_name == "kick" and behaviors.current.done():
                behaviors.request("stand")
            return
        if not world.ball.known:
            self._seen_since = None
            behaviors.request("stand")
            return
        if self._seen_since is None:
            self._seen_since = world.time_s
        settling = (world.time_s - self._seen_since < self.settle_s
                    or world.ball.position_sigma_m > self.max_ball_sigma_m)
        if settling or not behaviors.current.done():
            behaviors.request("stand")
            return
        arguments = {"direction_deg": self.direction_deg, "foot": self.foot}
        if self.distance_m is not None:
            arguments["distance_m"] = self.distance_m
        behaviors.request("kick", **arguments)
        self.kick_time_s = world.time_s
