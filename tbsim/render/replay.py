"""Replays as one self-contained HTML file: ``tbsim run FILE.dsc --record game.html``.

The page is made from what the objects' own ``draw(canvas)`` methods produce, so it looks like the
Tk viewer and the PNG snapshots. Storing every primitive of every frame would be far too big (a
stock game is 12,001 frames), so each frame is recorded as *poses and templates*:

* While the run plays, every frame draws each moving object onto a :class:`_Capture` canvas that
  only appends numbers; objects without dynamics are drawn once per trial.
* Every few hundred frames the captured numbers are *localised* with numpy: each primitive is
  expressed in one of four frames of reference (absolute; relative to the object's position;
  rotated by its steering heading; rotated by its turret heading), whichever repeats most, and
  rounded to 10 µm. A robot's wedges are then the same template in every frame, the ball's score
  line an absolute one, so a frame of an object is a pose plus the id of a list of templates.
* The page embeds the result as gzip-compressed JSON (base64) and redraws it on an HTML canvas
  with the same world-to-pixel mapping as :class:`~tbsim.render.raster.RasterCanvas`; the browser
  decompresses it with ``DecompressionStream``. No network access, no external file.

View toggles (ids, trails, state strings, object info) are drawn by the page from the recorded
poses, numbers, radii, colours and state strings, so they can be switched while watching.
"""

from __future__ import annotations

import base64
import gzip
from array import array
import html
import json
import os
import sys
from importlib import resources
from itertools import chain
from typing import Any

import numpy as np

from tbsim.errors import TbsimError
from tbsim.render.scene import ViewFlags, shown_time

__all__ = ["Replay", "ReplayRecorder", "FORMAT_VERSION"]

#: Version of the embedded data layout (the page checks it).
FORMAT_VERSION = 1
#: Poses are stored as integers of 1 µm / 1 µrad; templates are rounded to 10 µm (a pixel is mm).
POSE_SCALE = 1000000.0
TEMPLATE_DECIMALS = 5
#: Captured frames are localised in chunks of this many, which bounds the memory a recording uses.
CHUNK_FRAMES = 512
#: Frames of reference a primitive may be stored in.
ABSOLUTE, TRANSLATED, ROTATED_STEER, ROTATED_TURRET = 0, 1, 2, 3


class _Capture:
    """A Canvas that records one object's primitives as a structure key and a flat number list."""

    __slots__ = ("bounds", "scale", "sig", "nums")

    def __init__(self, bounds: tuple[float, float, float, float], scale: float) -> None:
        self.bounds = bounds
        self.scale = scale
        self.sig: list[tuple] = []
        self.nums: array = array("d")

    def line(self, x1, y1, x2, y2, colour, width=1.0):  # type: ignore[no-untyped-def]
        self.sig.append(("l", 2, colour, width))
        self.nums.extend((x1, y1, x2, y2))

    def polyline(self, points, colour, width=1.0):  # type: ignore[no-untyped-def]
        n = len(self.nums)
        self.nums.extend(chain.from_iterable(points))
        self.sig.append(("P", (len(self.nums) - n) >> 1, colour, width))

    def circle(self, x, y, r, fill, outline=None):  # type: ignore[no-untyped-def]
        self.sig.append(("c", 1, r, fill, outline))
        self.nums.extend((x, y))

    def polygon(self, points, fill, outline=None):  # type: ignore[no-untyped-def]
        n = len(self.nums)
        self.nums.extend(chain.from_iterable(points))
        self.sig.append(("p", (len(self.nums) - n) >> 1, fill, outline))

    def rect(self, x1, y1, x2, y2, fill, outline=None):  # type: ignore[no-untyped-def]
        self.sig.append(("r", 2, fill, outline))
        self.nums.extend((x1, y1, x2, y2))

    def text(self, x, y, s, colour, size=10.0):  # type: ignore[no-untyped-def]
        self.sig.append(("t", 1, str(s), colour, size))
        self.nums.extend((x, y))


def _angles(obj: Any) -> tuple[float, float]:
    """The headings a drawing may turn with: steering and turret (0 when an object has none)."""
    st = getattr(obj, "st", 0.0)
    turret = getattr(obj, "turret", st)
    try:
        return float(st), float(turret)
    except (TypeError, ValueError):
        return 0.0, 0.0


