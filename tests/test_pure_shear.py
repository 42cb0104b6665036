"""Planar pure shear in LAMMPS (roughdisks.pure_shear) against the rheology: one real, short
run through `validate --pure-shear`'s own code, and the table docs/rheology.md quotes."""

import math

import numpy as np
import pytest

from roughdisks import pure_shear, validation

from tests.helpers import cli, one_line_error

#: 200 disks at C = 0.5, a box 9.3 D thin: Hencky strain 1.28, of which 0.78 is kept (a few seconds)
TINY = pure_shear.PureShear(0.8, 0.5, disks=200, aspect=3.0)


def test_a_short_pure_shear_run_is_coaxial_and_near_the_rheology(tmp_path):
    """The driver's one real run (one seed): the box keeps its area and stretches as exp(r t)
    (fix deform trate; erate's 1 + r t would lose area as 1 - (r t)^2); the stress is coaxial
    with the strain rate (sigma_xy ~ 0) and sigma_xx - sigma_yy > 0, as the rheology says (the
    compressed direction y carries the larger pressure); the normal stress difference, the
    pressure and v' are within a factor 1.3 of the rheology's (three seeds of this tiny run
    measured 0.97-1.03, 0.96-1.01 and 0.97-0.99); and the dataset's files are written, and
    resumed without rerunning."""
    out = tmp_path / "out"
    written = pure_shear.run(out, progress=lambda m: None, points=[TINY], seeds=1)
    assert sorted(p.name for p in written) == ["pure_shear.csv", "pure_shear.json"]
    assert sorted(p.name for p in out.iterdir()) == [".roughdisks-output", "points", "pure_shear.csv",
                                                     "pure_shear.json"]
    rows = pure_shear.load(out / "pure_shear.csv")
    (row,) = rows
    assert tuple(row) == pure_shear.COLUMNS and row["N"] == 200 and row["seeds"] == 1
    assert row["strain"] == pytest.approx(math.log(TINY.box_aspect), rel=1e-5) and row["steady_strain"] > 0.5

    run = pure_shear.run_seed(TINY, tmp_path)
    s = run["rows"]
    area = s[:, 9] * s[:, 10]
    assert np.ptp(area) / area[0] < 1e-4  # measured 1.2e-5 (lengths averaged over a row)
    assert math.log(s[-1, 9] / s[0, 9]) == pytest.approx(s[-1, 0] - s[0, 0], rel=1e-4)
    assert [p.name for p in tmp_path.iterdir()] == ["out"]  # the run's folder is removed

    assert row["sigma_diff_star"] > 0
    assert abs(row["sigma_xy_star"]) < 0.1 * row["sigma_diff_star"]  # measured <= 0.033
    assert abs(row["mean_spin"]) < 0.5  # measured |Omega/r| <= 0.16
    for name, (sim, theory) in pure_shear.pure_shear_ratios(rows).items():
        if name not in ("w_prime", "pressure_output"):
            assert 1 / 1.3 < sim[0] / theory[0] < 1.3, name

    before = {p.name: p.stat().st_mtime_ns for p in (out / "points").iterdir()}
    pure_shear.run(out, progress=lambda m: None, points=[TINY], seeds=1)
    assert {p.name: p.stat().st_mtime_ns for p in (out / "points").iterdir()} == before
    assert pure_shear.load(out / "pure_shear.csv") == rows


def test_bad_settings_are_one_line_errors(tmp_path):
    with pytest.raises(ValueError, match=r"^aspect must leave the box at least 8 D thick"):
        pure_shear.PureShear(0.8, 0.5, disks=200, aspect=8.0)
    with pytest.raises(ValueError, match=r"^aspect must be in \(1.5, inf\)"):
        pure_shear.PureShear(0.8, 0.5, aspect=1.0)
    with pytest.raises(ValueError, match=r"^concentration must be in"):
        pure_shear.PureShear(0.8, 0.9)
    one_line_error(cli("validate", "--pure-shear", "--out", str(tmp_path / "x"), "--workers", "2"),
                   "--pure-shear runs in this process")
    assert not (tmp_path / "x").exists()


def test_rheology_document_quotes_the_current_pure_shear_dataset(repo):
    """The pure-shear table of docs/rheology.md is what the committed datasets and the rheology give."""
    doc = (repo / "docs" / "rheology.md").read_text(encoding="utf-8")
    rows = pure_shear.load(repo / "docs" / "validation" / "pure_shear.csv")
    shear = validation.load(repo / "docs" / "validation" / "dem.csv")
    table = doc.split("pure shear table: written", 1)[1].split("-->\n", 1)[1].split(
        "<!-- end of pure shear table -->", 1)[0]
    assert table == pure_shear.table(rows, shear)


def test_coherent_fraction_of_uncorrelated_disks_is_zero_and_of_a_wave_its_energy_share():
    """coherent_fraction against analytic values: 5000 disks scattered uniformly with
    Gaussian fluctuations about the affine field carry no coherent part (measured |f| <= 0.0044);
    adding a shear wave sin(2 pi y / 50) along x (energy 1/2 against 2 of the Gaussian) gives
    its share 0.2 times the cells' smoothing sinc^2(pi h / 50), h the cells' height (measured
    within 0.002)."""
    rng = np.random.default_rng(1)
    n, box = 5000, (0.0, 100.0, 0.0, 50.0, 0.0)
    f = np.column_stack([np.arange(n), rng.uniform(0, 100, n), rng.uniform(0, 50, n), rng.normal(size=n),
                         rng.normal(size=n), np.zeros(n)])
    f[:, 3] += pure_shear.RATE * (f[:, 1] - 50)
    f[:, 4] -= pure_shear.RATE * (f[:, 2] - 25)
    for cell in (3.0, 6.0):
        assert abs(pure_shear.coherent_fraction(box, f, cell)) < 0.05
    f[:, 3] += np.sin(2 * np.pi * f[:, 2] / 50)
    for cell in (3.0, 6.0):
        h = 50 / (50 // cell)
        expected = 0.2 * np.sinc(h / 50) ** 2  # np.sinc(x) = sin(pi x) / (pi x)
        assert pure_shear.coherent_fraction(box, f, cell) == pytest.approx(expected, abs=0.03)
