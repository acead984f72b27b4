"""One cache entry a file: written whole or not at all, and served only when it verifies.

Both caches of the package (:mod:`repro.common.sweep`'s task results and
:mod:`repro.common.memo`'s study results) keep each entry in a file of its own that
records the entry's key and a SHA-256 checksum of its content, ahead of the
content itself.  :func:`read_entry` serves the content only when the file is
whole, names the key asked for and matches its checksum; anything else is
:class:`DamagedEntry`, which the caches report and recompute.  :func:`write_entry`
writes a temporary file beside the entry and renames it over the entry, so a
process killed at any point leaves either the old entry or the new one, and two
processes storing the same entry at once both leave a whole one.
"""

from __future__ import annotations

import hashlib
import json
import os
import tempfile
from pathlib import Path

#: The first line of every entry; what follows is a JSON header line, then the content.
MAGIC = b"repro-cache-entry-1\n"


class DamagedEntry(ValueError):
    """A cache file that is not a whole, verified entry of the key asked for."""


def read_entry(path: Path, key: str) -> bytes:
    """The content stored at ``path`` under ``key``; raises ``LookupError`` when there
    is no such file and :class:`DamagedEntry` when it does not verify."""
    try:
        blob = Path(path).read_bytes()
    except FileNotFoundError as exc:
        raise LookupError(key) from exc
    except OSError as exc:
        raise DamagedEntry(f"unreadable ({exc.strerror or exc})") from exc
    if not blob.startswith(MAGIC):
        raise DamagedEntry("not a cache entry")
    header, newline, content = blob[len(MAGIC) :].partition(b"\n")
    try:
        meta = json.loads(header) if newline else None
    except (json.JSONDecodeError, UnicodeDecodeError):
        meta = None
    if not isinstance(meta, dict):
        raise DamagedEntry("unreadable header")
    if meta.get("key") != key:
        raise DamagedEntry("stored under another key")
    if meta.get("sha256") != hashlib.sha256(content).hexdigest():
        raise DamagedEntry("content does not match its checksum")
    return content


def write_entry(path: Path, key: str, content: bytes) -> None:
    """Store ``content`` under ``key`` at ``path``, atomically."""
    path = Path(path)
    header = json.dumps({"key": key, "sha256": hashlib.sha256(content).hexdigest()}).encode()
    path.parent.mkdir(parents=True, exist_ok=True)
    handle, temporary = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.")
    try:
        with os.fdopen(handle, "wb") as stream:
            stream.write(MAGIC + header + b"\n" + content)
        os.replace(temporary, path)
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise
