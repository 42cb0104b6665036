"""`roughdisks validate`: what it writes (only --out), the explicit install step, the
calibration of the contact law, resuming and the Dask engines, all through LAMMPS itself."""

import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from roughdisks import dem, validation

from tests.helpers import cli, one_line_error

TINY = tuple(dem.Settings(0.8, c, disks=40, strain=4.0) for c in (0.3, 0.6))


def tree(folder: Path) -> dict:
    return {str(p.relative_to(folder)): (p.stat().st_ino, p.stat().st_mtime_ns, p.read_bytes() if p.is_file() else b"")
            for p in sorted(folder.rglob("*"))}


# --------------------------------------------------------------------------- nothing but --out

def test_quick_refuses_a_folder_holding_the_full_dataset(repo, tmp_path):
    """`validate --quick` into the committed dataset (here a copy) is refused before any
    simulation, every file left as it was (it replaced the dataset with a 2-point run)."""
    folder = tmp_path / "validation"
    shutil.copytree(repo / "docs" / "validation", folder)
    before = tree(folder)
    one_line_error(cli("validate", "--quick", "--out", str(folder), cwd=tmp_path), "holds a full dataset")
    assert tree(folder) == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["validation"]


def test_validate_needs_an_out_folder(tmp_path):
    """No default folder: `validate` in a checkout wrote into ./docs/validation."""
    one_line_error(cli("validate", "--quick", cwd=tmp_path), "--out")
    assert list(tmp_path.iterdir()) == []


def test_a_full_run_writes_only_its_out_folder(repo, tmp_path, monkeypatch):
    """A full (not --quick) run, here of a tiny plan, writes its --out and nothing else:
    neither the package's dem.csv (which it rewrote) nor the committed dataset."""
    monkeypatch.setattr(validation, "jobs", lambda quick=False: ([(TINY[0], 1)], []))
    monkeypatch.setattr(validation, "collision_table", lambda *a, **k: [])
    package, docs = tree(validation.installed_data().parent), tree(repo / "docs" / "validation")
    out = tmp_path / "elsewhere"
    validation.run(out, progress=lambda m: None)
    assert {"dem.csv", "dem.json", "points", "figure7.png"} <= {p.name for p in out.iterdir()}
    assert json.loads((out / "dem.json").read_text())["quick"] is False
    assert tree(validation.installed_data().parent) == package
    assert tree(repo / "docs" / "validation") == docs


def test_install_data_is_the_explicit_step(tmp_path, monkeypatch):
    """`--install-data` copies a full dataset's dem.csv into the package, whole; a quick
    run's, one with other columns, or a folder without a dataset, is refused in one line."""
    full = tmp_path / "full"
    full.mkdir()
    (full / "dem.csv").write_text(",".join(dem.COLUMNS) + "\n" + ",".join(["1"] * len(dem.COLUMNS)) + "\n")
    (full / "dem.json").write_text(json.dumps({"quick": False, "points": []}))
    target = tmp_path / "package" / "dem.csv"
    target.parent.mkdir()
    target.write_text("old\n")
    monkeypatch.setattr(validation, "installed_data", lambda: target)
    assert validation.install_data(full) == target
    assert target.read_text() == (full / "dem.csv").read_text()
    quick = tmp_path / "quick"
    shutil.copytree(full, quick)
    meta = json.loads((quick / "dem.json").read_text())
    (quick / "dem.json").write_text(json.dumps({**meta, "quick": True}))
    with pytest.raises(ValueError, match="--quick run's dataset"):
        validation.install_data(quick)
    (full / "dem.csv").write_text("epsilon,concentration\n0.8,0.5\n")
    with pytest.raises(ValueError, match="does not have the columns"):
        validation.install_data(full)
    package = tree(Path(dem.__file__).parent / "data")
    one_line_error(cli("validate", "--install-data", "--out", str(quick), cwd=tmp_path), "is not installed")
    one_line_error(cli("validate", "--install-data", "--out", str(tmp_path / "none"), cwd=tmp_path),
                   "holds no dataset")
    assert tree(Path(dem.__file__).parent / "data") == package


# --------------------------------------------------------------------------- the calibration

@pytest.mark.parametrize("eps, mu", [(0.6, dem.INFINITE_MU), (0.95, dem.INFINITE_MU), (0.8, 0.3)])
def test_calibrated_restitution_is_right_over_random_phases_of_first_contact(eps, mu):
    """What a flow sees: head-on collisions whose first contact falls at random phases of a
    time step (200 pairs, an independent draw, not the calibration's grid) average to the
    asked restitution within 1e-3 (measured: 3e-5 at 0.8; the mean's standard error
    1.2e-4).  The calibration on one collision begun at a step boundary gave 0.5905,
    0.6914, 0.7934, 0.9480 for 0.6, 0.7, 0.8, 0.95."""
    phases = np.random.default_rng(7).uniform(0, 1, 200)
    got = dem.collisions(dem.calibrated(eps, mu), 0.0, phases)["epsilon"]
    assert abs(got.mean() - eps) < 1e-3
    assert got.std() < 0.01  # the phase artefact itself: a spread of about 0.0024


def test_collisions_refuse_a_phase_outside_one_step():
    with pytest.raises(ValueError, match=r"phases must be in \[0, 1\)"):
        dem.collisions(dem.Contact(0.8), 0.0, [1.0])


# --------------------------------------------------------------------------- resume and engines

