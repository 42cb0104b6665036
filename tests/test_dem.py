"""The simulation path, through LAMMPS itself (the dem extra is part of the test extra)."""

import csv
import json
import math
import subprocess
import sys

import numpy as np
import pytest

from roughdisks import dem, validation


@pytest.mark.parametrize("eps", [0.6, 0.95])
@pytest.mark.parametrize("angle", [0.0, 30.0, 60.0])
def test_two_disk_collision_gives_the_asked_restitution_and_no_slip(eps, angle):
    """One collision through LAMMPS (first contact mid-step): head-on, the normal restitution
    within 2 % of the asked value (measured 1.6e-3 relative: a single phase, not the phase
    average the calibration holds; oblique impacts read lower along the initial line of
    centres, which turns during the contact: 1.1 % at 60 degrees); slip ratio B within 0.01
    of the report's 0, and B's post-collision state as A1a-f give it."""
    from roughdisks.references import collision_map

    got = dem.two_disk_collision(dem.calibrated(eps), angle)
    if not angle:
        assert abs(got["epsilon"] / eps - 1) < 0.02
    else:
        assert abs(got["B"]) < 0.01
    phi = math.radians(angle)
    _, _, vBN, vBP, _, wB = collision_map(math.cos(phi), math.sin(phi), 0.0, 0.0, 0.0, 0.0, K=0.5, eps=eps, B=0.0)
    # LAMMPS' time step, not rounding: measured 7.8e-4 (rel 2.0e-3); 10x margin
    assert got["vB"][0] == pytest.approx(float(vBN), rel=0.02, abs=1e-3)
    assert got["wB"] == pytest.approx(float(wB), rel=0.01, abs=1e-3)  # measured 3.9e-5 (rel 1.2e-4)


def test_finite_friction_slides_at_a_steep_impact():
    """mu = 0.3 at 75 degrees: the contact slides (Walton: sticks only while
    tan(angle) <= mu (1 + eps)(1 + 1/K)), so slip remains: B > 0."""
    eps, mu, angle = 0.8, 0.3, 75.0
    assert math.tan(math.radians(angle)) > mu * (1 + eps) * 3
    got = dem.two_disk_collision(dem.calibrated(eps, mu), angle)
    predicted = 1 - mu * (1 + eps) * 3 / math.tan(math.radians(angle))  # slip after / before, sliding
    assert got["B"] == pytest.approx(predicted, abs=0.02)  # measured 9.6e-4


def test_small_sheared_system(tmp_path):
    """About 100 disks, a few strain units: positive stresses, mean spin near -gamma/2,
    a linear velocity profile of slope gamma."""
    s = dem.Settings(0.8, 0.5, disks=100, strain=8.0)
    run = dem.run_seed(s, tmp_path)
    res = dem.reduce_runs(s, [run])
    assert res["N"] == 100
    assert res["T21_star"] > 0 and res["T22_star"] > 0 and res["T21_star_total"] > res["T21_star"]
    assert abs(res["Omega_over_gamma"] + 0.5) < 0.05
    assert abs(res["profile_slope"] - 1) < 0.05 and res["profile_r2"] > 0.9
    assert res["impacts"] > 100 and 0.5 < res["impact_rate"] / res["collision_rate"] < 2
    assert list(tmp_path.iterdir()) == []  # the run's folder is removed


def test_small_sheared_system_new_columns(tmp_path):
    """The kinetic theory's inputs at C = 0.5 (120 disks, 8 strain units; a smoke test, the
    ranges are wide): T11* positive, chi from g(r) within a factor of 2 of Henderson's
    hard-disk value, the rates near Enskog's, psi6 of a liquid of order N^-1/2, a
    correlation in [-1, 1]."""
    s = dem.Settings(0.8, 0.5, disks=120, strain=8.0)
    res = dem.reduce_runs(s, [dem.run_seed(s, tmp_path)], 0.0)
    assert res["T11_star"] > 0 and res["T11_star_total"] > res["T11_star"]
    henderson = (1 - 7 / 16 * 0.5) / (1 - 0.5) ** 2  # 3.125
    assert 0.7 < res["chi_measured"] / henderson < 2 and res["chi_measured_err"] < 0.3 * res["chi_measured"]
    assert 0.5 < res["collision_rate_over_enskog"] < 2 and 0.5 < res["dissipation_over_enskog"] < 2
    assert -1 <= res["spin_velocity_correlation"] <= 1
    assert 0 < res["psi6"] < 0.3
    assert all(isinstance(res[k], float) for k in dem.COLUMNS if k not in ("B", "N", "seeds"))


