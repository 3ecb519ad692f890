"""Running from a source checkout without installing: the same package layout as an install.

setup.py installs the top-level ``controllers/`` and ``descriptions/`` folders as
``tbsim.controllers`` and ``tbsim.descriptions``. In a checkout that is not installed (``python -m
tbsim`` or ``python -m pytest`` from its root) those folders stand beside ``tbsim/``; this finder
gives them the same two names, and no other, so code sees one layout wherever it runs. An
installed package (wheel or editable) has its own mapping and never reaches this finder.
"""

from __future__ import annotations

import importlib.machinery
import importlib.util
import os
import sys
from collections.abc import Sequence
from types import ModuleType
from typing import Any

#: package name -> folder at the top of the checkout (the mapping setup.py installs)
MAPPED = {"tbsim.controllers": "controllers", "tbsim.descriptions": "descriptions"}


class _CheckoutFinder:
    """Finds exactly the mapped packages (their sub-modules follow from ``__path__``)."""

    def __init__(self, folders: dict[str, str]) -> None:
        self.folders = folders

    def find_spec(self, fullname: str, path: Sequence[str] | None = None,
                  target: ModuleType | None = None) -> Any:
        folder = self.folders.get(fullname)
        if folder is None:
            return None
        return importlib.util.spec_from_file_location(
            fullname, os.path.join(folder, "__init__.py"), submodule_search_locations=[folder])


def map_top_level_folders(package_dir: str) -> None:
    """Install the finder if ``package_dir`` is a checkout's ``tbsim/`` lacking the mapped packages."""
    root = os.path.dirname(os.path.abspath(package_dir))
    if not os.path.isfile(os.path.join(root, "setup.py")):
        return
    folders = {}
    for name, folder in MAPPED.items():
        inside = os.path.join(package_dir, name.rsplit(".", 1)[-1])
        beside = os.path.join(root, folder)
        if not os.path.isdir(inside) and os.path.isfile(os.path.join(beside, "__init__.py")):
            folders[name] = beside
    if folders and not any(isinstance(f, _CheckoutFinder) for f in sys.meta_path):
        sys.meta_path.append(_CheckoutFinder(folders))