class _Interner:
    """Ids for templates, template lists and strings, shared by every trial of a recording."""

    def __init__(self) -> None:
        self.templates: list[list] = []
        self._template_ids: dict[tuple, int] = {}
        self.lists: list[list[int]] = []
        self._list_ids: dict[tuple[int, ...], int] = {}
        self.strings: list[str] = []
        self._string_ids: dict[str, int] = {}

    def template(self, key: tuple) -> int:
        i = self._template_ids.get(key)
        if i is None:
            i = self._template_ids[key] = len(self.templates)
            self.templates.append(list(key))
        return i

    def template_list(self, ids: tuple[int, ...]) -> int:
        i = self._list_ids.get(ids)
        if i is None:
            i = self._list_ids[ids] = len(self.lists)
            self.lists.append(list(ids))
        return i

    def string(self, s: str) -> int:
        i = self._string_ids.get(s)
        if i is None:
            i = self._string_ids[s] = len(self.strings)
            self.strings.append(s)
        return i


def _localise(nums: np.ndarray, poses: np.ndarray, frame: int) -> np.ndarray:
    """Points ``nums`` (n × 2k, x/y interleaved) in frame of reference ``frame`` of ``poses``
    (n × 4 quantised x, y, steer, turret), rounded to the template precision."""
    if frame == ABSOLUTE:
        out = nums
    else:
        x = poses[:, 0:1] / POSE_SCALE
        y = poses[:, 1:2] / POSE_SCALE
        dx = nums[:, 0::2] - x
        dy = nums[:, 1::2] - y
        if frame == TRANSLATED:
            lx, ly = dx, dy
        else:
            col = 2 if frame == ROTATED_STEER else 3
            a = poses[:, col:col + 1] / POSE_SCALE
            c, s = np.cos(a), np.sin(a)
            lx = dx * c + dy * s
            ly = dy * c - dx * s
        out = np.empty_like(nums)
        out[:, 0::2] = lx
        out[:, 1::2] = ly
    return np.round(out, TEMPLATE_DECIMALS) + 0.0  # + 0.0 turns -0.0 into 0.0


def _changes(rows: np.ndarray) -> list[int]:
    """Indices of the rows that differ from the row before them (always including row 0)."""
    if len(rows) == 0:
        return []
    differs = np.any(rows[1:] != rows[:-1], axis=1)
    return [0] + (np.nonzero(differs)[0] + 1).tolist()


def _frames_for(kind: str) -> tuple[int, ...]:
    """Frames of reference a primitive kind may use: text and rectangles never rotate."""
    if kind in ("t", "r"):
        return (ABSOLUTE, TRANSLATED)
    return (ABSOLUTE, TRANSLATED, ROTATED_STEER, ROTATED_TURRET)


class _ObjectTrack:
    """One object's frames in one trial: quantised poses, template-list ids and state strings."""

    def __init__(self, obj: Any) -> None:
        self.obj = obj
        self.static = not getattr(obj, "has_dynamics", True)
        self.poses: list[tuple[int, int, int, int]] = []
        self.lists: list[int] = []
        self.states: list[int] = []
        # the chunk being captured: signature id and offset into one number buffer per frame
        self._sigs: list[int] = []
        self._offsets: list[int] = []
        self._buf: array = array("d")
        self._chunk_poses: array = array("q")
        #: for a static object: what its first frame captured, and what would show it moved
        self.first: tuple[int, list[float], tuple[int, ...]] | None = None
        self.key: tuple = ()

    def capture_first(self) -> None:
        """Keep the first frame's capture, to repeat it if the object turns out to move."""
        self.first = (self._sigs[0], list(self._buf[self._offsets[0]:]), tuple(self._chunk_poses[:4]))
        self.key = _static_key(self.obj)

    def repeat_first(self, frames: int) -> None:
        """Record the first frame's capture ``frames`` more times (the frames it stood still)."""
        assert self.first is not None
        sig, nums, pose = self.first
        for _ in range(frames):
            self._offsets.append(len(self._buf))
            self._buf.extend(nums)
            self._chunk_poses.extend(pose)
            self._sigs.append(sig)


def _static_key(obj: Any) -> tuple:
    """What changes when an object without dynamics is moved or changed by another (a forager
    carrying an attractor, a delivered one turning invisible)."""
    return (getattr(obj, "x", None), getattr(obj, "y", None), _angles(obj),
            getattr(obj, "vision_class", None))


