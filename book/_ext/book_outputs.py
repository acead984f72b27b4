"""Number and caption the figures and tables that code cells print.

myst-nb wraps *every* display output of a cell in the figure its
``mystnb.figure`` metadata describes, the glued values included, so a cell that
prints a table and a figure, or that glues numbers next to its figure, cannot be
captioned that way, and myst-nb has no table caption at all.  A code cell lists
instead, in its metadata, one entry per output a reader sees (in order; glued
values, which show nothing, are not counted; ``null`` leaves an output as it is)::

    "book": {"outputs": [
      {"table": {"name": "tab-forces", "caption": "Forces of Table 2 ..."}},
      {"figure": {"name": "fig-routing-a", "caption": "Routing of ..."},
       "alt": "Pulleys of the three joints and the path of each tendon"}
    ]}

A ``figure`` entry becomes myst-nb's own numbered figure ("Fig. N", its caption
parsed as MyST, roles included) with the alt text on its image; a ``table``
entry becomes a numbered table ("Table N", :class:`output_table`, caption
above).  Both are targets of ``{numref}`` by their name.  A caption is required:
an entry without one is an error of the build.
"""

from __future__ import annotations

from contextlib import contextmanager

import myst_nb.sphinx_ as nb_sphinx
from docutils import nodes
from myst_nb.core.render import create_figure_context

#: The cell metadata key of the entries.
KEY = "book"
#: The HTML class of a numbered table output (scripts/check_book_layout.js looks for it).
TABLE_CLASS = "book-table"


class output_table(nodes.General, nodes.Element):
    """A code cell's table output with a numbered caption (its first child)."""


def _visit_html(self, node):
    self.body.append(self.starttag(node, "div", CLASS=TABLE_CLASS))


def _depart_html(self, node):
    self.body.append("</div>\n")


def _visit_plain(self, node):
    pass


def _depart_plain(self, node):
    pass


def _entries(renderer):
    """The cell's entries, or None: the current node is the cell's output container."""
    cell = renderer.current_node.parent
    metadata = cell.get("cell_metadata") if isinstance(cell, nodes.Element) else None
    book = metadata.get(KEY) if isinstance(metadata, dict) else None
    return book.get("outputs") if isinstance(book, dict) else None


def _caption(renderer, text, line):
    """``text`` parsed as MyST into a caption node (one paragraph)."""
    holder = nodes.Element()
    with renderer.current_node_context(holder):
        renderer.nested_render_text(str(text), line)
    first = holder.children[0] if holder.children else None
    if not isinstance(first, nodes.paragraph) or len(holder.children) > 1:
        raise ValueError(f"{renderer.document['source']}: a caption must be one paragraph, got {text!r}")
    caption = nodes.caption(first.rawsource, "", *first.children, classes=["caption"])
    caption.source, caption.line = renderer.document["source"], line
    return caption


def _place(renderer, entry, shown, line):
    """Put the output's nodes ``shown`` into the figure or table that ``entry`` describes."""
    kind = "figure" if "figure" in entry else "table" if "table" in entry else None
    options = entry.get(kind) if kind else None
    if not isinstance(options, dict) or not options.get("name") or not options.get("caption"):
        source = renderer.document["source"]
        raise ValueError(f"{source}: an output entry needs a figure or table with a name and a caption, got {entry!r}")
    if kind == "figure":
        with create_figure_context(renderer, options, line):
            renderer.current_node.extend(shown)
        figure = renderer.current_node.children[-1]
        if entry.get("alt"):
            for image in figure.findall(nodes.image):
                image["alt"] = str(entry["alt"])
        return
    table = output_table()
    table["names"].append(nodes.fully_normalize_name(str(options["name"])))
    renderer.document.note_explicit_target(table, table)
    table += _caption(renderer, options["caption"], line)
    table.extend(shown)
    renderer.current_node.append(table)


@contextmanager
def _output_context(renderer, figure_options, line):
    """Replaces myst-nb's figure context for each display output of a code cell."""
    entries = _entries(renderer)
    if entries is None:
        with create_figure_context(renderer, figure_options, line):
            yield
        return
    holder = nodes.Element()
    with renderer.current_node_context(holder):
        yield
    if not holder.children:  # a glued value: nothing shown, not counted
        return
    output = renderer.current_node
    index = output.get("book_shown", 0)
    output["book_shown"] = index + 1
    entry = entries[index] if index < len(entries) else None
    if entry is None:
        output.extend(holder.children)
    else:
        _place(renderer, entry, list(holder.children), line)


def setup(app):
    nb_sphinx.create_figure_context = _output_context
    app.add_enumerable_node(
        output_table,
        "table",
        html=(_visit_html, _depart_html),
        latex=(_visit_plain, _depart_plain),
        text=(_visit_plain, _depart_plain),
    )
    return {"parallel_read_safe": True, "parallel_write_safe": True}
