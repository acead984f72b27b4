"""Ozawa, Kobayashi & Hashirii 2014: the printed Tables I–III audited and their damaged
rows reconstructed by a search (the text's own statements are checked in
:mod:`repro.ozawa.paper.statements`).

The extraction of the paper damaged several matrices (dropped or added rows and
columns, lost signs) and hides the split between active and passive rows of the
stacked blocks.  For every printed row :func:`check_row` tests the matrix
against its own listed N, f_b, ranks and class; :func:`reconstruct` then searches
the smallest edit of the printed row (changing an entry, adding or removing a
tendon with its bias entry, removing a column, changing a bias entry) that makes
it consistent with everything the paper says about that mechanism, and returns
every edit of that size that fits, so the alternatives are visible.
"""

from __future__ import annotations

import csv
import io
import json
from collections.abc import Iterator
from dataclasses import dataclass, field
from itertools import product

import numpy as np
import pandas as pd

from repro.common.errors import InvalidInputError
from repro.common.validate import MAX_SCALAR, as_array, as_count, describe
from repro.ozawa.data import load, ozawa_printed_examples, ozawa_printed_tables
from repro.ozawa.tdm.design import design_product
from repro.ozawa.tdm.mechanism import Mechanism, classify_ranks, positive_bias_force, rank

#: Class named by a mechanism's label in Tables I–III.
#: The most edits :func:`reconstruct` searches (the book uses 2).
MAX_EDITS = 3

LABEL_CLASSES = {"N": "nontendon-drivable", "CF": "CF", "CS": "CS", "CP": "CP", "UF": "UF", "US": "US", "UP": "UP"}

#: Entries a pulley-routed Jacobian with unified radii can have (Example 3.1).
ENTRY_VALUES = (-1.0, 0.0, 1.0)


def label_class(label: str) -> str:
    """The class (Ozawa Table IV) that a label of Tables I–III names, e.g. 'CS' for 'CS-2'."""
    if not isinstance(label, str) or label.split("-")[0] not in LABEL_CLASSES:
        raise InvalidInputError(f"label must be a label of Tables I–III (one of {sorted(LABEL_CLASSES)}, a dash, a number), "
                                f"got {describe(label)}")
    return LABEL_CLASSES[label.split("-")[0]]


def rows_as_set(matrix) -> frozenset:
    """The rows of ``matrix`` (a 2-D array of finite numbers) as a set of tuples: equal when two
    matrices hold the same rows in any order."""
    array = as_array(matrix, None, "matrix", MAX_SCALAR)
    if array.size == 0:
        return frozenset()
    if array.ndim != 2:
        raise InvalidInputError(f"matrix must be a matrix (rows of numbers), got shape {array.shape}")
    return frozenset(tuple(float(v) for v in row) for row in array)


@dataclass(frozen=True)
class Candidate:
    """A reading of one mechanism: its rows, how many of the first rows are active
    (None: not yet split, see :func:`problems`), and its bias force (None for 'none')."""

    matrix: tuple
    active_rows: int | None
    bias: tuple | None

    @property
    def mechanism(self) -> Mechanism:
        m = np.array(self.matrix, dtype=float)
        return Mechanism(m[: self.active_rows], m[self.active_rows :])


def _splits(block: str, tendons: int) -> range:
    if block == "J_a":
        return range(tendons, tendons + 1)
    if block == "J_e":
        return range(0, 1)
    return range(1, tendons)  # a stacked block has at least one row of each kind


@dataclass
class RowCheck:
    """What is wrong with a printed row (empty ``problems``: consistent)."""

    mechanism: str
    problems: list = field(default_factory=list)
    splits: list = field(default_factory=list)


