"""``tbsim new soccer|forage|shooting|interception FILE.dsc``: write a commented starter scene.

Each starter is a small, runnable scene in the TeamBots .dsc language, with a comment on every
line that says what it does, so that a new user starts from a file that ``tbsim check`` accepts
and ``tbsim run`` plays, and changes it one line at a time (docs/dsc.md is the reference).
"""

from __future__ import annotations

import argparse
import os

from tbsim.errors import TbsimError

_HEAD = """\
// {title}
// Written by `tbsim new {kind}`. Check it with `tbsim check {name}`, play it with
// `tbsim run {name}` (add --gui to watch it, --record game.html for a replay).
// The language: docs/dsc.md. What a class is and reads: `tbsim plugins --describe CLASS`.
// '//' (in fact any '/') starts a comment that runs to the end of the line. A statement may
// run over several lines; lengths are in metres, times in milliseconds, angles in radians,
// colours are xRRGGBB.
"""

_SOCCER_FIELD = """\
// The field: the stock SoccerBots one. It draws the pitch and keeps the ball in; the four big
// invisible obstacles round off its corners.
//     class                                      x      y     theta radius colour1 colour2 vision
object EDU.gatech.cc.is.simulation.SocFieldSmallSim 0 0 0 0 x009000 x000000 0
object EDU.gatech.cc.is.simulation.ObstacleInvisibleSim 2.047 1.4396 0 1.0 x000000 x000000 0
object EDU.gatech.cc.is.simulation.ObstacleInvisibleSim -2.047 1.4396 0 1.0 x000000 x000000 0
object EDU.gatech.cc.is.simulation.ObstacleInvisibleSim 2.047 -1.4396 0 1.0 x000000 x000000 0
object EDU.gatech.cc.is.simulation.ObstacleInvisibleSim -2.047 -1.4396 0 1.0 x000000 x000000 0

// The ball: vision class 3 is how the robots find it (the first object of class 3 is the ball).
object EDU.gatech.cc.is.simulation.GolfBallNoiseSim 0 0 0 0.02 xF0B000 x000000 3
"""

_SETTINGS_SOCCER = """\
// The SoccerBots field: 2.74 x 1.525 m plus a margin (left right bottom top, metres).
bounds -1.47 1.47 -.8625 .8625
// Every random number of the game follows from this seed: same seed, same game.
seed 3
// Stop after this much simulated time (ms); 0 or less: never.
timeout {timeout}
// The simulation step (ms). `maxtimestep` sets the same value.
maxtimestep 50
// The window's background colour (green).
background x009000
"""

SOCCER = _HEAD + "\n" + _SETTINGS_SOCCER.replace("{timeout}", "60000 // one minute") + """
""" + _SOCCER_FIELD + """
// The teams. A robot line names the body (SocSmallSim, a SoccerBots player) and the control
// system that drives it, then x y theta, two colours and the vision class (1 and 2 tell the two
// teams apart). Robots with x < 0 play West and attack the East goal.
// Try another team: `tbsim plugins` lists them (BasicTeam, AIKHomoG, Kechze, SchemaDemo, ...).
//    body                                     control    x     y    theta colour1 colour2 vision
robot EDU.gatech.cc.is.abstractrobot.SocSmallSim BasicTeam -1.2 0 0 xEAEA00 xFFFFFF 1
robot EDU.gatech.cc.is.abstractrobot.SocSmallSim BasicTeam -.5 0 0 xEAEA00 xFFFFFF 1
robot EDU.gatech.cc.is.abstractrobot.SocSmallSim BasicTeam -.15 .5 0 xEAEA00 xFFFFFF 1
robot EDU.gatech.cc.is.abstractrobot.SocSmallSim BasicTeam -.15 0 0 xEAEA00 xFFFFFF 1
robot EDU.gatech.cc.is.abstractrobot.SocSmallSim BasicTeam -.15 -.5 0 xEAEA00 xFFFFFF 1

robot EDU.gatech.cc.is.abstractrobot.SocSmallSim SchemaDemo 1.2 0 0 xFF0000 x0000FF 2
robot EDU.gatech.cc.is.abstractrobot.SocSmallSim SchemaDemo .5 0 0 xFF0000 x0000FF 2
robot EDU.gatech.cc.is.abstractrobot.SocSmallSim SchemaDemo .15 .5 0 xFF0000 x0000FF 2
robot EDU.gatech.cc.is.abstractrobot.SocSmallSim SchemaDemo .15 0 0 xFF0000 x0000FF 2
robot EDU.gatech.cc.is.abstractrobot.SocSmallSim SchemaDemo .15 -.5 0 xFF0000 x0000FF 2
"""

