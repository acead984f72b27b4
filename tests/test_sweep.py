import json

import pytest

from repro import sweep
from repro.errors import InvalidInputError

TASKS = [{"knee": [-0.01, 0.09 + 0.01 * i], "hip": [-0.03, 0.23]} for i in range(4)]


def test_two_worker_cluster_equals_serial(tmp_path):
    serial = sweep.run("repro.jump_study.jump_task", TASKS, cache_dir=None, serial=True, progress=False)
    parallel = sweep.run("repro.jump_study.jump_task", TASKS, cache_dir=None, workers=2, progress=False)
    assert parallel == serial


def test_cache_reuses_and_keys_on_every_input(tmp_path, monkeypatch):
    calls = []
    first = sweep.run("repro.jump_study.jump_task", TASKS[:2], cache_dir=tmp_path, serial=True, progress=False)
    assert len(list(tmp_path.glob("*.json"))) == 2
    monkeypatch.setattr(sweep, "_evaluate", lambda name, task: calls.append(task) or {"fresh": True})
    again = sweep.run("repro.jump_study.jump_task", TASKS[:2], cache_dir=tmp_path, serial=True, progress=False)
    assert again == first and calls == []  # served from the cache
    changed = [dict(TASKS[0], tension=9.0)]
    assert sweep.run("repro.jump_study.jump_task", changed, cache_dir=tmp_path, serial=True, progress=False) == [{"fresh": True}]
    stored = json.loads(next(tmp_path.glob("*.json")).read_text())
    assert isinstance(stored, dict)


def test_keys_differ_for_different_tasks():
    assert sweep.task_key("f", {"a": 1}) != sweep.task_key("f", {"a": 2})
    assert sweep.task_key("f", {"a": 1, "b": 2}) == sweep.task_key("f", {"b": 2, "a": 1})


def test_bad_tasks_are_named():
    with pytest.raises(InvalidInputError, match="JSON"):
        sweep.task_key("f", {"a": object()})
    with pytest.raises(AttributeError):
        sweep.run("repro.jump_study.no_such_function", TASKS, cache_dir=None, serial=True)
