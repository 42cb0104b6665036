"""The figure of a scene (``roughdisks run``): ``stresses.png``.

Panels, sharing the area concentration C as their x axis:

* the stresses the scene asks for (T21*, T22* in units of rho_s d C D^2 gamma^2, eq 36,
  or T21, T22 in N/m), log scale, with the committed LAMMPS points (collisional
  stresses) at the scene's epsilon values and contact law;
* each other output it asks for (v', w', R, Tr/Tt), linear scale;
* with two or more models, each model's difference from the reference (``exact`` if
  present, else the last) in %;
* with the kinetic model or simulation points, their ratio to the reference, log
  scale, ticks read as 1x, 1.5x, 2x, 3x, 5x ...

Colour names the model (or contact law), line style the output.  Points that are not
rapid flow (C > 0.7: the lattice does not melt, :func:`roughdisks.validation.rapid_flow`)
are kept off the scale: drawn as a triangle on the top edge with their value beside it.
Legends sit outside the panels, on the right; text is never mathtext (names are text).
"""

from __future__ import annotations

import math

import numpy as np

from .shown import DIMENSIONAL, _shown_note, scene_outputs, shown_epsilons

#: how people read each output: (symbol, meaning); names follow the report's notation
HUMAN = {
    "T21_star": ("T21*", "shear stress"), "T22_star": ("T22*", "normal stress"),
    "T21": ("T21", "shear stress"), "T22": ("T22", "normal stress"),
    "v_prime": ("v′", "translational fluctuation speed"), "w_prime": ("w′", "rotational fluctuation speed"),
    "R": ("R", "Dγ/(2√2 v′)"), "Tr_over_Tt": ("Tr/Tt", "rotational / translational fluctuation energy"),
}
#: each output's unit or normalisation, as an axis label shows it
UNIT_TEXT = {"T21_star": "units of ρs d C D² γ²", "T22_star": "units of ρs d C D² γ²", "T21": "N/m",
             "T22": "N/m", "v_prime": "units of Dγ", "w_prime": "units of γ", "R": "dimensionless",
             "Tr_over_Tt": "dimensionless"}
STRESSES = ("T21_star", "T22_star", "T21", "T22")
#: the ratio axis' labelled values (x)
RATIO_TICKS = (0.1, 0.2, 0.3, 0.5, 0.7, 1, 1.5, 2, 3, 5, 7, 10, 15, 20, 30, 50, 70, 100, 150, 200, 300, 500)
STYLES = ("-", "--", ":", "-.", (0, (5, 1, 1, 1, 1, 1)), (0, (1, 3)))
COLOURS = ("tab:blue", "tab:orange", "tab:green", "tab:purple", "tab:brown", "tab:pink", "tab:olive", "tab:cyan")
KINETIC_COLOUR = "tab:red"
MARKERS = {"T21_star": "o", "T22_star": "s", "T21": "o", "T22": "s"}
#: headroom above the highest point kept on the scale (a factor on a log axis)
HEADROOM = 1.6


def human(output: str) -> str:
    """'T21* (shear stress)' for 'T21_star'."""
    symbol, meaning = HUMAN[output]
    return f"{symbol} ({meaning})"


def number(x: float) -> str:
    """A value as people read it: 3 significant digits, ∞ for infinity."""
    return "∞" if x == math.inf else f"{x:.3g}".replace("-", "−")


