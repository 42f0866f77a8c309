"""The force laws: the same bits as `cohesion force ... --input`, numpy broadcasting, errors
that name the element, unit-slip warnings, speed and the GIL released during a call."""

import threading
import time
import warnings

import numpy as np
import pytest

import cohesion
from conftest import write_csv


def _random_bridges(n, seed):
    rng = np.random.default_rng(seed)
    r1 = 10 ** rng.uniform(-6, -4, n)
    ratio = 10 ** rng.uniform(-1, 0, n)
    geometry = np.where(rng.uniform(size=n) < 0.3, "sphere-plane", "sphere-sphere")
    smaller = np.where(geometry == "sphere-plane", r1, np.minimum(r1, r1 * ratio))
    # Inside Willett's fitted range (1e-5 <= V/R*^3 <= 0.1, theta <= 50), so every model answers.
    volume = smaller**3 * 10 ** rng.uniform(-4, -2, n)
    theta = rng.uniform(0, 50, n)
    gamma = rng.uniform(0.02, 0.07, n)
    # Separations from contact to past Lian's rupture distance (1 + θ/2) V^(1/3).
    h = (1 + np.radians(theta) / 2) * volume ** (1 / 3) * rng.uniform(0, 0.8, n)
    return geometry, r1, r1 * ratio, volume, theta, gamma, h


@pytest.mark.parametrize("model", ["auto", "rabinovich", "willett-simple", "toroidal", "young-laplace", "young-laplace-table"])
def test_capillary_is_bit_equal_to_the_cli(cli, tmp_path, model):
    g, r1, r2, v, theta, gamma, h = _random_bridges(60, seed=7)
    rows = [
        (g[i], r1[i], "" if g[i] == "sphere-plane" else r2[i], v[i], theta[i], gamma[i], h[i])
        for i in range(len(g))
    ]
    path = write_csv(
        tmp_path / "bridges.csv",
        ["geometry", "r1_m", "r2_m", "volume_m3", "contact_angle_deg", "surface_tension_n_m", "separation_m"],
        rows,
    )
    expected = cli.csv("force", "capillary", "--input", path, "--model", model)
    r2_arg = np.where(g == "sphere-plane", np.nan, r2)
    got = cohesion.capillary_force(g, r1, r2_arg, v, theta, gamma, h, model=model)
    assert len(expected) == len(g)
    for i, row in enumerate(expected):
        assert got["force_n"][i] == float(row["force_n"]), (i, row)
        assert got["rupture_distance_m"][i] == float(row["rupture_distance_m"]), (i, row)
        assert got["half_filling_angle_rad"][i] == float(row["half_filling_angle_rad"]), (i, row)
        assert got["model"][i] == row["model"], (i, row)


def test_auto_tolerance_and_a_second_contact_angle_match_the_cli(cli):
    args = ["--geometry", "sphere-sphere", "--r1-m", "2e-5", "--r2-m", "1e-5", "--volume-m3", "1e-17",
            "--contact-angle-deg", "20", "--surface-tension-n-m", "0.072", "--separation-m", "3e-7"]
    for extra, kwargs in [
        (["--tolerance", "0.05"], {"tolerance": 0.05}),
        (["--contact-angle-2-deg", "40"], {"contact_angle_2_deg": 40.0}),
    ]:
        row = cli.csv("force", "capillary", *args, *extra)[0]
        got = cohesion.capillary_force("sphere-sphere", 2e-5, 1e-5, 1e-17, 20, 0.072, 3e-7, **kwargs)
        assert got["force_n"] == float(row["force_n"])
        assert got["model"] == row["model"]


def test_vdw_is_bit_equal_to_the_cli_over_every_geometry(cli, tmp_path):
    rows = [
        ("sphere-sphere", 5e-6, 2e-5, 6.5e-20, 4e-10, "", ""),
        ("sphere-plane", 5e-6, "", 1e-19, 1e-9, "", ""),
        ("sphere-plane", 2.5e-5, "", 6.5e-20, 3e-10, 5e-10, 1e-7),
        ("plate-plate", "", "", 6.5e-20, 1e-9, "", ""),
        ("crossed-cylinders", 1e-5, 2e-5, 6.5e-20, 1e-9, "", ""),
        ("parallel-cylinders", 1e-5, 2e-5, 6.5e-20, 1e-9, "", ""),
    ]
    columns = ["geometry", "r1_m", "r2_m", "hamaker_j", "separation_m", "roughness_rms_m", "asperity_spacing_m"]
    path = write_csv(tmp_path / "vdw.csv", columns, rows)
    # Crossed and parallel cylinders have the Derjaguin form only.
    expected = cli.csv("force", "vdw", "--input", path, "--form", "derjaguin")
    num = lambda x: np.nan if x == "" else float(x)  # noqa: E731
    cols = list(zip(*rows))
    got = cohesion.vdw_force(
        np.array(cols[0]),
        [num(x) for x in cols[3]],
        [num(x) for x in cols[4]],
        r1_m=[num(x) for x in cols[1]],
        r2_m=[num(x) for x in cols[2]],
        roughness_rms_m=[num(x) for x in cols[5]],
        asperity_spacing_m=[num(x) for x in cols[6]],
        form="derjaguin",
    )
    for i, row in enumerate(expected):
        assert got["form"][i] == row["form"]
        for q in ["force_n", "energy_j", "pressure_pa", "energy_per_area_j_m2", "force_per_length_n_m", "energy_per_length_j_m"]:
            if row[q] == "":
                assert np.isnan(got[q][i]), (i, q)
            else:
                assert got[q][i] == float(row[q]), (i, q)


