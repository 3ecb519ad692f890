"""Golden models of real files, and a verdict for every file of the shared corpus.

The corpus lives outside the repository (``../shared/corpus``); its tests are skipped when it is
absent (a failure under ``TBSIM_REQUIRE_ALL=1``). The shipped stock ``robocup.dsc`` is always checked.
"""

from __future__ import annotations

import csv
from collections import Counter
from pathlib import Path

import pytest

from tbsim.dsc import LinearObjectEntity, ObjectEntity, RobotEntity, load
from tbsim.errors import TbsimError

REPO = Path(__file__).parents[2]
STOCK = REPO / "descriptions" / "robocup.dsc"
CORPUS = REPO.parent / "shared" / "corpus" / "dsc"
STOCK_TREE = REPO.parent / "shared" / "corpus" / "teambots-2.0e"

needs_corpus = pytest.mark.skipif(not (CORPUS / "INDEX.tsv").exists(), reason="needs ../shared: no ../shared/corpus/dsc/INDEX.tsv")


def corpus(name: str) -> Path:
    return CORPUS / name


def test_stock_robocup() -> None:
    scene = load(STOCK)
    s = scene.settings
    assert len(scene.entities) == 16 and not scene.warnings
    assert (s.seed, s.timestep, s.timeout, s.time, s.trials) == (3, 50, 600000, 1.0, -1)
    assert s.bounds == (-1.47, 1.47, -0.8625, 0.8625) and s.background == 0x009000
    assert [type(e) for e in scene.entities] == [ObjectEntity] * 6 + [RobotEntity] * 10
    field, *corners = scene.entities[:5]
    assert field.class_name == "EDU.gatech.cc.is.simulation.SocFieldSmallSim"
    assert (field.fg, field.bg, field.vision_class) == (0x009000, 0, 0)
    assert [(c.x, c.y, c.radius) for c in corners] == [
        (2.047, 1.4396, 1.0),
        (-2.047, 1.4396, 1.0),
        (2.047, -1.4396, 1.0),
        (-2.047, -1.4396, 1.0),
    ]
    ball = scene.entities[5]
    assert ball.class_name == "EDU.gatech.cc.is.simulation.GolfBallNoiseSim"
    assert (ball.vision_class, ball.radius, ball.fg) == (3, 0.02, 0xF0B000)
    west, east = scene.robots[:5], scene.robots[5:]
    assert {r.control_class for r in west} == {"AIKHomoG"} and {r.control_class for r in east} == {
        "SchemaDemo"
    }
    assert [(r.x, r.y) for r in west] == [
        (-1.2, 0.0),
        (-0.5, 0.0),
        (-0.15, 0.5),
        (-0.15, 0.0),
        (-0.15, -0.5),
    ]
    assert {(r.fg, r.bg, r.vision_class) for r in west} == {(0xEAEA00, 0xFFFFFF, 1)}
    assert {(r.fg, r.bg, r.vision_class) for r in east} == {(0xFF0000, 0x0000FF, 2)}
    # a robot's numbers are on a second, tab-indented line; its position is the `robot` keyword
    assert (west[0].pos.line, west[0].pos.col, west[0].control_pos.col) == (148, 1, 50)
    # ids and seeds, spec §2.8: objects 3..8 (the ball gets 8), robots 9/10, 11/12, ... 27/28
    seeds = scene.entity_seeds()
    assert [seed for seed, _ in seeds[:6]] == [3, 4, 5, 6, 7, 8]
    assert seeds[6:] == tuple((9 + 2 * k, 10 + 2 * k) for k in range(10))


@needs_corpus
def test_stock_robocupng_and_commdemo() -> None:
    ng = load(corpus("oxakromax__SoccerTeamsOriginal/Domains__SoccerBots__teams__robocupng.dsc"))
    assert (ng.settings.trials, ng.settings.timeout, ng.settings.time) == (10, 10000, 100.0)
    assert [r.control_class for r in ng.robots] == ["Kechze"] * 5 + ["SchemaDemo"] * 5
    comm = load(corpus("oxakromax__SoccerTeamsOriginal/Domains__SoccerBots__commdemo.dsc"))
    assert comm.robots[0].control_class == "JavaSoccer.teams.BriSpec"  # the kernel rejects it


