"""Saving and loading agents: one ``.npz`` holding weights, coder, RNG and episode state.

Layout (format ``tbsim.learning.agent``, :data:`FORMAT_VERSION`):

* ``format`` / ``format_version`` — identify the file;
* ``meta`` — one JSON string: algorithm, shape, hyperparameters, coder kind and parameters, RNG
  state, episode scalars, diagnostics counters and the caller's ``metadata`` (scenario config, action
  set, tbsim version: the library cannot know these);
* ``weights`` (n_actions, n_weights); ``trace_idx`` / ``trace_val`` (the sparse store, stored units)
  and ``last_features`` (the running episode, empty between episodes);
* ``coder/<name>`` — the coder's learned contents (the IHT's keys and overflow count; a grid has
  none, its offsets are in ``meta``).

Saves are atomic: the file is written to a temporary file in the same directory, flushed and
fsync'ed, then moved over the target with :func:`os.replace`. Loading reads and checks everything
(numpy verifies each member's CRC) and raises :class:`LearningFileError` for a missing, corrupt,
truncated, newer-format or mismatching file. A load followed by continued learning is bit-identical
to an uninterrupted run.
"""

from __future__ import annotations

import json
import os
import tempfile
import zipfile
from collections.abc import Callable
from typing import TYPE_CHECKING, Any

import numpy as np

from tbsim.learning.errors import LearningFileError
from tbsim.learning.grid import GridTileCoder
from tbsim.learning.policy import uniform_of
from tbsim.learning.tiles3 import Tiles3Coder
from tbsim.learning.traces import SparseTraces

if TYPE_CHECKING:  # the agents call this module to save themselves: no runtime import back
    from tbsim.learning.agent_base import Features, LinearAgent

__all__ = [
    "FORMAT_NAME",
    "FORMAT_VERSION",
    "CODER_KINDS",
    "save_agent",
    "load_agent",
    "load_into",
    "read_agent_metadata",
]

FORMAT_NAME = "tbsim.learning.agent"
FORMAT_VERSION = 1

#: coder kind -> class able to rebuild it from a saved file
CODER_KINDS: dict[str, Any] = {GridTileCoder.kind: GridTileCoder, Tiles3Coder.kind: Tiles3Coder}


def _coder_state(features: Features) -> tuple[dict[str, Any], dict[str, np.ndarray]]:
    kind = getattr(features, "kind", None)
    if kind in CODER_KINDS and isinstance(features, CODER_KINDS[kind]):
        return {"kind": kind, "params": features.coder_params()}, features.coder_arrays()
    return {"kind": "custom", "repr": repr(features)[:200]}, {}


def save_agent(agent: LinearAgent, path: str | os.PathLike[str], *,
               metadata: dict[str, Any] | None = None) -> None:
    """Write ``agent`` to ``path`` (used as given; numpy's ``.npz`` suffix is not added).

    ``metadata`` must be JSON-serialisable; it is stored verbatim and can be required to match on
    load (see :func:`load_agent`). A coder that is not one of :data:`CODER_KINDS` is saved as
    ``"custom"``: the file then cannot rebuild it and must be loaded with ``features=``.
    """
    coder_meta, coder_arrays = _coder_state(agent.features)
    idx, stored, scale = agent._traces.get_state()
    bitgen = agent.rng.bit_generator
    meta = {
        "algorithm": agent.algorithm,
        "n_actions": agent.n_actions,
        "n_weights": agent.n_weights,
        "hyperparameters": agent.hyperparameters(),
        "coder": coder_meta,
        "rng": {"bit_generator": type(bitgen).__name__, "state": bitgen.state},
        "learning": {"on": agent._learning, "eval_epsilon": agent._eval_epsilon},
        "episode": {**agent._episode_state(), "trace_scale": scale, "zmin": agent.zmin},
        "stats": {
            "episodes": agent.episodes,
            "steps": agent.steps,
            "last_td_error": agent.last_td_error,
            "zmin_raises": agent.zmin_raises,
        },
        "metadata": metadata if metadata is not None else {},
    }
    try:
        meta_json = json.dumps(meta, allow_nan=True)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"agent metadata is not JSON-serialisable: {exc}") from exc
    last_x = agent._x if agent._x is not None else np.zeros(0, dtype=np.intp)
    arrays = {
        "format": np.array(FORMAT_NAME),
        "format_version": np.array(FORMAT_VERSION, dtype=np.int64),
        "meta": np.array(meta_json),
        "weights": np.ascontiguousarray(agent.weights),
        "trace_idx": idx.astype(np.int64),
        "trace_val": stored,
        "last_features": np.asarray(last_x, dtype=np.int64),
    }
    arrays.update({f"coder/{k}": v for k, v in coder_arrays.items()})
    _atomic_savez(os.fspath(path), arrays)


