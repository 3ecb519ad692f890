# The compiled build of femmebotsheterog.py: the team stays a plain Python class, compiled
# without static types, so its per-step code runs without the bytecode interpreter.
