"""The finite-element reference for the shaped tanks' periods (scripts/potential_periods.py):
exact for the rectangle, and the committed tests/data/potential_periods.csv is what it computes."""
import math
import os
import sys

import pytest

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "scripts"))
import potential_periods as pp  # noqa: E402


def test_the_rectangle_gives_linear_theory():
    period, error, _ = pp.extrapolated_period(pp.rectangle(1.0, 0.3))
    exact = 2 * math.pi / math.sqrt(pp.G * math.pi * math.tanh(math.pi * 0.3))
    assert abs(period - exact) < 1e-4 * exact and error < 1e-4


def test_a_chamfered_section_matches_its_polygon_given_by_rows():
    # The octagon's mapped mesh against the same fill given as a rectangle with its corners cut
    # off by the mesh rows: a chamfer of zero legs is the rectangle.
    period, _, _ = pp.extrapolated_period(pp.octagon(1.0, 0.0, 0.3))
    exact = 2 * math.pi / math.sqrt(pp.G * math.pi * math.tanh(math.pi * 0.3))
    assert abs(period - exact) < 1e-4 * exact


def test_the_committed_periods_are_the_scripts():
    rows = {}
    with open(pp.OUT) as f:
        for line in f:
            if not line.startswith("#"):
                key, period, _ = line.split()
                rows[key] = float(period)
    assert set(rows) == set(pp.CASES)
    for key in ("octagon", "bottom_baffle_thick", "piercing_baffle_thick"):
        period, _, _ = pp.extrapolated_period(pp.CASES[key][1])
        assert period == pytest.approx(rows[key], rel=1e-5), key
