"""Code generation: compare-or-update against generated/, determinism, atomicity."""

import os
import subprocess
import sys

import pytest

import roughdisks.generated
from roughdisks import derivation
from roughdisks.derivation.config import PAPER
from roughdisks.derivation.inputs import code_hash, inputs_hash


def test_generated_is_up_to_date(repo, rendered):
    """Regenerate from scratch (empty cache) and compare with the committed files."""
    diff = derivation.diff_files(rendered, repo / "generated")
    assert diff == "", "generated/ is stale; run `roughdisks derive`:\n" + diff


def test_installed_generated_matches_repository(repo):
    installed = os.path.dirname(roughdisks.generated.__file__)
    for name in ("paper.py", "exact.py", "__init__.py", "ladder_errors.json"):
        with open(os.path.join(installed, name), encoding="utf-8") as fh:
            assert fh.read() == (repo / "generated" / name).read_text(), name


def test_banner_names_command_sympy_and_inputs_hash():
    import sympy

    text = derivation.render_model(derivation.derive(PAPER))
    head = text.split('"""')[0]
    assert "DO NOT EDIT" in head and "roughdisks derive" in head
    assert f"SymPy {sympy.__version__}" in head
    assert inputs_hash(PAPER) in head
    assert "Operation count" in head


def test_the_inputs_hash_ignores_comments_and_docstrings(tmp_path, repo):
    """The banners' inputs hash reads the derivation as code: a comment, a docstring or
    blank lines edited in a copy of derivation/ leave it alone (was: every banner of
    generated/ rewritten), a changed number does not."""
    import shutil

    for path in (repo / "derivation").glob("*.py"):
        shutil.copy(path, tmp_path / path.name)
    before = code_hash(tmp_path)
    assert before == code_hash(repo / "derivation")
    closure = tmp_path / "closure.py"
    text = closure.read_text()
    closure.write_text(text.replace('"""', '"""An edited docstring.\n\n', 1).replace("\ndef ", "\n# a comment\n\n\ndef ", 1))
    assert closure.read_text() != text and code_hash(tmp_path) == before
    model = tmp_path / "model.py"
    model.write_text(model.read_text().replace("CHEBYSHEV_TOL = 1e-16", "CHEBYSHEV_TOL = 1e-15"))
    assert code_hash(tmp_path) != before


def test_bytes_do_not_depend_on_hash_seed(tmp_path, repo):
    """A cold derivation under a fixed hash seed; this session's own (random
    seed) derivation is compared with the same files by test_generated_is_up_to_date."""
    env = {**os.environ, "PYTHONHASHSEED": "12345", "ROUGHDISKS_CACHE_DIR": "off"}
    out = tmp_path / "gen"
    subprocess.run([sys.executable, "-m", "roughdisks.cli", "derive", "--out", str(out)],
                   check=True, env=env, capture_output=True, cwd=tmp_path)
    for name in sorted(p.name for p in (repo / "generated").glob("*.*")):
        assert (out / name).read_bytes() == (repo / "generated" / name).read_bytes()


def test_check_reports_a_stale_folder_with_a_diff(tmp_path, rendered):
    out = tmp_path / "gen"
    derivation.write_files(rendered, out)
    ok = subprocess.run([sys.executable, "-m", "roughdisks.cli", "derive", "--check", "--out", str(out)],
                        capture_output=True, text=True, cwd=tmp_path)
    assert ok.returncode == 0, ok.stderr
    paper = out / "paper.py"
    paper.write_text(paper.read_text().replace("0.10604287264192971 * eps", "0.10604287264192972 * eps", 1))
    stale = subprocess.run([sys.executable, "-m", "roughdisks.cli", "derive", "--check", "--out", str(out)],
                           capture_output=True, text=True, cwd=tmp_path)
    assert stale.returncode == 1
    assert "-    dM1_1 = 0.10604287264192972 * eps" in stale.stdout
    assert "+    dM1_1 = 0.10604287264192971 * eps" in stale.stdout


