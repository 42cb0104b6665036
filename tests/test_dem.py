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
    """One collision through LAMMPS: normal restitution within 1 % of the asked value,
    slip ratio B within 0.01 of the report's 0, and B's post-collision state as A1a-f give it."""
    from roughdisks.references import collision_map

    got = dem.two_disk_collision(dem.calibrated(eps), angle)
    assert abs(got["epsilon"] / eps - 1) < 0.01
    if angle:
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


def test_mser5_finds_the_end_of_a_transient():
    rng = np.random.default_rng(1)
    x = np.concatenate([np.linspace(10, 1, 200), np.ones(800)]) + rng.normal(0, 0.1, 1000)
    assert 150 <= dem.mser5(x) <= 260


def test_simulate_cli_errors_are_one_line(tmp_path):
    env = {"ROUGHDISKS_LMP": str(tmp_path / "no-lmp")}
    import os

    for args, needle in ((["--epsilon", "0.8"], "ROUGHDISKS_LMP"), (["--B", "0.5"], "B must be 0"),
                         (["--concentration", "0.95"], "concentration must be in (0, 0.85)")):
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
    assert len(by_eps[(0.8, True)]) >= 7 and {0.6, 0.95} <= {e for e, inf in by_eps if inf}
    assert {float(r["mu"]) for r in rows} >= {0.1, 0.3, 0.5, 1.0}
    assert all(int(r["seeds"]) >= 2 for r in rows)
    meta = json.loads((folder / "dem.json").read_text())
    assert meta["lammps"].startswith("22 Jul 2025")
    assert {"settings", "dt", "contact_time", "wall_time_s", "collisions", "hard_disk", "points"} <= set(meta)
    assert {h["change"] for h in meta["hard_disk"]} == set(validation.HARD_DISK)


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
