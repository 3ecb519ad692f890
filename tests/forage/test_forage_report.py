"""``tbsim run FILE --json`` reports what a forage world can tell (issue 9, item 5)."""

from __future__ import annotations

import json

from tbsim.cli import main

N150 = "EDU.gatech.cc.is.abstractrobot.MultiForageN150Sim"
SCENE = f"""bounds -5 5 -5 5
seed 3
timestep 100
robot {N150} forage 2.0 0 3.14159 x000000 xFF0000 2
object EDU.gatech.cc.is.simulation.AttractorSim 1.3 0.0 0 0.0762 x0000FF x000000 0
object EDU.gatech.cc.is.simulation.AttractorPermSim 4.0 4.0 0 0.0762 x0000FF x000000 0
object EDU.gatech.cc.is.simulation.BinSim -3 -3 0 0.5 x0000BB x000000 4
"""


def test_run_json_reports_steps_time_and_forage_counts(tmp_path, capsys):
    path = tmp_path / "forage.dsc"
    path.write_text(SCENE)
    assert main(["run", str(path), "--timeout", "20000", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    (trial,) = out["trials"]
    assert trial["steps"] == 201 and trial["sim_time_ms"] == 20000
    forage = trial["forage"]
    assert forage["picked_up"] == {"AttractorSim": 1}
    assert forage["put_down"] == {"AttractorSim": 1}
    assert forage["delivered"] == {"AttractorSim": 1}
    assert forage["remaining"] == {"AttractorPermSim": 1}  # bins are not counted
    assert [e["event"] for e in forage["events"]] == ["pick_up", "put_down"]
    assert set(forage["events"][0]) == {"t_ms", "event", "robot", "object", "class", "x", "y"}


def test_worlds_without_pickupables_report_steps_only(tmp_path, capsys):
    path = tmp_path / "walls.dsc"
    path.write_text(SCENE.splitlines()[0] + "\nseed 3\ntimestep 100\n"
                    f"robot {N150} ControlSystemMFN150 0 0 0 x000000 xFF0000 2\n")
    assert main(["run", str(path), "--timeout", "1000", "--json"]) == 0
    (trial,) = json.loads(capsys.readouterr().out)["trials"]
    assert trial == {"steps": 11, "sim_time_ms": 1000}
