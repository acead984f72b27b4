"""An atlas of pulley-routed tendon-driven mechanisms, counted by class (beyond Ozawa 2014).

The universe: every tendon Jacobian J (L × N, rows = tendons) with entries in
{−1, 0, 1}, for N = 1…3 joints and L = N+1…2N tendons, together with every
active/passive split of its rows (all 2^L, all-active and all-passive
included).  The counts are over such labelled (J, active set) pairs, in two
universes: ``all`` (every matrix) and ``admissible`` (no zero row and no two
parallel rows, Ozawa's assumption 5: parallel means r = αs with α > 0, which
for these entries means two equal rows).

How it stays tractable.  The class of (J, A) depends only on three numbers:
whether the *set* S of distinct rows of J has a positive bias force, rank S, and
the rank of the set S_a of distinct active rows.  The number of labelled pairs
that share (S, S_a) is a closed formula (:func:`pair_weight`), so the atlas
visits distinct row sets, not matrices.  Row sets equivalent under a signed
permutation of the joints (a nonsingular T of Theorem 3.1 that keeps the
entries in {−1, 0, 1}) have the same counts, so only one set per orbit is
classified and weighted by the orbit's size.  The positive bias force is decided
by Stiemke's lemma (no y with Sy ≥ 0, Sy ≠ 0) over the finite set of candidate
directions y ∈ {−4…4}^N, which contains every extreme ray of the cone
{y : Sy ≥ 0} for these entries (:func:`has_positive_bias`); the tests compare it
with the linear programme of :mod:`repro.ozawa.tdm.mechanism`, and the whole atlas with a brute
force over labelled matrices on the sizes where that is feasible.
"""

from __future__ import annotations

from functools import lru_cache
from itertools import combinations, permutations, product
from math import comb, factorial

import numpy as np

from repro.common.errors import InvalidInputError
from repro.common.validate import as_array, as_count
from repro.ozawa.tdm.mechanism import CLASSES, Mechanism, classify_ranks, classify_ranks_unchecked, rank

UNIVERSES = ("all", "admissible")

#: Largest joint count of the atlas (the command line's ``--max-joints`` too).  The
#: atlas visits every set of distinct rows: at N = 3 that is up to C(27, 6) ≈ 3·10⁵
#: sets (seconds); at N = 4, with 81 possible rows and up to 8 tendons, it would be
#: C(81, 8) ≈ 2.9·10¹⁰ (decades).
MAX_ATLAS_JOINTS = 3

#: Largest size N·L that :func:`brute_force` classifies: 3^(N·L) matrices with 2^L
#: splits each, one linear programme per matrix; (2, 4), the largest size the tests
#: and the benchmark compare, takes seconds, and every further entry triples it.
MAX_BRUTE_FORCE_ENTRIES = 8

#: Largest number of positions (tendons) :func:`surjections` and :func:`pair_weight`
#: count over: twice :data:`MAX_ATLAS_JOINTS`, the most tendons of the atlas, with room to spare.
MAX_POSITIONS = 64


def surjections(n: int, k: int) -> int:
    """Number of maps from n labelled positions onto k symbols (k! S(n, k))."""
    return _surjections(as_count(n, "n", 0, MAX_POSITIONS), as_count(k, "k", 0, MAX_POSITIONS))


@lru_cache(maxsize=None)
def _surjections(n: int, k: int) -> int:
    return sum((-1) ** i * comb(k, i) * (k - i) ** n for i in range(k + 1))


def pair_weight(tendons: int, distinct: int, distinct_active: int) -> int:
    """Labelled (J, A) pairs with L = ``tendons`` rows whose distinct rows form a set of
    size ``distinct`` and whose distinct active rows a given subset of size ``distinct_active``.

    The passive rows must cover the rows never active and may repeat any of the
    active ones (x of them): the L positions then map onto the ``|S| + x`` labelled
    symbols, each used at least once.
    """
    tendons = as_count(tendons, "tendons", 0, MAX_POSITIONS)
    distinct = as_count(distinct, "distinct", 0, MAX_POSITIONS)
    distinct_active = as_count(distinct_active, "distinct_active", 0, distinct)
    return _pair_weight(tendons, distinct, distinct_active)


@lru_cache(maxsize=None)
def _pair_weight(tendons: int, distinct: int, distinct_active: int) -> int:
    return sum(
        comb(distinct_active, x) * _surjections(tendons, distinct + x)
        for x in range(distinct_active + 1)
        if distinct + x <= tendons
    )


