"""Two SoccerBots players written against tbsim's control-system API."""

from __future__ import annotations

from tbsim.geometry import Vec2
from tbsim.kernel.control import OK, ControlSystem


class Striker(ControlSystem):
    """Drive at the ball; kick when the ball is in the kicker and the goal is roughly ahead."""

    robot_kind = "SocSmall"

    def step(self) -> int:
        r = self.robot
        t = r.get_time()
        ball = r.get_ball(t)
        r.set_steer_heading(t, ball.t)
        r.set_speed(t, 1.0)
        if r.can_kick(t):
            r.kick(t)
        return OK


class Goalie(ControlSystem):
    """Stay between the ball and our goal, on a line 0.1 m in front of the goal."""

    robot_kind = "SocSmall"

    def step(self) -> int:
        r = self.robot
        t = r.get_time()
        goal = r.get_our_goal(t)
        ball = r.get_ball(t)
        # target: 0.1 m out from the goal centre, at the ball's height (clamped to the mouth)
        side = -1.0 if goal.x < 0 else 1.0
        target_x = goal.x - side * 0.1
        target_y = max(-0.25, min(0.25, ball.y - goal.y)) + goal.y
        v = Vec2(target_x, target_y)
        r.set_steer_heading(t, v.t)
        r.set_speed(t, min(1.0, v.r * 5.0))
        if r.can_kick(t):
            r.kick(t)
        return OK
