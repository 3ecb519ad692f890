# The compiled build of mattihetero.py: the team stays a plain Python class, compiled
# without static types, so its per-step code runs without the bytecode interpreter.
# No cimport of tbsim.jmath.cjm: the team calls jm.asin, which cjm does not declare.
