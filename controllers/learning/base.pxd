# The compiled build of base.py: its classes stay plain Python classes (subclassable as before),
# compiled without static types, so the learning scenarios' per-step code runs without the
# bytecode interpreter.