def row_vectors(joints: int) -> np.ndarray:
    """All 3^N rows with entries in {−1, 0, 1}, in lexicographic order."""
    joints = as_count(joints, "joints", 1, MAX_ATLAS_JOINTS)
    return np.array(list(product((-1, 0, 1), repeat=joints)), dtype=np.int64)


def joint_symmetries(joints: int, rows: np.ndarray) -> np.ndarray:
    """For every signed permutation of the joints, the permutation it induces on the
    row indices (shape: group size × number of rows)."""
    joints = as_count(joints, "joints", 1, MAX_ATLAS_JOINTS)
    rows = _rows(rows, joints, "rows")
    index = {tuple(r): i for i, r in enumerate(rows.tolist())}
    if len(index) != len(rows):
        raise InvalidInputError("rows must be distinct")
    maps = []
    for order in permutations(range(joints)):
        for signs in product((1, -1), repeat=joints):
            image = rows[:, list(order)] * np.array(signs)
            try:
                maps.append([index[tuple(r)] for r in image.tolist()])
            except KeyError:
                raise InvalidInputError("rows must be closed under the signed permutations of the joints") from None
    return np.array(maps, dtype=np.int64)


def _rows(values, joints: int, name: str, bound: int = 1) -> np.ndarray:
    """Integer rows of ``joints`` entries within ±``bound`` as an int64 array, or raise naming ``name``."""
    array = np.atleast_2d(as_array(values, None, name, bound))
    if array.ndim != 2 or array.shape[1] != joints or not array.shape[0]:
        raise InvalidInputError(f"{name} must be rows of {joints} entries, got shape {array.shape}")
    if np.any(array != np.round(array)):
        raise InvalidInputError(f"{name} must have integer entries (in −{bound}…{bound})")
    return array.astype(np.int64)


def candidate_directions(joints: int) -> np.ndarray:
    """Every y in {−4…4}^N except 0 (the Stiemke certificates tried)."""
    joints = as_count(joints, "joints", 1, MAX_ATLAS_JOINTS)
    y = np.array(list(product(range(-4, 5), repeat=joints)), dtype=np.int64)
    return y[np.any(y != 0, axis=1)]


def has_positive_bias(vectors: np.ndarray, directions: np.ndarray | None = None) -> bool:
    """Whether some f > 0 has ``Σ f_i v_i = 0``, a positive bias force (Ozawa Prop. 2.1), by
    Stiemke's lemma: no y with v_i·y ≥ 0 for all i and > 0 for one.  The candidate
    directions are complete only for entries in {−1, 0, 1} and N ≤ :data:`MAX_ATLAS_JOINTS`,
    so other vectors are refused."""
    vectors = np.atleast_2d(as_array(vectors, None, "vectors", 1.0))
    if vectors.ndim != 2 or not vectors.shape[0] or not 1 <= vectors.shape[1] <= MAX_ATLAS_JOINTS:
        raise InvalidInputError(f"vectors must be rows of 1 to {MAX_ATLAS_JOINTS} entries, got shape {vectors.shape}")
    vectors = _rows(vectors, vectors.shape[1], "vectors")
    if directions is None:
        directions = candidate_directions(vectors.shape[1])
    else:
        directions = _rows(directions, vectors.shape[1], "directions", bound=4)
    return _has_positive_bias(vectors, directions)


def _has_positive_bias(vectors: np.ndarray, directions: np.ndarray) -> bool:
    products = directions @ vectors.T
    separating = np.all(products >= 0, axis=1) & np.any(products > 0, axis=1)
    return not bool(separating.any())


def _ranks_of_all_sets(rows: np.ndarray, largest: int) -> dict[int, int]:
    """Rank of every set of at most ``largest`` rows, keyed by its bit mask."""
    ranks = {0: 0}
    for size in range(1, largest + 1):
        sets = np.array(list(combinations(range(len(rows)), size)), dtype=np.int64)
        values = np.linalg.matrix_rank(rows[sets].astype(float))
        masks = np.sum(np.left_shift(1, sets), axis=1)
        ranks.update(zip(masks.tolist(), np.atleast_1d(values).tolist()))
    return ranks