def build(scene, results, simulation) -> "Figure":  # noqa: F821
    """The figure (a matplotlib Figure, not saved) of ``results`` [(label, result)] and the
    simulation points (:func:`simulation_points`)."""
    from matplotlib.figure import Figure


    shown = shown_epsilons(scene)
    eps = scene.epsilon[shown]
    outputs = list(scene.outputs)
    stresses = [o for o in outputs if o in STRESSES]
    others = [o for o in outputs if o not in STRESSES]
    style = {o: STYLES[i % len(STYLES)] for i, o in enumerate(outputs)}
    names = display_names(results)
    colour, k = {}, 0
    for label, res in results:
        if res["model"] == "kinetic" and len(results) > 1 and "contact" not in res:
            colour[label] = KINETIC_COLOUR
        else:
            colour[label], k = COLOURS[k % len(COLOURS)], k + 1
    labels = [label for label, _ in results]
    reference = _reference(results)
    compared = [lb for lb, r in results if lb != reference and not _is_kinetic(r, results)]
    kinetic = [lb for lb, r in results if lb != reference and _is_kinetic(r, results)]
    sims = [p for p in simulation if any(abs(p["epsilon"] - e) < 1e-9 for e in eps)]
    ratio_points = [p for p in sims if p["law"] in (None, reference)]
    panels = ([("value", stresses)] if stresses else []) + [("value", [o]) for o in others]
    if compared:
        panels.append(("difference", outputs))
    if (kinetic and stresses) or ratio_points:
        panels.append(("ratio", stresses))
    heights = [3.0 if kind == "value" and set(outs) <= set(STRESSES) else 1.5 if kind == "value" else 2.0
               for kind, outs in panels]
    fig = Figure(figsize=(9.5, 1.2 + sum(heights)), layout="constrained")
    axes = fig.subplots(len(panels), 1, sharex=True, height_ratios=heights, squeeze=False)[:, 0]
    by_label = dict(results)
    C = scene.concentration
    title = scene.name + (f"  (ε = {number(eps[0])})" if eps.size == 1 and "ε" not in scene.name
                          and "epsilon" not in scene.name else "")
    fig.suptitle(title, fontsize=11, parse_math=False)  # a scene name is text, never mathtext
    for ax, (kind, outs) in zip(axes, panels):
        ax.grid(True, which="both", alpha=0.3)
        ends = []  # (C, curve, text): each curve's epsilon, written at its right end
        if kind == "value":
            log = set(outs) <= set(STRESSES)
            kept = []
            for label in labels:
                for o in outs:
                    for i, e in zip(shown, eps):
                        y = np.asarray(by_label[label]["values"][o][i], dtype=float)
                        # the first model widest: a model drawn over it (paper over exact) leaves it seen
                        wide = label == labels[0] and len(labels) > 1 and "contact" not in by_label[label]
                        ax.plot(C, y, ls=style[o], color=colour[label], lw=2.8 if wide else 1.4)
                        kept.append(y)
                        if eps.size > 1 and label == labels[0]:
                            ends.append((C, y, f"ε = {number(e)}"))
            points = [p for p in sims if any(o in p for o in outs)]
            _points(ax, points, outs, kept, log, lambda p, o: (p[o], p[f"{o}_err"]),
                    lambda p: "k" if p["law"] is None else colour[p["law"]], unit="")
            unit = UNIT_TEXT[outs[0]]
            ax.set_ylabel(f"{', '.join(HUMAN[o][0] for o in outs)}\n[{unit}]" if log else
                          f"{HUMAN[outs[0]][0]} [{unit}]")
            if log:
                ax.set_yscale("log")
            entries = _entries(labels, names, colour, outs if len(outs) > 1 or log else [], style, points, outs,
                               eps.size > 1)
            _legend(ax, entries, _legend_title(results, eps))
            _end_labels(ax, ends)
        elif kind == "difference":
            ref = by_label[reference]["values"]
            for label in compared:
                for o in outs:
                    for i, e in zip(shown, eps):
                        with np.errstate(divide="ignore", invalid="ignore"):
                            d = 100 * (np.asarray(by_label[label]["values"][o][i], float) / np.asarray(ref[o][i], float) - 1)
                        ax.plot(C, d, ls=style[o], color=colour[label], lw=1.4)
                        if eps.size > 1 and label == compared[0]:
                            ends.append((C, d, f"ε = {number(e)}"))
            ax.axhline(0.0, color="k", lw=0.6)
            ax.set_ylabel("difference [%]")
            _legend(ax, _entries(compared, names, colour, outs, style, [], outs, eps.size > 1),
                    f"model / {names[reference]} − 1")
            _end_labels(ax, ends)
        else:
            ref = by_label[reference]["values"]
            kept = []
            for label in kinetic:
                for o in outs:
                    for i in shown:
                        with np.errstate(divide="ignore", invalid="ignore"):
                            r = np.asarray(by_label[label]["values"][o][i], float) / np.asarray(ref[o][i], float)
                        ax.plot(C, r, ls=style[o], color=colour[label], lw=1.4)
                        kept.append(r)
            ax.axhline(1.0, color="k", lw=0.6)
            kept.append(np.array([1.0]))
            _points(ax, ratio_points, outs, kept, True, lambda p, o: p["ratio"][o], lambda p: "k", unit="×")
            ax.set_yscale("log")
            _ratio_ticks(ax)
            ax.set_ylabel(f"ratio to {names[reference]}")
            _legend(ax, _entries(kinetic, names, colour, outs, style, ratio_points, outs, eps.size > 1),
                    f"over {names[reference]}")
    axes[-1].set_xlabel("area concentration C")
    note = _shown_note(scene)
    if note:
        fig.supxlabel(note, fontsize=7)
    return fig


