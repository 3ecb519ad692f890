# Static types for the compiled build of schemademo.py: SchemaDemo stays a plain Python
# ControlSystem subclass; its step's body, a function, calls the Clay nodes as C methods.
cimport cython
from tbsim.geometry.vec2 cimport Vec2
from tbsim.soccer.robot cimport SocSmallBody
from tbsim.controllers.clay.node cimport Node

@cython.locals(res=Vec2)
cpdef int _step(SocSmallBody robot, Node steering, Node can_kick, Node state, bint is_goalie) except? -1
