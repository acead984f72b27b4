import csv
import io
import json

import numpy as np
import pytest

from repro.cli import main
from repro.cli.takuma import ENGINES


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
    assert all(set(r["counts"]) == {"nontendon-drivable", "CF", "CS", "CP", "UF", "US", "UP"} for r in rows)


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


# ---------------------------------------------------------------- bad input in every form (the robustness issue)


def one_error_line(capsys_or_capfd, code):
    out, err = capsys_or_capfd.readouterr()
    assert code == 2, (code, out, err)
    assert out == ""
    assert len(err.strip().splitlines()) == 1 and err.startswith("error: "), err
    assert "Traceback" not in err and "Warning" not in err
    return err


@pytest.mark.parametrize(
    "argv",
    [
        # --option=-- : argparse would store [] past type= and choices=
        ("classify", "--active=--"),
        ("classify", "--passive=--"),
        ("atlas", "--max-joints=--"),
        ("finger", "--design=--"),
        ("design", "--fx=--", "--fy", "-6"),
        ("design", "--fx", "0", "--fy", "-6", "--statics=--"),
        ("force", "--knee=--", "--hip", "0", "0"),
        ("jump", "--knee", "0", "0", "--hip", "0", "0", "--tension=--"),
        # JSON that parses but is not a float matrix
        ("classify", "--active", "[[1e400, 1]]"),
        ("classify", "--active", "[[" + "9" * 400 + ", 1]]"),
        ("classify", "--active", "[[" + "9" * 5000 + ", 1]]"),
        ("classify", "--active", "[" * 5000 + "]" * 5000),
        ("classify", "--active", "[[NaN, 1]]"),
        ("classify", "--active", "[[Infinity, 1]]"),
        ("classify", "--active", "[[true, 1]]"),
        ("classify", "--active", '[["1", 1]]'),
        ("classify", "--active", "[[[1]], [1]]"),
        ("classify", "--passive", "[" + ",".join(["[1,-1]"] * 11) + "]"),
        # numbers not written as numbers
        ("design", "--fx", "1_0", "--fy", "-6"),
        ("design", "--fx", "٣", "--fy", "-6"),
        ("design", "--fx", "0", "--fy", " -6"),
        ("atlas", "--max-joints", "2.0"),
        ("atlas", "--max-joints", "4"),
        ("atlas", "--max-joints", "0"),
        ("atlas", "--max-joints", "9" * 40),
        # physical bounds
        ("design", "--fx", "0", "--fy", "-6", "--tension", "51"),
        ("design", "--fx", "0", "--fy", "-6", "--tension", "5e-324"),
        ("design", "--fx", "0", "--fy", "-311"),
        ("design", "--fx", "0", "--fy", "-6", "--p1-along-t1", "1.5"),
        ("design", "--fx", "0", "--fy", "-6", "--p1-along-t1", "0"),
        ("force", "--knee", "90", "0.09", "--hip", "-0.03", "0.23"),
        ("force", "--knee", "-0.01", "0.09", "--hip", "-0.03", "0.23", "--tension", "1e6"),
        ("force", "--knee", "-0.01", "0.09", "--hip", "-0.03", "0.23", "--tension", "0"),
        ("jump", "--knee", "-0.01", "0.09", "--hip", "-0.03", "0.23", "--tension", "1e6"),
        ("jump", "--knee", "-0.01", "0.09", "--hip", "-0.03", "0.23", "--tension", "-1e-7"),
    ],
)
def test_every_form_of_bad_input_gives_one_line(capfd, argv):
    one_error_line(capfd, main(list(argv)))


@pytest.mark.parametrize(
    "text, message",
    [
        ("[[1e400, 1]]", "--active entries must be finite numbers (1e400 is too large for a float)"),
        ("[[" + "9" * 400 + ", 1]]", "has 400 digits"),
        ("[[NaN, 1]]", "--active entries must be finite numbers (NaN is not a number)"),
        ("[[1, 1", '--active must be a JSON matrix such as "[[1,1],[1,-1]]"'),
        ("[1, 1]", "--active must be a JSON list of rows"),
    ],
)
def test_a_json_matrix_is_read_as_the_data_files_are(capfd, text, message):
    """The JSON of --active/--passive/--jacobian goes through the data files' parser
    (repro.common.datafiles.strict_json), with the command line's own messages."""
    assert message in one_error_line(capfd, main(["classify", "--active", text]))


