"""The command line: output, JSON, one-line errors with exit status 2."""

import json
import subprocess
import sys

import pytest


def run(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "roughdisks.cli", *args],
                          capture_output=True, text=True, cwd=cwd)


def test_evaluate_json_matches_api(tmp_path):
    from roughdisks import evaluate

    out = run("evaluate", "--model", "paper", "--epsilon", "0.8", "--concentration", "0.5", "--json", cwd=tmp_path)
    assert out.returncode == 0, out.stderr
    data = json.loads(out.stdout)
    assert data["T21_star"] == float(evaluate(0.8, 0.5).T21_star)
    assert set(data) >= {"v_prime", "w_prime", "R", "T21_star", "T22_star", "Tr_over_Tt"}


@pytest.mark.parametrize("args,needle", [
    (["evaluate", "--epsilon", "1.5"], "epsilon must be in [0, 1]"),
    (["evaluate", "--concentration", "0.95"], "concentration must be in (0, 0.906)"),
    (["evaluate", "--model", "nope"], "model must be one of paper"),
    (["evaluate", "--epsilon", "abc"], "invalid float value: 'abc'"),
    (["coefficients", "--model", "nope"], "model must be one of paper"),
    (["frobnicate"], "invalid choice"),
    # issue 28: each of these was a traceback
    (["evaluate", "--model", "exact_flux_maxwellian", "--spins", "mean"], "model 'exact_flux_maxwellian' fixes spins='fluctuating'"),
    (["evaluate", "--model", "exact", "--mu", "1e-7"], "mu must be 0 or in [1e-06, inf]; got 1e-07"),
    (["simulate", "--epsilon", "1"], "epsilon must be in (0, 1) (at 1 the contact has no damping"),
])
def test_errors_are_one_line_exit_2(args, needle, tmp_path):
    out = run(*args, cwd=tmp_path)
    assert out.returncode == 2
    assert "Traceback" not in out.stderr
    assert len(out.stderr.strip().splitlines()) == 1
    assert needle in out.stderr


def test_coefficients_table_and_json(tmp_path):
    text = run("coefficients", cwd=tmp_path)
    assert text.returncode == 0
    assert "34/den/eps0" in text.stdout and "not reproduced" in text.stdout
    rows = json.loads(run("coefficients", "--model", "paper", "--json", cwd=tmp_path).stdout)
    assert {r["key"] for r in rows} >= {"23/Dgamma/eps1", "38/const/eps0"}


def test_derive_check_passes_in_the_checkout(repo, rendered):
    out = run("derive", "--check", cwd=repo)
    assert out.returncode == 0, out.stdout + out.stderr
    assert "up to date" in out.stdout


def test_ci_runs_the_readme_commands(repo):
    readme = (repo / "README.md").read_text().split("```sh\n", 1)[1].split("```", 1)[0].splitlines()
    assert len(readme) == 2 and readme[0].startswith("pip install . && roughdisks ")
    assert readme[1] in (repo / ".ci" / "run").read_text()


def test_closed_stdout_is_one_line_exit_2(tmp_path):
    """`roughdisks evaluate >&-`: sys.stdout is None (an AttributeError before)."""
    out = subprocess.run([sys.executable, "-m", "roughdisks.cli", "evaluate"], stdout=subprocess.DEVNULL,
                         stderr=subprocess.PIPE, text=True, cwd=tmp_path,
                         preexec_fn=lambda: __import__("os").close(1))
    assert out.returncode == 2
    assert out.stderr == "roughdisks: error: standard output is closed\n"


def test_json_is_strict(tmp_path):
    """NaN (w' at mu = 0: no torque) is null, never a bare NaN (json.loads would accept
    that; a strict parser does not); --model exact_flux_maxwellian --rate enskog runs (a KeyError
    before)."""
    out = run("evaluate", "--model", "exact", "--mu", "0", "--json", cwd=tmp_path)
    assert out.returncode == 0, out.stderr
    assert "NaN" not in out.stdout
    assert json.loads(out.stdout)["w_prime"] is None
    out = run("evaluate", "--model", "exact_flux_maxwellian", "--rate", "enskog", "--json", cwd=tmp_path)
    assert out.returncode == 0, out.stderr
    assert json.loads(out.stdout)["T21_star"] > 0


def test_json_text_writes_null_for_nan_and_infinities():
    import math

    import numpy as np

    from roughdisks.files import json_text

    doc = {"a": [1.5, math.nan, (np.float64(math.inf), -math.inf)], "b": {"c": np.float64("nan")}, "d": "NaN"}
    assert json.loads(json_text(doc)) == {"a": [1.5, None, [None, None]], "b": {"c": None}, "d": "NaN"}


def test_version(tmp_path, repo):
    import tomllib

    from roughdisks import __version__

    out = run("--version", cwd=tmp_path)
    assert (out.returncode, out.stdout) == (0, f"roughdisks {__version__}\n")
    assert tomllib.loads((repo / "pyproject.toml").read_text())["project"]["version"] == __version__


