"""One import name everywhere: controllers/ and descriptions/ are tbsim.controllers and
tbsim.descriptions, in a checkout, an editable install and a wheel, with no symlinks."""

from __future__ import annotations

import importlib.util
import os
import shutil
import subprocess
import sys
import sysconfig
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def test_the_checkout_has_no_symlinks():
    links = [str(p.relative_to(ROOT)) for folder in ("tbsim", "controllers", "descriptions", "tests")
             for p in (ROOT / folder).rglob("*") if p.is_symlink()]
    assert links == []


def _setup_packages() -> tuple[list[str], dict[str, str]]:
    pytest.importorskip("setuptools")
    from setuptools.config.setupcfg import read_configuration

    options = read_configuration(ROOT / "setup.cfg")["options"]
    return list(options["packages"]), dict(options["package_dir"])


def _package_folders() -> set[str]:
    """Every folder with an ``__init__.py``, by the name it installs under."""
    names = {".".join(p.parent.relative_to(ROOT).parts) for p in (ROOT / "tbsim").rglob("__init__.py")}
    for folder, name in (("controllers", "tbsim.controllers"), ("descriptions", "tbsim.descriptions")):
        names |= {".".join((name, *p.parent.relative_to(ROOT / folder).parts))
                  for p in (ROOT / folder).rglob("__init__.py")}
    return names


def test_setup_installs_the_folders_only_inside_tbsim():
    packages, package_dir = _setup_packages()
    assert all(p == "tbsim" or p.startswith("tbsim.") for p in packages), packages
    assert {"tbsim.controllers", "tbsim.controllers.soccer", "tbsim.controllers.learning",
            "tbsim.descriptions"} <= set(packages)
    assert package_dir == {"tbsim.controllers": "controllers", "tbsim.descriptions": "descriptions"}


def test_setup_cfg_lists_every_package_folder():
    packages, _ = _setup_packages()
    assert sorted(packages) == sorted(_package_folders())


def test_there_is_no_setup_py_logic():
    """setup.cfg holds the packaging; a setup.py may only declare compiled extensions."""
    setup_py = ROOT / "setup.py"
    if setup_py.exists():
        assert "package_dir" not in setup_py.read_text()


def _python(code: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT)


def test_the_top_level_folder_cannot_be_imported_under_a_second_name():
    proc = _python("import controllers")
    assert proc.returncode != 0
    assert "import this package as tbsim.controllers" in proc.stderr


def test_a_registered_team_is_the_class_its_module_defines():
    proc = _python(
        "import sys\n"
        "from tbsim.plugins import build_registry\n"
        "from tbsim.controllers.soccer.basicteam import BasicTeam\n"
        "factory = build_registry().lookup('control', 'BasicTeam')\n"
        "cls = factory.resolve() if hasattr(factory, 'resolve') else factory\n"
        "print(cls is BasicTeam, 'controllers' in sys.modules)\n")
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.split() == ["True", "False"]


@pytest.mark.skipif(importlib.util.find_spec("wheel") is None,
                    reason="building a wheel needs the 'wheel' package")
def test_a_wheel_holds_only_tbsim(tmp_path):
    src = tmp_path / "src"
    for name in ("tbsim", "controllers", "descriptions"):
        shutil.copytree(ROOT / name, src / name,
                        ignore=shutil.ignore_patterns("__pycache__", "*.so", "*.pyd", "dsc_parser.pickle"))
    for name in ("setup.cfg", "pyproject.toml", "README.md", "LICENSE",
                 "COPYRIGHT_TeamBots.txt", "setup.py"):
        if (ROOT / name).exists():
            shutil.copy(ROOT / name, src / name)
    proc = subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation",
                           "-q", "-w", str(tmp_path / "dist"), str(src)], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    (wheel,) = (tmp_path / "dist").glob("tbsim-*.whl")
    names = zipfile.ZipFile(wheel).namelist()
    tops = {n.split("/")[0] for n in names}
    assert tops == {"tbsim", next(t for t in tops if t.endswith(".dist-info"))}
    assert "tbsim/controllers/soccer/basicteam.py" in names
    assert "tbsim/descriptions/robocup.dsc" in names
    assert "tbsim/dsc/dsc_parser.pickle" in names  # lark's tables, written by the build
    cc = (sysconfig.get_config_var("CC") or "").split()
    if cc and shutil.which(cc[0]) and os.path.isfile(os.path.join(sysconfig.get_paths()["include"], "Python.h")):
        # built at install time, from C sources that the wheel does not carry
        assert f"tbsim/jmath/_cfdlibm{sysconfig.get_config_var('EXT_SUFFIX')}" in names
        assert not [n for n in names if n.endswith(".c")]
    # every compiled module's source goes too: it is the pure-Python twin (TBSIM_PURE_PYTHON)
    assert "tbsim/geometry/vec2.py" in names and "tbsim/controllers/clay/node.py" in names
