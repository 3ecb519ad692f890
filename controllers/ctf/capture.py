"""``capturered``, ``captureblue`` and ``harrassblue``: TeamBots' capture-the-flag teams.

All three are one Clay design (a copy of the forage team) with a few constants changed:

* perception: own position; obstacles within 3 m; fixed points home (±10, 0), red bin (−10, 0) and
  blue bin (10, 0; capturered: 0.5, 0 [sic]); the closest red (class 0) and "blue" target (class 1;
  harrassblue: class 2, the red robots) with those within 1 m of home filtered out; what is in
  the gripper;
* behaviours (weighted sums): WANDER (noise, avoiding obstacles and the 4 m home zone), ACQUIRE_RED,
  ACQUIRE_BLUE, DELIVER_RED, DELIVER_BLUE;
* a state machine: capturered goes for red flags and delivers them to the red bin; captureblue
  goes for blue flags and delivers them to the blue bin; harrassblue chases red robots while
  pulled to the red bin (its "blue target" can never be held, so it harasses until it loses
  sight);
* the turret follows the behaviour but looks home while delivering; fingers: open in WANDER,
  armed (trigger) while acquiring, closed while delivering;
* a reward node (:mod:`.reward`): a flag let go near the matching bin is logged as
  ``Reward for robot N`` and counted (the robot's :meth:`note_reward`, for the trial report).

The noise node's initial timer and heading come from the run's shared ``Math.random()`` stand-in
(:func:`tbsim.ctf.control.math_random`), later headings from ``Random(seed)`` as in the original.
TeamBots appended ``num_delivered`` to ``agentNN.log`` at each trial's end; tbsim writes no file
(the count is in the trial report). At step 0 the cached nodes are stale (heading 0, speed 1,
turret 0, fingers 0), as in the forage team.
"""

from __future__ import annotations

import logging

from tbsim.controllers.clay import (
    b_Close_vv,
    b_Equal_i,
    b_NonZero_v,
    b_Not_s,
    i_InGripper_r,
    v_Avoid_va,
    v_Closest_va,
    v_FixedPoint_,
    v_GlobalPosition_r,
    v_GlobalToEgo_rv,
    v_LinearAttraction_v,
    v_Noise_,
    v_Swirl_vav,
    va_Add_vav,
    va_FilterOutClose_vva,
    va_Obstacles_r,
    va_Subtract_vav,
    va_VisualObjects_r,
)
from tbsim.controllers.clay.ctf import v_Avoid_v
from tbsim.controllers.ctf.reward import d_ForageReward_bbbb
from tbsim.controllers.forage.common import (
    N150_MAX_SPEED,
    N150_RADIUS,
    dselect,
    select,
    state_machine,
    weighted_sum,
)
from tbsim.ctf.control import ControlSystemCapture
from tbsim.kernel.control import OK

log = logging.getLogger("tbsim.controllers.ctf")

WANDER, ACQUIRE_RED, ACQUIRE_BLUE, DELIVER_RED, DELIVER_BLUE = 0, 1, 2, 3, 4
#: the selectors' slot 5 holds "wander in the home zone"; the display names states 6 and 7 DROP
#: and AS_WANDER_IN_HOME_ZONE. The machine enters none of them.
HOME_ZONE_SLOT, DROP, WANDER_IN_HOME_ZONE = 5, 6, 7
HOME_ZONE = 2.0
OPEN, TRIGGER, CLOSED = 1.0, -1.0, 0.0


