# The compiled build of kernel.py: Kernel stays a plain Python class, compiled without static types,
# so the per-step loop of run_trial (control systems, then objects) runs without the bytecode interpreter.
