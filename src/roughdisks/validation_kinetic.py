"""The kinetic model (model="kinetic") against the LAMMPS dataset: simulation over theory at
every row, and the mean factors exp(mean |ln(sim/theory)|) of docs/validation.md, with
Henderson's and SHY's contact values and with the simulation's own measurements as inputs
(:data:`MEASURED_INPUTS`: measurements, never fits).  The theory is taken at the row's mu
(inf for the dataset's 1e6) and its measured B.  Units: the dataset's (eq 36's T*).
"""

from __future__ import annotations

import functools
import math

import numpy as np

from . import dem


#: the outputs the kinetic model is held against, and the target metric's subset
KINETIC_COLUMNS = ("T21_star", "T22_star", "T21_star_total", "T22_star_total", "v_prime", "Tr_over_Tt",
                   "collision_rate")
KINETIC_TARGET = ("T21_star", "T22_star", "T21_star_total", "T22_star_total", "v_prime", "Tr_over_Tt")


def _rate_chi(f):
    """The contact value that gives Enskog's collision rate the measured one at the measured
    temperature: chi_measured x collision_rate_over_enskog (at least 1)."""
    return np.maximum(f("chi_measured") * f("collision_rate_over_enskog"), 1.0)


def _henderson_loss(f):
    """The measured loss over Enskog's for uncorrelated pairs at the measured temperature and
    Henderson's chi (dissipation_over_enskog is over Enskog's at chi_measured; Enskog's loss goes
    as chi)."""
    from .kinetic import g0

    return f("dissipation_over_enskog") * f("chi_measured") / g0(f("concentration"), "henderson")


#: the kinetic model's inputs taken from the simulation's own measurements (not fits): variant ->
#: (its label, the keywords of kinetic.evaluate from the rows' columns f(name))
MEASURED_INPUTS = {
    "measured": ("chi_measured (input)", lambda f: {"g0": f("chi_measured")}),
    "measured_rate": ("chi_measured × collision_rate_over_enskog (input)", lambda f: {"g0": _rate_chi(f)}),
    "dissipation": ("chi_measured, dissipation_factor = dissipation_over_enskog (inputs)",
                    lambda f: {"g0": f("chi_measured"), "dissipation_factor": f("dissipation_over_enskog")}),
    "dissipation_henderson": ("henderson, dissipation_factor = dissipation_over_enskog × chi_measured / "
                              "Henderson's χ (input)", lambda f: {"dissipation_factor": _henderson_loss(f)}),
    "spin": ("henderson, spin_velocity_correlation (input)",
             lambda f: {"spin_velocity_correlation": f("spin_velocity_correlation")}),
    "measured_rate_spin": ("chi_measured × collision_rate_over_enskog, spin_velocity_correlation (inputs)",
                           lambda f: {"g0": _rate_chi(f), "spin_velocity_correlation": f("spin_velocity_correlation")}),
    "pair": ("henderson, spin_pair_correlation (input)",
             lambda f: {"spin_pair_correlation": f("spin_pair_correlation")}),
    "spin_pair": ("henderson, spin_velocity_correlation, spin_pair_correlation (inputs)",
                  lambda f: {"spin_velocity_correlation": f("spin_velocity_correlation"),
                             "spin_pair_correlation": f("spin_pair_correlation")}),
    "measured_rate_spin_pair": ("chi_measured × collision_rate_over_enskog, spin_velocity_correlation, "
                                "spin_pair_correlation (inputs)",
                                lambda f: {"g0": _rate_chi(f), "spin_velocity_correlation": f("spin_velocity_correlation"),
                                           "spin_pair_correlation": f("spin_pair_correlation")}),
}


def _columns(rows: list[dict]):
    """(f, mu): f(name) the rows' column as a float array, and the theory's mu (inf for the
    dataset's stand-in for infinite friction)."""
    f = lambda k: np.array([r[k] for r in rows], dtype=float)  # noqa: E731
    return f, np.where(f("mu") >= dem.INFINITE_MU, math.inf, f("mu"))


