"""The validation dataset: LAMMPS simulations of sheared disks beside the theory.

``roughdisks validate --out DIR`` runs every state point of :data:`PLAN` (two
seeds each, two at a time) and writes, all at once, into ``DIR`` and nowhere
else: ``dem.csv`` (one row per state point, columns
:data:`roughdisks.dem.COLUMNS`), ``dem.json`` (metadata: LAMMPS version,
settings, wall time, the calibration and two-disk collision tables, the
hard-disk checks and the per-point distributions) and the figures.  The
committed dataset is ``docs/validation/``; ``--quick`` (a smoke run) refuses a
folder that holds a full dataset.  The copy of ``dem.csv`` installed with the
package (``roughdisks/data/dem.csv``, which the main job draws) changes only by
the explicit step ``roughdisks validate --out DIR --install-data``
(:func:`install_data`).  ``roughdisks validate --out DIR --figures`` redraws
the figures from the folder's dataset alone.

Nothing here fits or tunes anything to the data: the theory curves are the
generated models, evaluated at the simulated epsilon and C.
"""

from __future__ import annotations

import csv
import hashlib
import io
import json
import math
import os
import time
from dataclasses import asdict, replace
from importlib import resources
from pathlib import Path

import numpy as np

from . import dem
from .files import OutputFolder, check_folder, json_text, write_file

#: (epsilon, concentrations, mu) of the committed dataset
PLAN: tuple = (
    (0.8, (0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.65, 0.7, 0.8), dem.INFINITE_MU),
    (0.6, (0.2, 0.4, 0.6, 0.65, 0.8), dem.INFINITE_MU),
    (0.7, (0.2, 0.4, 0.6, 0.65, 0.8), dem.INFINITE_MU),
    (0.95, (0.2, 0.4, 0.6, 0.65, 0.8), dem.INFINITE_MU),
    *((0.8, (0.3, 0.5, 0.7), mu) for mu in (0.1, 0.3, 0.5, 1.0)),
)
SEEDS = 2
BASE = dem.Settings(0.8, 0.5)  # disks, strain, stiffness of every point
#: the dense rapid-flow rows, where contacts last longer against the time between them: each
#: is run at two and four times the stiffness too (the rigid limit's extrapolation,
#: validation_tables.rigid_limit); two of them at half the stiffness as well
DENSE = (0.6, 0.7)
DENSE_CHECKS = ((0.6, 0.65), (0.8, 0.7))
#: the larger box every dense row at mu = inf is run in as well (times the dataset's disks)
LARGER = 4
#: the dense checks run in still larger boxes: (ε, C) -> the factors on the disks
SIZE_CHECKS = {(0.6, 0.65): (LARGER, 8, 16), (0.8, 0.7): (LARGER, 8)}


def _at(e: float, c: float, mu: float) -> str:
    return f"at ε = {e:g}, C = {c:g}" + ("" if mu >= dem.INFINITE_MU else f", μ = {mu:g}")


#: the hard-disk limit at (0.8, 0.5): stiffness halved and doubled, twice the disks; the
#: stiffness changes of the dense rows; four times the disks at every dense row at mu = inf, and
#: more at the dense checks (where the stresses rise with the box: SIZE_CHECKS)
HARD_DISK = {"kn/2": {"kn": BASE.kn / 2}, "2 kn": {"kn": BASE.kn * 2}, "2 N": {"disks": 2 * BASE.disks},
             **{f"{name} {_at(e, c, mu)}": {"epsilon": e, "concentration": c, "mu": mu, "kn": BASE.kn * f}
                for e, cs, mu in PLAN for c in cs if DENSE[0] <= c <= DENSE[1]
                for name, f in ((("kn/2", 0.5),) if (e, c) in DENSE_CHECKS and mu >= dem.INFINITE_MU else ())
                + (("2 kn", 2.0), ("4 kn", 4.0))},
             **{f"{f} N {_at(e, c, mu)}": {"epsilon": e, "concentration": c, "disks": f * BASE.disks}
                for e, cs, mu in PLAN for c in cs if DENSE[0] <= c <= DENSE[1] and mu >= dem.INFINITE_MU
                for f in SIZE_CHECKS.get((e, c), (LARGER,))}}
COLLISION_ANGLES = (0.0, 15.0, 30.0, 45.0, 60.0, 75.0)
THEORY_MODELS = ("paper", "exact", "exact_flux")