@needs_corpus
def test_kuwait_roads_built_from_macros() -> None:
    scene = load(corpus("oxakromax__SoccerTeamsOriginal/Domains__Roads__kuwait.dsc"))
    kinds = Counter(type(e).__name__ for e in scene.entities)
    assert kinds == {"LinearObjectEntity": 48, "ObjectEntity": 8, "RobotEntity": 3}
    assert scene.settings.background_image == "metro.jpg" and scene.settings.view_icons is True
    embassy, hospital = scene.entities[:2]
    assert (embassy.x, embassy.y, embassy.radius) == (0.0, 0.0, 300.0)
    assert (hospital.x, hospital.y) == (-2050.0, -2990.0)
    road = scene.entities[3]
    assert isinstance(road, LinearObjectEntity)
    assert (road.class_name, road.x1, road.y1, road.x2, road.y2, road.radius, road.fg) == (
        "EDU.cmu.cs.coral.simulation.HighwaySim",
        -24500.0,
        1000.0,
        -23000.0,
        800.0,
        100.0,
        0x009000,
    )
    assert not scene.warnings


@needs_corpus
def test_network_dictionary_and_macro_robot_class() -> None:
    scene = load(corpus("oxakromax__SoccerTeamsOriginal/Domains__Network__demo.dsc"))
    assert scene.settings.dictionary_map == {"topology": "topo.txt"}
    assert {r.robot_class for r in scene.robots} == {"EDU.cmu.cs.coral.abstractrobot.NetNodeSim"}
    assert scene.robots[0].control_pos.col == 15  # after the expansion, mapped back to the source


@needs_corpus
def test_scientific_notation_seed() -> None:
    scene = load(
        corpus("ValentinLe__Team_Soccerbots/TeamBots__Domains__SoccerBots__teams__robocup.dsc")
    )
    assert scene.settings.seed == 126785987
    (warning,) = scene.warnings
    assert warning.pos.line == 30
    assert warning.message.startswith("seed 126785987: TeamBots 2.0e reads this as seed 1")
    assert scene.robots[0].control_class == "deme_leblond_strategie.Demeleblond"


@needs_corpus
@pytest.mark.parametrize(
    "name",
    [
        "Goberas__ISBC_Practica6/robocup.dsc",
        "ChrisKun__globulosrojos/SBTournament-2011__robocup.dsc",
    ],
)
def test_ucm_dialect(name: str) -> None:
    scene = load(corpus(name))
    assert scene.settings.metadata_map == {
        "logtime": "0",
        "logfilename": "logfiles;log.xml",
        "westname": "WestTeam",
        "eastname": "EastTeam",
    }
    assert [w.pos.line for w in scene.warnings] == [126, 134, 159, 177]
    assert len(scene.robots) == 10


@needs_corpus
def test_block_comment_walls() -> None:
    path = corpus(
        "randazzogae__Robotica_2022/TesinaFinale__Versioni__0_TRY_IT_LEFT_ORIGINALE__TRY_IT_LEFT__Competition.dsc"
    )
    live = load(path)
    commented = load(path, block_comments=True)
    walls = lambda s: sum(isinstance(e, LinearObjectEntity) for e in s.entities)  # noqa: E731
    assert walls(live) - walls(commented) == 32
    assert live.warnings[0].pos.line == 37 and "lines 38-76" in live.warnings[0].message


@needs_corpus
def test_extra_arguments_and_null_lines() -> None:
    path = corpus("maymonyu__containment/HIST_35369ae__src__TBSim__containment2.dsc")
    with pytest.raises(TbsimError, match=r"robot: too many arguments: number 5.092895357497055"):
        load(path)
    scene = load(path, skip_extra_args=True)
    assert Counter(type(e).__name__ for e in scene.entities) == {
        "RobotEntity": 25,
        "ObjectEntity": 50,
    }
    first = scene.robots[0]
    # 17-digit numbers: TeamBots' accumulate-then-divide reading, not float()'s
    assert first.y == 93.62860932364588 != float("93.62860932364589")
    assert "[100 times" in scene.warnings[-1].message