class _TrialTrack:
    """Everything recorded of one trial."""

    def __init__(self, world: Any, interner: _Interner) -> None:
        self.objects = [_ObjectTrack(o) for o in world.objects]
        #: the object that draws its own state (the soccer ball's score line)
        self.ball = getattr(world, "ball", None)
        #: what each frame draws: every object in the first frame, then only moving ones
        self.first_plan = [(ot, ot.obj) for ot in self.objects]
        self.plan = [(ot, ot.obj) for ot in self.objects if not ot.static]
        #: objects drawn once, watched every frame in case another object moves them
        self.still = [ot for ot in self.objects if ot.static]
        #: objects with a state string, recorded every frame (labels, the page's status line)
        self.stateful = []
        for ot in self.objects:
            state_text = getattr(ot.obj, "state_text", None)
            if state_text is None:
                ot.states = []
            else:
                self.stateful.append((ot, ot.obj, state_text, ot.states))
        self.times: list[int] = []
        self.steps: list[int] = []
        self.interner = interner
        self.signatures: list[tuple] = []
        self._sig_ids: dict[tuple, int] = {}
        self.pending = 0

    def sig_id(self, sig: tuple) -> int:
        i = self._sig_ids.get(sig)
        if i is None:
            i = self._sig_ids[sig] = len(self.signatures)
            self.signatures.append(sig)
        return i


