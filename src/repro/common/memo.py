"""Results of whole studies kept on disk, so that the book, the figures and the tests
compute each of them once.

The introduction's status table runs the comparisons that the chapters show (the
fingers' simulations, the rounding search of Tables 2–3), and so does the test of
the status table: without a shared store every one of those simulations ran three
times in one ``make test``.  :func:`disk_cached` keeps a function's result under a
key that hashes the function's qualified name, its arguments and
:func:`repro.common.sweep.code_fingerprint` (every module of the package, every
data file and the PyBullet version), so a change of any input or of the code
recomputes it, exactly as the sweeps' cache does.

Each entry records its key and a SHA-256 checksum of its content
(:mod:`repro.common.cachefile`); an entry that does not parse, does not verify or
was stored under another key is reported (a logged warning) and recomputed, never
served.  Entries are written whole or not at all, so a process killed while
writing leaves no half entry, and two processes computing the same entry at once
both store a whole one.

The values are pickled: the studies return simulated runs (arrays in dataclasses)
as well as rows.  A cache folder is trusted like the source tree it sits in; set
the environment variable ``REPRO_NO_CACHE=1`` to compute everything afresh.
Only calls whose arguments are plain values (numbers, strings, booleans, ``None``,
tuples and lists of them, frozen dataclasses of them) are cached; any other call
runs uncached, since its arguments have no stable key.
"""

from __future__ import annotations

import contextlib
import dataclasses
import fcntl
import functools
import hashlib
import inspect
import json
import logging
import os
import pickle
from pathlib import Path

from repro.common.cachefile import DamagedEntry, read_entry, write_entry
from repro.common.datafiles import REPOSITORY
from repro.common.sweep import code_fingerprint

#: Default folder of the study results (git-ignored), beside the sweeps' cache.
MEMO_DIR = REPOSITORY / ".cache" / "studies"

#: Set to a non-empty value other than ``0``, the results are neither read nor stored.
DISABLE_VARIABLE = "REPRO_NO_CACHE"

logger = logging.getLogger(__name__)


class _Unkeyable(Exception):
    """An argument that has no stable, canonical text."""


def _canonical(value):
    if value is None or isinstance(value, (bool, int, str)):
        return value
    if isinstance(value, float):
        return repr(float(value))
    if isinstance(value, (tuple, list)):
        return [type(value).__name__, *(_canonical(v) for v in value)]
    if dataclasses.is_dataclass(value) and not isinstance(value, type) and value.__dataclass_params__.frozen:
        fields = {f.name: _canonical(getattr(value, f.name)) for f in dataclasses.fields(value)}
        return [f"{type(value).__module__}.{type(value).__qualname__}", fields]
    raise _Unkeyable(type(value).__name__)


def disabled() -> bool:
    """True when :data:`DISABLE_VARIABLE` asks for no cache."""
    return os.environ.get(DISABLE_VARIABLE, "") not in ("", "0")


def entry_key(name: str, arguments: dict) -> str:
    """The key of a call of the function ``name`` with its bound ``arguments``
    (raises ``_Unkeyable`` for arguments without a canonical text)."""
    text = json.dumps({k: _canonical(v) for k, v in arguments.items()}, sort_keys=True)
    return hashlib.sha256(f"{name}\n{text}\n{code_fingerprint()}".encode()).hexdigest()


@contextlib.contextmanager
def _computing(path: Path):
    """Hold the entry's lock file while it is read or computed: a second process asking
    for the same study (two chapters, or two test workers, at once) waits for the
    first one's result instead of computing it again.  The system releases the lock of
    a process that dies."""
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path.with_suffix(".lock"), "a") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(lock, fcntl.LOCK_UN)


def disk_cached(function=None, *, folder: Path | None = None):
    """Decorate a study so that its result is computed once per code version and
    argument set (see the module's docstring); ``folder`` defaults to :data:`MEMO_DIR`."""
    if function is None:
        return functools.partial(disk_cached, folder=folder)
    signature = inspect.signature(function)
    name = f"{function.__module__}.{function.__qualname__}"

    @functools.wraps(function)
    def cached(*args, **kwargs):
        if disabled():
            return function(*args, **kwargs)
        try:
            bound = signature.bind(*args, **kwargs)
        except TypeError:
            return function(*args, **kwargs)  # the function's own error for the wrong call
        bound.apply_defaults()
        try:
            key = entry_key(name, dict(bound.arguments))
        except _Unkeyable:
            return function(*args, **kwargs)
        path = Path(folder if folder is not None else MEMO_DIR) / f"{key}.pickle"
        with _computing(path):
            try:
                return pickle.loads(read_entry(path, key))
            except LookupError:
                pass
            except (DamagedEntry, pickle.UnpicklingError, EOFError, AttributeError, ImportError) as exc:
                logger.warning("study cache entry %s of %s is damaged (%s); recomputing it", path.name, name, exc)
            value = function(*args, **kwargs)
            write_entry(path, key, pickle.dumps(value, protocol=pickle.HIGHEST_PROTOCOL))
            return value

    cached.uncached = function
    return cached
