"""Clay: TeamBots' behaviour-composition library (the part the stock soccer teams need).

A behaviour is a graph of nodes evaluated at the robot's time stamp: perceptual nodes read the
robot's sensors (:mod:`.soccer`), motor-schema nodes turn them into vectors and combine them
(:mod:`.combinators`), and the caching rules of :mod:`.node` make every node compute at most
once per step. SchemaDemo (:mod:`tbsim.controllers.soccer.schemademo`) is the worked example. New nodes
(for instance the forage domain's) subclass the bases in :mod:`.node`.
"""

from tbsim.controllers.clay.combinators import (
    i_Merge_ba,
    v_Average_vv,
    v_Avoid_va,
    v_LinearAttraction_v,
    v_Select_vai,
    v_StaticWeightedSum_va,
    v_Swirl_vv,
)
from tbsim.controllers.clay.node import (
    MAX_EMBEDDED,
    BooleanNode,
    CachedVectorNode,
    IntNode,
    Node,
    VectorArrayNode,
    VectorNode,
)
from tbsim.controllers.clay.soccer import (
    b_And_bb,
    b_BehindBall_r,
    b_Shorter_vv,
    b_CanKick_r,
    v_Ball_r,
    v_OurGoal_r,
    v_SweetSpot_r,
    v_TheirGoal_r,
    va_Opponents_r,
    va_Teammates_r,
)

__all__ = [
    "MAX_EMBEDDED",
    "BooleanNode",
    "CachedVectorNode",
    "IntNode",
    "Node",
    "VectorArrayNode",
    "VectorNode",
    "b_And_bb",
    "b_BehindBall_r",
    "b_Shorter_vv",
    "b_CanKick_r",
    "i_Merge_ba",
    "v_Average_vv",
    "v_Avoid_va",
    "v_Ball_r",
    "v_LinearAttraction_v",
    "v_OurGoal_r",
    "v_Select_vai",
    "v_StaticWeightedSum_va",
    "v_SweetSpot_r",
    "v_Swirl_vv",
    "v_TheirGoal_r",
    "va_Opponents_r",
    "va_Teammates_r",
]

# The forage teams' nodes (forage spec §4).
from tbsim.controllers.clay.forage import (  # noqa: E402
    b_Close_vv,
    b_Equal_i,
    b_NonNegative_s,
    b_NonZero_v,
    b_Not_s,
    b_Persist_s,
    b_WatchDog_s,
    d_Select_i,
    i_FSA_ba,
    i_InGripper_r,
    v_Closest_va,
    v_FixedPoint_,
    v_GlobalPosition_r,
    v_GlobalToEgo_rv,
    v_Noise_,
    v_Swirl_vav,
    va_Add_vav,
    va_FilterOutClose_vva,
    va_Merge_vava,
    va_Obstacles_r,
    va_PersistBlend_va,
    va_Subtract_vav,
    va_VisualObjects_r,
)
from tbsim.controllers.clay.forage import __all__ as _forage_all  # noqa: E402

__all__ += _forage_all

# The capture-the-flag teams' nodes.
from tbsim.controllers.clay.ctf import v_Avoid_v  # noqa: E402

__all__ += ["v_Avoid_v"]
