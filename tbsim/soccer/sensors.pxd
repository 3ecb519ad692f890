# Static types for the compiled build of sensors.py: the sensor state of a SocSmallSim as C fields
# of an extension type, and the hot sensors as C-callable methods with typed locals.
cimport tbsim.jmath.cjm as jm  # jm.sin/cos/atan2/acos as C calls (tbsim/jmath/_jm_api.h)
cimport cython
cimport libc.math as math
from tbsim.geometry.vec2 cimport Vec2
from tbsim.objects.base cimport SimulatedObject
from tbsim.soccer.ball cimport GolfBallCore

cdef class SocSmallSensors(SimulatedObject):
    cdef public object ball
    cdef public double goal_x, our_goal_x
    cdef public bint east
    cdef public double st, sx, sy, sr
    cdef public double kin_range, obstacle_range
    cdef public object _mates_last, _opps_last, _obst_last, _scored_last, _scored
    cdef public list _mates, _opps, _obst, _mate_robots, _opp_robots, _obstacles

    @cython.locals(x=double, y=double, r=double, v=Vec2)
    cdef Vec2 _towards(self, double tx, double ty)
    @cython.locals(ball=SimulatedObject)
    cpdef get_ball(self, t=*)
    cpdef Vec2 get_our_goal(self, t=*)
    cpdef Vec2 get_opponents_goal(self, t=*)
    @cython.locals(px=double, py=double, rng=double, radius=double, out=list, o=SimulatedObject,
                   ox=double, oy=double, dx=double, dy=double, dr=double, t=double, nr=double,
                   cx=double, cy=double, v=Vec2)
    cdef list _surface_vectors(self, list robots)
    cpdef list get_teammates(self, t)
    cpdef list get_opponents(self, t)
    @cython.locals(ball=GolfBallCore)
    cpdef get_just_scored(self, t)
    @cython.locals(radius=double, reach=double, kt=double, kx=double, ky=double, dx=double,
                   dy=double, ball=SimulatedObject)
    cpdef bint can_kick(self, t=*)

@cython.locals(out=list, c=Vec2, v=Vec2)
cpdef list _copies(list vectors)
