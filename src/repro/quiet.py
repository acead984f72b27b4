"""PyBullet, imported without the build banner it writes to stderr on import.

The banner would break the command line's one-line errors and add a line of
stderr to every notebook cell that imports it; every module imports PyBullet
from here.
"""

import os
import sys


def _import_quietly():
    sys.stderr.flush()
    saved = os.dup(2)
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, 2)
        import pybullet as module
    finally:
        os.dup2(saved, 2)
        os.close(saved)
        os.close(devnull)
    return module


pybullet = _import_quietly()
