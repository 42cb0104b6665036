"""Planar pure shear of rough disks in LAMMPS, against :func:`roughdisks.rheology`.

``roughdisks validate --pure-shear --out DIR`` runs every state point of :func:`jobs`
and writes ``DIR/pure_shear.csv`` (columns :data:`COLUMNS`) and ``DIR/pure_shear.json``
(LAMMPS version, settings, per-seed values); the committed copies are in
``docs/validation/``, and docs/rheology.md quotes :func:`table` of them.

The flow: u = (r (x - x_c), -r (y - y_c)), L = [[r, 0], [0, -r]], r = :data:`RATE` = 1/2
(the deviatoric strain rate sqrt(2 D':D') = 2 r is then the simple shear's gamma = 1,
the speeds dem's stiffness rule is set for).  The disks, the contact law (the
calibrated restitution, the tangential dashpot that destroys slip, Coulomb's mu) and
the time step and stiffness rules are those of the simple-shear runs
(:mod:`roughdisks.dem`, reused, not copied).  The LAMMPS input ``data/pure_shear.in``:

* ``fix deform`` with ``x trate r y trate -r remap v``: the *true* strain rate, so the
  box lengths go as exp(+-r t) and the area stays constant (``erate``, the engineering
  rate, stretches as 1 +- r t: the area falls as 1 - (r t)^2, the gradient drifts and
  Ly vanishes at t = 1/r); ``remap v`` makes the streaming velocity the affine field,
  which ``compute temp/deform`` removes (LAMMPS builds it from the box's rate of
  change about the box's centre);
* the body force m L.L (x - x_c) = m r^2 (x - x_c) that a steady affine field in
  extension needs (Du/Dt = L.L x): the fluctuations then obey SLLOD, dc/dt = F/m - L c;
* the hexagonal lattice is melted by the reverse flow first, from a box wide along x
  (Ly/Lx = 1/A) until it is as tall as it was wide; the measured run takes it back,
  a Hencky strain ln A (:attr:`PureShear.strain`), the same thin side at both ends.

Measured from :data:`MIN_CUT` of Hencky strain on, or later where MSER-5 on the
pressure or on the normal stress difference puts the end of the transient, with
errors from :data:`BLOCKS` block averages per seed pooled over seeds: the stress,
kinetic (about the affine field, ``compute pressure`` with ``temp/deform``) plus
contact virial, as sigma* = sigma / (rho_s d C D^2 r^2) (tension positive); v' / (D r);
the mean spin and w' over r; the hexatic order psi6 of frames at the end; and the
share of v'^2 that moves together over cells of :data:`CELLS` (:func:`coherent_fraction`).
"""

from __future__ import annotations

import hashlib
import math
import os
import tempfile
import time
from dataclasses import asdict, dataclass, replace
from importlib import resources
from pathlib import Path
from string import Template

import numpy as np

from . import dem
from .dem_frames import _frames, _impacts, mser5
from .files import OutputFolder, json_text, write_file

RATE = 0.5  # r: sqrt(2 D':D') = 2 r = 1, the simple shear's gamma
#: the thin side of the box, at the start (along x) and the end (along y), in D: at least this
MIN_THIN_SIDE = 8.0
BLOCKS = 5  # block averages per seed
#: Hencky strain of the measured flow always discarded: the melting flow's anisotropy, the reverse
#: of the measured one, relaxes over ~0.4 (MSER-5 alone cut at 0.2 and kept part of it)
MIN_CUT = 0.5
#: frames saved over the measured run (the coherent fractions), and the cell sides (D) of those
MID_FRAMES = 20
CELLS = (3.0, 6.0)
SEEDS = 4
#: (epsilon, concentrations, mu) of the committed dataset
PLAN: tuple = ((0.8, (0.3, 0.5, 0.6, 0.7), dem.INFINITE_MU), (0.6, (0.5,), dem.INFINITE_MU))
#: the finite-size check: (epsilon, C, disks), the densest point again with twice the disks (the thin side
#: 1.4 times wider)
SIZE_CHECK = (0.8, 0.7, 1920)
#: the hard-disk check: the densest point with the contact stiffness halved and doubled
#: (the contact time sqrt(2) longer and shorter)
STIFFNESS_CHECK = (0.8, 0.7, (1e5, 4e5))
COLUMNS = ("epsilon", "concentration", "mu", "B", "N", "kn", "aspect", "strain", "steady_strain", "seeds",
           "sigma_diff_star", "sigma_diff_star_err", "pressure_star", "pressure_star_err",
           "sigma_xy_star", "sigma_xy_star_err", "collisional_pressure_star", "v_prime", "v_prime_err",
           "mean_spin", "mean_spin_err", "w_prime", "psi6", "coherent_fraction_3D", "coherent_fraction_6D")


