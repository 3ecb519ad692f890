"""tbsim.learning is a pure library: numpy plus the standard library, nothing else from tbsim."""

import subprocess
import sys
from pathlib import Path

import tbsim.learning as learning

ROOT = Path(__file__).resolve().parents[2]


def test_importing_the_library_loads_no_other_tbsim_module():
    code = (
        "import sys, tbsim.learning, tbsim.learning.reference\n"
        "bad = [m for m in sys.modules if m.startswith('tbsim') and m != 'tbsim'"
        " and not m.startswith('tbsim.learning')]\n"
        "third = [m for m in ('lark', 'pluggy', 'gymnasium', 'numba') if m in sys.modules]\n"
        "print(bad, third)\n"
    )
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True,
                         check=True)
    assert out.stdout.strip() == "[] []"


def test_source_imports_only_numpy_stdlib_and_itself():
    for path in Path(learning.__file__).parent.glob("*.py"):
        for line in path.read_text().splitlines():
            s = line.strip()
            if s.startswith("from tbsim") or s.startswith("import tbsim"):
                assert s.startswith(("from tbsim.learning", "import tbsim.learning")), (path, s)


def test_public_api_is_exported():
    for name in ("IHT", "tiles", "tileswrap", "GridTileCoder", "Tiles3Coder", "SarsaLambda",
                 "WatkinsQLambda", "NaiveQLambda", "PengQLambda", "TrueOnlineSarsaLambda",
                 "make_agent", "save_agent", "load_agent", "MountainCar", "LearningFileError"):
        assert name in learning.__all__ and hasattr(learning, name)
    assert issubclass(learning.LearningFileError, ValueError)
