"""The ``tbsim`` command line: one argparse front end that every sub-command joins.

A sub-command lives in ``tbsim/commands/<name>.py`` and exposes ``register(subparsers)``. User
errors (:class:`tbsim.errors.TbsimError`) are printed as ``FILE:LINE:COL: error: ...`` and give
exit status 2; nothing a user can type produces a traceback. When the reader of the output goes
away (``tbsim run ... | head``), tbsim stops quietly with status 141, as a Unix tool killed by
SIGPIPE does.
"""

from __future__ import annotations

import argparse
import importlib
import os
import sys
from collections.abc import Sequence
from typing import Any

from tbsim import ACKNOWLEDGEMENT, __version__, build
from tbsim.errors import TbsimError

#: Sub-command modules under ``tbsim.commands``, in the order ``--help`` lists them.
COMMANDS = (
    "new",
    "check",
    "run",
    "snapshot",
    "plugins",
    "view",
    "batch",
    "tournament",
    "learn",
    "experiment",
)


class _Version(argparse.Action):
    """``--version``: the version and which build runs (found out only when asked: it imports the
    compiled modules)."""

    def __call__(self, parser: argparse.ArgumentParser, namespace: argparse.Namespace,
                 values: Any, option_string: str | None = None) -> None:
        sys.stdout.write(f"tbsim {__version__} ({build()})\n{ACKNOWLEDGEMENT}\n")
        parser.exit()


def build_parser(only: str | None = None) -> argparse.ArgumentParser:
    """The parser; with ``only``, just that sub-command's module is imported (fast start-up)."""
    parser = argparse.ArgumentParser(
        prog="tbsim",
        description="TeamBots' TBSim simulator and SoccerBots in Python.",
        epilog=ACKNOWLEDGEMENT,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("--version", action=_Version, nargs=0, help="show the version and build, then exit")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name in COMMANDS:
        if only is not None and name != only:
            continue
        try:
            module = importlib.import_module(f"tbsim.commands.{name}")
        except ModuleNotFoundError as exc:  # a command still being built
            if exc.name != f"tbsim.commands.{name}":
                raise
            continue
        module.register(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """The ``tbsim`` program; ``argv`` None means the process's own command line (the console
    script, ``python -m tbsim``), so the command owns the process (``args.owns_process``)."""
    owns_process = argv is None
    argv = list(sys.argv[1:] if argv is None else argv)
    first = next((a for a in argv if not a.startswith("-")), None)
    parser = build_parser(first if first in COMMANDS else None)
    args = parser.parse_args(argv)
    args.owns_process = owns_process
    if not getattr(args, "func", None):
        parser.print_help()
        return 2
    try:
        status = int(args.func(args) or 0)
        sys.stdout.flush()  # a closed pipe shows here, not in the interpreter's exit
        return status
    except BrokenPipeError:
        _silence_stdout()
        return BROKEN_PIPE_STATUS
    except TbsimError as exc:
        print(exc.format(), file=sys.stderr)
        return exc.exit_status
    except OSError as exc:  # an output or input path the user gave that cannot be used
        where = f"{exc.filename}: " if exc.filename else ""
        print(f"error: {where}{exc.strerror or exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("tbsim: interrupted", file=sys.stderr)
        return 130


#: 128 + SIGPIPE: what a shell reports for a Unix tool whose reader closed the pipe
BROKEN_PIPE_STATUS = 141


def _silence_stdout() -> None:
    """Point stdout at /dev/null so that the interpreter's final flush cannot fail again."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError):
        pass


if __name__ == "__main__":
    raise SystemExit(main())
