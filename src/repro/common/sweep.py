"""Parameter sweeps: cached, with a progress bar, on this machine's cores or on Dask.

:func:`run` evaluates a function of one JSON-serialisable task over a list of
tasks.  Each result is cached on disk under a key that hashes the function's
name, the task, every module of the ``repro`` package and every data file
together with the PyBullet version, so a rerun with the same inputs reuses it and a change of any
input (or of the code that computes it) recomputes it.  Each entry records its key and
a checksum of its content (:mod:`repro.common.cachefile`): one that is cut short,
changed or stored under another key is reported and recomputed, never served; a sweep
killed at any point leaves only whole entries, and two sweeps may share a cache.  The evaluation runs, by
default, on a local pool of forked worker processes, one per core; given the
``address`` of a ``dask.distributed`` scheduler (for instance
``tcp://10.0.0.5:8786``), on that scheduler's workers, so a sweep that outgrows
one machine runs on a cluster unchanged.  A sweep too small for the pool to pay for
its start (:data:`MIN_POOL_SECONDS`) runs in this process; the results are the
same wherever they ran.

Why not a local Dask cluster by default: besides its workers it starts a scheduler
and a nanny per worker, whose event loops run beside the jumps, and it takes several
times as long as the pool to start and close; ``benchmarks/jump_speed.py`` runs the
same sweeps on both and on none (the book's benchmarks appendix gives the figures).
"""

from __future__ import annotations

import gc
import hashlib
import importlib
import json
import logging
import multiprocessing
import os
import time
from concurrent.futures import ProcessPoolExecutor, as_completed
from functools import lru_cache
from importlib.metadata import version
from pathlib import Path

from tqdm import tqdm

from repro.common.cachefile import DamagedEntry, read_entry, write_entry
from repro.common.datafiles import DATA_DIR, REPOSITORY
from repro.common.errors import InvalidInputError
from repro.common.validate import as_count, describe

logger = logging.getLogger(__name__)

#: Default cache folder (git-ignored), beside ``data/``.
CACHE_DIR = REPOSITORY / ".cache" / "sweeps"


#: The ``repro`` package folder, every module of which a task may run.
PACKAGE_DIR = Path(__file__).resolve().parents[1]


def fingerprinted_files(package_dir: Path = PACKAGE_DIR, data_dir: Path = DATA_DIR) -> list[Path]:
    """Every file a cached result may depend on: the package's modules, in every
    subpackage, and the data files that tasks read their parameters from (not the
    papers' inventories, which only the status checks read, and never from a cache)."""
    data = [path for path in sorted(data_dir.glob("*.csv")) if not path.name.endswith("_inventory.csv")]
    return sorted(package_dir.rglob("*.py")) + data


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
    if not isinstance(function_name, str) or "." not in function_name.strip("."):
        raise InvalidInputError(f"function_name must be 'module.function', got {describe(function_name)}")
    module, _, name = function_name.rpartition(".")
    try:
        function = getattr(importlib.import_module(module), name)
    except (ImportError, AttributeError, ValueError, TypeError) as exc:
        raise InvalidInputError(f"function_name {function_name!r} names no function: {exc}") from exc
    if not callable(function):
        raise InvalidInputError(f"function_name {function_name!r} names {describe(function)}, not a function")
    return function


def _evaluate(function_name: str, task: dict) -> dict:
    return _resolve(function_name)(task)


def _evaluate_batch(function_name: str, batch: list[dict]) -> list[dict]:
    function = _resolve(function_name)
    return [function(task) for task in batch]


#: Serial work (s) below which :func:`run` does not start the local pool.  Measured
#: here (``benchmarks/jump_speed.py``, 2 cores): starting two forked processes,
#: running a first jump on each and closing them costs C of about 0.1 s (0.08 s on
#: a quiet machine), and a worker does a jump in the CPU time of a serial one.  A
#: pool of two then finishes serial work W in about C + W / 2, plus the last task
#: or batch of the slower process, which beats W from W of about 0.25 s; at 0.5 s it
#: is expected about 1.4 times faster, and still no slower if starting the pool
#: takes 0.2 s on a busier machine.
MIN_POOL_SECONDS = 0.5

