"""Shear-cell analysis and calibration: the CLI's reports from DataFrames and dicts."""

import csv
import warnings

import numpy as np
import pytest

import cohesion


def _table(path):
    with open(path, newline="") as f:
        lines = [line for line in f if not line.startswith("#")]
    return list(csv.DictReader(lines, strict=True))


def test_shear_test_is_the_cli_report(cli, examples):
    path = examples / "shear_test_glass_beads.csv"
    expected = cli.json("shear-test", path)
    rows = _table(path)
    cols = {k: [r[k] for r in rows] for k in rows[0]}
    as_dict = {
        "consolidation_id": cols["consolidation_id"],
        "normal_stress_kpa": np.array(cols["normal_stress_kpa"], dtype=float),
        "shear_stress_kpa": np.array(cols["shear_stress_kpa"], dtype=float),
        "kind": cols["kind"],
    }
    assert cohesion.shear_test(as_dict) == expected
    # The same rows as a list of dicts, in Pa.
    in_pa = [
        {
            "consolidation_id": r["consolidation_id"],
            "normal_stress_pa": float(r["normal_stress_kpa"]) * 1e3,
            "shear_stress_pa": float(r["shear_stress_kpa"]) * 1e3,
            "kind": r["kind"],
        }
        for r in rows
    ]
    assert cohesion.shear_test(in_pa) == expected


def test_shear_test_from_a_dataframe(cli, examples):
    pd = pytest.importorskip("pandas")
    path = examples / "shear_test_glass_beads.csv"
    df = pd.read_csv(path, comment="#")
    assert cohesion.shear_test(df) == cli.json("shear-test", path)


def test_fit_perc_is_the_cli_report(cli, examples, tmp_path):
    path = examples / "shear_test_glass_beads.csv"
    table = tmp_path / "shear.csv"
    table.write_text(cli.run("shear-test", path, "--format", "csv"))
    expected = cli.json("fit", "perc", table)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        from_report = cohesion.fit_perc(cohesion.shear_test(_as_columns(_table(path))))
        rows = _table(table)
        numeric = {k: [r[k] for r in rows] for k in rows[0]}
        for k in numeric:
            if k not in ("consolidation_id", "flowability"):
                numeric[k] = np.array(numeric[k], dtype=float)
        from_table = cohesion.fit_perc(numeric)
    assert from_report == expected
    assert from_table == expected


def _as_columns(rows):
    return {
        "consolidation_id": [r["consolidation_id"] for r in rows],
        "normal_stress_kpa": [float(r["normal_stress_kpa"]) for r in rows],
        "shear_stress_kpa": [float(r["shear_stress_kpa"]) for r in rows],
        "kind": [r["kind"] for r in rows],
    }


def test_fit_perc_on_measured_points_matches_the_cli(cli, examples, tmp_path):
    data = {"binder.mass_fraction": [0.005, 0.01, 0.02, 0.04], "fc_pa": [9.1e3, 1.25e4, 1.6e4, 2.3e4]}
    path = tmp_path / "points.csv"
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(list(data))
        for row in zip(*data.values()):
            w.writerow([repr(v) for v in row])
    scene = examples / "oiled_glass_beads.toml"
    for parameters in ["shear_layers", "shear_layers,friction_wet"]:
        expected = cli.json("fit", "perc", path, scene, "--parameters", parameters)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            got = cohesion.fit_perc(data, scene=scene, parameters=parameters)
        assert got == expected, parameters


def test_analysis_errors():
    rows = {"consolidation_id": ["a", "a"], "normal_stress_pa": [1e3, 5e2], "shear_stress_pa": [8e2, 5e2], "kind": ["preshear", "sheer"]}
    with pytest.raises(ValueError, match="row 1: kind = 'sheer' is not valid"):
        cohesion.shear_test(rows)
    with pytest.raises(ValueError, match="did you mean normal_stress_pa"):
        cohesion.shear_test({**rows, "normal_stres_pa": rows["normal_stress_pa"]})
    with pytest.raises(ValueError, match="give normal_stress_pa or normal_stress_kpa"):
        cohesion.shear_test({**rows, "normal_stress_kpa": [1, 2]})
    rows["kind"] = ["preshear", "shear"]
    with pytest.raises(ValueError, match="consolidation a"):
        cohesion.shear_test(rows)
    with pytest.raises(ValueError, match="fc_pa"):
        cohesion.fit_perc({"binder.mass_fraction": [0.01]})
    with pytest.raises(ValueError, match="column sigma1_pa is shear-test output"):
        cohesion.fit_perc({"sigma1_pa": [1e4], "fc_pa": [1e3]})
    with pytest.raises(ValueError, match="weighting = 'squared'"):
        cohesion.fit_perc({"binder.mass_fraction": [0.01, 0.02], "fc_pa": [1e3, 2e3]}, weighting="squared")
