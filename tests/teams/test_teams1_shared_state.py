"""Java ``static`` fields of BrianTeam/BriSpec and JunTeamHeteroG, owned by the run.

Facts from the TeamBots source: BriSpec extends BrianTeam, so both classes' robots share
BrianTeam's statics; JunTeamHeteroG's statics (side, strategy, role counts, ten steps of memory)
are shared by every robot of the class, both teams included, and every robot's ``configure``
re-initialises them, so the side is the last configured robot's (the East team's in a
JunTeamHeteroG-vs-itself game: the whole-game replay of that game in
``test_teams1_reference_games.py`` shows Java plays it so). tbsim keeps these in the run
context: shared within a run and across its trials, never between runs.
"""

from __future__ import annotations

from gamekit import new_game

from tbsim.controllers.soccer.junteamheterog import MEMORY, UNDEFINED, JunTeamHeteroG


def _jun_controllers(game) -> list:  # type: ignore[no-untyped-def]
    return [c for c in game.kernel.world.controllers if isinstance(c, JunTeamHeteroG)]


def test_junteam_side_is_the_last_configured_robots():
    for west, east, side in (
        ("JunTeamHeteroG", "SchemaDemo", -1),
        ("BasicTeam", "JunTeamHeteroG", 1),
        ("JunTeamHeteroG", "JunTeamHeteroG", 1),
    ):
        game = new_game(west, east, seed=1, math="fast")
        jun = _jun_controllers(game)
        shared = game.kernel.context.shared_state("JunTeamHeteroG")
        assert all(c.shared is shared for c in jun)
        assert shared["side"] == side, (west, east)


def test_junteam_memory_is_shared_by_player_number_and_counts_roles():
    game = new_game("JunTeamHeteroG", "JunTeamHeteroG", seed=2, math="fast")
    shared = game.kernel.context.shared_state("JunTeamHeteroG")
    assert shared["player_positions"] == [[UNDEFINED] * MEMORY] * 5
    game.kernel.run_trial(max_steps=MEMORY)
    assert shared["cstrategy"] == "dteam"
    roles = shared["player_positions"]
    assert all(r == 4 for r in roles[0])  # player 0 always plays stopper (role 4)
    assert all(r in (1, 3) for row in roles[1:] for r in row)  # centres and dribblers only
    # ten robots move in and out of five rows of memory: each count is of the latest changes
    names = ("goalkeeper", "center", "tackler", "dribbler", "stopper", "defender")
    counts = [shared[k] for k in names]
    assert counts[0] == counts[2] == counts[5] == 0
    assert counts[4] == 1  # both teams' player 0 enter "stopper" once, the second one sees it set
    assert len(shared["ball_locations"]) == MEMORY


def test_brianteam_and_brispec_share_brianteams_statics():
    game = new_game("BrianTeam", "BriSpec", seed=1, math="fast")
    statics = game.kernel.context.shared_state("BrianTeam")
    assert all(c.statics is statics for c in game.kernel.world.controllers)
    assert statics == {"who_closest_to_ball": 0, "who_closest_to_ourgoal": 0}


def test_statics_survive_a_new_trial_and_configure_resets_junteams():
    game = new_game("JunTeamHeteroG", "BriSpec", seed=4, math="fast")
    kernel = game.kernel
    shared = kernel.context.shared_state("JunTeamHeteroG")
    brian = kernel.context.shared_state("BrianTeam")
    kernel.run_trial(max_steps=50)
    assert shared["player_positions"][0] == [4] * MEMORY
    kernel.end_trial()
    kernel.start_trial()
    assert kernel.context.shared_state("JunTeamHeteroG") is shared
    assert kernel.context.shared_state("BrianTeam") is brian
    assert all(c.shared is shared for c in _jun_controllers(game))
    assert shared["player_positions"] == [[UNDEFINED] * MEMORY] * 5  # configure re-initialised


def test_two_runs_in_one_process_never_share_statics():
    """Interleaving two JunTeam runs step by step leaves each exactly as it plays alone."""

    def positions(game) -> list:  # type: ignore[no-untyped-def]
        return [(r.x, r.y, r.st) for r in game.robots] + [(game.ball.x, game.ball.y)]

    alone = new_game("JunTeamHeteroG", "JunTeamHeteroG", seed=3, math="fast")
    alone.kernel.run_trial(max_steps=400)
    a = new_game("JunTeamHeteroG", "JunTeamHeteroG", seed=3, math="fast")
    b = new_game("JunTeamHeteroG", "SchemaDemo", seed=5, math="fast")  # configured last, side -1
    assert a.kernel.context.shared_state("JunTeamHeteroG") is not b.kernel.context.shared_state(
        "JunTeamHeteroG"
    )
    for _ in range(400):
        a.kernel.step()
        b.kernel.step()
    assert positions(a) == positions(alone)