def simulation_points(scene, results) -> list[dict]:
    """The committed LAMMPS points (roughdisks/data/dem.csv: collisional stresses) the scene's
    figure draws, at its epsilon values, within its concentration range and at its contact law (the report's law: mu = inf; a contact
    scene: each (mu, B = 0, K = 1/2) it runs, mu = inf matching the dataset's 1e6), in the
    scene's stress outputs and units, each {"epsilon", "concentration", "mu" (the simulated
    value), "law" (the result's label it belongs to; None: the report's law), "rapid_flow",
    output: value, output_err: its standard error, "ratio": {output: value / theory}} (the
    ratio to the figure's reference model, or the law's own result)."""
    from .dem import INFINITE_MU
    from .validation import load, rapid_flow

    outs = [o for o in scene.outputs if o in STRESSES]
    if not outs:
        return []
    try:
        rows = load()
    except FileNotFoundError:
        return []
    laws = {lb: r["contact"] for lb, r in results if "contact" in r}
    reference = _reference(results)
    by_label = dict(results)
    points = []
    for r in rows:
        if (not any(abs(r["epsilon"] - e) < 1e-9 for e in scene.epsilon)
                or not scene.concentration.min() <= r["concentration"] <= scene.concentration.max()):
            continue
        infinite = r["mu"] >= INFINITE_MU
        if laws:
            match = [lb for lb, (mu, B, K) in laws.items() if B == 0.0 and K == 0.5
                     and (mu == math.inf if infinite else mu == r["mu"])]
            if not match:
                continue
            law = match[0]
        elif infinite:
            law = None
        else:
            continue
        scale = (scene.rho_s * scene.d * r["concentration"] * scene.D**2 * scene.shear_rate**2
                 if any(o in DIMENSIONAL for o in outs) else 1.0)
        p = {"epsilon": r["epsilon"], "concentration": r["concentration"], "mu": r["mu"], "law": law,
             "rapid_flow": bool(rapid_flow([dict(r, mu=INFINITE_MU)]))}  # its rule, at any mu
        for o in outs:
            star = DIMENSIONAL.get(o, o)
            k = scale if o in DIMENSIONAL else 1.0
            p[o], p[f"{o}_err"] = k * r[star], k * r[f"{star}_err"]
        theory = theory_at(scene, by_label[law if law is not None else reference], r["epsilon"], r["concentration"])
        p["ratio"] = {o: p[o] / theory[o] for o in outs}
        points.append(p)
    return points


