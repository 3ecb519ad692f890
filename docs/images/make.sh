#!/usr/bin/env bash
# Regenerate the README pictures with the project's own commands (needs Pillow: pip install pillow).
# The viewer-window shot also needs tkinter, Xvfb and ImageMagick's `import`; it is skipped without them.
set -euo pipefail
cd "$(dirname "$0")/../.."
python3 -m tbsim snapshot descriptions/robocup.dsc docs/images/stock-game-kickoff.png
python3 -m tbsim snapshot descriptions/robocup.dsc docs/images/stock-game-450s.png --step 9000

# The HTML replay of the stock game in headless Chromium, with robot ids and trails on, at 450 s.
if command -v chromium >/dev/null; then
    tmp=$(mktemp -d)
    python3 -m tbsim run descriptions/robocup.dsc --record "$tmp/stock.html" --quiet
    chromium --headless --no-sandbox --disable-gpu --no-first-run --disable-background-networking \
        --disable-component-update --disable-sync --hide-scrollbars --user-data-dir="$tmp/profile" \
        --window-size=830,560 --virtual-time-budget=8000 --screenshot=docs/images/replay-page.png \
        "file://$tmp/stock.html#t=450000&ids&trails" 2>/dev/null
    rm -rf "$tmp"
else
    echo "make.sh: chromium missing; replay-page.png not remade" >&2
fi

if ! command -v Xvfb >/dev/null || ! command -v import >/dev/null; then
    echo "make.sh: Xvfb or ImageMagick missing; viewer-window.png not remade" >&2
    exit 0
fi
n=$(( $$ % 100 + 150 ))
Xvfb ":$n" -screen 0 1024x768x24 -nolisten tcp >/dev/null 2>&1 &
xvfb=$!
trap 'kill $xvfb' EXIT
sleep 1
DISPLAY=":$n" PYTHONPATH=. python3 - docs/images/viewer-window.png <<'PY'
"""The stock game near 500 s in the viewer, with ids, trails and state strings on."""
import subprocess, sys, time

import _tkinter
from PIL import Image

from tbsim.cli import build_parser
from tbsim.commands.view import kernel_factory
from tbsim.render.playback import Playback
from tbsim.render.scene import record_trails
from tbsim.render.tk import Viewer, open_root

pb = Playback(kernel_factory(build_parser().parse_args(["view", "descriptions/robocup.dsc"])))
root = open_root()
v = Viewer(pb, root=root, dialogs=False, title="robocup.dsc — tbsim")
pb.kernel.run_trial(max_steps=9980, on_step=lambda k: record_trails(k.world))
for flag in ("robot_ids", "robot_state", "robot_trails"):
    v.set_flag(flag, True)
v.start()
end = time.monotonic() + 2.0
while time.monotonic() < end:
    root.tk.dooneevent(_tkinter.DONT_WAIT)
root.update()
x, y, w, h = root.winfo_rootx(), root.winfo_rooty(), root.winfo_width(), root.winfo_height()
subprocess.run(["import", "-window", "root", "/tmp/tbsim-root.png"], check=True)
# without a window manager the menu bar sits just above the client area, from the top of the screen
Image.open("/tmp/tbsim-root.png").crop((x, 0, x + w, y + h)).save(sys.argv[1], optimize=True)
v.close()
PY