def problems(candidate: Candidate, row) -> Iterator[str]:
    """What the candidate contradicts of the printed ``row``'s own listed properties, one
    problem at a time and the cheap tests first: N, the bias force (J_jᵀ f_b = 0 and
    f_b > 0, Ozawa Eq. (4) and Prop. 2.1; for a row that lists none, that the library
    finds none), rank J_j, rank J_a, and the class of the label (Table IV, Defs. 2.2
    and 3.2–3.4).  A search stops at the first (``next(problems(...), None)``); a score
    counts them.  A matrix with the wrong number of columns has that one problem only.

    ``row`` is a row of :func:`repro.ozawa.data.ozawa_printed_tables` (its ``joints``,
    ``rank_j``, ``rank_a`` and the label ``mechanism`` are used).  A candidate with
    ``active_rows`` None gets only the tests that no split changes (N, f_b, rank J_j):
    a search runs them once per matrix, before trying its splits.  The linear
    programme for a positive bias force runs last, and only when the candidate's own
    bias force does not settle it.
    """
    if len(candidate.matrix[0]) != row.joints:
        yield f"{len(candidate.matrix[0])} columns but N = {row.joints}"
        return
    m = np.array(candidate.matrix, dtype=float)
    bias_holds = False
    if candidate.bias is not None:
        f = np.array(candidate.bias, dtype=float)
        if f.shape[0] != m.shape[0]:
            yield f"f_b has {f.shape[0]} entries for {m.shape[0]} tendons"
        elif np.abs(torques := m.T @ f).max() > 1e-9:
            yield f"J_jᵀ f_b = {_vector_text(torques)} ≠ 0"
        elif f.min() <= 0:
            yield f"f_b = {_vector_text(f)} is not positive"
        else:
            bias_holds = True
    rank_j = rank(m)
    if rank_j != row.rank_j:
        yield f"rank J_j = {rank_j}, listed {row.rank_j}"
    if candidate.active_rows is None:
        return
    rank_a = rank(m[: candidate.active_rows])
    if rank_a != row.rank_a:
        yield f"rank J_a = {rank_a}, listed {row.rank_a}"
    found = None if bias_holds else positive_bias_force(m)
    klass = classify_ranks(bias_holds or found is not None, rank_j, rank_a, m.shape[1])
    listed = label_class(row.mechanism)
    if klass != listed:
        yield f"class {klass}, the label says {listed}"
    if candidate.bias is None and found is not None and listed != "nontendon-drivable":
        yield f"f_b listed as none, but {_vector_text(found)} is one"


def check_row(row) -> RowCheck:
    """Check a printed row against its own N, f_b, ranks and label, over every
    active/passive split its block allows."""
    matrix = tuple(tuple(float(v) for v in r) for r in row.matrix)
    bias = None if row.bias_force is None else tuple(float(v) for v in row.bias_force)
    result = RowCheck(row.mechanism)
    best = None
    for split in _splits(row.block, len(matrix)):
        found = list(problems(Candidate(matrix, split, bias), row))
        if not found:
            result.splits.append(split)
        if best is None or len(found) < len(best):
            best = found
    if not result.splits:
        result.problems = best or []
    return result


# ---------------------------------------------------------------- what the text says


def _printed(frame, label):
    row = frame.set_index("mechanism").loc[label]
    return np.array(row.matrix, dtype=float)


