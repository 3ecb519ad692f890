"""`tbsim run --record out.gif|out.mp4 [--fps F] [--every K]` and `--frames DIR`."""

from __future__ import annotations

import os
import sys

import pytest

from tbsim.cli import main
from tbsim.render.record import frame_count

PIL = pytest.importorskip("PIL")
from PIL import Image, ImageSequence  # noqa: E402


def gif_frames(path):
    im = Image.open(path)
    frames = [(f.info.get("duration"), f.convert("RGB")) for f in ImageSequence.Iterator(im)]
    return im, frames


def test_frame_count_rule():
    assert frame_count(41, 1) == 42  # step 0 and every step
    assert frame_count(41, 5) == 10  # 0, 5, ..., 40, and the last step 41
    assert frame_count(40, 5) == 9  # 0, 5, ..., 40 (the last step is already one)
    assert frame_count(12001, 10) == 1202  # a whole stock game


@pytest.mark.parametrize("every", [1, 4])
def test_gif_has_the_expected_frames_size_and_real_time_delays(tmp_path, small_scene, capsys, every):
    out = tmp_path / "game.gif"
    # timeout 2000 ms at 50 ms steps: 41 steps (spec §3.4)
    assert main(["run", small_scene(timeout=2000), "--record", str(out), "--every", str(every)]) == 0
    assert "trial 1:" in capsys.readouterr().out  # the usual result is still printed
    im, frames = gif_frames(out)
    assert im.size == (640, 376)
    assert len(frames) == frame_count(41, every)
    assert im.info.get("loop") == 0
    # real time by default: one frame per `every` steps of 50 ms
    assert [d for d, _ in frames[:-1]] == [50 * every] * (len(frames) - 1)


def test_gif_frames_show_the_game_moving(tmp_path, small_scene):
    out = tmp_path / "game.gif"
    assert main(["run", small_scene(timeout=2000), "--record", str(out), "--every", "10",
                 "--quiet"]) == 0
    _, frames = gif_frames(out)
    first, last = frames[0][1], frames[-1][1]
    assert first.getpixel((320, 188)) == (0xF0, 0xB0, 0x00)  # the ball on the centre spot
    assert first.tobytes() != last.tobytes()
    # frames decode to full pictures (delta frames are composed correctly)
    assert last.getpixel((5, 5)) == (0x00, 0x90, 0x00)


def test_gif_fps_sets_the_delay(tmp_path, small_scene):
    out = tmp_path / "fast.gif"
    assert main(["run", small_scene(timeout=500), "--record", str(out), "--fps", "25",
                 "--quiet"]) == 0
    _, frames = gif_frames(out)
    assert len(frames) == frame_count(11, 1)
    assert {d for d, _ in frames[:-1]} == {40}


def test_multiple_trials_go_into_one_recording(tmp_path, small_scene):
    out = tmp_path / "trials.gif"
    assert main(["run", small_scene(timeout=500), "--trials", "2", "--record", str(out),
                 "--quiet"]) == 0
    _, frames = gif_frames(out)
    # trial 1 has 11 steps, trial 2 one fewer (spec §3.4)
    assert len(frames) == frame_count(11, 1) + frame_count(10, 1)


def test_mp4_recording(tmp_path, small_scene):
    iio = pytest.importorskip("imageio.v2")
    pytest.importorskip("imageio_ffmpeg")
    out = tmp_path / "game.mp4"
    assert main(["run", small_scene(timeout=1000), "--record", str(out), "--every", "2",
                 "--quiet"]) == 0
    reader = iio.get_reader(str(out))
    meta = reader.get_meta_data()
    n = sum(1 for _ in reader)
    reader.close()
    assert n == frame_count(21, 2)
    assert meta["fps"] == pytest.approx(10.0)
    assert meta["size"] == (640, 376)


def test_mp4_without_imageio_names_the_extra(tmp_path, small_scene, monkeypatch, capsys):
    monkeypatch.setitem(sys.modules, "imageio", None)
    monkeypatch.setitem(sys.modules, "imageio.v2", None)
    out = tmp_path / "game.mp4"
    assert main(["run", small_scene(timeout=500), "--record", str(out)]) == 2
    err = capsys.readouterr().err
    assert "tbsim[video]" in err and "imageio" in err
    assert not out.exists()


@pytest.mark.parametrize("argv, message", [
    (["--record", "out.avi"], "must end in .html, .gif or .mp4"),
    (["--record", "out.gif", "--fps", "0"], "frame rate must be positive"),
    (["--fps", "10"], "--fps applies to --record only"),
    (["--record", "out.gif", "--gui"], "choose one of"),
    (["--every", "0", "--record", "out.gif"], "at least 1 step"),
])
def test_bad_recording_options_are_user_errors(tmp_path, small_scene, capsys, monkeypatch, argv,
                                               message):
    monkeypatch.chdir(tmp_path)
    assert main(["run", small_scene(timeout=500), *argv]) == 2
    assert message in capsys.readouterr().err


def test_svg_frames_still_work(tmp_path, small_scene):
    d = tmp_path / "frames"
    assert main(["run", small_scene(timeout=500), "--frames", str(d), "--every", "5", "--quiet"]) == 0
    names = sorted(os.listdir(d))
    assert names[0] == "frame-t01-000000.svg" and "frame-t01-000010.svg" in names
