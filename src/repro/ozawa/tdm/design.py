"""The design method of Ozawa et al. 2014 §V: series transmission matrices (STM,
CSTM, TSTM, Defs. 5.1–5.3), the canonical W̄ of a sub-TDM, and Jacobians designed
as P̄ W̄ T̄ (Ozawa Eq. (27)).
"""

from __future__ import annotations

import numpy as np

from repro.common.errors import InvalidInputError
from repro.common.validate import MAX_ENTRY, as_array, as_count
from repro.ozawa.tdm.mechanism import MAX_DECOMPOSITION_TENDONS, RANK_TOLERANCE, rank

#: Most draws of W̄ :func:`design_subtdm` may try.
MAX_ATTEMPTS = 10_000


def _nonzero(values) -> np.ndarray:
    return np.abs(np.asarray(values, dtype=float)) > RANK_TOLERANCE


def _matrix(value, name: str = "matrix") -> np.ndarray:
    """A finite matrix (a row may be given as a vector) with at least one row and one column."""
    array = np.atleast_2d(as_array(value, None, name, MAX_ENTRY))
    if array.ndim != 2 or not array.shape[0] or not array.shape[1]:
        raise InvalidInputError(f"{name} must be a matrix with at least one row and one column, got shape {array.shape}")
    return array


def has_series_rows(matrix) -> bool:
    """Def. 5.1 (1): in every row the nonzero entries are contiguous (an STM)."""
    for row in _matrix(matrix):
        index = np.flatnonzero(_nonzero(row))
        if index.size and index[-1] - index[0] + 1 != index.size:
            return False
    return True


def is_stm(matrix) -> bool:
    """Series transmission matrix (Def. 5.1, 1)."""
    return has_series_rows(matrix)


def is_cstm(matrix) -> bool:
    """Column series transmission matrix (Def. 5.1, 2): an STM whose nonzero columns are contiguous."""
    m = _matrix(matrix)
    if not is_stm(m):
        return False
    index = np.flatnonzero(_nonzero(m).any(axis=0))
    return not index.size or index[-1] - index[0] + 1 == index.size


def is_tstm(matrix) -> bool:
    """Triangular series transmission matrix (Def. 5.1, 3): a CSTM whose first column has no zero."""
    m = _matrix(matrix)
    return is_cstm(m) and bool(np.all(_nonzero(m[:, 0])))


def series_property(matrix) -> str:
    """The strongest of 'TSTM', 'CSTM', 'STM' the matrix has (Ozawa Def. 5.1), or 'none'."""
    if is_tstm(matrix):
        return "TSTM"
    if is_cstm(matrix):
        return "CSTM"
    return "STM" if is_stm(matrix) else "none"


def canonical_w(dof: int, tendons: int, *, rng: np.random.Generator | None = None, a=None, v=None) -> np.ndarray:
    """A canonical tendon Jacobian W̄ (Ozawa Eqs. (33)–(36)) with ``dof`` columns and ``tendons`` rows.

    ``tendons = 2·dof``: [I; −I] (Ozawa Eq. (34)).  ``tendons = dof + 1``: [I; −aᵀ] with a > 0
    (Ozawa Eq. (35)), ``a`` given or drawn from ``rng`` (Prop. 5.1).  ``tendons = dof + α``:
    [I; −Aᵀ] with A v > 0 for ``v`` (default ones) (Ozawa Eq. (36)), A given as ``a`` or drawn
    from ``rng`` uniformly in [−1, 1] and redrawn row by row until A v > 0.
    """
    tendons = as_count(tendons, "tendons", 2, MAX_DECOMPOSITION_TENDONS)
    dof = as_count(dof, "dof", 1, MAX_DECOMPOSITION_TENDONS)
    if tendons <= dof:
        raise InvalidInputError(f"a canonical Jacobian needs dof ≥ 1 and more tendons than dof, got {dof}, {tendons}")
    identity = np.eye(dof)
    if tendons == 2 * dof and a is None:
        return np.vstack((identity, -identity))
    alpha = tendons - dof
    if alpha == 1:
        if a is None:
            if rng is None:
                raise InvalidInputError("a random canonical Jacobian needs a seeded rng (or give a)")
            a = rng.uniform(0.1, 2.0, size=dof)
        a = as_array(a, (dof,), "a", MAX_ENTRY)
        if np.any(a <= 0):
            raise InvalidInputError("every element of a must be positive (Ozawa Eq. (35))")
        return np.vstack((identity, -a[None, :]))
    v = np.ones(alpha) if v is None else as_array(v, (alpha,), "v", MAX_ENTRY)
    if np.any(v <= 0):
        raise InvalidInputError(f"v must be {alpha} positive numbers")
    if a is None:
        if rng is None:
            raise InvalidInputError("a random canonical Jacobian needs a seeded rng (or give A)")
        rows = []
        while len(rows) < dof:
            row = rng.uniform(-1.0, 1.0, size=alpha)
            if row @ v > 0:
                rows.append(row)
        a = np.array(rows)
    a = as_array(a, (dof, alpha), "A", MAX_ENTRY)
    if np.any(a @ v <= 0):
        raise InvalidInputError("A must satisfy A v > 0 (Ozawa Eq. (36))")
    return np.vstack((identity, -a.T))