def kinetic_ratios(rows: list[dict], variant: str = "henderson") -> dict:
    """{output: simulation / kinetic model} at every row, the theory at the row's mu (inf for
    the dataset's 1e6) and its measured B (the calibrated contact law: an input, not a fit).
    variant: a name of kinetic.G0 (the contact value g0=), or of :data:`MEASURED_INPUTS`:
    the simulation's own measurements put into the model -- "measured": the row's
    chi_measured, the pair distribution at contact; "measured_rate": the contact value that
    gives Enskog's collision rate the measured one, chi_measured x collision_rate_over_enskog;
    "dissipation": the measured loss over Enskog's as dissipation_factor, with the chi_measured
    that ratio is taken at; "dissipation_henderson": the same loss over Enskog's at Henderson's
    chi, with Henderson's chi (the measured loss is the shear work T21*_total, so these two
    take a measured stress as an input: diagnostics, not closures); "spin": the measured
    spin-velocity correlation of colliding pairs as spin_velocity_correlation;
    "measured_rate_spin": the last two contact-value and spin inputs together; "pair": the
    measured correlation of colliding partners' spins as spin_pair_correlation; "spin_pair":
    both spin correlations; "measured_rate_spin_pair": those with the rate's contact value."""
    from .kinetic import evaluate

    f, mu = _columns(rows)
    given = MEASURED_INPUTS[variant][1](f) if variant in MEASURED_INPUTS else {"g0": variant}
    t = evaluate(f("epsilon"), f("concentration"), mu=mu, B=f("B"), **given).as_dict()
    return {k: f(k) / t[k] for k in KINETIC_COLUMNS}


def _measured(row: dict, variant: str) -> bool:
    """Whether the dataset's rows have the columns a variant of :data:`MEASURED_INPUTS` reads
    (an older dataset lacks the later ones)."""
    try:
        MEASURED_INPUTS[variant][1](lambda k: row[k])
    except KeyError:
        return False
    return True


def _factor(r: np.ndarray) -> float:
    return float(np.exp(np.mean(np.abs(np.log(r)))))


#: the rows the mean factors are taken over: rapid flow (at C = 0.8 the lattice does not melt)
RAPID = (0.1, 0.7)


def mean_factors(rows: list[dict], variant: str = "henderson") -> dict:
    """{"0.1 ≤ C ≤ 0.7" and "0.6 ≤ C ≤ 0.7": (number of rows, {output: mean factor}, the mean
    factor over KINETIC_TARGET together)} for one variant (:func:`kinetic_ratios`), the mean
    factor of ratios r being exp(mean |ln r|)."""
    rapid = [r for r in rows if RAPID[0] <= r["concentration"] <= RAPID[1]]
    C = np.array([r["concentration"] for r in rapid])
    by = kinetic_ratios(rapid, variant)
    return {label: (int(sel.sum()), {k: _factor(by[k][sel]) for k in KINETIC_COLUMNS},
                    _factor(np.concatenate([by[k][sel] for k in KINETIC_TARGET])))
            for label, sel in (("0.1 ≤ C ≤ 0.7", C >= 0.1), ("0.6 ≤ C ≤ 0.7", C >= 0.6))}


def _all_factors(rows: list[dict]) -> dict:
    """{variant: :func:`mean_factors`} for Henderson's and SHY's chi and each variant of
    :data:`MEASURED_INPUTS` whose columns the rows have; computed once per dataset."""
    return _factors_of(tuple(tuple(r.items()) for r in rows))


@functools.lru_cache(maxsize=4)
def _factors_of(rows: tuple) -> dict:
    rows = [dict(r) for r in rows]
    measured = tuple(v for v in MEASURED_INPUTS if rows and _measured(rows[0], v))
    return {variant: mean_factors(rows, variant) for variant in ("henderson", "shy") + measured}


#: the column heads of the outputs
NAMES = {"T21_star": "T21*", "T22_star": "T22*", "T21_star_total": "T21* total", "T22_star_total": "T22* total",
         "v_prime": "v′", "Tr_over_Tt": "Tr/Tt", "collision_rate": "collision rate"}


def _row_lines(rows: list[dict], heads: list[str], cells) -> list[str]:
    """A markdown table: ε, C, μ and the columns ``heads``, cells(row index) their texts."""
    from .validation_tables import mu_text

    lines = ["| ε | C | μ | " + " | ".join(heads) + " |", "|---|---|---|" + "---|" * len(heads)]
    for i, r in enumerate(rows):
        lines.append(f"| {r['epsilon']:g} | {r['concentration']:g} | {mu_text(r['mu'])} | "
                     + " | ".join(cells(i)) + " |")
    return lines


def _output_lines(rows: list[dict], head: str, cell) -> list[str]:
    """:func:`_row_lines` with one column per output of :data:`KINETIC_COLUMNS`, headed by its
    name and ``head``, cell(output, row index) its text."""
    return _row_lines(rows, [f"{NAMES[k]} {head}" for k in KINETIC_COLUMNS],
                      lambda i: [cell(k, i) for k in KINETIC_COLUMNS])


def _factor_lines(rows: list[dict], head: str) -> list[str]:
    """A markdown table of :func:`_all_factors`: one line per variant and range of C."""
    lines = [f"| {head} | points | " + " | ".join(NAMES[k] for k in KINETIC_COLUMNS)
             + " | over T21*, T22* (collisional and total), v′, Tr/Tt |",
             "|---|---|" + "---|" * (len(KINETIC_COLUMNS) + 1)]
    for variant, factors in _all_factors(rows).items():
        name = MEASURED_INPUTS[variant][0] if variant in MEASURED_INPUTS else variant
        for label, (count, cells, overall) in factors.items():
            lines.append(f"| {name} | {label} ({count}) | " + " | ".join(f"{cells[k]:.3f}" for k in KINETIC_COLUMNS)
                         + f" | {overall:.3f} |")
    return lines


