"""Scenes: what a user wants computed, and `roughdisks run`.

A scene is a TOML file::

    [scene]
    name = "ice floes on a river"
    outputs = ["T21", "T22"]       # v_prime w_prime R T21_star T22_star Tr_over_Tt, or T21 T22 (N/m)
    accuracy = 1e-4                # relative; or  model = "paper"  or  models = ["paper", "exact"]

    [material]
    epsilon = 0.5                  # a number, a list, or { start = 0, stop = 1, count = 11 }
    mu = [0.1, 0.5]                # optional contact law (Walton's): friction in [0, inf],
    B = 0.0                        #   slip ratio in [-1, 1], K in (0, 1]; a number, list or
    K = 0.5                        #   range each, every combination run; needs model = "exact"

    [geometry]                     # needed for T21 and T22 only
    D = 5.0                        # disk diameter (m)
    d = 0.5                        # thickness (m)
    rho_s = 917.0                  # density (kg/m^3)

    [flow]
    concentration = { start = 0.3, stop = 0.8, count = 51 }
    shear_rate = 1e-3              # du/dx2 (1/s), needed for T21 and T22 only
    Co = 0.906                     # optional

    [output]
    dir = "scene-output"           # relative to the current folder; default ./roughdisks-<file name>/
    formats = ["csv", "json", "png"]
    chunks = 1000000               # optional: evaluate the grid chunked with dask

`run` derives only the steps the outputs need (T21* needs dM1, dE and the
closure, not dM2 or w'), through the content-keyed step cache, picks the
cheapest rung whose committed error is within ``accuracy`` over the scene's
epsilon range, evaluates the epsilon x C grid, and writes the files all at
once (into a temporary folder, then renamed), or nothing.  With ``chunks``
the CSV is written one band of epsilon rows at a time, and grids over 10^5
points keep their values out of the JSON and skip the plot (drawn by
:mod:`roughdisks.figure`, with the committed LAMMPS points, which the CSV and JSON
then hold too).  output.dir is relative to the current folder; without one,
./roughdisks-<scene file name>/.  The generated
functions use only numpy ufuncs and arithmetic, which dask (and CuPy, through
the same ufunc protocol; not tested here, no GPU) dispatch to themselves.
"""

from __future__ import annotations

import csv
import math
import tomllib
import types
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path

import numpy as np

from .api import CHOICES, CO_DEFAULT, CO_MAX, format_bound
from .shown import DIMENSIONAL, _shown_note, scene_outputs, shown_epsilons
from .files import OutputFolder, check_folder, json_input, json_text, write_file
from .kinetic import CHI_MAX, CLOSURES, G0
from .kinetic import OUTPUTS as KINETIC_OUTPUTS

DIMENSIONLESS = ("v_prime", "w_prime", "R", "T21_star", "T22_star", "Tr_over_Tt")
FORMATS = ("csv", "json", "png")
KEYS = {
    "scene": {"name", "outputs", "accuracy", "model", "models", "weighting", "spins", "distribution", "rate",
              "closure", "g0"},
    "material": {"epsilon", "mu", "B", "K"},
    "geometry": {"D", "d", "rho_s"},
    "flow": {"concentration", "shear_rate", "Co"},
    "output": {"dir", "formats", "chunks"},
}
UNITS = {"T21": "N/m", "T22": "N/m"}
#: chunked grids up to this size are computed once and kept in memory (JSON values, plot);
#: larger ones are computed and written one band of epsilon rows at a time
IN_MEMORY_POINTS = 10**5
#: the most values one axis may have (10^7: a CSV of 10^7 rows is already ~0.5 GB)
MAX_COUNT = 10**7
#: memory an unchunked grid may take; larger ones need output.chunks
MEMORY_BUDGET = 2**30
#: bytes per grid point and model when evaluated in memory (inputs, the nine
#: outputs and their temporaries, the scene's outputs): an upper estimate (measured
#: peak: 205 MiB at 1.44e6 points, model exact, CSV or PNG)
BYTES_PER_POINT = 8 * 40
#: and per value of results.json (the Python floats of tolist() and the encoder's
#: pieces): measured 160 B (1.52 GB peak at 1.44e6 points x 6 outputs with JSON,
#: where BYTES_PER_POINT alone estimated 0.43 GiB; 6.4e5 points: estimated 0.91 GiB,
#: peak 0.71 GiB)
JSON_BYTES_PER_VALUE = 200
#: the smallest accuracy a scene may ask for: the exact model is certified to
#: 1e-13 relative against 30-digit references by the test suite
MIN_ACCURACY = 1e-13


