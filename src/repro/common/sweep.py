"""Parameter sweeps: cached, with a progress bar, on Dask.

:func:`run` evaluates a function of one JSON-serialisable task over a list of
tasks.  Each result is cached on disk under a key that hashes the function's
name, the task, every module of the ``repro`` package and every data file
together with the PyBullet version, so a rerun with the same inputs reuses it and a change of any
input (or of the code that computes it) recomputes it.  The evaluation runs on
``dask.distributed``: a local cluster of forked workers on this machine's cores
by default, or the scheduler at ``address`` (for instance ``tcp://10.0.0.5:8786``),
so a sweep that outgrows one machine runs on a cluster unchanged.  A sweep too
small for a local cluster to pay for its start (:data:`MIN_CLUSTER_SECONDS`) runs
in this process; the results are the same either way.
"""

from __future__ import annotations

import hashlib
import importlib
import json
import multiprocessing
import os
import time
from functools import lru_cache
from importlib.metadata import version
from pathlib import Path

from tqdm import tqdm

from repro.common.datafiles import DATA_DIR, REPOSITORY
from repro.common.errors import InvalidInputError
from repro.common.validate import as_count

#: Default cache folder (git-ignored), beside ``data/``.
CACHE_DIR = REPOSITORY / ".cache" / "sweeps"


#: The ``repro`` package folder, every module of which a task may run.
PACKAGE_DIR = Path(__file__).resolve().parents[1]


def fingerprinted_files(package_dir: Path = PACKAGE_DIR, data_dir: Path = DATA_DIR) -> list[Path]:
    """Every file a cached result may depend on: the package's modules, in every
    subpackage, and the data files that tasks read their parameters from."""
    return sorted(package_dir.rglob("*.py")) + sorted(data_dir.glob("*.csv"))


def source_fingerprint(package_dir: Path = PACKAGE_DIR, data_dir: Path = DATA_DIR) -> str:
    """Hash of the names (relative to their folder) and contents of :func:`fingerprinted_files`."""
    digest = hashlib.sha256()
    for path in fingerprinted_files(package_dir, data_dir):
        folder = package_dir if path.suffix == ".py" else data_dir
        digest.update(path.relative_to(folder).as_posix().encode())
        digest.update(path.read_bytes())
    return digest.hexdigest()


@lru_cache(maxsize=1)
def code_fingerprint() -> str:
    """Hash of :func:`source_fingerprint` and of the PyBullet version."""

    return hashlib.sha256(f"{version('pybullet')}\n{source_fingerprint()}".encode()).hexdigest()


def task_key(function_name: str, task: dict) -> str:
    """The cache key of one task."""
    try:
        text = json.dumps(task, sort_keys=True, allow_nan=True)
    except TypeError as exc:
        raise InvalidInputError(f"sweep tasks must be JSON-serialisable: {exc}") from exc
    return hashlib.sha256(f"{function_name}\n{text}\n{code_fingerprint()}".encode()).hexdigest()


def _resolve(function_name: str):
    module, _, name = function_name.rpartition(".")
    return getattr(importlib.import_module(module), name)


def _evaluate(function_name: str, task: dict) -> dict:
    return _resolve(function_name)(task)


def _evaluate_batch(function_name: str, batch: list[dict]) -> list[dict]:
    function = _resolve(function_name)
    return [function(task) for task in batch]


#: Serial work (s) below which :func:`run` does not start a local cluster.  Measured
#: here (``benchmarks/jump_speed.py``, 2 cores): starting two forked workers,
#: running a first jump on each and closing them costs C = 0.6–1.1 s (the more, the
#: busier the machine), and a worker does a jump in the CPU time of a serial one.
#: A cluster of two then finishes serial work W in about C + W / 2, which beats W
#: from W = 2 C, 1.2–2.2 s; at 3 s it is expected 1.1–1.4 times faster, and the
#: margin covers a machine busier than the one measured.
MIN_CLUSTER_SECONDS = 3.0

#: Serial work (s) that one batch of tasks sent to a worker should hold: Dask's
#: own cost of a task (a few ms) is then negligible, and batches stay small
#: enough for the workers to finish within a batch of one another.
BATCH_SECONDS = 0.5

#: Tasks timed in this process before the choice between serial and cluster
#: (the first task also pays one-off imports, so the faster of two counts).
PROBE_TASKS = 2


