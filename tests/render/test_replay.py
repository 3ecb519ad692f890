"""HTML replays: what the page draws is what the objects' draw() produced, and the file stands alone."""

from __future__ import annotations

import base64
import gzip
import json
import re
from pathlib import Path

import pytest

from tbsim import dsc
from tbsim.cli import main
from tbsim.kernel import Kernel
from tbsim.render.canvas import RecordingCanvas
from tbsim.render.record import frame_count
from tbsim.render.replay import ReplayRecorder, frame_primitives

ROBOCUP = "descriptions/robocup.dsc"


def _flat(call: tuple) -> tuple:
    """A RecordingCanvas call as (kind letter, params, coordinates) like frame_primitives gives."""
    kind = call[0]
    if kind == "line":
        return ("l", call[5], call[6]), call[1:5]
    if kind == "circle":
        return ("c", call[3], call[4], call[5]), call[1:3]
    if kind == "polygon":
        return ("p", call[2], call[3]), tuple(v for pt in call[1] for v in pt)
    if kind == "polyline":
        return ("P", call[2], call[3]), tuple(v for pt in call[1] for v in pt)
    if kind == "rect":
        return ("r", call[5], call[6]), call[1:5]
    if kind == "text":
        return ("t", call[3], call[4], call[5]), call[1:3]
    raise AssertionError(kind)


class _PolylineRecorder(RecordingCanvas):
    def polyline(self, points, colour, width=1.0):  # type: ignore[no-untyped-def]
        self.calls.append(("polyline", tuple(points), colour, width))


class TruthRecorder(ReplayRecorder):
    """Also keeps, for every frame, each object's primitives drawn onto a RecordingCanvas."""

    def __init__(self, *a, **kw):  # type: ignore[no-untyped-def]
        super().__init__(*a, **kw)
        self.truth: list[list[list[tuple]]] = []

    def _frame(self) -> None:
        frame = []
        for obj in self.kernel.world.objects:
            c = _PolylineRecorder(self.bounds, self.scale)
            obj.draw(c)
            frame.append(c.calls)
        self.truth.append(frame)
        super()._frame()


def _assert_same_picture(recorder: TruthRecorder, data: dict) -> int:
    checked = 0
    frames_per_trial = [len(t["objects"][0]["lists"]) and len(_cum(t["times"])) for t in data["trials"]]
    n = 0
    for ti, count in enumerate(frames_per_trial):
        for fi in range(count):
            decoded = frame_primitives(data, ti, fi)
            for obj_truth, obj_decoded in zip(recorder.truth[n], decoded):
                assert len(obj_truth) == len(obj_decoded)
                for call, prim in zip(obj_truth, obj_decoded):
                    head, coords = _flat(call)
                    assert prim[:-1] == head
                    assert prim[-1] == pytest.approx(coords, abs=2e-5)
                    checked += 1
            n += 1
    assert n == len(recorder.truth)
    return checked


def _cum(deltas: list[int]) -> list[int]:
    out, s = [], 0
    for d in deltas:
        s += d
        out.append(s)
    return out


def test_every_frame_redraws_what_the_objects_drew(tmp_path):
    scene = dsc.load(ROBOCUP)
    rec = TruthRecorder(Kernel(scene, timeout=4000), str(tmp_path / "g.html"))
    rec.run()
    data = rec.data()
    assert _assert_same_picture(rec, data) > 81 * 50
    # robots are stored as poses of a few templates, not as primitives of every frame
    assert len(data["templates"]) < 200


def test_frames_are_step_zero_every_kth_and_the_last_of_each_trial(tmp_path):
    scene = dsc.load(ROBOCUP)
    rec = ReplayRecorder(Kernel(scene, timeout=1025, trials=2), str(tmp_path / "g.html"), every=7)
    result = rec.run()
    data = rec.data()
    assert len(data["trials"]) == 2
    for trial, recorded in zip(result.trials, data["trials"]):
        steps = _cum(recorded["steps"])
        assert len(steps) == frame_count(trial.steps, 7)
        assert steps[0] == 0 and steps[-1] == trial.steps
        assert all(s % 7 == 0 for s in steps[1:-1])


