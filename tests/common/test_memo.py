import logging
import multiprocessing
import time
from dataclasses import dataclass

import numpy as np
import pytest

from repro.common import cachefile, memo


@dataclass(frozen=True)
class Frozen:
    size: float


@dataclass
class Mutable:
    size: float


@pytest.fixture
def counted(tmp_path, monkeypatch):
    """A study that counts its runs, cached in a folder of its own, with the cache on."""
    monkeypatch.delenv(memo.DISABLE_VARIABLE, raising=False)
    calls = []

    @memo.disk_cached(folder=tmp_path)
    def study(angles=(30.0, 60.0), scale: float = 1.0, shape=None):
        calls.append((angles, scale, shape))
        return {"rows": [a * scale for a in angles]}

    return study, calls, tmp_path


def entries(folder):
    return sorted(folder.glob("*.pickle"))


def test_a_study_runs_once_per_argument_set(counted):
    study, calls, folder = counted
    first = study()
    assert study() == first == study((30.0, 60.0), scale=1.0) == {"rows": [30.0, 60.0]}
    assert len(calls) == 1 and len(entries(folder)) == 1
    assert study(scale=2.0) == {"rows": [60.0, 120.0]} and study((30.0,)) == {"rows": [30.0]}
    assert len(calls) == 3 and len(entries(folder)) == 3


def test_the_key_holds_the_code_fingerprint(counted, monkeypatch):
    study, calls, _ = counted
    study()
    monkeypatch.setattr(memo, "code_fingerprint", lambda: "another version of the package")
    study()
    assert len(calls) == 2


def test_a_frozen_dataclass_is_a_key_and_a_mutable_one_is_not(counted):
    study, calls, folder = counted
    study(shape=Frozen(1.0))
    study(shape=Frozen(1.0))
    study(shape=Frozen(2.0))
    assert len(calls) == 2
    study(shape=Mutable(1.0))
    study(shape=Mutable(1.0))
    assert len(calls) == 4 and len(entries(folder)) == 2


def test_each_returned_value_is_a_copy(counted):
    study, _, _ = counted
    study()["rows"].append("changed by a caller")
    assert study() == {"rows": [30.0, 60.0]}


@pytest.mark.parametrize(
    "damage",
    [
        lambda blob: blob[: len(blob) // 2],  # a write cut short
        lambda blob: b"",
        lambda blob: blob.replace(b"@", b"A"),  # content changed: the pickle of 60.0 holds '@'
        lambda blob: blob.replace(cachefile.MAGIC, b"something else\n"),
        lambda blob: cachefile.MAGIC + b"{not json\n" + blob.split(b"\n", 2)[2],
    ],
    ids=["truncated", "empty", "tampered", "foreign", "bad-header"],
)
def test_a_damaged_entry_is_reported_and_recomputed_never_served(counted, caplog, damage):
    study, calls, folder = counted
    study()
    (path,) = entries(folder)
    path.write_bytes(damage(path.read_bytes()))
    with caplog.at_level(logging.WARNING, logger=memo.__name__):
        assert study() == {"rows": [30.0, 60.0]}
    assert len(calls) == 2
    assert "damaged" in caplog.text and path.name in caplog.text
    caplog.clear()
    with caplog.at_level(logging.WARNING, logger=memo.__name__):
        assert study() == {"rows": [30.0, 60.0]}
    assert len(calls) == 2 and not caplog.text  # repaired by the recomputation


def test_an_entry_stored_under_another_key_is_not_served(counted):
    study, calls, folder = counted
    study(scale=1.0)
    study(scale=2.0)
    one, two = entries(folder)
    one.write_bytes(two.read_bytes())  # a whole, verified entry, of the other call
    assert study(scale=1.0) == {"rows": [30.0, 60.0]} and study(scale=2.0) == {"rows": [60.0, 120.0]}
    assert len(calls) == 3


def test_the_variable_turns_the_cache_off(counted, monkeypatch):
    study, calls, folder = counted
    monkeypatch.setenv(memo.DISABLE_VARIABLE, "1")
    study()
    study()
    assert len(calls) == 2 and not entries(folder)
    monkeypatch.setenv(memo.DISABLE_VARIABLE, "0")
    study()
    study()
    assert len(calls) == 3


def test_a_failing_study_stores_nothing_and_a_wrong_call_gets_its_own_error(tmp_path, monkeypatch):
    monkeypatch.delenv(memo.DISABLE_VARIABLE, raising=False)

    @memo.disk_cached(folder=tmp_path)
    def refuses(value: float = 1.0):
        raise ValueError(f"refused {value}")

    with pytest.raises(ValueError, match="refused 2.0"):
        refuses(2.0)
    with pytest.raises(TypeError):
        refuses(1.0, 2.0)
    assert [p.name for p in tmp_path.iterdir() if p.suffix != ".lock"] == []  # neither an entry nor a temporary file


def test_a_float_and_a_numpy_float_of_one_value_share_a_key():
    assert memo.entry_key("f", {"x": 0.1}) == memo.entry_key("f", {"x": np.float64(0.1)})
    assert memo.entry_key("f", {"x": 0.1}) != memo.entry_key("f", {"x": float(np.nextafter(0.1, 1.0))})
    assert memo.entry_key("f", {"x": (1.0,)}) != memo.entry_key("f", {"x": [1.0]})


def _slow_study_in_a_process(folder, log):
    @memo.disk_cached(folder=folder)
    def slow(x: float = 1.0):
        with open(log, "a") as stream:
            stream.write("ran\n")
        time.sleep(0.3)
        return x * 2

    return slow()


def test_two_processes_asking_for_one_study_at_once_compute_it_once(tmp_path, monkeypatch):
    monkeypatch.delenv(memo.DISABLE_VARIABLE, raising=False)
    log = tmp_path / "runs.txt"
    context = multiprocessing.get_context("fork")
    with context.Pool(2) as pool:
        results = pool.starmap(_slow_study_in_a_process, [(tmp_path, log), (tmp_path, log)])
    assert results == [2.0, 2.0]
    assert log.read_text() == "ran\n"