def _atomic_savez(path: str, arrays: dict[str, np.ndarray]) -> None:
    directory = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(prefix="." + os.path.basename(path) + ".", suffix=".tmp",
                               dir=directory)
    try:
        with os.fdopen(fd, "wb") as fh:
            np.savez(fh, **arrays)
            fh.flush()
            os.fsync(fh.fileno())
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except FileNotFoundError:
            pass
        raise
    try:  # make the rename itself durable (best effort; not every platform allows it)
        dir_fd = os.open(directory, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(dir_fd)
    except OSError:
        pass
    finally:
        os.close(dir_fd)


#: The most bytes the small members of a saved agent (format, version, meta JSON) may declare.
MAX_META_BYTES = 64 << 20
#: Besides the weights, the other arrays (traces, last features, coder contents) may together
#: declare at most this many times the weights' bytes, plus MAX_META_BYTES.
MAX_OTHER_FACTOR = 4


def _headers(p: str) -> dict[str, tuple[tuple[int, ...], np.dtype]]:
    """Each member's declared shape and dtype, read from its .npy header without decompressing
    the data (so an enormous array is refused before it is read)."""
    out: dict[str, tuple[tuple[int, ...], np.dtype]] = {}
    with zipfile.ZipFile(p) as zf:
        for info in zf.infolist():
            if not info.filename.endswith(".npy"):
                continue
            with zf.open(info) as fh:
                version = np.lib.format.read_magic(fh)
                if version == (1, 0):
                    shape, _, dtype = np.lib.format.read_array_header_1_0(fh)
                else:
                    shape, _, dtype = np.lib.format.read_array_header_2_0(fh)
            out[info.filename[: -len(".npy")]] = (tuple(shape), np.dtype(dtype))
    return out


def _nbytes(header: tuple[tuple[int, ...], np.dtype]) -> int:
    shape, dtype = header
    n = 1
    for d in shape:
        n *= int(d)
    return n * dtype.itemsize


def _read(path: str | os.PathLike[str]) -> tuple[dict[str, Any], dict[str, np.ndarray]]:
    """Read and check the container; return (meta, arrays). The small members are read and checked
    first, the arrays' declared sizes next, and only then the arrays themselves."""
    p = os.fspath(path)
    if os.path.isdir(p):
        raise LearningFileError(p, "is a directory, not a saved agent")
    if not os.path.exists(p):
        raise LearningFileError(p, "no such file")
    try:
        if os.path.getsize(p) == 0:
            raise LearningFileError(p, "the file is empty")
        if not zipfile.is_zipfile(p):
            raise LearningFileError(p, "not an .npz file (not a zip archive: corrupt or truncated?)")
        headers = _headers(p)
        small = ("format", "format_version", "meta")
        for name in small:
            if name in headers and _nbytes(headers[name]) > MAX_META_BYTES:
                raise LearningFileError(p, f"member {name!r} is implausibly large")
        with np.load(p, allow_pickle=False) as npz:
            arrays = {name: npz[name] for name in small if name in npz.files}
            meta = _check_head(p, arrays, set(npz.files))
            shape = (meta["n_actions"], meta["n_weights"])
            w_shape, w_dtype = headers.get("weights", ((), np.dtype("O")))
            if w_dtype != np.float64 or w_shape != shape:
                raise LearningFileError(
                    p, f"weights are {w_dtype}{list(w_shape)}, expected float64{list(shape)}"
                    " (checked before reading them)"
                )
            others = sum(_nbytes(h) for name, h in headers.items() if name not in small + ("weights",))
            if others > MAX_OTHER_FACTOR * _nbytes(headers["weights"]) + MAX_META_BYTES:
                raise LearningFileError(p, f"the arrays besides the weights declare {others:,} bytes,"
                                        " far more than a saved agent holds")
            for name in npz.files:
                if name not in arrays:
                    arrays[name] = npz[name]
    except LearningFileError:
        raise
    except (zipfile.BadZipFile, EOFError, ValueError, OSError, KeyError, TypeError) as exc:
        raise LearningFileError(p, f"not a readable .npz file (corrupt or truncated?): {exc}") from exc
    weights = arrays["weights"]
    if weights.dtype != np.float64 or weights.shape != shape:  # the data, as the header said
        raise LearningFileError(
            p, f"weights are {weights.dtype}{list(weights.shape)}, expected float64{list(shape)}"
        )
    bad = int(weights.size - np.count_nonzero(np.isfinite(weights)))
    if bad:
        raise LearningFileError(p, f"{bad:,} of the {weights.size:,} weights are NaN or infinite"
                                " (a diverged run?); refusing to act on them")
    return meta, arrays


def _check_head(p: str, arrays: dict[str, np.ndarray], files: set[str]) -> dict[str, Any]:
    """The format tag, version and metadata of a saved agent, checked."""
    if "format" not in arrays or str(arrays["format"]) != FORMAT_NAME:
        raise LearningFileError(p, f"not a saved tbsim learning agent (no {FORMAT_NAME!r} tag)")
    try:
        version = int(arrays["format_version"])
    except (KeyError, TypeError, ValueError):
        raise LearningFileError(p, "missing or invalid format_version") from None
    if version != FORMAT_VERSION:
        newer = "newer than" if version > FORMAT_VERSION else "different from"
        raise LearningFileError(
            p, f"file format version {version} is {newer} the supported version {FORMAT_VERSION}"
        )
    missing = [k for k in ("meta", "weights", "trace_idx", "trace_val", "last_features")
               if k not in files]
    if missing:
        raise LearningFileError(p, f"incomplete file, missing {', '.join(missing)}")
    try:
        meta = json.loads(str(arrays["meta"]))
        for key in ("algorithm", "n_actions", "n_weights", "hyperparameters", "coder", "rng",
                    "learning", "episode", "stats", "metadata"):
            meta[key]
        if not all(isinstance(meta[k], int) and meta[k] > 0 for k in ("n_actions", "n_weights")):
            raise ValueError("n_actions and n_weights must be positive integers")
    except (ValueError, KeyError, TypeError) as exc:
        raise LearningFileError(p, f"damaged metadata: {exc!r}") from None
    return meta  # type: ignore[no-any-return]


def read_agent_metadata(path: str | os.PathLike[str]) -> dict[str, Any]:
    """The JSON part of a saved agent (algorithm, hyperparameters, coder, caller metadata...)."""
    return _read(path)[0]


def _check_required(p: str, meta: dict[str, Any], require: dict[str, Any] | None) -> None:
    for key, want in (require or {}).items():
        have = meta["metadata"].get(key, "<absent>")
        if have != want:
            raise LearningFileError(p, f"metadata {key!r} is {have!r}, the running config has {want!r}")


def _coder_arrays(arrays: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    return {k[len("coder/"):]: v for k, v in arrays.items() if k.startswith("coder/")}


def _restore(agent: LinearAgent, p: str, meta: dict[str, Any], arrays: dict[str, np.ndarray]) -> None:
    """Copy the file's dynamic state into a compatible agent; everything is checked before the
    agent is touched, so a bad file leaves it unchanged."""
    try:
        rng_meta = meta["rng"]
        bitgen = getattr(np.random, rng_meta["bit_generator"])()
        bitgen.state = rng_meta["state"]
        episode = meta["episode"]
        stats = meta["stats"]
        missing = set(agent._episode_state()) - set(episode)
        if missing:
            raise ValueError(f"episode state lacks {sorted(missing)}")
        traces = SparseTraces()
        traces.signed = agent._traces.signed
        traces.set_state(arrays["trace_idx"], arrays["trace_val"], float(episode["trace_scale"]))
        idx = arrays["trace_idx"]
        if idx.size and (int(idx.min()) < 0 or int(idx.max()) >= agent.n_actions * agent.n_weights):
            raise ValueError("trace index out of range")
        last_x = arrays["last_features"]
        x = last_x.astype(np.intp) if last_x.size else None
        if x is not None and (int(x.min()) < 0 or int(x.max()) >= agent.n_weights):
            raise ValueError("last features out of range")
        if bool(episode["in_episode"]) and x is None:
            raise ValueError("running episode without its last features")
        counters = (float(episode["zmin"]), int(stats["episodes"]), int(stats["steps"]),
                    float(stats["last_td_error"]), int(stats["zmin_raises"]))
        learning_on = bool(meta["learning"]["on"])
        eval_epsilon = float(meta["learning"]["eval_epsilon"])
    except (KeyError, TypeError, ValueError, AttributeError) as exc:
        raise LearningFileError(p, f"damaged agent state: {exc!r}") from None
    agent._restore_episode_state(episode)
    agent._traces = traces
    agent._x = x
    agent.zmin, agent.episodes, agent.steps, agent.last_td_error, agent.zmin_raises = counters
    agent.set_learning(learning_on, epsilon=eval_epsilon)
    agent.weights = arrays["weights"]
    agent.rng = np.random.Generator(bitgen)
    agent._uniform = uniform_of(agent.rng)


def _build_coder(p: str, coder_meta: dict[str, Any], arrays: dict[str, np.ndarray]) -> Any:
    cls = CODER_KINDS.get(coder_meta.get("kind"))
    if cls is None:
        raise LearningFileError(
            p, f"the file's coder is {coder_meta.get('kind')!r}; pass features= to load it"
        )
    try:
        return cls.from_saved(coder_meta["params"], _coder_arrays(arrays))
    except (KeyError, TypeError, ValueError) as exc:
        raise LearningFileError(p, f"damaged coder state: {exc!r}") from None


def _check_coder(p: str, features: Features, coder_meta: dict[str, Any],
                 arrays: dict[str, np.ndarray]) -> bool:
    """A known coder must have the file's parameters, and the file's learned contents must be
    usable; returns True if ``features`` is such a coder (restore its contents afterwards)."""
    kind = getattr(features, "kind", None)
    if kind not in CODER_KINDS or not isinstance(features, CODER_KINDS[kind]):
        return False  # custom features: nothing to compare
    if coder_meta.get("kind") != kind:
        raise LearningFileError(p, f"file coder is {coder_meta.get('kind')!r}, running coder is {kind!r}")
    have = features.coder_params()
    want = coder_meta.get("params", {})
    diff = sorted(k for k in set(have) | set(want) if have.get(k) != want.get(k))
    if diff:
        raise LearningFileError(p, f"coder does not match the running one (differs in {', '.join(diff)})")
    _build_coder(p, coder_meta, arrays)  # validates the contents without touching features
    return True


def rebuild_agent(path: str | os.PathLike[str], features: "Features | None",
                  require: dict[str, Any] | None,
                  agent_class: Callable[[str], type["LinearAgent"]]) -> "LinearAgent":
    """Rebuild a saved agent of the class ``agent_class(algorithm)`` gives (see
    :func:`tbsim.learning.factory.load_agent`, which passes the factory's classes)."""
    p = os.fspath(path)
    meta, arrays = _read(p)
    _check_required(p, meta, require)
    known_coder = False
    if features is None:
        features = _build_coder(p, meta["coder"], arrays)
    else:
        known_coder = _check_coder(p, features, meta["coder"], arrays)
    try:
        cls = agent_class(meta["algorithm"])
        agent = cls(meta["n_actions"], meta["n_weights"], features, **meta["hyperparameters"])
    except (ValueError, TypeError) as exc:
        raise LearningFileError(p, f"cannot rebuild the agent: {exc}") from None
    _restore(agent, p, meta, arrays)
    if known_coder:
        features.restore_arrays(_coder_arrays(arrays))
    return agent


def load_into(agent: LinearAgent, path: str | os.PathLike[str], *,
              require: dict[str, Any] | None = None) -> None:
    """Restore a saved state into ``agent``, which must have the file's algorithm, shape,
    hyperparameters and coder parameters."""
    p = os.fspath(path)
    meta, arrays = _read(p)
    _check_required(p, meta, require)
    if meta["algorithm"] != agent.algorithm:
        raise LearningFileError(p, f"file holds a {meta['algorithm']} agent, not {agent.algorithm}")
    if (meta["n_actions"], meta["n_weights"]) != (agent.n_actions, agent.n_weights):
        raise LearningFileError(
            p, f"file has {meta['n_actions']} actions x {meta['n_weights']} weights, agent has "
               f"{agent.n_actions} x {agent.n_weights}")
    have = agent.hyperparameters()
    want = meta["hyperparameters"]
    diff = sorted(k for k in set(have) | set(want) if have.get(k) != want.get(k))
    if diff:
        raise LearningFileError(p, f"hyperparameters differ from the agent's: {', '.join(diff)}")
    known_coder = _check_coder(p, agent.features, meta["coder"], arrays)
    _restore(agent, p, meta, arrays)
    if known_coder:
        agent.features.restore_arrays(_coder_arrays(arrays))