def test_failed_derivation_leaves_output_untouched(tmp_path, monkeypatch, rendered):
    out = tmp_path / "gen"
    out.mkdir()
    (out / "paper.py").write_text("old\n")

    def boom(config):
        raise RuntimeError("derivation failed half way")

    monkeypatch.setattr(derivation.writer, "derive", boom)
    with pytest.raises(RuntimeError):
        derivation.write_files(derivation.render_all(), out)
    assert sorted(p.name for p in out.iterdir()) == ["paper.py"]
    assert (out / "paper.py").read_text() == "old\n"


def test_cache_hit_returns_equal_averages(cold_cache):
    from roughdisks.derivation.closure import collision_averages
    from roughdisks.derivation.steps import Pipeline

    first_run = Pipeline(PAPER)
    first = collision_averages(PAPER, pipeline=first_run)
    assert sorted(first_run.executed) == sorted(
        ["collision", "mean_spin", "state", "state_spin", "dM1", "dM2", "dE", "w2"])
    rerun = Pipeline(PAPER)
    assert collision_averages(PAPER, pipeline=rerun) == first
    assert rerun.executed == []


def test_the_kinetic_averages_are_a_step_cache_hit_and_a_tampered_entry_is_a_miss(
        rendered, session_cache, tmp_path, monkeypatch):
    """The kinetic model's collision integrals (derivation/kinetic.py, about 15 s to derive)
    are the step ``kinetic_averages``: after the session's derivation (``rendered``) a new
    pipeline loads them and derives nothing, and the module printed from the loaded entry
    is the derivation's (``rendered``, itself the committed file: test_generated_is_up_to_date).
    The entry names the kinetic symbols, which the reader allows only for this step.  A copy
    of it tampered with is a miss: its text edited (the checksum no longer matches), or
    replanted with a valid checksum but a symbol not of the engine; the pipeline then
    computes the step (a stand-in here: the real one costs seconds)."""
    import dataclasses
    import json
    import shutil

    import sympy as sp

    from roughdisks.derivation import cache, kinetic

    hit = kinetic.pipeline()
    averages = hit.get("kinetic_averages")
    assert hit.executed == [] and hit.cached == ["kinetic_averages"]
    assert list(averages) == list(kinetic.QUANTITIES)
    assert kinetic.render() == rendered["kinetic.py"]

    key = hit._memo["kinetic_averages"][0]
    entry = next(p for p in session_cache.iterdir() if "-kinetic_averages-" in p.name)
    assert cache.load("kinetic_averages", key, ()) is None  # (without the kinetic symbols: not parsed)
    folder = tmp_path / "cache"
    folder.mkdir(mode=0o700)
    monkeypatch.setenv("ROUGHDISKS_CACHE_DIR", str(folder))
    stand_in = {"rate": sp.Integer(1)}
    monkeypatch.setattr(kinetic, "STEP", dataclasses.replace(kinetic.STEP, run=lambda cfg: stand_in))
    copy = folder / entry.name
    shutil.copyfile(entry, copy)
    assert cache.load("kinetic_averages", key, kinetic.cache_symbols()) == averages  # the copy, untouched
    data = json.loads(copy.read_text())
    text = json.dumps(data["value"])
    assert "Symbol('c_phi'" in text
    for tampered in (lambda: copy.write_text(json.dumps({**data, "value": json.loads(text.replace("Integer(2)", "Integer(3)", 1))})),
                     lambda: copy.write_text(json.dumps({**data, **_replanted(text.replace("Symbol('c_phi'", "Symbol('evil'"))}))):
        tampered()
        assert cache.load("kinetic_averages", key, kinetic.cache_symbols()) is None
        again = kinetic.pipeline()
        assert again.get("kinetic_averages") == stand_in and again.executed == ["kinetic_averages"]
        shutil.copyfile(entry, copy)


def _replanted(value_text: str) -> dict:
    """An entry's value and its recomputed checksum (a forged entry the store accepts)."""
    import json

    from roughdisks.derivation import cache

    value = json.loads(value_text)
    return {"value": value, "sha256": cache._digest(value)}
