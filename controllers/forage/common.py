"""Small helpers the forage teams share: building weighted sums, selections and state machines."""

from __future__ import annotations

from collections.abc import Iterable, Mapping

from tbsim.controllers.clay import (
    Node,
    VectorNode,
    d_Select_i,
    i_FSA_ba,
    v_Select_vai,
    v_StaticWeightedSum_va,
)

#: the N150's body radius, which the teams add their safety margins to
N150_RADIUS = 0.247
#: the N150's MAX_TRANSLATION
N150_MAX_SPEED = 0.508


def weighted_sum(*terms: tuple[VectorNode, float]) -> v_StaticWeightedSum_va:
    """``WSUM [node × weight, ...]`` with the terms in slot order."""
    wsum = v_StaticWeightedSum_va()
    for node, weight in terms:
        wsum.add_term(node, weight)
    return wsum


def select(fsa: Node, by_state: Mapping[int, Node]) -> v_Select_vai:
    """``SELECT(fsa) [state: node, ...]``."""
    sel = v_Select_vai(fsa)  # type: ignore[arg-type]
    for state, node in by_state.items():
        sel.embedded[state] = node
    return sel


def dselect(fsa: Node, by_state: Mapping[int, float]) -> d_Select_i:
    """``DSELECT(fsa) [state: number, ...]`` (unset states give 0.0)."""
    sel = d_Select_i(fsa)  # type: ignore[arg-type]
    for state, v in by_state.items():
        sel.values[state] = v
    return sel


def state_machine(edges: Iterable[tuple[int, Node, int]]) -> i_FSA_ba:
    """An FSA in state 0 with ``(state, trigger, next)`` edges, in the order given."""
    fsa = i_FSA_ba()
    for state, trigger, nxt in edges:
        fsa.add_edge(state, trigger, nxt)
    return fsa
