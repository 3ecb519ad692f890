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
    keys = ["DTeam-SchemaDemo-2", "BasicTeam-DTeam-2"]
    games = [new_game(JAVA_GAMES[k]["west_team"], JAVA_GAMES[k]["east_team"], seed=JAVA_GAMES[k]["seed"])
             for k in keys]
    ended = [False, False]
    while not all(ended):
        for i, g in enumerate(games):
            if not ended[i]:
                ended[i] = g.kernel.run_trial(max_steps=500)
    for key, g in zip(keys, games):
        java = JAVA_GAMES[key]
        assert g.kernel.steps == java["steps"]
        assert goal_timeline(g.ball.report()) == (java["west_goals_ms"], java["east_goals_ms"])
