"""Scene.dictionary_spans: where a dictionary line's key and value stand, and a "/" that cut the
value short (TeamBots' tokenizer starts a comment at any "/", spec teambots-simulator §2.3)."""

from __future__ import annotations

import pytest

from tbsim import dsc


def _spans(line: str):
    scene = dsc.parse_text(f"timeout 100\n{line}\n", "t.dsc")
    key = line.split()[1]
    return scene, scene.dictionary_spans(key)


@pytest.mark.parametrize("line, value, key_col, value_col, cut_col", [
    ("dictionary alpha 0.1", "0.1", 12, 18, None),
    ("dictionary gamma 0.9 // the discount", "0.9", 12, 18, None),
    ("dictionary debug // nothing", "", 12, 12, None),
    ("dictionary gamma 0.9// glued comment", "0.9", 12, 18, None),
    ("dictionary load_weights results/run000.npz", "results", 12, 25, 32),
    ("dictionary load_weights /abs/file.npz", "", 12, 12, 25),
    ('dictionary load_weights "results/run000.npz"', "results/run000.npz", 12, 25, None),
])
def test_spans(line, value, key_col, value_col, cut_col):
    scene, spans = _spans(line)
    key = line.split()[1]
    assert scene.settings.dictionary_map[key] == value  # TeamBots' reading, unchanged
    assert (spans.key.line, spans.key.col, spans.value.col) == (2, key_col, value_col)
    assert (spans.comment_cut.col if spans.comment_cut else None) == cut_col
    assert spans.line == line


def test_a_key_from_no_line_has_no_spans():
    assert dsc.parse_text("timeout 100\n", "t.dsc").dictionary_spans("alpha") is None