class SceneError(ValueError):
    """A scene that cannot be run; the message names the key and what was expected."""


@dataclass(frozen=True)
class Scene:
    name: str
    outputs: tuple[str, ...]
    epsilon: np.ndarray
    concentration: np.ndarray
    Co: float = CO_DEFAULT
    accuracy: float | None = None
    models: tuple[str, ...] = ()
    D: float | None = None
    d: float | None = None
    rho_s: float | None = None
    shear_rate: float | None = None
    out_dir: Path = Path("roughdisks-scene")
    formats: tuple[str, ...] = FORMATS
    chunks: int | None = None
    #: (mu, B, K) combinations of Walton's law; () is the report's law (mu = inf, B = 0, K = 1/2)
    #: and the report's closure choices, evaluated by the generated model
    contact: tuple[tuple[float, float, float], ...] = ()
    #: closure choices other than the report's: weighting, spins, distribution
    choices: dict = field(default_factory=dict)
    #: the kinetic model's closure= and g0= (scene.closure, scene.g0) where not its defaults
    kinetic: dict = field(default_factory=dict)

    @property
    def star_outputs(self) -> tuple[str, ...]:
        """The dimensionless outputs the scene needs derived."""
        return tuple(dict.fromkeys(DIMENSIONAL.get(o, o) for o in self.outputs))


# --------------------------------------------------------------------------- parsing

def _fail(where: str, key: str, expected: str, got) -> SceneError:
    return SceneError(f"{where}: {key}: expected {expected}; got {got!r}")


def _number(where, key, value, lo=-math.inf, hi=math.inf, lo_open=False, hi_open=False):
    rng = f"{'(' if lo_open else '['}{format_bound(lo)}, {format_bound(hi)}{')' if hi_open else ']'}"
    finite = math.isfinite(value) or (value == math.inf == hi and not hi_open) if isinstance(value, float) else True
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not finite:
        raise _fail(where, key, f"a number in {rng}", value)
    if value < lo or value > hi or (lo_open and value == lo) or (hi_open and value == hi):
        raise _fail(where, key, f"a number in {rng}", value)
    return float(value)


def _values(where, key, value, lo, hi, lo_open, hi_open) -> np.ndarray:
    """A number, a list of numbers, or {start, stop, count}, each within the range."""
    expected = "a number, a list of numbers, or a table {start, stop, count}"
    if isinstance(value, dict):
        if set(value) != {"start", "stop", "count"}:
            raise _fail(where, key, "a table with exactly the keys start, stop, count", value)
        start = _number(where, f"{key}.start", value["start"], lo, hi, lo_open, hi_open)
        stop = _number(where, f"{key}.stop", value["stop"], lo, hi, lo_open, hi_open)
        count = value["count"]
        if isinstance(count, bool) or not isinstance(count, int) or not 1 <= count <= MAX_COUNT:
            raise _fail(where, f"{key}.count", f"an integer in [1, {MAX_COUNT:.0e}]", count)
        return decimal_grid(start, stop, count)
    if isinstance(value, list):
        if not value:
            raise _fail(where, key, expected + " (the list is empty)", value)
        return np.array([_number(where, f"{key}[{i}]", v, lo, hi, lo_open, hi_open) for i, v in enumerate(value)])
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        return np.array([_number(where, key, value, lo, hi, lo_open, hi_open)])
    raise _fail(where, key, expected, value)


def decimal_grid(start: float, stop: float, count: int) -> np.ndarray:
    """np.linspace(start, stop, count), each value replaced by the float nearest its decimal
    value start + i (stop - start) / (count - 1) at 12 significant digits when that is within
    4 ulps of it: 0.29, not linspace's 0.29000000000000004, is evaluated and written (the
    point the user named; at most 4 ulps from linspace's)."""
    grid = np.linspace(start, stop, count)
    scale = max(abs(start), abs(stop))
    if scale == 0 or not math.isfinite(scale):
        return grid
    digits = 11 - math.floor(math.log10(scale))
    with np.errstate(over="ignore", invalid="ignore"):
        snapped = np.round(grid, digits)
    return np.where(np.abs(snapped - grid) <= 4 * np.spacing(grid), snapped, grid)