#: Serial work (s) that one batch of tasks sent to a worker should hold: the pool's
#: own cost of a batch (pickling the tasks and results, well under a millisecond
#: for jumps) is then negligible, and the workers finish within a quarter of a
#: second of one another.
BATCH_SECONDS = 0.25

#: Fewest batches per worker: with tasks of unknown cost, the workers then finish
#: within about a sixteenth of the sweep's time of one another.
BATCHES_PER_WORKER = 16

#: Tasks timed in this process before the choice between serial and cluster
#: (the first task also pays one-off imports, so the faster of two counts).
PROBE_TASKS = 2


def _checked_workers(function_name, tasks, address, workers, serial) -> int | None:
    """:func:`run`'s arguments refused before any work, naming the one at fault; the
    number of workers as a count."""
    _resolve(function_name)  # fail early, here, on a misspelt name
    if serial is not None and not isinstance(serial, bool):
        raise InvalidInputError(f"serial must be True, False or None, got {serial!r}")
    if workers is not None:
        workers = as_count(workers, "workers", 1, MAX_WORKERS)
    if address is not None and (not isinstance(address, str) or not address):
        raise InvalidInputError(f"address must be a scheduler address such as 'tcp://127.0.0.1:8786', got {address!r}")
    if not isinstance(tasks, (list, tuple)):
        raise InvalidInputError(f"tasks must be a list of task dicts, got {describe(tasks)}")
    return workers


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
    * ``serial=True``: in this process (the reference the tests compare the others
      with); ``serial=False``: on a local pool of ``workers`` forked processes
      (default: one per core), whatever the sweep's size;
    * ``serial=None`` (the default): the first tasks run in this process and are
      timed; if the rest would take less than :data:`MIN_POOL_SECONDS` serially,
      they run here too, otherwise on the local pool.

    The results do not depend on where the tasks ran (the tests check it).  A cache
    entry that does not verify (:mod:`repro.common.cachefile`: cut short, changed,
    stored under another key) is reported as a logged warning and recomputed.
    """
    workers = _checked_workers(function_name, tasks, address, workers, serial)
    keys = [task_key(function_name, task) for task in tasks]
    results: list[dict | None] = [None] * len(tasks)
    cache = _cache_folder(cache_dir)
    if cache is not None:
        for index, key in enumerate(keys):
            results[index] = _cached_result(cache / f"{key}{ENTRY_SUFFIX}", key)
    missing = [index for index, result in enumerate(results) if result is None]

    def store(index: int, result: dict) -> None:
        results[index] = result
        if cache is not None:
            # In the function's own key order, so that a result read back from the cache
            # is the fresh one, down to the order of its keys (a table built from the
            # results has its columns in that order, cached or not).
            write_entry(cache / f"{keys[index]}{ENTRY_SUFFIX}", keys[index], json.dumps(result).encode())

    if missing:
        # The objects that exist before the sweep are left out of the garbage collector's
        # passes while it runs, here and in the forked workers, which inherit them: a
        # sweep's jumps make garbage, and every full collection would walk the whole
        # heap (in a worker, copying the pages it touches).  With a caller as heavy as a
        # notebook's (2 million objects), 400 jumps took 10 % less CPU on the pool.
        gc.freeze()
        try:
            _evaluate_missing(function_name, tasks, missing, store, address, workers, progress, serial)
        finally:
            gc.unfreeze()
    return results  # type: ignore[return-value]


#: The ending of a task's cache entry (:mod:`repro.common.cachefile`).
ENTRY_SUFFIX = ".entry"


def _cache_folder(cache_dir) -> Path | None:
    """``cache_dir`` as a folder that exists, or ``None``; refused when it cannot be one."""
    if cache_dir is None:
        return None
    if not isinstance(cache_dir, (str, os.PathLike)) or not str(cache_dir) or "\0" in str(cache_dir):
        raise InvalidInputError(f"cache_dir must be a folder's path or None, got {describe(cache_dir)}")
    folder = Path(cache_dir)
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise InvalidInputError(f"cache_dir {str(folder)!r} cannot be a folder: {exc.strerror or exc}") from exc
    if not folder.is_dir():
        raise InvalidInputError(f"cache_dir {str(folder)!r} is not a folder")
    return folder


def _cached_result(path: Path, key: str) -> dict | None:
    """The verified result at ``path``, or ``None`` (missing, or damaged and reported)."""
    try:
        result = json.loads(read_entry(path, key))
    except LookupError:
        return None
    except (DamagedEntry, json.JSONDecodeError, UnicodeDecodeError) as exc:
        logger.warning("sweep cache entry %s is damaged (%s); recomputing it", path.name, exc)
        return None
    if not isinstance(result, dict):
        logger.warning("sweep cache entry %s holds no result; recomputing it", path.name)
        return None
    return result


def _evaluate_missing(function_name, tasks, missing, store, address, workers, progress, serial) -> None:
    """The tasks ``missing`` evaluated where :func:`run` says, each result ``store`` d."""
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
        if seconds_per_task is not None and len(missing) * seconds_per_task < MIN_POOL_SECONDS:
            for index in missing:
                store(index, _evaluate(function_name, tasks[index]))
                bar.update()
            missing = []
    if missing and address is not None:
        _run_on_dask(function_name, tasks, missing, store, bar, address, seconds_per_task)
    elif missing:
        _run_locally(function_name, tasks, missing, store, bar, workers, seconds_per_task)
    bar.close()


#: Most local workers accepted: far more than the cores of any one machine.
MAX_WORKERS = 1024


def _batches(missing: list[int], count: int, seconds_per_task: float | None) -> list[list[int]]:
    """``missing`` cut into batches of about :data:`BATCH_SECONDS` of work each, and
    at least :data:`BATCHES_PER_WORKER` per worker (all the cut there is when the cost
    of a task is unknown)."""
    most = max(1, -(-len(missing) // (BATCHES_PER_WORKER * count)))
    size = most if seconds_per_task is None else max(1, min(most, round(BATCH_SECONDS / max(seconds_per_task, 1e-6))))
    return [missing[start : start + size] for start in range(0, len(missing), size)]


def _collect(completed, futures: dict, store, bar) -> None:
    """Each batch's results ``store`` d as its future completes (``futures``: future → batch)."""
    for future in completed:
        batch = futures[future]
        for index, result in zip(batch, future.result()):
            store(index, result)
        bar.update(len(batch))