def kinetic_table(rows: list[dict]) -> str:
    """Markdown: simulation over the kinetic model (closure="gaussian", Henderson's chi) at every
    row, then the mean factors exp(mean |ln(sim/theory)|) over 0.1 <= C <= 0.7 and C >= 0.6 for
    each g0 and each variant of :data:`MEASURED_INPUTS`."""
    ratios = kinetic_ratios(rows)
    lines = _output_lines(rows, "sim / kinetic", lambda k, i: f"{ratios[k][i]:.3g}")
    return "\n".join(lines + [""] + _factor_lines(rows, "g0, measured inputs")) + "\n"


def readme_summary(meta: dict) -> str:
    """The README's sentence on the kinetic model's error against the dataset (dem.json's points):
    the default's mean factors and those of the best variant with measured inputs
    (:func:`mean_factors`), against the simulations as run, with the dense rows at their
    rigid-contact limit (:func:`rigid_rows`) and with them from the larger runs
    (:func:`size_rows`)."""
    from .validation import LARGER

    dense, overall = "0.6 ≤ C ≤ 0.7", "0.1 ≤ C ≤ 0.7"
    as_run = _all_factors(_replaced_rows(meta, {}))
    rigid, bigger = _all_factors(rigid_rows(meta)), _all_factors(size_rows(meta))
    pair = lambda f, v: f"{f[v][overall][2]:.3f} and {f[v][dense][2]:.3f}"  # noqa: E731
    text = (f"Against the dataset's {as_run['henderson'][overall][0]} rapid-flow rows (0.1 ≤ C ≤ 0.7, every ε "
            f"and μ) the default kinetic model (Henderson's χ, molecular chaos) is off by a mean factor of "
            f"{pair(as_run, 'henderson')} at C ≥ 0.6, over T21*, T22* (collisional and total), v′ and Tr/Tt; "
            f"{pair(rigid, 'henderson')} with the dense rows' simulations extrapolated to rigid contacts, and "
            f"{pair(bigger, 'henderson')} with the dense rows from runs of {LARGER} times the disks")
    measured = [v for v in as_run if v in MEASURED_INPUTS]
    if measured:
        best = min(measured, key=lambda v: rigid[v][overall][2])
        text += (f". With the simulation's own measurements as inputs the best ({MEASURED_INPUTS[best][0]}) "
                 f"is off by {pair(as_run, best)}, {pair(rigid, best)} against the rigid limit and "
                 f"{pair(bigger, best)} against the larger runs")
    return text + " (targets: 1.05 and 1.15).\n"


def _replaced_rows(meta: dict, replaced: dict) -> list[dict]:
    """The dataset's rows (its CSV columns, from dem.json) with the columns ``replaced`` gives a
    row ({(ε, C, μ): {column: value}}) put in."""
    rows = [{k: p[k] for k in dem.COLUMNS} for p in meta["points"]]
    return [{**r, **replaced.get((r["epsilon"], r["concentration"], r["mu"]), {})} for r in rows]


def rigid_rows(meta: dict) -> list[dict]:
    """The dataset's rows with each output of the dense rows run at several stiffnesses replaced
    by its rigid-contact limit (:func:`roughdisks.validation_tables.rigid_points`); the measured
    inputs stay the row's."""
    from .validation_tables import rigid_points

    return _replaced_rows(meta, rigid_points(meta))


def size_rows(meta: dict) -> list[dict]:
    """The dataset's rows with each dense row run in the larger box
    (:data:`roughdisks.validation.LARGER` times the disks, the check named "<LARGER> N at ...")
    replaced by that run: its outputs and its own measured inputs."""
    from .validation import LARGER
    from .validation_tables import checked_groups

    bigger = {key: {k: h[k] for k in dem.COLUMNS} for key, (_, checks) in checked_groups(meta).items()
              for h in checks if h["change"].startswith(f"{LARGER} N at ")}
    return _replaced_rows(meta, bigger)


def _replaced_table(meta: dict, rows: list[dict], head: str, factors_head: str) -> str:
    """Markdown: at each rapid-flow row that ``rows`` changes from the dataset's, the changed row
    over the kinetic model (Henderson's chi) beside the dataset's over it; then the mean factors
    of :func:`kinetic_table` over ``rows``."""
    dataset = _replaced_rows(meta, {})
    chosen = [i for i, (r, d) in enumerate(zip(rows, dataset))
              if r != d and RAPID[0] <= r["concentration"] <= RAPID[1]]
    changed = kinetic_ratios([rows[i] for i in chosen])
    as_run = kinetic_ratios([dataset[i] for i in chosen])
    lines = _output_lines([rows[i] for i in chosen], head, lambda k, i: f"{changed[k][i]:.3g} ({as_run[k][i]:.3g})")
    return "\n".join(lines + [""] + _factor_lines(rows, factors_head)) + "\n"