class _CaptureTeam(ControlSystemCapture):
    """The shared Clay design; subclasses set the constants that differ."""

    #: reads no dictionary / --set option (see tbsim.plugins.options)
    declared_options = ()

    java_name = "capture"
    #: what configure() prints (captureblue still says "capturered")
    banner = "capturered .Configure()"
    home_x = -10.0
    blue_bin_x = 10.0
    blue_channel = 1
    harrass = False
    #: (state, trigger name, next state) in the original's slot order
    edges: tuple[tuple[int, str, int], ...] = ()
    acquire_blue_text = "AS_ACQUIRE_BLUE"

    def configure(self) -> None:
        log.info("%s", self.banner)
        robot = self.robot
        robot.set_obstacle_max_range(3.0)
        robot.set_base_speed(0.4 * N150_MAX_SPEED)
        robot.set_gripper_height(-1, 0)
        robot.set_gripper_fingers(-1, 1)
        self.num_delivered = 0

        pos = v_GlobalPosition_r(robot)
        obstacles = va_Obstacles_r(robot)
        home_g = v_FixedPoint_(self.home_x, 0.0)
        home = v_GlobalToEgo_rv(robot, home_g)
        red_bin_g = v_FixedPoint_(-10.0, 0.0)
        red_bin = v_GlobalToEgo_rv(robot, red_bin_g)
        blue_bin_g = v_FixedPoint_(self.blue_bin_x, 0.0)
        blue_bin = v_GlobalToEgo_rv(robot, blue_bin_g)

        def closest_target(channel: int):  # type: ignore[no-untyped-def]
            seen = va_Add_vav(va_VisualObjects_r(channel, robot), pos)
            return v_Closest_va(va_Subtract_vav(va_FilterOutClose_vva(1.0, home_g, seen), pos))

        closest_red = closest_target(0)
        closest_blue = closest_target(self.blue_channel)
        in_gripper = i_InGripper_r(robot)

        red_visible = b_NonZero_v(closest_red)
        blue_visible = b_NonZero_v(closest_blue)
        triggers = {
            "red_visible": red_visible,
            "not_red_visible": b_Not_s(red_visible),
            "blue_visible": blue_visible,
            "not_blue_visible": b_Not_s(blue_visible),
            "red_in_gripper": b_Equal_i(0, in_gripper),
            "blue_in_gripper": b_Equal_i(1, in_gripper),
            "close_to_red_bin": b_Close_vv(0.4, pos, red_bin_g),
            "close_to_blue_bin": b_Close_vv(0.4, pos, blue_bin_g),
        }

        safety = N150_RADIUS + 0.1
        avoid = v_Avoid_va(1.5, safety, obstacles)
        noise = v_Noise_(5, self.math_random, self.seed)
        avoid_home = v_Avoid_v(1.0, safety, home)
        avoid_home_zone = v_Avoid_v(4.0, safety, home)
        avoid_red_bin = v_Avoid_v(2.0, safety, red_bin)
        avoid_blue_bin = v_Avoid_v(2.0, safety, blue_bin)
        swirl_red = v_Swirl_vav(2.0, N150_RADIUS + 0.22, obstacles, closest_red)
        swirl_blue = v_Swirl_vav(2.0, N150_RADIUS + 0.22, obstacles, closest_blue)
        swirl_home = v_Swirl_vav(2.0, N150_RADIUS + 0.22, obstacles, home)
        if self.harrass:
            to_red_bin = v_LinearAttraction_v(1.0, 1.0, red_bin)
            to_blue = v_LinearAttraction_v(0.0, 0.0, closest_blue)
        else:
            to_red_bin = v_LinearAttraction_v(0.4, 0.0, red_bin)
            to_blue = v_LinearAttraction_v(0.4, 0.0, closest_blue)
        to_blue_bin = v_LinearAttraction_v(0.4, 0.0, blue_bin)
        to_red = v_LinearAttraction_v(0.4, 0.0, closest_red)
        swirl_noise = v_Swirl_vav(2.0, safety, obstacles, noise)

        wander_terms = [(avoid, 1.0), (noise, 1.0), (swirl_noise, 1.0), (avoid_home_zone, 2.0)]
        if self.harrass:
            wander_terms.append((to_red_bin, 2.0))
        wander = weighted_sum(*wander_terms)
        acquire_red = weighted_sum((avoid, 1.0), (to_red, 1.0), (swirl_red, 1.0), (noise, 0.2),
                                   (avoid_home, 1.0))
        if self.harrass:
            acquire_blue = weighted_sum((avoid, 0.7), (to_blue, 1.7), (to_red_bin, 1.5))
        else:
            acquire_blue = weighted_sum((avoid, 1.0), (to_blue, 1.0), (swirl_blue, 1.0),
                                        (noise, 0.2), (avoid_home, 1.0))
        deliver_red = weighted_sum((avoid, 1.0), (to_red_bin, 1.0), (swirl_home, 1.0), (noise, 0.2),
                                   (avoid_blue_bin, 1.0), (avoid_home, 1.0))
        deliver_blue = weighted_sum((avoid, 1.0), (to_blue_bin, 1.0), (swirl_home, 1.0),
                                    (noise, 0.2), (avoid_red_bin, 1.0), (avoid_home, 1.0))
        in_home_zone = weighted_sum(
            (avoid, 1.0), (noise, 1.0), (swirl_noise, 1.0), (avoid_home, 1.0),
            (v_LinearAttraction_v(HOME_ZONE, HOME_ZONE - 1, home), 1.0))

        fsa = state_machine([(s, triggers[name], nxt) for s, name, nxt in self.edges])
        self.fsa = fsa
        self.steering = select(fsa, {WANDER: wander, ACQUIRE_RED: acquire_red,
                                     ACQUIRE_BLUE: acquire_blue, DELIVER_RED: deliver_red,
                                     DELIVER_BLUE: deliver_blue, HOME_ZONE_SLOT: in_home_zone})
        self.turret = select(fsa, {WANDER: wander, ACQUIRE_RED: to_red, ACQUIRE_BLUE: to_blue,
                                   DELIVER_RED: home, DELIVER_BLUE: home, HOME_ZONE_SLOT: in_home_zone})
        self.fingers = dselect(fsa, {WANDER: OPEN, ACQUIRE_RED: TRIGGER, ACQUIRE_BLUE: TRIGGER,
                                     DELIVER_RED: CLOSED, DELIVER_BLUE: CLOSED})
        self.reward = d_ForageReward_bbbb(triggers["close_to_red_bin"], triggers["red_in_gripper"],
                                          triggers["close_to_blue_bin"], triggers["blue_in_gripper"])

    def step(self) -> int:
        robot = self.robot
        ts = robot.get_time()
        res = self.steering.value(ts)
        robot.set_steer_heading(ts, res.t)
        robot.set_speed(ts, res.r)
        res = self.turret.value(ts)
        robot.set_turret_heading(ts, res.t)
        robot.set_gripper_fingers(ts, self.fingers.value(ts))
        state = self.fsa.value(ts)
        robot.set_display_string(self._state_name(state) + str(state))
        if self.reward.value(ts) > 0:
            log.info("Reward for robot %d", robot.get_player_number(ts))
            self.num_delivered += 1
            robot.note_reward()
        return OK

    def _state_name(self, action: int) -> str:
        return {
            WANDER: "AS_WANDER", ACQUIRE_RED: "AS_ACQUIRE_RED", ACQUIRE_BLUE: self.acquire_blue_text,
            DELIVER_RED: "AS_DELIVER_RED", DELIVER_BLUE: "AS_DELIVER_BLUE",
            WANDER_IN_HOME_ZONE: "AS_WANDER_IN_HOME_ZONE", DROP: "DROP",
        }.get(action, "blank")

    def trial_start(self) -> None:
        log.info("trialInit()")

    def trial_end(self) -> None:
        log.info("trialEnd()")
        log.info("%d 0 0 0", getattr(self, "num_delivered", 0))

    def quit(self) -> None:
        log.info("quit()")