def run(
    function_name: str,
    tasks: list[dict],
    *,
    cache_dir: Path | str | None = CACHE_DIR,
    address: str | None = None,
    workers: int | None = None,
    progress: bool = True,
    serial: bool | None = None,
) -> list[dict]:
    """Evaluate ``function_name`` (``"module.function"``, taking one task dict and
    returning a JSON-serialisable dict) over ``tasks``; results in task order.

    ``cache_dir=None`` disables the cache.  Where the tasks run:

    * ``address`` given: on that Dask scheduler's workers;
    * ``serial=True``: in this process, without Dask (the reference the tests
      compare the cluster with); ``serial=False``: on a local cluster of
      ``workers`` processes (default: one per core), whatever the sweep's size;
    * ``serial=None`` (the default): the first tasks run in this process and are
      timed; if the rest would take less than :data:`MIN_CLUSTER_SECONDS` serially,
      they run here too, otherwise on the local cluster.

    The results do not depend on where the tasks ran (the tests check it).
    """
    _resolve(function_name)  # fail early, here, on a misspelt name
    if serial is not None and not isinstance(serial, bool):
        raise InvalidInputError(f"serial must be True, False or None, got {serial!r}")
    if workers is not None:
        workers = as_count(workers, "workers", 1, MAX_WORKERS)
    if address is not None and (not isinstance(address, str) or not address):
        raise InvalidInputError(f"address must be a scheduler address such as 'tcp://127.0.0.1:8786', got {address!r}")
    keys = [task_key(function_name, task) for task in tasks]
    results: list[dict | None] = [None] * len(tasks)
    cache = Path(cache_dir) if cache_dir is not None else None
    if cache is not None:
        cache.mkdir(parents=True, exist_ok=True)
        for index, key in enumerate(keys):
            path = cache / f"{key}.json"
            if path.exists():
                results[index] = json.loads(path.read_text())
    missing = [index for index, result in enumerate(results) if result is None]

    def store(index: int, result: dict) -> None:
        results[index] = result
        if cache is not None:
            path = cache / f"{keys[index]}.json"
            temporary = path.with_suffix(f".{os.getpid()}.tmp")
            # In the function's own key order, so that a result read back from the cache
            # is the fresh one, down to the order of its keys (a table built from the
            # results has its columns in that order, cached or not).
            temporary.write_text(json.dumps(result))
            temporary.replace(path)

    if missing:
        bar = tqdm(total=len(missing), disable=not progress, desc=function_name.rpartition(".")[2], leave=False)
        seconds_per_task = None
        if address is None and serial is not False:
            timings = []
            for index in missing[: len(missing) if serial else PROBE_TASKS]:
                start = time.perf_counter()
                store(index, _evaluate(function_name, tasks[index]))
                timings.append(time.perf_counter() - start)
                bar.update()
            missing = missing[len(timings) :]
            seconds_per_task = min(timings, default=None)
            if seconds_per_task is not None and len(missing) * seconds_per_task < MIN_CLUSTER_SECONDS:
                for index in missing:
                    store(index, _evaluate(function_name, tasks[index]))
                    bar.update()
                missing = []
        if missing:
            _run_on_dask(function_name, tasks, missing, store, bar, address, workers, seconds_per_task)
        bar.close()
    return results  # type: ignore[return-value]


#: Most local workers accepted: far more than the cores of any one machine.
MAX_WORKERS = 1024


def _batches(missing: list[int], count: int, seconds_per_task: float | None) -> list[list[int]]:
    """``missing`` cut into batches of about :data:`BATCH_SECONDS` of work each (a few
    per worker when the cost of a task is unknown), at least four per worker."""
    most = max(1, -(-len(missing) // (4 * count)))
    size = most if seconds_per_task is None else max(1, min(most, round(BATCH_SECONDS / max(seconds_per_task, 1e-6))))
    return [missing[start : start + size] for start in range(0, len(missing), size)]


def _run_on_dask(function_name, tasks, missing, store, bar, address, workers, seconds_per_task) -> None:
    # Imported here: dask.distributed takes about a second to import, which a cached
    # or serial sweep (and every caller that never sweeps) should not pay.
    import dask
    from dask.distributed import Client, LocalCluster, as_completed

    if address is not None:
        client, cluster = Client(address), None
    else:
        # Forked workers start in a fraction of a second and inherit the imported
        # modules; spawned ones (Dask's default) start a fresh interpreter and import
        # dask, numpy and PyBullet again, 2–5 s here, as much as 100 jumps.  Dask's
        # statistical profiler, which samples every worker thread every 10 ms, is off.
        method = "fork" if "fork" in multiprocessing.get_all_start_methods() else "spawn"
        with dask.config.set({"distributed.worker.multiprocessing-method": method, "distributed.worker.profile.enabled": False}):
            cluster = LocalCluster(
                n_workers=workers or os.cpu_count() or 1,
                threads_per_worker=1,
                processes=True,
                # Dask serves its HTTP routes even without a dashboard, on port 8787 unless
                # told otherwise, and warns on stderr when that port is taken (by any
                # other scheduler on the machine): a free port on the loopback instead.
                dashboard_address="127.0.0.1:0",
                worker_dashboard_address=None,
                silence_logs=40,
            )
        client = Client(cluster)
    try:
        count = len(client.scheduler_info()["workers"]) or 1
        batches = _batches(missing, count, seconds_per_task)
        futures = {
            client.submit(_evaluate_batch, function_name, [tasks[i] for i in batch], pure=False): batch for batch in batches
        }
        for future in as_completed(futures):
            for index, result in zip(futures[future], future.result()):
                store(index, result)
            bar.update(len(futures[future]))
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
