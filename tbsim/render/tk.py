"""The live viewer: a Tk canvas (the Canvas protocol on a ``tkinter.Canvas``) and its window.

The window draws through :func:`tbsim.render.scene.draw_world`, exactly like the image writers,
and steps the scene through a :class:`tbsim.render.playback.Playback` from Tk's ``after()`` loop:
each tick runs only the steps that are due and at most ~40 ms of them, then redraws, so the
window stays responsive at TeamBots' 50 ms step even in "fastest" mode.

tkinter is imported lazily: importing this module never needs it, and :func:`open_root` turns a
missing tkinter or a missing display into a :class:`TbsimError` (exit status 2).
"""

from __future__ import annotations

import os
import time
from collections.abc import Callable, Sequence
from typing import Any

from tbsim.errors import TbsimError
from tbsim.render.playback import SPEEDS, Playback, speed_label
from tbsim.render.scene import ViewFlags, draw_world

#: Wall time between redraws while running (ms); ~30 frames per second.
FRAME_MS = 33
#: Most wall time one tick may spend stepping (s).
STEP_BUDGET_S = 0.040


def _hex(c: int | None) -> str:
    return "" if c is None else f"#{c & 0xFFFFFF:06x}"


def open_root() -> Any:
    """A Tk root window, or a TbsimError that says why there cannot be one."""
    try:
        import tkinter
    except ImportError:
        raise TbsimError(
            "the viewer needs tkinter (Python's Tk bindings), which this Python lacks; install "
            "your system's python3-tk package, or record headless with `tbsim run --record out.gif`"
        ) from None
    try:
        return tkinter.Tk(className="tbsim")
    except tkinter.TclError as exc:
        hint = ""
        if not os.environ.get("DISPLAY") and os.name != "nt" and "DISPLAY" not in str(exc):
            hint = " (DISPLAY is not set)"
        raise TbsimError(
            f"cannot open the viewer window: {exc}{hint}; without a display use "
            "`tbsim run FILE --record out.gif` or `tbsim snapshot FILE out.png`"
        ) from None


class TkCanvas:
    """The Canvas protocol drawn onto a ``tkinter.Canvas``, the bounds fitted and centred."""

    def __init__(self, widget: Any, bounds: tuple[float, float, float, float],
                 width: int, height: int) -> None:
        self.widget = widget
        self.bounds = bounds
        left, right, bottom, top = bounds
        self.scale = max((right - left) / max(1, width), (top - bottom) / max(1, height))
        self._ox = (width - (right - left) / self.scale) / 2.0
        self._oy = (height - (top - bottom) / self.scale) / 2.0
        self._fonts: dict[int, tuple[Any, int]] = {}

    def _px(self, x: float, y: float) -> tuple[float, float]:
        left, _, _, top = self.bounds
        s = self.scale
        return (x - left) / s + self._ox, (top - y) / s + self._oy

    def line(self, x1, y1, x2, y2, colour, width=1.0):  # type: ignore[no-untyped-def]
        a, b = self._px(x1, y1)
        c, d = self._px(x2, y2)
        self.widget.create_line(a, b, c, d, fill=_hex(colour), width=width)

    def polyline(self, points: Sequence[tuple[float, float]], colour: int, width: float = 1.0) -> None:
        """Connected segments as one item (trails: one item per robot, not a hundred)."""
        flat: list[float] = []
        for x, y in points:
            flat.extend(self._px(x, y))
        if len(flat) >= 4:
            self.widget.create_line(*flat, fill=_hex(colour), width=width)

    def circle(self, x, y, r, fill, outline=None):  # type: ignore[no-untyped-def]
        cx, cy = self._px(x, y)
        rp = r / self.scale
        self.widget.create_oval(cx - rp, cy - rp, cx + rp, cy + rp, fill=_hex(fill), outline=_hex(outline))

    def polygon(self, points: Sequence[tuple[float, float]], fill,  # type: ignore[no-untyped-def]
                outline=None):
        flat: list[float] = []
        for x, y in points:
            flat.extend(self._px(x, y))
        if len(flat) >= 6:
            self.widget.create_polygon(*flat, fill=_hex(fill), outline=_hex(outline))

    def rect(self, x1, y1, x2, y2, fill, outline=None):  # type: ignore[no-untyped-def]
        a, b = self._px(min(x1, x2), max(y1, y2))
        c, d = self._px(max(x1, x2), min(y1, y2))
        self.widget.create_rectangle(a, b, c, d, fill=_hex(fill), outline=_hex(outline))

    def _font(self, size: float) -> tuple[Any, int]:
        px = max(6, round(size))
        f = self._fonts.get(px)
        if f is None:
            import tkinter.font

            font = tkinter.font.Font(root=self.widget, family="Helvetica", size=-px)
            f = self._fonts[px] = (font, int(font.metrics("descent")))
        return f

    def text(self, x, y, s, colour, size=10.0):  # type: ignore[no-untyped-def]
        font, descent = self._font(size)
        a, b = self._px(x, y)
        # Tk anchors the bottom of the text box; the baseline sits `descent` pixels above it
        self.widget.create_text(a, b + descent, text=s, fill=_hex(colour), font=font, anchor="sw")


