# Static types for the compiled build of robot.py: SocSmallBody (physics and actuators, on top of
# the sensors) becomes an extension type; SocSmallSim stays a Python class adding the mixins.
cimport tbsim.jmath.cjm as jm  # jm.sin/cos/atan2/acos as C calls (tbsim/jmath/_jm_api.h)
cimport cython
cimport libc.math as math
from tbsim.geometry.vec2 cimport Vec2, vector
from tbsim.objects.base cimport SimulatedObject
from tbsim.soccer.sensors cimport SocSmallSensors
from tbsim.objects.robot cimport clip_speed
from tbsim.geometry.units cimport clip_heading

cpdef bint _zero_move_changes_bits(double x, double mvx, double y, double mvy)

cdef class SocSmallBody(SocSmallSensors):
    cdef public object num, time, display_string
    # the rest of its state too: with no instance __dict__, a method look-up skips the dict
    cdef public object world, dictionary, transceiver, trail, _player_number
    cdef public double desired_heading, desired_speed, base_speed
    cdef public double vx, vy, vt, vr
    cdef public long long _steer_version, _vkey_version, _vkey_dt
    cdef public double _vkey_speed
    cdef double _cvx, _cvy, _cvt, _cvr, _cmvx, _cmvy
    cdef public bint _steer_synced
    cdef public list _circles, _others, _pushables

    @cython.locals(t=double, r=double)
    cdef _sett_steer(self, double t)
    @cython.locals(dt=double, st=double, start=double, finish=double, sturn=double, lim=double,
                   nt=double, s=double, vx=double, vy=double, vt=double, vr=double, mvx=double,
                   mvy=double, mt=double, mr=double, x=double, y=double, ppx=double, ppy=double,
                   ok=bint, o=SimulatedObject, dx=double, dy=double, d=double, r=double,
                   sx=double, sy=double, pi=double, pi2=double, max_steer=double, radius=double,
                   field_x=double, field_y=double, centre_closest=bint)
    cpdef step(self, dt_ms, world)
    # the SocSmall API that the compiled stock teams call: C methods when the robot is typed
    cpdef get_time(self)
    cpdef Vec2 get_position(self, t=*)
    cpdef set_display_string(self, s)
    cpdef set_speed(self, t, double speed)
    cpdef set_steer_heading(self, t, double heading)
    cpdef kick(self, t)