@needs_corpus
def test_plus_sign_capital_x_and_short_colours() -> None:
    es6 = load(
        corpus("randazzogae__Robotica_2022/Domains__ES6_Competizione_in_SGolog__Competition.dsc")
    )
    plus = [e for e in es6.entities if e.pos.line == 149]
    assert plus and (plus[0].x, plus[0].y) == (9.0, 6.0)
    airport = load(
        corpus(
            "randazzogae__Robotica_2022/Domains__ES5_AIRPORT_CALTABELLOTTA__Airport_CaltabellottaDSIR_FINAL__airportC_acqua.dsc"
        )
    )
    bar = [e for e in airport.entities if e.pos.line == 168][0]
    assert (bar.class_name, bar.fg, bar.bg) == ("CSAI.unipa.tesi.Sorbello.Bar", 0x000000, 0x808080)


@needs_corpus
def test_template_and_preamble() -> None:
    with pytest.raises(TbsimError, match=r"unfilled template placeholder \$timestep\$"):
        load(corpus("Goberas__ISBC_Practica6/tempFiles__robocupTemplate.dsc"))
    preamble = load(corpus("Goberas__ISBC_Practica6/tempFiles__robocupPreamble.dsc"))
    assert len(preamble.entities) == 5 and not preamble.robots


# -- the whole corpus ---------------------------------------------------------------------------


def _classify(row: dict[str, str]) -> str:
    features = row["notable_features"]
    if "NOT a scene" in features:
        return "team list"
    if "template placeholders" in features:
        return "template"
    return "scene"


@needs_corpus
def test_every_corpus_file_gets_the_right_verdict() -> None:
    rows = list(csv.DictReader((CORPUS / "INDEX.tsv").open(encoding="utf-8"), delimiter="\t"))
    counts: Counter[str] = Counter()
    wrong: list[str] = []
    for row in rows:
        path = CORPUS / row["saved_file"]
        kind = _classify(row)
        try:
            scene = load(path)
            verdict = "parsed"
        except TbsimError as exc:
            message = exc.message
            verdict = "rejected"
        if kind == "scene" and verdict == "rejected" and "too many arguments" in message:
            # the containment fork's extra numbers: rejected by default, as by TeamBots (spec
            # §2.11 item 3); the file is still a scene and parses with skip_extra_args
            scene = load(path, skip_extra_args=True)
            assert scene.entities, path
            counts["scene: rejected by default (extra arguments), parsed with skip_extra_args"] += 1
            continue
        counts[f"{kind}: {verdict}"] += 1
        expected = {"scene": "parsed", "team list": "rejected", "template": "rejected"}[kind]
        if verdict != expected:
            wrong.append(f"{row['saved_file']}: {kind} {verdict}")
        elif kind == "team list" and "looks like a tournament team list" not in message:
            wrong.append(f"{row['saved_file']}: team list rejected with {message!r}")
        elif kind == "template" and "unfilled template placeholder" not in message:
            wrong.append(f"{row['saved_file']}: template rejected with {message!r}")
        elif kind == "scene":
            assert scene.entities or scene.settings != type(scene.settings)(), path
    print("\ncorpus verdicts:", dict(counts))
    assert not wrong, wrong
    assert sum(counts.values()) == len(rows) == 152


@pytest.mark.skipif(not STOCK_TREE.exists(), reason="needs ../shared: no ../shared/corpus/teambots-2.0e")
def test_every_stock_distribution_file_parses_cleanly() -> None:
    paths = sorted(STOCK_TREE.rglob("*.dsc"))
    assert len(paths) == 15
    for path in paths:
        scene = load(path)
        assert scene.entities and not scene.warnings, path
    # the shipped stock file is byte-identical to the distribution's (scripts pick lines by number)
    assert STOCK.read_bytes() == (STOCK_TREE / "Domains/SoccerBots/teams/robocup.dsc").read_bytes()
