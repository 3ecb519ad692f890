# Static types for the compiled build of ball.py: GolfBallCore (the ball's state, referee and
# dynamics) becomes an extension type; GolfBallSim stays a Python class adding the mixin.
cimport tbsim.jmath.cjm as jm  # jm.sin/cos/atan2/acos as C calls (tbsim/jmath/_jm_api.h)
cimport cython
cimport libc.math as math
from tbsim.geometry.vec2 cimport Vec2
from tbsim.objects.base cimport SimulatedObject

cdef class GolfBallCore(SimulatedObject):
    cdef public double _pt
    cdef public bint _pt_dirty, _p_reset, _v_synced
    cdef public double vx, vy, vt, vr
    cdef public int state
    cdef public object west_score, east_score, pushes, rando
    cdef public double shotclock, avg
    cdef public list goals, _obstacles

    cpdef bint play_ball(self)
    cpdef bint west_kick_off(self)
    cpdef bint east_kick_off(self)
    @cython.locals(vx=double, vy=double)
    cpdef push(self, Vec2 d, Vec2 v)
    @cython.locals(x=double, y=double)
    cdef _add_position(self, double dx, double dy)
    @cython.locals(r=double)
    cdef _set_velocity_angle(self, double t)
    @cython.locals(pt=double)
    cdef _reset_to_centre(self)
    @cython.locals(lx=double, ly=double, dt=double, vx=double, vy=double, mvx=double, mvy=double,
                   mt=double, mr=double, R=double, ppx=double, ppy=double, o=SimulatedObject,
                   dx=double, dy=double, n=double, speed=double, x=double, circular=bint)
    cpdef step(self, dt_ms, world)
    @cython.locals(vt=double)
    cdef _set_speed(self, double speed)
    @cython.locals(vy=double, r=double)
    cpdef _set_vx(self, double a)
    @cython.locals(vx=double, r=double)
    cdef _set_vy(self, double a)
