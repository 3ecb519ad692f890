"""The plugin system: built-ins registered like plugins, --path loading, safety, entry points."""

from __future__ import annotations

import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from tbsim import dsc
from tbsim.errors import TbsimError
from tbsim.kernel import Kernel
from tbsim.plugins import build_registry, hookimpl, make_plugin_manager

ROOT = Path(__file__).resolve().parents[2]
STOCK = ROOT / "descriptions" / "robocup.dsc"
EXAMPLE = ROOT / "docs" / "examples" / "tbsim-example-team"


def test_builtins_are_registered_through_the_hook_with_their_origin():
    reg = build_registry(make_plugin_manager(autoload=False))
    by_name = {r.name: r for r in reg.entries()}
    ball = by_name["EDU.gatech.cc.is.simulation.GolfBallNoiseSim"]
    assert ball.kind == "object" and ball.origin.startswith("built-in")
    assert by_name["GolfBallNoiseSim"].alias_of == ball.name
    for team in ("GoToBall", "BasicTeam", "SchemaDemo", "AIKHomoG", "Kechze"):
        assert by_name[team].kind == "control"
    assert by_name["EDU.gatech.cc.is.abstractrobot.SocSmallSim"].kind == "robot"


def test_unknown_name_is_an_error_with_suggestions_never_an_import():
    reg = build_registry(make_plugin_manager(autoload=False))
    with pytest.raises(TbsimError) as err:
        reg.resolve("control", "BasicTeem")
    assert "BasicTeem" in err.value.message and "'BasicTeam'" in err.value.message
    for name in ("os.system", "subprocess.Popen", "builtins.eval", "__import__"):
        with pytest.raises(TbsimError):
            reg.resolve("control", name)


def test_wrong_kind_is_a_class_conflict():
    reg = build_registry(make_plugin_manager(autoload=False))
    with pytest.raises(TbsimError, match="class conflict"):
        reg.resolve("control", "EDU.gatech.cc.is.simulation.GolfBallSim")


def _scene_with_team(tmp_path: Path, team: str) -> Path:
    text = STOCK.read_text(encoding="latin-1")
    text = text.replace("AIKHomoG", team, 1)
    path = tmp_path / "scene.dsc"
    path.write_text(text, encoding="latin-1")
    return path


def test_os_system_in_a_robot_line_fails_cleanly(tmp_path):
    path = _scene_with_team(tmp_path, "os.system")
    proc = subprocess.run(
        [sys.executable, "-P", "-m", "tbsim", "run", str(path), "--timeout", "100"],
        capture_output=True, text=True, cwd=ROOT,
    )
    assert proc.returncode == 2
    assert "os.system" in proc.stderr and "Traceback" not in proc.stderr
    assert f"{path}:" in proc.stderr and ": error: " in proc.stderr


def test_path_directory_provides_controllers_like_a_classpath(tmp_path):
    pkg = tmp_path / "teams" / "myteams"
    pkg.mkdir(parents=True)
    (pkg / "__init__.py").write_text("")
    (pkg / "striker.py").write_text(textwrap.dedent("""
        from tbsim.kernel.control import OK, ControlSystem

        class Striker(ControlSystem):
            def step(self):
                r = self.robot
                t = r.get_time()
                r.set_steer_heading(t, r.get_ball(t).t)
                r.set_speed(t, 1.0)
                return OK
    """))
    (tmp_path / "teams" / "Lonely.py").write_text(
        "from tbsim.kernel.control import ControlSystem\nclass Lonely(ControlSystem):\n    pass\n"
    )
    reg = build_registry(make_plugin_manager(autoload=False), paths=[str(tmp_path / "teams")])
    assert reg.resolve("control", "myteams.striker.Striker").__name__ == "Striker"
    assert reg.resolve("control", "Lonely").__name__ == "Lonely"
    with pytest.raises(TbsimError):
        reg.resolve("control", "myteams.striker.Missing")
    with pytest.raises(TbsimError):
        reg.resolve("control", "..etc.passwd")
    path = _scene_with_team(tmp_path, "myteams.striker.Striker")
    result = Kernel(dsc.load(str(path)), registry=reg, timeout=2000).run()
    assert result.trials[0].steps == 41


