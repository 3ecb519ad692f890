"""The Tk viewer on a virtual display (Xvfb): driven through its own methods, and by X key events
with xdotool. Skipped where tkinter, Xvfb, xdotool or ImageMagick is missing (a failure under
``TBSIM_REQUIRE_ALL=1``).

Pacing is checked against a fake clock handed to the viewer's Playback, with the viewer's own
``tick`` called by the test: no assertion depends on how fast this machine is."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest

from tbsim.errors import TbsimError

REPO = Path(__file__).resolve().parents[2]


def pump(root, seconds: float) -> None:
    """Run Tk's event loop for ``seconds`` of wall time (as mainloop would)."""
    import _tkinter

    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        if not root.tk.dooneevent(_tkinter.DONT_WAIT):
            time.sleep(0.002)


class FakeClock:
    """Wall time that moves only when told to, plus a fixed cost per reading (as in test_playback)."""

    def __init__(self, per_read: float = 0.0) -> None:
        self.t = 100.0
        self.per_read = per_read

    def __call__(self) -> float:
        self.t += self.per_read
        return self.t


@pytest.fixture
def viewer_for(xdisplay):
    """``viewer_for(path, *cli_options, speed="1", clock=None)`` -> a Viewer with dialogs off (its
    Playback on ``clock`` when given); closed afterwards."""
    from tbsim.cli import build_parser
    from tbsim.commands.view import kernel_factory
    from tbsim.render.playback import Playback, parse_speed
    from tbsim.render.tk import Viewer, open_root

    made = []

    def make(path: str, *options: str, speed: str = "1", clock=None):
        args = build_parser().parse_args(["view", path, *options])
        pb = Playback(kernel_factory(args), speed=parse_speed(speed), clock=clock or time.monotonic)
        v = Viewer(pb, root=open_root(), dialogs=False, size=(640, 376),
                   open_scene=lambda p: kernel_factory(args, p))
        made.append(v)
        pump(v.root, 0.2)
        return v

    yield make
    for v in made:
        v.close()


def items(v, kind: str) -> int:
    return sum(1 for i in v.canvas.find_all() if v.canvas.type(i) == kind)


def test_opens_paused_and_draws_the_scene(viewer_for, small_scene):
    v = viewer_for(small_scene())
    assert not v.playback.running and v.playback.kernel.steps == 0
    assert items(v, "polygon") == 4 * 4  # four robots in quarters
    assert items(v, "oval") >= 3  # centre circle (two strokes) and the ball
    assert "paused" in v.status.get() and "West 0 : 0 East" in v.status.get()
    assert v.run_button.cget("text") == "Start"


def test_start_runs_in_real_time_and_pause_stops(viewer_for, small_scene):
    clock = FakeClock()
    v = viewer_for(small_scene(timeout=100000), clock=clock)
    v.start()
    assert v.run_button.cget("text") == "Pause"
    ran = []
    for _ in range(4):  # one fake wall second in quarters: ×1 at 50 ms steps is 20 steps a second
        clock.t += 0.25  # (exact in binary, so no step is lost to rounding)
        ran.append(v.tick())
    assert ran == [5] * 4 and v.playback.kernel.steps == 20
    v.pause()
    clock.t += 5.0
    assert v.tick() == 0 and v.playback.kernel.steps == 20
    assert "paused" in v.status.get() and "step 20" in v.status.get()


def test_single_step_and_restart(viewer_for, small_scene):
    v = viewer_for(small_scene())
    assert v.step() == 1 and v.step() == 1
    assert v.playback.kernel.steps == 2
    assert "step 2" in v.status.get()
    v.restart()
    assert v.playback.kernel.steps == 0 and not v.playback.running