def theory_at(scene, res: dict, epsilon: float, concentration: float) -> dict:
    """The scene's outputs of one result's model (and contact law) at one (epsilon, C)."""
    from .api import evaluate

    contact = dict(zip(("mu", "B", "K"), res["contact"])) if "contact" in res else {}
    choices = scene.choices if "contact" in res and res["model"] != "kinetic" else {}
    raw = evaluate(epsilon, concentration, model=res["model"], **({"Co": scene.Co} if res["model"] != "kinetic"
                                                                      else {}), **contact, **choices).as_dict()
    out = scene_outputs(scene, raw, np.float64(epsilon), np.float64(concentration))
    return {o: float(v) for o, v in out.items()}


def _is_kinetic(res, results) -> bool:
    """The kinetic model beside the report's models: other physics, compared by ratio."""
    return res["model"] == "kinetic" and "contact" not in res and len(results) > 1


def _reference(results) -> str:
    """The label compared against: exact's (at mu = inf when the scene has it) or the last."""
    labels = [lb for lb, _ in results]
    for lb, r in results:
        if r["model"] == "exact" and "contact" not in r:
            return lb
    for lb, r in results:
        if "contact" in r and r["contact"][0] == math.inf and r["contact"][1:] == (0.0, 0.5):
            return lb
    return labels[-1]


def display_names(results) -> dict:
    """{label: legend name}: the model, or for contact laws only what varies (μ = 0.1)."""
    laws = [r["contact"] for _, r in results if "contact" in r]
    if not laws:
        return {lb: lb for lb, _ in results}
    varies = [len({law[j] for law in laws}) > 1 for j in range(3)] if len(laws) > 1 else [True, False, False]
    out = {}
    for lb, r in results:
        parts = [f"{n} = {number(v)}" for n, v, keep in zip(("μ", "B", "K"), r["contact"], varies) if keep]
        out[lb] = ", ".join(parts) or r["model"]
    return out


def _legend_title(results, eps) -> str:
    """What every entry shares: the epsilon value, a contact law's fixed parts and model."""
    parts = [f"ε = {number(eps[0])}"] if eps.size == 1 else []
    laws = [r["contact"] for _, r in results if "contact" in r]
    if laws:
        model = results[0][1]["model"]
        fixed = [f"{n} = {number(laws[0][j])}" for j, n in enumerate(("μ", "B", "K"))
                 if len({law[j] for law in laws}) == 1 and (len(laws) > 1 or j > 0)]
        parts = [model, *fixed, *parts]
    return ", ".join(parts)


def _entries(labels, names, colour, outs, style, points, point_outs, several_eps: bool) -> list:
    """Legend proxies: a colour per model, a line style per output, a marker per simulated output."""
    from matplotlib.lines import Line2D

    entries = [(Line2D([], [], color=colour[lb], lw=2), names[lb]) for lb in labels]
    entries += [(Line2D([], [], color="0.3", ls=style[o], lw=1.4), human(o)) for o in outs if labels]
    at = sorted({p["epsilon"] for p in points})
    where = f" (ε = {', '.join(map(number, at))})" if several_eps else ""
    for o in point_outs:
        if any(o in p and p["rapid_flow"] for p in points):
            entries.append((Line2D([], [], color="k", marker=MARKERS[o], ls="none", ms=5),
                            f"LAMMPS {HUMAN[o][0]}, collisional{where}"))
    if any(not p["rapid_flow"] for p in points):
        entries.append((Line2D([], [], color="k", marker="^", ls="none", ms=6, mfc="w"),
                        "LAMMPS, C > 0.7: not rapid flow\n(lattice unmelted), off the scale"))
    return entries


def _legend(ax, entries, title: str) -> None:
    if entries:
        ax.legend(*zip(*entries), title=title or None, fontsize=7, title_fontsize=7,
                  loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0, frameon=False)


def _end_labels(ax, ends) -> None:
    """Each curve's label at its right end, skipping one that would sit on a label already
    placed (closer than 4 % of the axis' height: curves of several epsilon that coincide)."""
    log = ax.get_yscale() == "log"
    lo, hi = (np.log10(v) if log else v for v in ax.get_ylim())
    placed = []
    for C, y, text in ends:
        ok = np.isfinite(y) & ((y > 0) if log else True)
        if not ok.any():
            continue
        j = np.flatnonzero(ok)[-1]
        at = np.log10(y[j]) if log else y[j]
        if any(abs(at - p) < 0.04 * abs(hi - lo) for p in placed):
            continue
        placed.append(at)
        ax.annotate(text, (C[j], y[j]), xytext=(3, 0), textcoords="offset points", fontsize=6,
                    va="center", annotation_clip=False)


