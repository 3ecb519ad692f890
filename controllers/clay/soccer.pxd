# Static types for the compiled build of soccer.py: the sensor nodes, the sweet spot and the
# behind-the-ball test as extension types over the compiled SocSmall robot.
cimport tbsim.jmath.cjm as jm  # jm.sin/cos/atan2/acos as C calls (tbsim/jmath/_jm_api.h)
cimport cython
cimport libc.math as math
from tbsim.geometry.vec2 cimport Vec2
from tbsim.soccer.sensors cimport SocSmallSensors
from tbsim.controllers.clay.node cimport BooleanNode, VectorArrayNode, VectorNode

cdef double _BEHIND_MARGIN

cdef class v_Ball_r(VectorNode):
    cdef public SocSmallSensors robot
    cpdef value(self, t)

cdef class v_OurGoal_r(VectorNode):
    cdef public SocSmallSensors robot
    cpdef value(self, t)

cdef class v_TheirGoal_r(VectorNode):
    cdef public SocSmallSensors robot
    cpdef value(self, t)

cdef class va_Teammates_r(VectorArrayNode):
    cdef public SocSmallSensors robot
    cpdef value(self, t)

cdef class va_Opponents_r(VectorArrayNode):
    cdef public SocSmallSensors robot
    cpdef value(self, t)

cdef class b_CanKick_r(BooleanNode):
    cdef public SocSmallSensors robot
    cpdef value(self, t)

cdef class v_SweetSpot_r(VectorNode):
    cdef public SocSmallSensors robot
    cdef public object lasttime
    cdef public Vec2 last
    @cython.locals(ball=Vec2, goal=Vec2, bx=double, by=double, x=double, y=double, heading=double,
                   r=double, spot=Vec2, robot=SocSmallSensors)
    cpdef value(self, t)

cdef class b_BehindBall_r(BooleanNode):
    cdef public SocSmallSensors robot
    cdef public object lasttime, val
    @cython.locals(bx=double, gx=double, ball=Vec2, goal=Vec2, robot=SocSmallSensors)
    cpdef value(self, t)
