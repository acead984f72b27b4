import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from repro.ozawa.tdm.atlas import UNIVERSES, atlas, brute_force, count, has_positive_bias, pair_weight
from repro.ozawa.tdm.mechanism import positive_bias_force


@pytest.fixture(scope="module")
def full_atlas():
    return atlas(3)


def test_atlas_equals_brute_force_where_feasible():
    for joints, tendons in ((1, 2), (2, 3), (2, 4)):
        assert count(joints, tendons) == brute_force(joints, tendons)


def test_totals_are_every_labelled_pair(full_atlas):
    for row in full_atlas:
        joints, tendons = row["joints"], row["tendons"]
        total = sum(row["counts"].values())
        if row["universe"] == "all":
            assert total == 3 ** (joints * tendons) * 2**tendons
        else:
            distinct = np.prod([3**joints - 1 - i for i in range(tendons)])
            assert total == distinct * 2**tendons


def test_pair_weights_of_the_smallest_cases_by_hand():
    # Their sums over all row sets are checked through the totals above.
    assert pair_weight(2, 1, 1) == 3  # rows (s, s): active sets {1}, {2}, {1, 2}
    assert pair_weight(2, 1, 0) == 1
    assert pair_weight(2, 2, 1) == 2


rows3 = st.lists(st.tuples(st.integers(-1, 1), st.integers(-1, 1), st.integers(-1, 1)), min_size=1, max_size=6)


@given(rows3)
def test_stiemke_test_agrees_with_the_linear_programme(rows):
    vectors = np.array(rows)
    assert has_positive_bias(vectors) == (positive_bias_force(vectors.astype(float)) is not None)


def test_structural_zeros(full_atlas):
    for row in full_atlas:
        if row["joints"] < 3:
            assert row["counts"]["US"] == 0  # US needs 0 < rank J_a < rank J_j < N
    assert set(row["universe"] for row in atlas(1)) == set(UNIVERSES)
