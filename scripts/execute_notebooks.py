"""Execute the book's chapters, two at a time, for nbval or for the book build.

Usage (``.venv/bin/python scripts/execute_notebooks.py [MODE] [NOTEBOOK ...]``, default every chapter):

- no mode (``make notebooks``): re-execute the chapters in place, storing their
  outputs for nbval.  Cell timings are not recorded, so that re-executing an
  unchanged chapter leaves its file byte-identical.
- ``--cache`` (``make book``): execute into the book build's execution cache
  (``book/_build/.jupyter_cache``, read by ``jupyter-book build`` in its ``cache``
  mode) only the chapters whose code cells changed since they were last executed
  there; a change of the package's modules or data files
  (:func:`repro.common.sweep.source_fingerprint`) or of the environment empties
  the cache first, since jupyter-cache itself only sees the notebook's code.
- ``--committed`` (``.ci/run``): put the committed chapters into that cache as they
  are, without executing them, for a build that renders the outputs nbval compares
  in the same CI run (``book/conftest.py``: images included).

Each chapter runs in a kernel of its own; two run at once (the machine's cores),
the slowest first.
"""

from __future__ import annotations

import argparse
import hashlib
import os
import shutil
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from importlib.metadata import version
from pathlib import Path

import nbformat
from jupyter_cache import get_cache
from jupyter_cache.base import CacheBundleIn
from nbclient import NotebookClient

from repro.common.sweep import source_fingerprint

ROOT = Path(__file__).resolve().parents[1]
BOOK = ROOT / "book"
#: Where myst-nb looks for executed notebooks (its default: beside ``_build/html``).
CACHE = BOOK / "_build" / ".jupyter_cache"
#: What the cached outputs depend on beyond the notebooks' code.
FINGERPRINT_FILE = CACHE / "repro-fingerprint"
#: Kernels at once: one per core.
WORKERS = max(1, min(2, os.cpu_count() or 1))
TIMEOUT_S = 600


def chapters(names: list[str]) -> list[Path]:
    paths = [Path(p).resolve() for p in names] or sorted(BOOK.glob("*.ipynb"))
    # The slowest first (by file size, a fair proxy: they store their figures), so
    # that the two kernels finish together.
    return sorted(paths, key=lambda p: -p.stat().st_size)


def read(path: Path):
    notebook = nbformat.read(path, as_version=4)
    for cell in notebook.cells:
        cell.get("metadata", {}).pop("execution", None)
    return notebook


def execute(path: Path):
    notebook = read(path)
    start = time.perf_counter()
    NotebookClient(
        notebook, timeout=TIMEOUT_S, kernel_name="python3", record_timing=False, resources={"metadata": {"path": str(BOOK)}}
    ).execute()
    print(f"executed {path.name} in {time.perf_counter() - start:.0f} s", flush=True)
    return notebook


def fingerprint() -> str:
    environment = (ROOT / "environment.txt").read_bytes()
    return hashlib.sha256(source_fingerprint().encode() + environment + version("jupyter-cache").encode()).hexdigest()


def store(cache, path: Path, notebook) -> None:
    cache.cache_notebook_bundle(CacheBundleIn(notebook, str(path)), check_validity=False, overwrite=True)
    # myst-nb matches the notebook it reads by the hash of its code cells: make sure it will.
    cache.match_cache_notebook(read(path))
    # Sphinx re-reads only the files modified since its last build; new outputs of an
    # unchanged chapter (after a change of the package) must be read too.
    os.utime(path)


def open_cache():
    current = fingerprint()
    if not FINGERPRINT_FILE.exists() or FINGERPRINT_FILE.read_text() != current:
        shutil.rmtree(CACHE, ignore_errors=True)
        CACHE.mkdir(parents=True)
        FINGERPRINT_FILE.write_text(current)
    return get_cache(str(CACHE))


def stale(cache, paths: list[Path]) -> list[Path]:
    out = []
    for path in paths:
        try:
            cache.match_cache_notebook(read(path))
        except KeyError:
            out.append(path)
    return out


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    mode = parser.add_mutually_exclusive_group()
    mode.add_argument("--cache", action="store_true", help="execute changed chapters into the book build's cache")
    mode.add_argument("--committed", action="store_true", help="cache the committed chapters as they are")
    parser.add_argument("notebooks", nargs="*")
    args = parser.parse_args(argv)
    paths = chapters(args.notebooks)
    if args.committed:
        cache = open_cache()
        for path in paths:
            store(cache, path, read(path))
        print(f"cached {len(paths)} committed chapters")
        return 0
    if args.cache:
        cache = open_cache()
        todo = stale(cache, paths)
        print(f"{len(paths) - len(todo)} chapters current in the cache, {len(todo)} to execute", flush=True)
        with ThreadPoolExecutor(WORKERS) as pool:
            for path, notebook in zip(todo, pool.map(execute, todo)):
                store(cache, path, notebook)
        return 0
    with ThreadPoolExecutor(WORKERS) as pool:
        for path, notebook in zip(paths, pool.map(execute, paths)):
            nbformat.write(notebook, path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
