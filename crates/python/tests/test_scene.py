"""Scenes, strength and sweeps: the CLI's reports and rows, round trips, errors."""

import warnings

import numpy as np
import pytest

import cohesion

EXAMPLE_SCENES = ["oiled_glass_beads.toml", "dry_glass_beads.toml", "humid_quartz.toml", "bimodal_glass_beads.toml"]


@pytest.mark.parametrize("name", EXAMPLE_SCENES)
def test_strength_is_the_cli_report(cli, examples, name):
    expected = cli.json("strength", examples / name)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        got = cohesion.strength(cohesion.Scene.from_toml(examples / name))
    assert got == expected


def test_the_default_scene_is_the_cli_default(cli):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        assert cohesion.strength() == cli.json("strength")
        assert cohesion.strength(cohesion.Scene.default())["fc_pa"] == cli.json("strength")["fc_pa"]


@pytest.mark.parametrize("name", EXAMPLE_SCENES)
def test_toml_and_dict_round_trips(examples, name):
    s = cohesion.Scene.from_toml(str(examples / name))
    text = s.to_toml()
    assert cohesion.Scene.from_toml(text, base_dir=examples) == s
    assert cohesion.Scene.from_toml(cohesion.Scene.from_toml(text, base_dir=examples).to_toml(), base_dir=examples).to_toml() == text
    assert cohesion.Scene.from_dict(s.to_dict(), base_dir=examples) == s


def test_sweep_rows_are_the_cli_rows_in_grid_order(cli, examples):
    rows = cli.csv(
        "sweep",
        examples / "oiled_glass_beads.toml",
        "--vary",
        "particles.diameter_m=20e-6:80e-6:3",
        "--vary",
        "binder.mass_fraction=0.001:0.05:5:log",
    )
    d = sorted({float(r["particles.diameter_m"]) for r in rows})
    x = sorted({float(r["binder.mass_fraction"]) for r in rows})
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        got = cohesion.sweep(examples / "oiled_glass_beads.toml", {"particles.diameter_m": d, "binder.mass_fraction": x})
    assert len(got["fc_pa"]) == len(rows) == 15
    for i, row in enumerate(rows):
        for column, value in row.items():
            if column in ("flowability",):
                assert got[column][i] == value
            elif column == "valid":
                assert str(bool(got[column][i])).lower() == value
            elif value == "":
                assert np.isnan(got[column][i])
            else:
                assert got[column][i] == float(value), (i, column)


def test_sweep_output_is_a_dataframe():
    pd = pytest.importorskip("pandas")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        df = pd.DataFrame(cohesion.sweep(None, {"binder.mass_fraction": np.geomspace(1e-3, 0.05, 4)}))
    assert list(df.columns[:2]) == ["binder.mass_fraction", "fc_pa"]
    assert len(df) == 4 and df["fc_pa"].is_monotonic_increasing


def test_with_number_changes_a_copy():
    s = cohesion.Scene.default()
    t = s.with_number("binder.mass_fraction", 0.02)
    assert t != s and t.to_dict()["binder"]["mass_fraction"] == 0.02
    assert s.to_dict()["binder"]["mass_fraction"] == 0.01


def test_scene_errors_name_the_key():
    d = cohesion.Scene.default().to_dict()
    d["binder"]["mass_fraktion"] = 0.01
    with pytest.raises(ValueError, match="mass_fraktion"):
        cohesion.Scene.from_dict(d)
    d = cohesion.Scene.default().to_dict()
    d["particles"]["diameter_m"] = -5e-5
    with pytest.raises(ValueError, match="diameter_m"):
        cohesion.Scene.from_dict(d)
    with pytest.raises(FileNotFoundError, match="no_such_scene.toml"):
        cohesion.Scene.from_toml("no_such_scene.toml")
    with pytest.raises(ValueError, match="binder.mass_fraction"):
        cohesion.Scene.default().with_number("binder.mass_fraction", -1.0)
    with pytest.raises(ValueError, match="no such key|not a numeric|unknown"):
        cohesion.sweep(None, {"binder.mass_fractoin": [0.01, 0.02]})
    with pytest.raises(ValueError, match="non-empty dict"):
        cohesion.sweep(None, {})


def test_a_key_that_changes_nothing_is_warned():
    with pytest.warns(UserWarning, match="changes nothing"):
        cohesion.sweep(None, {"environment.relative_humidity": [0.2, 0.8]})
