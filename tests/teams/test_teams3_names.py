"""Issue 23, item 4: a bare class name two domains provide is never resolved silently.

The stock ForageAAAI97 file names its team ``forage``; copied outside a folder named
``ForageAAAI97`` it used to run the Forage domain's forager without a word.
"""

from __future__ import annotations

import logging
import shutil
from pathlib import Path

import pytest

from tbsim import dsc
from tbsim.cli import main
from tbsim.controllers.forage.aaai97 import ForageAAAI97
from tbsim.controllers.forage.forage import Forage
from tbsim.kernel import Kernel
from tbsim.kernel.names import scene_name_warnings
from tbsim.plugins import build_registry, make_plugin_manager

DATA = Path(__file__).parent / "data"
ROBOCUP = Path(__file__).resolve().parents[2] / "descriptions" / "robocup.dsc"


@pytest.fixture
def stray_copy(tmp_path):
    """ForageAAAI97's stock file in a folder that names no domain."""
    folder = tmp_path / "elsewhere"
    folder.mkdir()
    return Path(shutil.copy(DATA / "ForageAAAI97" / "forage.dsc", folder / "forage.dsc"))


def _registry():
    return build_registry(make_plugin_manager())


def test_the_loader_warns_at_the_line_which_forager_it_chose_and_why(stray_copy, caplog):
    with caplog.at_level(logging.WARNING, logger="tbsim.kernel.loader"):
        kernel = Kernel(dsc.load(str(stray_copy)), timeout=100)
        kernel.start_trial()
    assert type(kernel.world.controllers[0]) is Forage
    messages = [r.getMessage() for r in caplog.records]
    assert len(messages) == 2  # one per robot line
    assert messages[0].startswith(f"{stray_copy}:91:2: warning: bare control-system name 'forage'")
    assert "Forage.forage or ForageAAAI97.forage; chose Forage.forage" in messages[0]
    assert "folder 'elsewhere'" in messages[0]


def test_no_warning_where_the_folder_or_the_robot_type_decides(caplog):
    with caplog.at_level(logging.WARNING, logger="tbsim.kernel.loader"):
        for path in (DATA / "ForageAAAI97" / "forage.dsc", DATA / "Forage" / "forage.dsc"):
            kernel = Kernel(dsc.load(str(path)), timeout=100)
            kernel.start_trial()
            want = ForageAAAI97 if path.parent.name == "ForageAAAI97" else Forage
            assert type(kernel.world.controllers[0]) is want
    assert not caplog.records
    registry = _registry()
    assert scene_name_warnings(dsc.load(str(ROBOCUP)), registry) == []  # Walls.SchemaDemo does not fit


def test_a_qualified_name_always_works_without_a_warning(stray_copy):
    text = stray_copy.read_text(encoding="latin-1").replace("\tforage 0", "\tForageAAAI97.forage 0")
    stray_copy.write_text(text, encoding="latin-1")
    scene = dsc.load(str(stray_copy))
    assert scene_name_warnings(scene, _registry()) == []
    kernel = Kernel(scene, timeout=100)
    kernel.start_trial()
    assert type(kernel.world.controllers[1]) is ForageAAAI97


def test_check_lists_the_warning_and_strict_makes_it_an_error(stray_copy, capsys):
    assert main(["check", str(stray_copy)]) == 0
    out = capsys.readouterr().out
    assert "ok (29 entities, 2 warnings)" in out
    assert f"{stray_copy}:94:2: warning: bare control-system name 'forage'" in out
    assert main(["check", "--strict", str(stray_copy)]) == 2
    assert f"{stray_copy}:91:2: error: bare control-system name 'forage'" in capsys.readouterr().out


def test_run_strict_refuses_the_guess(stray_copy, capsys):
    assert main(["run", "--strict", str(stray_copy), "--timeout", "100"]) == 2
    err = capsys.readouterr().err
    assert f"{stray_copy}:91:2: error: bare control-system name 'forage'" in err
    assert "Traceback" not in err
