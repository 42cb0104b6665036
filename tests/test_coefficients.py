"""Step 5 against the report: every printed coefficient (eq 6-38)."""

import pytest

from roughdisks import coefficients
from roughdisks.models import load_model

PRINTED = coefficients.load_printed()
PAPER = load_model("paper").COEFFICIENTS
REPRODUCED = [row for row in PRINTED if row.reproduced]
NOT_REPRODUCED = [row for row in PRINTED if not row.reproduced]


def test_transcription_covers_every_printed_equation():
    eqs = {row.eq for row in PRINTED}
    assert eqs == {"6", "23", "25", "29", "32", "33", "34", "35b", "38"}
    assert len({row.key for row in PRINTED}) == len(PRINTED)
    # spot checks of the transcription against the OCR text
    by_key = {row.key: row.printed for row in PRINTED}
    assert by_key["23/Dgamma/eps1"] == "0.106" and by_key["32/Dgamma2/eps0"] == "0.0464"
    assert by_key["34/den/eps0"] == "0.372" and by_key["35b/num/eps3"] == "0.0075"


@pytest.mark.parametrize("row", REPRODUCED, ids=lambda r: r.key)
def test_paper_reproduces_printed_coefficient(row):
    assert abs(PAPER.get(row.key, 0.0) - row.value) <= row.half_unit + 1e-12


@pytest.mark.parametrize("row", NOT_REPRODUCED, ids=lambda r: r.key)
def test_not_reproduced_coefficient_is_pinned_at_its_derived_value(row):
    derived = PAPER.get(row.key, 0.0)
    # the verdict is honest: the printed digits are more than half a unit away ...
    assert abs(derived - row.value) > row.half_unit
    # ... and the derivation still gives the value the errata quote (6 digits)
    # measured 3.4e-6: the table's 6-digit rounding (bound 5e-6), not rounding error
    assert derived == pytest.approx(float(row.derived), rel=5e-6, abs=1e-12)
    assert row.reason


def test_report_arithmetic_from_its_own_printed_inputs():
    """Eq 33-38 recomputed from the printed eq 23, 25, 29, 32 reproduce every
    printed downstream coefficient except eq 34's denominator 0.372 (misprint),
    which the printed inputs put at 0.386."""
    upstream = coefficients.from_printed()
    off = [row.key for row in PRINTED if abs(upstream.get(row.key, 0.0) - row.value) > row.half_unit + 1e-12]
    assert off == ["34/den/eps0"]
    assert upstream["34/den/eps0"] == pytest.approx(0.386, abs=1e-12)  # measured 0


def test_table_marks_status_and_markdown_lists_every_row():
    rows = coefficients.table("paper")
    assert sum(r["status"] == "reproduced" for r in rows) == len(REPRODUCED)
    md = coefficients.markdown(rows)
    assert md.count("\n") == len(rows) + 2


def test_models_page_carries_the_current_table(repo):
    page = (repo / "docs" / "models.md").read_text()
    assert coefficients.markdown(coefficients.table("paper")) in page