def test_fastest_runs_one_budgeted_slice_per_tick_and_redraws(viewer_for, small_scene):
    """"Fastest" must hand the event loop back: each tick stops once STEP_BUDGET_S of (fake) wall
    time is spent, redraws, and re-arms itself after Tk's idle work (repaint, input)."""
    from tbsim.render.tk import STEP_BUDGET_S

    clock = FakeClock(per_read=0.004)  # every clock reading costs 4 ms: 10 steps fill 40 ms
    v = viewer_for(small_scene(timeout=10**9), speed="max", clock=clock)  # it must not end
    assert STEP_BUDGET_S == 0.040
    v.start()
    frames = v.frames_drawn
    assert [v.tick() for _ in range(3)] == [10, 10, 10]
    assert v.playback.running and v.playback.kernel.steps == 30
    assert v.frames_drawn == frames + 3
    assert v._after is not None  # the next slice is scheduled, not run inline


def test_view_toggles_add_labels_and_trails(viewer_for, small_scene):
    v = viewer_for(small_scene())
    for _ in range(5):
        v.step()
    texts_before = items(v, "text")
    v.set_flag("robot_ids", True)
    assert items(v, "text") == texts_before + 4
    v.set_flag("robot_state", True)
    assert items(v, "text") == texts_before + 8
    lines_before = items(v, "line")
    v.set_flag("robot_trails", True)
    assert items(v, "line") == lines_before + 4  # one polyline per robot
    v.set_flag("robot_ids", False)
    assert items(v, "text") == texts_before + 4


def test_view_flags_start_from_the_directives(viewer_for, small_scene):
    v = viewer_for(small_scene(extra="view_robot_state on"))
    assert v.flags().robot_state and not v.flags().robot_ids


def test_speed_control(viewer_for, small_scene):
    v = viewer_for(small_scene())
    v.set_speed(4.0)
    assert v.playback.speed == 4.0 and v.speed_var.get() == "×4"
    v.speed_var.set("fastest")
    v._speed_chosen()
    assert v.playback.speed is None


def test_a_controller_error_is_shown_not_raised(viewer_for, small_scene, broken_team):
    clock = FakeClock()  # frozen: one "fastest" tick runs until something stops it
    v = viewer_for(small_scene(east="Broken"), "--path", broken_team(step=3), speed="max", clock=clock)
    v.start()
    assert v.tick() == 2  # steps 1 and 2 ran; the robots' third step raised
    assert v.playback.error is not None and not v.playback.running
    assert "deliberate failure" in v.status.get()
    assert str(v.run_button.cget("state")) == "disabled"
    v.restart()
    assert v.playback.error is None and str(v.run_button.cget("state")) == "normal"


def test_file_open(viewer_for, small_scene, tmp_path):
    v = viewer_for(small_scene())
    v.step()
    bad = tmp_path / "bad.dsc"
    bad.write_text("bounds 1 2 3\n")
    assert not v.open_path(str(bad))
    assert "error" in v.status.get() and v.playback.kernel.steps == 1  # the old scene stays
    assert v.open_path(small_scene(timeout=700, name="second.dsc"))
    assert v.playback.kernel.timeout == 700 and v.playback.kernel.steps == 0
    assert "second.dsc" in v.root.title()


def test_the_run_plays_to_the_end(viewer_for, small_scene):
    v = viewer_for(small_scene(timeout=500), speed="max", clock=FakeClock())
    v.start()
    assert v.tick() == 11  # 500/50 + 1 steps (spec §3.4), then the run stops by itself
    assert v.playback.finished and not v.playback.running
    assert "finished" in v.status.get() and "t = 0.50 s" in v.status.get()


@pytest.mark.skipif(shutil.which("xdotool") is None, reason="xdotool is not installed")
def test_keys_drive_the_window(viewer_for, small_scene):
    v = viewer_for(small_scene(timeout=100000))
    v.root.focus_force()
    pump(v.root, 0.3)
    wid = v.root.winfo_id()
    frame = v.root.wm_frame()
    target = str(int(frame, 16)) if frame else str(wid)

    def key(k):
        subprocess.run(["xdotool", "key", "--window", target, k], check=True, timeout=10)
        pump(v.root, 0.3)

    key("s")
    assert v.playback.kernel.steps == 1
    key("space")
    assert v.playback.running
    key("space")
    assert not v.playback.running
    key("i")
    assert v.flags().robot_ids


