"""What every figure of the book shares: a Figure made outside pyplot, the
colours of links and wires, and writers of PNG and GIF files that change no
byte between runs.
"""

from __future__ import annotations

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from PIL import Image

from repro.common.validate import as_array, as_path


def subplots(*args, **kwargs):
    """A new Figure and its axes, outside pyplot: no global figure state, and a
    notebook shows a figure only when a cell returns it."""
    subplot_kw = {k: kwargs.pop(k) for k in ("sharey", "sharex", "squeeze", "gridspec_kw") if k in kwargs}
    fig = Figure(**kwargs)
    FigureCanvasAgg(fig)
    return fig, fig.subplots(*args, **subplot_kw)


#: Colour of every wire and active tendon.
WIRE_COLOUR = "#c0392b"
#: Colour of every link.
LINK_COLOUR = "#2c3e50"
#: Colour of the ground's reaction on a foot.
FORCE_COLOUR = "#16a085"

#: Width (inches) of the book's text column: about 730 px in the book theme at a
#: 1280 px window, and a notebook shows a figure at 100 dpi, so a figure up to this
#: wide is shown at its own size and a wider one is shrunk to it.
TEXT_WIDTH_IN = 7.3

#: Smallest font size (pt) a figure's text may have as displayed in the text column.
MIN_FONT_PT = 9.0


def displayed_scale(fig: Figure) -> float:
    """The factor by which the book shrinks ``fig`` to fit the text column (1 when it fits)."""
    return min(1.0, TEXT_WIDTH_IN / float(fig.get_figwidth()))


def small_texts(fig: Figure) -> list[tuple[str, float]]:
    """Every visible, non-empty text of ``fig`` (titles, labels, tick labels, legends,
    annotations) whose size as displayed in the text column (its size in pt times
    :func:`displayed_scale`) is below :data:`MIN_FONT_PT`, as (text, displayed pt)."""
    fig.canvas.draw()
    scale = displayed_scale(fig)
    found = []
    for text in fig.findobj(lambda artist: hasattr(artist, "get_fontsize") and hasattr(artist, "get_text")):
        if text.get_visible() and text.get_text().strip() and text.get_fontsize() * scale < MIN_FONT_PT - 1e-9:
            found.append((text.get_text(), float(text.get_fontsize() * scale)))
    return found


def thousands(value: float) -> str:
    """An integer count with thousands separators: 12345678 → '12,345,678'."""
    if not isinstance(value, int) or isinstance(value, bool):
        # An int is exact at any size; anything else must be one finite number (a tick of a log axis may be large).
        value = float(as_array(value, (), "value", float(np.finfo(float).max)))
    return f"{int(round(value)):,}"


def save(fig: Figure, path) -> None:
    """Write ``fig`` as a PNG without the metadata that would change between runs (an
    empty ``path`` is refused: matplotlib would write ``.png`` in the current folder)."""
    fig.savefig(as_path(path, "path"), dpi=120, metadata={"Software": None})


def gif_frame(fig):
    """One animation frame: ``fig`` drawn and quantised to 32 colours without dithering,
    so that the same figure always gives the same bytes."""
    fig.canvas.draw()
    return Image.fromarray(np.asarray(fig.canvas.buffer_rgba())[:, :, :3]).quantize(
        colors=32, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE
    )


def save_gif(images, path, duration_ms: int) -> None:
    images[0].save(as_path(path, "path"), save_all=True, append_images=images[1:], duration=duration_ms, loop=0, optimize=False)
