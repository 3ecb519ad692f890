"""SocSmallSim physics facts (spec §5.3, §5.6, fidelity checklist 4, 5, 9, 10)."""

from __future__ import annotations

import math

from tbsim import jmath as jm
from tbsim.geometry.units import PI2
from worldkit import make_world, physics_step, place_robot, set_ball

STOCK = [(-1.2, 1), (-0.5, 1), (-0.15, 1), (-0.15, 1), (-0.15, 1),
         (1.2, 2), (0.5, 2), (0.15, 2), (0.15, 2), (0.15, 2)]


def test_spots_player_numbers_and_sides():
    world, ball, rs = make_world(STOCK)
    assert [r.id for r in rs] == list(range(6, 16))
    assert [r.get_player_number(-1) for r in rs] == [1, 2, 3, 4, 0] * 2
    # West robots at their kick-off spots, East robots at their receive spots (x negated for West).
    assert [(r.x, r.y) for r in rs[:5]] == [(-0.5, 0.0), (-0.15, 0.5), (-0.15, 0.0), (-0.15, -0.5), (-1.2, 0.0)]
    assert [(r.x, r.y) for r in rs[5:]] == [(0.5, 0.25), (0.15, 0.5), (0.5, -0.25), (0.15, -0.5), (1.2, 0.0)]
    assert all(not r.east for r in rs[:5]) and all(r.east for r in rs[5:])
    assert (ball.x, ball.y) == (0.0, 0.0)


def test_initial_heading_points_at_goal_normalised_by_load_step():
    world, ball, rs = make_world(STOCK)
    east2 = rs[6]  # id 12, num 2, at (0.15, 0.5)
    raw = math.atan2(0.0 - 0.5, -1.37 - 0.15)
    assert round(raw, 4) == -2.8238
    assert east2.get_steer_heading(-1) == raw + PI2
    assert round(east2.get_steer_heading(-1), 4) == 3.4594


def test_turn_rate_is_limited_to_max_steer_times_dt():
    world, ball, (r,) = make_world([(-0.5, 1)])
    place_robot(r, 0.0, -0.3, 0.0)
    r.set_steer_heading(0, math.pi / 2)
    lim = PI2 * 0.05
    expected = 0.0
    for _ in range(4):
        physics_step(world)
        expected = expected + lim
        assert r.get_steer_heading(-1) == expected
    physics_step(world)  # 5 × 0.1π ≥ π/2: the last step lands exactly on the target
    assert r.get_steer_heading(-1) == math.pi / 2


def test_speed_is_instant_and_robot_drives_while_turning():
    world, ball, (r,) = make_world([(-0.5, 1)])
    place_robot(r, 0.0, -0.3, 0.0)
    r.set_speed(0, 1.0)
    physics_step(world)
    assert r.x == 0.0 + 0.3 * 0.05 and r.y == -0.3
    r.set_steer_heading(0, math.pi)
    physics_step(world)
    assert r.x > 0.015  # turned 0.1π and drove at full speed along the new heading
    assert r.vr == 0.3


def test_speed_and_base_speed_are_clipped():
    world, ball, (r,) = make_world([(-0.5, 1)])
    r.set_speed(0, 7.0)
    assert r.desired_speed == 1.0
    r.set_speed(0, -1.0)
    assert r.desired_speed == 0.0
    r.set_base_speed(1.0)
    assert r.base_speed == 0.3


def test_walls_zero_one_axis_so_robots_slide():
    world, ball, (r,) = make_world([(-0.5, 1)])
    place_robot(r, 1.30, 0.0, math.pi / 4)
    r.set_speed(0, 1.0)
    physics_step(world)
    assert r.x == 1.30  # x + 0.0106 + 0.06 > 1.37: x component zeroed
    assert r.y > 0.0 and abs(r.y - 0.015 * math.sin(math.pi / 4)) < 1e-15
    assert r.vx == 0.0 and r.vy > 0


def test_robot_cannot_enter_goal_mouth():
    world, ball, (r,) = make_world([(-0.5, 1)])
    place_robot(r, 1.30, 0.0, 0.0)
    r.set_speed(0, 1.0)
    for _ in range(20):
        physics_step(world)
    assert r.x + 0.06 <= 1.37


def test_whole_move_rejected_near_an_obstacle_no_sliding():
    world, ball, (a, b) = make_world([(-0.5, 1), (0.5, 2)])
    place_robot(a, 0.0, -0.4, 0.0)
    place_robot(b, 0.13, -0.4, math.pi)  # centre distance after the move would be 0.115 < 0.12
    a.set_speed(0, 1.0)
    b.set_speed(0, 0.0)
    physics_step(world)
    assert (a.x, a.y) == (0.0, -0.4)
    place_robot(b, 0.14, -0.4, math.pi)  # 0.125 >= 0.12: free
    physics_step(world)
    assert a.x == 0.3 * 0.05


