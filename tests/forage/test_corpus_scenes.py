"""Every real .dsc of the corpus either runs or fails cleanly (issue 9, item 4).

* a scene whose classes tbsim all provides loads and runs headless for 5000 ms (as
  ``tbsim run FILE --timeout 5000``; at most 2 trials here, to keep the test short);
* a scene naming a class tbsim does not provide fails with the unknown-class error. Those
  classes are either outside TeamBots (course packages such as ``CSAI.unipa.*``) or TeamBots 2.0e
  classes tbsim does not implement (counted separately, so the gap stays visible);
* files the reader rejects (team lists, unfilled templates, extra arguments) are counted apart.

Skipped when ``../shared/corpus`` is absent.
"""

from __future__ import annotations

import collections
import re
from pathlib import Path

import pytest

from tbsim import dsc
from tbsim.errors import TbsimError
from tbsim.kernel import Kernel
from tbsim.plugins import build_registry

CORPUS = Path(__file__).resolve().parents[2].parent / "shared" / "corpus"

#: TeamBots 2.0e's own packages
TEAMBOTS_PACKAGES = ("EDU.gatech.cc.is.", "EDU.cmu.cs.coral.")
#: default-package classes shipped with TeamBots 2.0e: the 19 stock SoccerBots teams (simulator
#: spec §5.13) and the control systems / objects the stock domain .dsc files name
TEAMBOTS_DEFAULT_PACKAGE = frozenset({
    "AIKHomoG", "BasicTeam", "BrianTeam", "CDTeamHetero", "CommTeam", "DTeam", "DaveHeteroG",
    "DoogHeteroG", "DoogHomoG", "FemmeBotsHeteroG", "GoToBall", "JunTeamHeteroG", "Kechze",
    "LoneForwardTeamHomoG", "MattiHetero", "PermHomoG", "SchemaDemo", "SchemaNewHetero",
    "SibHeteroG",
    "forage", "capturered", "captureblue", "harrassblue", "DumbNodeGen", "GainsDemo", "GainsDemo2",
    "goeast",
})


def _is_teambots(name: str) -> bool:
    return name.startswith(TEAMBOTS_PACKAGES) or name in TEAMBOTS_DEFAULT_PACKAGE


def _class_names(scene) -> list[tuple[str, str]]:
    names = []
    for e in scene.entities:
        if e.kind == "robot":
            names += [("robot", e.robot_class), ("control", e.control_class)]
        else:
            names.append(("object", e.class_name))
    return names


def _corpus_files() -> list[Path]:
    return sorted((CORPUS / "dsc").glob("*/*.dsc")) + sorted((CORPUS / "teambots-2.0e").rglob("*.dsc"))


@pytest.mark.skipif(not CORPUS.is_dir(), reason="../shared/corpus is absent")
def test_corpus_scenes_run_or_fail_with_the_unknown_class_error(capsys):
    registry = build_registry()
    counts: collections.Counter[str] = collections.Counter()
    missing_teambots: collections.Counter[str] = collections.Counter()
    problems = []
    files = _corpus_files()
    for path in files:
        rel = path.relative_to(CORPUS)
        try:
            scene = dsc.load(str(path))
        except TbsimError:
            counts["rejected by the reader"] += 1
            continue
        unknown = [n for kind, n in _class_names(scene) if registry.lookup(kind, n) is None]
        try:
            result = Kernel(scene, registry=registry, timeout=5000,
                            trials=min(2, max(1, scene.settings.trials))).run()
        except TbsimError as exc:
            errors = getattr(exc, "errors", [exc])
            reported = {m.group(1) for e in errors for m in [re.search(r"class '([^']+)'", e.message)] if m}
            if not unknown:
                problems.append(f"{rel}: all classes known, but: {exc.message}")
            elif not all(e.message.startswith("unable to find") for e in errors):
                problems.append(f"{rel}: expected only unknown-class errors, got: {exc.message}")
            elif reported != set(unknown):
                problems.append(f"{rel}: reported {sorted(reported)}, but {sorted(set(unknown))} are unknown")
            elif all(_is_teambots(n) for n in unknown):
                counts["unknown class (TeamBots 2.0e, not in tbsim)"] += 1
                missing_teambots.update(set(unknown))
            else:
                counts["unknown class (outside TeamBots)"] += 1
            continue
        if unknown:
            problems.append(f"{rel}: ran although {unknown} are not registered")
        elif not all(t.sim_time_ms >= 5000 or t.steps >= 1 for t in result.trials):
            problems.append(f"{rel}: trial did not run")
        else:
            counts["loaded and ran 5000 ms"] += 1
    with capsys.disabled():
        print(f"\ncorpus: {len(files)} files")
        for key, n in sorted(counts.items()):
            print(f"  {n:4d}  {key}")
        if missing_teambots:
            print("  TeamBots 2.0e classes tbsim lacks: "
                  + ", ".join(f"{n} ({c})" for n, c in missing_teambots.most_common()))
    assert not problems, "\n".join(problems)
    assert not missing_teambots  # every class a TeamBots 2.0e scene names is provided
    assert counts["loaded and ran 5000 ms"] >= 45
