# The compiled build of goalie.py: its classes stay plain Python classes (subclassable as before),
# compiled without static types, so the learning scenarios' per-step code runs without the
# bytecode interpreter; jm.sin/cos/atan2 are the C calls of tbsim/jmath/cjm.pxd.
cimport tbsim.jmath.cjm as jm
