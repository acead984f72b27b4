"""Command line: ``python -m repro figures|table1|monopod-file|design|force|jump|plate|route|classify|finger|atlas``.

The JSON keys printed here are a public interface (documented in the README);
bad input ends with a one-line reason on stderr and exit status 2.  Every option
is checked whatever form it is given in (``--fx -6``, ``--fx=-6``, ``--fx=--``),
numbers are read in every notation the program prints (``-9.95e-05``), physical
inputs are held to the bounds of the library (stated in ``--help``), output paths
are checked before any work, and no warning reaches stderr.
"""

from __future__ import annotations

import argparse
import sys
import warnings

from repro.cli import ozawa, takuma
from repro.cli.shared import _output_folder, _Parser, _writing
from repro.common.datafiles import REPOSITORY
from repro.common.errors import ReproError

#: Exit status of a command given bad input (after the one-line ``error: …`` on stderr).
EXIT_BAD_INPUT = 2


def _figures(args) -> None:
    # Imported here, as in takuma._jump and ozawa._simulated_bends: the figures need matplotlib
    # and PyBullet, whose import the other commands should not pay for.
    from repro.figures import write_figures

    out = _output_folder(args.out, "--out")
    with _writing(out, "--out"):
        written = write_figures(out)
    print("\n".join(str(path) for path in written))


def build_parser() -> argparse.ArgumentParser:
    """The parser of ``python -m repro``: one sub-command per job, each with its ``run``
    function; each paper's commands and options come from its module (:mod:`repro.cli.takuma`,
    :mod:`repro.cli.ozawa`), in the order ``--help`` has always listed them."""
    parser = _Parser(prog="python -m repro", description=__doc__.splitlines()[0])
    commands = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)

    figures = commands.add_parser("figures", help="regenerate every figure into figures/")
    figures.add_argument("--out", default=str(REPOSITORY / "figures"), metavar="DIR",
                         help="folder to write into, created if missing (default: figures/ of the repository)")  # fmt: skip
    figures.set_defaults(run=_figures)

    takuma.add_commands(commands)
    ozawa.add_commands(commands)
    takuma.add_jump_command(commands)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Run the command in ``argv`` (default ``sys.argv[1:]``); returns the exit status,
    :data:`EXIT_BAD_INPUT` when the input was bad, or the command's own (``design --for-jump``:
    :data:`repro.cli.takuma.EXIT_NOT_MET`)."""
    with warnings.catch_warnings():
        # No warning reaches stderr; a numerical one (an overflow, an invalid value)
        # means the input took a computation out of its range: it ends the command.
        warnings.simplefilter("ignore")
        warnings.simplefilter("error", RuntimeWarning)
        try:
            args = build_parser().parse_args(argv)
            code = args.run(args)  # None, or a status of its own (design --for-jump: not met)
        except ReproError as exc:
            print(f"error: {exc}", file=sys.stderr)
            return EXIT_BAD_INPUT
        except RuntimeWarning as exc:
            print(f"error: the input takes a computation out of its numerical range ({exc})", file=sys.stderr)
            return EXIT_BAD_INPUT
    return code or 0