def _point(settings: "dem.Settings", seeds: int, folder: str | None = None) -> dict:
    """One state point (a task: run in this process, on a Dask worker, or on a cluster's)."""
    return dem.simulate(settings, seeds=seeds, progress_bar=False, folder=Path(folder) if folder else None)


#: first-contact phases each angle of the collision table averages over
TABLE_PHASES = 16


def collision_table(epsilons=(0.6, 0.8, 0.95), angles=COLLISION_ANGLES) -> list[dict]:
    """Two-disk collisions through LAMMPS against the project's collision solution (A1a-f,
    B = 0), each the mean over :data:`TABLE_PHASES` phases of first contact."""
    from .references import collision_map

    rows = []
    phases = (np.arange(TABLE_PHASES) + 0.5) / TABLE_PHASES
    for mu in (dem.INFINITE_MU, 0.3):
        for eps in epsilons:
            contact = dem.calibrated(eps, mu)
            for angle in angles:
                got = dem.collisions(contact, angle, phases)
                phi = math.radians(angle)
                # A1a-f in the frame of B: A approaches along N = +x with V_AN = cos phi, slip V_AP = sin phi
                vAN, vAP, vBN, vBP, wA, wB = (float(v) for v in collision_map(
                    math.cos(phi), math.sin(phi), 0.0, 0.0, 0.0, 0.0, K=dem.K, eps=eps, B=0.0))
                rows.append({"mu": mu, "epsilon": eps, "angle_deg": angle,
                             "epsilon_measured": float(got["epsilon"].mean()), "B_measured": float(got["B"].mean()),
                             "vB_normal": float(got["vB"][:, 0].mean()), "vB_normal_theory": vBN,
                             "wB": float(got["wB"].mean()), "wB_theory": wB})
    return rows


def calibration_table(pairs) -> list[dict]:
    """Per (epsilon, mu): the contact law's parameter that LAMMPS is given, and the head-on
    restitution averaged over first-contact phases (:func:`roughdisks.dem.phase_averaged_restitution`),
    its spread (standard deviation) and range, and the restitution of a collision that begins
    at a step boundary (what the calibration used before)."""
    rows = []
    for eps, mu in sorted(set(pairs)):
        contact = dem.calibrated(eps, mu)
        got = dem.phase_averaged_restitution(contact)
        boundary = float(dem.collisions(contact, 0.0, [0.0])["epsilon"][0])
        rows.append({"epsilon": eps, "mu": mu, "epsilon_law": contact.epsilon_law, "phases": dem.PHASES,
                     "epsilon_phase_mean": got["mean"], "epsilon_phase_std": got["std"],
                     "epsilon_phase_min": got["min"], "epsilon_phase_max": got["max"],
                     "epsilon_at_step_boundary": boundary})
    return rows


def _holds_full_dataset(folder: Path) -> bool:
    """Whether ``folder`` holds a dataset that is not a ``--quick`` run's (a dem.json without
    ``"quick": true``; an unreadable one counts as full)."""
    path = Path(folder) / "dem.json"
    if not path.exists():
        return False
    try:
        return json.loads(path.read_text()).get("quick") is not True
    except (OSError, ValueError, AttributeError):
        return True


#: the smoke run (``--quick``): two short points of few disks, one seed each
QUICK = tuple(dem.Settings(0.8, c, disks=120, strain=6.0) for c in (0.3, 0.6))


def jobs(quick: bool = False) -> tuple[list, list]:
    """(plan, checks): the state points of the dataset and of the hard-disk checks, each as
    (settings, seeds)."""
    if quick:
        return [(s, 1) for s in QUICK], []
    plan = [(replace(BASE, epsilon=e, concentration=c, mu=mu), SEEDS) for e, cs, mu in PLAN for c in cs]
    return plan, [(replace(BASE, **change), SEEDS) for change in HARD_DISK.values()]


def code_version() -> str:
    """A fingerprint of the simulation code (dem.py, its frame analysis dem_frames.py and its
    LAMMPS templates): a finished point is reused by a later run only if it was computed by
    the same code."""
    h = hashlib.sha256(Path(dem.__file__).read_bytes())
    h.update(Path(dem.__file__).with_name("dem_frames.py").read_bytes())
    for name in ("data/shear.in", "data/collision.in"):
        h.update(resources.files("roughdisks").joinpath(name).read_bytes())
    return h.hexdigest()[:16]