class Viewer:
    """The viewer window around a :class:`Playback`.

    ``dialogs=False`` reports errors in the status line only (tests, automation). Everything the
    buttons do is also a method (:meth:`start`, :meth:`pause`, :meth:`step`, :meth:`restart`,
    :meth:`open_path`, :meth:`set_speed`, :meth:`set_flag`), so the window can be driven directly.
    """

    def __init__(self, playback: Playback, *, root: Any = None, title: str = "tbsim",
                 flags: ViewFlags | None = None, size: tuple[int, int] | None = None,
                 open_scene: Callable[[str], Callable[[], Any]] | None = None,
                 dialogs: bool = True) -> None:
        import tkinter as tk
        from tkinter import ttk

        self.tk = tk
        self.playback = playback
        self.open_scene = open_scene
        self.dialogs = dialogs
        self.title = title
        self.root = root if root is not None else open_root()
        self.root.title(title)
        self._after: Any = None
        self._closed = False
        self._shown_error: BaseException | None = None
        self.frames_drawn = 0
        flags = flags or ViewFlags.from_settings(playback.kernel.scene.settings)
        self.flag_vars = {name: tk.BooleanVar(self.root, value=getattr(flags, name))
                          for name in ("robot_ids", "robot_trails", "robot_state", "object_info")}
        self.speed_var = tk.StringVar(self.root, value=speed_label(playback.speed))

        self._build_menus()
        bar = ttk.Frame(self.root, padding=(4, 2))
        bar.pack(side="top", fill="x")
        self.run_button = ttk.Button(bar, text="Start", width=7, command=self.toggle)
        self.run_button.pack(side="left")
        ttk.Button(bar, text="Step", width=6, command=self.step).pack(side="left", padx=2)
        ttk.Button(bar, text="Restart", width=8, command=self.restart).pack(side="left", padx=2)
        ttk.Label(bar, text="  Speed").pack(side="left")
        box = ttk.Combobox(bar, textvariable=self.speed_var, width=8, state="readonly",
                           values=[speed_label(s) for s in SPEEDS])
        box.pack(side="left", padx=2)
        box.bind("<<ComboboxSelected>>", lambda e: self._speed_chosen())
        for name, label in (("robot_ids", "IDs"), ("robot_trails", "Trails"),
                            ("robot_state", "State"), ("object_info", "Info")):
            ttk.Checkbutton(bar, text=label, variable=self.flag_vars[name],
                            command=self.redraw).pack(side="left", padx=2)

        self.status = tk.StringVar(self.root, value="")
        self.status_label = ttk.Label(self.root, textvariable=self.status, anchor="w", padding=(6, 2))
        self.status_label.pack(side="bottom", fill="x")

        settings = playback.kernel.scene.settings
        w, h = size or self._default_size(settings)
        self.canvas = tk.Canvas(self.root, width=w, height=h, highlightthickness=0,
                                background=_hex(settings.background))
        self.canvas.pack(side="top", fill="both", expand=True)
        self.canvas.bind("<Configure>", lambda e: self.redraw())
        self._bind_keys()
        self.root.protocol("WM_DELETE_WINDOW", self.close)
        self.redraw()
        self._schedule(FRAME_MS)

    # -- construction helpers -------------------------------------------------------------------
    @staticmethod
    def _default_size(settings: Any) -> tuple[int, int]:
        if getattr(settings, "window_size", None):
            return tuple(int(v) for v in settings.window_size)  # type: ignore[return-value]
        left, right, bottom, top = settings.bounds
        w = 800
        return w, max(100, round(w * (top - bottom) / (right - left)))

    def _build_menus(self) -> None:
        tk = self.tk
        menubar = tk.Menu(self.root)
        file_menu = tk.Menu(menubar, tearoff=False)
        file_menu.add_command(label="Open…", accelerator="Ctrl+O", command=self.ask_open)
        file_menu.add_command(label="Restart", accelerator="R", command=self.restart)
        file_menu.add_separator()
        file_menu.add_command(label="Quit", accelerator="Ctrl+Q", command=self.close)
        menubar.add_cascade(label="File", menu=file_menu)
        run_menu = tk.Menu(menubar, tearoff=False)
        run_menu.add_command(label="Start / Pause", accelerator="Space", command=self.toggle)
        run_menu.add_command(label="Single step", accelerator="S", command=self.step)
        run_menu.add_separator()
        for s in SPEEDS:
            run_menu.add_radiobutton(label=speed_label(s), variable=self.speed_var,
                                     value=speed_label(s), command=self._speed_chosen)
        menubar.add_cascade(label="Run", menu=run_menu)
        view_menu = tk.Menu(menubar, tearoff=False)
        for name, label, key in (("robot_ids", "Robot IDs", "I"), ("robot_trails", "Robot trails", "T"),
                                 ("robot_state", "Robot state", "D"), ("object_info", "Object info", "O")):
            view_menu.add_checkbutton(label=label, accelerator=key, variable=self.flag_vars[name],
                                      command=self.redraw)
        menubar.add_cascade(label="View", menu=view_menu)
        self.root.config(menu=menubar)

    def _bind_keys(self) -> None:
        r = self.root
        r.bind("<space>", lambda e: self.toggle())
        for key in ("s", "<Right>"):
            r.bind(key, lambda e: self.step())
        r.bind("r", lambda e: self.restart())
        r.bind("<Control-o>", lambda e: self.ask_open())
        r.bind("<Control-q>", lambda e: self.close())
        for key, name in (("i", "robot_ids"), ("t", "robot_trails"), ("d", "robot_state"),
                          ("o", "object_info")):
            r.bind(key, lambda e, n=name: self.set_flag(n, not self.flag_vars[n].get()))

    # -- controls -------------------------------------------------------------------------------
    def start(self) -> None:
        self.playback.start()
        self._refresh_controls()

    def pause(self) -> None:
        self.playback.pause()
        self._refresh_controls()

    def toggle(self) -> None:
        self.pause() if self.playback.running else self.start()

    def step(self) -> int:
        n = self.playback.single_step()
        self.redraw()
        self._after_steps()
        return n

    def restart(self) -> None:
        try:
            self.playback.restart()
        except Exception as exc:  # the file changed on disk and no longer loads
            self._report_load_error(exc)
            return
        self._shown_error = None
        self._refresh_controls()
        self.redraw()

    def set_speed(self, speed: float | None) -> None:
        self.speed_var.set(speed_label(speed))
        self.playback.set_speed(speed)
        self._refresh_controls()

    def _speed_chosen(self) -> None:
        label = self.speed_var.get()
        for s in SPEEDS:
            if speed_label(s) == label:
                self.playback.set_speed(s)
        self._refresh_controls()

    def flags(self) -> ViewFlags:
        return ViewFlags(**{name: var.get() for name, var in self.flag_vars.items()})

    def set_flag(self, name: str, value: bool) -> None:
        self.flag_vars[name].set(value)
        self.redraw()

    def ask_open(self) -> None:
        from tkinter import filedialog

        path = filedialog.askopenfilename(parent=self.root, title="Open a description file",
                                          filetypes=[("TeamBots descriptions", "*.dsc"),
                                                     ("All files", "*")])
        if path:
            self.open_path(path)

    def open_path(self, path: str) -> bool:
        """Load another .dsc (paused); on an error the current scene stays and it is reported."""
        if self.open_scene is None:
            return False
        try:
            self.playback.open(self.open_scene(path))
        except Exception as exc:
            self._report_load_error(exc)
            return False
        self.root.title(f"{os.path.basename(path)} — tbsim")
        settings = self.playback.kernel.scene.settings
        self.canvas.configure(background=_hex(settings.background))
        for name, var in self.flag_vars.items():
            var.set(getattr(ViewFlags.from_settings(settings), name))
        self._shown_error = None
        self._refresh_controls()
        self.redraw()
        return True

    def close(self) -> None:
        if self._closed:
            return
        self._closed = True
        if self._after is not None:
            try:
                self.root.after_cancel(self._after)
            except Exception:
                pass
        self.playback.close()
        self.root.destroy()

    # -- the loop -------------------------------------------------------------------------------
    def _schedule(self, ms: float) -> None:
        if not self._closed:
            self._after = self.root.after(max(1, int(ms)), self.tick)

    def _schedule_after_idle(self, ms: float) -> None:
        # Tk repaints in idle callbacks, which never run while a timer is always due: so wait for
        # the repaint (and whatever input arrived) before arming the next tick
        if not self._closed:
            self._after = self.root.after_idle(self._schedule, ms)

    def tick(self) -> int:
        """One turn of the loop: run the due steps, redraw if anything moved, reschedule."""
        t0 = time.monotonic()
        n = 0
        if self.playback.running:
            n = self.playback.tick(STEP_BUDGET_S)
            if n:
                self.redraw()
            self._after_steps()
        else:
            self._update_status()
        spent_ms = (time.monotonic() - t0) * 1000.0
        if self.playback.running:
            # "fastest" hands control back almost at once, so input is handled between slices
            delay = 1 if self.playback.speed is None else FRAME_MS - spent_ms
            self._schedule_after_idle(delay)
        else:
            self._schedule(100)
        return n

    def _after_steps(self) -> None:
        pb = self.playback
        if pb.error is not None and pb.error is not self._shown_error:
            self._shown_error = pb.error
            self._refresh_controls()
            if self.dialogs:
                from tkinter import messagebox

                messagebox.showerror("tbsim: the run stopped", pb.error_text(), parent=self.root)
        elif not pb.running:
            self._refresh_controls()
        self._update_status()

    def _report_load_error(self, exc: BaseException) -> None:
        fmt = getattr(exc, "format", None)
        text = fmt() if callable(fmt) else f"{type(exc).__name__}: {exc}"
        self.status.set(text.splitlines()[0] if text else "error")
        if self.dialogs:
            from tkinter import messagebox

            messagebox.showerror("tbsim: cannot load", text, parent=self.root)

    def _refresh_controls(self) -> None:
        pb = self.playback
        self.run_button.configure(text="Pause" if pb.running else "Start",
                                  state="disabled" if pb.finished or pb.error else "normal")
        self._update_status()

    def _update_status(self) -> None:
        pb = self.playback
        text = pb.status_text()
        if pb.error is not None:
            first = pb.error_text().splitlines()[0]
            text = f"{text}   —   {first}"
        self.status.set(text)

    def redraw(self) -> None:
        """Draw the current world (all items are replaced; about a hundred for a soccer game)."""
        if self._closed:
            return
        c = self.canvas
        w, h = max(1, c.winfo_width()), max(1, c.winfo_height())
        if w <= 1 or h <= 1:  # not mapped yet: use the requested size
            w, h = int(c.cget("width")), int(c.cget("height"))
        c.delete("all")
        settings = self.playback.kernel.scene.settings
        canvas = TkCanvas(c, tuple(settings.bounds), w, h)
        draw_world(self.playback.world, canvas, self.flags(), settings.background,
                   self.playback.sim_time())
        self.frames_drawn += 1
        self._update_status()

    def run(self) -> None:
        """Hand control to Tk until the window is closed."""
        self.root.mainloop()