def test_example_plugin_registered_explicitly_plays_a_game():
    sys.path.insert(0, str(EXAMPLE))
    try:
        import tbsim_example_team.plugin as plugin
    finally:
        sys.path.remove(str(EXAMPLE))
    pm = make_plugin_manager(extra_plugins=[plugin], autoload=False)
    reg = build_registry(pm)
    text = STOCK.read_text(encoding="latin-1").replace("AIKHomoG", "tbsim_example_team.Striker")
    scene = dsc.parse_text(text, "example.dsc")
    result = Kernel(scene, registry=reg, timeout=30000).run()
    assert result.trials[0].steps == 601


@pytest.fixture(scope="module")
def example_installed(tmp_path_factory):
    """Install the example team package (with its entry point) into a private directory."""
    target = tmp_path_factory.mktemp("site")
    proc = subprocess.run(
        [sys.executable, "-m", "pip", "install", "--quiet", "--no-deps",
         "--target", str(target), str(EXAMPLE)],
        capture_output=True, text=True,
    )
    if proc.returncode != 0:
        pytest.skip(f"cannot pip-install the example package here: {proc.stderr[-300:]}")
    return target


def _run_with(site, *args, env_extra=None):
    import os

    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(site), str(ROOT)]))
    env.pop("TBSIM_DISABLE_PLUGIN_AUTOLOAD", None)
    env.update(env_extra or {})
    return subprocess.run([sys.executable, "-P", "-m", "tbsim", *args], capture_output=True, text=True,
                          cwd=ROOT, env=env)


def test_installed_package_is_autoloaded_from_its_entry_point_and_plays(example_installed, tmp_path):
    proc = _run_with(example_installed, "plugins")
    line = next(l for l in proc.stdout.splitlines() if "tbsim_example_team.Striker" in l)
    assert "tbsim-example-team" in line and "entry point" in line
    off = _run_with(example_installed, "plugins", env_extra={"TBSIM_DISABLE_PLUGIN_AUTOLOAD": "1"})
    assert "tbsim_example_team" not in off.stdout
    text = STOCK.read_text(encoding="latin-1").replace("AIKHomoG", "tbsim_example_team.Striker")
    text = text.replace("SchemaDemo", "tbsim_example_team.Goalie")
    (tmp_path / "ex.dsc").write_text(text, encoding="latin-1")
    game = _run_with(example_installed, "run", str(tmp_path / "ex.dsc"), "--timeout", "60000", "--json")
    assert game.returncode == 0, game.stderr
    assert '"steps": 1201' in game.stdout


def test_observer_hooks_fire_in_order():
    seen = []

    class Observer:
        @hookimpl
        def tbsim_scene_loaded(self, scene, kernel):
            seen.append(("loaded", len(scene.entities)))

        @hookimpl
        def tbsim_trial_start(self, kernel, trial):
            seen.append(("start", trial))

        @hookimpl
        def tbsim_step_end(self, kernel):
            seen.append(("step", kernel.sim_time))

        @hookimpl
        def tbsim_trial_end(self, kernel, trial, result):
            seen.append(("end", trial, result.steps))

    pm = make_plugin_manager(extra_plugins=[Observer()], autoload=False)
    Kernel(dsc.load(str(STOCK)), registry=build_registry(pm), plugin_manager=pm, timeout=100).run()
    assert seen == [("loaded", 16), ("start", 0), ("step", 0), ("step", 50), ("step", 100), ("end", 0, 3)]


def test_plugins_command_lists_names_kinds_and_origins():
    proc = subprocess.run([sys.executable, "-P", "-m", "tbsim", "plugins"], capture_output=True, text=True, cwd=ROOT)
    assert proc.returncode == 0
    assert any(line.split()[:2] == ["control", "SchemaDemo"] for line in proc.stdout.splitlines())


def test_check_controller_accepts_a_good_team_and_rejects_a_broken_one():
    from tbsim.controllers.soccer.gotoball import GoToBall
    from tbsim.kernel.control import ControlSystem
    from tbsim.testing import check_controller

    report = check_controller(GoToBall, timeout=2000)
    assert set(report) == {"west", "east", "self"} and report["west"]["steps"] == 41

    class BadStatus(ControlSystem):
        def step(self):
            return "fine"

    with pytest.raises(AssertionError, match="not OK, ERROR or DONE"):
        check_controller(BadStatus, timeout=200)