def _point_file(folder: Path, settings: "dem.Settings", seeds: int) -> Path:
    s = settings
    return folder / (f"eps{s.epsilon:g}_C{s.concentration:g}_mu{s.mu:g}_N{s.disks}_strain{s.strain:g}_"
                     f"kn{s.kn:g}_seed{s.seed}x{seeds}.json")


def _finished(path: Path, header: dict) -> dict | None:
    """The result stored in ``path`` if it was computed for ``header`` (settings, seeds, code)."""
    try:
        doc = json.loads(path.read_text())
    except (OSError, ValueError):
        return None
    if not isinstance(doc, dict) or doc.get("header") != header or not isinstance(doc.get("result"), dict):
        return None
    return {k: (math.nan if v is None else v) for k, v in doc["result"].items()}


def compute(tasks: list, workers: int = 1, scheduler: str | None = None, scratch: Path | None = None,
            done=None) -> list[dict]:
    """Every (settings, seeds) of ``tasks`` through :func:`_point`: in this process
    (``workers`` = 1, no ``scheduler``), on a Dask ``LocalCluster`` of ``workers`` processes
    (one thread each; its files in ``scratch``) or on the running Dask cluster at
    ``scheduler`` ("tcp://host:port").  ``done(index, result)`` is called as each finishes;
    the results come back in the order of ``tasks`` and do not depend on where they ran
    (each is fixed by its settings and seeds)."""
    results = [None] * len(tasks)

    def finish(i, res):
        results[i] = res
        if done:
            done(i, res)

    if not tasks:
        return results
    if workers == 1 and not scheduler:
        for i, (settings, seeds) in enumerate(tasks):
            finish(i, _point(settings, seeds, str(scratch) if scratch else None))
        return results
    try:
        from distributed import Client, LocalCluster, as_completed
    except ImportError:
        raise RuntimeError('--workers and --scheduler need Dask\'s distributed: pip install ".[dem]" in a '
                           "checkout of roughdisks") from None
    import contextlib

    with contextlib.ExitStack() as stack:
        if scheduler:
            client = stack.enter_context(Client(scheduler, timeout="20s"))
            where = None  # the workers' own temporary folders (another machine's /tmp)
        else:
            import dask

            if scratch:  # the scheduler's and workers' own folders too
                stack.enter_context(dask.config.set({"temporary-directory": str(scratch)}))
            cluster = stack.enter_context(LocalCluster(
                n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=":0",
                local_directory=str(scratch) if scratch else None))
            client = stack.enter_context(Client(cluster))
            where = str(scratch) if scratch else None
        futures = {client.submit(_point, settings, seeds, where, pure=False): i
                   for i, (settings, seeds) in enumerate(tasks)}
        try:
            for fut in as_completed(futures):
                finish(futures[fut], fut.result())
        except BaseException:
            client.cancel(list(futures))
            raise
    return results


def point_store(out) -> tuple[Path, Path]:
    """(out, out/points): the output folder checked (:func:`.files.check_folder`), made and
    marked as roughdisks' where it is new or empty, and the folder of its finished points
    (what a rerun resumes from)."""
    from .files import mark

    check_folder(out)
    out = Path(out)
    if not out.exists() or not any(out.iterdir()):
        out.mkdir(exist_ok=True)
        mark(out)
    store = out / "points"
    store.mkdir(exist_ok=True)
    return out, store


