"""The fingers' quasi-static studies (repro.ozawa.fingers.studies): reading one case of the robustness rows."""

import pandas as pd
import pytest

from repro.common.errors import InvalidInputError
from repro.ozawa.fingers.studies import case_value


def test_one_case_of_a_design_is_read_by_the_start_of_its_name():
    rows = pd.DataFrame({"design": ["a", "a", "b"], "case": ["torsion springs +20 %", "pretension −20 %", "pretension −20 %"],
                         "constraint_error_deg": [0.5, 1.5, 2.5], "other": [1.0, 2.0, 3.0]})  # fmt: skip
    assert case_value(rows, "a", "pretension") == 1.5
    assert case_value(rows, "b", "pretension", "other") == 3.0
    for args, match in (((rows, "a", "stiffness"), "0 rows"), ((rows.iloc[[1, 1]], "a", "pretension"), "2 rows"),
                        ((rows, "a", 3), "case"), ((rows[["design"]], "a", "pretension"), "rows"),
                        ((rows, "a", "pretension", "missing"), "rows")):  # fmt: skip
        with pytest.raises(InvalidInputError, match=match):
            case_value(*args)
