import json
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from repro.common import sweep
from repro.common.cachefile import read_entry
from repro.common.errors import InvalidInputError

TASKS = [{"knee": [-0.01, 0.09 + 0.01 * i], "hip": [-0.03, 0.23]} for i in range(4)]
JUMP = "repro.takuma.studies.jump_task"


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
    Yields the address and the workers' processes.  Every process is stopped however
    the test ends."""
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
        yield address, processes[1:]
    finally:
        # Killed, not terminated: a Dask worker asked to stop closes gracefully for
        # about ten seconds, and these processes hold nothing worth closing.
        for process in processes:
            process.kill()
        for process in processes:
            process.wait()
        log.close()


def test_a_sweep_through_a_running_scheduler_equals_serial(scheduler, monkeypatch):
    address, _ = scheduler
    serial = sweep.run(JUMP, TASKS, cache_dir=None, serial=True, progress=False)

    def not_here(*args):
        raise AssertionError("a task ran in the test's own process")

    monkeypatch.setattr(sweep, "_evaluate", not_here)
    assert sweep.run(JUMP, TASKS, cache_dir=None, address=address, progress=False) == serial


def test_cache_reuses_and_keys_on_every_input(tmp_path, monkeypatch):
    calls = []
    first = sweep.run("repro.takuma.studies.jump_task", TASKS[:2], cache_dir=tmp_path, serial=True, progress=False)
    assert len(list(tmp_path.glob(f"*{sweep.ENTRY_SUFFIX}"))) == 2
    monkeypatch.setattr(sweep, "_evaluate", lambda name, task: calls.append(task) or {"fresh": True})
    again = sweep.run("repro.takuma.studies.jump_task", TASKS[:2], cache_dir=tmp_path, serial=True, progress=False)
    assert again == first and calls == []  # served from the cache
    changed = [dict(TASKS[0], tension=9.0)]
    fresh = sweep.run("repro.takuma.studies.jump_task", changed, cache_dir=tmp_path, serial=True, progress=False)
    assert fresh == [{"fresh": True}]
    path = next(tmp_path.glob(f"*{sweep.ENTRY_SUFFIX}"))
    assert isinstance(json.loads(read_entry(path, path.name.removesuffix(sweep.ENTRY_SUFFIX))), dict)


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
    for name, message in (("repro.takuma.studies.no_such_function", "names no function"),
                          ("repro.no_such_module.f", "names no function"), ("jump_task", "module.function"),
                          (7, "module.function"), ("repro.takuma.studies.VERTICAL_TOLERANCE_DEG", "not a function")):
        with pytest.raises(InvalidInputError, match=message):
            sweep.run(name, TASKS, cache_dir=None, serial=True)
    with pytest.raises(InvalidInputError, match="tasks must be a list"):
        sweep.run(JUMP, {"knee": [0, 0]}, cache_dir=None, serial=True)


def test_fingerprint_covers_every_subpackage_and_the_data():
    files = {p.relative_to(sweep.PACKAGE_DIR.parent).as_posix() for p in sweep.fingerprinted_files() if p.suffix == ".py"}
    expected = {"repro/takuma/sim/bullet.py", "repro/ozawa/fingers/bullet.py", "repro/common/sweep.py", "repro/cli/takuma.py"}
    assert expected <= files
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


# The cache cannot serve a wrong result: damaged entries, killed and concurrent sweeps,
# a Dask worker lost mid-sweep.
def _entries(folder):
    return sorted(folder.glob(f"*{sweep.ENTRY_SUFFIX}"))


@pytest.mark.parametrize(
    "damage",
    [
        lambda blob: blob[: len(blob) // 2],
        lambda blob: b"",
        lambda blob: blob.replace(b"push_angle_deg", b"push_angle_dex"),  # valid JSON, another content
        lambda blob: blob.split(b"\n", 2)[2],  # the bare JSON of before the checksums
    ],
    ids=["truncated", "empty", "changed", "unverified"],
)
def test_a_damaged_entry_is_reported_once_and_recomputed(tmp_path, caplog, damage):
    fresh = sweep.run(JUMP, TASKS[:2], cache_dir=tmp_path, serial=True, progress=False)
    damaged = _entries(tmp_path)[0]
    damaged.write_bytes(damage(damaged.read_bytes()))
    with caplog.at_level("WARNING", logger=sweep.__name__):
        assert sweep.run(JUMP, TASKS[:2], cache_dir=tmp_path, serial=True, progress=False) == fresh
    assert [r.getMessage().count(damaged.name) for r in caplog.records] == [1]
    caplog.clear()
    with caplog.at_level("WARNING", logger=sweep.__name__):
        assert sweep.run(JUMP, TASKS[:2], cache_dir=tmp_path, serial=True, progress=False) == fresh
    assert not caplog.records  # recomputed and stored whole again


def test_an_entry_of_another_task_is_not_served(tmp_path):
    fresh = sweep.run(JUMP, TASKS[:2], cache_dir=tmp_path, serial=True, progress=False)
    first, second = (tmp_path / f"{sweep.task_key(JUMP, task)}{sweep.ENTRY_SUFFIX}" for task in TASKS[:2])
    first.write_bytes(second.read_bytes())  # whole and verified, but of the other task
    assert sweep.run(JUMP, TASKS[:2], cache_dir=tmp_path, serial=True, progress=False) == fresh


def test_a_cache_dir_that_cannot_be_a_folder_is_refused(tmp_path):
    (tmp_path / "a file").write_text("")
    for bad in (tmp_path / "a file", tmp_path / "a file" / "under", "", "a\0b", 3):
        with pytest.raises(InvalidInputError, match="cache_dir"):
            sweep.run(JUMP, TASKS[:1], cache_dir=bad, serial=True, progress=False)


KILLED_SWEEP = """
import sys
from repro.common import sweep
tasks = [{"knee": [-0.01, 0.08 + 0.0005 * i], "hip": [-0.03, 0.23]} for i in range(int(sys.argv[2]))]
sweep.run("repro.takuma.studies.jump_task", tasks, cache_dir=sys.argv[1], serial=sys.argv[3] == "serial", progress=False)
"""


@pytest.mark.parametrize("where", ["serial", "pool"])
def test_a_sweep_killed_at_any_point_and_rerun_gives_the_uninterrupted_results(tmp_path, where):
    count = 40
    tasks = [{"knee": [-0.01, 0.08 + 0.0005 * i], "hip": [-0.03, 0.23]} for i in range(count)]
    process = subprocess.Popen([sys.executable, "-c", KILLED_SWEEP, str(tmp_path), str(count), where])
    deadline = time.monotonic() + 120
    while len(_entries(tmp_path)) < 3 and process.poll() is None and time.monotonic() < deadline:
        time.sleep(0.005)
    process.kill()  # SIGKILL: no clean-up runs, in the sweep or in its pool's workers
    process.wait()
    stored = len(_entries(tmp_path))
    assert 3 <= stored < count, "the sweep was not killed mid-way"
    resumed = sweep.run(JUMP, tasks, cache_dir=tmp_path, serial=True, progress=False)
    assert resumed == sweep.run(JUMP, tasks, cache_dir=None, serial=True, progress=False)
    assert len(_entries(tmp_path)) == count


def test_two_sweeps_writing_one_cache_at_once_give_identical_results(tmp_path):
    count = 30
    tasks = [{"knee": [-0.01, 0.08 + 0.0005 * i], "hip": [-0.03, 0.23]} for i in range(count)]
    runs = [subprocess.Popen([sys.executable, "-c", KILLED_SWEEP, str(tmp_path), str(count), "serial"]) for _ in range(2)]
    assert [run.wait(timeout=300) for run in runs] == [0, 0]
    assert len(_entries(tmp_path)) == count
    assert sweep.run(JUMP, tasks, cache_dir=tmp_path, serial=True, progress=False) == sweep.run(
        JUMP, tasks, cache_dir=None, serial=True, progress=False
    )


def test_a_dask_worker_dying_mid_sweep_does_not_change_the_results(scheduler, tmp_path):
    address, workers = scheduler
    count = 60
    tasks = [{"knee": [-0.01, 0.08 + 0.0005 * i], "hip": [-0.03, 0.23]} for i in range(count)]
    results = {}

    def sweep_on_dask():
        results["dask"] = sweep.run(JUMP, tasks, cache_dir=tmp_path, address=address, progress=False)

    thread = threading.Thread(target=sweep_on_dask)
    thread.start()
    deadline = time.monotonic() + 120
    while not _entries(tmp_path) and thread.is_alive() and time.monotonic() < deadline:
        time.sleep(0.005)
    stored_at_the_kill = len(_entries(tmp_path))
    workers[0].kill()
    thread.join(timeout=300)
    assert 0 < stored_at_the_kill < count, "the worker was not killed mid-sweep"
    assert results["dask"] == sweep.run(JUMP, tasks, cache_dir=None, serial=True, progress=False)
