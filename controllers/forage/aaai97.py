"""``Domains/ForageAAAI97/forage``: the AAAI-97 competition forager (forage spec §6), 13 states.

Search with a 30 s random walk; pick up anything seen on channels 0, 1 and 2 (trigger mode);
carry channel-0 objects to home base 0 at (0, −1.63) and others to home base 1 at (0, 1.63);
dock against the door obstacle (nearest remembered obstacle point within 0.42 m), open the gripper
while backing up; a 60 s no-progress watchdog restarts the search. Obstacles, targets and doors are
remembered for a while in global coordinates (``va_PersistBlend_va``).

Kept quirks: the door-4 states test door **3**'s visibility (copy-and-paste in the original);
targets include channel 2 (the other robot and the grey obstacles of the stock scene); at step 0
the fingers are 0.0, which closes the gripper and cancels the trigger mode set in configure.

Deliberate difference: TeamBots draws the search noise's initial timer and heading from
``Math.random()`` and seeds its later headings from the wall clock; tbsim draws them from the
robot's seeded ``math_random`` stream and a seed mixed from the run's seed (``clock_seed``).
"""

from __future__ import annotations

from tbsim.controllers.clay import (
    b_Close_vv,
    b_Equal_i,
    b_NonNegative_s,
    b_NonZero_v,
    b_Not_s,
    b_Persist_s,
    b_WatchDog_s,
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
    va_Merge_vava,
    va_Obstacles_r,
    va_PersistBlend_va,
    va_Subtract_vav,
    va_VisualObjects_r,
)
from tbsim.controllers.forage.common import (
    N150_MAX_SPEED,
    N150_RADIUS,
    dselect,
    select,
    state_machine,
    weighted_sum,
)
from tbsim.forage.control import ControlSystemMFN150
from tbsim.kernel.control import OK

SEARCH, ACQUIRE, DELIVER0, DOCK3, BACKUP1_3, BACKUP2_3, BLINDDOCK3 = 0, 1, 2, 3, 4, 5, 6
DELIVER1, DOCK4, BACKUP1_4, BACKUP2_4, BLINDDOCK4, NONPROGRESS = 12, 13, 14, 15, 16, 19


