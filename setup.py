"""Packaging: ``controllers/`` and ``descriptions/`` stay at the top of the checkout (where
contributors find them) but install only as ``tbsim.controllers`` and ``tbsim.descriptions``, so a
class has one import name everywhere. Every other setting is in setup.cfg."""

from setuptools import find_packages, setup

MAPPED = {"tbsim.controllers": "controllers", "tbsim.descriptions": "descriptions"}

packages = find_packages(include=["tbsim", "tbsim.*"])
for name, folder in MAPPED.items():
    packages.append(name)
    packages += [f"{name}.{sub}" for sub in find_packages(folder)]

setup(packages=packages, package_dir=MAPPED)
