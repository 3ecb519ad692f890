# Static types for the compiled build of aik_obstacles.py: the obstacle intervals as an extension
# type and the list arithmetic in C doubles (the public constants stay Python names).
cimport tbsim.jmath.cjm as jm  # jm.sin/cos/atan2/acos as C calls (tbsim/jmath/_jm_api.h)
cimport cython
cimport libc.math as math
from tbsim.geometry.vec2 cimport Vec2
from tbsim.controllers.soccer.jsemantics cimport rad_to_deg_int

cdef double _HALF_PI

cdef class Obstacle:
    cdef public double left, right

cpdef double angle_a(double a, double b)
cpdef bint obscures(double left, double right, double a)
@cython.locals(ol=double, orr=double, pl=double, pr=double)
cpdef int compare(Obstacle o, Obstacle other)
cpdef merge_into(Obstacle o, Obstacle other)
@cython.locals(i=Py_ssize_t, tmp=Obstacle, c=int, item=object)
cpdef list_add(list obstacles, Obstacle o)
@cython.locals(cp=double, d=double, outside=bint, t1=double, t2=double, x1=double, y1=double,
               x2=double, y2=double, px=double, py=double, sx=double, sy=double, h1=double,
               h2=double, wide=double, pi=double, o=Obstacle)
cpdef Obstacle new_obstacle(Vec2 g, Vec2 p)
@cython.locals(obstacles=list, gx=double, gy=double, gr=double, near_r=double, q=Vec2, p=Vec2,
               pr=double, dx=double, dy=double, heading=double, first=Obstacle, last=Obstacle,
               radius=double, near=double)
cpdef tuple free_direction(Vec2 goal, double rng, list opponents, list mates)
@cython.locals(parts=list, o=Obstacle)
cpdef str obstacle_list_text(list obstacles)
