"""Learning scenarios: episode referees that run many episodes inside one kernel trial.

* :class:`ShootingReferee` — Leng & Lim's shooting past a goalie (spec ``learning.md`` §1.3);
* :class:`InterceptionReferee` — intercepting a kicked ball (§1.4);
* :class:`EpisodeReferee` — the base class, to write new scenarios.

A referee is an ordinary simulated object (registered by the plugin
``tbsim.controllers.learning.plugin``) placed last in a .dsc; the learning controllers of
:mod:`tbsim.controllers.learning` find it and learn from the rewards it hands out.
"""

from tbsim.scenarios.interception import INTERCEPTION_OUTCOMES, InterceptionReferee
from tbsim.scenarios.referee import (
    FINISHED,
    PLAY,
    WAITING,
    WARMUP,
    EpisodeListener,
    EpisodeRecord,
    EpisodeReferee,
    episode_seed,
    find_referee,
)
from tbsim.scenarios.shooting import SHOOTING_OUTCOMES, ShootingReferee

REFEREES = (ShootingReferee, InterceptionReferee)

__all__ = [
    "FINISHED",
    "INTERCEPTION_OUTCOMES",
    "PLAY",
    "REFEREES",
    "SHOOTING_OUTCOMES",
    "WAITING",
    "WARMUP",
    "EpisodeListener",
    "EpisodeRecord",
    "EpisodeReferee",
    "InterceptionReferee",
    "ShootingReferee",
    "episode_seed",
    "find_referee",
]
