# The compiled build of junteamheterog.py: the team stays a plain Python class, compiled
# without static types, so its per-step code runs without the bytecode interpreter.
cimport tbsim.jmath.cjm as jm  # jm.sin/cos as C calls (tbsim/jmath/_jm_api.h)