@pytest.mark.skipif(shutil.which("import") is None, reason="ImageMagick's import is not installed")
def test_screenshot_shows_the_field(viewer_for, small_scene, tmp_path):
    PIL = pytest.importorskip("PIL.Image")
    v = viewer_for(small_scene())
    pump(v.root, 0.3)
    shot = tmp_path / "window.png"
    subprocess.run(["import", "-window", str(v.canvas.winfo_id()), str(shot)], check=True, timeout=30)
    im = PIL.open(shot).convert("RGB")
    assert im.size == (640, 376)
    assert im.getpixel((320, 188)) == (0xF0, 0xB0, 0x00)  # the ball on the centre spot
    assert im.getpixel((200, 300)) == (0x00, 0x90, 0x00)  # the green background


def test_cli_view_closes_on_ctrl_q(xdisplay, small_scene):
    if shutil.which("xdotool") is None:
        pytest.skip("xdotool is not installed")
    env = dict(os.environ, PYTHONPATH=str(REPO))
    proc = subprocess.Popen([sys.executable, "-P", "-m", "tbsim", "view", small_scene(), "--start"],
                            env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        windows: list[str] = []
        deadline = time.monotonic() + 20
        while not windows and time.monotonic() < deadline and proc.poll() is None:
            time.sleep(0.2)
            windows = subprocess.run(["xdotool", "search", "--class", "tbsim"], capture_output=True,
                                     text=True).stdout.split()
        assert windows, "the window appeared"
        time.sleep(0.5)
        for w in windows:
            subprocess.run(["xdotool", "key", "--window", w, "ctrl+q"], timeout=10)
        out, err = proc.communicate(timeout=20)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert proc.returncode == 0, err


@pytest.mark.parametrize("command", [["view"], ["run", "--gui"]])
def test_no_display_is_a_clear_error(small_scene, command):
    env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
    env["PYTHONPATH"] = str(REPO)
    argv = [sys.executable, "-P", "-m", "tbsim", command[0], small_scene(), *command[1:]]
    res = subprocess.run(argv, env=env, capture_output=True, text=True, timeout=60)
    assert res.returncode == 2
    assert "cannot open the viewer window" in res.stderr
    assert "Traceback" not in res.stderr


def test_missing_tkinter_is_a_clear_error(monkeypatch):
    from tbsim.render import tk as tkview

    monkeypatch.setitem(sys.modules, "tkinter", None)
    with pytest.raises(TbsimError, match="needs tkinter"):
        tkview.open_root()


def test_the_kernel_never_imports_tkinter():
    code = ("import sys; import tbsim.kernel, tbsim.soccer.robot, tbsim.render, tbsim.render.record, "
            "tbsim.render.playback, tbsim.render.tk, tbsim.commands.view; "
            "print('tkinter' in sys.modules)")
    res = subprocess.run([sys.executable, "-c", code], env=dict(os.environ, PYTHONPATH=str(REPO)),
                         capture_output=True, text=True, timeout=60)
    assert res.stdout.strip() == "False", res.stderr


def test_restart_reads_the_file_again_and_survives_a_broken_edit(viewer_for, small_scene):
    path = small_scene(timeout=2000)
    v = viewer_for(path)
    v.step()
    Path(path).write_text(Path(path).read_text().replace("timeout 2000", "timeout 900"))
    v.restart()
    assert v.playback.kernel.timeout == 900 and v.playback.kernel.steps == 0
    v.step()
    Path(path).write_text("bounds 1 2 3\n")
    v.restart()
    assert "error" in v.status.get()
    assert v.playback.kernel.timeout == 900 and v.playback.kernel.steps == 1  # kept as it was
