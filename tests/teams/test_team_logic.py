"""Team behaviours on hand-made world states (a fake robot; no physics): stock-teams §4–§8."""

from __future__ import annotations

import math

from fakerobot import FakeWorld
from tbsim.controllers.soccer.aikhomog import AIKHomoG
from tbsim.controllers.soccer.basicteam import BasicTeam
from tbsim.controllers.soccer.gotoball import GoToBall
from tbsim.controllers.soccer.kechze import Kechze
from tbsim.controllers.soccer.schemademo import SchemaDemo
from tbsim.geometry.units import clip_rad
from tbsim.kernel.control import OK


def attach(cls, robot):
    cs = cls()
    cs.robot = robot
    cs.seed = 0
    cs.configure()
    return cs


def test_gotoball_kicks_only_when_the_ball_is_in_the_kicker():
    # heading East, ball centre exactly on the kicker point (0.06 ahead): can kick
    world = FakeWorld(ball=(0.06, 0.0))
    robot = world.add(11, 0.0, 0.0, east=True, heading=0.0)
    assert attach(GoToBall, robot).step() == OK
    assert robot.kicks == 1
    assert robot.calls == ["BALL", "STEER", "SPEED", "CANKICK", "KICK"]
    # the same ball 2.5 cm off the kicker point: steers at it, no kick
    world = FakeWorld(ball=(0.06, 0.025))
    robot = world.add(11, 0.0, 0.0, east=True, heading=0.0)
    attach(GoToBall, robot).step()
    assert robot.kicks == 0
    assert robot.heading == math.atan2(0.025, 0.06) and robot.speed == 1.0
    # ball right behind the robot: never kicks, even though it is close
    world = FakeWorld(ball=(-0.07, 0.0))
    robot = world.add(11, 0.0, 0.0, east=True, heading=0.0)
    attach(GoToBall, robot).step()
    assert robot.kicks == 0 and robot.heading == math.pi


def _team_world(ball, me, mate, east=False, me_id=10):
    world = FakeWorld(ball)
    robot = world.add(me_id, *me, east=east)
    world.add(me_id + 1 if me_id % 5 != 4 else me_id - 1, *mate, east=east)
    for i, rid in enumerate(range(20, 25)):  # keep team size 5 for player numbers
        world.add(rid, 1.0, -0.6 + 0.3 * i, east=not east)
    return world, robot


def test_basicteam_goalie_goes_to_the_midpoint_of_ball_and_our_goal():
    world, robot = _team_world(ball=(0.5, 0.3), me=(-1.2, 0.0), mate=(0.5, 0.6))
    robot.player_number = 0
    robot.time = 50
    attach(BasicTeam, robot).step()
    # midpoint of ball (0.5, 0.3) and our goal (−1.37, 0), seen from (−1.2, 0)
    expected = math.atan2(0.0 + 0.3, (-1.37 + 1.2) + (0.5 + 1.2))
    assert math.isclose(robot.heading, clip_rad(expected), abs_tol=1e-15)


def test_basicteam_turns_away_from_a_close_teammate_except_the_forward():
    for player, avoids in ((0, True), (1, True), (2, True), (4, True), (3, False)):
        world, robot = _team_world(ball=(0.8, 0.0), me=(0.0, 0.0), mate=(0.2, 0.0))
        robot.player_number = player
        robot.time = 50
        attach(BasicTeam, robot).step()
        if avoids:
            assert robot.heading == math.pi, player  # straight away from the mate to the East
        else:
            assert robot.heading != math.pi
        assert robot.speed == 1.0


def test_basicteam_sees_no_teammates_at_step_0():
    world, robot = _team_world(ball=(0.8, 0.0), me=(0.0, 0.0), mate=(0.2, 0.0))
    robot.player_number = 1
    attach(BasicTeam, robot).step()  # time 0: teammates are empty, so no avoidance
    assert robot.heading != math.pi


