import csv
import io
import json

import numpy as np
import pytest

from repro.cli import main


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_table1_csv(capsys):
    code, out, _ = run(capsys, "table1")
    assert code == 0
    rows = list(csv.reader(io.StringIO(out)))
    assert rows[0] == "fy_n,c1_mm,c2_mm,c3_mm,c1_paper_mm,c2_paper_mm,c3_paper_mm,c1_rel_err,c2_rel_err,c3_rel_err".split(",")
    assert len(rows) == 10


@pytest.mark.parametrize("statics", ["paper", "wire"])
def test_design_fed_back_into_force(capsys, statics):
    code, out, _ = run(capsys, "design", "--fx", "0.3", "--fy", "-6", "--statics", statics)
    assert code == 0
    design = json.loads(out)
    assert {"knee", "hip", "radii_mm", "statics"} <= set(design)
    code, out, _ = run(
        capsys, "force", "--knee", *map(repr, design["knee"]), "--hip", *map(repr, design["hip"]), "--statics", statics
    )
    assert code == 0
    force = json.loads(out)
    assert {"fx", "fy", "residual", "statics"} <= set(force)
    assert abs(force["fx"] - 0.3) < 1e-9 and abs(force["fy"] + 6.0) < 1e-9 and abs(force["residual"]) < 1e-9


@pytest.mark.parametrize(
    "argv",
    [
        ("design", "--fx", "0", "--fy", "nan"),
        ("design", "--fx", "0", "--fy", "-6.8", "--tension", "0"),
        ("design", "--fx", "0", "--fy", "-60"),
        ("design", "--fx", "zero", "--fy", "-6"),
        ("design", "--fy", "-6"),
        ("force", "--knee", "0", "--hip", "0", "0"),
        ("force", "--knee", "inf", "0", "--hip", "0", "0"),
        ("force", "--knee", "-0.01", "0.09", "--hip", "-0.03", "0.23", "--statics", "magic"),
        ("bogus",),
        (),
    ],
)
def test_bad_arguments_give_one_line(capsys, argv):
    code, out, err = run(capsys, *argv)
    assert code == 2
    assert out == ""
    assert len(err.strip().splitlines()) == 1 and err.startswith("error: ")
    assert "Traceback" not in err


def test_jump_json(capsys):
    code, out, _ = run(capsys, "jump", "--knee", "-0.01", "0.09", "--hip", "-0.03", "0.23", "--json")
    assert code == 0
    result = json.loads(out)
    keys = {"lifted_off", "liftoff_time_s", "apex_rise_m", "drift_m", "push_angle_deg", "spin_deg_s"}
    assert keys | {"knee_path_mm", "knee_path_angle_deg"} <= set(result)
    assert result["lifted_off"] is True


@pytest.mark.parametrize(
    "argv",
    [
        ("jump", "--knee", "0.3", "0.09", "--hip", "-0.03", "0.23"),
        ("jump", "--knee", "0", "nan", "--hip", "-0.03", "0.23"),
        ("jump", "--knee", "-0.01", "0.09", "--hip", "-0.03", "0.23", "--tension", "-1"),
    ],
)
def test_bad_jumps_give_one_line(capfd, argv):
    code = main(list(argv))
    out, err = capfd.readouterr()
    assert code == 2 and out == ""
    assert len(err.strip().splitlines()) == 1 and err.startswith("error: ")


def test_classify_json(capsys):
    code, out, _ = run(capsys, "classify", "--active", "[[1,1],[1,-1]]", "--passive", "[[-1,0]]", "--json")
    assert code == 0
    result = json.loads(out)
    assert set(result) == {"class", "joints", "rank_j", "rank_a", "bias_force", "sub_bias_forces", "separable", "decoupled"}
    assert result["class"] == "CF" and result["bias_force"] == [1.0, 1.0, 2.0]


@pytest.mark.parametrize("argv", [("classify",), ("classify", "--active", "[[1,1],[1]]"), ("classify", "--active", "x")])
def test_bad_classify(capsys, argv):
    code, out, err = run(capsys, *argv)
    assert code == 2 and len(err.strip().splitlines()) == 1


def test_atlas_json(capsys):
    code, out, _ = run(capsys, "atlas", "--max-joints", "2", "--json")
    assert code == 0
    rows = json.loads(out)
    assert {(r["joints"], r["tendons"], r["universe"]) for r in rows} == {
        (1, 2, "all"), (1, 2, "admissible"), (2, 3, "all"), (2, 3, "admissible"), (2, 4, "all"), (2, 4, "admissible"),
    }  # fmt: skip
    assert all(set(r["counts"]) == {"non-drivable", "CF", "CS", "CP", "UF", "US", "UP"} for r in rows)


def test_atlas_refuses_large_sizes(capsys):
    code, _, err = run(capsys, "atlas", "--max-joints", "4")
    assert code == 2 and err.startswith("error: ")


@pytest.mark.parametrize("design", ["a", "b", "c", "index"])
def test_finger_json(capsys, design):
    code, out, _ = run(capsys, "finger", "--design", design, "--json")
    assert code == 0
    result = json.loads(out)
    assert {"active", "passive", "class", "bias_force_basis", "tensions"} <= set(result)
    assert all({"alpha_deg", "active_n", "passive_n"} <= set(row) for row in result["tensions"])


def test_finger_simulate(capsys):
    code, out, _ = run(capsys, "finger", "--design", "b", "--json", "--simulate")
    assert code == 0
    rows = json.loads(out)["simulated"]
    assert [r["alpha_deg"] for r in rows] == [30.0, 60.0, 90.0]
    for row in rows:
        assert {"alpha_deg", "q_deg", "active_n", "passive_n"} <= set(row)
        assert np.allclose(row["q_deg"], row["alpha_deg"], atol=0.05)  # at rest where the statics says