def _run_locally(function_name, tasks, missing, store, bar, workers, seconds_per_task) -> None:
    """``missing`` on a pool of ``workers`` processes (one per core by default), forked
    from this one where the system can (they start in milliseconds and inherit the
    imported modules; spawned ones import numpy and PyBullet again)."""
    method = "fork" if "fork" in multiprocessing.get_all_start_methods() else "spawn"
    count = workers or os.cpu_count() or 1
    pool = ProcessPoolExecutor(count, mp_context=multiprocessing.get_context(method))
    try:
        futures = {
            pool.submit(_evaluate_batch, function_name, [tasks[i] for i in batch]): batch
            for batch in _batches(missing, count, seconds_per_task)
        }
        _collect(as_completed(futures), futures, store, bar)
    finally:
        # A failed task ends the sweep: the batches not yet started are dropped.
        pool.shutdown(wait=True, cancel_futures=True)


def _run_on_dask(function_name, tasks, missing, store, bar, address, seconds_per_task) -> None:
    # Imported here: dask.distributed takes about a second to import, which a sweep
    # that never leaves this machine (and every caller that never sweeps) should not pay.
    from dask.distributed import Client
    from dask.distributed import as_completed as dask_completed

    client = Client(address)
    try:
        count = len(client.scheduler_info()["workers"]) or 1
        futures = {
            client.submit(_evaluate_batch, function_name, [tasks[i] for i in batch], pure=False): batch
            for batch in _batches(missing, count, seconds_per_task)
        }
        _collect(dask_completed(futures), futures, store, bar)
    finally:
        client.close()