FORAGE = _HEAD + """
// A 10 x 10 m arena (left right bottom top, metres).
bounds -5 5 -5 5
// Every random number of the run follows from this seed.
seed 3
// Stop after two minutes of simulated time (ms).
timeout 120000
// The simulation step (ms).
timestep 100
// The window's size in pixels, and its background colour.
windowsize 500 500
background xFFFFFF

// Two foraging robots (MultiForageN150Sim bodies) with TeamBots' stock forage team: they wander,
// pick up attractors and carry them home to (0, 0). Vision class 2 is what the others see them as.
//    body                                              control       x    y   theta colours    vision
robot EDU.gatech.cc.is.abstractrobot.MultiForageN150Sim Forage.forage 0 -1.5 0 x000000 xFF0000 2
robot EDU.gatech.cc.is.abstractrobot.MultiForageN150Sim Forage.forage 0 1.5 0 x000000 xFF0000 2

// Obstacles: x y theta radius. Robots steer round anything of vision class 2.
object EDU.gatech.cc.is.simulation.ObstacleSim -2.0 -1.0 0 0.30 xC0C0C0 x000000 2
object EDU.gatech.cc.is.simulation.ObstacleSim 2.3 1.8 0 0.30 xC0C0C0 x000000 2
object EDU.gatech.cc.is.simulation.ObstacleSim 3.5 -2 0 0.25 xC0C0C0 x000000 2

// Things to collect: attractors (vision class 0), radius 0.0762 m (3 inches).
object EDU.gatech.cc.is.simulation.AttractorSim 2.7 0.00 0 0.0762 x0000FF x000000 0
object EDU.gatech.cc.is.simulation.AttractorSim 0.7 1.00 0 0.0762 x0000FF x000000 0
object EDU.gatech.cc.is.simulation.AttractorSim 0.5 -3.0 0 0.0762 x0000FF x000000 0
object EDU.gatech.cc.is.simulation.AttractorSim 0.0 2.70 0 0.0762 x0000FF x000000 0
// A squiggle ball wanders about on its own.
object EDU.gatech.cc.is.simulation.SquiggleBallSim 0.9 1.80 0 0.0762 xFFA000 x000000 0
"""

_LEARNER = """\
// The learner's settings: a `dictionary` line is KEY VALUE (the value is the rest of the line).
// Every key can also be given on the command line with --set KEY=VALUE. A misspelt key is
// reported by `tbsim check`; `tbsim plugins --describe {control}` lists every key it reads.
dictionary algorithm sarsa
dictionary alpha {alpha}
dictionary gamma 0.93
dictionary lambda 0.9
dictionary epsilon 0.1
dictionary tilings 8
"""

