"""Pass 2's actions: what each statement does to the scene (spec §2.5-§2.8).

The lark parser gives one subtree per top-level item in file order; this module executes them
as TeamBots' ``loadEnvironmentDescription`` does (the last scalar statement wins, the first
``trials`` wins, entities keep file order) and collects the warnings for every place where tbsim
deliberately reads a file differently from TeamBots 2.0e, or where a file looks unintended.
"""

from __future__ import annotations

import math
from dataclasses import replace
from typing import Any

from lark import Token, Tree

from tbsim.errors import SourcePos, TbsimError, TbsimWarning

from .directives import SINGLE_NUMBER, argument, describe_argument
from .javanum import NumberReading, java_int, java_long, read_number
from .model import MAX_ENTITIES, LinearObjectEntity, ObjectEntity, RobotEntity, Scene, Settings
from .preprocessor import Preprocessed, string_value
from .source import SourceText
from .values import decimal_colour, flag_is, hex_colour



def describe_token(token: Token) -> str:
    """How a message names a pass-2 token: ``word 'robot'``, ``number 0.5``, ``string "x"``."""
    if token.type == "NUMBER":
        return f"number {token.value}"
    if token.type == "STRING":
        return f"quoted text {token.value}"
    if token.type == "$END":
        return "the end of the file"
    if token.type == "ORDINARY":
        return f"punctuation {token.value!r}"
    if token.type == "SQ_STRING":
        return f"single-quoted text {token.value}"
    return f"word {token.value!r}"


class _Counted:
    """A warning that stands for every line where the same thing happens (said once, counted)."""

    def __init__(self, message: str, lines: list[int], where: TbsimWarning) -> None:
        self.message, self.lines, self.where = message, lines, where

    def final(self) -> TbsimWarning:
        message = self.message
        if len(self.lines) > 1:
            shown = ", ".join(map(str, self.lines[:5])) + (", ..." if len(self.lines) > 5 else "")
            message += f" [{len(self.lines)} times, lines {shown}]"
        return TbsimWarning(message, self.where.pos, self.where.source_line)