def text_constraints(label: str, frame: pd.DataFrame):
    """What the paper's text says about a mechanism, as predicates on a candidate.

    Returns a list of (statement, predicate) pairs; every reconstruction must
    satisfy all of them.  Only the statements about ``label`` are built, so only
    they read the data they need.
    """

    def equals_example_52(k: int):
        wanted = rows_as_set(_example_52()[k - 1])
        return (f"Ex. 5.2: equals J_j{k} up to row order", lambda c: rows_as_set(c.matrix) == wanted)

    def has_printed_sub_bias_forces():
        rays = _cf4_printed_rays()
        return (f"Ex. 4.1: sub-bias forces {_vectors_text(rays)}", lambda c: _has_sub_bias_forces(c, rays))

    def separates_into_uf2_up1():
        parts = [_printed(frame, "UF-2"), _printed(frame, "UP-1")]
        return ("Ex. 4.1: separable into (UF-2) and (UP-1)", lambda c: _separates_into(c, parts, ["active", "passive"]))

    constraints = {
        # Example 3.1: "(N-1) and (N-2) cannot rotate the first and the second joints,
        # respectively, in the clockwise direction" (τ = −J_jᵀ f: clockwise τ_i < 0 needs a
        # tendon with a positive entry in column i).
        "N-1": lambda: [("Ex. 3.1: joint 1 cannot be driven clockwise", lambda c: _cannot_drive_clockwise(c, 0))],
        "N-2": lambda: [("Ex. 3.1: joint 2 cannot be driven clockwise", lambda c: _cannot_drive_clockwise(c, 1))],
        "CF-2": lambda: [equals_example_52(2)],
        "CF-4": lambda: [
            has_printed_sub_bias_forces(),
            ("Ex. 4.1: not separable", lambda c: not c.mechanism.separable),
            equals_example_52(3),
        ],
        "CS-2": lambda: [
            separates_into_uf2_up1(),
            ("Ex. 4.2: decoupled", lambda c: c.mechanism.decoupled),
            equals_example_52(1),
        ],
        "CS-3": lambda: [("Ex. 4.2: decoupled", lambda c: c.mechanism.decoupled)],
        "CS-4": lambda: [
            ("Ex. 4.2: separable", lambda c: c.mechanism.separable),
            ("Ex. 4.2: not decoupled", lambda c: not c.mechanism.decoupled),
        ],
    }
    return constraints[label]() if label in constraints else []


def _cannot_drive_clockwise(candidate: Candidate, joint: int) -> bool:
    """Ex. 3.1: no tendon can turn ``joint`` clockwise (τ = −J_jᵀ f, Ozawa Eq. (3), with f ≥ 0)."""
    m = np.array(candidate.matrix, dtype=float)
    return m.shape[1] > joint and bool(np.all(m[:, joint] <= 0))


def _cf4_printed_rays() -> list[np.ndarray]:
    """The sub-bias forces f_b1, f_b2 of (CF-4) that Example 4.1 prints (Ozawa Eq. (23))."""
    examples = ozawa_printed_examples()
    return [examples["4.1", "f_b1"], examples["4.1", "f_b2"]]


def _number_text(value) -> str:
    """A number as the messages print it: ``%g``, the minus sign −, no negative zero."""
    text = f"{float(value):g}"
    return "0" if float(text) == 0.0 else text.replace("-", "−")


def _vector_text(vector) -> str:
    """A vector as the messages quote it, e.g. (1, −1, 0)."""
    return "(" + ", ".join(_number_text(v) for v in np.ravel(vector)) + ")"


def _vectors_text(vectors) -> str:
    return " and ".join(_vector_text(vector) for vector in vectors)


def _has_sub_bias_forces(candidate: Candidate, rays) -> bool:
    """The candidate's sub-bias forces (Ozawa Def. 4.1) are exactly ``rays``."""
    return {tuple(r) for r in candidate.mechanism.sub_bias_forces} == {tuple(float(v) for v in r) for r in rays}


def _separates_into(candidate: Candidate, parts, kinds) -> bool:
    """The mechanism separates into SubTDMs (Ozawa Def. 4.2, Prop. 4.1) whose row sets are
    ``parts`` (the first part's tendons active, the second's passive when ``kinds`` says so)."""
    mech = candidate.mechanism
    partition = mech.decomposition
    if partition is None or len(partition) != len(parts):
        return False
    matrix = np.array(candidate.matrix, dtype=float)
    groups = [rows_as_set(matrix[list(block)]) for block in partition]
    wanted = [rows_as_set(p) for p in parts]
    if sorted(map(sorted, groups)) != sorted(map(sorted, wanted)):
        return False
    for block in partition:
        index = wanted.index(rows_as_set(matrix[list(block)]))
        expected = kinds[index]
        active = all(i < candidate.active_rows for i in block)
        passive = all(i >= candidate.active_rows for i in block)
        if (expected == "active" and not active) or (expected == "passive" and not passive):
            return False
    return True


