"""The stock game's HTML replay in a real browser (headless Chromium): it draws, it plays, it
shows the score, and it neither touches the network nor logs a console error.

Skipped where no Chromium is installed (``.ci/run`` installs Debian's ``chromium``); with
``TBSIM_REQUIRE_ALL=1`` a missing browser is a failure instead.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
from collections import Counter
from pathlib import Path

import pytest

from tbsim import dsc
from tbsim.kernel import Kernel
from tbsim.render.replay import ReplayRecorder

BROWSER = next((shutil.which(n) for n in ("chromium", "chromium-browser", "google-chrome") if shutil.which(n)), None)
if BROWSER is None and os.environ.get("TBSIM_REQUIRE_ALL") == "1":
    raise RuntimeError("TBSIM_REQUIRE_ALL=1 but no Chromium is installed (apt-get install chromium)")
pytestmark = pytest.mark.skipif(BROWSER is None, reason="headless Chromium is not installed (apt-get install chromium)")

#: Flags that keep Chromium from its own background traffic and from needing a sandbox as root.
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--hide-scrollbars", "--enable-logging=stderr", "--v=0", "--virtual-time-budget=8000"]


def browse(url: str, tmp: Path, *args: str) -> tuple[str, str, list[str]]:
    """Open ``url``; returns (stdout, stderr, URLs the *page* requested, from Chromium's net log)."""
    netlog = tmp / f"net-{len(list(tmp.glob('net-*')))}.json"
    profile = tmp / f"profile-{netlog.stem}"
    proc = subprocess.run([BROWSER, *FLAGS, f"--user-data-dir={profile}", f"--log-net-log={netlog}", *args, url],
                          capture_output=True, text=True, timeout=120)
    log = json.loads(netlog.read_text() or "{}")
    names = {v: k for k, v in log.get("constants", {}).get("logEventTypes", {}).items()}
    requested = [e["params"]["url"] for e in log.get("events", ())
                 if names.get(e["type"]) == "URL_REQUEST_START_JOB" and "url" in e.get("params", {})
                 # Chromium's own services (time, updates) have no origin; a page's requests do
                 and e["params"].get("initiator") != "not an origin"]
    return proc.stdout, proc.stderr, requested


def console_errors(stderr: str) -> list[str]:
    return [line for line in stderr.splitlines() if "CONSOLE" in line and ("Uncaught" in line or ":ERROR:" in line)]


@pytest.fixture(scope="module")
def stock_replay(tmp_path_factory) -> Path:  # type: ignore[no-untyped-def]
    path = tmp_path_factory.mktemp("replay") / "stock.html"
    ReplayRecorder(Kernel(dsc.load("descriptions/robocup.dsc")), str(path)).run()
    return path


def screenshot(url: str, tmp: Path, name: str) -> tuple[Counter, list, str, list[str]]:
    from PIL import Image

    png = tmp / name
    _, err, requested = browse(url, tmp, "--window-size=900,700", f"--screenshot={png}")
    im = Image.open(png).convert("RGB")
    raw = im.tobytes()
    pixels = [raw[i:i + 3] for i in range(0, len(raw), 3)]
    return Counter(pixels), pixels, err, requested


def test_the_stock_game_replay_is_small(stock_replay):
    assert stock_replay.stat().st_size <= 5_000_000


def test_the_page_draws_the_field_and_the_robots_move(stock_replay, tmp_path):
    url = stock_replay.as_uri()
    counts0, pixels0, err0, req0 = screenshot(url + "#frame=0", tmp_path, "start.png")
    counts1, pixels1, err1, req1 = screenshot(url + "#frame=7700", tmp_path, "later.png")
    bg = dsc.load("descriptions/robocup.dsc").settings.background  # the field green, x009000
    field = bytes(((bg >> 16) & 255, (bg >> 8) & 255, bg & 255))
    for counts in (counts0, counts1):
        assert counts[field] > 0.3 * sum(counts.values())
    moved = sum(a != b for a, b in zip(pixels0, pixels1))
    assert moved > 2000
    assert console_errors(err0 + err1) == []
    assert req0 == [] and req1 == []


def test_the_page_shows_score_and_clock(stock_replay, tmp_path):
    url = stock_replay.as_uri()
    start, err, _ = browse(url + "#frame=0", tmp_path, "--dump-dom")
    end, err2, _ = browse(url + "#t=600000", tmp_path, "--dump-dom")
    status = lambda dom: re.search(r'id="status">([^<]*)<', dom).group(1)  # noqa: E731
    clock = lambda dom: re.search(r'id="clock">([^<]*)<', dom).group(1)  # noqa: E731
    assert status(start).startswith("score: 0:0")
    assert status(end).startswith("score: 2:0")  # Java's stock game: 2:0
    assert clock(start) == "t = 0.00 s, step 0"
    assert clock(end) == "t = 600.00 s, step 12001"
    assert console_errors(err + err2) == []


def test_the_page_plays_by_itself(stock_replay, tmp_path):
    dom, err, _ = browse(stock_replay.as_uri() + "#frame=100&play", tmp_path, "--dump-dom")
    step = int(re.search(r'id="clock">[^<]*step (\d+)<', dom).group(1))
    assert step > 100
    assert console_errors(err) == []


def test_the_checks_would_see_a_request_and_an_error(tmp_path):
    """The two detectors above are not blind: a page that fetches and throws is caught."""
    page = tmp_path / "bad.html"
    page.write_text('<img src="http://127.0.0.1:65530/x.png"><script>throw new Error("boom")</script>')
    _, err, requested = browse(page.as_uri(), tmp_path, "--dump-dom")
    assert requested == ["http://127.0.0.1:65530/x.png"]
    assert any("boom" in line for line in console_errors(err))
