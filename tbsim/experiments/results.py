"""Result files of learning runs: one CSV row per episode, per-run state, merging.

Layout of an output directory (``tbsim learn`` and each configuration of ``tbsim experiment``)::

    manifest.json          what was run (scenario, options, seeds, math, tbsim version)
    runs/run000.csv        episodes of run 0, appended and flushed as they finish
    runs/run000.npz        run 0's learner (tbsim.learning format), saved at checkpoints
    runs/run000.json       run 0's state: episodes covered by its checkpoint, done or not
    episodes.csv           every run's rows, ordered by run and episode (written at the end)
    summary.json           per-run figures (mean return, outcome counts, wall time, steps/s)

CSV rows hold nothing that depends on timing or the machine, so the same seed gives the same file.
"""

from __future__ import annotations

import csv
import io
import json
import os
from collections.abc import Iterable, Sequence
from typing import Any

__all__ = [
    "EPISODE_COLUMNS",
    "format_number",
    "run_paths",
    "read_rows",
    "truncate_rows",
    "merge_runs",
    "write_json",
    "read_json",
]

#: the columns every episode row starts with; configuration columns follow
EPISODE_COLUMNS = ("run", "episode", "reward", "steps", "outcome", "seed", "episode_seed")


def format_number(x: float) -> str:
    """Compact, exact-enough and deterministic text for a float (12 significant digits)."""
    if float(x).is_integer() and abs(x) < 1e15:
        return str(int(x))
    return format(float(x), ".12g")


def run_paths(out_dir: str, run: int) -> dict[str, str]:
    base = os.path.join(out_dir, "runs", f"run{run:03d}")
    return {"csv": base + ".csv", "weights": base + ".npz", "state": base + ".json"}


def read_rows(path: str) -> list[dict[str, str]]:
    """All rows of a CSV file (empty list if it does not exist)."""
    if not os.path.exists(path):
        return []
    with open(path, newline="", encoding="utf-8") as f:
        return list(csv.DictReader(f))


def truncate_rows(path: str, keep: int, header: Sequence[str]) -> None:
    """Keep the header and the first ``keep`` rows of a run's CSV (drop rows past a checkpoint)."""
    rows = read_rows(path)[:keep]
    tmp = path + ".tmp"
    with open(tmp, "w", newline="", encoding="utf-8") as f:
        w = csv.DictWriter(f, fieldnames=list(header), lineterminator="\n")
        w.writeheader()
        for r in rows:
            w.writerow({k: r.get(k, "") for k in header})
    os.replace(tmp, path)


def merge_runs(paths: Iterable[str], out_path: str) -> int:
    """Concatenate per-run CSVs (same header) into one file; returns the number of rows."""
    header: list[str] | None = None
    n = 0
    tmp = out_path + ".tmp"
    with open(tmp, "w", newline="", encoding="utf-8") as out:
        writer = None
        for p in paths:
            with open(p, newline="", encoding="utf-8") as f:
                reader = csv.DictReader(f)
                if header is None:
                    header = list(reader.fieldnames or [])
                    writer = csv.DictWriter(out, fieldnames=header, lineterminator="\n")
                    writer.writeheader()
                assert writer is not None
                for row in reader:
                    writer.writerow(row)
                    n += 1
    os.replace(tmp, out_path)
    return n


def write_json(path: str, data: Any) -> None:
    tmp = path + ".tmp"
    with open(tmp, "w", encoding="utf-8") as f:
        json.dump(data, f, indent=2, sort_keys=True)
        f.write("\n")
    os.replace(tmp, path)


def read_json(path: str) -> Any:
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def read_json_object(path: str, what: str,
                     fix: str = "delete it, or pass --overwrite to start again") -> dict[str, Any]:
    """A JSON object tbsim wrote (a manifest, a run's state), or a TbsimError naming the file."""
    from tbsim.errors import TbsimError

    try:
        with open(path, encoding="utf-8") as f:
            data = json.load(f)
    except (ValueError, UnicodeDecodeError) as exc:
        raise TbsimError(f"{path}: not a valid {what} ({exc}); {fix}") from None
    if not isinstance(data, dict):
        raise TbsimError(f"{path}: not a valid {what} (a JSON {type(data).__name__}, not an object);"
                         f" {fix}")
    return data


def valid_rows(path: str, header: Sequence[str], run: int) -> int:
    """How many rows at the start of a run's CSV are whole: every column present, the run's
    number, episodes 0, 1, 2, ... in order. A last line without its line end was torn by a
    kill and does not count; nor does anything after the first bad row."""
    if not os.path.exists(path):
        return 0
    with open(path, newline="", encoding="utf-8", errors="replace") as f:
        text = f.read()
    if text and not text.endswith("\n"):
        text = text[: text.rfind("\n") + 1]  # drop the torn last line
    reader = csv.DictReader(io.StringIO(text))
    if list(reader.fieldnames or []) != list(header):
        return 0
    n = 0
    for row in reader:
        if None in row or any(row.get(k) is None for k in header):
            break
        if row["run"] != str(run) or row["episode"] != str(n):
            break
        n += 1
    return n


def csv_line(values: Sequence[str]) -> str:
    buf = io.StringIO()
    csv.writer(buf, lineterminator="\n").writerow(values)
    return buf.getvalue()