class ForageAAAI97(ControlSystemMFN150):
    """The ForageAAAI97 domain's ``forage`` control system."""

    #: reads no dictionary / --set option (see tbsim.plugins.options)
    declared_options = ()

    def configure(self) -> None:
        robot = self.robot
        robot.set_obstacle_max_range(3.0)
        robot.set_base_speed(0.4 * N150_MAX_SPEED)
        robot.set_gripper_height(-1, 0)
        robot.set_gripper_fingers(-1, -1)

        pos = v_GlobalPosition_r(robot)
        sonar = va_Obstacles_r(robot)
        obs_g = va_Add_vav(sonar, pos)
        obs_kept = va_PersistBlend_va(10, 0.05, 0.75, obs_g)
        obs = va_Subtract_vav(obs_kept, pos)
        closest_obs = v_Closest_va(obs)
        home0_g = v_FixedPoint_(0.0, -1.63)
        home0 = v_GlobalToEgo_rv(robot, home0_g)
        blind3_g = v_FixedPoint_(0.0, -0.38)
        blind3 = v_GlobalToEgo_rv(robot, blind3_g)
        home1_g = v_FixedPoint_(0.0, 1.63)
        home1 = v_GlobalToEgo_rv(robot, home1_g)
        blind4_g = v_FixedPoint_(0.0, 0.38)
        blind4 = v_GlobalToEgo_rv(robot, blind4_g)

        seen = va_Merge_vava(
            va_Merge_vava(va_VisualObjects_r(0, robot), va_VisualObjects_r(1, robot)),
            va_VisualObjects_r(2, robot),
        )
        seen_g = va_Add_vav(seen, pos)
        away3 = va_FilterOutClose_vva(0.75, blind3_g, seen_g)
        away34 = va_FilterOutClose_vva(0.75, blind4_g, away3)
        targets_kept = va_PersistBlend_va(2, 0.3, 0.75, away34)
        targets = va_Subtract_vav(targets_kept, pos)
        closest_target = v_Closest_va(targets)

        closest_door3 = v_Closest_va(self._remembered(robot, 3, pos))
        closest_door4 = v_Closest_va(self._remembered(robot, 4, pos))

        in_gripper = i_InGripper_r(robot)
        some_visible = b_NonZero_v(closest_target)
        not_some_visible = b_Not_s(some_visible)
        door3_visible = b_NonZero_v(closest_door3)
        not_door3_visible = b_Not_s(door3_visible)
        b_Not_s(b_NonZero_v(closest_door4))  # door-4 visibility: built, never used
        holding = b_Persist_s(4.0, b_NonNegative_s(in_gripper))
        not_holding = b_Not_s(holding)
        watchdog = b_WatchDog_s(60.0, 20, holding)
        not_watchdog = b_Not_s(watchdog)
        holding_0 = b_Equal_i(0, in_gripper)
        at_home0 = b_Close_vv(0.4, pos, home0_g)
        at_home1 = b_Close_vv(0.4, pos, home1_g)
        docked = b_Persist_s(3.0, b_Close_vv(0.42, closest_obs, v_FixedPoint_(0, 0)))
        not_docked = b_Not_s(docked)

        safety = N150_RADIUS + 0.1
        swirl_safety = N150_RADIUS + 0.22
        avoid = v_Avoid_va(1.5, safety, obs)
        swirl_target = v_Swirl_vav(2.0, swirl_safety, obs, closest_target)
        v_Swirl_vav(2.0, swirl_safety, obs, closest_door3)  # built, never used
        v_Swirl_vav(2.0, swirl_safety, obs, closest_door4)  # built, never used
        swirl_home0 = v_Swirl_vav(2.0, swirl_safety, obs, home0)
        swirl_home1 = v_Swirl_vav(2.0, swirl_safety, obs, home1)
        to_target = v_LinearAttraction_v(0.0, 0.0, closest_target)
        to_home0 = v_LinearAttraction_v(0.4, 0.0, home0)
        to_home1 = v_LinearAttraction_v(0.4, 0.0, home1)
        to_door3 = v_LinearAttraction_v(0.0, 0.0, closest_door3)
        to_blind3 = v_LinearAttraction_v(0.0, 0.0, blind3)
        to_door4 = v_LinearAttraction_v(0.0, 0.0, closest_door4)
        to_blind4 = v_LinearAttraction_v(0.0, 0.0, blind4)
        # TeamBots seeds this generator from the wall clock: a seed from the run's streams instead
        search_noise = v_Noise_(30, self.math_random, self.clock_seed("search noise clock"))
        swirl_search = v_Swirl_vav(2.0, safety, obs, search_noise)

        search = weighted_sum((avoid, 2.0), (search_noise, 1.0), (swirl_search, 1.0))
        go_target = weighted_sum((avoid, 2.0), (to_target, 1.0), (swirl_target, 1.0))
        dock3 = weighted_sum((to_door3, 0.9))
        blind_dock3 = weighted_sum((to_blind3, 0.9))
        dock4 = weighted_sum((to_door4, 0.9))
        blind_dock4 = weighted_sum((to_blind4, 0.9))
        backup = weighted_sum((avoid, 0.6))
        go_home0 = weighted_sum((avoid, 2.0), (to_home0, 1.0), (swirl_home0, 1.0))
        go_home1 = weighted_sum((avoid, 2.0), (to_home1, 1.0), (swirl_home1, 1.0))

        fsa = state_machine([
            (SEARCH, some_visible, ACQUIRE),
            (SEARCH, watchdog, NONPROGRESS),
            (ACQUIRE, holding, DELIVER1),
            (ACQUIRE, not_some_visible, SEARCH),
            (ACQUIRE, watchdog, NONPROGRESS),
            (DELIVER0, not_holding, SEARCH),
            (DELIVER0, at_home0, DOCK3),
            (DOCK3, docked, BACKUP1_3),
            (DOCK3, not_door3_visible, BLINDDOCK3),
            (BACKUP1_3, not_docked, SEARCH),
            (BACKUP1_3, docked, BACKUP2_3),
            (BACKUP2_3, not_docked, SEARCH),
            (BLINDDOCK3, docked, BACKUP1_3),
            (BLINDDOCK3, door3_visible, DOCK3),
            (DELIVER1, holding_0, DELIVER0),
            (DELIVER1, not_holding, SEARCH),
            (DELIVER1, at_home1, DOCK4),
            (DOCK4, docked, BACKUP1_4),
            (DOCK4, not_door3_visible, BLINDDOCK4),  # [quirk] door 3, not door 4
            (BACKUP1_4, not_docked, SEARCH),
            (BACKUP1_4, docked, BACKUP2_4),
            (BACKUP2_4, not_docked, SEARCH),
            (BLINDDOCK4, docked, BACKUP1_4),
            (BLINDDOCK4, door3_visible, DOCK4),  # [quirk]
            (NONPROGRESS, not_watchdog, SEARCH),
            (NONPROGRESS, holding, DELIVER1),
        ])
        self.fsa = fsa
        self.steering = select(fsa, {
            SEARCH: search, ACQUIRE: go_target, DELIVER0: go_home0, DOCK3: dock3,
            BACKUP1_3: backup, BACKUP2_3: backup, BLINDDOCK3: blind_dock3, DELIVER1: go_home1,
            DOCK4: dock4, BACKUP1_4: backup, BACKUP2_4: backup, BLINDDOCK4: blind_dock4,
            NONPROGRESS: search,
        })
        self.turret = select(fsa, {
            SEARCH: search, ACQUIRE: closest_target, DELIVER0: blind_dock3, DOCK3: dock3,
            BACKUP1_3: dock3, BACKUP2_3: dock3, BLINDDOCK3: blind_dock3, DELIVER1: blind_dock4,
            DOCK4: dock4, BACKUP1_4: dock4, BACKUP2_4: dock4, BLINDDOCK4: blind_dock4,
            NONPROGRESS: search,
        })
        self.fingers = dselect(fsa, {
            SEARCH: -1, ACQUIRE: -1, DELIVER0: 0, DOCK3: 0, BACKUP1_3: 1, BACKUP2_3: 0,
            BLINDDOCK3: 0, DELIVER1: 0, DOCK4: 0, BACKUP1_4: 1, BACKUP2_4: 0, BLINDDOCK4: 0,
            NONPROGRESS: -1,
        })
        self.height = dselect(fsa, {
            s: 1 for s in (DELIVER0, DOCK3, BACKUP1_3, BACKUP2_3, BLINDDOCK3, DELIVER1, DOCK4,
                           BACKUP1_4, BACKUP2_4, BLINDDOCK4)
        })

    @staticmethod
    def _remembered(robot, channel: int, pos) -> va_Subtract_vav:  # type: ignore[no-untyped-def]
        """A door seen on ``channel``, remembered 60 s in global coordinates, made egocentric."""
        seen_g = va_Add_vav(va_VisualObjects_r(channel, robot), pos)
        return va_Subtract_vav(va_PersistBlend_va(60, 1.0, 0.75, seen_g), pos)

    def step(self) -> int:
        robot = self.robot
        ts = robot.get_time()
        res = self.steering.value(ts)
        robot.set_steer_heading(ts, res.t)
        robot.set_speed(ts, res.r)
        res = self.turret.value(ts)
        robot.set_turret_heading(ts, res.t)
        robot.set_gripper_fingers(ts, self.fingers.value(ts))
        robot.set_gripper_height(ts, self.height.value(ts))
        return OK
