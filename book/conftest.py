"""nbval over the chapters compares images too.

nbval leaves PNG and JPEG outputs out of its comparison.  The chapters' figures are
bit for bit the same from one execution to the next on the same platform, so the
one execution of each chapter in ``make test`` also checks them; the book is then
rendered from the committed outputs that this run has just compared
(``scripts/execute_notebooks.py --committed``), instead of executing every chapter
a second time.
"""

from pathlib import Path

from nbval.plugin import IPyNbFile

#: Outputs nbval skips by default that this comparison keeps.
COMPARED_IMAGES = ("image/png", "image/jpeg")

#: The chapters, costliest first (nbval's cell durations summed per chapter, in ``make test``,
#: where the status table and the figures' sweeps come from the cache).  With
#: ``--no-loadscope-reorder`` the two workers take whole chapters in this order, so that a long
#: chapter with few cells (pytest-xdist's own order is by number of cells) does not start last
#: and leave the other core idle; a chapter not listed runs after these.
COST_ORDER = (
    "own_robot",
    "contradictions",
    "fingers",
    "engines",
    "experiments",
    "simulation",
    "intro",
    "tdm_atlas",
    "monopod_model",
    "tdm_classification",
    "geometric_design",
    "tdm_design",
    "bridge",
)


def pytest_collection_modifyitems(items):
    for item in items:
        parent = item.parent
        if isinstance(parent, IPyNbFile):
            parent.skip_compare = tuple(key for key in parent.skip_compare if key not in COMPARED_IMAGES)
    rank = {name: place for place, name in enumerate(COST_ORDER)}
    items.sort(key=lambda item: rank.get(Path(str(item.fspath)).stem, len(COST_ORDER)))  # stable: cells keep their order
