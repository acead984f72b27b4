"""Takuma's status entries that were circular or typed in: each is now computed from a
check that can fail, and an altered input changes its verdict."""

import numpy as np
import pandas as pd
import pytest

from repro.common import status as vocabulary
from repro.common.errors import InvalidInputError
from repro.takuma.data import takuma_parameters
from repro.takuma.leg.body import BodyParameters
from repro.takuma.paper import routings, tables
from repro.takuma.report import status

PARAMS = takuma_parameters()


def shifted_routings(**changes):
    """printed_routings() with a column changed on some rows: {column: (mask function, change)}."""
    frame = tables.printed_routings()
    original = frame.copy()
    for column, (mask, change) in changes.items():
        rows = mask(frame)
        frame.loc[rows, column] = change(frame.loc[rows, column])
    return original, frame


def patch_routings(monkeypatch, frame):
    monkeypatch.setattr(tables, "printed_routings", lambda: frame.copy())
    monkeypatch.setattr(routings, "printed_routings", lambda: frame.copy())
    monkeypatch.setattr(status, "printed_routings", lambda: frame.copy())


def test_the_desired_forces_are_judged_in_the_reading_the_text_fixes_and_can_fail(monkeypatch):
    entry = status.design_forces_entry(PARAMS)
    assert entry.status == vocabulary.INCONSISTENT and entry.cause == vocabulary.NOT_IDENTIFIED
    assert "7 of 8 rows" in entry.finding and "Table 3 row 4" in entry.finding
    # The reading is a constant of the text (§2.4), not a result of this comparison.
    assert tables.TABLE_READING == "straight"
    # Every desired Fy moved to the force the printed routing gives: reproduced.
    _, frame = shifted_routings()
    predicted = [tables.printed_force(PARAMS, r.knee, r.hip, "paper").fy for r in frame.itertuples()]
    frame["desired_fy_n"] = predicted
    patch_routings(monkeypatch, frame)
    assert status.design_forces_entry(PARAMS).status == vocabulary.REPRODUCED


def test_the_direction_is_judged_under_both_signs_and_an_altered_sign_changes_the_verdict(monkeypatch):
    entry = status.direction_entry(PARAMS)
    assert entry.status == vocabulary.NOT_RECOMPUTABLE and "missing: which sign" in entry.finding
    # With Table 3's desired Fx printed with the other sign, the book's convention holds in every row.
    _, frame = shifted_routings(desired_fx_n=(lambda f: f.table == "Table 3", lambda c: -c))
    patch_routings(monkeypatch, frame)
    assert status.direction_entry(PARAMS).status == vocabulary.REPRODUCED
    # With a desired Fx no reading reaches, the paper contradicts itself.
    _, frame = shifted_routings(desired_fx_n=(lambda f: f.table == "Table 3", lambda c: 10 * c))
    patch_routings(monkeypatch, frame)
    assert status.direction_entry(PARAMS).status == vocabulary.INCONSISTENT


def fake_search(off_rows):
    def search(params=None, statics="paper", fx_sign=-1, samples=61, routings=None):
        rows = routings if routings is not None else tables.printed_routings()
        off = off_rows(fx_sign, rows)
        return pd.DataFrame({"table": rows.table.to_numpy(), "row": rows.row.to_numpy(),
                             "smallest_hip_gap_mm": np.where(off, 9.0, 1.0),
                             "smallest_knee_gap_mm": np.where(off, 12.0, 2.0), "within_rounding": ~off})  # fmt: skip

    return search


def test_table_3s_pulleys_are_reported_under_both_signs_and_the_verdict_follows_both(monkeypatch):
    monkeypatch.setattr(status, "construction_gap_search", fake_search(lambda sign, rows: np.ones(len(rows), bool)))
    assert status.table3_pulleys_entry(PARAMS).status == vocabulary.INCONSISTENT
    only_plus = fake_search(lambda sign, rows: np.full(len(rows), sign == 1))
    monkeypatch.setattr(status, "construction_gap_search", only_plus)
    entry = status.table3_pulleys_entry(PARAMS)
    assert entry.status == vocabulary.NOT_RECOMPUTABLE and "missing: which sign" in entry.finding
    monkeypatch.setattr(status, "construction_gap_search", fake_search(lambda sign, rows: np.zeros(len(rows), bool)))
    assert status.table3_pulleys_entry(PARAMS).status == vocabulary.REPRODUCED


