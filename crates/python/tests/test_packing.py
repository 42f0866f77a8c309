"""Packings, contact statistics, dumps and mixtures: the CLI's files and reports."""

import numpy as np
import pytest

import cohesion


def _read_packing(text):
    box = None
    rows = []
    for line in text.splitlines():
        if line.startswith("# box"):
            f = line.split()
            box = [float(v) for v in f[2:8]], f[8]
        elif line and not line.startswith("#"):
            rows.append([float(v) for v in line.split()])
    return box, np.array(rows)


@pytest.mark.parametrize(
    "flags,kwargs",
    [
        (["--diameter", "50e-6"], {"diameter_m": 50e-6}),
        (["--class", "20e-6:0.3", "--class", "50e-6:0.7"], {"classes": [(20e-6, 0.3), (50e-6, 0.7)]}),
    ],
)
def test_pack_is_the_cli_packing(cli, flags, kwargs):
    text = cli.run("pack", "--n", "300", "--seed", "4", *flags)
    (box, boundary), rows = _read_packing(text)
    got = cohesion.pack(300, seed=4, **kwargs)
    assert boundary == "periodic" and got["box"]["periodic"] == [True, True, True]
    assert got["box"]["min"] == box[0::2] and got["box"]["max"] == box[1::2]
    assert np.array_equal(got["positions"], rows[:, :3])
    assert np.array_equal(got["radii"], rows[:, 3])
    assert got["report"]["converged"] and got["positions"].shape == (300, 3)


def test_contacts_is_the_cli_report(cli, tmp_path):
    p = cohesion.pack(400, classes={20e-6: 0.4, 40e-6: 0.6}, seed=2)
    text = cli.run("pack", "--n", "400", "--seed", "2", "--class", "20e-6:0.4", "--class", "40e-6:0.6")
    path = tmp_path / "p.txt"
    path.write_text(text)
    assert cohesion.contacts(p["positions"], p["radii"], p["box"]) == cli.json("contacts", path)
    edges = [30e-6]
    assert cohesion.contacts(p["positions"], p["radii"], p["box"], classes=edges, gap_tolerance=1e-2) == cli.json(
        "contacts", path, "--classes", "30e-6", "--gap-tolerance", "1e-2"
    )
    frictional = cohesion.contacts(p["positions"], p["radii"], p["box"], backbone="frictional")
    assert frictional == cli.json("contacts", path, "--backbone", "frictional")
    assert frictional["backbone_min_contacts"] == 2
    with pytest.raises(ValueError, match="backbone = 'sticky'"):
        cohesion.contacts(p["positions"], p["radii"], p["box"], backbone="sticky")


def _write_dump(path, frames):
    with open(path, "w") as f:
        for t, p in frames:
            lo, hi = p["box"]["min"], p["box"]["max"]
            f.write(f"ITEM: TIMESTEP\n{t}\nITEM: NUMBER OF ATOMS\n{len(p['radii'])}\n")
            f.write("ITEM: BOX BOUNDS pp pp pp\n")
            for a in range(3):
                f.write(f"{lo[a]!r} {hi[a]!r}\n")
            f.write("ITEM: ATOMS id type x y z radius\n")
            for i, (c, r) in enumerate(zip(p["positions"], p["radii"])):
                f.write(f"{i + 1} 1 {float(c[0])!r} {float(c[1])!r} {float(c[2])!r} {float(r)!r}\n")


def test_read_dump_frames_and_their_contacts(cli, tmp_path):
    a = cohesion.pack(200, diameter_m=30e-6, seed=1)
    b = cohesion.pack(200, diameter_m=30e-6, seed=2)
    path = tmp_path / "run.dump"
    _write_dump(path, [(0, a), (1000, b)])
    last = cohesion.read_dump(path)
    assert last["timestep"] == 1000 and np.array_equal(last["positions"], b["positions"])
    first = cohesion.read_dump(path, frame=0)
    assert first["timestep"] == 0 and np.array_equal(first["radii"], a["radii"])
    frames = cohesion.read_dump(path, frame="all")
    assert [f["timestep"] for f in frames] == [0, 1000]
    report = cohesion.contacts(last["positions"], last["radii"], last["box"])
    assert report == cli.json("contacts", path, "--format-in", "lammps-dump")
    with pytest.raises(ValueError, match="frame 5 asked for, the dump has 2"):
        cohesion.read_dump(path, frame=5)
    with pytest.raises(ValueError, match="frame = -2"):
        cohesion.read_dump(path, frame=-2)
    with pytest.raises(FileNotFoundError):
        cohesion.read_dump(tmp_path / "missing.dump")


@pytest.mark.parametrize(
    "flags,kwargs",
    [
        ([], {}),
        (["--model", "shell-area", "--packing-model", "yu-standish"], {"model": "shell-area", "packing_model": "yu-standish"}),
        (["--packing-model", "cpm-jammed"], {"packing_model": "cpm-jammed"}),
        (["--packing-fraction", "0.62", "--coordination", "7"], {"packing_fraction": 0.62, "coordination": 7}),
    ],
)
def test_mixture_is_the_cli_report(cli, flags, kwargs):
    classes = [(10e-6, 0.2), (25e-6, 0.3), (60e-6, 0.5)]
    expected = cli.json("mixture", *[a for d, x in classes for a in ("--class", f"{d!r}:{x!r}")], *flags)
    assert cohesion.mixture(classes, **kwargs) == expected


def test_packing_errors():
    with pytest.raises(ValueError, match="exactly one of diameter_m or classes"):
        cohesion.pack(100)
    with pytest.raises(ValueError, match="n = 1 is out of range"):
        cohesion.pack(1, diameter_m=1e-5)
    with pytest.raises(ValueError, match="positions must have shape"):
        cohesion.contacts(np.zeros((4, 2)), np.ones(4), [1, 1, 1])
    with pytest.raises(ValueError, match="4 positions but 3 radii"):
        cohesion.contacts(np.zeros((4, 3)), np.ones(3), [1, 1, 1])
    with pytest.raises(ValueError, match="gap_tolerance = -1"):
        cohesion.contacts(np.zeros((4, 3)), np.ones(4), [1, 1, 1], gap_tolerance=-1)
    with pytest.raises(ValueError, match="packing_fraction = 0.9 is out of range"):
        cohesion.mixture([(1e-5, 0.5), (2e-5, 0.5)], packing_fraction=0.9)
    with pytest.raises(ValueError, match="not a packing-fraction model"):
        cohesion.mixture([(1e-5, 0.5), (2e-5, 0.5)], packing_model="furnas")
    with pytest.warns(UserWarning, match="statistically thin"):
        cohesion.pack(200, classes=[(10e-6, 0.5), (80e-6, 0.5)], seed=1)
