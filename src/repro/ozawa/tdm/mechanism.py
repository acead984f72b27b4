"""Analysis of pulley-routed tendon-driven mechanisms (Ozawa, Kobayashi & Hashirii 2014).

A mechanism is given by its active and passive tendon Jacobians ``J_a`` and
``J_e`` (rows = tendons, columns = joints); ``J_j = [J_a; J_e]`` (Ozawa Eq. (2)).
Tensions f act on the joints as ``τ = −J_jᵀ f`` (Ozawa Eq. (3)); a *bias force* is a
tension vector with ``J_jᵀ f = 0`` (Ozawa Eq. (4)).

Conventions the paper leaves open, as settled here:

* ranks are numerical: singular values above ``RANK_TOLERANCE`` × the largest
  singular value × max(shape);
* a mechanism needs at least one tendon and one joint; a tendon set with no
  active tendons has ``rank J_a = 0``;
* an all-zero Jacobian (every tendon idle) has a positive bias force, ``rank J_j
  = 0 < N``, and satisfies both "rank J_a = rank J_j" (UF) and "rank J_a = 0"
  (UP) of Def. 3.4: it is classed **UP**, since no actuator can move anything;
* a single tendon is a TDM only if its row is zero (then UP), otherwise it is
  nontendon-drivable (it can pull its joints one way only).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from itertools import combinations

import numpy as np
from scipy.optimize import linprog

from repro.common.errors import InvalidInputError
from repro.common.validate import MAX_ENTRIES, MAX_ENTRY, MAX_VALUE, as_array, as_count, as_jacobian, as_stiffness, describe

#: Relative tolerance of numerical ranks and null spaces.
RANK_TOLERANCE = 1e-10
#: Relative tolerance with which a bias force must satisfy J_jᵀ f = 0.
BIAS_TOLERANCE = 1e-9

#: Every class :attr:`Mechanism.classification` can take (Table IV).
CLASSES = ("nontendon-drivable", "CF", "CS", "CP", "UF", "US", "UP")

#: Largest tendon count for which sub-bias forces and separations are computed
#: (every support and every partition is tried: 2^L and Bell(L) of them).
MAX_DECOMPOSITION_TENDONS = 10

#: Largest joint count of a mechanism.  With at most 10 tendons, rank J_j ≤ 10, so
#: no routing controls more than 10 joints; 100 covers every hand of the paper's
#: Table V (the UTAH/MIT hand has 16 joints) and keeps a classification with every
#: sub-bias force and separation within about two seconds (each of the 2^L supports
#: takes an SVD over the joints: at 2000 joints one classification took 100 s).
MAX_JOINTS = 100


def rank(matrix) -> int:
    """Numerical rank (0 for an empty matrix)."""
    m = _matrix(matrix, "matrix")
    if m.size == 0:
        return 0
    singular = np.linalg.svd(m, compute_uv=False)
    return int(np.sum(singular > RANK_TOLERANCE * max(m.shape) * max(singular.max(), 1e-300))) if singular.max() > 0 else 0


def _matrix(value, name: str) -> np.ndarray:
    """A finite two-dimensional float array (any size, empty included), or raise naming ``name``."""
    array = as_array(value, None, name, np.inf)
    if array.ndim == 1 and array.size == 0:
        array = array.reshape(0, 0)
    if array.ndim != 2:
        raise InvalidInputError(f"{name} must be a matrix, got {array.ndim} dimension(s)")
    return array


@dataclass(frozen=True, eq=False)
class Mechanism:
    """A pulley-routed tendon transmission: active rows ``active`` and passive rows ``passive``
    (checked on construction: finite matrices of entries within ±:data:`~repro.common.validate.MAX_ENTRY`
    on the same joints, with at least one tendon and one joint)."""

    active: np.ndarray
    passive: np.ndarray

    def __post_init__(self):
        active = as_jacobian(self.active, "active Jacobian")
        passive = as_jacobian(self.passive, "passive Jacobian")
        columns = {j.shape[1] for j in (active, passive) if j.shape[0]}
        if len(columns) > 1:
            raise InvalidInputError(
                f"J_a has {active.shape[1]} columns but J_e has {passive.shape[1]}: they must act on the same joints"
            )
        joints = columns.pop() if columns else max(active.shape[1], passive.shape[1])
        if not active.shape[0] + passive.shape[0] or not joints:
            raise InvalidInputError("a mechanism needs at least one tendon and one joint")
        if joints > MAX_JOINTS:
            raise InvalidInputError(f"a mechanism may have at most {MAX_JOINTS} joints (columns), got {joints}")
        object.__setattr__(self, "active", active if active.shape[0] else np.zeros((0, joints)))
        object.__setattr__(self, "passive", passive if passive.shape[0] else np.zeros((0, joints)))

    @classmethod
    def from_lists(cls, active=None, passive=None) -> "Mechanism":
        """Build and validate a mechanism from nested lists (either may be omitted)."""
        if active is None and passive is None:
            raise InvalidInputError("a mechanism needs at least one tendon (give active or passive rows)")
        a = as_jacobian(active, "active Jacobian") if active is not None else None
        e = as_jacobian(passive, "passive Jacobian") if passive is not None else None
        columns = a.shape[1] if a is not None and a.shape[0] else (e.shape[1] if e is not None and e.shape[0] else None)
        if columns is None or columns == 0:
            raise InvalidInputError("a mechanism needs at least one tendon and one joint")
        if a is not None and a.shape[0] and e is not None and e.shape[0] and a.shape[1] != e.shape[1]:
            raise InvalidInputError(f"J_a has {a.shape[1]} columns but J_e has {e.shape[1]}: they must act on the same joints")
        a = np.zeros((0, columns)) if a is None or a.shape[0] == 0 else a
        e = np.zeros((0, columns)) if e is None or e.shape[0] == 0 else e
        return cls(a, e)

    @property
    def jacobian(self) -> np.ndarray:
        """``J_j = [J_a; J_e]`` (Ozawa Eq. (2))."""
        return np.vstack((self.active, self.passive))

    @property
    def joints(self) -> int:
        return int(self.jacobian.shape[1])

    @property
    def tendons(self) -> int:
        return int(self.jacobian.shape[0])

    @cached_property
    def rank_j(self) -> int:
        return rank(self.jacobian)

    @cached_property
    def rank_a(self) -> int:
        return rank(self.active)

    @cached_property
    def bias_force(self) -> np.ndarray | None:
        """A strictly positive bias force (Prop. 2.1), or None when none exists."""
        return positive_bias_force(self.jacobian)

    @cached_property
    def classification(self) -> str:
        """The class of Table IV (Defs. 2.2, 3.2–3.4): one of :data:`CLASSES`."""
        return classify_ranks(self.bias_force is not None, self.rank_j, self.rank_a, self.joints)

    @cached_property
    def sub_bias_forces(self) -> list[np.ndarray]:
        """The extreme rays of {f ≥ 0, J_jᵀ f = 0} (Def. 4.1), each scaled so its
        smallest positive entry is 1, in order of their supports."""
        return extreme_rays(self.jacobian)

    @cached_property
    def decomposition(self) -> list[tuple[int, ...]] | None:
        """The finest separation into SubTDMs (Prop. 4.1): tendon index groups, or None
        when the mechanism is not separable (or not a TDM)."""
        partitions = subtdm_partitions(self.jacobian, self.sub_bias_forces)
        if not partitions:
            return None
        return max(partitions, key=lambda p: (len(p), [tuple(-i for i in block) for block in p]))

    @property
    def separable(self) -> bool:
        return self.decomposition is not None

    @cached_property
    def decoupled(self) -> bool:
        """Def. 4.3: some separation into SubTDMs has ``rank J_j = Σ rank J_jk``."""
        return any(
            sum(rank(self.jacobian[list(block)]) for block in partition) == self.rank_j
            for partition in subtdm_partitions(self.jacobian, self.sub_bias_forces)
        )

    def summary(self) -> dict:
        """Everything the ``classify`` command prints (JSON-ready)."""
        bias = self.bias_force
        return {
            "class": self.classification,
            "joints": self.joints,
            "rank_j": self.rank_j,
            "rank_a": self.rank_a,
            "bias_force": None if bias is None else bias.tolist(),
            "sub_bias_forces": [ray.tolist() for ray in self.sub_bias_forces],
            "separable": self.separable,
            "decoupled": self.decoupled if self.bias_force is not None else False,
            "subtdms": None if self.decomposition is None else [list(block) for block in self.decomposition],
        }


def classify_ranks(has_bias: bool, rank_j: int, rank_a: int, joints: int) -> str:
    """Table IV as a decision procedure (the flow of Ozawa Fig. 5)."""
    if not isinstance(has_bias, (bool, np.bool_)):
        raise InvalidInputError(f"has_bias must be true or false, got {describe(has_bias)}")
    joints = as_count(joints, "joints", 1, MAX_ENTRIES)
    rank_j = as_count(rank_j, "rank_j", 0, joints)
    rank_a = as_count(rank_a, "rank_a", 0, rank_j)
    return classify_ranks_unchecked(has_bias, rank_j, rank_a, joints)


def classify_ranks_unchecked(has_bias: bool, rank_j: int, rank_a: int, joints: int) -> str:
    """:func:`classify_ranks` of arguments already checked (the atlas's inner loop, which
    classifies millions of rank tuples that its own entry has checked)."""
    if not has_bias:
        return "nontendon-drivable"
    if rank_j == joints:
        if rank_a == joints:
            return "CF"
        return "CP" if rank_a == 0 else "CS"
    if rank_a == 0:
        return "UP"
    return "UF" if rank_a == rank_j else "US"


def positive_bias_force(jacobian) -> np.ndarray | None:
    """A bias force f > 0 with ``J_jᵀ f = 0`` (Ozawa Eq. (4) with τ = 0, Prop. 2.1), or None.

    Solved as the linear programme min Σf subject to ``J_jᵀ f = 0`` and f ≥ 1 (any
    positive solution can be scaled to meet f ≥ 1, so this loses nothing), then
    verified: ``‖J_jᵀ f‖∞ ≤ BIAS_TOLERANCE · max|J| · Σf`` and min f > 0.
    """
    j = as_jacobian(jacobian, "jacobian")
    tendons, joints = j.shape
    if tendons == 0 or joints == 0:
        raise InvalidInputError("a mechanism needs at least one tendon and one joint")
    result = linprog(np.ones(tendons), A_eq=j.T, b_eq=np.zeros(joints), bounds=[(1.0, None)] * tendons, method="highs")
    if result.status != 0:
        return None
    f = np.asarray(result.x, dtype=float)
    scale = max(float(np.abs(j).max()), 1e-300) * float(f.sum())
    if np.abs(j.T @ f).max() > BIAS_TOLERANCE * scale or f.min() <= 0:
        return None
    # Integer-valued Jacobians have integer optimal vertices; show them as such.
    rounded = np.round(f)
    return rounded if np.allclose(f, rounded, atol=1e-9) and np.abs(j.T @ rounded).max() <= BIAS_TOLERANCE * scale else f


def null_vector(matrix) -> np.ndarray | None:
    """The null vector of ``matrix`` if its null space is one-dimensional, else None."""
    m = _matrix(matrix, "matrix")
    columns = m.shape[1]
    if m.shape[0] == 0:
        return np.ones(1) if columns == 1 else None
    _, singular, vt = np.linalg.svd(m)
    largest = max(singular.max() if singular.size else 0.0, 1e-300)
    nonzero = int(np.sum(singular > RANK_TOLERANCE * max(m.shape) * largest)) if singular.size and singular.max() > 0 else 0
    if columns - nonzero != 1:
        return None
    return vt[-1]


def extreme_rays(jacobian) -> list[np.ndarray]:
    """Extreme rays of the cone {f ≥ 0, J_jᵀ f = 0}, by their minimal supports: the
    sub-bias forces of Ozawa Def. 4.1 (Ozawa Eq. (20)).

    A nonnegative null vector is extreme exactly when no other one has a smaller
    support, i.e. when the rows on its support leave a one-dimensional null space
    of J_Sᵀ spanned by a vector of one sign.  Every support is tried, which is
    exact and fast for the few tendons of a finger (2^L subsets).
    """
    j = _matrix(jacobian, "jacobian")
    tendons = j.shape[0]
    if tendons > MAX_DECOMPOSITION_TENDONS:
        raise InvalidInputError(f"sub-bias forces are computed for at most {MAX_DECOMPOSITION_TENDONS} tendons, got {tendons}")
    if j.shape[1] > MAX_JOINTS:
        raise InvalidInputError(f"sub-bias forces are computed for at most {MAX_JOINTS} joints, got {j.shape[1]}")
    rays = []
    for size in range(1, tendons + 1):
        for support in combinations(range(tendons), size):
            vector = null_vector(j[list(support)].T)
            if vector is None:
                continue
            if np.all(vector < 0):
                vector = -vector
            if not np.all(vector > RANK_TOLERANCE * np.abs(vector).max()):
                continue
            ray = np.zeros(tendons)
            ray[list(support)] = vector / vector.min()
            rounded = np.round(ray, 9)
            rays.append(np.where(np.abs(rounded - np.round(rounded)) < 1e-9, np.round(rounded), rounded))
    return rays


def _set_partitions(items: list[int]):
    if not items:
        yield []
        return
    first, rest = items[0], items[1:]
    for partition in _set_partitions(rest):
        yield [(first,)] + partition
        for index in range(len(partition)):
            yield partition[:index] + [tuple(sorted((first,) + partition[index]))] + partition[index + 1 :]


def subtdm_partitions(jacobian, rays=None) -> list[list[tuple[int, ...]]]:
    """Every partition of the tendons into two or more groups each of which is a TDM
    on its own (has a positive bias force on its rows), i.e. every separation of
    Prop. 4.1.  A group is a TDM exactly when the extreme rays supported inside it
    cover all its tendons."""
    j = _matrix(jacobian, "jacobian")
    if j.shape[0] > MAX_DECOMPOSITION_TENDONS:
        raise InvalidInputError(f"separations are computed for at most {MAX_DECOMPOSITION_TENDONS} tendons, got {j.shape[0]}")
    rays = extreme_rays(j) if rays is None else [as_array(ray, (j.shape[0],), "ray", np.inf, low=0.0) for ray in rays]
    supports = [frozenset(np.flatnonzero(ray > 0).tolist()) for ray in rays]
    tendons = j.shape[0]
    if tendons < 2:
        return []
    covered_by_rays = frozenset().union(*supports) if supports else frozenset()
    if len(covered_by_rays) < tendons:
        return []

    def is_tdm(block: tuple[int, ...]) -> bool:
        group = frozenset(block)
        inside = [s for s in supports if s <= group]
        return bool(inside) and frozenset().union(*inside) == group

    valid = []
    for partition in _set_partitions(list(range(tendons))):
        if len(partition) >= 2 and all(is_tdm(block) for block in partition):
            valid.append(sorted(partition))
    return valid


# ---------------------------------------------------------------- equilibria (Ozawa Eqs. (8)–(18))


def equilibrium_shift(mechanism: Mechanism, delta_theta, k_active, k_passive, radii=None) -> np.ndarray:
    """Joint displacement Δq that an actuator displacement Δθ causes at equilibrium (Ozawa Eq. (15)):
    ``Δq = −(J_aᵀK_aJ_a + J_eᵀK_eJ_e)⁻¹ J_aᵀ K_a R_a Δθ``.

    ``k_active``, ``k_passive`` are the tendon stiffnesses (scalars or one per tendon);
    ``radii`` the actuator pulley radii (default 1).  Needs rank J_j = N (a C-TDM).
    """
    a, e = _tendons(mechanism)
    ka = np.diag(_per_tendon(k_active, a.shape[0], "k_active", as_stiffness))
    ke = np.diag(_per_tendon(k_passive, e.shape[0], "k_passive", as_stiffness))
    ra = np.diag(_per_tendon(1.0 if radii is None else radii, a.shape[0], "radii", _radii))
    delta_theta = as_array(delta_theta, (a.shape[0],), "delta_theta (one per active tendon)", MAX_VALUE, " rad")
    stiffness = a.T @ ka @ a + e.T @ ke @ e
    if rank(stiffness) < mechanism.joints:
        raise InvalidInputError("the joint stiffness J_aᵀK_aJ_a + J_eᵀK_eJ_e is singular: no unique equilibrium (a U-TDM)")
    return -np.linalg.solve(stiffness, a.T @ ka @ ra @ delta_theta)


def controllable_subspace(mechanism: Mechanism, k_active=1.0, k_passive=1.0) -> np.ndarray:
    """An orthonormal basis (columns) of the directions of the controllable affine
    subspace T∞ (Ozawa Eq. (17)), ``Re{(J_aᵀK_aJ_a + J_eᵀK_eJ_e)⁻¹ J_aᵀ}``; its dimension
    is rank J_a (Ozawa Eq. (18))."""
    a, e = _tendons(mechanism)
    ka = np.diag(_per_tendon(k_active, a.shape[0], "k_active", as_stiffness))
    ke = np.diag(_per_tendon(k_passive, e.shape[0], "k_passive", as_stiffness))
    stiffness = a.T @ ka @ a + e.T @ ke @ e
    if rank(stiffness) < mechanism.joints:
        raise InvalidInputError("the joint stiffness is singular: T∞ is not defined (a U-TDM)")
    image = np.linalg.solve(stiffness, a.T) if a.shape[0] else np.zeros((mechanism.joints, 0))
    if image.size == 0:
        return image
    u, singular, _ = np.linalg.svd(image, full_matrices=False)
    return u[:, : rank(image)]


def _tendons(mechanism) -> tuple[np.ndarray, np.ndarray]:
    if not isinstance(mechanism, Mechanism):
        raise InvalidInputError(f"mechanism must be a Mechanism, got {type(mechanism).__name__}")
    return mechanism.active, mechanism.passive


def _radii(value, size, name: str) -> np.ndarray:
    return as_array(value, None if size is None else (size,), name, MAX_ENTRY, " m", low=0.0, low_open=True)


def _per_tendon(value, tendons: int, name: str, check) -> np.ndarray:
    """One value for every tendon: a scalar (the same for all) or ``tendons`` values."""
    values = check(value, None, name)
    if values.ndim == 0:
        return np.full(tendons, float(values))
    if values.shape != (tendons,):
        raise InvalidInputError(f"{name} must be one number or {tendons} (one per tendon), got shape {values.shape}")
    return values
