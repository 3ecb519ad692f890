# Static types for the compiled build of basicteam.py: the role arithmetic in C doubles (the team
# class stays Python).
cimport tbsim.jmath.cjm as jm  # jm.sin/cos/atan2/acos as C calls (tbsim/jmath/_jm_api.h)
cimport cython
cimport libc.math as math
from tbsim.geometry.vec2 cimport Vec2

@cython.locals(bx=double, by=double, x=double, y=double, t=double)
cpdef tuple _spot_behind_ball(Vec2 ball, Vec2 theirgoal, double distance)
@cython.locals(closest=Vec2, closest_r=double, m=Vec2, br=double, heading=double, back_x=double,
               back_y=double)
cpdef double _heading(n, Vec2 ball, Vec2 ourgoal, Vec2 theirgoal, list mates)