def design_product(p, w, t) -> np.ndarray:
    """``J_jk = P̄_k W̄_k T̄_k`` (Ozawa Eq. (27)), with shape checks."""
    p, w, t = (_matrix(x, name) for x, name in ((p, "P"), (w, "W"), (t, "T")))
    if p.shape[0] != p.shape[1] or p.shape[1] != w.shape[0] or w.shape[1] != t.shape[0]:
        raise InvalidInputError(f"shapes do not chain: P {p.shape}, W {w.shape}, T {t.shape}")
    if np.any(np.diag(p) <= 0) or np.any(p - np.diag(np.diag(p))):
        raise InvalidInputError("P must be a positive diagonal matrix")
    return p @ w @ t


def design_subtdm(t, tendons: int, *, p=None, seed: int = 0, attempts: int = 100) -> np.ndarray:
    """Steps 2–4 of the design procedure of §V-D for one SubTDM.

    ``t`` is T̄_k (λ_k × N).  W̄_k is drawn with ``tendons`` rows from a generator
    seeded with ``seed`` and redrawn until W̄_k T̄_k keeps the series property of
    T̄_k (step 3); then J_jk = P̄_k W̄_k T̄_k (step 4, P̄ = I by default).
    """
    t = _matrix(t, "T")
    tendons = as_count(tendons, "tendons", 2, MAX_DECOMPOSITION_TENDONS)
    attempts = as_count(attempts, "attempts", 1, MAX_ATTEMPTS)
    seed = as_count(seed, "seed", 0, 2**63 - 1)
    dof = t.shape[0]
    wanted = series_property(t)
    rng = np.random.default_rng(seed)
    p = np.eye(tendons) if p is None else _matrix(p, "P")
    for _ in range(attempts):
        w = canonical_w(dof, tendons, rng=rng)
        product = w @ t
        if _keeps(wanted, product):
            return design_product(p, w, t)
    raise InvalidInputError(f"no draw of W̄ in {attempts} attempts kept the {wanted} property of T̄")


def _keeps(wanted: str, matrix) -> bool:
    return wanted == "none" or {"TSTM": is_tstm, "CSTM": is_cstm, "STM": is_stm}[wanted](matrix)


def design_tdm(blocks: list[dict], *, seed: int = 0) -> np.ndarray:
    """The design procedure of §V-D: stack the SubTDMs J_jk = P̄_k W̄_k T̄_k (Ozawa Eq. (31)).

    Each block is ``{"T": T̄_k, "tendons": L_k}`` with optional ``"W"`` (a given
    canonical Jacobian) and ``"P"``; the rank condition (32), rank T = N, is checked.
    """
    if not isinstance(blocks, (list, tuple)) or not blocks or not all(isinstance(b, dict) and "T" in b for b in blocks):
        raise InvalidInputError('blocks must be a non-empty list of dicts, each with a "T"')
    ts = [_matrix(block["T"], f"block {index}: T") for index, block in enumerate(blocks)]
    if len({t.shape[1] for t in ts}) > 1:
        raise InvalidInputError(f"every T̄_k must have the same number of joints, got {[t.shape[1] for t in ts]}")
    stacked = np.vstack(ts)
    if rank(stacked) != stacked.shape[1]:
        raise InvalidInputError(f"rank T = {rank(stacked)} < N = {stacked.shape[1]}: condition (32) fails")
    parts = []
    for index, (block, t) in enumerate(zip(blocks, ts)):
        if "W" in block:
            w = _matrix(block["W"], f"block {index}: W")
            p = np.eye(w.shape[0]) if block.get("P") is None else _matrix(block["P"], f"block {index}: P")
            parts.append(design_product(p, w, t))
        else:
            parts.append(design_subtdm(t, block["tendons"], p=block.get("P"), seed=seed + index))
    return np.vstack(parts)