def test_a_rerun_computes_only_the_missing_points(tmp_path, monkeypatch):
    """Each finished point is kept in out/points/ at once; a rerun computes only what is
    missing there, and the dataset is the same."""
    monkeypatch.setattr(validation, "QUICK", TINY)
    out = tmp_path / "out"
    validation.run(out, progress=lambda m: None, quick=True)  # (the quick collision table: 4 runs, for real)
    meta = json.loads((out / "dem.json").read_text())
    assert {(c["epsilon"], c["angle_deg"]) for c in meta["collisions"]} == {(0.8, 0.0), (0.8, 45.0)}
    assert [c["epsilon"] for c in meta["calibration"]] == [0.8]
    first = (out / "dem.csv").read_text()
    kept, gone = sorted((out / "points").iterdir())
    kept_id = kept.stat().st_ino
    gone.unlink()
    ran = []
    real = validation._point
    monkeypatch.setattr(validation, "_point", lambda s, n, f=None: ran.append(s) or real(s, n, f))
    messages = []
    validation.run(out, progress=messages.append, quick=True)
    assert ran == [TINY[1]] and "1 kept" in messages[0]
    assert kept.stat().st_ino == kept_id and gone.exists()
    assert (out / "dem.csv").read_text() == first


def test_dask_workers_give_the_serial_results(tmp_path):
    """Two state points on a Dask LocalCluster of 2 processes and on a scheduler with two
    workers started here on 127.0.0.1: the same results as in this process (LAMMPS is
    deterministic for the same seed)."""
    tasks = [(s, 1) for s in TINY]
    serial = validation.compute(tasks)
    local = validation.compute(tasks, workers=2, scratch=tmp_path)
    port = _free_port()
    env = {**os.environ, "TMPDIR": str(tmp_path)}
    procs = [subprocess.Popen([str(Path(sys.executable).parent / "dask"), "scheduler", "--host", "127.0.0.1",
                               "--port", str(port), "--dashboard-address", ":0"], env=env,
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)]
    try:
        for _ in range(2):
            procs.append(subprocess.Popen([str(Path(sys.executable).parent / "dask"), "worker",
                                           f"tcp://127.0.0.1:{port}", "--nthreads", "1", "--nworkers", "1",
                                           "--no-dashboard", "--local-directory", str(tmp_path)], env=env,
                                          stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        from distributed import Client

        with Client(f"tcp://127.0.0.1:{port}", timeout="60s") as client:
            client.wait_for_workers(2, timeout=120)
            assert len(client.scheduler_info()["workers"]) == 2
        remote = validation.compute(tasks, scheduler=f"tcp://127.0.0.1:{port}")
    finally:
        for p in procs[::-1]:
            p.terminate()
        for p in procs:
            p.wait(timeout=60)
    for a, b, c in zip(serial, local, remote):
        same = {k for k in a if k != "wall_time_s"}
        assert {k: a[k] for k in same} == {k: b[k] for k in same} == {k: c[k] for k in same}


def _free_port() -> int:
    import socket

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _descendants(pid: int) -> set:
    children = {}
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        children.setdefault(int(fields[1]), []).append(int(stat.parent.name))
    found, todo = set(), [pid]
    while todo:
        for c in children.get(todo.pop(), []):
            if c not in found:
                found.add(c)
                todo.append(c)
    return found


def _alive(pid: int) -> bool:
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


@pytest.mark.skipif(sys.platform != "linux", reason="reads /proc")
@pytest.mark.parametrize("workers", ["1", "2"])
def test_sigterm_of_validate_takes_its_workers_lammps_and_temporary_folders(tmp_path, workers):
    """SIGTERM of `validate` while LAMMPS runs (in the process, or on 2 Dask workers): no
    process it started survives it and no temporary folder is left (its pool workers and
    their LAMMPS runs outlived it before)."""
    tmp = tmp_path / "tmp"
    tmp.mkdir()
    proc = subprocess.Popen([sys.executable, "-m", "roughdisks.cli", "validate", "--quick", "--out",
                             str(tmp_path / "out"), "--workers", workers], cwd=tmp_path,
                            env={**os.environ, "TMPDIR": str(tmp)}, stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE, text=True)
    seen = set()
    deadline = time.time() + 300
    while time.time() < deadline:
        seen |= _descendants(proc.pid)
        lmps = [p for p in seen if _alive(p) and "lmp" in Path(f"/proc/{p}/cmdline").read_bytes().decode(errors="replace")]
        if len(lmps) >= int(workers):
            break
        time.sleep(0.2)
    else:
        proc.kill()
        proc.communicate()
        pytest.fail("LAMMPS never started")
    time.sleep(0.5)
    seen |= _descendants(proc.pid)
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 2 and "interrupted" in err, err
    deadline = time.time() + 60
    while time.time() < deadline and any(_alive(p) for p in seen):
        time.sleep(0.2)
    survivors = [p for p in seen if _alive(p)]
    for p in survivors:
        os.kill(p, signal.SIGKILL)
    assert survivors == []
    assert list(tmp.iterdir()) == []


# --------------------------------------------------------------------------- the document quotes the dataset

def _quoted(doc: str, name: str) -> str:
    return doc.split(f"<!-- {name} table: written", 1)[1].split("-->\n", 1)[1].split(f"<!-- end of {name} table -->")[0]


@pytest.mark.parametrize("name, source", [("calibration", "json"), ("collision", "json"), ("hard-disk", "json"),
                                          ("statistics", "json"), ("inputs", "csv")])
def test_validation_document_quotes_the_current_metadata(repo, name, source):
    """The tables of docs/validation.md drawn from dem.json and the kinetic-theory columns are
    the ones the committed dataset gives."""
    from roughdisks import validation_tables

    folder = repo / "docs" / "validation"
    data = json.loads((folder / "dem.json").read_text()) if source == "json" else validation.load(folder / "dem.csv")
    table = getattr(validation_tables, name.replace("-", "_") + "_table")(data)
    assert _quoted((repo / "docs" / "validation.md").read_text(), name) == table
