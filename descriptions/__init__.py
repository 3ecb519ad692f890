"""Shipped .dsc scenario files (package data)."""
