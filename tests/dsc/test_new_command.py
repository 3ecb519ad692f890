"""``tbsim new KIND FILE.dsc``: a commented starter that ``tbsim check`` accepts and ``tbsim run`` plays."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from tbsim.cli import main
from tbsim.commands.new import STARTERS

KINDS = sorted(STARTERS)


@pytest.mark.parametrize("kind", KINDS)
def test_a_starter_passes_check_and_runs(kind: str, tmp_path: Path, capsys) -> None:
    path = tmp_path / f"my_{kind}.dsc"
    assert main(["new", kind, str(path)]) == 0
    assert f"wrote {path} ({kind})" in capsys.readouterr().out
    assert main(["check", "--strict", "--json", str(path)]) == 0
    checked = json.loads(capsys.readouterr().out)
    assert checked["ok"] and checked["warnings"] == [] and "note" not in checked
    assert main(["run", str(path), "--json", "--timeout", "2000"]) == 0
    result = json.loads(capsys.readouterr().out)
    assert result["trials"][0]["steps"] > 1


@pytest.mark.parametrize("kind", KINDS)
def test_a_starter_is_commented(kind: str, tmp_path: Path) -> None:
    path = tmp_path / "s.dsc"
    assert main(["new", kind, str(path)]) == 0
    lines = [line.strip() for line in path.read_text().splitlines() if line.strip()]
    comments = [line for line in lines if line.startswith("//")]
    assert len(comments) >= 0.3 * len(lines)
    assert "tbsim check s.dsc" in path.read_text()


def test_new_does_not_overwrite(tmp_path: Path, capsys) -> None:
    path = tmp_path / "mine.dsc"
    path.write_text("seed 1\n")
    assert main(["new", "soccer", str(path)]) == 2
    assert "exists; choose another name or add --force" in capsys.readouterr().err
    assert path.read_text() == "seed 1\n"
    assert main(["new", "soccer", "--force", str(path)]) == 0
    assert "SocSmallSim" in path.read_text()


def test_an_unknown_kind_is_a_usage_error(tmp_path: Path) -> None:
    with pytest.raises(SystemExit) as exc:
        main(["new", "hockey", str(tmp_path / "x.dsc")])
    assert exc.value.code == 2
