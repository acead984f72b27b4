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
from repro.common.display import count_of
from repro.common.errors import InvalidInputError
from repro.common.memo import disk_cached
from repro.common.status import (
    AS_EXTRACTED,
    BEYOND,
    CAUSE_MEANINGS,
    CAUSES,
    CONTRADICTED,
    INCONSISTENT,
    NEEDS_CAUSE,
    NOT_RECOMPUTABLE,
    NOTHING_TO_REPRODUCE,
    REGENERATED,
    REPRODUCED,
    STATUS_MEANINGS,
    STATUSES,
    Entry,
)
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
        f"{full.tendons} tendons for the same joints (T̄ = I and the pulley radius are the book's choices); the wire's "
        "moment arms change with the posture, which makes it a suspended TDM in Ozawa's Def. 2.3, while Ozawa's six "
        "classes are for pulley-routed ones (§II-B), so the classes hold at the one jumping posture they are computed at",
        "bridge",
        "bridge-wire",
    )


@disk_cached
def status_table() -> pd.DataFrame:
    """Every entry as a DataFrame (paper, item, status, cause, finding, assumes, link).

    Kept once per code version (:func:`repro.common.memo.disk_cached`): the status test
    computes it and the introduction, which shows it, reads it."""
    entries = [*takuma_entries(), *ozawa_entries(), bridge_entry()]
    return pd.DataFrame(
        [
            {"paper": e.paper, "item": e.item, "status": e.status, "cause": e.cause, "finding": e.finding,
             "assumes": e.assumes, "link": e.link}
            for e in entries
        ]
    )  # fmt: skip


def _label(colour: str, text: str, outline: bool = False) -> str:
    style = (
        f"background:white;color:{colour};border:1px solid {colour}" if outline else f"background:{colour};color:white"
    )
    return (
        f'<span class="repro-badge" style="{style};border-radius:0.6em;'
        f'padding:0.05em 0.55em;white-space:nowrap;font-size:0.85em">{escape(text)}</span>'
    )


def badge(status: str, text: str | None = None) -> str:
    """A status as a coloured label (HTML)."""
    if not isinstance(status, str) or status not in STATUSES:
        raise InvalidInputError(f"status must be one of {list(STATUSES)}, got {describe(status)}")
    if text is not None and not isinstance(text, str):
        raise InvalidInputError(f"text must be a string or None, got {describe(text)}")
    return _label(STATUSES[status], text or status)


def cause_badge(cause: str, text: str | None = None) -> str:
    """A cause (one of :data:`repro.common.status.CAUSES`) as an outlined label (HTML),
    reading ``cause: …`` unless ``text`` is given."""
    if not isinstance(cause, str) or cause not in CAUSES:
        raise InvalidInputError(f"cause must be one of {list(CAUSES)}, got {describe(cause)}")
    if text is not None and not isinstance(text, str):
        raise InvalidInputError(f"text must be a string or None, got {describe(text)}")
    return _label(CAUSES[cause], text or f"cause: {cause}", outline=True)


def _check_frame(frame) -> pd.DataFrame:
    if not isinstance(frame, pd.DataFrame) or not {"paper", "item", "status", "cause", "finding", "link"} <= set(frame.columns):
        raise InvalidInputError(f"frame must be a status_table(), got {describe(frame)}")
    return frame


def status_counts(frame: pd.DataFrame) -> pd.DataFrame:
    """How many entries of each paper have each status (columns in the order of :data:`repro.common.status.STATUSES`)."""
    counts = _check_frame(frame).groupby(["paper", "status"], sort=False).size().unstack(fill_value=0)
    return counts.reindex(columns=list(STATUSES), fill_value=0)


def cause_counts(frame: pd.DataFrame) -> pd.DataFrame:
    """How many entries of each paper have each cause (columns in the order of :data:`repro.common.status.CAUSES`)."""
    frame = _check_frame(frame)
    papers = list(dict.fromkeys(frame.paper))
    caused = frame[frame.cause != ""]
    counts = caused.groupby(["paper", "cause"], sort=False).size().unstack(fill_value=0)
    return counts.reindex(index=papers, columns=list(CAUSES), fill_value=0)


def _items(rows) -> str:
    return "; ".join(f'<a href="{r.link}">{escape(r.item)}</a>' for r in rows.itertuples())


def _causes_text(rows) -> str:
    counts = rows.cause.value_counts()
    return ", ".join(f"{int(counts[cause])} {cause}" for cause in CAUSES if cause in counts)


