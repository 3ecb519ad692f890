"""The learning interceptor: chooses a steering heading relative to the ball each step and drives
at full speed (spec ``learning.md`` §1.4; the action set is a DEFAULT, the paper gives none).

Action k steers to bearing(player → ball) + (−75 + 15k)°; 0° is "chase the ball", the others lead
a crossing ball. The turn rate is the simulator's (at most 18° per 50 ms step).
"""

from __future__ import annotations

from tbsim.controllers.learning.adapters import InterceptionAdapter
from tbsim.controllers.learning.base import LearningControlSystem
from tbsim.controllers.learning.settings import learner_options

__all__ = ["LearningInterceptor"]


class LearningInterceptor(LearningControlSystem):
    """Ball interception with Sarsa(λ)/Q(λ) over the paper's 4 variables, 11 headings."""

    DEFAULT_ALPHA = 0.007
    declared_options = learner_options(DEFAULT_ALPHA)
    scenario = "interception"
    referee_hint = "a tbsim.scenarios.InterceptionReferee"

    def make_adapter(self) -> InterceptionAdapter:
        return InterceptionAdapter(self.robot)

    def warmup(self) -> None:
        """The launch step: remember where the ball is, stand still."""
        if self._episode != self.referee.episode:  # a new episode, also after a skipped one
            self.adapter.reset()
        self.adapter.remember()
        self.hold()

    def observe(self, advance: bool = True) -> list[float]:
        obs, bearing = self.adapter.observe(self.referee.dt, advance)
        if advance:  # what act() needs this step; advance=False stays pure
            self._bearing = bearing
        return obs

    def raw_observation(self) -> list[float]:
        return self.adapter.raw_state(self.referee.dt)

    def act(self) -> None:
        r = self.robot
        r.set_steer_heading(-1, self._bearing + self.adapter.offsets_rad[self.action])
        r.set_speed(-1, 1.0)
