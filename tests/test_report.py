"""`roughdisks report --quick`: both files written, every model and reference present."""

import os
import re
import stat
import subprocess
import sys

import numpy as np

from roughdisks import report


def test_quick_report_writes_table_and_plot(tmp_path):
    out = tmp_path / "rep"
    done = subprocess.run([sys.executable, "-m", "roughdisks.cli", "report", "--quick", "--out", str(out)],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert sorted(p.name for p in out.iterdir()) == [".roughdisks-output", "report.md", "speed_vs_error.png"]
    md = (out / "report.md").read_text()
    import roughdisks.generated

    for name in (*roughdisks.generated.LADDER, "printed"):
        assert f"| `{name}` | T22_star |" in md
    assert "## Other closure choices" in md and "| `exact_flux` |" in md
    assert "## Friction: Walton's law at run time" in md and "10 distinct (ε, μ)" in md
    assert "## Closure choices" in md and "| `model=\"exact_flux_maxwellian\"` |" in md
    assert "| `monte_carlo_1e3` |" in md and "Pareto" in md and "Machine:" in md
    # issue 28: quick sizes make the targets' ratios meaningless (3.92e+04 against <= 3): not judged;
    # counts read as numbers ("6e+01 points sharing 100 values of ε" before: 60 points cannot share 100)
    targets = md.split("## Targets", 1)[1].split("\n## ", 1)[0]
    assert "Not judged: at --quick sizes" in targets and "| met |" in targets
    rows = [line for line in targets.splitlines() if line.startswith("| ") and "≤" in line]
    assert rows and all(line.endswith("| not judged |") for line in rows), rows
    n = report.QUICK.friction_points
    assert f"{n} points sharing {n} values of ε" in md and not re.search(r"e[+-]\d+ points", md)
    assert (out / "speed_vs_error.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    umask = os.umask(0)
    os.umask(umask)
    assert {stat.S_IMODE(p.stat().st_mode) for p in out.iterdir()} == {0o666 & ~umask}  # not mkstemp's 0600


def test_pareto_front_marks_non_dominated_rows():
    rows = [report.Row("a", "rung", {"evaluate": 1.0}, {}, {"x": (1e-3, 0, (0, 0))}),
            report.Row("b", "rung", {"evaluate": 2.0}, {}, {"x": (1e-6, 0, (0, 0))}),
            report.Row("c", "rung", {"evaluate": 3.0}, {}, {"x": (1e-3, 0, (0, 0))})]
    report.mark_pareto(rows)
    assert [r.pareto for r in rows] == [True, True, False]


def test_monte_carlo_reference_converges_like_one_over_sqrt_n():
    """The Monte Carlo route's rms error over seeds falls about 10x per 100x
    collisions (between 5x and 20x; a biased or mis-weighted sampler stalls,
    one that ignores n does not fall at all)."""
    from roughdisks import evaluate, references

    exact = float(evaluate(0.8, 0.5, model="exact").T21_star)

    def rms_error(n):
        errs = [references.outputs(lambda R, e: references.monte_carlo(R, e, n, seed=s)[0], 0.8)["T21_star"]
                / exact - 1 for s in range(8)]
        return float(np.sqrt(np.mean(np.square(errs))))

    small, big = rms_error(10**3), rms_error(10**5)
    assert 5 < small / big < 20, (small, big)


def test_targets_without_numba_skip_its_rows_with_a_note(monkeypatch):
    """A base install (no numba extra): `report --quick` exited 2 (backend="numba" needs numba);
    now the numba rows are skipped, and the table says why."""
    import sys

    monkeypatch.setitem(sys.modules, "numba", None)  # import numba: ImportError
    s = report.Settings(points=2000, repeats=1, scalar_calls=5, judged=False)
    tg = report.targets(s, np.random.default_rng(0))
    assert [k for k in tg if k.startswith("numba")] == [report.NO_NUMBA] and tg[report.NO_NUMBA] == (None, None)
    assert "exact / paper (vectorised)" in tg
    md = report.render_markdown([], tg, {}, s)
    assert f"| {report.NO_NUMBA} |  |  |  |" in md
