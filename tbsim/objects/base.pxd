# Static types for the compiled build of base.py: SimulatedObject becomes an extension type whose
# position, heading and radius are C doubles (compiled physics reads them without a lookup). Python
# subclasses and mixins work as before; they must not declare these names as class attributes.
cimport libc.math as math

cdef class SimulatedObject:
    cdef public double x, y, theta, radius
    cdef public object fg, bg, vision_class, id, seed
    cdef dict __dict__
