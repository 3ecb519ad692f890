# The compiled build of robot.py: RobotCommon stays a plain (mixin) Python class, compiled without
# static types, so its per-step accessors (get_time, set_speed, ...) run without an interpreter frame.