def _example_52() -> list[np.ndarray]:
    """The three Jacobians of Example 5.2, computed as J_jk = P̄_k W̄_k T̄_k (Ozawa Eq. (27))
    with P̄_k = I from the printed T̄_k (Ozawa Eq. (37)) and W̄_1–W̄_3 (of the kinds of Ozawa Eqs. (34)–(36))."""
    examples = ozawa_printed_examples()
    t = examples["5.2", "T"]
    ws = [examples["5.2", f"W{k}"] for k in (1, 2, 3)]
    return [design_product(np.eye(w.shape[0]), w, t) for w in ws]


# ---------------------------------------------------------------- the search


def _edits(matrix: tuple, bias: tuple | None):
    """Every (matrix, bias) one edit away, with a description of the edit."""
    rows = [list(r) for r in matrix]
    tendons, columns = len(rows), len(rows[0])
    b = None if bias is None else list(bias)
    aligned = b is not None and len(b) == tendons

    def node(m, f):
        return tuple(tuple(r) for r in m), None if f is None else tuple(f)

    for i, j in product(range(tendons), range(columns)):
        for value in ENTRY_VALUES:
            if value != rows[i][j]:
                m = [r[:] for r in rows]
                m[i][j] = value
                yield node(m, b), f"entry ({i + 1},{j + 1}) {rows[i][j]:g} → {value:g}"
    if columns > 1:
        for j in range(columns):
            yield node([r[:j] + r[j + 1 :] for r in rows], b), f"remove column {j + 1}"
    if tendons > 1:
        for i in range(tendons):
            f = b[:i] + b[i + 1 :] if aligned else b
            yield node(rows[:i] + rows[i + 1 :], f), f"remove tendon {i + 1}"
    # Insertions at the end first, so that a reconstruction keeps the printed order.
    for i in range(tendons, -1, -1):
        for row in product(ENTRY_VALUES, repeat=columns):
            if any(row):
                for value in (1.0, 2.0) if aligned else (None,):
                    f = b[:i] + [value] + b[i:] if aligned else b
                    text = f"insert tendon {[int(v) for v in row]} at {i + 1}" + (f" with f_b {value:g}" if aligned else "")
                    yield node(rows[:i] + [list(row)] + rows[i:], f), text
    if b is not None:
        for i in range(len(b)):
            for value in (1.0, 2.0, 3.0):
                if value != b[i]:
                    f = b[:]
                    f[i] = value
                    yield node(rows, f), f"f_b entry {i + 1} {b[i]:g} → {value:g}"


@dataclass
class Reconstruction:
    """The smallest corrections of a printed row consistent with the paper."""

    mechanism: str
    edits: int
    candidates: list  # (Candidate, [edit descriptions])
    statements: list

    @property
    def distinct(self) -> list:
        """The distinct matrices (as row sets) that fit, in the order found."""
        seen, out = set(), []
        for candidate, _ in self.candidates:
            key = rows_as_set(candidate.matrix)
            if key not in seen:
                seen.add(key)
                out.append(candidate)
        return out

    @property
    def confidence(self) -> str:
        if self.edits == 0:
            return "as printed"
        if self.edits < 0:
            return "none found"
        count = len(self.distinct)
        if count == 1:
            return "high" if self.statements else "medium"
        return f"low ({count} distinct matrices fit)"


def _fitting(node, row, statements) -> list[Candidate]:
    """The candidates of a (matrix, bias) node, one per admissible split, that have no
    :func:`problems` and meet the text's statements; the tests that no split changes
    run once, and every test sequence stops at its first problem."""
    matrix, bias = node
    if next(problems(Candidate(matrix, None, bias), row), None) is not None:
        return []
    fits = []
    for split in _splits(row.block, len(matrix)):
        candidate = Candidate(matrix, split, bias)
        if next(problems(candidate, row), None) is None and all(predicate(candidate) for _, predicate in statements):
            fits.append(candidate)
    return fits