def test_table_2s_pulleys_test_table_1s_tension_as_the_cause(monkeypatch):
    by_tension = fake_search(lambda sign, rows: np.ones(len(rows), bool))
    monkeypatch.setattr(status, "construction_gap_search",
                        lambda params=None, **k: by_tension(params, **k) if params.tension == PARAMS.tension
                        else fake_search(lambda s, rows: np.zeros(len(rows), bool))(params, **k))  # fmt: skip
    entry = status.table2_pulleys_entry(PARAMS)
    assert entry.status == vocabulary.INCONSISTENT and entry.cause == vocabulary.UNSTATED_PARAMETER
    monkeypatch.setattr(status, "construction_gap_search", by_tension)
    assert status.table2_pulleys_entry(PARAMS).cause == vocabulary.NOT_IDENTIFIED


def plate_of(forces, factor):
    return pd.DataFrame({"plate_welded_fy_n": forces.wire_fy_n * factor, "measured_fy_n": forces.measured_fy_n,
                         "wire_fy_n": forces.wire_fy_n})  # fmt: skip


def test_the_measured_forces_are_computed_as_contradicted_and_would_be_reproduced_if_a_wire_read_them(monkeypatch):
    forces = tables.force_table(PARAMS)
    monkeypatch.setattr(status, "force_plate_table", lambda params=None: plate_of(forces, 1.0))
    entry = status.measured_forces_entry(PARAMS)
    assert entry.status == vocabulary.CONTRADICTED and entry.cause == vocabulary.NOT_IDENTIFIED
    assert "masses" in entry.assumes
    # Measurements that the wire's statics gives: the same check reproduces them.
    monkeypatch.setattr(status, "force_table", lambda params=None: forces.assign(measured_fy_n=forces.wire_fy_n))
    monkeypatch.setattr(status, "force_plate_table", lambda params=None: plate_of(forces, 1.0).assign(
        measured_fy_n=forces.wire_fy_n))  # fmt: skip
    assert status.measured_forces_entry(PARAMS).status == vocabulary.REPRODUCED


def jumps(designed_deg, wire_deg):
    columns = {"push_angle_deg": [designed_deg, 60.0, wire_deg], "knee_path_mm": [33.0, 29.0, 30.0],
               "knee_path_angle_deg": [56.0, 70.0, 5.0], "paper_knee_path_mm": [33.5, 40.4, np.nan],
               "apex_rise_m": [0.05, 0.008, 0.05]}  # fmt: skip
    return pd.DataFrame(columns, index=["paper, designed", "paper, not designed", "wire statics design"])


def test_fig_7_is_contradicted_with_a_modelling_error_only_when_the_wire_design_jumps_vertically(monkeypatch):
    monkeypatch.setattr(status, "jump_table", lambda params=None: jumps(25.0, -2.2))
    entry = status.jump_entry(PARAMS)
    assert entry.status == vocabulary.CONTRADICTED and entry.cause == vocabulary.MODELLING_ERROR
    monkeypatch.setattr(status, "jump_table", lambda params=None: jumps(25.0, 20.0))
    assert status.jump_entry(PARAMS).cause == vocabulary.NOT_IDENTIFIED
    monkeypatch.setattr(status, "jump_table", lambda params=None: jumps(2.0, 20.0))
    assert status.jump_entry(PARAMS).status == vocabulary.REPRODUCED


def test_the_relative_errors_and_the_xi_column_are_computed_and_can_fail(monkeypatch):
    assert status.relative_errors_entry(PARAMS).status == vocabulary.REPRODUCED
    real = status.load

    def load(name):
        frame = real(name)
        return frame.assign(fy_rel_error_pct=frame.fy_rel_error_pct + 1.0) if name == "takuma2020_table2.csv" else frame

    monkeypatch.setattr(status, "load", load)
    assert status.relative_errors_entry(PARAMS).status == vocabulary.INCONSISTENT
    assert status.xi_entry(PARAMS).cause == vocabulary.TYPO


def test_table_1_flags_a_fit_that_fits_any_table():
    entry = status.table1_entry(PARAMS)
    assert entry.cause == vocabulary.UNSTATED_PARAMETER
    assert "l2, l3, l4 fitted, which fits any table" in entry.finding


def test_the_assumptions_are_those_of_the_simulated_body():
    text = status.simulation_assumptions(BodyParameters(friction=0.5))
    assert "friction 0.5" in text and "80, 15, 12, 6 g" in text
    with pytest.raises(InvalidInputError, match="body must be BodyParameters"):
        status.simulation_assumptions("light")
