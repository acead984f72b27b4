import json
import subprocess
import sys
import time
from pathlib import Path

import pytest

from repro.common import sweep
from repro.common.errors import InvalidInputError

TASKS = [{"knee": [-0.01, 0.09 + 0.01 * i], "hip": [-0.03, 0.23]} for i in range(4)]
JUMP = "repro.takuma.experiments.jump_task"


def test_two_worker_pool_equals_serial(tmp_path):
    serial = sweep.run(JUMP, TASKS, cache_dir=None, serial=True, progress=False)
    parallel = sweep.run(JUMP, TASKS, cache_dir=None, serial=False, workers=2, progress=False)
    assert parallel == serial


def test_a_failing_task_in_the_pool_ends_the_sweep_with_its_error():
    bad = [*TASKS[:2], {"knee": [-0.01, float("nan")], "hip": [-0.03, 0.23]}, *TASKS[2:]]
    with pytest.raises(InvalidInputError, match="task knee"):
        sweep.run(JUMP, bad, cache_dir=None, serial=False, workers=2, progress=False)


def test_a_small_sweep_runs_serially_unasked(monkeypatch):
    """Four jumps (a fraction of a second) are below :data:`MIN_POOL_SECONDS`: no pool
    starts; a sweep whose tasks are slow enough does start one."""
    started = []
    monkeypatch.setattr(sweep, "_run_locally", lambda *args: started.append(args[2]))
    serial = sweep.run(JUMP, TASKS, cache_dir=None, serial=True, progress=False)
    assert sweep.run(JUMP, TASKS, cache_dir=None, progress=False) == serial
    assert started == []
    monkeypatch.setattr(sweep, "MIN_POOL_SECONDS", 1e-6)
    sweep.run(JUMP, TASKS, cache_dir=None, progress=False)
    assert started == [list(range(sweep.PROBE_TASKS, len(TASKS)))]  # the probes ran here, the rest went out


def test_batches_hold_about_batch_seconds_and_cover_every_task():
    missing = list(range(1000))
    for count, seconds in [(2, 0.04), (2, None), (3, 10.0), (2, 1e-9)]:
        batches = sweep._batches(missing, count, seconds)
        assert sorted(i for batch in batches for i in batch) == missing
        assert len(batches) >= min(len(missing), sweep.BATCHES_PER_WORKER * count)
        if seconds is not None and seconds < sweep.BATCH_SECONDS:
            assert len(batches[0]) * seconds <= sweep.BATCH_SECONDS * 1.5
    assert len(sweep._batches(missing, 2, 0.04)[0]) == round(sweep.BATCH_SECONDS / 0.04)


@pytest.mark.parametrize("bad", [{"serial": "yes"}, {"workers": 0}, {"workers": 2.5}, {"address": ""}])
def test_bad_run_options_are_named(bad):
    with pytest.raises(InvalidInputError, match=next(iter(bad))):
        sweep.run(JUMP, TASKS, cache_dir=None, progress=False, **bad)


def _wait_for(condition, seconds: float, what: str) -> None:
    deadline = time.monotonic() + seconds
    while not condition():
        if time.monotonic() > deadline:
            raise TimeoutError(f"{what} did not come up within {seconds} s")
        time.sleep(0.1)


@pytest.fixture
def scheduler(tmp_path):
    """A Dask scheduler and two workers, each its own process (the ``dask`` commands) on
    127.0.0.1; the scheduler picks a free port and writes it to a scheduler file.
    Every process is stopped however the test ends."""
    dask = str(Path(sys.executable).with_name("dask"))
    info = tmp_path / "scheduler.json"
    processes = []
    log = (tmp_path / "dask.log").open("w")

    def start(*args):
        processes.append(subprocess.Popen([dask, *args], stdout=log, stderr=subprocess.STDOUT, cwd=tmp_path))

    try:
        start("scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard", "--scheduler-file", str(info))
        _wait_for(info.exists, 20, "the scheduler")
        address = json.loads(info.read_text())["address"]
        for _ in range(2):
            worker = ("worker", address, "--host", "127.0.0.1", "--nthreads", "1", "--no-nanny", "--no-dashboard")
            start(*worker)
        from dask.distributed import Client

        with Client(address, timeout=20) as client:
            client.wait_for_workers(2, timeout=25)
        yield address
    finally:
        # Killed, not terminated: a Dask worker asked to stop closes gracefully for
        # about ten seconds, and these processes hold nothing worth closing.
        for process in processes:
            process.kill()
        for process in processes:
            process.wait()
        log.close()