def parse_scene(data: dict, where: str = "scene", base: Path | None = None,
                default_dir: str = "roughdisks-scene") -> Scene:
    """Validate a scene's TOML data; every error names the key and what was expected.
    output.dir (default ``default_dir``) is relative to ``base`` (default: the current folder)."""
    from .models import all_models

    for table, value in data.items():
        if table not in KEYS:
            raise _fail(where, table, f"one of the tables [{'], ['.join(KEYS)}]", table)
        if not isinstance(value, dict):
            raise _fail(where, table, "a table", value)
        for key in value:
            if key not in KEYS[table]:
                raise _fail(where, f"{table}.{key}", f"one of the keys {', '.join(sorted(KEYS[table]))}", key)
    sc, mat, geo, flow, out = (data.get(t, {}) for t in ("scene", "material", "geometry", "flow", "output"))

    outputs = sc.get("outputs")
    allowed = DIMENSIONLESS + tuple(DIMENSIONAL)
    if not isinstance(outputs, list) or not outputs or not all(isinstance(o, str) for o in outputs):
        raise _fail(where, "scene.outputs", f"a non-empty list of output names from {', '.join(allowed)}", outputs)
    for o in outputs:
        if o not in allowed:
            raise _fail(where, "scene.outputs", f"output names from {', '.join(allowed)}", o)

    chosen = [k for k in ("accuracy", "model", "models") if k in sc]
    if len(chosen) != 1:
        raise _fail(where, "scene", "exactly one of the keys accuracy, model, models", chosen or "none")
    accuracy, models = None, ()
    if "accuracy" in sc:
        accuracy = sc["accuracy"]
        if isinstance(accuracy, (int, float)) and not isinstance(accuracy, bool) and 0 < accuracy < MIN_ACCURACY:
            raise _fail(where, "scene.accuracy", f"a number in [{MIN_ACCURACY:g}, 1] (the exact model is "
                        f"certified to {MIN_ACCURACY:g} relative; nothing can promise less)", accuracy)
        accuracy = _number(where, "scene.accuracy", accuracy, 0.0, 1.0, lo_open=True)
    else:
        names = [sc["model"]] if "model" in sc else sc["models"]
        key = "scene.model" if "model" in sc else "scene.models"
        if not isinstance(names, list) or not names:
            raise _fail(where, key, "a model name or a non-empty list of them", names)
        from .api import current_name

        names = [current_name(m) for m in names]

        for m in names:
            if m not in all_models():
                raise _fail(where, key, f"model names from {', '.join(all_models())}", m)
        if "kinetic" in names:
            missing = [o for o in outputs if DIMENSIONAL.get(o, o) not in KINETIC_OUTPUTS]
            if missing:
                raise _fail(where, "scene.outputs", f"outputs the kinetic model has ({', '.join(KINETIC_OUTPUTS)})",
                            missing[0])
        models = tuple(dict.fromkeys(names))  # a model named twice is run once

    if "epsilon" not in mat:
        raise _fail(where, "material.epsilon", "restitution values in [0, 1]", "missing")
    epsilon = _values(where, "material.epsilon", mat["epsilon"], 0.0, 1.0, False, False)
    Co = _number(where, "flow.Co", flow.get("Co", CO_DEFAULT), 0.0, CO_MAX, lo_open=True)
    if "concentration" not in flow:
        raise _fail(where, "flow.concentration", f"area concentrations in (0, {Co:g})", "missing")
    concentration = _values(where, "flow.concentration", flow["concentration"], 0.0, Co, True, True)

    choices = {}
    for key, allowed in CHOICES.items():
        if key in sc:
            if sc[key] not in allowed:
                raise _fail(where, f"scene.{key}", f"one of {', '.join(map(repr, allowed))}", sc[key])
            if sc[key] != allowed[0]:
                choices[key] = sc[key]
    kinetic = _kinetic_choices(where, sc, models)
    from .api import PRESETS

    for m in models:  # a named combination's choices given otherwise (the report's too)
        for key, value in PRESETS.get(m, ("", {}))[1].items():
            if key in sc and sc[key] != value:
                raise _fail(where, f"scene.{key}", f"{value!r} with model {m!r}, which fixes it", sc[key])
    formats = out.get("formats", list(FORMATS))
    if not isinstance(formats, list) or not formats or any(f not in FORMATS for f in formats):
        raise _fail(where, "output.formats", f"a non-empty list from {', '.join(FORMATS)}", formats)
    # bytes per grid point and model unchunked: the arrays, and results.json's values
    per_point = BYTES_PER_POINT + JSON_BYTES_PER_VALUE * len(set(outputs)) * ("json" in formats)
    contact = _contact(where, mat, models, out.get("chunks"), choices, epsilon.size * concentration.size, per_point)

    dims = {}
    needs_dims = any(o in DIMENSIONAL for o in outputs)
    for table, key in (("geometry", "D"), ("geometry", "d"), ("geometry", "rho_s"), ("flow", "shear_rate")):
        source = geo if table == "geometry" else flow
        if key in source:
            dims[key] = _number(where, f"{table}.{key}", source[key], 0.0, math.inf, lo_open=True, hi_open=True)
        elif needs_dims:
            raise _fail(where, f"{table}.{key}", "a positive number (the outputs T21, T22 need it)", "missing")

    out_dir = out.get("dir", default_dir)
    if not isinstance(out_dir, str) or not out_dir:
        raise _fail(where, "output.dir", "a folder name", out_dir)
    chunks = out.get("chunks")
    if chunks is not None and (isinstance(chunks, bool) or not isinstance(chunks, int) or chunks < 1):
        raise _fail(where, "output.chunks", "a positive integer (points per dask chunk)", chunks)
    name = sc.get("name", "scene")
    if not isinstance(name, str):
        raise _fail(where, "scene.name", "a string", name)
    points = epsilon.size * concentration.size
    need = points * per_point * max(1, len(models), len(contact))
    if chunks is None and need > MEMORY_BUDGET:
        raise _fail(where, "output.chunks", f"a chunk size: {epsilon.size} x {concentration.size} = {points} points "
                    f"need about {need / 2**30:.1f} GiB in memory (limit {MEMORY_BUDGET / 2**30:g} GiB unchunked)",
                    "missing")
    path = Path(out_dir)
    return Scene(name=name, outputs=tuple(dict.fromkeys(outputs)), epsilon=epsilon, concentration=concentration,
                 Co=Co, accuracy=accuracy, models=models, out_dir=path if base is None else base / path,
                 formats=tuple(dict.fromkeys(formats)), chunks=chunks, contact=contact, choices=choices,
                 kinetic=kinetic, **dims)


