"""Simulated objects: the protocol and the domain-independent built-ins."""
