"""SchemaDemo: TeamBots' Clay motor-schema team (stock-teams §6).

A perceptual feature "behind the ball" (the ball at least 3 cm further toward their goal than me)
selects one of two motor assemblages, each a weighted sum of schemas:

* not behind the ball (state 0), every player: avoid teammates (0.8) + swirl round the ball (1.2)
  + go to the midpoint of our goal and the ball (1.0), which takes it round to the ball's own-goal
  side;
* behind the ball (state 1): field players avoid teammates (0.8) + go to the sweet spot 6 cm
  behind the ball (1.0); the goalie (player 0) goes to the ball (1.0) + toward our goal (1.2,
  zero within 0.2 m of its centre).

The heading is the result's direction, the speed its length capped at 1; it kicks whenever it can.
At step 0 the cached nodes have never been evaluated and return their initial East unit vector, so
all five robots head East at full speed (kept on purpose: it is what the original does).
"""

from __future__ import annotations

import logging
from typing import Any

from tbsim.controllers.clay import (
    b_BehindBall_r,
    b_CanKick_r,
    i_Merge_ba,
    v_Average_vv,
    v_Avoid_va,
    v_Ball_r,
    v_LinearAttraction_v,
    v_OurGoal_r,
    v_Select_vai,
    v_SweetSpot_r,
    v_Swirl_vv,
    v_TheirGoal_r,
    va_Opponents_r,
    va_Teammates_r,
)
from tbsim.controllers.clay.node import Node
from tbsim.controllers.forage.common import weighted_sum
from tbsim.kernel.control import OK, ControlSystem

log = logging.getLogger("tbsim.controllers.soccer.schemademo")

#: Display texts per state (for the GUI's robot-state view).
_BEHIND_TEXT = "get behind ball"
_GOALIE_TEXT = "move to backfield"
_FIELD_TEXT = "move to ball"



class SchemaDemo(ControlSystem):
    """The Clay graph is built in :meth:`configure`; :meth:`step` evaluates its root."""

    #: reads no dictionary / --set option (see tbsim.plugins.options)
    declared_options = ()

    robot_kind = "SocSmall"

    def configure(self) -> None:
        robot = self.robot
        robot.set_obstacle_max_range(3.0)  # no effect on play; as in the original

        teammates = va_Teammates_r(robot)
        opponents = va_Opponents_r(robot)  # built, never evaluated
        ball = v_Ball_r(robot)
        sweet_spot = v_SweetSpot_r(robot)
        our_goal = v_OurGoal_r(robot)
        v_TheirGoal_r(robot)  # built, never evaluated
        halfway = v_Average_vv(our_goal, ball)  # our goal first, then the ball
        behind = b_BehindBall_r(robot)
        can_kick = b_CanKick_r(robot)
        state = i_Merge_ba()
        state.embedded[0] = behind

        avoid_mates = v_Avoid_va(1.0, 0.06 + 0.1, teammates)
        v_Avoid_va(0.2, 0.06 - 0.01, opponents)  # built, never evaluated
        to_ball = v_LinearAttraction_v(0.0, 0.0, ball)
        to_sweet_spot = v_LinearAttraction_v(0.0, 0.0, sweet_spot)
        to_halfway = v_LinearAttraction_v(0.0, 0.0, halfway)
        swirl_ball = v_Swirl_vv(0.5, 0.0, ball, halfway)
        to_back = v_LinearAttraction_v(0.3, 0.2, our_goal)

        go_to_ball = weighted_sum((avoid_mates, 0.8), (to_sweet_spot, 1.0))
        get_behind = weighted_sum((avoid_mates, 0.8), (swirl_ball, 1.2), (to_halfway, 1.0))
        backfield = weighted_sum((to_ball, 1.0), (to_back, 1.2))

        steering = v_Select_vai(state)
        self.is_goalie = robot.get_player_number(-1) == 0
        steering.embedded[0] = get_behind
        steering.embedded[1] = backfield if self.is_goalie else go_to_ball

        self.steering = steering
        self.can_kick = can_kick
        self.state = state

    def step(self) -> int:
        return _step(self.robot, self.steering, self.can_kick, self.state, self.is_goalie)


def _step(robot: Any, steering: Node, can_kick: Node, state: Node, is_goalie: bool) -> int:
    """SchemaDemo.step (a function, so that the compiled build types the robot, the nodes and the
    result: their calls are then C calls; the robot must be a SocSmallSim there)."""
    ts = robot.get_time()
    res = steering.value(ts)
    if res.r > 1.0:
        res.setr(1.0)
    kick = can_kick.value(ts)
    robot.set_steer_heading(ts, res.t)
    robot.set_speed(ts, res.r)
    if kick:
        robot.kick(ts)
    if state.value(ts) == 0:
        robot.set_display_string(_BEHIND_TEXT)
    else:
        robot.set_display_string(_GOALIE_TEXT if is_goalie else _FIELD_TEXT)
    scored = robot.get_just_scored(ts)
    if scored != 0:
        log.info("score: %d", scored)
    return OK
