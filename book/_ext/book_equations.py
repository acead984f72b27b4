"""Number the book's own display equations (B1), (B2), ... (issue 12).

The papers number their equations (1), (2), ...; a book equation shown as "(2)"
next to a text that says "Takuma Eq. (2)" reads as the paper's.  Sphinx writes a
numbered display equation as ``<span class="eqno">(N)`` with no format option,
so the number is prefixed here, on every page; references to a book equation
(``{eq}`label```) get the same prefix from ``math_eqref_format`` in
``_config.yml``.
"""

import re

#: The prefix of the book's equation numbers.
PREFIX = "B"

_EQNO = re.compile(r'(<span class="eqno">\()(\d[\d.]*\))')


def _prefix_numbers(app, pagename, templatename, context, doctree):
    body = context.get("body")
    if body:
        context["body"] = _EQNO.sub(lambda m: m.group(1) + PREFIX + m.group(2), body)


def setup(app):
    app.connect("html-page-context", _prefix_numbers)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