def test_vdw_full_form_matches_the_cli(cli):
    for g, extra in [("sphere-sphere", ["--r2-m", "3e-5"]), ("sphere-plane", [])]:
        row = cli.csv("force", "vdw", "--geometry", g, "--r1-m", "1e-5", *extra, "--hamaker-j", "6.5e-20", "--separation-m", "2e-9")[0]
        got = cohesion.vdw_force(g, 6.5e-20, 2e-9, r1_m=1e-5, r2_m=3e-5 if extra else None)
        assert got["force_n"] == float(row["force_n"]) and got["energy_j"] == float(row["energy_j"])
        assert got["form"] == row["form"] == "full"


def test_viscous_is_bit_equal_to_the_cli(cli):
    row = cli.csv("force", "viscous", "--geometry", "sphere-sphere", "--r1-m", "2e-5", "--r2-m", "3e-5",
                  "--viscosity-pa-s", "0.1", "--speed-m-s", "1e-3", "--separation-m", "1e-7")[0]
    got = cohesion.viscous_force("sphere-sphere", 2e-5, 3e-5, 0.1, 1e-3, 1e-7)
    assert got["force_n"] == float(row["force_n"])


def test_broadcasting_shapes():
    h = np.linspace(0, 1e-6, 12).reshape(3, 4)
    out = cohesion.capillary_force("sphere-plane", 2e-5, None, 1e-17, 20.0, 0.072, h, model="rabinovich")
    assert out["force_n"].shape == (3, 4) and out["model"].shape == (3, 4)
    # (3, 1) against (4,): the numpy rule, element by element as scalar calls.
    radii = np.array([1e-5, 2e-5, 4e-5]).reshape(3, 1)
    angles = np.array([0.0, 10.0, 20.0, 30.0])
    grid = cohesion.capillary_force("sphere-plane", radii, None, 1e-17, angles, 0.072, 1e-7, model="rabinovich")
    assert grid["force_n"].shape == (3, 4)
    for i in range(3):
        for j in range(4):
            one = cohesion.capillary_force("sphere-plane", radii[i, 0], None, 1e-17, angles[j], 0.072, 1e-7, model="rabinovich")
            assert np.ndim(one["force_n"]) == 0
            assert grid["force_n"][i, j] == one["force_n"]
    v = cohesion.vdw_force("sphere-sphere", 6.5e-20, np.geomspace(4e-10, 1e-8, 5), r1_m=1e-5, r2_m=1e-5)
    assert v["force_n"].shape == (5,) and np.all(np.diff(v["force_n"]) < 0)
    with pytest.raises(ValueError, match="do not broadcast"):
        cohesion.vdw_force("sphere-sphere", 6.5e-20, np.ones(3), r1_m=np.ones(4), r2_m=1e-5)


def test_errors_name_the_parameter_the_element_the_value_and_the_range():
    v = np.array([1e-17, 1e-17, -1e-17, 1e-17])
    with pytest.raises(ValueError) as e:
        cohesion.capillary_force("sphere-plane", 2e-5, None, v, 20, 0.072, 0.0)
    m = str(e.value)
    assert "capillary_force" in m and "element 2" in m and "volume_m3 = -1e-17" in m and "must be" in m, m
    with pytest.raises(ValueError, match=r"element \(1, 2\): separation_m = -1"):
        h = np.full((2, 3), 1e-9)
        h[1, 2] = -1.0
        cohesion.vdw_force("sphere-plane", 6.5e-20, h, r1_m=1e-5)
    with pytest.raises(ValueError, match="geometry = 'sphere-cube' is not valid"):
        cohesion.capillary_force("sphere-cube", 2e-5, None, 1e-17, 20, 0.072, 0.0)
    with pytest.raises(ValueError, match="r2_m is required for geometry sphere-sphere"):
        cohesion.capillary_force("sphere-sphere", 2e-5, None, 1e-17, 20, 0.072, 0.0)
    with pytest.raises(ValueError, match="contact_angle_deg = 200"):
        cohesion.capillary_force("sphere-plane", 2e-5, None, 1e-17, 200, 0.072, 0.0)
    with pytest.raises(ValueError, match="unknown model 'willet'"):
        cohesion.capillary_force("sphere-plane", 2e-5, None, 1e-17, 20, 0.072, 0.0, model="willet")
    with pytest.raises(ValueError, match="tolerance applies to model='auto'"):
        cohesion.capillary_force("sphere-plane", 2e-5, None, 1e-17, 20, 0.072, 0.0, model="willett", tolerance=0.1)
    with pytest.raises(ValueError, match="tolerance = 2 is out of range"):
        cohesion.capillary_force("sphere-plane", 2e-5, None, 1e-17, 20, 0.072, 0.0, tolerance=2)
    with pytest.raises(ValueError, match="r1_m is required for geometry sphere-plane"):
        cohesion.vdw_force("sphere-plane", 6.5e-20, 1e-9)
    with pytest.raises(ValueError, match="asperity_spacing_m is required with roughness_rms_m"):
        cohesion.vdw_force("sphere-plane", 6.5e-20, 1e-9, r1_m=1e-5, roughness_rms_m=1e-9)
    with pytest.raises(ValueError, match="separation_m = nan|separation_m = NaN"):
        cohesion.viscous_force("sphere-plane", 1e-5, None, 0.1, 1e-3, np.nan)
    with pytest.raises(ValueError, match="must be numbers"):
        cohesion.vdw_force("sphere-plane", "6.5e-20", 1e-9, r1_m=1e-5)


