import numpy as np
import pytest
from hypothesis import assume, given
from hypothesis import strategies as st

from repro.common.errors import InvalidInputError
from repro.ozawa.tdm.design import canonical_w, design_product, design_subtdm, design_tdm, is_cstm, is_stm, is_tstm
from repro.ozawa.tdm.mechanism import CLASSES, Mechanism, classify_ranks, extreme_rays, positive_bias_force

entry = st.integers(-1, 1)


@st.composite
def mechanisms(draw):
    joints = draw(st.integers(1, 3))
    tendons = draw(st.integers(1, 6))
    rows = draw(st.lists(st.lists(entry, min_size=joints, max_size=joints), min_size=tendons, max_size=tendons))
    active = draw(st.integers(0, tendons))
    return np.array(rows, dtype=float), active


def build(matrix, active):
    return Mechanism(matrix[:active], matrix[active:])


@given(mechanisms())
def test_bias_force_meets_its_definition(case):
    matrix, active = case
    mech = build(matrix, active)
    f = mech.bias_force
    if f is not None:
        assert f.min() > 0
        assert np.abs(matrix.T @ f).max() <= 1e-9 * max(1.0, np.abs(matrix).max()) * f.sum()
    for ray in mech.sub_bias_forces:
        assert ray.min() >= 0 and ray.max() > 0
        assert np.abs(matrix.T @ ray).max() <= 1e-9 * ray.sum()
    assert mech.classification in CLASSES


@given(mechanisms(), st.integers(0, 2**32 - 1))
def test_class_invariant_under_theorem_3_1(case, seed):
    matrix, active = case
    mech = build(matrix, active)
    rng = np.random.default_rng(seed)
    joints = matrix.shape[1]
    t = rng.normal(size=(joints, joints))
    assume(abs(np.linalg.det(t)) > 1e-2)
    scales = rng.uniform(0.2, 5.0, size=matrix.shape[0])
    order_a = rng.permutation(active)
    order_e = active + rng.permutation(matrix.shape[0] - active)
    transformed = (scales[:, None] * matrix) @ t
    other = Mechanism(transformed[order_a], transformed[order_e])
    assert other.classification == mech.classification
    assert other.separable == mech.separable


def test_papers_examples():
    cf4 = Mechanism.from_lists([[1, 1], [1, -1], [-1, 0], [-1, -1]])
    assert cf4.classification == "CF"
    assert {tuple(r) for r in cf4.sub_bias_forces} == {(1, 1, 2, 0), (1, 0, 0, 1)}
    assert not cf4.separable
    cs2 = Mechanism.from_lists([[1, 1], [-1, -1]], [[1, 0], [-1, 0]])
    assert cs2.classification == "CS" and cs2.separable and cs2.decoupled
    cs4 = Mechanism.from_lists([[1, 1], [-1, -1]], [[1, -1], [-1, 1], [1, 0], [-1, 0]])
    assert cs4.separable and not cs4.decoupled


def test_separable_by_partition_not_by_shared_rays():
    # Rays {a,d} and {c,b} cross the groups {a,b}, {c,d}; it is still separable.
    mech = Mechanism.from_lists([[1], [-1], [1], [-1]])
    assert mech.separable and len(mech.decomposition) == 2


@pytest.mark.parametrize(
    "rows, expected",
    [([[1], [1]], "nontendon-drivable"), ([[0, 0]], "UP"), ([[1, 0]], "nontendon-drivable"), ([[1], [-1]], "CF")],
)
def test_degenerate_cases(rows, expected):
    assert Mechanism.from_lists(rows).classification == expected


def test_table_iv():
    assert classify_ranks(True, 2, 2, 2) == "CF"
    assert classify_ranks(True, 2, 0, 2) == "CP"
    assert classify_ranks(True, 2, 1, 2) == "CS"
    assert classify_ranks(True, 1, 1, 2) == "UF"
    assert classify_ranks(True, 2, 1, 3) == "US"
    assert classify_ranks(True, 1, 0, 2) == "UP"
    assert classify_ranks(False, 2, 2, 2) == "nontendon-drivable"


@pytest.mark.parametrize(
    "active, passive, message",
    [
        (None, None, "at least one tendon"),
        ([[1, 1], [1]], None, "ragged"),
        ([[1, np.nan]], None, "non-finite"),
        ([[1, "a"]], None, "not a number"),
        ([[1, 1]], [[1, 1, 1]], "columns"),
        ([[]], None, "one joint"),
        ("abc", None, "list of rows"),
    ],
)
def test_bad_mechanisms(active, passive, message):
    with pytest.raises(InvalidInputError, match=message):
        Mechanism.from_lists(active, passive)


def test_series_properties_of_example_5_1():
    assert is_stm([[1, 1, 0, 0, 0], [0, 0, 0, 1, -1]]) and not is_cstm([[1, 1, 0, 0, 0], [0, 0, 0, 1, -1]])
    assert is_cstm([[1, 1, 0, 0], [0, -1, 1, 0], [-1, 1, 1, 0]]) and not is_tstm([[1, 1, 0, 0], [0, -1, 1, 0], [-1, 1, 1, 0]])
    assert is_tstm([[1, 1, 0, 0], [1, -1, 1, 0], [-1, 1, 1, 0]])
    assert not is_stm([[1, 1, 0, 1], [-1, 1, 1, 0]])


@given(st.integers(1, 4), st.integers(1, 3), st.integers(0, 10_000))
def test_canonical_w_has_a_positive_bias(dof, alpha, seed):
    w = canonical_w(dof, dof + alpha, rng=np.random.default_rng(seed))
    assert positive_bias_force(w) is not None


def test_example_5_2_and_design_procedure():
    t = [[-1, 0], [1, 1]]
    j2 = design_product(np.eye(3), [[1, 0], [0, 1], [-2, -1]], t)
    assert j2.tolist() == [[-1, 0], [1, 1], [1, -1]]
    designed = design_subtdm([[0, 1, -1], [1, -1, 0]], 3, seed=4)
    assert is_cstm(designed) and Mechanism.from_lists(None, designed).classification == "UP"
    again = design_subtdm([[0, 1, -1], [1, -1, 0]], 3, seed=4)
    assert np.array_equal(designed, again)  # seeded
    stacked = design_tdm([{"T": [[0.5, 0.5, 0.5]], "W": [[1], [-1]]}, {"T": [[0, 1, -1], [1, -1, 0]], "tendons": 4}])
    assert stacked.shape == (6, 3)
    with pytest.raises(InvalidInputError, match="condition"):
        design_tdm([{"T": [[1, 1, 1]], "tendons": 2}])


def test_extreme_rays_of_a_zero_row():
    assert [r.tolist() for r in extreme_rays(np.array([[0.0, 0.0], [1.0, 0.0], [-1.0, 0.0]]))] == [[1, 0, 0], [0, 1, 1]]
