"""Ozawa, Kobayashi & Hashirii 2014: the statements of the text that can be computed
(:func:`statement_checks`: the examples' Jacobians, bias forces, classes and
separations, the fingers' radii and stiffnesses), each with its outcome (the audit of
Tables I–III is :mod:`repro.ozawa.paper.tables`; the checks that must not lean on its
reconstruction, :mod:`repro.ozawa.paper.evidence`).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from repro.ozawa.data import ozawa_finger_radii, ozawa_printed_examples, ozawa_printed_fingers, ozawa_printed_tables
from repro.ozawa.fingers.model import gripper_designs, index_matrices
from repro.ozawa.fingers.studies import fingertip_table
from repro.ozawa.paper.tables import (
    Candidate,
    _cf4_printed_rays,
    _example_52,
    _has_sub_bias_forces,
    _number_text,
    _printed,
    _vectors_text,
    rows_as_set,
)
from repro.ozawa.tdm.design import is_cstm, is_stm, is_tstm
from repro.ozawa.tdm.mechanism import Mechanism


def _matrix_text(matrix) -> str:
    """A matrix as the messages quote it, rows separated by semicolons: e.g. [1 1 1; −1 −1 −1]
    (:func:`repro.common.display.typeset_matrices` typesets it in the book)."""
    return "[" + "; ".join(" ".join(_number_text(v) for v in row) for row in np.atleast_2d(matrix)) + "]"


def statement_checks() -> pd.DataFrame:
    """Statements of the text that can be computed, each with its outcome."""
    checks = []

    def add(where, statement, holds, detail=""):
        checks.append({"where": where, "statement": statement, "holds": bool(holds), "detail": detail})

    examples = ozawa_printed_examples()
    j1, j2, j3, j4 = (examples["5.1", name] for name in ("J1", "J2", "J3", "J4"))
    add("Ex. 5.1", "J1 is an STM but not a CSTM", is_stm(j1) and not is_cstm(j1))
    add("Ex. 5.1", "J2 is a CSTM but not a TSTM", is_cstm(j2) and not is_tstm(j2))
    add("Ex. 5.1", "J3 is a TSTM", is_tstm(j3))
    add("Ex. 5.1", "J4 is not an STM", not is_stm(j4))
    add("Ozawa Eq. (37)", "T̄_k is a TSTM", is_tstm(examples["5.2", "T"]))
    index = index_matrices()
    add("Ozawa Eq. (57)", "T̄_1 is a TSTM", is_tstm(index["T1"]))
    t61 = index["T1_de"]
    add("Ozawa Eq. (61)", "T̄_1^de is a CSTM", is_cstm(t61), "it is not a TSTM" if not is_tstm(t61) else "")
    # §VI-B: the printed bias force of the index finger, and the same with R and r exchanged.
    printed_fingers = ozawa_printed_fingers().set_index("equation")
    jj = np.vstack((index["J59"], index["J60"]))
    printed_basis = printed_fingers.loc["bias", "matrix"]
    radii = ozawa_finger_radii()
    exchanged = np.select([printed_basis == radii["R"], printed_basis == radii["r"]], [radii["r"], radii["R"]], printed_basis)
    residual = np.abs(jj.T @ printed_basis).max()
    add(
        "§VI-B",
        "the printed bias-force basis satisfies J_jᵀ f_b = 0",
        residual < 1e-12,
        f"max |J_jᵀ f_b| = {residual:.2e} N·m per unit ξ; with R and r exchanged, (r, r, R, R, 0, 0) and (0, 0, 0, 0, 1, 1): "
        f"{np.abs(jj.T @ exchanged).max():.1e}",
    )
    grippers = gripper_designs(radius=1.0)  # unit pulley radii: P̄₂ = I, and the book's P̄₁ = 2rI is 2I
    j46 = grippers["a"].active / 2.0  # P̄₁W̄₁T̄₁ with P̄₁ = I, as the text says
    printed46 = printed_fingers.loc["46", "matrix"]
    scale = float(printed46.flat[0] / j46.flat[0])
    add(
        "Ozawa Eq. (46)",
        f"J_j1 = P̄₁W̄₁T̄₁ = {_matrix_text(printed46)} with P̄₁ = I",
        np.allclose(j46, printed46),
        f"P̄₁W̄₁T̄₁ = {_matrix_text(j46)}: the printed matrix needs P̄₁ = {scale:g}I"
        if np.allclose(printed46, scale * j46)
        else f"P̄₁W̄₁T̄₁ = {_matrix_text(j46)}: no P̄₁ = cI gives the printed matrix",
    )
    frame = ozawa_printed_tables()
    passive_b = grippers["b"].passive
    add(
        "§VI-A",
        "Fig. 7(b) combines (CF-1) and (UF-4)",
        rows_as_set(passive_b) == rows_as_set(_printed(frame, "CF-1")),
        "its passive part (Ozawa Eq. (52)) has the rows of (UP-4)"
        if rows_as_set(passive_b) == rows_as_set(_printed(frame, "UP-4"))
        else "",
    )
    example = _example_52()
    add("Ex. 5.2", "J_j2 corresponds to (CF-2) up to row order", rows_as_set(example[1]) == rows_as_set(_printed(frame, "CF-2")))
    add("Ex. 5.2", "J_j3 corresponds to (CF-4) up to row order", rows_as_set(example[2]) == rows_as_set(_printed(frame, "CF-4")))
    add(
        "Ex. 5.2",
        "J_j1 corresponds to (CS-2) up to row order (as printed)",
        rows_as_set(example[0]) == rows_as_set(_printed(frame, "CS-2")),
        f"J_j1 = {_matrix_text(example[0])}",
    )
    cf4 = Mechanism.from_lists(_printed(frame, "CF-4"))
    rays = _cf4_printed_rays()
    add(
        "Ex. 4.1",
        f"(CF-4) has the sub-bias forces {_vectors_text(rays)}",
        _has_sub_bias_forces(Candidate(tuple(map(tuple, _printed(frame, "CF-4"))), 4, None), rays),
    )
    add("Ex. 4.1", "(CF-4) is not separable into two SubTDMs", not cf4.separable)
    add(
        "Ex. 4.1",
        "(CF-4) combines (CF-2) and (UF-2)",
        rows_as_set(_printed(frame, "CF-4")) == rows_as_set(_printed(frame, "CF-2")) | rows_as_set(_printed(frame, "UF-2")),
    )
    tips = {row["finger"]: row for row in fingertip_table(30.0)}
    add(
        "§III-B",
        "UF-TDMs cannot grasp an object with a fingertip, while CS-TDMs can",
        tips["UF-4 alone"]["smallest_tip_stiffness_n_per_m"] == 0.0
        and all(tips[name]["smallest_tip_stiffness_n_per_m"] > 0 for name in "bc"),
        "on the §VI grippers at a 30° bend: fingertip stiffness of the UF-TDM alone "
        f"{tips['UF-4 alone']['smallest_tip_stiffness_n_per_m']:g} N/m, of the CS-TDMs (b), (c) "
        f"{tips['b']['smallest_tip_stiffness_n_per_m']:.1f} and {tips['c']['smallest_tip_stiffness_n_per_m']:.1f} N/m "
        "(chapter Ozawa's fingers, also in PyBullet)",
    )
    return pd.DataFrame(checks)