def test_unit_slips_are_warned_once_per_parameter_naming_the_element():
    with warnings.catch_warnings(record=True) as w:
        warnings.simplefilter("always")
        cohesion.vdw_force("sphere-sphere", 6.5e-20, 4e-10, r1_m=[1e-5, 25.0, 30.0], r2_m=1e-5)
    messages = [str(x.message) for x in w]
    assert len(messages) == 1, messages
    assert "element 1" in messages[0] and "r1_m = 25 m" in messages[0] and "did you mean" in messages[0]
    with warnings.catch_warnings(record=True) as w:
        warnings.simplefilter("always")
        # A volume in µm³ given as m³: the call fails, and the warning says why first.
        with pytest.raises(ValueError):
            cohesion.capillary_force("sphere-plane", 1e-5, None, 5.0, 20, 0.072, 0.0, model="rabinovich")
    assert any("did you mean 5e-18 m3" in str(x.message) for x in w), [str(x.message) for x in w]


def test_a_million_vdw_forces_take_under_a_second():
    h = np.geomspace(4e-10, 1e-7, 1_000_000)
    best = float("inf")
    for _ in range(3):
        start = time.perf_counter()
        out = cohesion.vdw_force("sphere-sphere", 6.5e-20, h, r1_m=2.5e-5, r2_m=2.5e-5)
        best = min(best, time.perf_counter() - start)
    assert out["force_n"].shape == (1_000_000,)
    assert best < 1.0, f"{best:.3f} s"


@pytest.mark.filterwarnings("ignore::UserWarning")
def test_a_long_call_releases_the_gil():
    # Exact Young-Laplace solves (tens of µs each) keep the call busy for a while.
    g, r1, r2, v, theta, gamma, h = _random_bridges(20_000, seed=3)
    ticks = []
    done = threading.Event()

    def count():
        while not done.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    t = threading.Thread(target=count)
    t.start()
    time.sleep(0.01)
    start = time.perf_counter()
    cohesion.capillary_force("sphere-plane", r1, None, v, theta, gamma, h, model="young-laplace")
    end = time.perf_counter()
    done.set()
    t.join()
    during = [x for x in ticks if start < x < end]
    assert end - start > 0.05, "the call was too short to tell"
    # With the GIL held the counter could not run at all during the call.
    assert len(during) >= 5, (len(during), end - start)


def test_accuracy_is_the_cli_report(cli):
    expected = cli.json("accuracy")
    got = cohesion.accuracy()
    # The errors are the same bits; the times are measured anew (they vary run to run).
    assert got["grid"] == expected["grid"] and got["rows"] == expected["rows"]
    assert got["exact_failures"] == expected["exact_failures"]
    assert [t["model"] for t in got["time_per_evaluation_ns"]] == [t["model"] for t in expected["time_per_evaluation_ns"]]
    assert all(t["ns"] > 0 for t in got["time_per_evaluation_ns"])


def test_results_do_not_depend_on_the_thread_count(tmp_path):
    import os
    import subprocess
    import sys

    script = (
        "import sys, numpy as np, cohesion\n"
        "h = np.linspace(0, 2e-6, 5000)\n"
        "f = cohesion.capillary_force('sphere-sphere', 2e-5, 1e-5, 1e-17, 20.0, 0.072, h)\n"
        "v = cohesion.vdw_force('sphere-plane', 6.5e-20, np.geomspace(4e-10, 1e-7, 5000), r1_m=1e-5)\n"
        "sys.stdout.write(f['force_n'].tobytes().hex() + v['force_n'].tobytes().hex())\n"
    )
    outputs = set()
    for threads in ("1", "2", "3"):
        env = {**os.environ, "RAYON_NUM_THREADS": threads}
        r = subprocess.run([sys.executable, "-W", "ignore", "-c", script], capture_output=True, text=True, env=env)
        assert r.returncode == 0, r.stderr
        outputs.add(r.stdout)
    assert len(outputs) == 1
