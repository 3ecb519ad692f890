"""Shipped .dsc scenario files (package data), installed as ``tbsim.descriptions``."""

if __name__ != "tbsim.descriptions":
    raise ImportError(f"import this package as tbsim.descriptions, not {__name__}")
