"""The score of a capture-the-flag trial (tbsim addition: TeamBots only printed it).

A team is the robots sharing a vision class (red 2, blue 5 in ``basic.dsc``). Per team the score
counts

* ``rewards``: deliveries the team's own control systems reward (the stock teams' reward node
  fires when a held flag is let go near the team's bin; TeamBots printed ``Reward for robot N``);
* ``picked_up`` / ``put_down``: the team's gripper events on flags, taken from the world's forage
  ledger (every put-down flag leaves play, wherever it lands);

and ``flags_in_play`` counts the flags still visible and not held, by the flags' vision class.
Events (``rewards``) carry the kernel time, robot id and player number.
"""

from __future__ import annotations

from typing import Any

_ATTR = "capture_score"


class CaptureScore:
    """One world's capture-the-flag tally, shared by its CaptureSim robots."""

    def __init__(self, world: Any) -> None:
        self.world = world
        self.members: list[Any] = []
        self.rewards: list[dict[str, Any]] = []

    @classmethod
    def of(cls, world: Any, robot: Any) -> "CaptureScore":
        """The world's score (created on first use), with ``robot`` added to its members."""
        score = getattr(world, _ATTR, None)
        if score is None:
            score = cls(world)
            setattr(world, _ATTR, score)
        score.members.append(robot)
        return score

    def reward(self, robot: Any) -> None:
        self.rewards.append({
            "t_ms": int(getattr(self.world, "sim_time", 0)),
            "robot": robot.id,
            "player": robot.get_player_number(-1),
        })

    def _controls(self) -> dict[int, str]:
        names = {}
        for c in getattr(self.world, "controllers", ()):
            robot = getattr(c, "robot", None)
            if robot is not None:
                names[robot.id] = getattr(c, "java_name", type(c).__name__)
        return names

    def report(self) -> dict[str, Any]:
        controls = self._controls()
        ledger = getattr(self.world, "forage_ledger", None)
        events = ledger.events if ledger is not None else []
        teams: dict[int, dict[str, Any]] = {}
        team_of: dict[int, int] = {}
        for r in self.members:
            team = teams.setdefault(r.vision_class, {
                "vision_class": r.vision_class, "robots": [], "controls": [],
                "rewards": 0, "picked_up": 0, "put_down": 0,
            })
            team["robots"].append(r.id)
            team["controls"].append(controls.get(r.id, "?"))
            team_of[r.id] = r.vision_class
        for e in self.rewards:
            teams[team_of[e["robot"]]]["rewards"] += 1
        for e in events:
            team = team_of.get(e.get("robot"))  # type: ignore[arg-type]
            if team is not None and e["class"] == "AttractorFlagSim":
                teams[team]["picked_up" if e["event"] == "pick_up" else "put_down"] += 1
        in_play: dict[int, int] = {}
        for o in getattr(self.world, "objects", ()):
            if getattr(o, "java_name", "").endswith(".AttractorFlagSim") and o.vision_class >= 0 \
                    and not o.picked_up:
                in_play[o.vision_class] = in_play.get(o.vision_class, 0) + 1
        return {
            "teams": [teams[k] for k in sorted(teams)],
            "flags_in_play": {str(k): in_play[k] for k in sorted(in_play)},
            "rewards": list(self.rewards),
        }


def report_lines(report: dict[str, Any]) -> list[str] | None:
    """``tbsim run``'s summary of a trial's ``ctf`` report, one line per team, or None."""
    ctf = report.get("ctf")
    if not ctf:
        return None
    lines = []
    for team in ctf["teams"]:
        names = sorted(set(team["controls"]))
        lines.append(
            f"capture the flag: team {team['vision_class']} ({', '.join(names)}): "
            f"{team['rewards']} rewarded deliveries, {team['picked_up']} flags picked up, "
            f"{team['put_down']} put down"
        )
    left = ", ".join(f"class {k}: {n}" for k, n in ctf["flags_in_play"].items()) or "none"
    lines.append(f"capture the flag: flags still in play: {left}")
    return lines