def reconstruct(
    row, frame: pd.DataFrame | None = None, max_edits: int = 2, omit: str | None = None, statements=None
) -> Reconstruction:
    """Breadth-first search for the fewest edits that make ``row`` consistent with its
    own listed properties and with the text (:func:`text_constraints`); ``max_edits`` is at most
    :data:`MAX_EDITS` (each edit makes the search several times longer: audit takes 0.2 s at 1, 1.3 s at 2).
    ``omit`` names a statement of the text left out of the constraints (for a leave-one-out
    check, :func:`repro.ozawa.paper.evidence.leave_one_out`); ``statements`` replaces the text's (statement, predicate)
    pairs (default :func:`text_constraints`)."""
    if not all(hasattr(row, name) for name in ("mechanism", "matrix", "bias_force")):
        raise InvalidInputError(f"row must be a row of ozawa_printed_tables(), got {describe(row)}")
    max_edits = as_count(max_edits, "max_edits", 0, MAX_EDITS)
    frame = ozawa_printed_tables() if frame is None else frame
    statements = text_constraints(row.mechanism, frame) if statements is None else list(statements)
    if omit is not None:
        if not isinstance(omit, str) or omit not in [s for s, _ in statements]:
            raise InvalidInputError(
                f"omit must be one of the text's statements about {row.mechanism} {[s for s, _ in statements]}, "
                f"got {describe(omit)}"
            )
        statements = [(s, p) for s, p in statements if s != omit]
    start = (
        tuple(tuple(float(v) for v in r) for r in row.matrix),
        None if row.bias_force is None else tuple(float(v) for v in row.bias_force),
    )
    frontier = [(start, [])]
    seen = {start}
    for edits in range(max_edits + 1):
        found = [(c, history) for node, history in frontier for c in _fitting(node, row, statements)]
        if found:
            return Reconstruction(row.mechanism, edits, found, [s for s, _ in statements])
        if edits == max_edits:
            break
        next_frontier = []
        for node, history in frontier:
            for neighbour, text in _edits(*node):
                if neighbour not in seen:
                    seen.add(neighbour)
                    next_frontier.append((neighbour, history + [text]))
        frontier = next_frontier
    return Reconstruction(row.mechanism, -1, [], [s for s, _ in statements])


def audit(max_edits: int = 2) -> pd.DataFrame:
    """Every printed row of Tables I–III: what is wrong with it, and the smallest
    reconstruction consistent with its listed properties and the text."""
    max_edits = as_count(max_edits, "max_edits", 0, MAX_EDITS)
    frame = ozawa_printed_tables()
    rows = []
    for row in frame.itertuples(index=False):
        check = check_row(row)
        rec = reconstruct(row, frame, max_edits)
        first = rec.distinct[0] if rec.candidates else None
        problems = check.problems
        if not problems and rec.edits != 0:
            problems = ["contradicts the text: " + "; ".join(rec.statements)]
        rows.append(
            {
                "table": row.table,
                "mechanism": row.mechanism,
                "printed_consistent": rec.edits == 0,
                "problems": "; ".join(problems),
                "edits": rec.edits,
                "reconstruction": None
                if first is None
                else [[int(v) if float(v).is_integer() else v for v in r] for r in first.matrix],
                "active_rows": None
                if first is None
                else sorted({c.active_rows for c, _ in rec.candidates if c.matrix == first.matrix}),
                "bias_force": None if first is None or first.bias is None else [float(v) for v in first.bias],
                "alternatives": len(rec.distinct),
                "alternative_matrices": [[[int(v) for v in r] for r in c.matrix] for c in rec.distinct[1:]],
                "how": sorted({", ".join(h) for c, h in rec.candidates if c.matrix == first.matrix}) if first is not None else [],
                "text_used": "; ".join(rec.statements),
                "confidence": rec.confidence,
            }
        )
    return pd.DataFrame(rows)


RECONSTRUCTIONS = "ozawa2014_tables_reconstructed.csv"


def reconstructed_matrices() -> dict[str, np.ndarray]:
    """The reconstructed matrix of every printed row of Tables I–III that needed one
    (``data/ozawa2014_tables_reconstructed.csv``), by label."""
    return {row.mechanism: np.array(json.loads(row.matrix), dtype=float) for row in load(RECONSTRUCTIONS).itertuples(index=False)}


