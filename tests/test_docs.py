"""The documents a user reads: self-contained, current, and what they quote is true."""

import re
import struct
import subprocess
from dataclasses import replace

import numpy as np

DOCS = ("README.md", "docs/model.md", "docs/validation.md", "docs/c_fortran.md", "docs/assumptions.md", "docs/kinetic.md",
        "docs/architecture.md")


def test_documents_name_only_files_that_exist_in_the_repository(repo):
    """No link out of the repository (../shared is not part of it) and every
    backticked file path resolves (the README once cited a moved test helper)."""
    for name in DOCS:
        text = (repo / name).read_text()
        assert "../shared" not in text, name
        for path in re.findall(r"`([\w.-]+(?:/[\w.-]+)+\.(?:py|md|toml|json|csv|png|in|f90|c|h))`", text):
            where = [repo / path, repo / "src" / path, repo / "src" / "roughdisks" / path, repo / "derivation" / path,
                     repo / "docs" / path]
            assert any(p.exists() for p in where), (name, path)
        for target in re.findall(r"\]\(([^)#]+)\)", text):
            if "://" not in target:
                assert ((repo / name).parent / target).exists(), (name, target)


def test_outputs_of_the_readme_commands_are_ignored_by_git(repo):
    for path in ("roughdisks-scene/results.csv", "report/report.md", "ice-floes-output/results.csv",
                 "scenes/report-method-output/results.csv"):
        done = subprocess.run(["git", "check-ignore", "-q", path], cwd=repo)
        assert done.returncode == 0, path


def _png_size(path):
    width, height = struct.unpack(">II", path.read_bytes()[16:24])
    return width, height


def test_main_job_figure_has_a_difference_panel_when_models_are_compared(tmp_path):
    from roughdisks.scene import load_scene, run

    sc = replace(load_scene(None), out_dir=tmp_path / "both")
    run(sc, progress_bar=False, echo=lambda *a: None)
    run(replace(sc, models=("paper",), out_dir=tmp_path / "one"), progress_bar=False, echo=lambda *a: None)
    w2, h2 = _png_size(tmp_path / "both" / "stresses.png")
    w1, h1 = _png_size(tmp_path / "one" / "stresses.png")
    assert w1 == w2 and h2 > 1.5 * h1  # a second panel: paper against exact (and the simulation points)


def test_readme_quotes_paper_against_printed_eq34_both_ways(repo):
    """w' of `paper` against eq 34 as printed (denominator 0.372) and corrected (0.386)."""
    import roughdisks

    eps = np.linspace(0.0, 1.0, 1001)
    w = roughdisks.evaluate(eps, 0.5, model="paper").w_prime
    text = " ".join((repo / "README.md").read_text().split())
    for den, quoted in ((0.372, "4.7 % (at ε = 1) against eq 34 as printed"), (0.386, "2.9 % (at ε = 0) against eq 34")):
        printed = np.sqrt((-0.0038 * eps**2 + 0.109 * eps + 0.128) / (den - 0.244 * eps**2))
        err = np.abs(w / printed - 1)
        assert quoted in text and f"{100 * err.max():.1f} %" in quoted
        assert f"ε = {eps[err.argmax()]:g}" in quoted
