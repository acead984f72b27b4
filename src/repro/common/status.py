"""The status of a reproduced item: the eight words a status may take, what each
means, the causes an inconsistency or a contradiction may be given, and the entry
type that each paper's status module fills from its own comparisons.

A status means one thing:

* :data:`REPRODUCED` — recomputed, it agrees with what the paper prints or states,
  within the printed precision;
* :data:`CONTRADICTED` — recomputed from what the paper states, it disagrees with
  what the paper reports (a measurement, an observed behaviour);
* :data:`INCONSISTENT` — the paper disagrees with itself (a table with its own
  equation, a formula with its own column);
* :data:`AS_EXTRACTED` — the text as extracted disagrees with itself where the
  extraction is known to damage (flattened matrices, lost signs): it may be the
  extraction, not the paper; the reconstruction is shown;
* :data:`NOT_RECOMPUTABLE` — the paper's result cannot be recomputed, and the
  finding names what is missing;
* :data:`REGENERATED` — recomputed, but nothing printed survives to compare with
  (the figure is missing from the extraction);
* :data:`NOTHING_TO_REPRODUCE` — a survey, a definition: nothing in it follows
  from a computation;
* :data:`BEYOND` — a result the paper does not have, with the check that validates it.

The three statuses of a disagreement (:data:`NEEDS_CAUSE`) carry a ``cause``, one of
:data:`CAUSES`; :data:`NOT_IDENTIFIED` says that hypotheses were tested and none
holds (the finding names them).  The other statuses carry none.
"""

from __future__ import annotations

from dataclasses import dataclass

from repro.common.errors import InvalidInputError

#: Recomputed, it agrees with the paper within the printed precision.
REPRODUCED = "reproduced"
#: Recomputed from what the paper states, it disagrees with what the paper reports.
CONTRADICTED = "contradicted by the recomputation"
#: The paper disagrees with itself.
INCONSISTENT = "paper inconsistent with itself"
#: The text as extracted disagrees with itself where the extraction damages; the reconstruction is shown.
AS_EXTRACTED = "inconsistent as extracted"
#: Cannot be recomputed; the finding names what is missing.
NOT_RECOMPUTABLE = "cannot be recomputed"
#: Recomputed, with nothing printed to compare (the figure is missing from the extraction).
REGENERATED = "regenerated, nothing to compare"
#: A survey or a definition: nothing to recompute.
NOTHING_TO_REPRODUCE = "nothing to reproduce"
#: A result the paper does not have, with the check that validates it.
BEYOND = "beyond the paper"

#: Every status, in the order the book lists them, with its badge colour.
STATUSES = {
    REPRODUCED: "#1e8449",
    CONTRADICTED: "#922b21",
    INCONSISTENT: "#cb4335",
    AS_EXTRACTED: "#ca6f1e",
    NOT_RECOMPUTABLE: "#616a6b",
    REGENERATED: "#2471a3",
    NOTHING_TO_REPRODUCE: "#909497",
    BEYOND: "#7d3c98",
}

#: What each status means, as the introduction's legend says it.
STATUS_MEANINGS = {
    REPRODUCED: "recomputed, it agrees with what the paper prints or states, within the printed precision",
    CONTRADICTED: "recomputed from what the paper states, it disagrees with what the paper reports it measured or saw",
    INCONSISTENT: "the paper disagrees with itself (a table with its own equation, a formula with its own column)",
    AS_EXTRACTED: "the text as extracted disagrees with itself where the extraction is known to damage matrices and "
    "signs, so it may be the extraction rather than the paper; the reconstruction is shown",
    NOT_RECOMPUTABLE: "the paper's result cannot be recomputed; the finding names what is missing",
    REGENERATED: "recomputed, but the printed figure is missing from the extraction",
    NOTHING_TO_REPRODUCE: "a survey or a definition: nothing in it follows from a computation",
    BEYOND: "a result the paper does not have, with the check that validates it",
}

#: The statuses that say something disagrees, and so carry a cause.
NEEDS_CAUSE = (CONTRADICTED, INCONSISTENT, AS_EXTRACTED)

TYPO = "typo"
MISLABEL = "mislabel"
SCALING = "scaling"
MODELLING_ERROR = "modelling error"
EXTRACTION_DAMAGE = "extraction damage"
UNSTATED_PARAMETER = "unstated parameter"
#: Hypotheses were tested and none holds (the finding names them).
NOT_IDENTIFIED = "not identified"

#: What each cause means, as the introduction's legend says it.
CAUSE_MEANINGS = {
    TYPO: "a slip in a printed formula or number, which another printed item corrects",
    MISLABEL: "a correct object under the wrong name",
    SCALING: "right up to a constant factor",
    MODELLING_ERROR: "the paper's model, not its arithmetic, is wrong, and the corrected model is shown",
    EXTRACTION_DAMAGE: "the extraction of the text damaged it",
    UNSTATED_PARAMETER: "a value the paper does not state explains it",
    NOT_IDENTIFIED: "hypotheses were tested and none holds; the finding names them",
}

#: Every cause, in the order the book lists them, with its badge colour.
CAUSES = {
    TYPO: "#a04000",
    MISLABEL: "#9a7d0a",
    SCALING: "#b9770e",
    MODELLING_ERROR: "#78281f",
    EXTRACTION_DAMAGE: "#6e2c00",
    UNSTATED_PARAMETER: "#1a5276",
    NOT_IDENTIFIED: "#424949",
}


@dataclass(frozen=True)
class Entry:
    """One claim of a paper: its status (one of :data:`STATUSES`), the finding in a
    sentence or two, the chapter (``page``) and section label (``anchor``, required:
    a verdict links to the section that shows it) and, for a status of
    :data:`NEEDS_CAUSE`, its ``cause`` (one of :data:`CAUSES`; empty otherwise);
    ``assumes`` says what the recomputation had to assume that the paper does not
    state (empty when nothing)."""

    paper: str
    item: str
    status: str
    finding: str
    page: str
    anchor: str
    cause: str = ""
    assumes: str = ""

    def __post_init__(self):
        if not isinstance(self.status, str) or self.status not in STATUSES:
            raise InvalidInputError(f"status must be one of {list(STATUSES)}, got {self.status!r}")
        if self.status in NEEDS_CAUSE:
            if not isinstance(self.cause, str) or self.cause not in CAUSES:
                raise InvalidInputError(
                    f"cause of a {self.status!r} entry ({self.item!r}) must be one of {list(CAUSES)}, got {self.cause!r}"
                )
        elif self.cause != "":
            raise InvalidInputError(f"cause must be empty for a {self.status!r} entry ({self.item!r}), got {self.cause!r}")
        for name in ("paper", "item", "finding", "page", "anchor"):
            value = getattr(self, name)
            if not isinstance(value, str) or not value.strip():
                raise InvalidInputError(f"{name} must be a non-empty text, got {value!r}")
        if not isinstance(self.assumes, str):
            raise InvalidInputError(f"assumes must be a text, got {self.assumes!r}")

    @property
    def link(self) -> str:
        return f"{self.page}.html#{self.anchor}"
