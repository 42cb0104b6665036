"""The documents a user reads: self-contained, current, and what they quote is true."""

import re
import struct
import subprocess
from dataclasses import replace


DOCS = ("README.md", "docs/model.md", "docs/validation.md", "docs/c_fortran.md", "docs/assumptions.md", "docs/kinetic.md",
        "docs/usage.md", "docs/models.md", "docs/friction.md", "docs/simulation.md", "docs/speed.md",
        "docs/development.md", "docs/api.md", "docs/index.md", "docs/performance.md", "docs/rheology.md",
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
    for path in ("roughdisks-scene/results.csv", "report/report.md", "roughdisks-ice_floes/results.csv",
                 "roughdisks-report_method/results.csv", "docs/_build/html/index.html"):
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
    # panels: the stresses, paper against exact (%), kinetic and LAMMPS over exact; with paper
    # alone no difference panel (LAMMPS over paper remains)
    assert w1 == w2 and h2 > 1.2 * h1


def test_readme_is_a_front_door(repo):
    """At most 250 lines (it was 789), and it copies no measurement: the suite's size and time,
    timings and speed tables live in the committed report, pytest's closing line and docs/speed.md
    (27 commits once changed nothing but such numbers in it)."""
    text = (repo / "README.md").read_text()
    assert len(text.splitlines()) <= 250
    flat = " ".join(text.split())
    for pattern in (r"\b\d+ tests\b", r"\d+ min\b", r"\b\d+(\.\d+)? ?(s|ms|µs)\b", r"ns/point", r"\d+(\.\d+)? ?×"):
        assert not re.search(pattern, flat), re.search(pattern, flat).group()


def test_readme_quick_tour_runs(repo):
    """The API block of the README's quick tour, as written."""
    block = (repo / "README.md").read_text().split("```python\n", 1)[1].split("```", 1)[0]
    exec(compile(block, "README.md", "exec"), {})


def test_generated_tables_in_the_docs_are_current(repo):
    """docs/models.md quotes the coefficient table (`roughdisks coefficients --model paper
    --markdown`) and each rung's error against exact (generated/ladder_errors.json) as the code
    gives them, not as once copied."""
    from roughdisks import coefficients
    from roughdisks.models import ladder_markdown

    text = (repo / "docs" / "models.md").read_text()
    assert coefficients.markdown(coefficients.table("paper")) in text
    assert ladder_markdown() in text
    rows = coefficients.table("paper")
    reproduced = sum(r["status"] == "reproduced" for r in rows)
    assert f"reproduces {reproduced} of the {len(rows)} printed coefficients" in " ".join(text.split())


def test_documentation_site_builds_without_a_warning(repo, tmp_path):
    """Sphinx (MyST + autodoc) over docs/, every warning an error: broken links and anchors,
    docstrings autodoc cannot read, pages in no table of contents. Writes only into tmp_path."""
    import sys

    before = subprocess.run(["git", "status", "--porcelain", "--ignored", "docs"], cwd=repo,
                            capture_output=True, text=True).stdout
    done = subprocess.run([sys.executable, "-m", "sphinx", "-W", "--keep-going", "-q", "-b", "html",
                           "-d", str(tmp_path / "doctrees"), str(repo / "docs"), str(tmp_path / "html")],
                          capture_output=True, text=True, cwd=tmp_path)
    assert done.returncode == 0, done.stderr[-3000:]
    api = (tmp_path / "html" / "api.html").read_text()
    assert 'id="roughdisks.evaluate"' in api and 'id="roughdisks.scene.run"' in api
    figures = {p.name for p in (repo / "docs").rglob("*.png") if "_build" not in p.parts}
    assert figures <= {p.name for p in (tmp_path / "html" / "_images").iterdir()}  # every figure is shown
    notebook = (tmp_path / "html" / "notebooks" / "collision.html").read_text()
    assert "A1a–f solved into A2a–f" in notebook  # rendered from notebooks/collision.py
    assert subprocess.run(["git", "status", "--porcelain", "--ignored", "docs"], cwd=repo,
                          capture_output=True, text=True).stdout == before
