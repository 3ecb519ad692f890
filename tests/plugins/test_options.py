"""Option declarations: they agree with what the classes really read, and check catches typos.

The declarations are tested against the readers, not against themselves: a spy records every
``OptionReader`` call that building the learning scenes makes (owner, key, default, range), and
every one must match a declaration of that class; ``option_problem`` must accept exactly what
``OptionReader`` accepts.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from tbsim import api
from tbsim.cli import main
from tbsim.errors import TbsimError
from tbsim.plugins import build_registry
from tbsim.plugins.options import Option, declared_options, did_you_mean, option_problem
from tbsim.scenarios.options import OptionReader

REPO = Path(__file__).parents[2]
SHOOTING = REPO / "descriptions" / "shooting.dsc"
INTERCEPTION = REPO / "descriptions" / "interception.dsc"


# -- the declarations agree with the readers ---------------------------------------------------

class _Spy:
    """Records every typed read of OptionReader: (owner, key, kind, default, lo, hi)."""

    def __init__(self, monkeypatch: pytest.MonkeyPatch) -> None:
        self.reads: list[tuple[str, str, str, object, object, object]] = []
        for kind in ("float", "int", "bool", "choice", "str"):
            original = getattr(OptionReader, kind)

            def spy(reader, key, default=None, *args, _kind=kind, _orig=original, **kw):
                lo = kw.get("lo", args[0] if args and _kind in ("float", "int") else None)
                hi = kw.get("hi", args[1] if len(args) > 1 and _kind in ("float", "int") else None)
                self.reads.append((reader.owner, key, _kind, default, lo, hi))
                return _orig(reader, key, default, *args, **kw)

            monkeypatch.setattr(OptionReader, kind, spy)


def _classes_by_name() -> dict[str, type]:
    registry = build_registry()
    out = {}
    for entry in registry.entries():
        factory = entry.factory
        cls = factory.resolve() if hasattr(factory, "resolve") else factory
        out[cls.__name__] = cls
    return out


_KIND = {"float": ("float", "number"), "int": ("int",), "bool": ("bool",),
         "choice": ("choice",), "str": ("text",)}


@pytest.mark.parametrize("scene", [SHOOTING, INTERCEPTION], ids=lambda p: p.stem)
def test_every_option_read_is_declared_with_its_type_and_default(scene, monkeypatch) -> None:
    spy = _Spy(monkeypatch)
    kernel = api.make_kernel(scene)
    kernel.start_trial()  # bind() and configure() read every option
    classes = _classes_by_name()
    assert {owner for owner, *_ in spy.reads} == (
        {"ShootingReferee", "LearningShooter", "ScriptedGoalie"} if scene == SHOOTING
        else {"InterceptionReferee", "LearningInterceptor"})
    for owner, key, kind, default, lo, hi in spy.reads:
        declared = {o.name: o for o in declared_options(classes[owner]) or ()}
        assert key in declared, f"{owner} reads {key!r} but does not declare it"
        option = declared[key]
        assert option.type in _KIND[kind], (owner, key, option.type, kind)
        if key == "traces":  # its default depends on the algorithm (dutch for true_online)
            continue
        assert option.default == default, (owner, key, option.default, default)
        if isinstance(lo, (int, float)) and key not in ("ball_distance_max", "launch_speed_max"):
            assert option.lo == lo and option.hi == hi, (owner, key)
    # and the other way round: nothing is declared that the class does not read
    for owner in {owner for owner, *_ in spy.reads}:
        read = {key for o, key, *_ in spy.reads if o == owner}
        declared = {o.name for o in declared_options(classes[owner]) or ()}
        unread = {"alpha_per_weight"} if owner.startswith("Learning") else set()  # read if given
        assert declared - read == unread, owner


def test_param_box_reads_what_the_gains_demos_declare() -> None:
    from tbsim.controllers.book.gains import GainsDemo, GainsDemo2, ParamBox

    class Recording(dict):
        def __init__(self) -> None:
            super().__init__()
            self.keys_read: list[str] = []

        def get(self, key, default=None):  # type: ignore[override]
            self.keys_read.append(key)
            return super().get(key, default)

    options = Recording()
    ParamBox(options)
    declared2 = {o.name: o.default for o in declared_options(GainsDemo2) or ()}
    assert set(options.keys_read) == set(declared2)
    assert set(declared2) - {o.name for o in declared_options(GainsDemo) or ()} == {"operator"}
    box = ParamBox({})
    assert (box.mtggain, box.noisegain, box.avoidgain, box.lastbutton, box.operator) == (
        declared2["mtggain"], declared2["noisegain"], declared2["avoidgain"],
        declared2["button"], declared2["operator"])


def test_an_undeclared_class_is_none_and_a_declared_one_inherits() -> None:
    from tbsim.kernel.control import ControlSystem

    class Mine(ControlSystem):
        pass

    class Declares(ControlSystem):
        declared_options = (("speed", "float", 1.0, "how fast"),)

    class Child(Declares):
        pass

    assert declared_options(Mine) is None
    assert declared_options(Declares) == (Option("speed", "float", 1.0, "how fast"),)
    assert declared_options(Child) == declared_options(Declares)


# -- option_problem accepts exactly what OptionReader accepts ----------------------------------

_VALUES = st.one_of(
    st.sampled_from(["", " ", "1", "1.0", "8.0", "2.5", "-3", "inf", "nan", "1e3", "0", "true",
                     "False", "yes", "off", "abc", "Sarsa", "true-online", "peng", "0.999"]),
    st.text(alphabet="0123456789.-eE tfrxa", max_size=6),
)


def _reader_accepts(option: Option, value: str) -> bool:
    reader = OptionReader({option.name: value}, "T")
    try:
        if option.type == "float":
            reader.float(option.name, 0.0, lo=option.lo, hi=option.hi)
        elif option.type == "int":
            reader.int(option.name, 0, lo=option.lo, hi=option.hi)  # type: ignore[arg-type]
        elif option.type == "bool":
            reader.bool(option.name, False)
        elif option.type == "choice":
            reader.choice(option.name, "x", {c: c for c in option.choices})
        else:
            reader.str(option.name)
    except TbsimError:
        return False
    return True


@settings(max_examples=300, deadline=None)
@given(
    value=_VALUES,
    option=st.sampled_from([
        Option("a", "float"), Option("a", "float", lo=0.0, hi=1.0), Option("a", "float", lo=0.05),
        Option("a", "int"), Option("a", "int", lo=1, hi=256), Option("a", "int", lo=0),
        Option("a", "bool"), Option("a", "choice", choices=("sarsa", "true_online", "peng")),
        Option("a", "text"),
    ]),
)
def test_option_problem_agrees_with_the_reader(value: str, option: Option) -> None:
    assert (option_problem(option, value) is None) == _reader_accepts(option, value)


def test_did_you_mean() -> None:
    assert did_you_mean("alpah", ["alpha", "gamma", "lambda"]) == ["alpha"]
    assert did_you_mean("Epsilon", ["epsilon"]) == ["epsilon"]
    assert did_you_mean("zzz", ["alpha"]) == []


# -- tbsim check and tbsim run report typos at their line ----------------------------------------

def _scene(tmp_path: Path, *lines: str) -> Path:
    text = SHOOTING.read_text()
    head, sep, rest = text.partition("dictionary episodes 200\n")
    path = tmp_path / "scene.dsc"
    path.write_text(head + sep + "".join(line + "\n" for line in lines) + rest)
    return path


def _line_of(path: Path, text: str) -> int:
    return next(i for i, line in enumerate(path.read_text().splitlines(), 1) if text in line)


def test_check_warns_at_the_line_with_a_suggestion(tmp_path, capsys) -> None:
    path = _scene(tmp_path, "dictionary alpah 0.2")
    assert main(["check", str(path)]) == 0
    out = capsys.readouterr().out
    line = _line_of(path, "alpah")
    assert (f"{path}:{line}:12: warning: dictionary alpah: nothing in this scene reads the option"
            " 'alpah'; did you mean 'alpha'?") in out
    assert "ok (9 entities, 1 warning)" in out


def test_strict_makes_an_unknown_key_an_error(tmp_path, capsys) -> None:
    path = _scene(tmp_path, "dictionary alpah 0.2")
    assert main(["check", "--strict", str(path)]) == 2
    out = capsys.readouterr().out
    assert f"{path}:{_line_of(path, 'alpah')}:12: error: dictionary alpah" in out


def test_a_value_of_the_wrong_type_is_an_error_at_the_value(tmp_path, capsys) -> None:
    path = _scene(tmp_path, "dictionary   zmin  lots")
    assert main(["check", str(path)]) == 2
    out = capsys.readouterr().out
    assert (f"{path}:{_line_of(path, 'lots')}:20: error: dictionary zmin: value 'lots':"
            " expected a number (LearningShooter reads zmin as float in [0, 0.999])") in out


def test_set_values_are_checked_too(tmp_path, capsys) -> None:
    assert main(["check", str(SHOOTING), "--set", "epsilom=0.2"]) == 0
    assert ("warning: --set epsilom=0.2: nothing in this scene reads the option 'epsilom';"
            " did you mean 'epsilon'?") in capsys.readouterr().out
    assert main(["check", str(SHOOTING), "--set", "tilings=many"]) == 2
    assert "--set tilings=many: value 'many': expected an integer" in capsys.readouterr().out


def test_run_warns_on_stderr_and_refuses_a_bad_value(tmp_path, capsys) -> None:
    path = _scene(tmp_path, "dictionary alpah 0.2")
    assert main(["run", str(path), "--timeout", "100", "--quiet"]) == 0
    err = capsys.readouterr().err
    assert f"{path}:{_line_of(path, 'alpah')}:12: warning: dictionary alpah" in err
    assert main(["run", str(SHOOTING), "--set", "gamma=2", "--quiet"]) == 2
    assert "--set gamma=2: value '2': expected a number in [0, 1]" in capsys.readouterr().err


def test_the_stock_scenes_have_no_option_warnings(capsys) -> None:
    files = [str(p) for p in sorted((REPO / "descriptions").glob("*.dsc"))]
    assert main(["check", "--json", *files]) == 0
    for result in json.loads(capsys.readouterr().out):
        assert result["warnings"] == [], result["path"]
        assert "note" not in result


def test_an_undeclared_class_means_keys_cannot_be_checked(tmp_path, capsys) -> None:
    (tmp_path / "mine.py").write_text(
        "from tbsim.kernel.control import ControlSystem\n"
        "class Mine(ControlSystem):\n"
        "    robot_kind = 'SocSmall'\n")
    path = tmp_path / "scene.dsc"
    path.write_text(
        "dictionary speed 3\n"
        "object EDU.gatech.cc.is.simulation.GolfBallSim 0 0 0 0.02 xF0B000 x000000 3\n"
        "robot EDU.gatech.cc.is.abstractrobot.SocSmallSim mine.Mine 0 0 0 x0 x0 1\n")
    assert main(["check", "--path", str(tmp_path), str(path)]) == 0
    out = capsys.readouterr().out
    assert "warning" not in out
    assert "note: option key speed not checked: mine.Mine does not declare the options it reads" in out