def test_psi6_of_a_hexagonal_lattice_is_one_and_of_scattered_disks_small():
    """|<psi6>| from the frames: 1 on a perfect hexagonal lattice (every disk has six
    neighbours at multiples of 60 degrees), about N^-1/2 for scattered positions."""
    nx, ny, a = 8, 5, 1.1
    pts = [((i + 0.5 * (j % 2)) * a, j * a * np.sqrt(3) / 2) for j in range(2 * ny) for i in range(nx)]
    x, y = np.array(pts).T
    box = (0.0, nx * a, 0.0, 2 * ny * a * np.sqrt(3) / 2, 0.0)
    frame = np.column_stack([np.arange(len(x)), x, y, np.zeros((len(x), 3))])
    got = dem._impacts([box], [frame], psi6_cutoff=1.25 * a)["psi6"]
    assert got[0] == pytest.approx(1.0, abs=1e-12)
    rng = np.random.default_rng(3)
    frame[:, 1:3] = rng.uniform(0, 1, (len(x), 2)) * [box[1], box[3]]
    assert dem._impacts([box], [frame], psi6_cutoff=1.25 * a)["psi6"][0] < 4 / np.sqrt(len(x))


def test_contact_value_of_a_quadratic_is_exact():
    """chi: the quadratic fit over D < r < D + delta, at r = D, of a g(r) that is a quadratic
    there (and anything below D: the pairs in contact are not counted)."""
    r = (np.arange(300) + 0.5) * dem.RDF_BIN
    g = np.where(r > 1, 4.0 - 30 * (r - 1) + 90 * (r - 1) ** 2, 0.7)
    assert dem.contact_value(r, g) == pytest.approx(4.0, rel=1e-9)


def test_enskog_loss_at_fast_fluctuations_is_the_analytic_value():
    """Fluctuations 100 times the shear's velocity difference across a disk: the mean
    flow drops out, and for an isotropic Maxwellian (T/m = v'^2/2) and Gaussian spins
    (variance w'^2) Enskog's rate is 2 n chi D sqrt(pi T/m) and the loss per disk and unit
    time (1/2) rate <dE>: normal part (m_eff/2)(1 - eps^2) <g_n^2> with the flux-weighted
    <g_n^2> = 2 v'^2, tangential part (m_t/2)(1 - B^2) <g_t^2>, <g_t^2> = v'^2 + w'^2/2
    (sticking contacts, B = 0); mu = 1e-12: no tangential loss.  Monte Carlo of 2e6 pairs:
    measured errors 8e-4 (rate), 2.4e-3 and 2.7e-3 (losses); tolerance 3e-2."""
    v, w, n, chi, eps = 100.0, 80.0, 0.5, 2.0, 0.7
    m_eff, m_t = dem.MASS / 2, dem.MASS / 2 * dem.K / (1 + dem.K)
    rate = 2 * n * chi * np.sqrt(np.pi / 2) * v
    normal = 0.5 * m_eff * (1 - eps**2) * 2 * v**2
    tangential = 0.5 * m_t * (v**2 + w**2 / 2)
    rough = dem.enskog_loss(eps, dem.INFINITE_MU, 0.0, v, w, -0.5, chi, n)
    smooth = dem.enskog_loss(eps, 1e-12, 0.0, v, w, -0.5, chi, n)
    assert rough["rate"] == pytest.approx(rate, rel=3e-2)
    assert rough["loss_rate"] == pytest.approx(0.5 * rate * (normal + tangential), rel=3e-2)
    assert smooth["loss_rate"] == pytest.approx(0.5 * rate * normal, rel=3e-2)