SHOOTING = _HEAD + "\n" + _SETTINGS_SOCCER.replace(
    "{timeout}", "9999999 // the referee ends the run after its episodes") + """
// Leng & Lim (2011) scenario A: one attacker learns to shoot past a goalie. The referee object
// (last in the file) runs many short episodes; it reads these keys
// (`tbsim plugins --describe ShootingReferee`):
dictionary episodes 50
dictionary max_steps 200
dictionary reward_goal 100
dictionary reward_step -1
// The goalie: tracking (follows the ball's y) or patrol (moves between the posts).
dictionary goalie tracking
""" + _LEARNER.replace("{control}", "LearningShooter").replace("{alpha}", "0.1") + """
""" + _SOCCER_FIELD + """
// The attacker (West: x < 0) and the goalie (East). The referee places them every episode.
robot EDU.gatech.cc.is.abstractrobot.SocSmallSim LearningShooter -0.5 0 0 xEAEA00 xFFFFFF 1
robot EDU.gatech.cc.is.abstractrobot.SocSmallSim ScriptedGoalie 1.2 0 0 xFF0000 x0000FF 2

// The episode referee: it must be the LAST object, so that it judges each step after the physics.
object tbsim.scenarios.ShootingReferee 0 0 0 0 xFFFFFF x000000 0
"""

INTERCEPTION = _HEAD + "\n" + _SETTINGS_SOCCER.replace(
    "{timeout}", "9999999 // the referee ends the run after its episodes") + """
// Leng & Lim (2011) scenario B: one player learns to intercept a kicked ball. The referee object
// (last in the file) runs many episodes; it reads these keys
// (`tbsim plugins --describe InterceptionReferee`):
dictionary episodes 20
dictionary max_steps 600
dictionary reward_step -0.1
// true: draw the ball's launch speed and heading anew every episode.
dictionary randomise_launch false
""" + _LEARNER.replace("{control}", "LearningInterceptor").replace("{alpha}", "0.007") + """
""" + _SOCCER_FIELD + """
// The player. The referee places it and launches the ball every episode.
robot EDU.gatech.cc.is.abstractrobot.SocSmallSim LearningInterceptor -0.5 -0.3 0 xEAEA00 xFFFFFF 1

// The episode referee: it must be the LAST object, so that it judges each step after the physics.
object tbsim.scenarios.InterceptionReferee 0 0 0 0 xFFFFFF x000000 0
"""

STARTERS = {
    "soccer": ("A SoccerBots game: five BasicTeam players (West) against five SchemaDemo (East).",
               SOCCER),
    "forage": ("Foraging: two robots collect attractors and bring them home.", FORAGE),
    "shooting": ("Learning to shoot past a goalie (Leng & Lim 2011, scenario A).", SHOOTING),
    "interception": ("Learning to intercept a kicked ball (Leng & Lim 2011, scenario B).",
                     INTERCEPTION),
}


def starter_text(kind: str, name: str = "FILE.dsc") -> str:
    """The text of a starter scene, as ``tbsim new KIND NAME`` writes it."""
    title, template = STARTERS[kind]
    return template.replace("{title}", title).replace("{kind}", kind).replace("{name}", name)


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "new", help="write a commented starter scene (soccer, forage, shooting, interception)",
        description="Write a commented, runnable starter .dsc scene: "
                    + "; ".join(f"{k}: {t}" for k, (t, _) in STARTERS.items()))
    p.add_argument("kind", choices=tuple(STARTERS), help="what the scene is about")
    p.add_argument("file", metavar="FILE.dsc", help="the file to write")
    p.add_argument("--force", action="store_true", help="overwrite FILE.dsc if it exists")
    p.set_defaults(func=new)


def new(args: argparse.Namespace) -> int:
    if os.path.isdir(args.file):
        raise TbsimError(f"{args.file} is a directory; give the name of the .dsc file to write")
    if os.path.exists(args.file) and not args.force:
        raise TbsimError(f"{args.file} exists; choose another name or add --force to overwrite it")
    text = starter_text(args.kind, os.path.basename(args.file))
    with open(args.file, "w", encoding="utf-8", newline="\n") as handle:
        handle.write(text)
    print(f"wrote {args.file} ({args.kind}); next: tbsim check {args.file} && tbsim run {args.file}")
    return 0