def count(joints: int, tendons: int) -> dict[str, dict[str, int]]:
    """Counts by class (Ozawa Table IV) of labelled (J, active set) pairs for one size, in both universes
    (N = ``joints`` ≤ :data:`MAX_ATLAS_JOINTS`, 1 ≤ L = ``tendons`` ≤ 2N)."""
    joints = as_count(joints, "joints", 1, MAX_ATLAS_JOINTS)
    tendons = as_count(tendons, "tendons", 1, 2 * joints)
    rows = row_vectors(joints)
    zero = int(np.flatnonzero(~rows.any(axis=1))[0])
    symmetries = joint_symmetries(joints, rows)
    directions = candidate_directions(joints)
    ranks = _ranks_of_all_sets(rows, tendons)
    totals = {universe: {c: 0 for c in CLASSES} for universe in UNIVERSES}
    for size in range(1, tendons + 1):
        sets = np.array(list(combinations(range(len(rows)), size)), dtype=np.int64)
        images = np.sum(np.left_shift(1, symmetries[:, sets]), axis=2)  # group × sets
        canonical = images.min(axis=0)
        representatives, orbit = np.unique(canonical, return_counts=True)
        for mask, multiplicity in zip(representatives.tolist(), orbit.tolist()):
            members = [i for i in range(len(rows)) if mask >> i & 1]
            biased = _has_positive_bias(rows[members], directions)
            rank_j = ranks[mask]
            admissible = size == tendons and zero not in members
            for subset_size in range(size + 1):
                for active in combinations(members, subset_size):
                    active_mask = sum(1 << i for i in active)
                    klass = classify_ranks_unchecked(biased, rank_j, ranks[active_mask], joints)
                    totals["all"][klass] += multiplicity * _pair_weight(tendons, size, subset_size)
                    if admissible:
                        totals["admissible"][klass] += multiplicity * factorial(tendons)
    return totals


def atlas(max_joints: int = 3) -> list[dict]:
    """Rows ``{"joints", "tendons", "universe", "counts"}`` for N = 1…max_joints, L = N+1…2N
    (``max_joints`` at most :data:`MAX_ATLAS_JOINTS`)."""
    max_joints = as_count(max_joints, "max_joints", 1, MAX_ATLAS_JOINTS)
    out = []
    for joints in range(1, max_joints + 1):
        for tendons in range(joints + 1, 2 * joints + 1):
            counted = count(joints, tendons)
            for universe in UNIVERSES:
                out.append({"joints": joints, "tendons": tendons, "universe": universe, "counts": counted[universe]})
    return out


def brute_force(joints: int, tendons: int) -> dict[str, dict[str, int]]:
    """The same counts by classifying every labelled (J, active set) pair with
    :class:`repro.ozawa.tdm.mechanism.Mechanism` (one linear programme per matrix): the independent check,
    for N·L at most :data:`MAX_BRUTE_FORCE_ENTRIES`."""
    joints = as_count(joints, "joints", 1, MAX_BRUTE_FORCE_ENTRIES)
    tendons = as_count(tendons, "tendons", 1, MAX_BRUTE_FORCE_ENTRIES)
    if joints * tendons > MAX_BRUTE_FORCE_ENTRIES:
        raise InvalidInputError(
            f"brute_force classifies 3^(N·L) matrices: N·L must be at most {MAX_BRUTE_FORCE_ENTRIES}, got {joints * tendons}"
        )
    totals = {universe: {c: 0 for c in CLASSES} for universe in UNIVERSES}
    values = (-1, 0, 1)
    # Whether rows admit a positive bias force, and their rank, do not depend on the
    # rows' order: each is computed once per sorted tuple of rows, on the matrix itself.
    mechanisms, ranks = {}, {}

    def mechanism_of(rows):
        if rows not in mechanisms:
            base = Mechanism(np.array(rows, dtype=float), np.zeros((0, joints)))
            mechanisms[rows] = (base.bias_force is not None, base.rank_j)
        return mechanisms[rows]

    def rank_of(rows):
        if rows not in ranks:
            ranks[rows] = rank(np.array(rows, dtype=float)) if rows else 0
        return ranks[rows]

    for entries in product(values, repeat=joints * tendons):
        matrix = [entries[i * joints : (i + 1) * joints] for i in range(tendons)]
        biased, rank_j = mechanism_of(tuple(sorted(matrix)))
        admissible = len(set(matrix)) == tendons and all(any(r) for r in matrix)
        for flags in product((True, False), repeat=tendons):
            active = tuple(sorted(r for r, on in zip(matrix, flags) if on))
            klass = classify_ranks(biased, rank_j, rank_of(active), joints)
            totals["all"][klass] += 1
            if admissible:
                totals["admissible"][klass] += 1
    return totals
