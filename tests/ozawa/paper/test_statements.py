import re

import numpy as np

from repro.ozawa.paper.statements import _matrix_text, statement_checks


def test_statement_checks_find_the_known_slips():
    checks = statement_checks().set_index("statement")
    assert not checks.loc["the printed bias-force basis satisfies J_jᵀ f_b = 0", "holds"]
    assert not checks.loc["Fig. 7(b) combines (CF-1) and (UF-4)", "holds"]
    assert checks.loc["J3 is a TSTM", "holds"]
    assert np.all(checks.loc[checks.index.str.match(r"J[1-4] "), "holds"])
    assert checks.loc["UF-TDMs cannot grasp an object with a fingertip, while CS-TDMs can", "holds"]


def test_statements_name_the_paper_and_quote_matrices_as_text():
    checks = statement_checks()
    equations = checks["where"][checks["where"].str.contains("Eq")]
    assert set(equations) == {"Ozawa Eq. (37)", "Ozawa Eq. (57)", "Ozawa Eq. (61)", "Ozawa Eq. (46)"}
    eq46 = checks.set_index("where").loc["Ozawa Eq. (46)"]
    assert eq46.statement == "J_j1 = P̄₁W̄₁T̄₁ = [1 1 1; −1 −1 −1] with P̄₁ = I"
    assert eq46.detail == "P̄₁W̄₁T̄₁ = [0.5 0.5 0.5; −0.5 −0.5 −0.5]: the printed matrix needs P̄₁ = 2I"
    text = " ".join(checks.statement) + " " + " ".join(checks.detail)
    assert re.search(r"\[[-−\d. ]*,[-−\d., \[\]]*\]", text) is None  # no Python list
    assert re.search(r"(?<![A-Za-z0-9])-\d", text) is None  # negative numbers with the minus sign −


def test_matrix_text():
    assert _matrix_text([[1, -1], [0, 2.5]]) == "[1 −1; 0 2.5]"
    assert _matrix_text([[-0.0, 1]]) == "[0 1]"
