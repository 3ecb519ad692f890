"""``EDU.gatech.cc.is.abstractrobot.CaptureSim``: the capture-the-flag robot.

TeamBots' CaptureSim is a copy of SimpleN150Sim (a Nomad 150 with turret, gripper, kin sensor and
radio) with four differences, which are all this class adds:

* long-range vision: objects are seen out to 30 m (``Capture.VISION_RANGE``) instead of 1.4 m,
  still strictly within ±50° of the turret;
* terrain has no effect: the speed is always base_speed × desired_speed;
* ``draw`` shows no vision arc (it is commented out in the original);
* ``reset_position`` sets x twice, to p.x then p.y, and never y [quirk].

The flags are ordinary ``AttractorFlagSim`` objects: whatever a robot puts down leaves play. What
the Java teams print as ``Reward for robot N`` is recorded on the robot through
:meth:`CaptureSim.note_reward` for the trial's score (:mod:`tbsim.ctf.score`).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from tbsim.ctf.score import CaptureScore
from tbsim.forage.robot import SimpleN150Sim
from tbsim.geometry.vec2 import Vec2

if TYPE_CHECKING:
    from tbsim.kernel.world import World

VISION_RANGE = 30.0


class CaptureSim(SimpleN150Sim):
    """A capture-the-flag robot (``EDU.gatech.cc.is.abstractrobot.CaptureSim``)."""

    robot_kind = "Capture"
    #: Capture extends the SimpleN150 interface (not MultiForageN150)
    robot_kinds = ("Capture", "SimpleN150")
    java_name = "EDU.gatech.cc.is.abstractrobot.CaptureSim"

    VISION_RANGE = VISION_RANGE
    draws_vision_arc = False
    feels_terrain = False

    score: CaptureScore | None = None

    def bind(self, world: "World") -> None:
        """Learn the world (as SimpleN150Sim) and join its capture-the-flag score."""
        super().bind(world)
        self.score = CaptureScore.of(world, self)

    def reset_position(self, p: Vec2) -> None:
        """TeamBots' ``position.setx(p.x); position.setx(p.y)``: y is never set [quirk]."""
        self.x = p.x
        self.x = p.y

    def note_reward(self) -> None:
        """Record one delivery this robot's team counts as a reward (tbsim addition)."""
        if self.score is not None:
            self.score.reward(self)

    def report(self) -> dict:
        """The trial's capture-the-flag score (from the score's first member only)."""
        if self.score is not None and self.score.members[0] is self:
            return {"ctf": self.score.report()}
        return {}