def _points(ax, points, outs, kept, log, value, colour, unit: str) -> None:
    """Simulation points with error bars; those not in rapid flow kept off the scale when
    they lie above what the rest spans (a triangle on the top edge, the value beside it)."""
    on = [(p, o) for p in points for o in outs if o in p and p["rapid_flow"]]
    span = [np.asarray(v, float).ravel() for v in kept]
    for p, o in on:
        v = value(p, o)
        y, err = v if isinstance(v, tuple) else (v, 0.0)
        span.append(np.array([y - err, y + err]))
    values = np.concatenate(span) if span else np.array([1.0])
    values = values[np.isfinite(values) & ((values > 0) if log else True)]
    lo, hi = (values.min(), values.max()) if values.size else (1.0, 1.0)
    if log:
        top, bottom = hi * HEADROOM, lo / HEADROOM ** 0.5
    else:
        pad = 0.1 * (hi - lo) or 0.1 * abs(hi) or 1.0
        top, bottom = hi + 2 * pad, lo - pad
    ax.set_ylim(bottom, top)
    for p, o in on:
        v = value(p, o)
        y, err = v if isinstance(v, tuple) else (v, 0.0)
        ax.errorbar([p["concentration"]], [y], yerr=[err], fmt=MARKERS[o], ms=4, capsize=2, color=colour(p))
    off = [(p, o) for p in points for o in outs if o in p and not p["rapid_flow"]]
    several = len({p["epsilon"] for p in points}) > 1
    edge = {}  # (C, top or bottom edge) -> lines of text
    for p, o in off:
        v = value(p, o)
        y = v[0] if isinstance(v, tuple) else v
        if bottom <= y <= top:
            ax.plot([p["concentration"]], [y], marker="^", ms=6, mfc="w", color=colour(p), ls="none")
            continue
        at = 1.0 if y > top else 0.0
        ax.plot([p["concentration"]], [at], marker="^" if at else "v", ms=6, mfc="w", color=colour(p), ls="none",
                transform=ax.get_xaxis_transform(), clip_on=False)  # x in data, y in axes
        edge.setdefault((p["concentration"], at), []).append(
            f"{HUMAN[o][0]} {number(y)}{unit}" + (f" (ε = {number(p['epsilon'])})" if several else ""))
    for (C, at), text in sorted(edge.items()):
        ax.annotate("\n".join(text), (C, at), xycoords=ax.get_xaxis_transform(), xytext=(-5, -2 if at else 2),
                    textcoords="offset points", ha="right", va="top" if at else "bottom", fontsize=6)


def _ratio_ticks(ax) -> None:
    """Labelled ratios 1×, 1.5×, 2×, 3×, 5× ... in the axis' range; no unlabelled minor ticks."""
    from matplotlib.ticker import FixedLocator, FuncFormatter, NullLocator

    lo, hi = ax.get_ylim()
    ticks = [t for t in RATIO_TICKS if lo <= t <= hi]
    if len(ticks) > 8:  # a wide range: the 1-2-5 values only
        ticks = [t for t in ticks if f"{t:g}".lstrip("0.")[0] in "125"]
    ax.yaxis.set_major_locator(FixedLocator(ticks))
    ax.yaxis.set_major_formatter(FuncFormatter(lambda t, _pos: f"{t:g}×"))
    ax.yaxis.set_minor_locator(NullLocator())




def save(path, scene, results, simulation) -> None:
    """Build the figure and write it as PNG (120 dpi) to ``path``."""
    build(scene, results, simulation).savefig(path, dpi=120, format="png")