def reconstruction_rows() -> list[dict]:
    """The rows of ``data/ozawa2014_tables_reconstructed.csv``: every printed row that
    needed a correction, with the search's first reconstruction and its alternatives."""
    out = []
    for row in audit().itertuples(index=False):
        if row.edits == 0:
            continue
        out.append(
            {
                "mechanism": row.mechanism,
                "matrix": json.dumps(row.reconstruction, separators=(",", ":")),
                "active_rows": json.dumps(row.active_rows, separators=(",", ":")),
                "bias_force": "none"
                if row.bias_force is None
                else json.dumps([int(v) for v in row.bias_force], separators=(",", ":")),
                "edits": int(row.edits),
                "alternatives": int(row.alternatives),
                "confidence": row.confidence.split(" ")[0],
            }
        )
    return out


def reconstruction_csv() -> str:
    """The text of the reconstruction file, exactly as ``data/`` holds it (a test
    compares the two, so the file is always the search's output, never typed)."""
    buffer = io.StringIO()
    buffer.write(
        "# paper: R. Ozawa, H. Kobayashi, K. Hashirii, Analysis, Classification, and Design of Tendon-Driven Mechanisms, "
        "IEEE Trans. Robotics 30(2) (2014)\n"
        "# source: reconstructions of the damaged rows of Tables I-III, written by repro.ozawa.paper.tables.reconstruction_csv "
        "(the smallest edit consistent with the row's own properties and the text); the printed rows stay in "
        "ozawa2014_tables_printed.csv\n"
        "# page: not marked in the text extraction (section III-B)\n"
    )
    rows = reconstruction_rows()
    writer = csv.DictWriter(buffer, fieldnames=list(rows[0]), lineterminator="\n")
    writer.writeheader()
    writer.writerows(rows)
    return buffer.getvalue()


def regenerated_tables(use: str = "printed") -> pd.DataFrame:
    """Tables I–III recomputed by the library, beside the printed properties.

    ``use="printed"``: the printed matrices (for a stacked block, the first
    active/passive split with the fewest :func:`problems`); ``use="reconstructed"``:
    the reconstructions where a row needed one.  ``agrees``: N, both ranks, the
    class of the label and the listed bias force (J_jᵀ f_b = 0, f_b > 0, or 'none'
    when the library finds none) all match, i.e. :func:`problems` finds none.
    """
    if not isinstance(use, str) or use not in ("printed", "reconstructed"):
        raise InvalidInputError(f"use must be 'printed' or 'reconstructed', got {describe(use)}")
    frame = ozawa_printed_tables()
    fixes = {}
    if use == "reconstructed":
        for row in load(RECONSTRUCTIONS).itertuples(index=False):
            bias = None if row.bias_force == "none" else json.loads(row.bias_force)
            fixes[row.mechanism] = (json.loads(row.matrix), [json.loads(row.active_rows)[0]], bias)
    out = []
    for row in frame.itertuples(index=False):
        matrix, splits, listed_bias = fixes.get(row.mechanism, (row.matrix, _splits(row.block, len(row.matrix)), row.bias_force))
        matrix = tuple(tuple(float(v) for v in r) for r in matrix)
        listed_bias = None if listed_bias is None else tuple(float(v) for v in listed_bias)
        counts = {split: sum(1 for _ in problems(Candidate(matrix, split, listed_bias), row)) for split in splits}
        split = min(counts, key=counts.get)  # the first split with the fewest problems
        mech = Candidate(matrix, split, listed_bias).mechanism
        bias = mech.bias_force
        out.append(
            {
                "mechanism": row.mechanism,
                "active_rows": split,
                "N": mech.joints,
                "N_paper": row.joints,
                "f_b": "none" if bias is None else [int(v) if float(v).is_integer() else round(float(v), 3) for v in bias],
                "f_b_paper": "none" if row.bias_force is None else row.bias_force,
                "rank_j": mech.rank_j,
                "rank_j_paper": row.rank_j,
                "rank_a": mech.rank_a,
                "rank_a_paper": row.rank_a,
                "class": mech.classification,
                "class_label": label_class(row.mechanism),
                "agrees": counts[split] == 0,
            }
        )
    return pd.DataFrame(out)