def rigid_table(meta: dict) -> str:
    """Markdown: at each dense row extrapolated to rigid contacts, the rigid limit over the
    kinetic model (Henderson's chi) beside the dataset's value over it; then the mean factors of
    :func:`kinetic_table` with the dense rows' outputs at their rigid limit."""
    return _replaced_table(meta, rigid_rows(meta), "rigid (kn) / kinetic",
                           "g0, measured inputs (dense rows at their rigid limit)")


def size_table(meta: dict) -> str:
    """Markdown: at each dense row run in the larger box (:func:`size_rows`), that run over the
    kinetic model (Henderson's chi) beside the dataset's row over it; then the mean factors of
    :func:`kinetic_table` with those rows (outputs and measured inputs) from the larger runs."""
    from .validation import LARGER

    return _replaced_table(meta, size_rows(meta), f"{LARGER} N (N) / kinetic",
                           f"g0, measured inputs (dense rows at {LARGER} N)")


#: the outputs of :func:`at_measured_temperature`'s table besides the loss factor
AT_TEMPERATURE = ("T21_star", "T22_star", "T21_star_total", "T22_star_total", "Tr_over_Tt", "collision_rate")


#: ln of the loss factors :func:`at_measured_temperature` searches (within dissipation_factor's range)
LOSS_RANGE = (math.log(0.05), math.log(5.0))


def at_measured_temperature(rows: list[dict], tol: float = 1e-10, iters: int = 40) -> dict:
    """The kinetic model (Henderson's chi, the row's mu and measured B) made to run exactly as hot
    as each row: the factor f on its collisional energy loss (dissipation_factor) that brings its
    v' to the row's measured v', by the secant method on ln v' against ln f (started with
    v' ~ f^(-2/3), each step kept within :data:`LOSS_RANGE`), to a relative error ``tol`` in v'
    (RuntimeError where no factor there gives it).  Returns {"factor": f, output:
    simulation / model at that state for each of :data:`AT_TEMPERATURE`, "loss": the measured
    loss (per disk, the shear work m D^2 gamma^3 T21*_total) over the model's own collisional
    loss at that state (its shear work over f)}.  A diagnostic, not a closure: it takes the
    measured temperature as given, to show what Enskog's collisions carry and lose at it."""
    from .kinetic import evaluate

    f, mu = _columns(rows)
    law = dict(mu=mu, B=f("B"))
    ln_f, slope, last = np.zeros(len(rows)), np.full(len(rows), -2 / 3), None
    for _ in range(iters):
        t = evaluate(f("epsilon"), f("concentration"), dissipation_factor=np.exp(ln_f), **law).as_dict()
        miss = np.log(t["v_prime"] / f("v_prime"))
        if np.all(np.abs(miss) <= tol):
            break
        if last is not None:
            moved = ln_f != last[0]
            slope = np.where(moved, (miss - last[1]) / np.where(moved, ln_f - last[0], 1), slope)
        last = (ln_f, miss)
        ln_f = np.clip(ln_f - miss / slope, *LOSS_RANGE)
    else:
        raise RuntimeError(f"no loss factor in [{math.exp(LOSS_RANGE[0]):g}, {math.exp(LOSS_RANGE[1]):g}] gives "
                           f"the measured v' (not converged in {iters} steps)")
    factor = np.exp(ln_f)
    out = {"factor": factor, **{k: f(k) / t[k] for k in AT_TEMPERATURE}}
    out["loss"] = f("T21_star_total") * factor / t["T21_star_total"]
    return out


def temperature_table(rows: list[dict]) -> str:
    """Markdown: at every rapid-flow row (:data:`RAPID`), :func:`at_measured_temperature`'s loss
    factor, simulation over model for each of :data:`AT_TEMPERATURE` at the measured v', and the
    measured loss over the model's there."""
    rapid = [r for r in rows if RAPID[0] <= r["concentration"] <= RAPID[1]]
    at = at_measured_temperature(rapid)
    heads = (["loss factor for the measured v′"] + [f"{NAMES[k]} sim / kinetic" for k in AT_TEMPERATURE]
             + ["loss sim / kinetic"])
    columns = ("factor",) + AT_TEMPERATURE + ("loss",)
    return "\n".join(_row_lines(rapid, heads, lambda i: [f"{at[k][i]:.3g}" for k in columns])) + "\n"