def test_packaging_has_what_setuptools_no_longer_warns_about(repo):
    """A current setuptools (84.2.1 with pip 26.3.1, run once in a fresh venv: `pip install -v .`
    printed no deprecation warning) warned that `project.license` as a table is deprecated and
    that `roughdisks.data` ships files but is absent from `packages`: every folder that ships a
    file is a listed package."""
    import tomllib

    conf = tomllib.loads((repo / "pyproject.toml").read_text())
    assert isinstance(conf["project"]["license"], str)  # an SPDX expression (PEP 639)
    setup = conf["tool"]["setuptools"]
    dirs = {name: repo / setup["package-dir"].get(name, "src/" + name.replace(".", "/"))
            for name in setup["packages"]}
    for name in list(dirs):
        for sub in dirs[name].iterdir():
            ships = sub.is_dir() and (any(sub.glob("*.py")) or name + "." + sub.name in setup["package-data"]
                                      or any(p.startswith(sub.name + "/") for p in setup["package-data"].get(name, ())))
            if ships and sub.name != "__pycache__":
                assert name + "." + sub.name in setup["packages"], sub


def test_simulate_json_is_strict(monkeypatch, capsys):
    """A NaN from LAMMPS (here a stand-in result) is null in `simulate --json`."""
    import math

    from roughdisks import dem
    from roughdisks.cli import main

    monkeypatch.setattr(dem, "simulate", lambda settings, seeds, progress_bar, ranks: {k: math.nan for k in dem.COLUMNS})
    assert main(["simulate", "--json", "--no-progress"]) == 0
    text = capsys.readouterr().out
    got = json.loads(text)
    assert "NaN" not in text and got.pop("ranks") == 1 and set(got.values()) == {None}


def test_simulate_json_writes_infinite_friction_as_evaluate_does(monkeypatch, capsys):
    """mu = inf is "inf" in `simulate --json` as in `evaluate --json` (it was 1000000.0, the
    number that stands for it inside the simulation and in dem.csv)."""
    from roughdisks import dem
    from roughdisks.cli import main

    monkeypatch.setattr(dem, "simulate", lambda settings, seeds, progress_bar, ranks: {
        **{k: 1.0 for k in dem.COLUMNS}, "mu": settings.mu, "ranks": ranks})
    assert main(["simulate", "--json", "--no-progress"]) == 0
    got = json.loads(capsys.readouterr().out)
    assert main(["evaluate", "--json"]) == 0
    assert got["mu"] == json.loads(capsys.readouterr().out)["mu"] == "inf" and got["ranks"] == 1
    assert main(["simulate", "--json", "--no-progress", "--mu", "0.3"]) == 0
    assert json.loads(capsys.readouterr().out)["mu"] == 0.3


def test_evaluate_echoes_the_closure_choices_it_used(tmp_path):
    out = run("evaluate", "--model", "exact_flux_maxwellian", "--rate", "enskog", "--json", cwd=tmp_path)
    assert out.returncode == 0, out.stderr
    got = json.loads(out.stdout)
    assert {k: got[k] for k in ("weighting", "distribution", "spins", "rate")} == {
        "weighting": "flux", "distribution": "maxwellian", "spins": "fluctuating", "rate": "enskog"}
    text = run("evaluate", cwd=tmp_path).stdout.splitlines()[0]
    assert text.endswith("weighting uniform, distribution constant, spins mean, rate free_path"), text


def test_a_scene_file_writes_into_the_current_folder_and_help_says_where(tmp_path, repo):
    """`roughdisks run scenes/ice_floes.toml` wrote into scenes/ (output.dir was relative to the
    scene file) and `run --help` did not say where output goes."""
    before = sorted(p.name for p in (repo / "scenes").iterdir())
    out = run("run", str(repo / "scenes" / "ice_floes.toml"), "--no-progress", cwd=tmp_path)
    assert out.returncode == 0, out.stderr
    assert sorted(p.name for p in (tmp_path / "roughdisks-ice_floes").iterdir()) == [
        ".roughdisks-output", "results.csv", "results.json", "stresses.png"]
    assert sorted(p.name for p in (repo / "scenes").iterdir()) == before
    text = " ".join(run("run", "--help", cwd=tmp_path).stdout.split())
    assert "relative to the current folder, else ./roughdisks-<scene file name without .toml>/" in text


def test_json_convention_for_infinity_is_documented_and_kept(tmp_path):
    """mu = inf is the string "inf" in evaluate --json and in a scene's results.json (strict
    JSON has no infinity), NaN outputs null; the --json help says so (it said nothing)."""
    text = " ".join(run("evaluate", "--help", cwd=tmp_path).stdout.split())
    assert 'an output that is NaN or infinite is null; an infinite input, mu = inf, is the string "inf"' in text
    got = json.loads(run("evaluate", "--model", "exact", "--json", cwd=tmp_path).stdout)
    assert (got["mu"], got["B"], got["K"]) == ("inf", 0.0, 0.5) and float(got["mu"]) == float("inf")
