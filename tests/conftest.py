import numpy as np
import pytest
from hypothesis import settings

from repro.data import takuma_parameters

settings.register_profile("repro", deadline=None, derandomize=True, max_examples=200)
settings.load_profile("repro")


@pytest.fixture(scope="session")
def params():
    return takuma_parameters()


@pytest.fixture(scope="session")
def jump(params):
    return np.asarray(params.jump_posture)