_COMMON_EDGES = (
    (ACQUIRE_RED, "not_red_visible", WANDER),
    (ACQUIRE_RED, "blue_in_gripper", DELIVER_BLUE),
    (DELIVER_RED, "close_to_red_bin", WANDER),
)


def _edges(wander: tuple[str, int], acquire_red_held: int, acquire_blue_red_held: int):  # type: ignore[no-untyped-def]
    """The machine's edges in slot order; the three arguments are what the teams change."""
    return (
        (WANDER, wander[0], wander[1]),
        (ACQUIRE_RED, "red_in_gripper", acquire_red_held),
        *_COMMON_EDGES,
        (ACQUIRE_BLUE, "blue_in_gripper", DELIVER_BLUE),
        (ACQUIRE_BLUE, "not_blue_visible", WANDER),
        (ACQUIRE_BLUE, "red_in_gripper", acquire_blue_red_held),
        (DELIVER_BLUE, "close_to_blue_bin", WANDER),
    )


class CaptureRed(_CaptureTeam):
    """``capturered``: red flags (class 0) to the red bin at (−10, 0)."""

    java_name = "capturered"
    home_x = -10.0
    blue_bin_x = 0.5
    edges = _edges(("red_visible", ACQUIRE_RED), DELIVER_RED, DELIVER_RED)


class CaptureBlue(_CaptureTeam):
    """``captureblue``: blue flags (class 1) to the blue bin at (10, 0)."""

    java_name = "captureblue"
    home_x = 10.0
    edges = _edges(("blue_visible", ACQUIRE_BLUE), WANDER, WANDER)


class HarrassBlue(_CaptureTeam):
    """``harrassblue``: chases the red robots (class 2), pulled towards the red bin."""

    java_name = "harrassblue"
    banner = "harrassblue .Configure()"
    home_x = 10.0
    blue_channel = 2
    harrass = True
    acquire_blue_text = "HARRASS"
    edges = _edges(("blue_visible", ACQUIRE_BLUE), WANDER, DELIVER_RED)