@dataclass(frozen=True)
class PureShear:
    """One state point.  ``disks`` is a target (the hexagonal start rounds it); ``aspect``
    the starting Ly/Lx (the lattice rounds it), the run's Hencky strain ln(aspect)."""

    epsilon: float
    concentration: float
    mu: float = dem.INFINITE_MU
    disks: int = 960
    aspect: float = 8.0
    seed: int = 1
    kn: float = 2e5
    frames: int = 8  # frames saved over the last 0.05 of Hencky strain (psi6)
    initial_temperature: float = 1.0  # LAMMPS' kT of the start: v' = 1.6 D, 3.2 D r

    def __post_init__(self):
        self.shear  # dem.Settings checks epsilon, concentration, mu, disks, kn
        if math.isinf(self.mu):
            object.__setattr__(self, "mu", dem.INFINITE_MU)
        if not (self.aspect > 1.5 and math.isfinite(self.aspect)):
            raise ValueError(f"aspect must be in (1.5, inf); got {self.aspect!r}")
        if not (isinstance(self.frames, int) and 2 <= self.frames <= 100):
            raise ValueError(f"frames must be an integer in [2, 100]; got {self.frames!r}")
        thin = self.box()[1]
        if thin < MIN_THIN_SIDE:
            raise ValueError(f"aspect must leave the box at least {MIN_THIN_SIDE:g} D thick; aspect={self.aspect:g} "
                             f"with {self.disks} disks at C={self.concentration:g} gives {thin:.3g} D (fewer "
                             "disks need a smaller aspect)")

    @property
    def shear(self) -> "dem.Settings":
        """The simple-shear settings of the same disks and contact (dem's checks and calibration)."""
        return dem.Settings(self.epsilon, self.concentration, mu=self.mu, disks=self.disks, seed=self.seed,
                            kn=self.kn)

    def lattice(self) -> tuple[int, int, float]:
        """(nx, ny, a): a hexagonal lattice of 2 nx ny disks at concentration C in the wide box
        the melting starts from, nx a / (ny a sqrt(3)) near ``aspect``."""
        a = math.sqrt(2 / (4 * self.concentration / math.pi * math.sqrt(3)))
        ny = max(2, round(math.sqrt(self.disks / (2 * math.sqrt(3) * self.aspect))))
        return max(2, round(self.disks / (2 * ny))), ny, a

    def box(self) -> tuple[float, float]:
        """(Lx, Ly) of the wide box: the melting starts and the measured run ends there."""
        nx, ny, a = self.lattice()
        return nx * a, ny * a * math.sqrt(3)

    @property
    def n_disks(self) -> int:
        nx, ny, _ = self.lattice()
        return 2 * nx * ny

    @property
    def box_aspect(self) -> float:
        Lx, Ly = self.box()
        return Lx / Ly

    @property
    def strain(self) -> float:
        """Hencky strain of the run, ln(aspect): from Ly/Lx = aspect to 1/aspect."""
        return math.log(self.box_aspect)


def input_script(s: PureShear) -> tuple[str, dict]:
    """The LAMMPS input for ``s`` and the derived run parameters."""
    nx, ny, _ = s.lattice()
    Lx, Ly = s.box()
    c = s.shear.contact
    steps = int(round(s.strain / RATE / c.dt))
    row_every = max(10, int(round(0.005 / RATE / c.dt / 10)) * 10)  # a row every ~0.005 of Hencky strain
    steps_frames = max(s.frames, int(round(0.05 / RATE / c.dt / s.frames)) * s.frames)
    steps_main = (steps - steps_frames) // row_every * row_every
    params = dict(disks=s.n_disks, number_density=repr(4 * s.concentration / math.pi), nx=nx, ny=ny,
                  xc=repr(Lx / 2), yc=repr(Ly / 2), rate=repr(RATE), initial_temperature=s.initial_temperature,
                  seed=1000 + s.seed, contact_law=c.pair_coeff(), thermo_every=row_every * 20, sample_every=10,
                  samples_per_row=row_every // 10, row_every=row_every, dt=repr(c.dt), steps_melt=steps,
                  steps_main=steps_main, mid_every=steps_main // MID_FRAMES, frame_every=steps_frames // s.frames,
                  steps_frames=steps_frames)
    text = Template(resources.files("roughdisks").joinpath("data/pure_shear.in").read_text()).substitute(params)
    return text, params


