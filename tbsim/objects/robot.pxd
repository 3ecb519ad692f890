# The compiled build of robot.py: RobotCommon stays a plain (mixin) Python class, compiled without
# static types, so its per-step accessors (get_time, set_speed, ...) run without an interpreter frame.

# set_speed's rule as a C function (SocSmallBody.set_speed calls it without a Python call).
cpdef double clip_speed(double speed) except? -1.0
