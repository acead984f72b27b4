"""What the commands of both papers share: the parser whose errors are one line, the
option types that read numbers in every notation the program prints and hold them to
bounds, the checks of output paths before any work, and the JSON output."""

from __future__ import annotations

import argparse
import json
import math
import os
import re
from contextlib import contextmanager
from pathlib import Path

from repro.common.errors import ReproError
from repro.common.validate import as_path

#: A number as the program writes it (``repr``, JSON, ``%g``): decimal digits with an
#: optional sign, point and exponent; ``inf`` and ``nan`` too, so that they get their own error.
NUMBER = re.compile(r"[+-]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][+-]?[0-9]+)?|[+-]?(?:inf|infinity|nan)", re.IGNORECASE)

#: What argparse must take for a negative number rather than an option (its own
#: pattern misses exponents, so ``--knee -1e-7 0.09`` would read ``-1e-7`` as an option).
NEGATIVE_NUMBER = re.compile(r"^-(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][+-]?[0-9]+)?$|^-(?:inf|infinity|nan)$", re.IGNORECASE)


class _Parser(argparse.ArgumentParser):
    """An argument parser whose errors are one line, not usage plus message, that reads
    negative numbers in any notation as values, and that checks ``--option=--`` like any
    other value, for single- and multi-value options alike (argparse would drop the ``--``
    and store ``[]`` past ``type`` and ``choices``)."""

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self._negative_number_matcher = NEGATIVE_NUMBER

    def error(self, message):  # noqa: D102 - argparse's hook
        raise ReproError(f"{self.prog}: {message}")

    def _get_values(self, action, arg_strings):
        # An option's "--" comes only from "--option=--" (a separate "--" ends the options);
        # argparse would drop it, and a multi-value option (--free) would store [] unchecked.
        if action.option_strings and "--" in arg_strings:
            values = [self._get_value(action, text) for text in arg_strings]
            for value in values:
                self._check_value(action, value)
            return values[0] if action.nargs is None else values
        return super()._get_values(action, arg_strings)


def _number(text: str) -> float:
    """A finite number in the notation :data:`NUMBER` (argparse's ``type``)."""
    if not NUMBER.fullmatch(text):
        raise argparse.ArgumentTypeError(f"{text!r} is not a number (write it as, e.g., 0.09 or -9.95e-05)")
    value = float(text)
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"{text!r} is not a finite number")
    return value


def _quantity(low: float, high: float, unit: str, *, low_open: bool = False):
    """An argparse ``type``: a finite number in [low, high] ((low, high] with ``low_open``) of ``unit``."""

    def parse(text: str) -> float:
        value = _number(text)
        if value > high or (value <= low if low_open else value < low):
            interval = f"{'(' if low_open else '['}{low:g}, {high:g}]"
            raise argparse.ArgumentTypeError(f"{text} {unit} is outside {interval} {unit}")
        return value

    return parse


def _count(low: int, high: int):
    """An argparse ``type``: a whole number from ``low`` to ``high``, in decimal digits."""

    def parse(text: str) -> int:
        if not re.fullmatch(r"\+?[0-9]+", text):
            raise argparse.ArgumentTypeError(f"{text!r} is not a whole number from {low} to {high}")
        value = int(text.lstrip("+") or "0") if len(text) <= 12 else high + 1
        if not low <= value <= high:
            raise argparse.ArgumentTypeError(f"{text} is not a whole number from {low} to {high}")
        return value

    return parse


def _output_folder(text: str, option: str) -> Path:
    """The folder ``text`` for the output of a command, created if missing; refused before
    any work when it is a file, lies under one, or cannot be created or written."""
    path = as_path(text, option)
    try:
        if path.exists() and not path.is_dir():
            raise ReproError(f"{option} {text}: exists and is not a folder")
        ancestor = path
        while not ancestor.exists() and ancestor != ancestor.parent:
            ancestor = ancestor.parent
        if ancestor.exists() and not ancestor.is_dir():
            raise ReproError(f"{option} {text}: {ancestor} is a file, not a folder")
        path.mkdir(parents=True, exist_ok=True)
        if not os.access(path, os.W_OK | os.X_OK):
            raise ReproError(f"{option} {text}: the folder is not writable")
    except OSError as exc:
        raise ReproError(f"{option} {text}: cannot create or use the folder ({exc.strerror or exc})") from exc
    return path


def _output_file(text: str, option: str, suffix: str) -> Path:
    """The file ``text`` (ending in ``suffix``) a command will write, refused before any work
    when it is a folder, its folder does not exist, or it cannot be written."""
    path = as_path(text, option)
    if path.suffix.lower() != suffix:
        raise ReproError(f"{option} {text}: the file name must end in {suffix}")
    try:
        if path.is_dir():
            raise ReproError(f"{option} {text}: is a folder, not a file")
        folder = path.parent
        if not folder.is_dir():
            raise ReproError(f"{option} {text}: the folder {folder} does not exist")
        if not os.access(folder, os.W_OK | os.X_OK) or (path.exists() and not os.access(path, os.W_OK)):
            raise ReproError(f"{option} {text}: cannot be written")
    except OSError as exc:
        raise ReproError(f"{option} {text}: cannot be used ({exc.strerror or exc})") from exc
    return path


@contextmanager
def _writing(path: Path, option: str):
    """Turn an OS error while writing ``path`` (or a file under it) into the command's one-line error."""
    try:
        yield
    except OSError as exc:
        name = exc.filename
        if not isinstance(name, (str, os.PathLike)) or not Path(name).resolve().is_relative_to(path.resolve()):
            raise  # not an output file: not the user's input either
        raise ReproError(f"{option} {path}: cannot write {exc.filename or path} ({exc.strerror or exc})") from exc


def _print_json(payload: dict) -> None:
    print(json.dumps(payload, indent=2, allow_nan=False))