def _kinetic_choices(where: str, sc: dict, models: tuple) -> dict:
    """scene.closure (a name of kinetic.CLOSURES) and scene.g0 (a name of kinetic.G0, or the
    contact value itself, a number in [1, CHI_MAX]): the kinetic model's, as roughdisks.evaluate
    takes them; only with a scene that names the kinetic model."""
    given = {k: sc[k] for k in ("closure", "g0") if k in sc}
    if given and "kinetic" not in models:
        raise _fail(where, f"scene.{next(iter(given))}", "no such key unless the scene names model \"kinetic\"",
                    given[next(iter(given))])
    if given.get("closure", CLOSURES[0]) not in CLOSURES:
        raise _fail(where, "scene.closure", f"one of {', '.join(map(repr, CLOSURES))}", given["closure"])
    g0 = given.get("g0", G0[0])
    if g0 not in G0:
        number = isinstance(g0, (int, float)) and not isinstance(g0, bool) and math.isfinite(g0)
        if not (number and 1 <= g0 <= CHI_MAX):
            raise _fail(where, "scene.g0", f"{' or '.join(map(repr, G0))}, or a contact value in [1, {CHI_MAX:g}]",
                        g0)
        given["g0"] = float(g0)
    return {k: v for k, v in given.items() if v != {"closure": CLOSURES[0], "g0": G0[0]}[k]}


