"""Reading stays linear and bounded, with documented caps that give errors (issue 18)."""

from __future__ import annotations

import os

import pytest

from tbsim.dsc import load, parse_text
from tbsim.dsc.preprocessor import MAX_EXPANSION_GROWTH
from tbsim.dsc.reader import MAX_FILE_BYTES
from tbsim.errors import TbsimError

from faults import cli


def test_macro_expansion_past_its_cap_is_an_error_at_the_use(tmp_path):
    # a 500-token value used 2,000 times: 14 s and 520 MB before (the expansion grew as a product)
    value = " ".join(f"w{i}" for i in range(500))
    text = f'define big "{value}"\n' + "big\n" * 2000
    with pytest.raises(TbsimError, match="macro expansion would make the text more than 1,048,576") as info:
        parse_text(text, "m.dsc")
    per_use = len(value) + 1 - len("big")
    assert info.value.pos.line == 1 + MAX_EXPANSION_GROWTH // per_use + 1
    assert info.value.pos.col == 1


def test_macro_uses_in_a_dictionary_count_towards_the_cap():
    value = "v" * 5000
    text = f"define big {value}\n" + "dictionary k" + " big" * 300 + "\n"
    with pytest.raises(TbsimError, match="macro expansion would make the text"):
        parse_text(text, "d.dsc")


def test_expansion_below_the_cap_is_read_as_before():
    text = 'define us_embassy "0 0"\nbounds us_embassy 1 2\n'
    assert parse_text(text).settings.bounds == (0.0, 0.0, 1.0, 2.0)


def test_a_megabyte_line_of_punctuation_is_one_blank_run():
    scene = parse_text("seed 7\n" + "!%&{}()" * 150_000 + "\ntimeout 5\n")
    assert scene.settings.seed == 7 and scene.settings.timeout == 5
    assert [w.message for w in scene.warnings] == []


def test_an_excerpt_of_a_huge_line_is_a_window_around_the_column():
    with pytest.raises(TbsimError) as info:
        parse_text("bounds 1 2 3 " + "!" * 100_000 + " x\n")
    text = info.value.format()
    assert len(text) < 600 and text.rstrip().endswith("^")


@pytest.mark.parametrize("device", ["/dev/zero", "/dev/null"])
def test_devices_are_refused_before_reading(device):
    if not os.path.exists(device):
        pytest.skip(f"no {device}")
    with pytest.raises(TbsimError, match="is a device, not a regular file"):
        load(device)


def test_a_fifo_is_refused_without_blocking(tmp_path):
    fifo = tmp_path / "pipe.dsc"
    os.mkfifo(fifo)
    status, out, err = cli("check", str(fifo))
    assert status == 2 and "is a FIFO, not a regular file" in out + err


def test_a_file_over_the_size_cap_is_refused(tmp_path):
    big = tmp_path / "big.dsc"
    with open(big, "wb") as f:  # sparse: nothing is written
        f.truncate(MAX_FILE_BYTES + 1)
    with pytest.raises(TbsimError, match=f"at most {MAX_FILE_BYTES:,} bytes"):
        load(big)


def test_a_nul_byte_is_reported_at_its_line_and_column(tmp_path):
    path = tmp_path / "bin.dsc"
    path.write_bytes(b"seed 1\ntimeout 10\nbou\x00nds\n")
    with pytest.raises(TbsimError) as info:
        load(path)
    assert (info.value.pos.line, info.value.pos.col) == (3, 4)
    assert "a NUL byte: this is a binary file" in info.value.message


def test_utf8_names_are_shown_as_utf8_with_the_caret_under_them(tmp_path):
    path = tmp_path / "u.dsc"
    path.write_bytes("robot SocSmallSim Équipeé 0 0 0 x0 x0 1\n".encode("utf-8"))
    status, out, err = cli("check", str(path))
    lines = (out + err).splitlines()
    assert status == 2
    assert "got word 'quipeé'" in lines[0]  # TeamBots splits the name at the byte 0x89
    excerpt, caret = lines[1], lines[2]
    assert "Équipeé" in excerpt and caret.index("^") == excerpt.index("quipe")