def run(out: Path, progress=print, workers: int = 1, quick: bool = False, scheduler: str | None = None) -> list[Path]:
    """Simulate the whole plan (:func:`jobs`; on :func:`compute`'s engines) and write the
    dataset, its metadata and the figures into ``out``, and nothing anywhere else (the
    package's copy: :func:`install_data`).  It resumes: each finished state point is kept
    at once in ``out/points/`` (one JSON file, written whole), and a rerun computes only
    the points missing there (or computed by other code, :func:`code_version`).  The
    LAMMPS runs' temporary folders live in one scratch folder, removed at the end
    whatever ends the run."""
    import shutil
    import tempfile

    if quick and _holds_full_dataset(out):
        raise ValueError(f"{out} holds a full dataset, which --quick would replace; give --quick an --out "
                         "of its own")
    if workers < 1:
        raise ValueError(f"workers must be a positive integer; got {workers}")
    out, store = point_store(out)
    t0 = time.perf_counter()
    plan, checks = jobs(quick)
    tasks = plan + checks
    version = code_version()
    headers = [{"settings": asdict(st), "seeds": n, "code": version} for st, n in tasks]
    results = [_finished(_point_file(store, st, n), h) for (st, n), h in zip(tasks, headers)]
    missing = [i for i, r in enumerate(results) if r is None]
    where = f"the Dask cluster at {scheduler}" if scheduler else (
        f"{workers} Dask workers" if workers > 1 else "this process")
    progress(f"{len(tasks)} state points x {tasks[0][1]} seeds: {len(tasks) - len(missing)} kept in {store}, "
             f"{len(missing)} to run on {where} ...")
    count = [len(tasks) - len(missing)]

    def done(j, res):
        i = missing[j]
        (settings, seeds), header = tasks[i], headers[i]
        write_file(_point_file(store, settings, seeds), json_text({"header": header, "result": res}) + "\n")
        results[i] = res
        count[0] += 1
        progress(f"  [{count[0]}/{len(tasks)}] eps={res['epsilon']:g} C={res['concentration']:g} "
                 f"mu={res['mu']:g}: T21*={res['T21_star']:.4g}+-{res['T21_star_err']:.2g} "
                 f"({res['wall_time_s']:.0f} s)")

    scratch = Path(tempfile.mkdtemp(prefix="roughdisks-validate-"))
    try:
        compute([tasks[i] for i in missing], workers, scheduler, scratch, done)
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    points, hard = results[:len(plan)], results[len(plan):]
    progress("two-disk collisions ...")
    table = collision_table(*((sorted({p["epsilon"] for p in points}), (0.0, 45.0)) if quick else ()))
    calibration = calibration_table((p["epsilon"], p["mu"]) for p in points)
    meta = {
        "lammps": dem.lammps_version(),
        "settings": {k: v for k, v in asdict(BASE).items() if k not in ("epsilon", "concentration", "mu", "seed")},
        "seeds": SEEDS, "contact_time": BASE.contact.contact_time, "dt": BASE.contact.dt,
        "steps_per_contact": 50, "wall_time_s": time.perf_counter() - t0, "quick": quick, "code": version,
        "machine_cores": os.cpu_count(), "calibration": calibration, "collisions": table,
        "hard_disk": [{"change": name, **{k: v for k, v in res.items() if not isinstance(v, list)}}
                      for name, res in zip(HARD_DISK, hard)],
        "points": points,
    }
    text = render_csv(points)
    with OutputFolder(out) as stage:
        write_file(stage / "dem.csv", text)
        write_file(stage / "dem.json", json_text(meta, indent=1) + "\n")
        figures(points, stage)
        friction_figure(points, stage)
        assumptions_figure(points, stage)
        distributions(points, stage)
    return sorted(out.iterdir())


def installed_data() -> Path:
    """The package's copy of the dataset, ``roughdisks/data/dem.csv`` (in a checkout installed
    with ``pip install -e``: ``src/roughdisks/data/dem.csv``)."""
    return Path(resources.files("roughdisks").joinpath("data/dem.csv"))


def install_data(folder: Path) -> Path:
    """The explicit step that updates the package's copy (:func:`installed_data`) from
    ``folder/dem.csv``: only a full dataset (not a ``--quick`` run's) with the current
    columns; written through a temporary file and a rename."""
    folder = Path(folder)
    csv_path = folder / "dem.csv"
    if not csv_path.is_file() or not (folder / "dem.json").is_file():
        raise ValueError(f"{folder} holds no dataset (dem.csv and dem.json); run roughdisks validate --out {folder}")
    if not _holds_full_dataset(folder):
        raise ValueError(f"{folder} holds a --quick run's dataset, which is not installed")
    text = csv_path.read_text()
    header = text.splitlines()[0].split(",") if text.strip() else []
    if tuple(header) != dem.COLUMNS:
        raise ValueError(f"{csv_path} does not have the columns of this version ({', '.join(dem.COLUMNS)})")
    target = installed_data()
    write_file(target, text)
    return target


def render_csv(points: list[dict], columns=dem.COLUMNS) -> str:
    """The points as CSV text: one row each, ``columns`` in order, floats to 6 digits."""
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(columns)
    for p in points:
        w.writerow([f"{p[c]:.6g}" if isinstance(p[c], float) else p[c] for c in columns])
    return buf.getvalue()


def load(path: Path | None = None) -> list[dict]:
    """The dataset's rows as dicts of floats (default: the copy installed with the package)."""
    text = Path(path).read_text() if path else installed_data().read_text()
    return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(io.StringIO(text))]