#: the per-row series: Hencky strain, sigma*_xx, sigma*_yy, sigma*_xy, collisional p*, v'^2, Omega, <w^2>,
#: contacts per disk, Lx, Ly
SERIES = ("strain", "sxx", "syy", "sxy", "p_coll", "v2", "Omega", "w2", "contacts", "lx", "ly")


def run_seed(s: PureShear, folder: Path | None = None) -> dict:
    """Run one seed of ``s`` in LAMMPS: its measured series ``rows`` (:data:`SERIES`, the
    strain counted from the start of the measured flow), the first steady row ``start``
    (MSER-5, at least :data:`MIN_CUT`), the frames' hexatic order ``psi6`` and the wall time."""
    text, params = input_script(s)
    n, dt = params["disks"], s.shear.contact.dt
    t0 = time.perf_counter()
    with tempfile.TemporaryDirectory(dir=folder) as tmp:
        tmp = Path(tmp)
        dem._run_lmp(text, tmp)
        raw = np.loadtxt(tmp / "series.txt", comments="#")
        boxes, frames = _frames(tmp / "frames.dump", n)
        mid = _frames(tmp / "mid.dump", n)
    C, r2 = s.concentration, RATE**2
    scale = -1 / (C * r2)  # sigma* = -P / (C r^2): tension positive
    rows = np.column_stack([(raw[:, 0] - params["steps_melt"]) * dt * RATE, scale * (raw[:, 1] + raw[:, 4]),
                            scale * (raw[:, 2] + raw[:, 5]), scale * (raw[:, 3] + raw[:, 6]),
                            (raw[:, 1] + raw[:, 2]) / 2 / (C * r2),
                            raw[:, 7] * (2 * n - 2) / (n * dem.MASS) / r2, raw[:, 8] / RATE,
                            raw[:, 9] / r2, raw[:, 10], raw[:, 11], raw[:, 12]])
    pressure = -(rows[:, 1] + rows[:, 2]) / 2
    start = max(mser5(pressure), mser5(rows[:, 1] - rows[:, 2]), int(np.searchsorted(rows[:, 0], MIN_CUT)))
    _, _, a = s.lattice()
    psi6 = _impacts(boxes, frames, psi6_cutoff=1.25 * a)["psi6"]
    strain = np.arange(len(mid[1])) * params["mid_every"] * dt * RATE
    kept = [k for k, e in enumerate(strain) if e >= rows[start, 0]]
    coherent = np.array([[coherent_fraction(mid[0][k], mid[1][k], cell) for cell in CELLS] for k in kept])
    return {"rows": rows, "start": start, "psi6": float(np.mean(psi6)), "coherent": coherent,
            "wall_time_s": time.perf_counter() - t0}