def test_mser5_finds_the_end_of_a_transient():
    rng = np.random.default_rng(1)
    x = np.concatenate([np.linspace(10, 1, 200), np.ones(800)]) + rng.normal(0, 0.1, 1000)
    assert 150 <= dem.mser5(x) <= 260


def test_simulate_cli_errors_are_one_line(tmp_path):
    env = {"ROUGHDISKS_LMP": str(tmp_path / "no-lmp")}
    import os

    for args, needle in ((["--epsilon", "0.8"], "ROUGHDISKS_LMP"), (["--B", "0.5"], "B must be 0"),
                         (["--concentration", "0.95"], "concentration must be in [0.01, 0.85)"),
                         (["--concentration", "1e-6"], "concentration must be in [0.01, 0.85)")):
        done = subprocess.run([sys.executable, "-m", "roughdisks.cli", "simulate", *args, "--no-progress"],
                              capture_output=True, text=True, cwd=tmp_path, env={**os.environ, **env})
        assert done.returncode == 2 and "Traceback" not in done.stderr, done.stderr
        assert len(done.stderr.strip().splitlines()) == 1 and needle in done.stderr


def test_committed_dataset_schema_and_metadata(repo):
    folder = repo / "docs" / "validation"
    rows = list(csv.DictReader((folder / "dem.csv").read_text().splitlines()))
    assert tuple(rows[0]) == dem.COLUMNS
    assert (folder / "dem.csv").read_text() == (repo / "src" / "roughdisks" / "data" / "dem.csv").read_text()
    by_eps = {}
    for r in rows:
        by_eps.setdefault((float(r["epsilon"]), float(r["mu"]) >= dem.INFINITE_MU), []).append(float(r["concentration"]))
    assert len(by_eps[(0.8, True)]) >= 7 and {0.6, 0.7, 0.95} <= {e for e, inf in by_eps if inf}
    assert all(0.65 in by_eps[(e, True)] for e in (0.6, 0.7, 0.8, 0.95))
    assert {float(r["mu"]) for r in rows} >= {0.1, 0.3, 0.5, 1.0}
    assert all(int(r["seeds"]) >= 2 for r in rows)
    meta = json.loads((folder / "dem.json").read_text())
    assert meta["lammps"].startswith("22 Jul 2025") and meta["quick"] is False
    assert {"settings", "dt", "contact_time", "wall_time_s", "calibration", "collisions", "hard_disk",
            "points"} <= set(meta)
    assert {h["change"] for h in meta["hard_disk"]} == set(validation.HARD_DISK)
    # the calibration, per (eps, mu) of the dataset: the flow's restitution (phase mean) is the asked one
    assert {(c["epsilon"], c["mu"]) for c in meta["calibration"]} == {(float(r["epsilon"]), float(r["mu"])) for r in rows}
    assert all(abs(c["epsilon_phase_mean"] - c["epsilon"]) < 1e-5 and c["epsilon_phase_std"] > 0
               for c in meta["calibration"])


