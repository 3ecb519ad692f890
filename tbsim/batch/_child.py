"""The child process of :func:`tbsim.batch.executors.run_isolated`: one task, then exit.

Reads a pickled ``(fn, task, index)`` from stdin and writes a pickled TaskOutcome to the
original stdout; anything the task prints goes to stderr so it cannot corrupt the reply.
"""

from __future__ import annotations

import os
import pickle
import sys


def main() -> None:
    reply = os.fdopen(os.dup(1), "wb")
    os.dup2(2, 1)
    sys.stdout = sys.stderr
    from tbsim.batch.executors import FAILED, TaskOutcome, call_guarded, describe_exception

    try:
        fn, task, index = pickle.load(sys.stdin.buffer)
    except Exception as exc:  # noqa: BLE001 - reported to the parent
        outcome = TaskOutcome(-1, FAILED, None, f"cannot read the task: {describe_exception(exc)}")
    else:
        outcome = call_guarded(fn, task, index)
    try:
        data = pickle.dumps(outcome)
    except Exception as exc:  # noqa: BLE001
        data = pickle.dumps(TaskOutcome(outcome.index, FAILED, None,
                                        f"the result could not be sent back: {describe_exception(exc)}",
                                        "", outcome.wall_s))
    reply.write(data)
    reply.flush()


if __name__ == "__main__":
    main()