def coherent_fraction(box, frame: np.ndarray, cell: float) -> float:
    """The part of v'^2 carried by the mean fluctuation velocity of the cells of a grid of
    the box (sides at least ``cell``), corrected for the sampling noise (a cell's mean of n
    uncorrelated disks carries 1/n of their v'^2): about 0 for uncorrelated disks, the
    energy fraction of what moves together over ``cell`` and more (``frame``: id x y vx vy
    omegaz, ``box``: xlo xhi ylo yhi xy)."""
    xlo, xhi, ylo, yhi, _ = box
    c = np.column_stack([frame[:, 3] - RATE * (frame[:, 1] - (xlo + xhi) / 2),
                         frame[:, 4] + RATE * (frame[:, 2] - (ylo + yhi) / 2)])
    v2 = float((c**2).sum(axis=1).mean())
    nx, ny = max(1, int((xhi - xlo) // cell)), max(1, int((yhi - ylo) // cell))
    ix = np.clip(((frame[:, 1] - xlo) / (xhi - xlo) * nx).astype(int), 0, nx - 1)
    iy = np.clip(((frame[:, 2] - ylo) / (yhi - ylo) * ny).astype(int), 0, ny - 1)
    k = ix * ny + iy
    count = np.bincount(k, minlength=nx * ny)
    mean = np.stack([np.bincount(k, c[:, i], nx * ny) for i in (0, 1)], -1) / np.maximum(count, 1)[:, None]
    noise = 1 / count[count > 0].mean()  # the cell mean of n uncorrelated disks carries 1/n of their v'^2
    return float(((mean[k] ** 2).sum(axis=1).mean() / v2 - noise) / (1 - noise))


def _blocks(x: np.ndarray) -> np.ndarray:
    m = len(x) // BLOCKS
    return x[: m * BLOCKS].reshape(BLOCKS, m).mean(axis=1)


def reduce_runs(s: PureShear, runs: list[dict], B: float) -> dict:
    """The state point's row (:data:`COLUMNS`): means over the steady rows, errors from
    :data:`BLOCKS` blocks per seed pooled over seeds; ``B`` the contact law's measured slip."""
    def series(run):
        r = run["rows"][run["start"]:]
        sxx, syy, sxy = r[:, 1], r[:, 2], r[:, 3]
        return {"sigma_diff_star": sxx - syy, "pressure_star": -(sxx + syy) / 2, "sigma_xy_star": sxy,
                "collisional_pressure_star": r[:, 4], "v2": r[:, 5], "mean_spin": r[:, 6],
                "w2": r[:, 7] - r[:, 6] ** 2}

    per = [series(run) for run in runs]
    blocks = {k: np.concatenate([_blocks(p[k]) for p in per]) for k in per[0]}
    mean = {k: float(b.mean()) for k, b in blocks.items()}
    err = {k: float(b.std(ddof=1) / math.sqrt(len(b))) for k, b in blocks.items()}
    v = math.sqrt(mean["v2"])
    row = {"epsilon": s.epsilon, "concentration": s.concentration, "mu": s.mu, "B": B, "N": s.n_disks,
           "aspect": s.box_aspect, "strain": s.strain,
           "steady_strain": float(np.mean([run["rows"][-1, 0] - run["rows"][run["start"], 0] for run in runs])),
           "seeds": len(runs), "v_prime": v, "v_prime_err": err["v2"] / (2 * v), "w_prime": math.sqrt(mean["w2"]),
           "psi6": float(np.mean([run["psi6"] for run in runs]))}
    for k in ("sigma_diff_star", "pressure_star", "sigma_xy_star", "mean_spin"):
        row[k], row[k + "_err"] = mean[k], err[k]
    row["collisional_pressure_star"] = mean["collisional_pressure_star"]
    coherent = np.concatenate([run["coherent"] for run in runs])
    for i, cell in enumerate(CELLS):
        row[f"coherent_fraction_{cell:g}D"] = float(coherent[:, i].mean())
    return row


def simulate(s: PureShear, seeds: int = SEEDS, folder: Path | None = None) -> dict:
    """All seeds of one state point, reduced (:func:`reduce_runs`), with B measured by a
    two-disk collision (:func:`roughdisks.dem.slip_ratio`) and the per-seed values."""
    runs = [run_seed(replace(s, seed=s.seed + k), folder) for k in range(seeds)]
    row = reduce_runs(s, runs, dem.slip_ratio(s.epsilon, s.mu, folder))
    row["per_seed"] = [reduce_runs(s, [run], row["B"]) for run in runs]
    row["wall_time_s"] = float(sum(run["wall_time_s"] for run in runs))
    return row


# --------------------------------------------------------------------------- the dataset

def jobs() -> list[PureShear]:
    """The state points of the committed dataset (:data:`PLAN`, then :data:`SIZE_CHECK` and
    :data:`STIFFNESS_CHECK`)."""
    e, c, n = SIZE_CHECK
    ek, ck, kns = STIFFNESS_CHECK
    return ([PureShear(e, c, mu) for e, cs, mu in PLAN for c in cs] + [PureShear(e, c, disks=n)]
            + [PureShear(ek, ck, kn=kn) for kn in kns])


def code_version() -> str:
    """A fingerprint of the simulation (this module's driver and reduction, dem's code and the
    LAMMPS templates it runs; not the comparison below): a finished point is reused by a
    later run only if the same code computed it."""
    import inspect

    from .validation import code_version as shear_code

    h = hashlib.sha256(repr((RATE, MIN_THIN_SIDE, BLOCKS, MIN_CUT, SERIES, MID_FRAMES, CELLS)).encode())
    for part in (PureShear, input_script, run_seed, coherent_fraction, _blocks, reduce_runs, simulate):
        h.update(inspect.getsource(part).encode())
    h.update(resources.files("roughdisks").joinpath("data/pure_shear.in").read_bytes())
    h.update(shear_code().encode())
    return h.hexdigest()[:16]


def load(path: Path) -> list[dict]:
    """A pure_shear.csv's rows as dicts of floats (validation.load's reading)."""
    from .validation import load as read

    return read(path)


def run(out: Path, progress=print, points: list[PureShear] | None = None, seeds: int = SEEDS) -> list[Path]:
    """Simulate ``points`` (default :func:`jobs`), ``seeds`` each, and write
    ``out/pure_shear.csv`` and ``out/pure_shear.json`` and nothing anywhere else: the folder
    is one of roughdisks' output folders (``roughdisks validate``'s rules: a new or empty
    folder, or one holding the marker; other files are carried over), swapped in whole.  It
    resumes: each finished point is kept at once in ``out/points/`` (one JSON file, written
    whole) and a rerun computes only the points missing there or computed by other code."""
    import shutil

    from .validation import _finished, point_store, render_csv

    if not (isinstance(seeds, int) and 1 <= seeds <= 100):
        raise ValueError(f"seeds must be an integer in [1, 100]; got {seeds!r}")
    out, store = point_store(out)
    points = jobs() if points is None else points
    version = code_version()
    rows = []
    scratch = Path(tempfile.mkdtemp(prefix="roughdisks-pure-shear-"))
    try:
        for k, s in enumerate(points):
            header = {"settings": asdict(s), "seeds": seeds, "code": version}
            path = store / (f"pure_shear_eps{s.epsilon:g}_C{s.concentration:g}_mu{s.mu:g}_N{s.disks}_"
                            f"aspect{s.aspect:g}_kn{s.kn:g}_seed{s.seed}x{seeds}.json")
            res = _finished(path, header)
            if res is None:
                res = simulate(s, seeds, scratch)
                write_file(path, json_text({"header": header, "result": res}) + "\n")
            rows.append({**res, "kn": s.kn})
            progress(f"  [{k + 1}/{len(points)}] eps={s.epsilon:g} C={s.concentration:g}: sigma*xx - sigma*yy = "
                     f"{res['sigma_diff_star']:.4g} +- {res['sigma_diff_star_err']:.2g}, "
                     f"v' = {res['v_prime']:.4g} ({res['wall_time_s']:.0f} s)")
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    meta = {"lammps": dem.lammps_version(), "code": version, "rate": RATE, "seeds": seeds, "blocks": BLOCKS,
            "min_cut": MIN_CUT, "machine_cores": os.cpu_count(),
            # the points' own cost (a resumed run's are those of the runs that computed them)
            "wall_time_s": float(sum(r["wall_time_s"] for r in rows)),
            "points": rows}
    with OutputFolder(out) as stage:
        write_file(stage / "pure_shear.csv", render_csv(rows, COLUMNS))
        write_file(stage / "pure_shear.json", json_text(meta, indent=1) + "\n")
    return [out / "pure_shear.csv", out / "pure_shear.json"]


# --------------------------------------------------------------------------- against the rheology

def _law(rows: list[dict]) -> dict:
    f = lambda k: np.array([r[k] for r in rows], dtype=float)  # noqa: E731
    return {"epsilon": f("epsilon"), "mu": np.where(f("mu") >= dem.INFINITE_MU, math.inf, f("mu")), "B": f("B"),
            "C": f("concentration")}


def rheology_at(rows: list[dict], L) -> dict:
    """roughdisks.rheology (model="kinetic", Henderson's chi) at each row's epsilon, C, mu and
    measured B, for the velocity gradient ``L`` (in units of the rate r: D = h = rho = 1, so
    sigma / C is sigma*), as {sigma_star (n, 2, 2), v_prime, w_prime, mean_spin}."""
    from .rheology import rheology

    law = _law(rows)
    res = rheology(np.broadcast_to(np.asarray(L, dtype=float), (len(rows), 2, 2)), law["C"], epsilon=law["epsilon"],
                   diameter=1.0, thickness=1.0, density=1.0, mu=law["mu"], B=law["B"])
    return {"sigma_star": res.stress / law["C"][:, None, None], "pressure_output_star": res.pressure / law["C"],
            "v_prime": res.fluctuation_velocity, "w_prime": res.spin_fluctuation, "mean_spin": res.mean_spin}


def pure_shear_ratios(rows: list[dict]) -> dict:
    """{quantity: (LAMMPS, rheology)} arrays at every pure-shear row, L = [[1, 0], [0, -1]] r;
    ``pressure_output`` holds the measured p* against the rheology's ``pressure`` output (the
    isotropic Maxwellian's, not -tr(sigma)/2)."""
    t = rheology_at(rows, [[1.0, 0.0], [0.0, -1.0]])
    s = t["sigma_star"]
    f = lambda k: np.array([r[k] for r in rows], dtype=float)  # noqa: E731
    return {"sigma_diff_star": (f("sigma_diff_star"), s[:, 0, 0] - s[:, 1, 1]),
            "pressure_star": (f("pressure_star"), -(s[:, 0, 0] + s[:, 1, 1]) / 2),
            "pressure_output": (f("pressure_star"), t["pressure_output_star"]),
            "v_prime": (f("v_prime"), t["v_prime"]), "w_prime": (f("w_prime"), t["w_prime"])}


def simple_shear_ratios(rows: list[dict]) -> dict:
    """{quantity: (LAMMPS, rheology)} at dem.csv rows, L = [[0, 1], [0, 0]] gamma: the
    rheology's stress is the kinetic model's totals (sigma_xy = T21*, -sigma_yy = T22*,
    -sigma_xx = T11*, times C)."""
    t = rheology_at(rows, [[0.0, 1.0], [0.0, 0.0]])
    s = t["sigma_star"]
    f = lambda k: np.array([r[k] for r in rows], dtype=float)  # noqa: E731
    return {"T21_star_total": (f("T21_star_total"), s[:, 0, 1]), "T22_star_total": (f("T22_star_total"), -s[:, 1, 1]),
            "T11_star_total": (f("T11_star_total"), -s[:, 0, 0]), "v_prime": (f("v_prime"), t["v_prime"])}


def _cell(sim, theory, err=None) -> str:
    pm = f" ± {err:.2g}" if err is not None else ""
    return f"{sim:.4g}{pm} / {theory:.4g} / {sim / theory:.3f}"


def table(rows: list[dict], shear_rows: list[dict]) -> str:
    """Markdown: the pure-shear rows against the rheology (each cell LAMMPS ± error / rheology /
    ratio; the mean normal stress p* against -tr(sigma*)/2 and against the ``pressure`` output), then the simple-shear dataset's rows at the same (epsilon, C, mu) against the
    rheology at L = [[0, gamma], [0, 0]]."""
    ps = pure_shear_ratios(rows)
    lines = ["| ε | C | N | kn | strain kept | σ*xx − σ*yy | p* = −(σ*xx + σ*yy)/2 | p* against `pressure`* | "
             "σ*xy (LAMMPS) | v′/(D r) | w′/r | Ω/r (LAMMPS) | ψ6 | coherent over 3 D, 6 D |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for i, r in enumerate(rows):
        lines.append(f"| {r['epsilon']:g} | {r['concentration']:g} | {int(r['N'])} | {r['kn']:.3g} | "
                     f"{r['steady_strain']:.2f} | "
                     f"{_cell(*(v[i] for v in ps['sigma_diff_star']), r['sigma_diff_star_err'])} | "
                     f"{_cell(*(v[i] for v in ps['pressure_star']), r['pressure_star_err'])} | "
                     f"{_cell(*(v[i] for v in ps['pressure_output']))} | "
                     f"{r['sigma_xy_star']:.2g} ± {r['sigma_xy_star_err']:.2g} | "
                     f"{_cell(*(v[i] for v in ps['v_prime']), r['v_prime_err'])} | "
                     f"{_cell(*(v[i] for v in ps['w_prime']))} | {r['mean_spin']:.2g} ± {r['mean_spin_err']:.2g} | "
                     f"{r['psi6']:.2f} | {r['coherent_fraction_3D']:.3f}, {r['coherent_fraction_6D']:.3f} |")
    keys = {(r["epsilon"], r["concentration"], r["mu"]) for r in rows}
    shear = [r for r in shear_rows if (r["epsilon"], r["concentration"], r["mu"]) in keys]
    lines += ["", "| ε | C | σ*xy = T21* total | −σ*yy = T22* total | −σ*xx = T11* total | v′/(D γ) |",
              "|---|---|---|---|---|---|"]
    if shear:
        ss = simple_shear_ratios(shear)
        for i, r in enumerate(shear):
            lines.append(f"| {r['epsilon']:g} | {r['concentration']:g} | "
                         + " | ".join(_cell(*(v[i] for v in ss[k])) for k in ss) + " |")
    return "\n".join(lines) + "\n"
