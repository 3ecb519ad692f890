"""Kernel facts (spec §2.8, §3.2–3.6, fidelity checklist 1–3, 16, 21)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from tbsim import dsc
from tbsim.errors import TbsimError
from tbsim.kernel import DONE, OK, ControlSystem, ControllerError, Kernel
from tbsim.plugins import build_registry, hookimpl, make_plugin_manager

ROOT = Path(__file__).resolve().parents[2]
STOCK = ROOT / "descriptions" / "robocup.dsc"

IDLE = """seed 3
timeout {timeout}
timestep {step}
trials {trials}
object EDU.gatech.cc.is.simulation.SocFieldSmallSim 0 0 0 0 x009000 x000000 0
object EDU.gatech.cc.is.simulation.GolfBallNoiseSim 0 0 0 0.02 xF0B000 x000000 3
robot EDU.gatech.cc.is.abstractrobot.SocSmallSim {west} -0.5 0 0 xEAEA00 xFFFFFF 1
robot EDU.gatech.cc.is.abstractrobot.SocSmallSim {east} 0.5 0 0 xFF0000 x0000FF 2
"""


def scene(timeout=1000, step=100, trials=1, west="ControlSystemSS", east="ControlSystemSS"):
    return dsc.parse_text(IDLE.format(timeout=timeout, step=step, trials=trials, west=west, east=east), "idle.dsc")


class Recorder(ControlSystem):
    """Records its lifecycle and seeds in a class-level log."""

    log: list = []
    done_at: int | None = None

    def init(self):
        self.log.append(("init", self.robot.id, self.seed))

    def configure(self):
        self.log.append(("configure", self.robot.id, self.robot.get_time()))

    def trial_start(self):
        self.log.append(("trial_start", self.robot.id))

    def step(self):
        t = self.robot.get_time()
        if self.done_at is not None and t >= self.done_at:
            return DONE
        return OK

    def trial_end(self):
        self.log.append(("trial_end", self.robot.id))

    def quit(self):
        self.log.append(("quit", self.robot.id))


class Boom(ControlSystem):
    def step(self):
        if self.robot.get_time() >= 100:
            raise ZeroDivisionError("team bug")
        return OK


class Plugin:
    @hookimpl
    def tbsim_register(self, register):
        register("control", "Recorder", Recorder)
        register("control", "Boom", Boom)


def registry():
    return build_registry(make_plugin_manager(extra_plugins=[Plugin()], autoload=False))


def test_step_count_is_ceil_timeout_over_timestep_plus_one():
    # the end test comes before time advances: steps at t = 0, Δ, 2Δ, ... until t >= timeout
    # (600,000 ms at 50 ms is 12,001 steps; tests/teams plays that whole game)
    for timeout, step, expected in ((1000, 50, 21), (1025, 50, 22), (1000, 100, 11), (1, 100, 2)):
        result = Kernel(scene(timeout=timeout, step=step)).run()
        assert result.trials[0].steps == expected, (timeout, step)
        assert result.trials[0].sim_time_ms == (expected - 1) * step


def test_stepping_in_slices_reports_the_last_step_time():
    k = Kernel(dsc.load(str(STOCK)), timeout=600000)
    k.start_trial()
    k.run_trial(max_steps=5)
    assert k.steps == 5 and k.sim_time == 200  # the fifth step ran at t = 200
    k.run_trial(max_steps=1)
    assert k.steps == 6 and k.sim_time == 250


def test_later_trials_have_one_step_fewer_and_seeds_continue():
    k = Kernel(scene(timeout=1000, step=100, trials=3))
    result = k.run()
    assert [t.steps for t in result.trials] == [11, 10, 10]
    assert [t.sim_time_ms for t in result.trials] == [1000, 1000, 1000]


def test_ids_and_seeds_in_file_order_two_per_robot():
    Recorder.log = []
    k = Kernel(scene(west="Recorder", east="Recorder", trials=2, timeout=100), registry=registry())
    k.start_trial()
    world = k.world
    assert [o.id for o in world.objects] == [0, 1, 2, 3]
    assert [o.seed for o in world.objects] == [3, 4, 5, 7]  # field 3, ball 4, robots 5 and 7
    assert [e for e in Recorder.log if e[0] == "init"] == [("init", 2, 6), ("init", 3, 8)]
    # configure runs after the load-time zero step: the robots' clocks are still 0
    assert [e for e in Recorder.log if e[0] == "configure"] == [("configure", 2, 0), ("configure", 3, 0)]


def test_stock_ball_gets_seed_plus_five_and_trial_two_continues_the_counter():
    k = Kernel(dsc.load(str(STOCK)), trials=2, timeout=100)
    k.start_trial()
    assert k.world.ball.seed == 8
    k.run_trial()
    k.end_trial()
    k.start_trial()
    assert k.world.ball.seed == 34  # 26 seeds per load: trial 2 hands out 29-54


def test_lifecycle_order_and_reload_per_trial():
    Recorder.log = []
    Kernel(scene(west="Recorder", east="Recorder", trials=2, timeout=200), registry=registry()).run()
    kinds = [e[0] for e in Recorder.log]
    assert kinds == ["init", "init", "configure", "configure", "trial_start", "trial_start",
                     "trial_end", "trial_end",
                     "init", "init", "configure", "configure", "trial_start", "trial_start",
                     "trial_end", "trial_end", "quit", "quit"]


def test_trial_ends_early_when_every_control_system_is_done():
    Recorder.done_at = 300
    try:
        result = Kernel(scene(west="Recorder", east="Recorder", timeout=10000), registry=registry()).run()
    finally:
        Recorder.done_at = None
    assert result.trials[0].steps == 4  # t = 0, 100, 200, 300 (the DONE step's physics still runs)


def test_no_control_systems_ends_after_one_step():
    text = "timeout 1000\nobject EDU.gatech.cc.is.simulation.SocFieldSmallSim 0 0 0 0 x009000 x000000 0\n"
    assert Kernel(dsc.parse_text(text, "empty.dsc")).run().trials[0].steps == 1


def test_zero_or_negative_timestep_is_an_error_not_an_endless_loop():
    for step in (0, -50):
        with pytest.raises(TbsimError, match="timestep"):
            Kernel(scene(step=step))


def test_no_timeout_is_an_error_for_a_headless_run():
    with pytest.raises(TbsimError, match="timeout -1: a timeout that is not positive") as err:
        Kernel(scene(timeout=-1)).run()
    assert (err.value.pos.line, err.value.pos.col) == (2, 1)  # the timeout statement


def test_unknown_class_is_reported_at_its_position_with_suggestions():
    s = scene(west="SchemaDemoo")
    with pytest.raises(TbsimError) as err:
        Kernel(s).run()
    # the message always echoes 'SchemaDemoo', so the suggestion is pinned by its own words
    assert (err.value.pos.line, err.value.pos.col) == (7, 50)
    assert "did you mean 'SchemaDemo'" in err.value.message


def test_controller_exception_names_robot_controller_and_step():
    with pytest.raises(ControllerError) as err:
        Kernel(scene(west="Boom", timeout=1000), registry=registry()).run()
    msg = err.value.format()
    assert "Boom" in msg and "robot 2" in msg and "step 1" in msg and "ZeroDivisionError" in msg
    assert "team bug" in msg and "control system's own code" in msg
    assert err.value.exit_status == 1


def test_soccer_robots_need_a_ball():
    text = IDLE.replace("object EDU.gatech.cc.is.simulation.GolfBallNoiseSim 0 0 0 0.02 xF0B000 x000000 3\n", "")
    s = dsc.parse_text(text.format(timeout=100, step=50, trials=1, west="ControlSystemSS", east="ControlSystemSS"), "noball.dsc")
    with pytest.raises(TbsimError, match="ball"):
        Kernel(s).run()


def test_same_seed_gives_byte_identical_json_in_separate_processes():
    cmd = [sys.executable, "-P", "-m", "tbsim", "run", str(STOCK), "--json", "--timeout", "30000"]
    a = subprocess.run(cmd, capture_output=True, cwd=ROOT, check=True).stdout
    b = subprocess.run(cmd, capture_output=True, cwd=ROOT, check=True).stdout
    assert a == b and b"\"steps\": 601" in a


def test_controller_error_exit_status_via_cli(tmp_path):
    (tmp_path / "Crash.py").write_text(
        "from tbsim.kernel.control import ControlSystem\n"
        "class Crash(ControlSystem):\n"
        "    def step(self):\n"
        "        return 1 / 0\n"
    )
    text = IDLE.format(timeout=100, step=50, trials=1, west="Crash", east="ControlSystemSS")
    path = tmp_path / "crash.dsc"
    path.write_text(text)
    proc = subprocess.run(
        [sys.executable, "-P", "-m", "tbsim", "run", str(path), "--path", str(tmp_path)],
        capture_output=True, text=True, cwd=ROOT,
    )
    assert proc.returncode == 1
    assert "Crash" in proc.stderr and "robot 2" in proc.stderr and "return 1 / 0" in proc.stderr
