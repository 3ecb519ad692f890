"""RescueVanSim's API beyond what the traces show, from TeamBots 2.0e's RescueVanSim.java:
all-round 1000 m vision, loading within 200 m (last in, first out), no reverse gear, the
reset_position bug, the report and its text lines."""

from __future__ import annotations

from tbsim.geometry.vec2 import Vec2
from tbsim.objects.attractor import AttractorSim
from tbsim.objects.terrain import ImpassableTerrainSim
from tbsim.roads.builtins import tbsim_report_lines
from tbsim.roads.van import RescueVanSim
from forage_kit import make_world

VAN = (RescueVanSim, (0.0, 0.0, 0.0, 0.0, 2))


def test_vision_sees_all_round_within_1000_m():
    world = make_world([VAN, (AttractorSim, (-900.0, 0.0, 0, 0.1, 0)),
                        (AttractorSim, (0.0, 1001.0, 0, 0.1, 0))])
    van = world.objects[0]
    seen = van.get_visual_objects(-1, 0)
    assert [(v.x, v.y) for v in seen] == [(-900.0, 0.0)]  # behind the van; the far one is not


def test_pickup_loads_within_200_m_and_drop_unloads_last_in_first_out():
    world = make_world([VAN, (AttractorSim, (150.0, 0.0, 0, 0.1, 0)),
                        (AttractorSim, (0.0, -199.0, 0, 0.1, 0)),
                        (AttractorSim, (0.0, 250.0, 0, 0.1, 0))])
    van, a, b, far = world.objects
    assert van.pickup(-1) and van.pickup(-1)
    assert not van.pickup(-1)  # the third is 250 m away
    assert van.get_num_objects_carrying(-1) == 2 and a.picked_up and b.picked_up and not far.picked_up
    van.drop(-1)
    assert not b.picked_up and a.picked_up  # b went in last


def test_a_van_turns_instead_of_reversing():
    world = make_world([VAN])
    van = world.objects[0]
    van.set_steer_heading(0, 3.0)
    van.set_speed(0, 1.0)
    van.step(100, world)
    assert van.x > 0.0  # forwards, at 44 m/s, while turning by 0.07854 rad
    assert van.get_steer_heading() == 0.07854


def test_reset_position_sets_x_to_the_new_y():
    world = make_world([VAN])
    van = world.objects[0]
    van.reset_position(Vec2(5.0, 7.0))
    assert (van.x, van.y) == (7.0, 0.0)


def test_a_van_on_impassable_terrain_stops_and_the_report_says_so():
    world = make_world([VAN, (ImpassableTerrainSim, ("line", 3.0, -10.0, 3.0, 10.0, 1.0, 0))])
    van = world.objects[0]
    van.set_speed(0, 1.0)
    van.set_base_speed(5.0)  # 0.5 m per 100 ms step: the tentative centre lands on the strip
    for _ in range(10):
        van.step(100, world)
    x = van.x
    assert 1.5 < x < 4.0
    van.step(100, world)
    assert van.x == x
    (entry,) = van.report()["rescue_vans"]
    assert entry["stuck"] and entry["id"] == 0 and entry["distance_m"] == x
    (line,) = tbsim_report_lines(van.report())
    assert "rescue van 0" in line and "stuck on impassable terrain" in line


def test_report_lines_ignore_other_domains():
    assert tbsim_report_lines({"west": 1, "east": 0}) is None


def test_the_icon_is_five_pixels_per_metre():
    from tbsim.render.canvas import RecordingCanvas

    world = make_world([VAN])
    van = world.objects[0]
    canvas = RecordingCanvas(scale=48.0)  # kuwait.dsc: 32 km on 664 pixels
    van.draw(canvas)
    van.draw_icon(canvas)
    (_, body, *_), (_, icon, *_) = canvas.calls
    assert body[1] == (2.4, 0.8) and icon[1] == (2.4 * 240.0, 0.8 * 240.0)
