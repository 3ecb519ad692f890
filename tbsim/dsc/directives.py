"""The directive table: each directive's arguments, their names and types (spec §2.6, §2.7).

Messages name a directive and the argument at fault ("robot: argument 8 (visionclass) must be
a number"), so the names here are the ones the TeamBots documentation and files use.
"""

from __future__ import annotations

#: Argument kinds: num (a number), class (a class name, a word), colour (hex word or number),
#: flag (any token but a number), word, name (word or string), any (any token).
ARGUMENTS: dict[str, tuple[tuple[str, str], ...]] = {
    "object": (
        ("class", "class"),
        ("x", "num"),
        ("y", "num"),
        ("theta", "num"),
        ("radius", "num"),
        ("colour1", "colour"),
        ("colour2", "colour"),
        ("visionclass", "num"),
    ),
    "linearobject": (
        ("class", "class"),
        ("x1", "num"),
        ("y1", "num"),
        ("x2", "num"),
        ("y2", "num"),
        ("radius", "num"),
        ("colour1", "colour"),
        ("colour2", "colour"),
        ("visionclass", "num"),
    ),
    "robot": (
        ("robotclass", "class"),
        ("controlclass", "class"),
        ("x", "num"),
        ("y", "num"),
        ("theta", "num"),
        ("colour1", "colour"),
        ("colour2", "colour"),
        ("visionclass", "num"),
    ),
    "bounds": (("left", "num"), ("right", "num"), ("bottom", "num"), ("top", "num")),
    "seed": (("seed", "num"),),
    "time": (("accel_rate", "num"),),
    "timeout": (("milliseconds", "num"),),
    "timestep": (("milliseconds", "num"),),
    "maxtimestep": (("milliseconds", "num"),),
    "trials": (("trials", "num"),),
    "windowsize": (("width", "num"), ("height", "num")),
    "background": (("colour", "colour"),),
    "background_image": (("file", "any"),),
    "graphics": (("on/off", "flag"),),
    "view_robot_trails": (("on/off", "flag"),),
    "view_robot_IDs": (("on/off", "flag"),),
    "view_robot_state": (("on/off", "flag"),),
    "view_object_info": (("on/off", "flag"),),
    "view_icons": (("on/off", "flag"),),
    "vision_noise": (("mean", "num"), ("stddev", "num"), ("seed", "num")),
    "dictionary": (("key", "word"), ("value", "name")),
    "logtime": (("milliseconds", "num"),),
    "logfilename": (("file", "name"),),
    "westname": (("name", "name"),),
    "eastname": (("name", "name"),),
}

KIND_TEXT = {
    "num": "a number",
    "class": "a class name (a word)",
    "colour": "a colour (xRRGGBB or a decimal number)",
    "flag": "a word (on or off)",
    "word": "a word",
    "name": "a word or a quoted text",
    "any": "a word, number or quoted text",
}

#: The UCM ISBC tournament fork's directives (spec §2.11 item 1): metadata, no effect.
UCM_DIRECTIVES = ("logtime", "logfilename", "westname", "eastname")

#: Directives that take one number, for scientific-notation messages ("seed 1").
SINGLE_NUMBER = {
    "seed": "long",
    "timeout": "long",
    "timestep": "long",
    "maxtimestep": "long",
    "trials": "int",
    "time": "double",
    "logtime": "double",
}


def argument(directive: str, index: int) -> tuple[str, str]:
    """(name, kind) of a directive's argument ``index`` (0-based); past the end: ("", "")."""
    args = ARGUMENTS.get(directive, ())
    return args[index] if 0 <= index < len(args) else ("", "")


def describe_argument(directive: str, index: int) -> str:
    """``argument 8 (visionclass)``: how messages name an argument."""
    name, _ = argument(directive, index)
    return f"argument {index + 1} ({name})" if name else f"argument {index + 1}"
