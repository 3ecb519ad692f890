"""The TeamBots 2.0e ``.dsc`` description language: a reader faithful to TBSim, and its model.

``load(path)`` / ``parse_text(text)`` give a :class:`Scene`: settings and entities in file order,
plus the warnings for every place where tbsim deliberately reads the file differently from
TeamBots 2.0e (spec §2.11). Problems are :class:`tbsim.errors.TbsimError` with a position.
The grammar (``dsc.lark``) is shipped in this package and parsed with lark (LALR).
"""

from __future__ import annotations

from .model import (
    Entity,
    LinearObjectEntity,
    ObjectEntity,
    RobotEntity,
    Scene,
    Settings,
    colour_text,
    rgb,
)
from .reader import load, parse_text
from .template import fill_template

__all__ = [
    "Entity",
    "LinearObjectEntity",
    "ObjectEntity",
    "RobotEntity",
    "Scene",
    "Settings",
    "colour_text",
    "fill_template",
    "load",
    "parse_text",
    "rgb",
]
