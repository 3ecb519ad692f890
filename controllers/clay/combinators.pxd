# Static types for the compiled build of combinators.py: each combinator an extension type with
# its parameters as C fields and its update's arithmetic in C doubles. Children stay Python
# objects (any node, compiled or not).
cimport tbsim.jmath.cjm as jm  # jm.sin/cos/atan2/acos as C calls (tbsim/jmath/_jm_api.h)
cimport cython
cimport libc.math as math
from tbsim.geometry.vec2 cimport Vec2
from tbsim.geometry.units cimport best_turn_rad
from tbsim.controllers.clay.node cimport BooleanNode, CachedVectorNode, IntNode, Node

cdef double HUGE, PI, PI2, _HALF_PI

@cython.locals(t=double)
cpdef _flip(Vec2 v, double t, double r)

cdef class v_Average_vv(CachedVectorNode):
    cdef public Node a, b
    @cython.locals(last=Vec2, b=Vec2, x=double, y=double, r=double, heading=double)
    cpdef update(self, t)

cdef class v_Avoid_va(CachedVectorNode):
    cdef public double sphere, safety
    cdef public Node obstacles
    @cython.locals(sphere=double, safety=double, last=Vec2, heading=double, ly=double, lx=double,
                   maxmag=double, nonzero=bint, nx=double, ny=double, o=Vec2, r=double, m=double,
                   ot=double, oy=double, ox=double, lr=double)
    cpdef update(self, t)

cdef class v_LinearAttraction_v(CachedVectorNode):
    cdef public double cz, dz
    cdef public Node goal
    @cython.locals(g=Vec2, r=double, dz=double, m=double, heading=double)
    cpdef update(self, t)

cdef class v_Swirl_vv(CachedVectorNode):
    cdef public double sphere, safety
    cdef public Node obstacle, reference
    @cython.locals(last=Vec2, heading=double, obs=Vec2, ref=double, td=double, a=double, r=double,
                   m=double, oy=double, ox=double, x=double, y=double)
    cpdef update(self, t)

cdef class v_StaticWeightedSum_va(CachedVectorNode):
    cdef public list embedded, weights
    @cython.locals(last=Vec2, heading=double, ly=double, lx=double, nonzero=bint, nx=double,
                   ny=double, node=Node, tmp=Vec2, k=double, tt=double, ty=double, tx=double,
                   weight=double, embedded=list, weights=list, i=Py_ssize_t)
    cpdef update(self, t)

cdef class v_Select_vai(CachedVectorNode):
    cdef public Node selector
    cdef public list embedded
    @cython.locals(node=Node)
    cpdef update(self, t)

cdef class i_Merge_ba(IntNode):
    cdef public object lasttime, val
    cdef public list embedded
    @cython.locals(embedded=list, b=BooleanNode, i=Py_ssize_t)
    cpdef value(self, t)