class ReplayRecorder:
    """Run every trial of a kernel headless and write the replay page to ``path``."""

    def __init__(self, kernel: Any, path: str, *, every: int = 1, width: int = 800) -> None:
        self.kernel = kernel
        self.path = path
        self.every = max(1, int(every))
        self.width = int(width)
        settings = kernel.scene.settings
        self.bounds = tuple(float(b) for b in settings.bounds)
        self.scale = (self.bounds[1] - self.bounds[0]) / self.width
        self.interner = _Interner()
        self.trials: list[_TrialTrack] = []
        self._trial: _TrialTrack | None = None
        self._capture = _Capture(self.bounds, self.scale)  # type: ignore[arg-type]
        self._last_recorded = -1
        self.frames = 0

    # -- capturing --------------------------------------------------------------------------
    def _frame(self) -> None:
        k = self.kernel
        track = self._trial
        assert track is not None
        track.times.append(shown_time(k))
        track.steps.append(int(k.steps))
        cap = self._capture
        string_id = self.interner.string
        sig_id = track.sig_id
        S = POSE_SCALE
        first = len(track.times) == 1
        if not first and track.still:
            self._promote_moved(track)
        plan = track.first_plan if first else track.plan
        for ot, obj, state_text, states in track.stateful:
            states.append(string_id(state_text() or ""))
        for ot, obj in plan:
            cap.sig = sig = []
            buf = cap.nums = ot._buf
            ot._offsets.append(len(buf))
            obj.draw(cap)
            st, turret = _angles(obj)
            ot._chunk_poses.extend((round(getattr(obj, "x", 0.0) * S), round(getattr(obj, "y", 0.0) * S),
                                    round(st * S), round(turret * S)))
            ot._sigs.append(sig_id(tuple(sig)))
        if first:
            for ot in track.still:
                ot.capture_first()
        track.pending += 1
        self.frames += 1
        if track.pending >= CHUNK_FRAMES:
            self._flush(track)

    @staticmethod
    def _promote_moved(track: _TrialTrack) -> None:
        """An object without dynamics that something else moved is recorded every frame from
        now on, its earlier frames being its first one repeated."""
        moved = [ot for ot in track.still if _static_key(ot.obj) != ot.key]
        if not moved:
            return
        drawn = len(track.times) - 1  # frames recorded before this one
        for ot in moved:
            ot.repeat_first(drawn - len(ot.lists) - len(ot._sigs))
            ot.static = False
            ot.first = None
            track.still.remove(ot)
            track.plan.append((ot, ot.obj))

    def _flush(self, track: _TrialTrack) -> None:
        """Localise the captured chunk of every object into templates and template lists."""
        interner = self.interner
        for ot in track.objects:
            n = len(ot._sigs)
            if n == 0:
                continue
            sigs = np.asarray(ot._sigs)
            offsets = np.asarray(ot._offsets)
            buf = np.frombuffer(ot._buf, dtype=np.float64)
            poses_all = np.frombuffer(ot._chunk_poses, dtype=np.int64).reshape(n, 4).astype(np.float64)
            list_ids = np.empty(n, dtype=np.int64)
            for sid in np.unique(sigs):
                rows = np.nonzero(sigs == sid)[0]
                sig = track.signatures[int(sid)]
                width = 2 * sum(prim[1] for prim in sig)
                nums = buf[offsets[rows][:, None] + np.arange(width)]
                poses = poses_all[rows]
                slot_ids: list[np.ndarray] = []
                col = 0
                for prim in sig:
                    kind, npts = prim[0], prim[1]
                    cols = slice(col, col + 2 * npts)
                    col += 2 * npts
                    best = None
                    for frame in _frames_for(kind):
                        local = _localise(nums[:, cols], poses, frame)
                        changes = _changes(local)
                        if best is None or len(changes) < len(best[1]):
                            best = (local, changes, frame)
                    local, changes, frame = best  # type: ignore[misc]
                    head = (kind, frame) + tuple(prim[2:])
                    ids = np.empty(len(rows), dtype=np.int64)
                    for start, stop in zip(changes, chain(changes[1:], (len(rows),))):
                        ids[start:stop] = interner.template(head + tuple(local[start].tolist()))
                    slot_ids.append(ids)
                if slot_ids:
                    per_row = np.stack(slot_ids, axis=1)
                    changes = _changes(per_row)
                    for start, stop in zip(changes, chain(changes[1:], (len(rows),))):
                        list_ids[rows[start:stop]] = interner.template_list(
                            tuple(int(v) for v in per_row[start]))
                else:
                    list_ids[rows] = interner.template_list(())
            ot.lists.extend(list_ids.tolist())
            ot.poses.extend(map(tuple, poses_all.astype(np.int64).tolist()))
            del buf
            ot._sigs = []
            ot._offsets = []
            ot._buf = array("d")
            ot._chunk_poses = array("q")
        track.pending = 0

    def _trial_start(self, kernel: Any) -> None:
        self._trial = _TrialTrack(kernel.world, self.interner)
        self.trials.append(self._trial)
        self._last_recorded = 0
        self._frame()

    def _on_step(self, kernel: Any) -> None:
        if kernel.steps % self.every == 0:
            self._frame()
            self._last_recorded = kernel.steps

    def _trial_done(self, kernel: Any) -> None:
        if self._last_recorded != kernel.steps:  # the last step is always recorded
            self._frame()
        assert self._trial is not None
        self._flush(self._trial)

    def run(self) -> Any:
        """Play all trials, recording as they go, write the page; returns the RunResult."""
        k = self.kernel
        if k.timeout <= 0:
            return k.run()  # the kernel's "no timeout" error, before anything is written
        directory = os.path.dirname(os.path.abspath(self.path))
        if not os.path.isdir(directory):
            raise TbsimError(f"--record {self.path}: directory {directory} does not exist")
        ok = False
        try:
            k.run(on_step=self._on_step, on_trial_start=self._trial_start,
                  on_trial_done=self._trial_done)
            ok = True
        finally:
            if self._trial is not None and self._trial.pending:
                self._flush(self._trial)
            replay = self.replay() if self.frames else None
            if replay is not None:
                replay.write(self.path)
                if ok:
                    k.result.replay = replay
            if not ok and self.frames:
                print(f"tbsim: recording stopped at step {k.steps} of trial {k.trial + 1}; "
                      f"{self.path} holds the {self.frames} frames so far", file=sys.stderr)
        return k.result

    # -- output -----------------------------------------------------------------------------
    def data(self) -> dict[str, Any]:
        """The replay as a JSON-ready dict (what the page embeds)."""
        k = self.kernel
        settings = k.scene.settings
        flags = ViewFlags.from_settings(settings)
        trials = []
        for track in self.trials:
            objects = []
            ball = track.ball
            for ot in track.objects:
                obj = ot.obj
                poses = np.asarray(ot.poses, dtype=np.int64).reshape(-1, 4)
                objects.append({
                    "id": int(getattr(obj, "id", len(objects))),
                    "robot": bool(getattr(obj, "is_robot", False)),
                    "num": str(getattr(obj, "num", getattr(obj, "id", ""))),
                    "radius": float(getattr(obj, "radius", 0.0) or 0.0),
                    "bg": int(getattr(obj, "bg", 0) or 0) & 0xFFFFFF,
                    "static": ot.static,
                    "ball": obj is ball,
                    # delta-coded columns: x, y, steer, turret
                    "poses": [_delta(poses[:, c]) for c in range(4)] if len(poses) else [[], [], [], []],
                    "lists": _runs(ot.lists),
                    "states": _runs(ot.states),
                })
            trials.append({"times": _delta(np.asarray(track.times, dtype=np.int64)),
                           "steps": _delta(np.asarray(track.steps, dtype=np.int64)),
                           "objects": objects})
        return {
            "format": "tbsim-replay",
            "version": FORMAT_VERSION,
            "file": os.path.basename(str(k.scene.path)),
            "seed": int(k.seed),
            "timestep": int(k.timestep),
            "every": self.every,
            "bounds": list(self.bounds),
            "width": self.width,
            "background": int(settings.background) & 0xFFFFFF,
            "flags": {"ids": flags.robot_ids, "trails": flags.robot_trails,
                      "state": flags.robot_state, "info": flags.object_info},
            "pose_scale": POSE_SCALE,
            "templates": self.interner.templates,
            "lists": self.interner.lists,
            "strings": self.interner.strings,
            "trials": trials,
        }

    def replay(self) -> "Replay":
        return Replay(self.data())


