"""The errata document: verdicts with evidence, and the consequence for users."""

import subprocess
import sys

import pytest

from roughdisks import errata


def verdicts():
    return {r["key"]: r["verdict"] for r in errata.rows()}


def test_committed_errata_is_current(repo):
    assert (repo / "docs" / "errata.md").read_text() == errata.markdown()


def test_key_verdicts():
    v = verdicts()
    assert v["34/den/eps0"].startswith("misprint")
    assert v["29/v2_over_D2/eps0"].startswith("truncation artifact")  # 1.024 vs exact 1
    assert v["32/v2/eps0"].startswith("truncation artifact")  # 0.386 vs exact 7/18
    assert v["29/gamma2/eps0"] == "exact"  # 0.125 = 1/8, though the method gives 0.1459
    assert v["6/gamma/eps0"] == "exact"
    assert v["23/Dgamma/eps1"] == "rounding"  # 0.106 vs 1/(3 pi) = 0.10610
    assert v["33/num/eps0"].startswith("carried")  # 0.124 - 0.0464
    assert v["25/Dgamma2/eps1"].startswith("omitted term")


def test_consequences_name_every_output_with_its_worst_epsilon():
    rows = {c["output"]: c for c in errata.consequences()}
    assert set(rows) == {"v'", "w'", "T21*", "T22*", "Tr/Tt"}
    assert all(0 < c["max_rel_diff"] < 0.1 and 0 <= c["epsilon"] <= 1 for c in rows.values())


def test_cli_writes_the_document(tmp_path):
    out = tmp_path / "docs" / "errata.md"
    done = subprocess.run([sys.executable, "-m", "roughdisks.cli", "errata", "--out", str(out)],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert out.read_text() == errata.markdown()
    assert [p.name for p in out.parent.iterdir()] == ["errata.md"]  # no temporary left behind


def test_unexplained_verdicts_quote_the_distances_roughdisks_coefficients_prints():
    """Eq 32's verdict once said "3 units ... from the method, 44 from exact" where
    `roughdisks coefficients` prints 1.41 and the exact model is 22 units away; eq 25's
    read "neither the method (0.0111) nor the exact value (0.0111)"."""
    import re

    from roughdisks import coefficients

    paper = {r["key"]: r for r in coefficients.table("paper")}
    exact = {r["key"]: r for r in coefficients.table("exact")}
    rows = {r["key"]: r for r in errata.rows()}
    for key in ("25/Dgamma2/eps0", "32/Dgamma2/eps0", "32/Dgamma2/eps2"):
        verdict = rows[key]["verdict"]
        assert verdict.startswith("unexplained: ")
        assert re.findall(r"\d+\.\d\d(?= units| from exact| from the exact)", verdict) == [
            f"{paper[key]['units_off']:.2f}", f"{exact[key]['units_off']:.2f}"], verdict
        quoted = re.findall(r"\((-?0\.\d+)\)", verdict)
        assert len(quoted) == len(set(quoted)), verdict  # two different values never print alike
    assert "22.11 from exact" in rows["32/Dgamma2/eps0"]["verdict"]  # 0.0464 against 7/144


def test_transcription_points_only_into_the_repository(repo):
    text = (repo / "src" / "roughdisks" / "data" / "printed_coefficients.toml").read_text()
    assert "../shared" not in text and "MODEL.md" not in text
    assert "docs/model.md" in text and (repo / "docs" / "model.md").exists()


def test_paper_against_the_printed_formulas_from_the_report_digits():
    """The errata's `paper`-against-printed table against eq 33 and 34 typed here from the report
    (v' is largest at eps = 1, not at eps = 0 as the README once said of every output; w' both
    with eq 34's printed denominator 0.372 and with the corrected 0.386)."""
    import numpy as np

    import roughdisks

    eps = np.linspace(0.0, 1.0, 1001)
    paper = roughdisks.evaluate(eps, 0.5, model="paper")
    v = np.sqrt((0.0776 + 0.106 * eps + 0.0261 * eps**2) / (0.386 - 0.244 * eps**2))
    w = {den: np.sqrt((-0.0038 * eps**2 + 0.109 * eps + 0.128) / (den - 0.244 * eps**2)) for den in (0.372, 0.386)}
    rows = {r["output"]: r for r in errata.against_printed()}
    for label, x, ref in (("v'", paper.v_prime, v), ("w'", paper.w_prime, w[0.386]),
                          ("w' (eq 34 with its printed denominator 0.372)", paper.w_prime, w[0.372])):
        err = np.abs(x / ref - 1)
        # measured 0 for all three (the same printed digits); the table prints 3 digits
        assert rows[label]["max_rel_diff"] == pytest.approx(err.max(), rel=1e-9), label
        assert rows[label]["epsilon"] == eps[err.argmax()], label
    assert rows["v'"]["epsilon"] == 1 and rows["Tr/Tt"]["epsilon"] == 0


def test_evidence_quotes_the_models_coefficients_it_names():
    """No placeholder is left unfilled, and eq 25's evidence quotes the exact model's R^2
    coefficients as the exact model derives them (it once read 0.011145 + 0.009553 eps by hand)."""
    from roughdisks.models import load_model

    rows = {r["key"]: r for r in errata.rows()}
    assert not any("{" in r["reason"] + r["verdict"] or "}" in r["reason"] + r["verdict"] for r in rows.values())
    exact = load_model("exact").COEFFICIENTS
    quoted = f"{exact['25/Dgamma2/eps0']:.6g} + {exact['25/Dgamma2/eps1']:.6g} eps"
    assert f"exact to R^2: {quoted}" in rows["25/Dgamma2/eps0"]["reason"]