def _contact(where, mat, models, chunks, choices, points: int, per_point: int) -> tuple:
    """Every (mu, B, K) combination of material.mu, .B, .K; () when the scene asks for the
    report's law and choices only (the generated model then runs).  Otherwise the
    run-time path (roughdisks.friction): model "exact" or "exact_flux_maxwellian" or "kinetic", unchunked,
    within MEMORY_BUDGET for all combinations together (refused before any is built)."""
    from .api import B_MAX, K_MIN, MU_MIN

    runtime = bool(choices) or models in (("exact_flux_maxwellian",), ("kinetic",))
    if not {"mu", "B", "K"} & set(mat) and not runtime:
        return ()
    values = [_values(where, f"material.{k}", mat.get(k, d), lo, hi, False, False)
              for k, d, lo, hi in (("mu", math.inf, 0.0, math.inf), ("B", 0.0, -1.0, 1.0), ("K", 0.5, K_MIN, 1.0))]
    # the ranges evaluate() refuses inside (see api._contact)
    for key, v, lo, hi, valid in (("mu", values[0], 0.0, MU_MIN, f"0 or a number in [{MU_MIN:g}, inf]"),
                                  ("B", values[1], B_MAX, 1.0, f"a number in [-1, {B_MAX:g}] or 1")):
        bad = v[(v > lo) & (v < hi)]
        if bad.size:
            raise _fail(where, f"material.{key}", valid, float(bad[0]))
    n = math.prod(v.size for v in values)
    if n * points * per_point > MEMORY_BUDGET:
        raise _fail(where, "material.mu, B, K", f"at most {MEMORY_BUDGET / 2**30:g} GiB in memory (contact scenes "
                    f"are evaluated unchunked): {n} (mu, B, K) x {points} (epsilon, C) points need about "
                    f"{n * points * per_point / 2**30:.3g} GiB", "too many")
    combos = tuple(dict.fromkeys((float(m), float(b), float(k)) for m in values[0] for b in values[1]
                                 for k in values[2]))
    if combos == ((math.inf, 0.0, 0.5),) and not runtime:
        return ()
    if models not in (("exact",), ("exact_flux_maxwellian",), ("kinetic",)) or (models == ("kinetic",) and choices):
        raise _fail(where, "scene.model", 'model = "exact", "exact_flux_maxwellian" or "kinetic" (material.mu, B, K and '
                    "closure choices other than the report's are evaluated at run time for these only; the kinetic "
                    "model takes no closure choices of the report's framework)", list(models) or "accuracy")
    if chunks is not None:
        raise _fail(where, "output.chunks", "no chunks with material.mu, B, K or closure choices (evaluated in "
                    "memory)", chunks)
    return combos


def contact_label(mu: float, B: float, K: float, model: str = "exact", choices: dict | None = None) -> str:
    """A run-time combination's key in results.json: exact(mu=..,B=..,K=..[,choices])."""
    extra = "".join(f",{k}={v}" for k, v in (choices or {}).items())
    return f"{model}(mu={mu:g},B={B:g},K={K:g}{extra})"


def with_choices(model: str, choices: dict) -> str:
    """results.csv's model column: the model, and closure choices other than the report's:
    exact(weighting=flux,distribution=maxwellian)."""
    return f"{model}({','.join(f'{k}={v}' for k, v in choices.items())})" if choices else model


def load_scene(path: str | Path | None = None) -> Scene:
    """Read a scene file; None is the built-in default.  Output goes to output.dir, relative
    to the current folder; without one to ./roughdisks-<file name without .toml>/ (the
    built-in scene: ./roughdisks-scene/)."""
    default_dir = "roughdisks-scene"
    if path is None:
        text = resources.files("roughdisks").joinpath("data/default_scene.toml").read_text()
        where = "built-in scene"
    else:
        path = Path(path)
        try:
            text = path.read_text(encoding="utf-8")
        except OSError as exc:
            raise SceneError(f"{path}: cannot read the scene file ({exc.strerror})") from None
        except UnicodeDecodeError as exc:
            raise SceneError(f"{path}: not UTF-8 text (byte {exc.start}: {exc.reason})") from None
        where, default_dir = str(path), f"roughdisks-{path.stem}"
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise SceneError(f"{where}: not valid TOML ({exc})") from None
    return parse_scene(data, where, default_dir=default_dir)


# --------------------------------------------------------------------------- model choice

