"""The report's printed coefficients beside the derived ones.

``roughdisks coefficients --model paper`` prints this table.  Each row holds
the printed digits, the value the model derives, their difference in units of
the last printed digit, and the verdict: *reproduced* when within half a unit.
The column "from printed" recomputes each downstream equation (33-38) from the
report's own printed eq 23, 25, 29 and 32, which separates the report's
arithmetic (and its misprints) from its method.
"""

from __future__ import annotations

import tomllib
from dataclasses import dataclass, replace
from decimal import Decimal
from importlib import resources

from .models import load_model, models_with


@dataclass(frozen=True)
class PrintedCoefficient:
    key: str
    what: str
    printed: str
    reproduced: bool = True
    derived: str | None = None
    reason: str | None = None
    verdict: str | None = None

    @property
    def eq(self) -> str:
        return self.key.split("/")[0]

    @property
    def value(self) -> float:
        return float(self.printed)

    @property
    def half_unit(self) -> float:
        """Half a unit of the last printed digit."""
        return float(Decimal(1).scaleb(Decimal(self.printed).as_tuple().exponent)) / 2


class _Quoted:
    """A model's coefficient as the transcription quotes it: ``{paper}`` the row's own,
    ``{paper[KEY]}`` another's (6 significant digits)."""

    def __init__(self, values: dict[str, float], key: str):
        self.values, self.key = values, key

    def __getitem__(self, key: str) -> "_Quoted":
        if key not in self.values:
            raise KeyError(f"no derived coefficient {key!r}")
        return _Quoted(self.values, key)

    def __format__(self, spec: str) -> str:
        return f"{self.values.get(self.key, 0.0):.6g}"


def load_printed() -> list[PrintedCoefficient]:
    """The transcribed coefficients (``data/printed_coefficients.toml``), with the numbers
    their ``reason`` and ``verdict`` quote ({paper}, {exact}, {paper[KEY]}, {exact[KEY]},
    {paper_units}, {exact_units})
    filled in from the `paper` and `exact` models, formatted as :func:`markdown` prints them."""
    text = resources.files("roughdisks").joinpath("data/printed_coefficients.toml").read_text()
    rows = [PrintedCoefficient(**row) for row in tomllib.loads(text)["coefficient"]]
    paper, exact = load_model("paper").COEFFICIENTS, load_model("exact").COEFFICIENTS

    def filled(row, text):
        if text is None:
            return None
        p, e = paper.get(row.key, 0.0), exact.get(row.key, 0.0)
        return text.format(paper=_Quoted(paper, row.key), exact=_Quoted(exact, row.key),
                           paper_units=f"{units_off(row, p):.2f}", exact_units=f"{units_off(row, e):.2f}")

    return [replace(row, reason=filled(row, row.reason), verdict=filled(row, row.verdict)) for row in rows]


def units_off(row: PrintedCoefficient, value: float) -> float:
    """|value - printed| in units of the last printed digit (dimensionless)."""
    return abs(value - row.value) / (2 * row.half_unit)


def from_printed() -> dict[str, float]:
    """Downstream coefficients (eq 33-38) computed from the printed eq 23, 25, 29, 32."""
    import sympy as sp

    from .derivation.closure import Averages, r
    from .derivation.report_forms import report_coefficients
    from .derivation.symbols import epsilon as e

    p = {row.key: sp.Rational(row.printed) for row in load_printed()}
    avg = Averages(
        dM1=r * (p["23/Dgamma/eps0"] + p["23/Dgamma/eps1"] * e),
        dM2=-(r**2 * (p["25/Dgamma2/eps0"] + p["25/Dgamma2/eps1"] * e)
              + p["25/v2_over_1plus_eps/eps0"] * (1 + e)),
        dE=r**2 * (p["32/Dgamma2/eps0"] + p["32/Dgamma2/eps2"] * e**2)
        + p["32/v2/eps0"] + p["32/v2/eps2"] * e**2,
        w2=r**2 * p["29/gamma2/eps0"] + p["29/v2_over_D2/eps0"],
    )
    return {k: float(v) for k, v in report_coefficients(avg, sp.Rational(1, 2)).items()}


def table(model: str = "paper") -> list[dict]:
    """One dict per printed coefficient: printed, derived, units off, verdict, reason;
    ValueError for a model without the report's forms (the registry's ``coefficients``)."""
    if model not in models_with("coefficients"):
        raise ValueError(f"model must be one of {', '.join(models_with('coefficients'))} (the models with the "
                         f"report's coefficients); got {model!r}")
    derived = load_model(model).COEFFICIENTS
    upstream = from_printed()
    rows = []
    for row in load_printed():
        value = derived.get(row.key, 0.0)
        ok = units_off(row, value) <= 0.5 + 1e-9
        rows.append({
            "key": row.key,
            "eq": row.eq,
            "what": row.what,
            "printed": row.printed,
            "derived": value,
            "units_off": units_off(row, value),
            "from_printed": upstream.get(row.key, 0.0),
            "status": "reproduced" if ok else "not reproduced",
            "reason": row.reason or "",
        })
    return rows


def markdown(rows: list[dict]) -> str:
    """The table as Markdown (docs/models.md carries the `paper` table)."""
    lines = [
        "| eq | coefficient | printed | derived | off (last digit) | from printed | status |",
        "|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        lines.append(
            f"| {r['eq']} | {r['what']} | {r['printed']} | {r['derived']:.6g} | {r['units_off']:.2f} "
            f"| {r['from_printed']:.4g} | {r['status']} |"
        )
    return "\n".join(lines) + "\n"
