# Static types for the compiled build of node.py: Clay's node bases as extension types, so that
# the cache test and the rebuilt vector of every evaluation run in C. Python nodes subclass them.
cimport cython
from tbsim.geometry.vec2 cimport Vec2, vector

cdef class Node:
    cpdef value(self, t)

cdef class VectorNode(Node):
    pass

cdef class CachedVectorNode(VectorNode):
    cdef public object lasttime
    cdef public Vec2 last
    @cython.locals(last=Vec2)
    cpdef value(self, t)
    cpdef update(self, t)

cdef class BooleanNode(Node):
    cpdef int_value(self, t)

cdef class IntNode(Node):
    pass

cdef class VectorArrayNode(Node):
    pass