def choose_model(scene: Scene) -> list[tuple[str, str]]:
    """[(model, why)]: the scene's named models, or the cheapest rung within its accuracy.

    Cost: the generated operation count of the outputs the scene needs.  Error:
    the committed maximum relative error against `exact` over the epsilon bins
    that the scene's epsilon range touches, for every output it needs.
    """
    if scene.models:
        return [(m, "named in the scene") for m in scene.models]
    from .models import ladder_errors, load_model

    data = ladder_errors()
    nbins = data["grid"]["bins"]
    lo = min(int(scene.epsilon.min() * nbins), nbins - 1)
    hi = min(int(scene.epsilon.max() * nbins), nbins - 1)
    # a point on a bin edge belongs to both bins: include the lower neighbour
    if scene.epsilon.min() * nbins == lo and lo > 0:
        lo -= 1
    fits, best = [], None
    import roughdisks.generated

    for name in roughdisks.generated.LADDER:  # not the printed transcription, not other closure choices
        rung = data["rungs"][name]
        err = max(max(rung[o]["bins"][lo:hi + 1]) for o in scene.star_outputs)
        ops = load_model(name).OPERATION_COUNT
        cost = sum(ops[o] for o in scene.star_outputs)
        if best is None or err < best[1]:
            best = (name, err)
        if err <= scene.accuracy:
            fits.append((cost, name, err))
    span = f"epsilon in [{scene.epsilon.min():g}, {scene.epsilon.max():g}]"
    if not fits:
        raise SceneError(
            f"scene.accuracy: no model reaches {scene.accuracy:g} on {', '.join(scene.star_outputs)} over {span}; "
            f"the most accurate, {best[0]}, reaches {best[1]:.2g}")
    cost, err, name = min((c, e, n) for c, n, e in fits)  # ties: the more accurate
    return [(name, f"cheapest model ({cost} operations) whose error against exact, {err:.2g}, is within "
                   f"{scene.accuracy:g} on {', '.join(scene.star_outputs)} over {span}")]


# --------------------------------------------------------------------------- derivation and evaluation

@dataclass
class Derived:
    """The module derived for a scene, and which steps ran or came from the cache."""

    module: types.ModuleType
    executed: list = field(default_factory=list)
    cached: list = field(default_factory=list)


def derive_for(model: str, outputs, progress=None) -> Derived:
    """Derive and generate only ``outputs`` of ``model`` (cached steps), as a module."""
    from .derivation.codegen import load_source, render_model
    from .derivation.model import derive
    from .derivation.config import MODELS
    from .derivation.steps import Pipeline

    pipeline = Pipeline(MODELS[model], progress=progress)
    module = load_source(render_model(derive(MODELS[model], outputs, pipeline)), model)
    return Derived(module, pipeline.executed, pipeline.cached)


def evaluate_grid(module, scene: Scene, xp=np):
    """{output: array over (epsilon, concentration)}; with dask, a lazy dask array."""
    if xp is np:
        E, C = np.meshgrid(scene.epsilon, scene.concentration, indexing="ij")
    else:
        n = max(1, int(math.sqrt(scene.chunks)))
        E = xp.from_array(scene.epsilon, chunks=n)[:, None] + xp.zeros((1, scene.concentration.size), chunks=(1, n))
        C = xp.from_array(scene.concentration, chunks=n)[None, :] + xp.zeros((scene.epsilon.size, 1), chunks=(n, 1))
    return E, C, scene_outputs(scene, module.evaluate(E, C, scene.Co), E, C)


def _write_csv(path: Path, models_results, progress_bar: bool, simulation=()):
    """results.csv: a row per (model, [mu, B, K,] epsilon, C), then the simulation points drawn
    in the figure (model LAMMPS, with the outputs' standard errors in <output>_err columns)."""
    from tqdm import tqdm

    first = models_results[0][1]
    outs = first["outputs"]
    contact = "contact" in first
    errs = [o for o in outs if any(o in p for p in simulation)]
    with open(path, "w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow(["model", *(("mu", "B", "K") if contact else ()), "epsilon", "concentration", *outs,
                    *(f"{o}_err" for o in errs)])
        for _label, res in models_results:
            law = [repr(float(x)) for x in res["contact"]] if contact else []
            for block in tqdm(res["blocks"](), desc=f"evaluating and writing {_label}", unit="band",
                              delay=1.0, disable=not progress_bar, leave=False):
                E, C, vals = block
                for row in zip(E.ravel(), C.ravel(), *(vals[o].ravel() for o in outs)):
                    w.writerow([res["name"], *law, *(repr(float(x)) for x in row), *([""] * len(errs))])
        by_label = dict(models_results)
        for p in simulation:
            law = [repr(float(x)) for x in by_label[p["law"]]["contact"]] if contact else []
            w.writerow(["LAMMPS", *law, repr(p["epsilon"]), repr(p["concentration"]),
                        *(repr(p[o]) if o in p else "" for o in outs), *(repr(p[f"{o}_err"]) for o in errs)])