def infinite_friction(rows: list[dict]) -> list[dict]:
    return [r for r in rows if r["mu"] >= dem.INFINITE_MU]


def theory(epsilon: float, concentration, model: str, mu: float = math.inf) -> dict:
    """The outputs of ``model``; with a finite ``mu``, ``exact`` under Walton's law."""
    from .api import evaluate

    res = evaluate(epsilon, concentration, model=model, **({"mu": mu} if mu < dem.INFINITE_MU else {})).as_dict()
    return {k: np.asarray(v) for k, v in res.items()}


def ratio_table(rows: list[dict], model: str = "exact", at_mu: bool = False) -> str:
    """Markdown: simulation over theory for T21*, T22*, v', w', Tr/Tt and the collision rate;
    with ``at_mu`` the theory takes each row's friction coefficient (Walton's law)."""
    from .validation_tables import mu_text

    lines = [f"| ε | C | μ | T21* sim / {model} | T22* sim / {model} | v′ sim / {model} | w′ sim / {model} "
             f"| Tr/Tt sim / {model} | rate sim / (v′/s) |", "|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        t = theory(r["epsilon"], r["concentration"], model, r["mu"] if at_mu else math.inf)
        gap = dem.gap_factor(r["concentration"])
        lines.append(
            f"| {r['epsilon']:g} | {r['concentration']:g} | {mu_text(r['mu'])} | {r['T21_star'] / t['T21_star']:.3g} "
            f"± {r['T21_star_err'] / t['T21_star']:.2g} | {r['T22_star'] / t['T22_star']:.3g} "
            f"± {r['T22_star_err'] / t['T22_star']:.2g} | {r['v_prime'] / t['v_prime']:.3g} "
            f"| {r['w_prime'] / t['w_prime']:.3g} | {r['Tr_over_Tt'] / t['Tr_over_Tt']:.3g} "
            f"| {r['collision_rate'] / (r['v_prime'] / gap):.3g} |")
    return "\n".join(lines) + "\n"


def figures(points: list[dict], out: Path) -> list[Path]:
    """figure7.png (T21*, T22* against C: theory and simulation) and fluctuations.png (v', Tr/Tt)."""
    from matplotlib.figure import Figure

    rows = infinite_friction(points)
    eps_values = sorted({r["epsilon"] for r in rows})
    C = np.linspace(0.05, 0.85, 161)
    colors = dict(zip(eps_values, ("tab:blue", "tab:orange", "tab:green", "tab:red")))
    styles = {"paper": "--", "exact": "-", "exact_flux": ":"}
    written = []
    for name, panels in (("figure7.png", ("T21_star", "T22_star")), ("fluctuations.png", ("v_prime", "Tr_over_Tt"))):
        fig = Figure(figsize=(10, 4.5))
        axes = fig.subplots(1, 2)
        for ax, out_name in zip(axes, panels):
            for e in eps_values:
                for model in THEORY_MODELS:
                    t = theory(e, C, model)[out_name]
                    ax.plot(C, np.broadcast_to(t, C.shape), styles[model], color=colors[e], lw=1,
                            label=f"{model}, ε={e:g}")
                sim = [r for r in rows if r["epsilon"] == e]
                x = [r["concentration"] for r in sim]
                y = [r[out_name] for r in sim]
                yerr = [r.get(f"{out_name}_err", 0.0) for r in sim]
                ax.errorbar(x, y, yerr=yerr, fmt="o", color=colors[e], ms=4, capsize=2,
                            label=f"LAMMPS, ε={e:g}")
                if out_name.startswith("T2"):
                    ax.plot(x, [r[f"{out_name}_total"] for r in sim], "x", color=colors[e], ms=5)
            if out_name.startswith("T2"):
                ax.set_yscale("log")
            ax.set_xlabel("area concentration C")
            ax.set_ylabel({"T21_star": "T21* (collisional; × total)", "T22_star": "T22* (collisional; × total)",
                           "v_prime": "v′ / (D γ)", "Tr_over_Tt": "Tr / Tt"}[out_name])
            ax.grid(True, which="both", alpha=0.3)
        axes[0].legend(fontsize=6, ncol=2)
        fig.suptitle("theory (lines) against LAMMPS simulation (points, μ = ∞, B = 0)")
        fig.tight_layout()
        path = out / name
        write_file(path, render=lambda p, fig=fig: fig.savefig(p, dpi=120, format="png"))
        written.append(path)
    return written


#: the state points whose distributions are drawn
DRAWN = ((0.8, 0.2), (0.8, 0.5), (0.8, 0.7), (0.95, 0.4))


def distributions(points: list[dict], out: Path) -> Path:
    """distributions.png: the theory's assumptions against the simulation, at a few
    state points (mu = inf): fluctuation speed (the report: constant magnitude),
    spin fluctuation (the report: +-w'), contact angle theta and approach angle
    alpha / alpha2(theta) at impact (the report: uniform over the collision domain)."""
    from matplotlib.figure import Figure

    fig = Figure(figsize=(11, 8))
    axes = fig.subplots(2, 2).ravel()
    x_speed = np.linspace(0, 3, 31)
    x_spin = np.linspace(-3, 3, 31)
    x_theta = np.linspace(0, math.pi, 19)
    x_alpha = np.linspace(-1.5, 1.5, 21)
    for p in infinite_friction(points):
        if (p["epsilon"], p["concentration"]) not in DRAWN:
            continue
        label = f"ε={p['epsilon']:g}, C={p['concentration']:g}"
        for ax, key, edges in ((axes[0], "speed_hist", x_speed), (axes[1], "spin_hist", x_spin),
                               (axes[2], "theta_hist", x_theta), (axes[3], "alpha_over_alpha2_hist", x_alpha)):
            counts = np.asarray(p[key], dtype=float)
            density = counts / (counts.sum() * np.diff(edges))
            ax.stairs(density, edges, label=label)
    s = np.linspace(0, 3, 200)
    axes[0].plot(s, 2 * s * np.exp(-s**2), "k--", label="2-D Maxwellian (Rayleigh)")
    axes[0].axvline(1.0, color="k", lw=2, label="report: constant magnitude")
    axes[0].set_xlabel("fluctuation speed |v − u(y)| / rms")
    w = np.linspace(-3, 3, 200)
    axes[1].plot(w, np.exp(-w**2 / 2) / math.sqrt(2 * math.pi), "k--", label="Gaussian")
    for x in (-1, 1):
        axes[1].axvline(x, color="k", lw=2)
    axes[1].set_xlabel("spin fluctuation (ω − Ω) / rms  (report: ±w′, the bars)")
    t = np.linspace(0, math.pi, 200)
    for p in infinite_friction(points):
        if (p["epsilon"], p["concentration"]) == DRAWN[1]:
            R = 1 / (2 * math.sqrt(2) * p["v_prime"])
            a2 = np.arccos(np.clip(R * np.sin(2 * t), -1, 1))
            axes[2].plot(t, a2 / np.trapezoid(a2, t), "k--", label=f"report at ε={p['epsilon']:g}, C={p['concentration']:g}")
    axes[2].set_xlabel("contact angle θ at impact (A above B; θ < π/2: extensional quadrant)")
    axes[3].plot([-1, -1, 1, 1], [0, 0.5, 0.5, 0], "k--", label="report: uniform in [−α2, α2]")
    axes[3].set_xlabel("approach angle α / α2(θ) at impact (|α| > α2: outside the report's domain)")
    for ax in axes:
        ax.set_ylabel("probability density")
        ax.grid(True, alpha=0.3)
        if ax.get_legend_handles_labels()[0]:  # (a smoke run's points may draw nothing here)
            ax.legend(fontsize=7)
    fig.suptitle("the theory's assumptions against LAMMPS (μ = ∞, B = 0)")
    fig.tight_layout()
    path = out / "distributions.png"
    write_file(path, render=lambda p: fig.savefig(p, dpi=110, format="png"))
    return path


#: the friction figure: mu range and restitutions (the report's anticipated figure)
FRICTION_MU = np.logspace(-2, 1, 31)
FRICTION_EPS = (0.6, 0.8, 1.0)


def friction_theory(epsilon: float, mu) -> dict:
    """exact with Walton's law (B = 0, K = 1/2) at C = 0.5; stresses times the gap
    factor (Co/C)^(1/2) - 1, which makes them independent of C."""
    from .api import evaluate

    res = evaluate(epsilon, 0.5, model="exact", mu=mu).as_dict()
    gap = dem.gap_factor(0.5)
    return {k: np.asarray(v) * (gap if k.startswith("T2") else 1.0) for k, v in res.items()}


def friction_figure(rows: list[dict], out: Path) -> Path:
    """friction.png: Tr/Tt, v', T21*, T22* against mu (Walton's law) at three restitutions,
    with the dataset's finite-friction points (stresses times the gap factor)."""
    from matplotlib.figure import Figure

    fig = Figure(figsize=(10, 7))
    axes = fig.subplots(2, 2).ravel()
    names = ("Tr_over_Tt", "v_prime", "T21_star", "T22_star")
    labels = {"Tr_over_Tt": "Tr / Tt", "v_prime": "v′ / (D γ)", "T21_star": "T21* × ((Co/C)^½ − 1)",
              "T22_star": "T22* × ((Co/C)^½ − 1)"}
    colors = dict(zip(FRICTION_EPS, ("tab:blue", "tab:orange", "tab:green")))
    sim = [r for r in rows if r["mu"] < dem.INFINITE_MU]
    markers = {0.3: "o", 0.5: "s", 0.7: "^"}
    for e in FRICTION_EPS:
        t = friction_theory(e, FRICTION_MU)
        for ax, k in zip(axes, names):
            ax.plot(FRICTION_MU, t[k], color=colors[e], label=f"exact, Walton's law, ε={e:g}")
    for r in sim:
        gap = dem.gap_factor(r["concentration"])
        for ax, k in zip(axes, names):
            y = r[k] * (gap if k.startswith("T2") else 1.0)
            ax.plot(r["mu"], y, markers.get(r["concentration"], "o"), color=colors.get(r["epsilon"], "k"),
                    mfc="none", ms=5, label=f"LAMMPS ε={r['epsilon']:g}, C={r['concentration']:g}")
    for ax, k in zip(axes, names):
        ax.set_xscale("log")
        if k != "Tr_over_Tt":
            ax.set_yscale("log")
        ax.set_xlabel("friction coefficient μ")
        ax.set_ylabel(labels[k])
        ax.grid(True, which="both", alpha=0.3)
    handles, seen = [], set()
    for h, lab in zip(*axes[0].get_legend_handles_labels()):
        if lab not in seen:
            seen.add(lab)
            handles.append((h, lab))
    axes[0].legend(*zip(*handles), fontsize=6)
    fig.suptitle("finite friction: theory (lines; B = 0, K = ½) against LAMMPS (points)")
    fig.tight_layout()
    path = out / "friction.png"
    write_file(path, render=lambda p: fig.savefig(p, dpi=120, format="png"))
    return path


def redraw(folder: Path) -> list[Path]:
    """Redraw the figures from a folder's committed ``dem.csv`` and ``dem.json``, all or
    nothing: drawn into a staging folder swapped in whole (:class:`OutputFolder`; the
    dataset and any other file carried over), so an interrupt or a fault leaves the
    folder as it was."""
    check_folder(folder)
    points = json.loads((folder / "dem.json").read_text())["points"]
    rows = load(folder / "dem.csv")
    with OutputFolder(folder) as stage:
        drawn = [*figures(rows, stage), friction_figure(rows, stage), assumptions_figure(rows, stage),
                 distributions(points, stage)]
    return [folder / path.name for path in drawn]


# --------------------------------------------------------------------------- closure assumptions

#: the closure choices (issue 13): name -> evaluate keywords, the first the report's;
#: Enskog's rate counts collisions by approach speed, so it comes with the flux weighting
ASSUMPTIONS = {
    (f"{w}, {d}, {sp} spins, {rate}"): {"model": "exact", "weighting": w, "distribution": d, "spins": sp,
                                        "rate": rate}
    for rate in ("free_path", "enskog") for d in ("constant", "maxwellian") for w in ("uniform", "flux")
    for sp in ("mean", "fluctuating") if rate == "free_path" or w == "flux"  # Enskog's rate is flux-weighted
}
ASSUMPTION_OUTPUTS = ("T21_star", "T22_star", "v_prime", "Tr_over_Tt")
#: the kinetic model at the same contact law, the last row of the assumption table (the framework it leaves)
KINETIC_ROW = {"kinetic model (Enskog, anisotropic Gaussian, Henderson's χ)": {"model": "kinetic"}}


def rapid_flow(rows: list[dict]) -> list[dict]:
    """The infinite-friction points in rapid flow (C <= 0.7: at 0.8 the lattice does not melt)."""
    return [r for r in infinite_friction(rows) if r["concentration"] <= 0.7]


def assumption_ratios(rows: list[dict]) -> dict:
    """{choice: {output: simulation / theory at every rapid-flow point}}, the kinetic model last."""
    from .api import evaluate

    pts = rapid_flow(rows)
    out = {}
    for name, kw in {**ASSUMPTIONS, **KINETIC_ROW}.items():
        eps = np.array([r["epsilon"] for r in pts])
        conc = np.array([r["concentration"] for r in pts])
        t = evaluate(eps, conc, **kw)
        out[name] = {k: np.array([r[k] for r in pts]) / getattr(t, k) for k in ASSUMPTION_OUTPUTS}
    return out


def assumption_table(rows: list[dict]) -> str:
    """Markdown: per choice and output, the range of simulation / theory over the rapid-flow
    points and the geometric-mean factor exp(mean |ln(sim/theory)|)."""
    ratios = assumption_ratios(rows)
    head = " | ".join(f"{k} sim/theory (range; mean factor)" for k in ASSUMPTION_OUTPUTS)
    lines = [f"| choice | {head} | mean factor over all |", "|---|" + "---|" * (len(ASSUMPTION_OUTPUTS) + 1)]
    for name, by in ratios.items():
        cells, allf = [], []
        for k in ASSUMPTION_OUTPUTS:
            r = by[k]
            factor = float(np.exp(np.mean(np.abs(np.log(r)))))
            allf.append(np.abs(np.log(r)))
            cells.append(f"{r.min():.2f}–{r.max():.2f}; {factor:.2f}")
        total = float(np.exp(np.mean(np.concatenate(allf))))
        lines.append(f"| {name} | {' | '.join(cells)} | {total:.2f} |")
    return "\n".join(lines) + "\n"


def assumptions_figure(rows: list[dict], out: Path) -> Path:
    """assumptions.png: every derived closure choice against the rapid-flow points, T21*,
    T22*, v', Tr/Tt over C at each simulated restitution (the Figure 7 layout)."""
    from matplotlib.figure import Figure

    from .api import evaluate

    pts = rapid_flow(rows)
    eps_values = sorted({r["epsilon"] for r in pts})
    C = np.linspace(0.1, 0.75, 27)
    fig = Figure(figsize=(11, 8))
    axes = fig.subplots(2, 2).ravel()
    colors = dict(zip(eps_values, ("tab:blue", "tab:orange", "tab:green", "tab:red")))
    styles = dict(zip(ASSUMPTIONS, ("-", ":", "--", "-.", (0, (1, 3)), (0, (3, 1, 1, 1)), (0, (5, 2)),
                                    (0, (2, 2, 6, 2)), (0, (8, 2)), (0, (1, 1)), (0, (4, 1, 1, 1, 1, 1)),
                                    (0, (6, 3, 2, 3)))))
    for e in eps_values:
        for name, kw in ASSUMPTIONS.items():
            t = evaluate(e, C, **kw)
            for ax, k in zip(axes, ASSUMPTION_OUTPUTS):
                ax.plot(C, np.broadcast_to(getattr(t, k), C.shape), linestyle=styles[name], color=colors[e], lw=1,
                        label=f"{name}, ε={e:g}")
        sim = [r for r in pts if r["epsilon"] == e]
        for ax, k in zip(axes, ASSUMPTION_OUTPUTS):
            ax.plot([r["concentration"] for r in sim], [r[k] for r in sim], "o", color=colors[e], ms=4,
                    label=f"LAMMPS, ε={e:g}")
    for ax, k in zip(axes, ASSUMPTION_OUTPUTS):
        if k != "Tr_over_Tt":
            ax.set_yscale("log")
        ax.set_xlabel("area concentration C")
        ax.set_ylabel({"T21_star": "T21*", "T22_star": "T22*", "v_prime": "v′ / (D γ)", "Tr_over_Tt": "Tr / Tt"}[k])
        ax.grid(True, which="both", alpha=0.3)
    from matplotlib.lines import Line2D

    fig.legend([Line2D([], [], color="k", lw=1, linestyle=st) for st in styles.values()], list(styles),
               loc="lower center", ncol=3, fontsize=6)
    axes[3].legend([Line2D([], [], color=col, marker="o", lw=1) for col in colors.values()],
                   [f"ε = {e:g} (lines; points: LAMMPS)" for e in colors], loc="upper left", fontsize=7)
    fig.suptitle("closure choices (lines: weighting, distribution, spins, rate; μ = ∞, B = 0) "
                 "against LAMMPS (points)")
    fig.tight_layout(rect=(0, 0.1, 1, 0.95))
    path = out / "assumptions.png"
    write_file(path, render=lambda p: fig.savefig(p, dpi=120, format="png"))
    return path