def test_the_same_run_writes_the_same_bytes(tmp_path):
    scene = dsc.load(ROBOCUP)
    paths = [tmp_path / "a.html", tmp_path / "b.html"]
    for p in paths:
        ReplayRecorder(Kernel(scene, timeout=2000), str(p)).run()
    assert paths[0].read_bytes() == paths[1].read_bytes()


def _payload(path) -> dict:  # type: ignore[no-untyped-def]
    text = path.read_text("utf-8")
    b64 = re.search(r'<script type="application/octet-stream" id="replay-data">([^<]*)</script>', text).group(1)
    return json.loads(gzip.decompress(base64.b64decode(b64)))


def test_the_page_is_self_contained(tmp_path):
    out = tmp_path / "g.html"
    assert main(["run", ROBOCUP, "--timeout", "1000", "--record", str(out), "--quiet"]) == 0
    text = out.read_text("utf-8")
    assert "default-src 'none'" in text  # the page may load nothing at all
    assert not re.search(r"(?i)\b(src|href)\s*=", text)
    assert not re.search(r"https?://", text)
    data = _payload(out)
    assert data["format"] == "tbsim-replay" and data["file"] == "robocup.dsc" and data["seed"] == 3


def test_learning_scenarios_show_the_episode(tmp_path):
    out = tmp_path / "s.html"
    assert main(["run", "descriptions/shooting.dsc", "--timeout", "3000", "--record", str(out), "--quiet"]) == 0
    data = _payload(out)
    assert any(re.match(r"shooting episode \d+", s) for s in data["strings"])


def test_fps_is_refused_for_html(tmp_path, capsys):
    assert main(["run", ROBOCUP, "--timeout", "1000", "--record", str(tmp_path / "g.html"), "--fps", "5"]) == 2
    assert "--fps applies to GIF and MP4" in capsys.readouterr().err


def test_replay_displays_inline_in_jupyter(tmp_path):
    rec = ReplayRecorder(Kernel(dsc.load(ROBOCUP), timeout=500), str(tmp_path / "g.html"))
    rec.run()
    html = rec.replay()._repr_html_()
    assert html.startswith("<iframe srcdoc=") and "replay-data" in html


FORAGE = Path(__file__).resolve().parents[2].parent / "shared" / "corpus" / "teambots-2.0e" / "Domains" / "Forage" / "forage.dsc"


@pytest.mark.skipif(not FORAGE.is_file(), reason="../shared/corpus is absent")
def test_forage_replays_what_the_robots_drew(tmp_path):
    rec = TruthRecorder(Kernel(dsc.load(str(FORAGE)), timeout=3000), str(tmp_path / "f.html"))
    rec.run()
    data = rec.data()
    assert _assert_same_picture(rec, data) > 0
    # an attractor (no dynamics of its own) that a forager picked up moves with it: it is
    # recorded in every frame from then on, so the picture above stays right
    (trial,) = data["trials"]
    carried = [o for o, obj in zip(trial["objects"], rec.kernel.world.objects)
               if type(obj).__name__ == "AttractorSim" and not o["static"]]
    assert carried and all(len(_cum(o["poses"][0])) == len(_cum(trial["times"])) for o in carried)


def test_a_run_result_displays_its_trials_and_its_replay_inline(tmp_path):
    from tbsim.batch.specs import with_teams

    scene = with_teams(dsc.load(ROBOCUP), "BasicTeam", "BasicTeam")
    plain = Kernel(scene, timeout=5000).run()
    table = plain._repr_html_()
    assert table.startswith("<table>") and "<iframe" not in table
    # BasicTeam v BasicTeam: West scores at 4000 ms (the kick-off goal), 101 steps in 5 s
    assert "<td>1</td><td>1</td><td>0</td><td>4000 1 0</td><td>101</td><td>5 s</td>" in table
    recorded = ReplayRecorder(Kernel(scene, timeout=5000), str(tmp_path / "g.html")).run()
    shown = recorded._repr_html_()
    assert shown.startswith('<iframe srcdoc="') and shown.endswith(table)
    assert recorded.to_json() == plain.to_json()
