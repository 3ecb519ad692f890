"""tbsim: TeamBots' TBSim simulator and SoccerBots, reborn in Python.

TeamBots is Copyright (c) 1999, 2000 Tucker Balch, Georgia Tech Research Corporation (GTRC)
and Carnegie Mellon University (CMU). tbsim is a derivative work that reproduces its behaviour,
constants and file format; see README.md and COPYRIGHT_TeamBots.txt.
"""

__version__ = "0.1.0"

ACKNOWLEDGEMENT = (
    "tbsim reimplements TeamBots 2.0e. TeamBots is Copyright (c) 1999, 2000 "
    "Tucker Balch, GTRC and CMU. All rights reserved."
)

from tbsim import _checkout  # noqa: E402

_checkout.map_top_level_folders(__path__[0])