def test_aikhomog_side_from_the_goal_vector():
    west = attach(AIKHomoG, FakeWorld().add(6, -0.5, 0.0, east=False))
    east = attach(AIKHomoG, FakeWorld().add(11, 0.5, 0.0, east=True))
    assert (west.side, west.forward_angle, west.goalie_x) == (-1, 0.0, -1.31)
    assert (east.side, east.forward_angle, east.goalie_x) == (1, math.pi, 1.31)
    assert (west.offpos1.x, west.offpos1.y, west.offpos2.y) == (1.096, 0.31, -0.31)
    assert (east.offpos1.x, east.offpos2.x) == (-1.096, -1.096)


def test_aikhomog_non_handler_on_its_role_spot_tracks_the_ball():
    # I stand on the West goalie spot; a teammate is much nearer the far ball: I hold still
    world = FakeWorld(ball=(0.6, 0.3))
    robot = world.add(10, -1.31, 0.0 + (math.sin(math.atan2(0.3, 0.6 + 1.31)) * 0.5) / 2,
                      east=False)
    world.add(6, 0.45, 0.3, east=False)
    robot.time = 50
    attach(AIKHomoG, robot).step()
    assert robot.speed == 0.0 and robot.display == "tracking ball"
    assert robot.heading == clip_rad(robot.get_ball(50).t)


def test_aikhomog_handler_kicks_when_aligned_with_the_free_goal_direction():
    world = FakeWorld(ball=(0.06, 0.0))
    robot = world.add(6, 0.0, 0.0, east=False, heading=0.0)
    robot.time = 50
    attach(AIKHomoG, robot).step()
    assert robot.kicks == 1 and robot.speed == 1.0


def test_kechze_side_from_our_goal_vector():
    for east in (False, True):
        world = FakeWorld(ball=(0.0, 0.0))
        robot = world.add(11 if east else 6, 0.5 if east else -0.5, 0.0, east=east)
        cs = attach(Kechze, robot)
        cs.step()
        assert cs.east is east


def test_kechze_turns_the_shared_opponent_vector_round():
    # a field player (number 2) far from the ball, an opponent 10 cm from its centre (4 cm surface)
    world = FakeWorld(ball=(0.9, 0.5))
    me = world.add(7, -0.5, -0.5, east=False)
    world.add(6, 0.85, 0.5, east=False)  # a teammate at the ball
    world.add(8, 0.0, 0.0, east=False)  # one nearer the centre
    world.add(11, -0.4, -0.5, east=True)
    me.time = 50
    opponents = me.get_opponents(50)  # the robot's cached list (refreshed for t = 50)
    before = opponents[0].t
    attach(Kechze, me).step()
    assert me.display == "Avoiding Opp."
    assert opponents[0].r == 1.0
    assert math.isclose(opponents[0].t, clip_rad(before + math.pi))
    assert me.get_opponents(50)[0] is opponents[0]
    assert me.heading == opponents[0].t and me.speed == 1.0


def test_kechze_goalie_heads_for_its_goal_centre_on_the_nan_start(exact_math):
    world = FakeWorld(ball=(0.0, 0.0))
    goalie = world.add(10, -1.2, 0.0, east=False, heading=0.0)
    attach(Kechze, goalie).step()
    assert goalie.display == "Goalie"
    assert (goalie.heading, goalie.speed) == (math.pi, 0.2)


def test_schemademo_goalie_and_field_players_choose_their_assemblage():
    # behind the ball (ball 0.3 m ahead toward their goal): state 1
    for player, text in ((0, "move to backfield"), (1, "move to ball")):
        world = FakeWorld(ball=(0.3, 0.0))
        robot = world.add(6, 0.0, 0.0, east=False)
        robot.player_number = player
        cs = attach(SchemaDemo, robot)
        cs.step()
        assert (robot.heading, robot.speed, robot.display) == (0.0, 1.0, "get behind ball")
        robot.time = 50
        cs.step()
        assert robot.display == text
        if player == 1:  # to the sweet spot, 6 cm behind the ball: straight East
            assert math.isclose(robot.heading, 0.0, abs_tol=1e-15) and robot.speed == 1.0