def test_ball_push_uses_tentative_position_even_when_move_is_rejected():
    world, ball, (a, b) = make_world([(-0.5, 1), (0.5, 2)])
    place_robot(a, 0.0, 0.0, 0.0)
    place_robot(b, 0.02, 0.115, 0.0)  # blocks a's move
    set_ball(ball, 0.07, 0.0)
    a.set_speed(0, 1.0)
    physics_step(world)
    assert (a.x, a.y) == (0.0, 0.0)  # rejected
    ppx = 0.0 + 0.3 * 0.05
    c = 0.07 - ppx
    assert ball.x == 0.07 + (0.06 - c) * jm.cos(0.0)  # centre put exactly 0.06 from pp
    assert abs(ball.x - ppx - 0.06) < 1e-15
    assert ball.vr == 0.3 and ball.vt == 0.0  # the robot's speed, along robot -> ball


def test_kick_needs_no_can_kick_and_sets_half_metre_per_second():
    world, ball, (r,) = make_world([(-0.5, 1)])
    place_robot(r, -1.0, 0.5, 0.0)
    assert not r.can_kick(0)
    r.kick(0)
    assert ball.vr == 0.5 and ball.vt == 0.0  # plain ball: no noise
    physics_step(world)
    assert ball.x == 0.5 * 0.05
    assert ball.vr == 0.5 - 0.1 * 0.05  # deceleration after the move


def test_can_kick_window():
    world, ball, (r,) = make_world([(-0.5, 1)])
    place_robot(r, 0.0, 0.3, 0.0)
    for bx, ok in ((0.06, True), (0.04, True), (0.0799, True), (0.0805, False), (0.0395, False)):
        set_ball(ball, bx, 0.3)
        assert r.can_kick(0) is ok, bx


def test_noisy_kick_is_one_sided_from_java_random_seeded_with_ball_seed():
    world, ball, (r,) = make_world([(-0.5, 1)], noisy=True, seed=3)
    assert ball.seed == 8
    place_robot(r, -1.0, 0.5, 0.0)
    first = [0.7302511331990172, 0.5968915822372118, 0.1997967977304621]
    for u in first:
        r.kick(0)
        assert ball.vt == 0.0 + u * 0.1  # counter-clockwise only


def test_goal_teleports_robots_in_the_same_step_and_conceding_team_kicks_off():
    world, ball, rs = make_world(STOCK)
    set_ball(ball, 1.35, 0.0, 0.5, 0.0)
    physics_step(world)
    assert (ball.west_score, ball.east_score) == (1, 0)
    assert (ball.x, ball.y) == (0.0, 0.0) and ball.vr == 0.0
    assert ball.east_kick_off() and not ball.play_ball()
    # East conceded: East to kick-off spots, West to receive spots, already in this step.
    east3 = rs[7]  # id 13, num 3
    west3 = rs[2]  # id 8, num 3
    assert (east3.x, east3.y) == (0.15, 0.0)
    assert (west3.x, west3.y) == (-0.50, -0.25)
    assert east3.get_just_scored(50) == -1 and west3.get_just_scored(50) == 1
    physics_step(world)
    assert ball.play_ball()


def test_sensor_caches_are_empty_at_t0_and_minus_one_refreshes():
    world, ball, rs = make_world(STOCK)
    r = rs[0]
    assert r.get_teammates(0) == [] and r.get_opponents(0) == [] and r.get_obstacles(0) == []
    assert r.get_just_scored(0) == 0
    assert len(r.get_opponents(-1)) == 5
    assert len(r.get_teammates(50)) == 4
    assert len(r.get_obstacles(50)) == 9 + 4  # nine robots, four corner discs; not the ball
    assert r.get_opponents(50) is r.get_opponents(50)  # the cached list itself
    assert r.get_teammates(50) is not r.get_teammates(50)


def test_surface_vectors_and_centre_vectors():
    world, ball, rs = make_world(STOCK)
    r = rs[1]  # (-0.15, 0.5)
    mate = rs[0]  # (-0.5, 0.0)
    d = math.sqrt((mate.x - r.x) ** 2 + (mate.y - r.y) ** 2)
    v = [m for m in r.get_teammates(50)][0]
    assert abs(v.r - (d - 0.06)) < 1e-15
    b = r.get_ball(0)
    assert (b.x, b.y) == (0.0 - r.x, 0.0 - r.y)
    g = r.get_our_goal(0)
    assert (g.x, g.y) == (-1.37 - r.x, 0.0 - r.y)