def _delta(values: np.ndarray) -> list[int]:
    """First value, then differences (small numbers compress well)."""
    if len(values) == 0:
        return []
    return np.diff(values, prepend=0).astype(np.int64).tolist()


def _runs(values: list[int]) -> list[int]:
    """Run-length code: value, count, value, count, ..."""
    out: list[int] = []
    for v in values:
        if out and out[-2] == v:
            out[-1] += 1
        else:
            out += (v, 1)
    return out


class Replay:
    """A recorded run as data; ``write(path)`` saves the page, ``_repr_html_`` shows it in Jupyter."""

    def __init__(self, data: dict[str, Any]) -> None:
        self.data = data

    def payload(self) -> str:
        """The data as base64 of gzip-compressed JSON (deterministic: no time stamp in the gzip)."""
        raw = json.dumps(self.data, separators=(",", ":"), allow_nan=False).encode("utf-8")
        return base64.b64encode(gzip.compress(raw, compresslevel=6, mtime=0)).decode("ascii")

    def to_html(self) -> str:
        """The whole self-contained page."""
        template = resources.files("tbsim.render").joinpath("replay_player.html").read_text("utf-8")
        title = html.escape(f"tbsim replay: {self.data.get('file', '')} (seed {self.data.get('seed')})")
        return template.replace("__TITLE__", title).replace("__PAYLOAD__", self.payload())

    def write(self, path: str) -> None:
        """Write the page atomically (a file on disk is never half-written)."""
        tmp = f"{path}.tmp-{os.getpid()}"
        try:
            with open(tmp, "w", encoding="utf-8") as f:
                f.write(self.to_html())
            os.replace(tmp, path)
        except BaseException:
            if os.path.exists(tmp):
                os.unlink(tmp)
            raise

    def _repr_html_(self) -> str:
        doc = html.escape(self.to_html(), quote=True)
        return (f'<iframe srcdoc="{doc}" style="width:100%;height:560px;border:0" '
                'sandbox="allow-scripts"></iframe>')


def record_replay(kernel: Any, path: str, every: int = 1) -> Any:
    """Run ``kernel`` and write its replay page to ``path``; returns the RunResult."""
    return ReplayRecorder(kernel, path, every=every).run()


def frame_primitives(data: dict[str, Any], trial: int, frame: int) -> list[list[tuple]]:
    """Decode one frame of replay ``data``: per object, its primitives in world coordinates,
    as ``(kind, params..., coordinates)`` tuples. This is what the page draws (for tests and tools)."""
    t = data["trials"][trial]
    scale = float(data["pose_scale"])
    out = []
    for o in t["objects"]:
        fi = 0 if o["static"] else frame
        pose = [float(np.cumsum(o["poses"][c])[fi]) / scale for c in range(4)]
        runs = o["lists"]
        lists = [v for v, n in zip(runs[0::2], runs[1::2]) for _ in range(n)]
        prims = []
        for tid in data["lists"][lists[fi]]:
            tpl = data["templates"][tid]
            kind, ref = tpl[0], tpl[1]
            nparams = {"l": 2, "P": 2, "c": 3, "p": 2, "r": 2, "t": 3}[kind]
            params = tuple(tpl[2:2 + nparams])
            coords = np.asarray(tpl[2 + nparams:], dtype=np.float64)
            lx, ly = coords[0::2], coords[1::2]
            x, y, st, turret = pose
            if ref == ABSOLUTE:
                wx, wy = lx, ly
            else:
                a = 0.0 if ref == TRANSLATED else (st if ref == ROTATED_STEER else turret)
                c, s = np.cos(a), np.sin(a)
                wx = x + lx * c - ly * s
                wy = y + lx * s + ly * c
            pts = np.empty(len(coords))
            pts[0::2], pts[1::2] = wx, wy
            prims.append((kind,) + params + (tuple(pts.tolist()),))
        out.append(prims)
    return out