def summary(scene: Scene, models_results) -> str:
    """A short table: each output at the lowest and highest concentration, per model (and
    contact law) and epsilon, in columns as wide as their widest cell."""
    contact = "contact" in models_results[0][1]
    head = ["model", *(("mu", "B", "K") if contact else ()), "epsilon"]
    cells = [o + " @ C=" + format(c, "g") for o in scene.outputs for c in (scene.concentration[0], scene.concentration[-1])]
    rows, notes = [], []
    for _label, res in models_results:
        law = [format(x, "g") for x in res["contact"]] if contact else []
        if res["values"] is None:
            notes.append(f"{res['name']}: over {IN_MEMORY_POINTS:g} points, see results.csv")
            continue
        for i in shown_epsilons(scene):
            rows.append([res["name"], *law, format(scene.epsilon[i], "g"),
                         *(format(float(res["values"][o][i][j]), ".6g") for o in scene.outputs for j in (0, -1))])
    table = [head + cells, *rows]
    widths = [max(len(r[k]) for r in table) for k in range(len(table[0]))]
    lines = [" ".join(c.ljust(w) if k == 0 else c.rjust(w) for k, (c, w) in enumerate(zip(r, widths))).rstrip()
             for r in table]
    note = _shown_note(scene)
    return "\n".join(lines + notes + ([f"({note})"] if note else []))


def run(scene: Scene, progress_bar: bool = True, echo=print) -> dict:
    """Choose, derive, evaluate and write one scene; returns what was done."""
    from tqdm import tqdm

    if scene.contact:
        return _run_contact(scene, echo)
    choices = choose_model(scene)
    check_folder(scene.out_dir)  # before any computing
    bar = tqdm(desc="deriving", unit="step", delay=1.0, disable=not progress_bar, leave=False)
    results, derived = [], {}
    try:
        for model, _why in choices:
            if model == "kinetic":  # solved at run time (roughdisks.kinetic): nothing to derive
                continue

            def step(name, model=model):
                bar.set_postfix_str(f"{model}: {name}")
                bar.update()
            derived[model] = derive_for(model, scene.star_outputs, progress=step)
    finally:
        bar.close()
    for model, why in choices:
        if model == "kinetic":
            E, C = np.meshgrid(scene.epsilon, scene.concentration, indexing="ij")
            values = _kinetic_values(scene, E, C)
            results.append((model, {"name": model, "model": model, "why": f"{why}, solved at run time (roughdisks.kinetic)",
                                    "outputs": list(scene.outputs), "values": values,
                                    "blocks": lambda E=E, C=C, values=values: iter([(E, C, values)]),
                                    "executed": [], "cached": []}))
            continue
        module = derived[model].module
        lazy = None
        if scene.chunks:
            import dask.array as da

            E, C, lazy = evaluate_grid(module, scene, xp=da)
            if E.size <= IN_MEMORY_POINTS:  # small enough: compute once, write from memory
                E, C, values, lazy = np.asarray(E), np.asarray(C), {o: np.asarray(v) for o, v in lazy.items()}, None
            else:
                values = None
        else:
            E, C, values = evaluate_grid(module, scene)

        def blocks(E=E, C=C, values=values, lazy=lazy):
            if lazy is None:
                yield E, C, values
                return
            for i in range(E.numblocks[0]):  # one band of epsilon rows at a time, row-major
                yield (np.asarray(E.blocks[i, :]), np.asarray(C.blocks[i, :]),
                       {o: np.asarray(v.blocks[i, :]) for o, v in lazy.items()})

        results.append((model, {"name": model, "model": model, "why": why, "outputs": list(scene.outputs),
                                "values": values, "blocks": blocks,
                                "executed": derived[model].executed, "cached": derived[model].cached}))

    return _write(scene, results, progress_bar, echo)


