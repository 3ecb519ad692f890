"""N150 sensors and gripper (forage spec §1.5–1.6), each checked against the verified facts."""

from __future__ import annotations

import math

import pytest

from tbsim.forage.robot import MultiForageN150Sim
from tbsim.objects.attractor import AttractorPermSim, AttractorSim
from tbsim.objects.bin import BinSim
from tbsim.objects.linear import LinearObstacleSim
from tbsim.objects.obstacle import ObstacleSim

from forage_kit import make_world, physics_step, robot_at


def _polar(r, deg):
    a = math.radians(deg)
    return r * math.cos(a), r * math.sin(a)


def test_vision_field_of_view_range_and_order():
    """Verified: 49.9° seen, 50.1° not; 1.39 m seen, 1.41 m not; file order."""
    objs = [robot_at()]
    for r, deg in ((1.0, 50.1), (1.0, 49.9), (1.39, 0.0), (1.41, 0.0), (1.0, -49.9), (1.0, -50.1)):
        x, y = _polar(r, deg)
        objs.append((AttractorSim, (x, y, 0.0, 0.05, 1)))
    w = make_world(objs)
    robot = w.objects[0]
    seen = robot.get_visual_objects(100, 1)
    assert [round(math.degrees(v.t), 1) for v in seen] == [49.9, 0.0, -49.9]
    assert [round(v.r, 2) for v in seen] == [1.0, 1.39, 1.0]


def test_vision_follows_the_turret_not_the_body():
    w = make_world([robot_at(), (AttractorSim, (0.0, 1.0, 0.0, 0.05, 1))])
    robot = w.objects[0]
    assert robot.get_visual_objects(100, 1) == []
    robot.reset_turret_heading(math.pi / 2)
    assert len(robot.get_visual_objects(200, 1)) == 1


def test_vision_cache_at_time_zero_and_channel_changes():
    w = make_world([robot_at(), (AttractorSim, (1.0, 0.0, 0.0, 0.05, 0)),
                    (AttractorSim, (1.0, 0.1, 0.0, 0.05, 1))])
    robot = w.objects[0]
    assert robot.get_visual_objects(0, 0) == []  # the empty initial cache
    assert len(robot.get_visual_objects(0, 1)) == 1  # another channel computes
    assert len(robot.get_visual_objects(0, 0)) == 1  # and back: channel changed again
    # fresh copies: mutating a result does not change the next one
    v = robot.get_visual_objects(0, 0)[0]
    v.setr(5.0)
    assert robot.get_visual_objects(0, 0)[0].r == pytest.approx(1.0)


def test_vision_sees_robots_and_not_itself_and_wall_points():
    w = make_world([
        robot_at(vc=2),
        robot_at(1.0, 0.0, vc=2),
        (LinearObstacleSim, ("line", 1.2, -1.0, 1.2, 1.0, 0.1, 2)),
    ])
    robot = w.objects[0]
    seen = robot.get_visual_objects(100, 2)
    assert [round(v.x, 9) for v in seen] == [1.0, 1.2]  # wall: nearest centre-line point


def test_obstacles_are_empty_at_time_zero_then_in_range():
    w = make_world([robot_at(), (ObstacleSim, (0.9, 0.0, 0.0, 0.1, 2)),
                    (ObstacleSim, (2.0, 0.0, 0.0, 0.1, 2))])
    robot = w.objects[0]
    assert robot.get_obstacles(0) == []
    obs = robot.get_obstacles(100)
    assert len(obs) == 1 and obs[0].r == pytest.approx(0.8)
    robot.set_obstacle_max_range(3.0)
    assert len(robot.get_obstacles(100)) == 1  # cached
    assert len(robot.get_obstacles(200)) == 2


def test_object_in_gripper_reports_a_bin():
    """Verified: a BinSim of class 3 centred on the gripper point is reported."""
    w = make_world([robot_at(), (BinSim, (0.247, 0.0, 0.0, 0.5, 3))])
    robot = w.objects[0]
    assert robot.get_object_in_gripper(0) == 3  # initial last_ts −1: fresh at ts 0
    robot.set_gripper_fingers(0, 0)
    assert robot.in_gripper is None  # a bin is not pickupable


def test_close_picks_up_and_open_drops_at_the_gripper_point():
    w = make_world([robot_at(), (AttractorSim, (0.25, 0.0, 0.0, 0.05, 0))])
    robot, a = w.objects
    robot.set_gripper_fingers(0, 0)
    assert robot.in_gripper is a and a.picked_up
    assert a.closest_point(0, 0).x == 99999999.0 and a.get_center(0, 0).r == 99999999.0
    assert robot.get_object_in_gripper(100) == 0
    robot.reset_turret_heading(math.pi / 2)
    robot.set_gripper_fingers(0, 1)
    assert robot.in_gripper is None
    assert (a.x, a.y) == pytest.approx((0.0, 0.247))
    assert a.vision_class == -1 and a.deposited
    assert robot.get_object_in_gripper(200) == -1


def test_closing_on_nothing_blocks_later_closes():
    w = make_world([robot_at(), (AttractorSim, (3.0, 0.0, 0.0, 0.05, 0))])
    robot, a = w.objects
    robot.set_gripper_fingers(0, 0)
    assert robot.gripper_closed
    a.x = 0.247
    robot.set_gripper_fingers(0, 0)
    assert robot.in_gripper is None
    robot.set_gripper_fingers(0, 1)
    robot.set_gripper_fingers(0, 0)
    assert robot.in_gripper is a


def test_trigger_picks_up_in_the_physics_step_and_drops_when_holding():
    w = make_world([robot_at(), (AttractorSim, (3.0, 0.0, 0.0, 0.05, 0))])
    robot, a = w.objects
    robot.set_gripper_fingers(0, -1)
    assert robot.trigger_mode and robot.in_gripper is None
    a.x = 0.25
    physics_step(w)
    assert robot.in_gripper is a and not robot.trigger_mode
    robot.set_gripper_fingers(100, -1)  # while holding: drops (the g = 1 branch) and disarms
    assert robot.in_gripper is None and not robot.trigger_mode
    assert a.vision_class == -1


def test_perm_attractor_retires_only_near_the_origin():
    """Verified: class 0 after a drop at (2, 0), −1 after a drop at (0.5, 0)."""
    a = AttractorPermSim()
    a.init(0, 0, 0, 0.05, 0, 0, 0, 0, 0)
    a.pick_up(None)
    a.put_down(2.0, 0.0)
    assert a.vision_class == 0 and (a.x, a.y) == (2.0, 0.0)
    a.pick_up(None)
    a.put_down(0.5, 0.0)
    assert a.vision_class == -1


def test_kin_sensors_and_player_number():
    w = make_world([robot_at(), robot_at(1.0, 0.0), robot_at(0.0, 2.0, vc=3), robot_at(0, 9, vc=2)])
    r0, r1, r2, r3 = w.objects
    assert r0.get_teammates(0) == []
    mates = r0.get_teammates(100)
    assert len(mates) == 1 and mates[0].r == pytest.approx(1.0 - 0.247)
    assert mates is r0.get_teammates(100)  # the cached list itself
    assert [round(v.r, 3) for v in r0.get_opponents(100)] == [round(2.0 - 0.247, 3)]
    assert [r.get_player_number(0) for r in (r0, r1, r2, r3)] == [0, 1, 0, 0]


def test_vision_noise_has_no_effect():
    r = MultiForageN150Sim()
    r.set_vision_noise(0.5, 0.5, 3)
    assert r.get_visual_sizes(0, 0) == [] and r.get_visual_axes(0, 0) == []
