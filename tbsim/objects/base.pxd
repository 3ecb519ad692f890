# Static types for the compiled build of base.py: SimulatedObject becomes an extension type whose
# position, heading and radius are C doubles (compiled physics reads them without a lookup). Python
# subclasses and mixins work as before; they must not declare these names as class attributes.
# No __dict__ here: a Python subclass gets one from CPython, created only when first needed (Cython
# would make one per object), so an object that keeps its state in C fields looks methods up faster.
cimport libc.math as math

cdef class SimulatedObject:
    cdef public double x, y, theta, radius
    cdef public object fg, bg, vision_class, id, seed