def test_a_sweep_through_a_running_scheduler_equals_serial(scheduler, monkeypatch):
    serial = sweep.run(JUMP, TASKS, cache_dir=None, serial=True, progress=False)

    def not_here(*args):
        raise AssertionError("a task ran in the test's own process")

    monkeypatch.setattr(sweep, "_evaluate", not_here)
    assert sweep.run(JUMP, TASKS, cache_dir=None, address=scheduler, progress=False) == serial


def test_cache_reuses_and_keys_on_every_input(tmp_path, monkeypatch):
    calls = []
    first = sweep.run("repro.takuma.experiments.jump_task", TASKS[:2], cache_dir=tmp_path, serial=True, progress=False)
    assert len(list(tmp_path.glob("*.json"))) == 2
    monkeypatch.setattr(sweep, "_evaluate", lambda name, task: calls.append(task) or {"fresh": True})
    again = sweep.run("repro.takuma.experiments.jump_task", TASKS[:2], cache_dir=tmp_path, serial=True, progress=False)
    assert again == first and calls == []  # served from the cache
    changed = [dict(TASKS[0], tension=9.0)]
    fresh = sweep.run("repro.takuma.experiments.jump_task", changed, cache_dir=tmp_path, serial=True, progress=False)
    assert fresh == [{"fresh": True}]
    stored = json.loads(next(tmp_path.glob("*.json")).read_text())
    assert isinstance(stored, dict)


def test_a_cached_result_is_the_fresh_one_down_to_its_key_order(tmp_path):
    fresh = sweep.run(JUMP, TASKS[:1], cache_dir=tmp_path, serial=True, progress=False)
    cached = sweep.run(JUMP, TASKS[:1], cache_dir=tmp_path, serial=True, progress=False)
    assert cached == fresh and list(cached[0]) == list(fresh[0])
    assert list(fresh[0]) != sorted(fresh[0])  # the order is the function's, not sorted


def test_keys_differ_for_different_tasks():
    assert sweep.task_key("f", {"a": 1}) != sweep.task_key("f", {"a": 2})
    assert sweep.task_key("f", {"a": 1, "b": 2}) == sweep.task_key("f", {"b": 2, "a": 1})


def test_bad_tasks_are_named():
    with pytest.raises(InvalidInputError, match="JSON"):
        sweep.task_key("f", {"a": object()})
    with pytest.raises(AttributeError):
        sweep.run("repro.takuma.experiments.no_such_function", TASKS, cache_dir=None, serial=True)


def test_fingerprint_covers_every_subpackage_and_the_data():
    files = {p.relative_to(sweep.PACKAGE_DIR.parent).as_posix() for p in sweep.fingerprinted_files() if p.suffix == ".py"}
    assert {"repro/takuma/simulation.py", "repro/ozawa/finger_simulation.py", "repro/common/sweep.py", "repro/cli.py"} <= files
    assert any(name.endswith("takuma2020_parameters.csv") for name in (p.name for p in sweep.fingerprinted_files()))


def test_fingerprint_changes_with_a_module_in_a_subpackage_or_a_data_file(tmp_path):
    package, data = tmp_path / "repro", tmp_path / "data"
    (package / "takuma").mkdir(parents=True)
    data.mkdir()
    (package / "takuma" / "simulation.py").write_text("STEP = 1e-3\n")
    (data / "parameters.csv").write_text("tension,10\n")
    before = sweep.source_fingerprint(package, data)
    (package / "takuma" / "simulation.py").write_text("STEP = 5e-4\n")
    after_code = sweep.source_fingerprint(package, data)
    (data / "parameters.csv").write_text("tension,12\n")
    after_data = sweep.source_fingerprint(package, data)
    assert len({before, after_code, after_data}) == 3
    # A file moved to another subpackage is another input too.
    (package / "takuma" / "simulation.py").rename(package / "simulation.py")
    assert sweep.source_fingerprint(package, data) != after_data
