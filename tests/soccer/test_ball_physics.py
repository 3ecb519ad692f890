"""GolfBallSim facts (spec §5.8–5.9, fidelity checklist 6, 8, 9)."""

from __future__ import annotations

import math

from tbsim.soccer.ball import PLAY
from worldkit import make_world, physics_step, set_ball


def test_ball_is_put_at_centre_by_the_load_step_and_play_starts():
    from tbsim.kernel.world import World
    from tbsim.soccer.ball import GolfBallSim

    ball = GolfBallSim()
    ball.init(0.4, -0.2, 0, 0.02, 0, 0, 3, 0, 8)
    assert ball.west_kick_off() and not ball.play_ball()
    w = World(objects=[ball])
    ball.bind(w)
    ball.step(0, w)
    assert (ball.x, ball.y) == (0.0, 0.0) and ball.state == PLAY


def test_linear_deceleration_after_the_move():
    world, ball, _ = make_world()
    set_ball(ball, -1.0, 0.5, 0.5, 0.0)
    xs = []
    for _ in range(3):
        physics_step(world)
        xs.append(ball.x)
    assert xs[0] == -1.0 + 0.5 * 0.05
    assert ball.vr == ((0.5 - 0.005) - 0.005) - 0.005


def test_east_wall_bounces_at_centre_1_37_minus_r():
    world, ball, _ = make_world()
    set_ball(ball, 1.25, 0.5, 0.5, 0.0)
    xs = []
    for _ in range(12):
        physics_step(world)
        xs.append(ball.x)
    assert max(xs) < 1.37 - 0.02 and ball.vx < 0


def test_west_wall_quirk_lets_the_ball_travel_2r_further():
    world, ball, _ = make_world()
    set_ball(ball, -1.25, 0.5, -0.5, 0.0)
    xs = []
    for _ in range(12):
        physics_step(world)
        xs.append(ball.x)
    assert min(xs) < -1.37  # the centre passes the wall line...
    assert min(xs) > -1.37 - 0.02 - 0.025  # ...and bounces once pp.x + R <= -1.37
    assert ball.vx > 0


def test_y_walls_reflect_everywhere():
    world, ball, _ = make_world()
    set_ball(ball, 0.0, 0.70, 0.0, 0.5)
    physics_step(world)
    physics_step(world)
    assert ball.vy < 0 and ball.y < 0.7625 - 0.02


def test_no_x_wall_in_the_goal_mouth_and_goal_on_centre():
    world, ball, _ = make_world()
    set_ball(ball, -1.35, 0.1, -0.5, 0.0)
    physics_step(world)
    assert (ball.west_score, ball.east_score) == (0, 1)
    assert ball.east_just_scored() and ball.west_kick_off()
    assert ball.goals == [(0, 0, 1)]


def test_obstacle_bounce_reflects_without_moving():
    from tbsim.objects.obstacle import ObstacleSim

    world, ball, _ = make_world()
    disc = ObstacleSim()
    disc.init(0.5, 0.3, 0, 0.1, 0, 0, 0, len(world.objects), 0)
    world.objects.append(disc)
    ball.bind(world)
    d = math.atan2(0.3 - 0.0, 0.5 - 0.0)  # straight at the disc's centre
    set_ball(ball, 0.0, 0.0, 0.5 * math.cos(d), 0.5 * math.sin(d))
    bounced = False
    for _ in range(40):
        x0, y0 = ball.x, ball.y
        physics_step(world)
        assert math.hypot(ball.x - 0.5, ball.y - 0.3) > 0.1  # the centre never enters
        if ball.vx < 0:
            bounced = True
            assert (ball.x, ball.y) == (x0, y0)  # the bounce step does not move
            break
    assert bounced
    assert abs(math.atan2(ball.vy, ball.vx) - (d - math.pi)) < 1e-9  # head-on: straight back


def test_stuck_rule_recentres_a_slow_ball():
    world, ball, _ = make_world()
    set_ball(ball, 0.5, 0.3, 0.01, 0.0)
    for _ in range(60):
        physics_step(world)
    assert (ball.x, ball.y) == (0.0, 0.0) and ball.shotclock == 60.0


def test_rolling_ball_keeps_playing_until_slow():
    world, ball, _ = make_world()
    set_ball(ball, -1.0, 0.0, 0.5, 0.0)
    ball.avg = 0.0
    physics_step(world)
    assert ball.x == -1.0 + 0.025  # 0.025 m in one step: above the 0.01 threshold


def test_shot_clock_recentres_after_sixty_seconds_of_motion():
    world, ball, _ = make_world()
    set_ball(ball, 0.0, 0.0, 0.0, 0.3)
    ball.shotclock = 0.04
    physics_step(world)
    assert (ball.x, ball.y) == (0.0, 0.0) and ball.vr == 0.0 and ball.shotclock == 60.0
