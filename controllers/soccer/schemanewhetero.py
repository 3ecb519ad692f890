"""SchemaNewHetero: SchemaDemo's Clay motor schemas, with the state widened to three bits.

The state is ``closest·4 + close·2 + behind``: *closest* when the ball is nearer to me than to any
teammate (their surface points), *close* when the ball centre is within 0.05 m of mine, *behind*
as in SchemaDemo (the ball at least 3 cm further toward their goal). It selects an assemblage:

* the goalie (player 0): get behind the ball in the even states, else move to the backfield
  (ball 1.0 + our goal 1.2, zero within 0.2 m) in states 1 and 3 and go to the sweet spot
  (avoid teammates 0.8 + sweet spot 1.0) in 5 and 7;
* the others: get behind the ball (avoid teammates 0.8 + swirl round the ball 1.2 + halfway
  point 1.0) in the even states, the sweet spot in 1, 3 and 5, and in state 7 (closest, close and
  behind) move downfield: avoid opponents (1.0) + their goal (1.2).

It kicks only when it can and is behind the ball. The heading is the result's direction, the
speed its length capped at 1. A "block the nearest opponent" assemblage is built but no state
selects it (as in the original), so the opponent-closest node is never evaluated. At step 0 every
cached node is stale: all five head East at full speed and nobody kicks. Deterministic.
"""

from __future__ import annotations

import logging

from tbsim.controllers.clay import (
    b_And_bb,
    b_BehindBall_r,
    b_CanKick_r,
    b_Close_vv,
    b_Shorter_vv,
    i_Merge_ba,
    v_Average_vv,
    v_Avoid_va,
    v_Ball_r,
    v_Closest_va,
    v_FixedPoint_,
    v_LinearAttraction_v,
    v_OurGoal_r,
    v_Select_vai,
    v_SweetSpot_r,
    v_Swirl_vv,
    v_TheirGoal_r,
    va_Opponents_r,
    va_Subtract_vav,
    va_Teammates_r,
)
from tbsim.controllers.forage.common import weighted_sum
from tbsim.kernel.control import OK, ControlSystem

log = logging.getLogger("tbsim.controllers.soccer.schemanewhetero")

RADIUS = 0.06
#: Ball centre this near to mine counts as "close".
CLOSE = 0.05



def display_text(state: int) -> str:
    """The robot-state text of a state; the original's if/else chain tells only 4–6 apart."""
    if state == 4:
        return "get behind ball"
    if state in (5, 6):
        return "block opponent"
    return "move to backfield"


class SchemaNewHetero(ControlSystem):
    """The Clay graph is built in :meth:`configure`; :meth:`step` evaluates its root."""

    #: reads no dictionary / --set option (see tbsim.plugins.options)
    declared_options = ()

    robot_kind = "SocSmall"

    def configure(self) -> None:
        robot = self.robot
        robot.set_obstacle_max_range(3.0)  # no effect on play; as in the original

        teammates = va_Teammates_r(robot)
        opponents = va_Opponents_r(robot)
        closest_opp = v_Closest_va(opponents)
        me = v_FixedPoint_(0, 0)
        ball = v_Ball_r(robot)
        sweet_spot = v_SweetSpot_r(robot)
        mates_from_ball = va_Subtract_vav(teammates, ball)
        closest_mate_to_ball = v_Closest_va(mates_from_ball)
        our_goal = v_OurGoal_r(robot)
        their_goal = v_TheirGoal_r(robot)
        halfway = v_Average_vv(our_goal, ball)
        block = v_Average_vv(closest_opp, ball)
        v_Average_vv(their_goal, ball)  # built, never evaluated

        behind = b_BehindBall_r(robot)
        can_kick = b_CanKick_r(robot)
        close = b_Close_vv(CLOSE, ball, me)
        closest = b_Shorter_vv(ball, closest_mate_to_ball)
        state = i_Merge_ba()
        state.embedded[2] = behind
        state.embedded[1] = close
        state.embedded[0] = closest

        avoid_mates = v_Avoid_va(1.0, RADIUS + 0.1, teammates)
        avoid_opps = v_Avoid_va(0.2, RADIUS - 0.01, opponents)
        to_ball = v_LinearAttraction_v(0.0, 0.0, ball)
        to_block = v_LinearAttraction_v(0.0, 0.0, block)
        to_sweet_spot = v_LinearAttraction_v(0.0, 0.0, sweet_spot)
        to_halfway = v_LinearAttraction_v(0.0, 0.0, halfway)
        swirl_ball = v_Swirl_vv(0.5, 0.0, ball, halfway)
        swirl_block = v_Swirl_vv(0.5, 0.0, closest_opp, block)
        to_back = v_LinearAttraction_v(0.3, 0.2, our_goal)
        to_down = v_LinearAttraction_v(0.3, 0.2, their_goal)

        go_to_ball = weighted_sum((avoid_mates, 0.8), (to_sweet_spot, 1.0))
        weighted_sum((avoid_mates, 0.8), (to_block, 1.2), (swirl_block, 1.0))  # never selected
        get_behind = weighted_sum((avoid_mates, 0.8), (swirl_ball, 1.2), (to_halfway, 1.0))
        backfield = weighted_sum((to_ball, 1.0), (to_back, 1.2))
        downfield = weighted_sum((avoid_opps, 1.0), (to_down, 1.2))

        steering = v_Select_vai(state)
        if robot.get_player_number(-1) == 0:
            plan = [get_behind, backfield, get_behind, backfield]
            plan += [get_behind, go_to_ball, get_behind, go_to_ball]
        else:
            plan = [get_behind, go_to_ball, get_behind, go_to_ball]
            plan += [get_behind, go_to_ball, get_behind, downfield]
        for i, node in enumerate(plan):
            steering.embedded[i] = node

        self.steering = steering
        self.kick = b_And_bb(can_kick, behind)
        self.state = state

    def step(self) -> int:
        robot = self.robot
        ts = robot.get_time()
        res = self.steering.value(ts)
        if res.r > 1.0:
            res.setr(1.0)
        kick = self.kick.value(ts)
        robot.set_steer_heading(ts, res.t)
        robot.set_speed(ts, res.r)
        if kick:
            robot.kick(ts)
        robot.set_display_string(display_text(self.state.value(ts)))
        if robot.get_just_scored(ts) != 0:
            log.info("score: %d", robot.get_just_scored(ts))
        return OK