def test_the_tiny_tension_leaks_no_warning(capfd):
    # 5e-324 N made the design divide by zero: a RuntimeWarning on stderr before the error line.
    err = one_error_line(capfd, main(["design", "--fx", "0", "--fy", "-6", "--tension", "5e-324"]))
    assert "--tension: 5e-324 N is outside [1e-12, 50] N" in err


def test_numbers_in_exponent_notation_are_read_back(capsys):
    # A design whose coordinates print in exponent notation (-9.95e-05) must feed back into force.
    code, out, _ = run(capsys, "design", "--fx", "-1e-7", "--fy", "-6", "--p1-along-t1", "0.06", "--statics", "paper")
    assert code == 0
    design = json.loads(out)
    code, out, err = run(capsys, "force", "--knee", "-1e-7", "0.09", "--hip", "-3e-2", "2.3E-1")
    assert code == 0, err
    code, out, err = run(
        capsys, "force", "--knee", *map(repr, design["knee"]), "--hip", *map(repr, design["hip"]), "--statics", "paper"
    )
    assert code == 0, err
    force = json.loads(out)
    assert abs(force["fx"] + 1e-7) < 1e-9 and abs(force["fy"] + 6.0) < 1e-9


@pytest.mark.parametrize("text", ["-9.95e-05", "-1E-7", "-.5", "-1.", "-0.0", "+1e-2", "1e-300", "-2.5e-320", "-0"])
def test_every_notation_the_program_prints_is_a_number(capsys, text):
    code, out, err = run(capsys, "force", "--knee", text, "0.09", "--hip", "-0.03", "0.23")
    assert code == 0, err
    code, out, err = run(capsys, "force", "--knee", "0.01", text, "--hip", text, "0.23")
    assert code == 0, err
    code, out, err = run(capsys, "design", f"--fx={text}", "--fy", "-6", "--p1-along-t1", "0.06")
    assert code == 0, err


def test_classify_states_its_tendon_limit(capsys):
    limit = "[" + ",".join(["[1,-1]"] * 10) + "]"
    code, out, _ = run(capsys, "classify", "--passive", limit, "--json")
    assert code == 0
    code, _, err = run(capsys, "classify", "--passive", limit[:-1] + ",[1,-1]]")
    assert code == 2 and "at most 10 tendons" in err


@pytest.mark.parametrize(
    "where",
    ["file", "under a file", "missing and uncreatable", "empty", "null byte"],
)
def test_figures_refuses_an_unusable_out_before_any_work(capsys, tmp_path, monkeypatch, where):
    import repro.figures

    monkeypatch.setattr(repro.figures, "write_figures", lambda out: pytest.fail("work started"))
    a_file = tmp_path / "a_file"
    a_file.write_text("")
    out = {
        "file": str(a_file),
        "under a file": str(a_file / "sub"),
        "missing and uncreatable": "/proc/self/no/such/folder",
        "empty": "",
        "null byte": str(tmp_path / "a\0b"),
    }[where]
    one_error_line(capsys, main(["figures", "--out", out]))


def test_figures_writes_into_a_new_folder_and_reports_a_failing_write(capsys, tmp_path, monkeypatch):
    import repro.figures
    from repro.common.plotting import subplots

    def figure():
        return subplots()[0]

    monkeypatch.setattr(repro.figures, "FIGURES", {"x.png": figure})
    for part in ("_jump_figures", "_sweep_figures", "_ozawa_figures"):
        monkeypatch.setattr(repro.figures, part, lambda out: [])
    code, out, _ = run(capsys, "figures", "--out", str(tmp_path / "new" / "folder"))
    assert code == 0 and (tmp_path / "new" / "folder" / "x.png").is_file()
    assert out.splitlines() == [str(tmp_path / "new" / "folder" / "x.png")]

    def unwritable(out):
        raise PermissionError(13, "Permission denied", str(out / "y.png"))

    # A failing write is reported whether it happens here (the sweeps) or in the process beside them.
    for part in ("_sweep_figures", "_ozawa_figures"):
        monkeypatch.setattr(repro.figures, part, unwritable)
        err = one_error_line(capsys, main(["figures", "--out", str(tmp_path / "new")]))
        assert "y.png" in err
        monkeypatch.setattr(repro.figures, part, lambda out: [])


