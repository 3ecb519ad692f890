"""Behaviours of the part-4 teams on hand-made world states (a fake robot; no physics).

Each case is a rule read from the TeamBots source of the team, checked on a state that isolates it.
"""

from __future__ import annotations

import math

import pytest

from fakerobot import FakeWorld
from gamekit import ROBOCUP_DSC
from tbsim import dsc
from tbsim.controllers.soccer.cdteamhetero import CDTeamHetero
from tbsim.controllers.soccer.femmebotsheterog import FemmeBotsHeteroG, closest_to
from tbsim.controllers.soccer.permhomog import PERMUTATIONS, PermHomoG, best_assignment
from tbsim.controllers.soccer.schemanewhetero import display_text
from tbsim.controllers.soccer.sibheterog import SibHeteroG
from tbsim.geometry.units import clip_rad
from tbsim.geometry.vec2 import Vec2
from tbsim.kernel import Kernel
from tbsim.kernel.control import OK
from tbsim.kernel.loader import ControllerError

#: Rows of PermHomoG.java's ``permutation`` table, by index.
JAVA_TABLE_ROWS = {
    0: (0, 1, 2, 3, 4),
    1: (0, 1, 2, 4, 3),
    5: (0, 1, 4, 3, 2),
    9: (0, 4, 1, 2, 3),
    23: (0, 4, 3, 2, 1),
    24: (1, 0, 2, 3, 4),
    33: (4, 0, 1, 2, 3),
    60: (2, 3, 0, 1, 4),
    96: (1, 2, 3, 4, 0),
    97: (1, 2, 4, 3, 0),
    119: (4, 3, 2, 1, 0),
}


def attach(cls, robot):
    cs = cls()
    cs.robot = robot
    cs.seed = 0
    cs.configure()
    return cs


def test_permhomog_table_is_teambots_table():
    assert len(PERMUTATIONS) == 120 and len(set(PERMUTATIONS)) == 120
    for index, row in JAVA_TABLE_ROWS.items():
        assert PERMUTATIONS[index] == row


def test_permhomog_first_least_total_wins_and_nan_never_does():
    # robots on the posts in table order 0: row 0 has total 0
    posts = [Vec2(0.1 * i, 0.2) for i in range(5)]
    assert best_assignment([Vec2(p.x, p.y) for p in posts], posts) == 0
    # all robots at one point, posts equidistant from it: every row ties; the first wins
    ring = [Vec2(math.cos(a), math.sin(a)) for a in (0.0, 1.0, 2.0, 3.0, 4.0)]
    assert best_assignment([Vec2(0, 0)] * 5, ring) == 0
    assert best_assignment([Vec2(math.nan, 0.0)] * 5, posts) == 0
    # robot 0 on post 4 and robot 4 on post 0, the others on their own posts
    team = [Vec2(posts[4].x, posts[4].y)] + [Vec2(p.x, p.y) for p in posts[1:4]] + [Vec2(0.0, 0.2)]
    assert PERMUTATIONS[best_assignment(team, posts)] == (4, 1, 2, 3, 0)


def test_permhomog_does_nothing_while_it_sees_no_teammate():
    world = FakeWorld(ball=(0.0, 0.0))
    robot = world.add(6, -0.5, 0.0, east=False)
    world.add(11, 0.5, 0.0, east=True)
    assert attach(PermHomoG, robot).step() == OK
    assert not {"STEER", "SPEED", "KICK"} & set(robot.calls)


def _sib_world(me, ball, player):
    world = FakeWorld(ball)
    robot = world.add(6, *me, east=False, heading=0.0)
    world.add(7, me[0], me[1] + 0.8, east=False)
    world.add(11, 1.0, 0.0, east=True)
    robot.player_number = player
    robot.time = 50
    return robot


def test_sibheterog_only_the_goalie_kicks_in_its_own_quarter():
    for player, kicks in ((2, 0), (3, 0), (0, 1)):
        robot = _sib_world(me=(-1.0, 0.3), ball=(-0.94, 0.3), player=player)
        attach(SibHeteroG, robot).step()
        assert robot.kicks == kicks, player
    robot = _sib_world(me=(-0.5, 0.3), ball=(-0.44, 0.3), player=3)  # past the quarter line
    attach(SibHeteroG, robot).step()
    assert robot.kicks == 1


def test_sibheterog_cherry_picker_waits_on_our_side_of_the_centre():
    robot = _sib_world(me=(-0.9, 0.3), ball=(0.8, -0.4), player=1)
    attach(SibHeteroG, robot).step()
    assert robot.heading == clip_rad(math.atan2(0.0 - 0.3, -0.2 - -0.9))
    assert robot.speed == 1.0


def test_cdteamhetero_turns_from_the_last_opponent_nearer_than_its_closest_teammate():
    # opponents at surface distances 0.07 (listed first) and 0.09 (listed last), teammate 0.44:
    # the original keeps the *last* opponent under the teammate's distance, and turns from it
    world = FakeWorld(ball=(0.8, 0.6))
    robot = world.add(7, 0.0, 0.0, east=False)
    world.add(8, 0.0, 0.5, east=False)
    world.add(12, 0.13, 0.0, east=True)
    world.add(13, 0.0, -0.15, east=True)
    robot.player_number = 1
    robot.time = 50
    attach(CDTeamHetero, robot).step()
    assert robot.heading == pytest.approx(math.pi / 2, abs=1e-12)


def test_femmebots_turns_round_instead_of_kicking_toward_its_own_goal():
    # East robot facing East (its own goal) with the ball in the kicker
    world = FakeWorld(ball=(0.56, 0.0))
    robot = world.add(13, 0.5, 0.0, east=True, heading=0.0)
    world.add(14, 0.5, 0.7, east=True)
    world.add(8, -0.8, 0.0, east=False)
    robot.player_number = 3
    robot.time = 50
    attach(FemmeBotsHeteroG, robot).step()
    assert robot.kicks == 0
    assert robot.heading == pytest.approx(math.pi)


def test_femmebots_closest_to_nothing_is_the_zero_vector():
    v = closest_to(Vec2(0, 0), [])
    assert (v.x, v.y, v.r) == (0.0, 0.0, 0.0)


def test_schemanewhetero_display_text_follows_the_original_chain():
    texts = [display_text(s) for s in range(8)]
    assert texts == ["move to backfield"] * 4 + ["get behind ball"] + ["block opponent"] * 2 + [
        "move to backfield"
    ]


def test_permhomog_with_a_sixth_player_fails_clearly_where_java_crashes():
    # TeamBots' PermHomoG indexes a 5-slot array with every teammate: a sixth robot overflows it
    text = ROBOCUP_DSC.read_text(encoding="latin-1").replace("AIKHomoG", "PermHomoG")
    lines = text.splitlines()
    first = next(i for i, line in enumerate(lines) if line.startswith("robot ") and "Perm" in line)
    lines[first:first] = lines[first : first + 3]  # the goalie's entry (three lines) twice
    scene = dsc.parse_text("\n".join(lines) + "\n", str(ROBOCUP_DSC))
    kernel = Kernel(scene, math="fast", seed=1)
    kernel.start_trial()
    with pytest.raises(
        ControllerError, match="PermHomoG needs exactly 4 teammates in sight, sees 5"
    ):
        kernel.run_trial(max_steps=3)