def test_figures_are_regenerated_from_the_committed_dataset(repo, tmp_path):
    written = validation.figures(validation.load(repo / "docs" / "validation" / "dem.csv"), tmp_path)
    rows = validation.load(repo / "docs" / "validation" / "dem.csv")
    written += [validation.friction_figure(rows, tmp_path), validation.assumptions_figure(rows, tmp_path)]
    assert sorted(p.name for p in written) == ["assumptions.png", "figure7.png", "fluctuations.png", "friction.png"]
    assert all(p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" for p in written)


def test_assumptions_document_quotes_the_current_dataset(repo):
    """The table of docs/assumptions.md is the one the committed dataset and the derived choices give."""
    doc = (repo / "docs" / "assumptions.md").read_text()
    rows = validation.load(repo / "docs" / "validation" / "dem.csv")
    table = doc.split("assumption table: written", 1)[1].split("-->\n", 1)[1].split("<!-- end of assumption table -->")[0]
    assert table == validation.assumption_table(rows)


def test_validation_document_quotes_the_current_dataset(repo):
    """The ratio table in docs/validation.md is the one the committed dataset gives."""
    doc = (repo / "docs" / "validation.md").read_text()
    rows = validation.load(repo / "docs" / "validation" / "dem.csv")
    table = doc.split("ratio table: written", 1)[1].split("-->\n", 1)[1].split("<!-- end of ratio table -->", 1)[0]
    assert table == validation.ratio_table(rows, "exact")
    flux = doc.split("flux ratio table: written", 1)[1].split("-->\n", 1)[1].split("<!-- end of flux ratio table -->")[0]
    assert flux == validation.ratio_table([r for r in rows if r["mu"] >= 1e6 and r["concentration"] <= 0.7],
                                          "exact_flux")
    walton = doc.split("friction ratio table: written", 1)[1].split("-->\n", 1)[1].split(
        "<!-- end of friction ratio table -->")[0]
    assert walton == validation.ratio_table([r for r in rows if r["mu"] < 1e6], "exact", at_mu=True)
    kinetic = doc.split("kinetic friction ratio table: written", 1)[1].split("-->\n", 1)[1].split(
        "<!-- end of kinetic friction ratio table -->")[0]
    assert kinetic == validation.ratio_table([r for r in rows if r["mu"] < 1e6], "exact_flux_maxwellian", at_mu=True)


def _fake_lmp(tmp_path, monkeypatch, body: str) -> None:
    lmp = tmp_path / "lmp"
    lmp.write_text("#!/bin/sh\n" + body)
    lmp.chmod(0o755)
    monkeypatch.setenv("ROUGHDISKS_LMP", str(lmp))


def test_a_failed_run_says_why_without_an_error_line(tmp_path, monkeypatch):
    """No ERROR line (a crash): the message keeps the last lines and the exit status, not
    the path of a temporary folder already removed."""
    _fake_lmp(tmp_path, monkeypatch, "echo 'Step T21 temp'\necho 'Segmentation fault'\nexit 139\n")
    with pytest.raises(dem.SimulationError, match=r"^LAMMPS failed \(exit status 139\): Step T21 temp \| Segmentation"):
        dem._run_lmp("", tmp_path)


def test_an_interrupted_run_takes_its_child_along(tmp_path, monkeypatch):
    """Ctrl-C (here raised by the progress callback) kills LAMMPS; it survived before until
    its next write to the closed pipe (the fake ignores SIGPIPE, as a LAMMPS deep in a
    long run between outputs would not see one)."""
    import os
    import time

    pid_file = tmp_path / "pid"
    _fake_lmp(tmp_path, monkeypatch, f"trap '' PIPE\necho $$ > {pid_file}\nwhile true; do echo '1 0.5 0.5'; sleep 0.05; done\n")

    def interrupt(step):
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        dem._run_lmp("", tmp_path, progress=interrupt, total_steps=10)
    pid = int(pid_file.read_text())
    for _ in range(100):  # reaped by Popen's exit
        try:
            os.kill(pid, 0)
        except ProcessLookupError:
            break
        time.sleep(0.05)
    else:
        os.kill(pid, 9)
        pytest.fail("LAMMPS outlived the interrupt")


@pytest.mark.skipif(sys.platform != "linux", reason="PR_SET_PDEATHSIG is Linux's")
def test_lammps_does_not_outlive_a_terminated_roughdisks(tmp_path, monkeypatch):
    """SIGTERM (or SIGKILL) of roughdisks skips every clean-up; the child is told by the
    kernel instead.  The stand-in writes nothing, so no SIGPIPE would stop it."""
    import os
    import signal
    import time

    pid_file = tmp_path / "pid"
    _fake_lmp(tmp_path, monkeypatch, f"echo $$ > {pid_file}\nexec sleep 60\n")
    parent = subprocess.Popen([sys.executable, "-c", f"from pathlib import Path\nfrom roughdisks import dem\n"
                               f"dem._run_lmp('', Path({str(tmp_path)!r}))"])
    for _ in range(200):
        if pid_file.exists() and pid_file.read_text().strip():
            break
        time.sleep(0.05)
    child = int(pid_file.read_text())
    parent.send_signal(signal.SIGTERM)
    parent.wait(timeout=10)
    for _ in range(100):
        try:
            os.kill(child, 0)
        except ProcessLookupError:
            return
        time.sleep(0.05)
    os.kill(child, signal.SIGKILL)
    pytest.fail("LAMMPS outlived a SIGTERM of roughdisks")


def test_two_mpi_ranks_agree_with_one_within_the_statistics(tmp_path):
    """`simulate --ranks 2`: LAMMPS's own domain decomposition under mpirun (its log says 2
    procs); the runs part ways at the first rounding difference, so they agree in the
    statistics only: T21*, T22*, v', w' within 5 combined standard errors (measured at 200
    disks and 10 strain units: 1.6, 0.6, 0.8, 0.4)."""
    s = dem.Settings(0.8, 0.5, disks=100, strain=5.0)
    one = dem.reduce_runs(s, [dem.run_seed(s, tmp_path)], 0.0)
    two = dem.reduce_runs(s, [dem.run_seed(s, tmp_path, ranks=2)], 0.0)
    assert (one["ranks"], two["ranks"]) == (1, 2)
    for k in ("T21_star", "T22_star", "v_prime", "w_prime"):
        assert abs(one[k] - two[k]) < 5 * math.hypot(one[f"{k}_err"], two[f"{k}_err"]), k
    assert list(tmp_path.iterdir()) == []


def test_a_silent_lammps_is_stopped_with_a_one_line_error(tmp_path, monkeypatch):
    """A LAMMPS that hangs without a word (here a stand-in that sleeps) is stopped after
    ROUGHDISKS_LMP_TIMEOUT seconds of silence, and the error names it (it waited forever)."""
    import os
    import time

    pid_file = tmp_path / "pid"
    _fake_lmp(tmp_path, monkeypatch, f"echo 'LAMMPS (22 Jul 2025)'\necho $$ > {pid_file}\nexec sleep 60\n")
    monkeypatch.setenv("ROUGHDISKS_LMP_TIMEOUT", "1")
    t0 = time.perf_counter()
    with pytest.raises(dem.SimulationError, match=r"printed nothing for 1 s and was stopped as hung .* "
                                                  r"last output: LAMMPS \(22 Jul 2025\)$") as info:
        dem._run_lmp("", tmp_path)
    assert "\n" not in str(info.value) and str(tmp_path / "lmp") in str(info.value)
    assert time.perf_counter() - t0 < 30
    pid = int(pid_file.read_text())
    with pytest.raises(ProcessLookupError):
        os.kill(pid, 0)
    monkeypatch.setenv("ROUGHDISKS_LMP_TIMEOUT", "-1")
    with pytest.raises(ValueError, match=r"ROUGHDISKS_LMP_TIMEOUT must be a number of seconds in \(0, inf\)"):
        dem._run_lmp("", tmp_path)


def test_pairs_in_the_sheared_box_are_the_nearest_images():
    """The k-d tree's pairs (memory ~ N, so 8000 disks fit) are those of the brute-force
    nearest-image search in the tilted periodic box, with the same vectors."""
    rng = np.random.default_rng(11)
    lx, ly, xy, n = 9.0, 7.0, 3.1, 300
    sy = rng.uniform(0, 1, n)
    x, y = rng.uniform(0, 1, n) * lx + sy * xy, sy * ly
    f = np.column_stack([np.arange(n), x, y, np.zeros((n, 3))])
    i, j, dx, dy = dem._pairs(f, (0.0, lx, 0.0, ly, xy), 1.3)
    got = {(a, b): (u, v) for a, b, u, v in zip(i, j, dx, dy)}
    ddy = y[:, None] - y[None, :]
    shift = np.round(ddy / ly)
    ddy -= shift * ly
    ddx = x[:, None] - x[None, :] - shift * xy
    ddx -= np.round(ddx / lx) * lx
    a, b = np.nonzero((ddx**2 + ddy**2 < 1.3**2) & ~np.eye(n, dtype=bool))
    assert set(got) == set(zip(a.tolist(), b.tolist())) and len(got) > 100
    assert all(np.allclose(got[p], (ddx[p], ddy[p]), atol=1e-12) for p in got)
