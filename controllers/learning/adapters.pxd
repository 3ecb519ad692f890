# Static types for the compiled build of adapters.py: the observation arithmetic as typed
# functions (the adapters and the StateSpace dataclass stay Python classes); jm.atan2/sin/cos are
# the C calls of tbsim/jmath/cjm.pxd.
cimport cython
cimport tbsim.jmath.cjm as jm

@cython.locals(a=double)
cpdef double wrap_pi(double a)

cpdef double _clip(double v, double lo, double hi)

@cython.locals(gx=double, gy=double, kx=double, ky=double)
cpdef list shooting_state(object ball_goal, object ball_goalie, double sign)

@cython.locals(d_goal=double, d_goalie=double, a_goal=double, a_goalie=double, half=double)
cpdef list shooting_observation(object ball_goal, object ball_goalie, double sign)

@cython.locals(px=double, py=double, mx=double, my=double, moved=double, heading=double)
cpdef tuple interception_state(object ball_player, object ball_motion, double dt,
                               double last_heading)

@cython.locals(dist=double, angle=double, speed=double, heading=double)
cpdef tuple interception_observation(object ball_player, object ball_motion, double dt,
                                     double last_heading)

@cython.locals(best_d=double, gx=double, gy=double, reach=double, cx=double, cy=double,
               d=double)
cpdef object goalie_centre(object robot, object goal, int t=*)
