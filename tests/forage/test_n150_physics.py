"""The N150 robot's step (forage spec §1.4): turn rates, reverse, blocking, pushing, terrain."""

from __future__ import annotations

import math

import pytest

from tbsim.forage.robot import MultiForageN150Sim, SimpleN150Sim
from tbsim.objects.attractor import AttractorSim
from tbsim.objects.obstacle import ObstacleSim
from tbsim.objects.terrain import ImpassableTerrainSim, RoadSim, SlowTerrainSim

from forage_kit import make_world, physics_step, robot_at


def test_constants_and_initial_state():
    w = make_world([robot_at(1.0, 2.0, 0.5)])
    r = w.objects[0]
    assert r.RADIUS == 0.247 and r.MAX_TRANSLATION == 0.508
    assert r.MAX_STEER == 0.7854 and r.MAX_TURRET == 0.7854
    assert (r.x, r.y) == (1.0, 2.0)
    assert r.get_steer_heading(0) == 0.5
    assert r.get_turret_heading(0) == 0.5
    assert r.base_speed == 0.508
    assert r.display_string == "blank"
    assert r.is_obstacle and not r.is_pushable and not r.is_pickupable


def test_turret_is_not_clipped_at_init():
    r = MultiForageN150Sim()
    r.init(0, 0, -1.0, 0, 0, 0, 2, 0, 0)
    assert r.get_turret_heading(0) == -1.0
    assert r.get_steer_heading(0) == -1.0 + 2 * math.pi


def test_full_speed_moves_0_0508_per_100ms():
    w = make_world([robot_at()])
    r = w.objects[0]
    r.set_speed(0, 1.0)
    physics_step(w)
    assert r.x == pytest.approx(0.0508, abs=1e-15)
    assert r.y == 0.0
    assert r.get_time() == 100


def test_reverse_drives_backwards_and_keeps_heading():
    w = make_world([robot_at()])
    r = w.objects[0]
    r.set_steer_heading(0, math.pi)
    assert r.in_reverse
    assert r.desired_heading == 0.0
    r.set_speed(0, 1.0)
    physics_step(w)
    assert r.get_steer_heading(0) == 0.0
    assert r.x == pytest.approx(-0.0508, abs=1e-15)


def test_turn_and_turret_rates():
    w = make_world([robot_at()])
    r = w.objects[0]
    r.set_steer_heading(0, 1.0)
    r.set_turret_heading(0, 1.0)
    physics_step(w)
    assert r.get_steer_heading(0) == pytest.approx(0.07854, abs=1e-15)
    assert r.get_turret_heading(0) == pytest.approx(0.07854, abs=1e-15)
    r.set_turret_heading(0, -1.0)  # clipped to 2π − 1; the turret turns the short way
    physics_step(w)
    assert r.get_turret_heading(0) == pytest.approx(0.0, abs=1e-15)


def test_speed_and_base_speed_are_clamped():
    r = MultiForageN150Sim()
    r.set_speed(0, 3.0)
    assert r.desired_speed == 1.0
    r.set_speed(0, -1.0)
    assert r.desired_speed == 0.0
    r.set_base_speed(9.0)
    assert r.base_speed == 0.508
    r.set_base_speed(0.4 * 0.508)
    assert r.base_speed == 0.20320000000000002


def test_moves_are_all_or_nothing():
    w = make_world([robot_at(), (ObstacleSim, (0.6, 0.0, 0.0, 0.3, 2))])
    r = w.objects[0]
    r.set_speed(0, 1.0)
    physics_step(w)  # surface 0.2492 from the tentative centre: allowed
    assert r.x == pytest.approx(0.0508)
    physics_step(w)  # 0.1984 < 0.247: refused, no sliding
    physics_step(w)
    assert r.x == pytest.approx(0.0508)


def test_two_n150s_block_each_other_below_0_494():
    w = make_world([robot_at(), robot_at(0.54, 0.0)])
    a, b = w.objects
    a.set_speed(0, 1.0)
    physics_step(w)  # 0.54 − 0.0508 = 0.4892 < 0.494
    assert a.x == 0.0


def test_push_to_exactly_the_radius():
    """Verified in TeamBots: robot at 0.0508 after its step, attractor from 0.28 to 0.2978."""
    w = make_world([robot_at(), (AttractorSim, (0.28, 0.0, 0.0, 0.0762, 0))])
    r, a = w.objects
    r.set_speed(0, 1.0)
    physics_step(w)
    assert r.x == pytest.approx(0.0508)
    assert a.x == pytest.approx(0.2978, abs=1e-12)
    assert a.x - r.x == pytest.approx(0.247, abs=1e-15)


def test_push_happens_even_when_the_move_is_refused():
    w = make_world([
        robot_at(),
        (ObstacleSim, (0.0, 0.3, 0.0, 0.1, 2)),  # blocks any move (0.2 from the centre)
        (AttractorSim, (0.2, 0.0, 0.0, 0.05, 0)),
    ])
    r, _, a = w.objects
    r.set_speed(0, 1.0)
    physics_step(w)
    assert r.x == 0.0
    assert a.x == pytest.approx(0.0508 + 0.247)


def test_road_speed_applies_from_the_load_time_step():
    """Verified: on a RoadSim the first step moves 0.0762 instead of 0.0508."""
    w = make_world([robot_at(), (RoadSim, ("line", -10, 0, 10, 0, 1.0, 2))])
    r = w.objects[0]
    assert r.last_traversability == 1.5
    r.set_speed(0, 1.0)
    physics_step(w)
    assert r.x == pytest.approx(0.0762, abs=1e-15)


def test_last_terrain_in_file_order_wins_and_impassable_traps():
    w = make_world([
        robot_at(),
        (RoadSim, ("line", -10, 0, 10, 0, 1.0, 2)),
        (SlowTerrainSim, ("line", -10, 0, 10, 0, 1.0, 2)),
    ])
    assert w.objects[0].last_traversability == 0.5
    w = make_world([robot_at(), (ImpassableTerrainSim, ("line", -10, 0, 10, 0, 1.0, 2))])
    r = w.objects[0]
    r.set_speed(0, 1.0)
    for _ in range(5):
        physics_step(w)
    assert r.x == 0.0


def test_a_blocking_obstacle_hides_terrain_after_it():
    w = make_world([
        robot_at(),
        (ObstacleSim, (0.0, 0.3, 0.0, 0.1, 2)),
        (RoadSim, ("line", -10, 0, 10, 0, 1.0, 2)),
    ])
    assert w.objects[0].last_traversability == 1.0
    w = make_world([
        robot_at(),
        (RoadSim, ("line", -10, 0, 10, 0, 1.0, 2)),
        (ObstacleSim, (0.0, 0.3, 0.0, 0.1, 2)),
    ])
    assert w.objects[0].last_traversability == 1.5


def test_closest_point_and_center_of_the_robot():
    r = SimpleN150Sim()
    r.init(1.0, 0.0, 0.0, 0.0, 0, 0, 2, 0, 0)
    c = r.closest_point(0.0, 0.0)
    assert c.r == pytest.approx(1.0 - 0.247)
    assert r.closest_dist(0.0, 0.0) == c.r
    inside = r.closest_point(0.9, 0.0)
    assert inside.r == 0.0 and inside.t == 0.0  # length 0, direction kept
    assert r.get_center(0.0, 0.0).r == 1.0