def _kinetic_values(scene: Scene, E, C, mu=math.inf, B=0.0, K=0.5) -> dict:
    """The scene's outputs of the kinetic model on the grid (E, C)."""
    from .api import evaluate

    if scene.chunks:
        raise SceneError("output.chunks: the kinetic model is evaluated in memory (no chunks)")
    return scene_outputs(scene, evaluate(E, C, model="kinetic", mu=mu, B=B, K=K, **scene.kinetic).as_dict(), E, C)


def _run_contact(scene: Scene, echo) -> dict:
    """A scene with Walton's law: every (mu, B, K) combination through roughdisks.evaluate."""
    from .api import evaluate

    check_folder(scene.out_dir)
    E, C = np.meshgrid(scene.epsilon, scene.concentration, indexing="ij")
    results = []
    for mu, B, K in scene.contact:
        if scene.models[0] == "kinetic":
            values = _kinetic_values(scene, E, C, mu, B, K)
        else:
            raw = evaluate(E, C, model=scene.models[0], Co=scene.Co, mu=mu, B=B, K=K, **scene.choices).as_dict()
            values = scene_outputs(scene, raw, E, C)

        def blocks(values=values):
            yield E, C, values

        choices = scene.kinetic if scene.models[0] == "kinetic" else scene.choices
        results.append((contact_label(mu, B, K, scene.models[0], choices), {
            "why": "named in the scene, evaluated at run time (roughdisks.friction)", "outputs": list(scene.outputs),
            "values": values, "blocks": blocks, "executed": [], "cached": [],
            "name": with_choices(scene.models[0], choices), "model": scene.models[0], "contact": (mu, B, K)}))
    return _write(scene, results, False, echo)


def _write(scene: Scene, results, progress_bar: bool, echo) -> dict:
    """Write the scene's files (built beside the output folder, then swapped in) and report."""
    written = []
    folder = OutputFolder(scene.out_dir)
    with folder as tmp:
        drawn = "png" in scene.formats and all(r["values"] is not None for _, r in results)
        from . import figure

        simulation = figure.simulation_points(scene, results) if drawn else []
        if "csv" in scene.formats:
            write_file(tmp / "results.csv", render=lambda path: _write_csv(path, results, progress_bar, simulation))
            written.append("results.csv")
        if "json" in scene.formats:
            doc = {"scene": scene.name, "epsilon": scene.epsilon.tolist(),
                   "concentration": scene.concentration.tolist(), "Co": scene.Co,
                   "units": {o: UNITS.get(o, "dimensionless") for o in scene.outputs},
                   "models": {m: {"model": r["name"], "why": r["why"], "steps_derived": r["executed"],
                                  "steps_cached": r["cached"],
                                  **({"contact": dict(zip(("mu", "B", "K"), map(json_input, r["contact"])))}
                                     if "contact" in r else {}),
                                  "values": None if r["values"] is None else
                                  {o: np.asarray(v).tolist() for o, v in r["values"].items()}}
                              for m, r in results}}
            if simulation:
                doc["simulation"] = {
                    "source": "LAMMPS (roughdisks/data/dem.csv): collisional stresses, the points drawn in "
                              "stresses.png; mu = 1e6 is the simulation's stand-in for inf; rapid_flow false: "
                              "C > 0.7, the lattice does not melt (not the theory's flow)",
                    "points": [{k: v for k, v in p.items() if k not in ("law", "ratio")} for p in simulation]}
            write_file(tmp / "results.json", json_text(doc, indent=1) + "\n")
            written.append("results.json")
        if drawn:
            write_file(tmp / "stresses.png", render=lambda path: figure.save(path, scene, results, simulation))
            written.append("stresses.png")
    out = scene.out_dir
    for model, res in results:
        if "contact" in res:  # evaluated by roughdisks.friction: nothing derived
            mu, B, K = res["contact"]
            echo(f"{res['name']} at mu {mu:g}, B {B:g}, K {K:g}: {res['why']}")
        else:
            echo(f"{model}: {res['why']}; steps derived: {', '.join(res['executed']) or 'none (all cached)'}")
    echo(summary(scene, results))
    echo(f"wrote {', '.join(str(out / n) for n in written)}")
    if folder.kept:
        echo(f"kept, unchanged, what was already in {out}: {', '.join(folder.kept)}")
    return {"models": [m for m, _ in results], "written": [out / n for n in written], "results": results}
