"""Java arithmetic helpers (stock-teams §0.1, §8.9, §9 item 11): no exceptions, Java's results."""

import math

from tbsim.controllers.soccer.jsemantics import (
    acos,
    ieee_div,
    java_int,
    java_max,
    java_min,
    rad_to_deg_int,
)


def test_ieee_division_by_zero():
    assert math.isnan(ieee_div(0.0, 0))
    assert math.isnan(ieee_div(math.nan, 0.0))
    assert ieee_div(1.5, 0) == math.inf
    assert ieee_div(-1.5, 0.0) == -math.inf
    assert ieee_div(1.5, -0.0) == -math.inf
    assert ieee_div(3.0, 2) == 1.5


def test_acos_outside_range_is_nan():
    assert math.isnan(acos(1.0000000000000002))
    assert math.isnan(acos(-1.0000000000000002))
    assert acos(1.0) == 0.0


def test_java_int_cast():
    assert java_int(math.nan) == 0
    assert java_int(-2.9) == -2
    assert java_int(1e20) == 2**31 - 1
    assert java_int(-math.inf) == -(2**31)


def test_java_max_min_nan_and_signed_zero():
    assert math.isnan(java_max(1.0, math.nan))
    assert math.isnan(java_min(math.nan, 1.0))
    assert math.copysign(1.0, java_max(-0.0, 0.0)) == 1.0
    assert math.copysign(1.0, java_max(0.0, -0.0)) == 1.0
    assert math.copysign(1.0, java_min(0.0, -0.0)) == -1.0
    assert java_max(2.0, 3.0) == 3.0 and java_min(2.0, 3.0) == 2.0


def test_degrees_for_display():
    assert rad_to_deg_int(math.pi / 2) == 90
    assert rad_to_deg_int(-0.9 * math.pi / 180) == 0
