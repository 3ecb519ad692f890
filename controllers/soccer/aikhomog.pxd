# Static types for the compiled build of aikhomog.py: the team's arithmetic (centre vectors, the
# handler test, the potential field, the kick position) in C doubles. The team class stays Python.
cimport tbsim.jmath.cjm as jm  # jm.sin/cos/atan2/acos as C calls (tbsim/jmath/_jm_api.h)
cimport cython
cimport libc.math as math
from tbsim.geometry.vec2 cimport Vec2
from tbsim.soccer.robot cimport SocSmallBody
from tbsim.controllers.soccer.aik_obstacles cimport angle_a, free_direction, obstacle_list_text
from tbsim.controllers.soccer.jsemantics cimport acos, ieee_div, java_int, rad_to_deg_int

cdef double PI, PI2, RANGE, RADIUS, MARGIN, GOALIE_G, _HALF_PI, _HALF_WIDTH, _HALF_LENGTH

@cython.locals(m=Vec2, r=double, t=double)
cpdef _to_centres(list mates)
@cython.locals(bx=double, by=double, br=double, ball_back=bint, m=Vec2, mx=double, dx=double,
               dy=double, dr=double)
cpdef bint _is_handler(bint west, Vec2 ball, list mates)
@cython.locals(fx=double, fy=double, m=Vec2, t=double, k=double, r1=double, r2=double, bx=double,
               by=double, gx=double, gy=double, gr=double, dx=double, dy=double, spot=Vec2,
               rx=double, ry=double, rr=double, held=bint)
cpdef tuple _force(double px, double py, double goalie_x, bint west, Vec2 offpos1, Vec2 offpos2,
                   Vec2 ball, list mates)
@cython.locals(v=Vec2, alpha=double, bx=double, by=double)
cpdef Vec2 kick_position(Vec2 ball, Vec2 target)
cpdef str _free_direction_text(double goal_t, list obstacles, double heading)
@cython.locals(ball=Vec2, mates=list, pos=Vec2, fx=double, fy=double, f=Vec2, heading=double,
               opponents=list, oppgoal=Vec2, fgd=Vec2, obstacles=list, shown_t=double, aim=Vec2,
               target=Vec2)
cpdef int _step(SocSmallBody robot, bint west, double goalie_x, Vec2 offpos1, Vec2 offpos2,
                double forward_angle) except? -1
