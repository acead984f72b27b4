"""nbval over the chapters compares images too.

nbval leaves PNG and JPEG outputs out of its comparison.  The chapters' figures are
bit for bit the same from one execution to the next on the same platform, so the
one execution of each chapter in ``make test`` also checks them; the book is then
rendered from the committed outputs that this run has just compared
(``scripts/execute_notebooks.py --committed``), instead of executing every chapter
a second time.
"""

from nbval.plugin import IPyNbFile

#: Outputs nbval skips by default that this comparison keeps.
COMPARED_IMAGES = ("image/png", "image/jpeg")


def pytest_collection_modifyitems(items):
    for item in items:
        parent = item.parent
        if isinstance(parent, IPyNbFile):
            parent.skip_compare = tuple(key for key in parent.skip_compare if key not in COMPARED_IMAGES)
