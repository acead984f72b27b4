import os
from collections import Counter

import numpy as np
import pytest
from hypothesis import settings

from repro.common.memo import DISABLE_VARIABLE
from repro.takuma.data import takuma_parameters

settings.register_profile("repro", deadline=None, derandomize=True, max_examples=200)
settings.load_profile("repro")


def pytest_configure(config):
    """Tests compute the studies they call instead of reading them from the book's store
    (:mod:`repro.common.memo`): a test that patches a module (a data folder, a simulator
    stand-in) would otherwise store a result computed under the patch, and a test of a
    study must run the study.  ``tests/test_status.py`` alone shares the book's store."""
    config._repro_cache_setting = os.environ.get(DISABLE_VARIABLE)
    os.environ[DISABLE_VARIABLE] = "1"


def pytest_unconfigure(config):
    previous = getattr(config, "_repro_cache_setting", None)
    if previous is None:
        os.environ.pop(DISABLE_VARIABLE, None)
    else:
        os.environ[DISABLE_VARIABLE] = previous


@pytest.fixture(scope="session")
def params():
    return takuma_parameters()


@pytest.fixture(scope="session")
def jump(params):
    return np.asarray(params.jump_posture)


#: Generated bad or extreme inputs per public function (tests/test_robustness.py).
ROBUSTNESS_COUNTS: Counter = Counter()


def pytest_sessionfinish(session):
    # Under pytest-xdist each worker counts its own inputs; they travel to the
    # controller with the worker's output.
    workeroutput = getattr(session.config, "workeroutput", None)
    if workeroutput is not None:
        workeroutput["robustness_counts"] = dict(ROBUSTNESS_COUNTS)


@pytest.hookimpl(optionalhook=True)
def pytest_testnodedown(node, error):
    ROBUSTNESS_COUNTS.update(getattr(node, "workeroutput", {}).get("robustness_counts", {}))


def pytest_terminal_summary(terminalreporter):
    if ROBUSTNESS_COUNTS:
        terminalreporter.section("robustness: generated inputs per function")
        for name, number in sorted(ROBUSTNESS_COUNTS.items()):
            terminalreporter.write_line(f"{name:40s} {number:6d}")
        terminalreporter.write_line(f"{'total':40s} {sum(ROBUSTNESS_COUNTS.values()):6d}")
