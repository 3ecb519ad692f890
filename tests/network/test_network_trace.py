"""``Domains/Network/demo.dsc`` against TeamBots 2.0e, step for step (data/README.md).

Nothing in this scene is unseeded: each node forwards with its own ``Random(seed)``. After every
one of the 101 steps the nodes' positions and headings, the number of messages each has received
and its display string (``#`` when it forwarded that step) must equal Java's.
"""

from __future__ import annotations

import logging
from pathlib import Path

from tbsim import dsc
from tbsim.controllers.network.dumbnode import DumbNodeGen
from tbsim.kernel import Kernel
from tbsim.network.builtins import report_lines
from tbsim.network.robot import NetNodeSim

DATA = Path(__file__).parent / "data"


def _java_trace():
    snaps: dict[int, list[tuple]] = {}
    printed: list[str] = []
    end = None
    cur: list[tuple] = []
    for line in (DATA / "demo.trace").read_text().splitlines():
        kind, _, rest = line.partition(" ")
        if kind == "S":
            cur = snaps.setdefault(int(rest.split()[0]), [])
        elif kind == "O":
            p = rest.split(" ")
            cur.append(("O", int(p[0]), p[1], *map(float, p[2:])))
        elif kind == "M":
            ident, count = rest.split(" ")
            cur.append(("M", int(ident), int(count)))
        elif kind == "D":
            ident, _, text = rest.partition(" ")
            cur.append(("D", int(ident), text))
        elif kind == "G":
            printed.append(rest.split(" ", 2)[2])
        elif kind == "END":
            end = tuple(map(int, rest.split()))
    return snaps, printed, end


def _kernel() -> Kernel:
    return Kernel(dsc.load(str(DATA / "demo.dsc")), math="exact")


def test_every_step_matches_java():
    java, _, end = _java_trace()
    kernel = _kernel()
    kernel.start_trial()
    steps = 0
    while True:
        ended = kernel.step()
        steps += 1
        out: list[tuple] = []
        for o in kernel.world.objects:
            out.append(("O", o.id, o.java_name, o.x, o.y, o.get_steer_heading()))
            out.append(("M", o.id, o.received))
            out.append(("D", o.id, o.display_string))
        assert out == java[steps], f"step {steps}"
        if ended:
            break
    assert (steps, kernel.sim_time) == end == (101, 10000)


def test_the_nodes_log_what_java_prints(caplog):
    _, printed, _ = _java_trace()
    with caplog.at_level(logging.INFO, logger="tbsim.controllers.network"):
        kernel = _kernel()
        kernel.start_trial()
    logged = [r.getMessage() for r in caplog.records if r.name == "tbsim.controllers.network"]
    assert logged == [p for p in printed if p.startswith(("topology", "trialInit"))]
    assert all(isinstance(c, DumbNodeGen) for c in kernel.world.controllers)
    assert all(isinstance(r, NetNodeSim) for r in kernel.world.robots)


def test_the_report_counts_the_traffic():
    java, _, _ = _java_trace()
    report = _kernel().run().trials[0].report["network"]
    last = {e[1]: e[2] for e in java[max(java)] if e[0] == "M"}
    assert [n["received"] for n in report["nodes"]] == [last[0], last[1], last[2]] == [95, 92, 91]
    # one message in circulation: each forward is one send, plus node 0's first send
    assert report["sent"] == report["received"] == 278
    assert report_lines({"network": report}) == [
        "network: 3 nodes, 278 messages sent, 278 received",
        f"  node 0 (id 0): sent {report['nodes'][0]['sent']}, received 95",
        f"  node 1 (id 1): sent {report['nodes'][1]['sent']}, received 92",
        f"  node 2 (id 2): sent {report['nodes'][2]['sent']}, received 91",
    ]
    assert report_lines({"west": 1}) is None
