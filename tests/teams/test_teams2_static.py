"""DTeam's Java ``static int SIDE`` lives in the run's context: shared by every DTeam robot of a
run (both sides when both play DTeam), never by two runs in one process.

In Java every DTeam robot's configure() writes the one static field, so the last robot configured
wins: in DTeam vs DTeam both teams play with East's side (+1), and Java's games of that pairing
(test_teams2_games) only come out that way. Two games interleaved in one process must each still
replay Java's game, which a process-wide static would break (the second game's configure would
flip the first game's side).
"""

from __future__ import annotations

from gamekit import new_game
from teams2kit import JAVA_GAMES, goal_timeline


def test_side_is_shared_by_the_run_and_set_by_the_last_robot_configured() -> None:
    both = new_game("DTeam", "DTeam", seed=1)
    assert both.kernel.context.shared_state("DTeam") == {"SIDE": 1}
    west = new_game("DTeam", "SchemaDemo", seed=1)
    assert west.kernel.context.shared_state("DTeam") == {"SIDE": -1}
    assert both.kernel.context.shared_state("DTeam") == {"SIDE": 1}  # untouched by the other run


def test_two_interleaved_games_each_replay_java() -> None:
    """The first 4,000 steps (200 s, five goals between them) of two games stepped in turn."""
    keys = ["DTeam-SchemaDemo-2", "BasicTeam-DTeam-2"]
    games = [new_game(JAVA_GAMES[k]["west_team"], JAVA_GAMES[k]["east_team"], seed=JAVA_GAMES[k]["seed"])
             for k in keys]
    for _ in range(8):
        for g in games:
            g.kernel.run_trial(max_steps=500)
    for key, g in zip(keys, games):
        java = JAVA_GAMES[key]
        assert g.kernel.steps == 4000
        end = g.kernel.sim_time
        west, east = goal_timeline(g.ball.report())
        assert (west, east) == ([t for t in java["west_goals_ms"] if t <= end],
                                [t for t in java["east_goals_ms"] if t <= end])
    assert sum(len(goal_timeline(g.ball.report())[i]) for g in games for i in (0, 1)) == 5
