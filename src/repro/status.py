"""The reproduction status of every table, figure and claim of both papers, computed
from the comparisons, and the introduction's findings and status table drawn from it.

Each entry runs the comparison it reports on; none of the statuses is typed in.
The thresholds are stated with each entry (:mod:`repro.takuma.report.status`,
:mod:`repro.ozawa.report.status`); the statuses are those of :mod:`repro.common.status`.
"""

from __future__ import annotations

from html import escape

import pandas as pd

from repro import bridge
from repro.common.errors import InvalidInputError
from repro.common.status import BEYOND, REPRODUCED, STATUSES, Entry
from repro.common.validate import describe
from repro.ozawa.report.status import ozawa_entries
from repro.takuma.report.status import takuma_entries


def bridge_entry() -> Entry:
    """Beyond both papers: Takuma's wire classified with Ozawa's taxonomy (:mod:`repro.bridge`)."""
    wire, (standing, _), full = bridge.wire_mechanism(), bridge.standing_mechanism(), bridge.full_design()
    return Entry(
        "Both papers",
        "Takuma's leg in Ozawa's taxonomy (beyond the papers)",
        BEYOND,
        f"the wire is one tendon, {wire.classification} by Ozawa's Prop. 2.1, and {standing.classification} too on the one "
        f"degree of freedom left with the toe on the ground; Ozawa's method gives a {full.classification} design with "
        f"{full.tendons} tendons for the same joints",
        "bridge",
        "",
    )


def status_table() -> pd.DataFrame:
    """Every entry as a DataFrame (paper, item, status, finding, link)."""
    entries = [*takuma_entries(), *ozawa_entries(), bridge_entry()]
    return pd.DataFrame(
        [{"paper": e.paper, "item": e.item, "status": e.status, "finding": e.finding, "link": e.link} for e in entries]
    )


def badge(status: str, text: str | None = None) -> str:
    """A status as a coloured label (HTML)."""
    if not isinstance(status, str) or status not in STATUSES:
        raise InvalidInputError(f"status must be one of {list(STATUSES)}, got {describe(status)}")
    if text is not None and not isinstance(text, str):
        raise InvalidInputError(f"text must be a string or None, got {describe(text)}")
    colour = STATUSES[status]
    return (
        f'<span class="repro-badge" style="background:{colour};color:white;border-radius:0.6em;'
        f'padding:0.05em 0.55em;white-space:nowrap;font-size:0.85em">{escape(text or status)}</span>'
    )


def status_counts(frame: pd.DataFrame) -> pd.DataFrame:
    """How many entries of each paper have each status (columns in the order of :data:`repro.common.status.STATUSES`)."""
    counts = frame.groupby(["paper", "status"], sort=False).size().unstack(fill_value=0)
    return counts.reindex(columns=list(STATUSES), fill_value=0)


def findings_html(frame: pd.DataFrame | None = None) -> str:
    """The findings, per paper, generated from the entries: how many claims have each
    status, which hold and which do not (each linked to the section that shows it)."""
    frame = status_table() if frame is None else frame
    counts = status_counts(frame)
    parts = []
    for paper, rows in frame.groupby("paper", sort=False):
        claims = rows[rows.status != BEYOND]
        tally = ", ".join(f"{n} {badge(status)}" for status, n in counts.loc[paper].items() if n and status != BEYOND)
        beyond = int(counts.loc[paper, BEYOND])
        holds = claims[claims.status == REPRODUCED]
        fails = claims[claims.status != REPRODUCED]
        beyond_items = "; ".join(f'<a href="{r.link}">{escape(r.item)}</a>' for r in rows[rows.status == BEYOND].itertuples())
        if claims.empty:
            parts.append(f"<p><b>{escape(paper)}.</b> {badge(BEYOND)}: {beyond_items}.</p>")
            continue
        parts.append(
            f"<p><b>{escape(paper)}.</b> Of the {len(claims)} items recomputed: {tally}"
            + (f"; and {beyond} {badge(BEYOND, 'beyond the paper')}: {beyond_items}" if beyond else "")
            + ".</p>"
            + "<p>Holds: "
            + "; ".join(f'<a href="{r.link}">{escape(r.item)}</a>' for r in holds.itertuples())
            + ".</p><p>Does not hold, or cannot be checked:</p><ul>"
            + "".join(
                f'<li><a href="{r.link}">{escape(r.item)}</a> {badge(r.status)}: {escape(r.finding)}.</li>'
                for r in fails.itertuples()
            )
            + "</ul>"
        )
    return f'<div class="repro-findings">{"".join(parts)}</div>'


def status_html(frame: pd.DataFrame | None = None) -> str:
    """The status table as HTML, one section per paper, each status a coloured badge and
    each item linked to the section that shows it (for the introduction)."""
    frame = status_table() if frame is None else frame
    cells = []
    for paper, rows in frame.groupby("paper", sort=False):
        cells.append(f'<tr><th colspan="3" style="text-align:left">{escape(paper)}</th></tr>')
        for r in rows.itertuples():
            cells.append(
                f'<tr><td><a href="{r.link}">{escape(r.item)}</a></td><td>{badge(r.status)}</td><td>{escape(r.finding)}</td></tr>'
            )
    head = "<tr><th>item</th><th>status</th><th>finding</th></tr>"
    return f'<table class="repro-status">{head}{"".join(cells)}</table>'