@pytest.mark.parametrize("where", ["missing folder", "a folder", "not a gif", "empty", "under a file"])
def test_jump_refuses_an_unusable_gif_before_simulating(capsys, tmp_path, monkeypatch, where):
    import repro.takuma.sim.bullet

    monkeypatch.setattr(repro.takuma.sim.bullet, "simulate_jump", lambda *a, **k: pytest.fail("simulated"))
    (tmp_path / "a_file").write_text("")
    gif = {
        "missing folder": str(tmp_path / "missing" / "jump.gif"),
        "a folder": str(tmp_path),
        "not a gif": str(tmp_path / "jump.png"),
        "empty": "",
        "under a file": str(tmp_path / "a_file" / "jump.gif"),
    }[where]
    argv = ["jump", "--knee", "-0.01", "0.09", "--hip", "-0.03", "0.23", "--gif", gif]
    one_error_line(capsys, main(argv))


def test_jump_reports_no_liftoff_consistently(capsys, monkeypatch):
    import repro.takuma.sim.bullet as simulation
    from repro.takuma.sim.scene import NO_LIFTOFF

    monkeypatch.setattr(simulation, "simulate_jump", lambda *a, **k: (NO_LIFTOFF, None))
    code, out, _ = run(capsys, "jump", "--knee", "-0.01", "0.09", "--hip", "-0.03", "0.23", "--json")
    assert code == 0
    result = json.loads(out)
    assert result["lifted_off"] is False and all(v is None for k, v in result.items() if k != "lifted_off")


def test_help_states_every_bound(capsys):
    from repro.takuma.leg.model import MAX_LENGTH, MAX_TENSION, MAX_TOE_FORCE

    texts = {}
    for command in ("design", "force", "jump", "atlas", "classify"):
        with pytest.raises(SystemExit):
            main([command, "--help"])
        texts[command] = " ".join(capsys.readouterr().out.split())
    assert f"(0, {MAX_TENSION:g}]" in texts["design"] and f"±{MAX_TOE_FORCE:g}" in texts["design"]
    assert f"(0, {MAX_LENGTH:g}]" in texts["design"]
    assert f"±{MAX_LENGTH:g}" in texts["force"] and f"(0, {MAX_TENSION:g}]" in texts["force"]
    assert f"±{MAX_LENGTH:g}" in texts["jump"] and "50 mm" in texts["jump"] and ".gif" in texts["jump"]
    assert "1 to 3" in texts["atlas"]
    assert "at most 10 tendons" in texts["classify"] and "100 joints" in texts["classify"]


def test_readme_states_every_bound():
    from pathlib import Path

    from repro.common.datafiles import MAX_FILE_BYTES
    from repro.takuma.leg.model import MAX_LENGTH, MAX_TENSION, MAX_TOE_FORCE

    readme = (Path(__file__).resolve().parents[1] / "README.md").read_text()
    section = readme[readme.index("## Command line") :]
    section = " ".join(section[: section.index("\n## ", 5) if "\n## " in section[5:] else None].split())
    for text in (f"(0, {MAX_TENSION:g}] N", f"±{MAX_TOE_FORCE:g} N", f"±{MAX_LENGTH:g} m", f"(0, {MAX_LENGTH:g}] m",
                 "at most 10 tendons", "100 joints", "1 to 3", "50 mm", ".gif",
                 f"{MAX_FILE_BYTES:,} bytes".replace(",", " ")):  # fmt: skip
        assert text in section, text


def test_classify_states_its_joint_limit(capsys):
    code, _, err = run(capsys, "classify", "--active", json.dumps([[1.0] * 101, [-1.0] * 101]))
    assert code == 2 and "at most 100 joints" in err


def test_jump_in_mujoco_prints_the_same_keys(capsys):
    argv = ["jump", "--knee", "-0.01", "0.09", "--hip", "-0.03", "0.23", "--json"]
    keys = []
    for engine in ENGINES:
        assert main([*argv, "--engine", engine]) == 0
        keys.append(sorted(json.loads(capsys.readouterr().out)))
    assert keys[0] == keys[1]


def test_every_option_of_every_command_is_described():
    import argparse

    from repro.cli import build_parser

    (commands,) = [a for a in build_parser()._actions if isinstance(a, argparse._SubParsersAction)]
    bare = [(name, action.option_strings) for name, parser in commands.choices.items() for action in parser._actions
            if action.option_strings and not action.help]  # fmt: skip
    assert not bare
    # The statics' default is named in its help, and it is the wire's.
    design = commands.choices["design"]
    (statics,) = [a for a in design._actions if "--statics" in a.option_strings]
    assert statics.default == "wire" and "wire (default)" in statics.help
