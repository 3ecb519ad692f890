# The compiled build of schemademo.py: SchemaDemo stays a plain Python ControlSystem subclass,
# compiled without static types, so its per-step code runs without the bytecode interpreter.