def bottom_line(frame: pd.DataFrame, paper: str) -> str:
    """One sentence about ``paper`` generated from its entries: how many of its recomputed
    claims hold, how many the recomputation contradicts (naming them) and in how many the
    paper or its extraction disagrees with itself (with their causes), and how many cannot
    be recomputed (HTML)."""
    rows = _check_frame(frame)[frame.paper == paper]
    if rows.empty:
        raise InvalidInputError(f"paper must be one of {sorted(set(frame.paper))}, got {describe(paper)}")
    judged = rows[~rows.status.isin([BEYOND, NOTHING_TO_REPRODUCE, REGENERATED])]
    if judged.empty:
        count = f"{len(rows)} result" + ("s" if len(rows) > 1 else "")
        return f"<b>{escape(paper)}</b>: {count} beyond the papers, each with the check that validates it."
    held = judged[judged.status == REPRODUCED]
    parts = [f"<b>{escape(paper)}</b>: {count_of(len(held), len(judged), 'claims')} recomputed hold"]
    hit = judged[judged.status == CONTRADICTED]
    if not hit.empty:
        named = " and ".join(f'<a href="{r.link}">{escape(r.item)}</a>' for r in hit.itertuples())
        parts.append(f"the recomputation contradicts {len(hit)} ({_causes_text(hit)}): {named}")
    disagreements = (
        (INCONSISTENT, "the paper disagrees with itself in"),
        (AS_EXTRACTED, "the text as extracted disagrees with itself in"),
    )
    for status, words in disagreements:
        hit = judged[judged.status == status]
        if not hit.empty:
            parts.append(f"{words} {len(hit)} ({_causes_text(hit)})")
    missing = judged[judged.status == NOT_RECOMPUTABLE]
    if not missing.empty:
        parts.append(f"{len(missing)} cannot be recomputed from what the paper states")
    return "; ".join(parts) + "."


def findings_html(frame: pd.DataFrame | None = None) -> str:
    """The findings, per paper, generated from the entries: the bottom line in a sentence,
    how many claims have each status and each cause, which hold and which do not (each
    linked to the section that shows it, with what the recomputation had to assume)."""
    frame = status_table() if frame is None else _check_frame(frame)
    counts, causes = status_counts(frame), cause_counts(frame)
    parts = []
    for paper, rows in frame.groupby("paper", sort=False):
        tally = ", ".join(f"{n} {badge(status)}" for status, n in counts.loc[paper].items() if n)
        cause_tally = ", ".join(f"{n} {cause_badge(cause, cause)}" for cause, n in causes.loc[paper].items() if n)
        holds = rows[rows.status == REPRODUCED]
        others = rows[rows.status != REPRODUCED]
        parts.append(
            f"<p>{bottom_line(frame, paper)}</p>"
            f"<p>All {len(rows)} entries: {tally}" + (f"; causes: {cause_tally}" if cause_tally else "") + ".</p>"
            + (f"<p>Holds: {_items(holds)}.</p>" if not holds.empty else "")
            + "<ul>"
            + "".join(
                f'<li><a href="{r.link}">{escape(r.item)}</a> {badge(r.status)}'
                + (f" {cause_badge(r.cause)}" if r.cause else "")
                + f": {escape(r.finding)}."
                + (f" <i>Assumes</i> (not in the paper): {escape(r.assumes)}." if r.assumes else "")
                + "</li>"
                for r in others.itertuples()
            )
            + "</ul>"
        )
    return f'<div class="repro-findings">{"".join(parts)}</div>'


def status_html(frame: pd.DataFrame | None = None) -> str:
    """The status table as HTML, one section per paper, each status and cause a coloured
    badge and each item linked to the section that shows it (for the introduction)."""
    frame = status_table() if frame is None else _check_frame(frame)
    cells = []
    for paper, rows in frame.groupby("paper", sort=False):
        cells.append(f'<tr><th colspan="3" style="text-align:left">{escape(paper)}</th></tr>')
        for r in rows.itertuples():
            status = badge(r.status) + (f" {cause_badge(r.cause)}" if r.cause else "")
            assumes = f" <i>Assumes</i> (not in the paper): {escape(r.assumes)}." if r.assumes else ""
            cells.append(
                f'<tr><td><a href="{r.link}">{escape(r.item)}</a></td><td>{status}</td><td>{escape(r.finding)}{assumes}</td></tr>'
            )
    head = "<tr><th>item</th><th>status</th><th>finding</th></tr>"
    return f'<table class="repro-status">{head}{"".join(cells)}</table>'


def legend_html() -> str:
    """What each status and each cause means (from :mod:`repro.common.status`), as HTML."""
    return (
        "<ul>"
        + "".join(f"<li>{badge(status)} {escape(meaning)}</li>" for status, meaning in STATUS_MEANINGS.items())
        + "</ul><p>A status that says something disagrees ("
        + ", ".join(badge(status) for status in NEEDS_CAUSE)
        + ") carries its cause: "
        + "; ".join(f"{cause_badge(cause)} {escape(meaning)}" for cause, meaning in CAUSE_MEANINGS.items())
        + ".</p>"
    )