class SceneBuilder:
    """Executes the statements of one file, in order, into a :class:`Scene`."""

    def __init__(self, source: SourceText, pre: Preprocessed, *, skip_extra_args: bool) -> None:
        self.source = source
        self.offsets = pre.offsets
        self.skip_extra_args = skip_extra_args
        self.settings: dict[str, Any] = {}
        self.setting_positions: dict[str, SourcePos] = {}
        self.dictionary: dict[str, str] = {}
        self.dictionary_positions: dict[str, SourcePos] = {}
        self.metadata: dict[str, str] = {}
        self.entities: list[ObjectEntity | LinearObjectEntity | RobotEntity] = []
        self.seed_statements: list[tuple[int, int]] = []
        self.warnings: list[TbsimWarning | _Counted] = []
        self.last_number = 0.0  # StreamTokenizer's nval: what a quoted colour reads (a quirk)
        self.previous: Tree | None = None  # the item before the current one
        self.skipped: list[Token] = []
        self.skip_summary: list[int] | None = None  # lines with skipped extra arguments
        self.unknown_run: list[Token] = []
        self.unknown_seen: dict[str, list[int]] = {}

    # -- positions and messages ------------------------------------------------------------------

    def pos(self, token: Token) -> SourcePos:
        if not self.offsets:
            return SourcePos(self.source.filename, token.line or 1, token.column or 1)
        return self.source.pos(self.offsets.source_offset(token.start_pos or 0))

    def error(self, message: str, token: Token) -> TbsimError:
        return self.source.error(message, self.pos(token))

    def warn(self, message: str, token: Token | None = None, pos: SourcePos | None = None) -> None:
        where = pos if pos is not None else (self.pos(token) if token is not None else None)
        self.warnings.append(self.source.warning(message, where))

    # -- argument values -------------------------------------------------------------------------

    def number(self, token: Token, directive: str, index: int, last: bool) -> float:
        reading = read_number(token.value)
        if not math.isfinite(reading.value):  # TeamBots rejects it too (it becomes a word)
            raise self.error(
                f"{directive}: {describe_argument(directive, index)} {token.value} is too large for"
                f" a double (TeamBots 2.0e writes it as {reading.java_text or 'Infinity'}, a word,"
                " and rejects the file)",
                token,
            )
        self.last_number = reading.value
        if reading.java_text is not None:
            self.warn(self._corruption_message(token.value, reading, directive, index, last), token)
        return reading.value

    def _corruption_message(
        self, text: str, reading: NumberReading, directive: str, index: int, last: bool
    ) -> str:
        if reading.stock_number is None:  # Infinity / NaN: a word to pass 2
            return (
                f"{directive} {text}: TeamBots 2.0e writes this number as {reading.java_text},"
                " a word, and rejects the file; tbsim reads it as written"
            )
        cast = SINGLE_NUMBER.get(directive)
        how = (
            f"its preprocessor writes {reading.java_text} and its reader takes"
            f" {reading.stray_word} for a separate word"
        )
        if cast is not None:
            stock = reading.stock_number
            shown = (
                java_long(stock) if cast == "long" else java_int(stock) if cast == "int" else stock
            )
            return (
                f"{directive} {text}: TeamBots 2.0e reads this as {directive} {shown} ({how});"
                " tbsim reads the number as written"
            )
        effect = "which it ignores" if last else "which shifts the remaining arguments by one"
        return (
            f"{directive}: {describe_argument(directive, index)} {text}: TeamBots 2.0e reads this"
            f" as {reading.stock_number!r} followed by the word {reading.stray_word}, {effect}"
            f" ({how}); tbsim reads the number as written"
        )

    def colour(self, token: Token, directive: str, index: int) -> int:
        if token.type == "NUMBER":
            value = self.number(token, directive, index, last=False)
            text = token.value
            if len(text) > 1 and text.startswith("0") and text.isdigit():
                self.warn(
                    f"{directive}: colour {text} is a decimal number ({java_int(value)},"
                    f" x{decimal_colour(java_int(value)):06X}), as TeamBots reads digits;"
                    f" write x{text[-6:]} for a hexadecimal colour",
                    token,
                )
            return decimal_colour(java_int(value))
        if token.type == "STRING":
            value = decimal_colour(java_int(self.last_number))
            self.warn(
                f"{directive}: quoted text {token.value} in a colour slot: TeamBots reads it as the"
                f" last number read before it ({self.last_number!r}), colour x{value:06X}",
                token,
            )
            return value
        value = hex_colour(token.value)
        if value is None:
            raise self.error(
                f"{directive}: {describe_argument(directive, index)}: bad colour {token.value!r}:"
                " with x and X read as 0 it is not a hexadecimal number up to 7FFFFFFF"
                " (TeamBots 2.0e crashes with a NumberFormatException); write colours as xRRGGBB",
                token,
            )
        return value

    def flag(self, token: Token, directive: str, word: str) -> bool | None:
        """True when the flag's text is ``word``; None (no change) for any other text."""
        text = string_value(token.value) if token.type == "STRING" else token.value
        if flag_is(text, word):
            return True
        if not (flag_is(text, "on") or flag_is(text, "off")):
            self.warn(
                f"{directive}: {text!r} is neither on nor off;"
                " TeamBots leaves the setting unchanged",
                token,
            )
        return None

    # -- the run ---------------------------------------------------------------------------------

    def build(self, tree: Tree, filename: str) -> Scene:
        items = tree.children
        if items and all(item.data == "unknown_word" for item in items):
            first = items[0].children[0]
            line = (self.source.line_text(self.pos(first).line) or "").strip()
            line = line if len(line) <= 60 else line[:57] + "..."
            raise self.error(
                "looks like a tournament team list, not a scene: it has no directive (bounds,"
                f" object, robot, ...), only names, e.g. {line!r}",
                first,
            )
        for item in items:
            if item.data != "unknown_word":
                self._flush_unknown()
            if item.data != "stray":
                self._flush_skipped()
            getattr(self, "on_" + item.data)(item)
            if item.data != "stray":
                self.previous = item
        self._flush_unknown()
        self._flush_skipped()
        if not items:
            self.warn("no statements: the scene is empty", pos=self.source.pos_at(1, 1))
        if len(self.entities) > MAX_ENTITIES:
            self.warn(
                f"{len(self.entities)} entities: TeamBots 2.0e loads at most {MAX_ENTITIES}"
                f" objects and crashes at entity {MAX_ENTITIES + 1} (here); tbsim refuses to run it",
                pos=self.entities[MAX_ENTITIES].pos,
            )
        settings = Settings(**self.settings)
        if self.dictionary or self.metadata:
            settings = replace(
                settings,
                dictionary=tuple(self.dictionary.items()),
                metadata=tuple(self.metadata.items()),
            )
        warnings = [w.final() if isinstance(w, _Counted) else w for w in self.warnings]
        warnings.sort(key=lambda w: (w.pos.line, w.pos.col) if w.pos else (0, 0))
        return Scene(
            path=filename,
            settings=settings,
            entities=tuple(self.entities),
            warnings=tuple(warnings),
            seed_statements=tuple(self.seed_statements),
            setting_positions=tuple(self.setting_positions.items()),
            dictionary_positions=tuple(self.dictionary_positions.items()),
            source_lines=tuple(self.source.text.split("\n")),
        )

    def _flush_unknown(self) -> None:
        """One warning per line of unknown words; a word seen before only adds to a count."""
        if not self.unknown_run:
            return
        run, self.unknown_run = self.unknown_run, []
        lines: dict[int, list[Token]] = {}
        for token in run:
            lines.setdefault(self.pos(token).line, []).append(token)
        for line, tokens in lines.items():
            words = " ".join(t.value for t in tokens)
            if words in self.unknown_seen:
                self.unknown_seen[words].append(line)
                continue
            self.unknown_seen[words] = [line]
            plural = "words" if len(tokens) > 1 else "word"
            self.warnings.append(
                _Counted(
                    f"unknown {plural} {words!r} ignored: not a TeamBots directive"
                    " (TeamBots ignores such words silently)",
                    self.unknown_seen[words],
                    self.source.warning("", self.pos(tokens[0])),
                )
            )

    def _flush_skipped(self) -> None:
        if not self.skipped:
            return
        skipped, self.skipped = self.skipped, []
        directive = self._directive_of(self.previous)
        line = self.pos(skipped[0]).line
        if self.skip_summary is not None:
            self.skip_summary.append(line)
            return
        values = " ".join(t.value for t in skipped)
        self.skip_summary = [line]
        self.warnings.append(
            _Counted(
                f"{directive}: skipped {len(skipped)} extra"
                f" argument{'s' if len(skipped) > 1 else ''}"
                f" ({values}) after its last one (skip_extra_args); TeamBots 2.0e rejects them",
                self.skip_summary,
                self.source.warning("", self.pos(skipped[0])),
            )
        )

    @staticmethod
    def _directive_of(item: Tree | None) -> str:
        """The directive an item is, as messages spell it; "" for unknown words and strays."""
        if item is None or item.data in ("unknown_word", "stray"):
            return ""
        return "view_robot_IDs" if item.data == "view_robot_ids" else str(item.data)

    # -- top-level oddities ----------------------------------------------------------------------

    def on_unknown_word(self, item: Tree) -> None:
        self.unknown_run.append(item.children[0])

    def on_stray(self, item: Tree) -> None:
        token = item.children[0]
        previous = self.previous
        directive = self._directive_of(previous)
        if directive and token.type == "NUMBER" and self.skip_extra_args:
            self.last_number = read_number(token.value).value
            self.skipped.append(token)
            return
        got = describe_token(token)
        if directive:
            count = len(previous.children) - 1 if previous is not None else 0
            name = argument(directive, count - 1)[0]
            after = f" ({name})" if name else ""
            hint = (
                "; skip_extra_args (--skip-extra-args) skips extra numbers"
                if token.type == "NUMBER"
                else ""
            )
            message = (
                f"{directive}: too many arguments: {got} follows its last argument{after},"
                f" where a new directive must start (TeamBots 2.0e: bad format){hint}"
            )
        elif previous is not None and previous.data == "unknown_word":
            word = previous.children[0].value
            message = (
                f"{got} where a directive must start; the word {word!r} before it is not a"
                f" directive (TeamBots 2.0e: bad format near {word!r})"
            )
        else:
            message = f"{got} where a directive must start (TeamBots 2.0e: bad format)"
        raise self.error(message, token)

    # -- entities --------------------------------------------------------------------------------

    def on_object(self, item: Tree) -> None:
        kw, cls, *rest = item.children
        d = "object"
        x = self.number(rest[0], d, 1, False)
        y = self.number(rest[1], d, 2, False)
        theta = self.number(rest[2], d, 3, False)
        radius = self.number(rest[3], d, 4, False)
        fg = self.colour(rest[4], d, 5)
        bg = self.colour(rest[5], d, 6)
        vision = java_int(self.number(rest[6], d, 7, True))
        self.entities.append(
            ObjectEntity(cls.value, x, y, theta, radius, fg, bg, vision, self.pos(kw))
        )

    def on_linearobject(self, item: Tree) -> None:
        kw, cls, *rest = item.children
        d = "linearobject"
        x1 = self.number(rest[0], d, 1, False)
        y1 = self.number(rest[1], d, 2, False)
        x2 = self.number(rest[2], d, 3, False)
        y2 = self.number(rest[3], d, 4, False)
        radius = self.number(rest[4], d, 5, False)
        fg = self.colour(rest[5], d, 6)
        bg = self.colour(rest[6], d, 7)
        vision = java_int(self.number(rest[7], d, 8, True))
        self.entities.append(
            LinearObjectEntity(cls.value, x1, y1, x2, y2, radius, fg, bg, vision, self.pos(kw))
        )

    def on_robot(self, item: Tree) -> None:
        kw, robot_cls, control_cls, *rest = item.children
        d = "robot"
        x = self.number(rest[0], d, 2, False)
        y = self.number(rest[1], d, 3, False)
        theta = self.number(rest[2], d, 4, False)
        fg = self.colour(rest[3], d, 5)
        bg = self.colour(rest[4], d, 6)
        vision = java_int(self.number(rest[5], d, 7, True))
        self.entities.append(
            RobotEntity(
                robot_cls.value,
                control_cls.value,
                x,
                y,
                theta,
                fg,
                bg,
                vision,
                self.pos(kw),
                self.pos(control_cls),
            )
        )

    # -- scalar directives -----------------------------------------------------------------------

    def set(self, name: str, value: Any, item: Tree) -> None:
        """Set a Settings field (the last statement wins) and remember where it was set."""
        self.settings[name] = value
        self.setting_positions[name] = self.pos(item.children[0])

    def _one_number(self, item: Tree) -> float:
        return self.number(item.children[1], str(item.data), 0, True)

    def on_bounds(self, item: Tree) -> None:
        args = item.children[1:]
        bounds = tuple(self.number(tok, "bounds", i, i == 3) for i, tok in enumerate(args))
        self.set("bounds", bounds, item)

    def on_seed(self, item: Tree) -> None:
        value = java_long(self._one_number(item))
        if self.entities:
            self.warn(
                f"seed after {len(self.entities)} entities: TeamBots gives the entities before it"
                " seeds counted from -1 (or from the previous seed)",
                item.children[0],
            )
        self.set("seed", value, item)
        self.seed_statements.append((len(self.entities), value))

    def on_time(self, item: Tree) -> None:
        self.set("time", self._one_number(item), item)

    def on_timeout(self, item: Tree) -> None:
        self.set("timeout", java_long(self._one_number(item)), item)

    def on_timestep(self, item: Tree) -> None:
        self.set("timestep", java_long(self._one_number(item)), item)

    on_maxtimestep = on_timestep  # TeamBots treats maxtimestep as timestep (spec §2.7)

    def on_trials(self, item: Tree) -> None:
        token = item.children[1]
        value = java_int(self._one_number(item))
        if value < 0:
            raise self.error(
                f"trials: the number of trials must not be negative, got {token.value}"
                " (TeamBots 2.0e: bad format near 'trials')",
                token,
            )
        if "trials" in self.settings:
            first = self.setting_positions["trials"]
            self.warn(
                f"trials: only the first trials statement counts (line {first.line});"
                " TeamBots ignores this one",
                item.children[0],
            )
            return
        self.set("trials", value, item)

    def on_windowsize(self, item: Tree) -> None:
        width, height = item.children[1:]
        size = (
            java_int(self.number(width, "windowsize", 0, False)),
            java_int(self.number(height, "windowsize", 1, True)),
        )
        self.set("window_size", size, item)

    def on_background(self, item: Tree) -> None:
        self.set("background", self.colour(item.children[1], "background", 0), item)

    def on_background_image(self, item: Tree) -> None:
        token = item.children[1]
        name = string_value(token.value) if token.type == "STRING" else token.value
        self.set("background_image", name, item)

    def on_graphics(self, item: Tree) -> None:
        if self.flag(item.children[1], "graphics", "off"):
            self.set("graphics", False, item)

    def _view_flag(self, item: Tree) -> None:
        name = str(item.data)  # the rule, and the Settings field, of a view_* directive
        directive = "view_robot_IDs" if name == "view_robot_ids" else name
        if self.flag(item.children[1], directive, "on"):
            self.set(name, True, item)

    on_view_robot_trails = on_view_robot_ids = on_view_robot_state = _view_flag
    on_view_object_info = on_view_icons = _view_flag

    def on_vision_noise(self, item: Tree) -> None:
        mean, stddev, seed = item.children[1:]
        noise = (
            self.number(mean, "vision_noise", 0, False),
            self.number(stddev, "vision_noise", 1, False),
            java_long(self.number(seed, "vision_noise", 2, True)),
        )
        self.set("vision_noise", noise, item)

    def on_dictionary(self, item: Tree) -> None:
        keyword, key, value = item.children
        if keyword.value != "dictionary":
            self.warn(
                f"{keyword.value!r} is not written in lower case: TeamBots' preprocessor leaves the"
                " line alone, so only the first token after the key is stored and the rest of the"
                " line is read as statements",
                keyword,
            )
        self.setting_positions[f"dictionary {key.value}"] = self.pos(key)
        self.dictionary[key.value] = (
            string_value(value.value) if value.type == "STRING" else value.value
        )
        self.dictionary_positions[key.value] = self.pos(keyword)

    # -- the UCM tournament fork -----------------------------------------------------------------

    def _ucm(self, item: Tree) -> None:
        keyword, token = item.children
        directive = str(item.data)
        if token.type == "STRING":
            value = string_value(token.value)
        else:
            value = token.value
        self.metadata[directive] = value
        stock = (
            "ignores it and its argument"
            if directive in ("westname", "eastname") and token.type == "WORD"
            else "rejects the file at this line"
        )
        self.warn(
            f"{directive}: a directive of the UCM tournament fork, not of TeamBots 2.0e, which"
            f" {stock}; kept as metadata, with no effect",
            keyword,
        )

    on_logtime = on_logfilename = on_westname = on_eastname = _ucm
