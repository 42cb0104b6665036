"""Simulation of sheared rough disks with LAMMPS: the arbiter of the theory.

``roughdisks simulate`` runs one state point; ``roughdisks validate`` the
whole committed dataset (``docs/validation/``).  LAMMPS comes from the
optional extra ``dem`` (``pip install ".[dem]"`` in a checkout, the PyPI wheel of
LAMMPS with MPICH); its ``lmp`` executable is run as a subprocess on input
scripts written from the templates ``data/shear.in`` and ``data/collision.in``.

The system (units: D = 1, areal density rho_s d = 1 so m = pi/4, shear rate
gamma = 1): N identical disks (``fix nve/sphere disc``: K = 1/2) in a
deforming periodic (Lees-Edwards) box, started on a hexagonal lattice at the
area concentration C with a linear velocity profile.  Contacts are
``pair granular``: a Hooke normal spring with the damping that gives the
normal restitution epsilon exactly, and a tangential dashpot capped by
Coulomb friction mu (``linear_nohistory``) whose damping is chosen so that
the slip decays by e^-20 over one contact: a sticking contact leaves no slip
(B = 0, the report's law); mu = 1e6 stands for infinite friction.  Time step:
1/50 of the contact time; stiffness: overlaps about 1e-3 D (see ``Settings``).
The law's restitution parameter is calibrated on head-on collisions averaged
over the phase of first contact within a time step (:func:`calibrated`).

Measured after a steady state found by the MSER-5 rule on the shear stress
(the start of the series whose removal minimises the standard error of what
remains), with errors from 10 block averages per seed pooled over seeds:
collisional (contact virial) and total stresses in the report's units
T* = T / (rho_s d C D^2 gamma^2); v'/(D gamma) from ``temp/deform`` (the rms
fluctuation about the imposed profile); spins; the collision rate per disk,
mean contacts per disk over the contact time; the normal stress T11* along
the flow; the pair distribution at contact chi (LAMMPS' ``compute rdf``
extrapolated to r = D, :func:`contact_value`) and the collision rate and
dissipation over Enskog's for uncorrelated pairs (:func:`enskog_loss`); and,
from frames saved every 0.4 contact times at the end, the fluctuation
distributions, the contact and approach angles theta, alpha at impact in the
report's frame, the spin-velocity correlation of colliding pairs and the
hexatic order psi6.  ``docs/validation.md`` defines every column.  A run may
use several MPI ranks (``ranks``: ``mpirun -np``).
"""

from __future__ import annotations

import ctypes
import math
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field, replace
from importlib import resources
from pathlib import Path
from string import Template

import numpy as np

from .dem_frames import (  # noqa: F401  (the frame analysis, re-exported)
    CHI_FIT, RDF_BIN, RDF_CUTOFF, _frames, _impacts, _moments, _pairs, _rdf, _theory_mean_sin2theta, contact_value,
    mser5,
)

MASS = math.pi / 4  # a disk of diameter 1 and areal density 1
K = 0.5  # I / (m (D/2)^2) of a uniform disk
CO = 0.906  # the report's densest concentration, for s/D in the theory's rate v'/s
INFINITE_MU = 1e6
COLUMNS = ("epsilon", "concentration", "mu", "B", "N", "strain", "seeds", "T21_star", "T21_star_err",
           "T22_star", "T22_star_err", "T21_star_total", "T22_star_total", "v_prime", "w_prime", "Tr_over_Tt",
           "collision_rate", "T11_star", "T11_star_err", "T11_star_total", "chi_measured", "chi_measured_err",
           "collision_rate_over_enskog", "dissipation_over_enskog", "spin_velocity_correlation", "spin_pair_correlation",
           "psi6")


def gap_factor(concentration: float) -> float:
    """s/D = (Co/C)^(1/2) - 1 (eq 13), Co the report's densest concentration."""
    return math.sqrt(CO / concentration) - 1


class SimulationError(RuntimeError):
    """LAMMPS is missing or a run failed; the message says which, in one line."""


def lmp_executable() -> str:
    """``$ROUGHDISKS_LMP`` if set (a LAMMPS of your own, with GRANULAR), else the ``lmp``
    of the ``dem`` extra (beside this Python), else ``lmp`` on PATH."""
    own = os.environ.get("ROUGHDISKS_LMP")
    if own:
        if not (Path(own).is_file() and os.access(own, os.X_OK)):
            raise SimulationError(f"ROUGHDISKS_LMP={own} is not an executable; unset it to use the dem extra's "
                                  'LAMMPS (pip install ".[dem]" in a checkout of roughdisks)')
        return own
    found = _beside_python("lmp")
    if not found:
        raise SimulationError('LAMMPS is not installed: pip install ".[dem]" in a checkout of roughdisks '
                              "(the dem extra)")
    return found


# --------------------------------------------------------------------------- the contact law

@dataclass(frozen=True)
class Contact:
    """Hooke normal spring kn with the damping of restitution ``epsilon_law``, and a
    tangential dashpot capped at mu F_n.  ``epsilon_law`` is what LAMMPS is given;
    :func:`calibrated` picks it so that head-on collisions measured in LAMMPS give the
    asked restitution on average over the phase of first contact within a time step."""

    epsilon_law: float
    mu: float = INFINITE_MU
    kn: float = 2e5  # overlap ~ V sqrt(m_eff / kn) ~ 1e-3 D at the speeds of this flow
    slip_decay: float = 20.0  # eta_t t_c / m_t: the slip falls by e^-20 in one contact (B = 0)

    @property
    def epsilon(self) -> float:
        return self.epsilon_law

    @property
    def m_eff(self) -> float:
        return MASS / 2

    @property
    def eta_n(self) -> float:
        """Normal damping that gives restitution epsilon (LAMMPS' coeff_restitution)."""
        if self.epsilon <= 0:
            return 2 * math.sqrt(self.m_eff * self.kn)
        return math.sqrt(4 * self.m_eff * self.kn / (1 + (math.pi / math.log(self.epsilon)) ** 2))

    @property
    def contact_time(self) -> float:
        """Duration of a binary contact (damped half period; independent of the impact speed)."""
        w2 = self.kn / self.m_eff - (self.eta_n / (2 * self.m_eff)) ** 2
        return math.pi / math.sqrt(w2)

    @property
    def dt(self) -> float:
        return self.contact_time / 50

    @property
    def xt(self) -> float:
        """LAMMPS' tangential damping factor eta_t / eta_n for the chosen slip decay."""
        m_t = self.m_eff * K / (1 + K)  # reduced mass of the contact slip
        return self.slip_decay * m_t / (self.eta_n * self.contact_time)

    def pair_coeff(self) -> str:
        return (f"hooke {self.kn:.10g} {self.epsilon_law:.12g} tangential linear_nohistory {self.xt:.10g} "
                f"{self.mu:.10g} damping coeff_restitution")


def _die_with_parent() -> None:
    """In the child, before exec (Linux): SIGTERM when roughdisks dies, whatever kills it
    (a SIGTERM or SIGKILL of roughdisks left LAMMPS running); elsewhere nothing."""
    try:
        ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass


#: seconds of silence after which a LAMMPS run is taken for hung and stopped (every run
#: prints its thermo line at least once per strain unit: about 0.2 s for 480 disks);
#: $ROUGHDISKS_LMP_TIMEOUT overrides it
SILENCE_LIMIT = 600.0


def _silence_limit() -> float:
    text = os.environ.get("ROUGHDISKS_LMP_TIMEOUT")
    if not text:
        return SILENCE_LIMIT
    try:
        value = float(text)
    except ValueError:
        value = math.nan
    if not value > 0 or math.isinf(value):
        raise ValueError(f"ROUGHDISKS_LMP_TIMEOUT must be a number of seconds in (0, inf); got {text!r}")
    return value


def _beside_python(name: str) -> str | None:
    """The program ``name`` beside this Python (a venv's bin/, where the dem extra's wheels put
    it), else on PATH; None if neither."""
    here = Path(sys.executable).parent / name
    return str(here) if here.exists() else shutil.which(name)


def mpirun_executable() -> str:
    """MPICH's ``mpirun`` of the ``dem`` extra (beside this Python, from the ``lammps[mpi]``
    wheel), else ``mpirun`` on PATH."""
    found = _beside_python("mpirun")
    if not found:
        raise SimulationError('mpirun is not installed (it comes with the dem extra: pip install ".[dem]" in a '
                              "checkout of roughdisks)")
    return found


def _run_lmp(script: str, folder: Path, progress=None, total_steps: int | None = None, ranks: int = 1) -> int:
    """Run LAMMPS on ``script`` in ``folder`` (``ranks`` > 1: ``mpirun -np ranks``, LAMMPS'
    own domain decomposition) and return the number of MPI tasks its log reports.  A run
    that prints nothing for :data:`SILENCE_LIMIT` seconds is stopped with a
    :class:`SimulationError`; so is one that fails (the message keeps its last lines)."""
    import queue
    import threading

    limit = _silence_limit()
    (folder / "in.lmp").write_text(script)
    cmd = [lmp_executable(), "-in", "in.lmp", "-log", "log.lammps", "-echo", "none", "-nocite"]
    if ranks > 1:
        cmd = [mpirun_executable(), "-np", str(ranks), *cmd]
    tail, tasks = [], 1
    with subprocess.Popen(cmd, cwd=folder, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                          start_new_session=True,  # its own process group: mpirun's ranks are stopped with it
                          preexec_fn=_die_with_parent if sys.platform == "linux" else None) as proc:
        def stop():
            try:
                os.killpg(proc.pid, signal.SIGKILL)
            except OSError:
                proc.kill()

        lines: queue.Queue = queue.Queue()

        def read():
            for line in proc.stdout:
                lines.put(line)
            lines.put(None)

        threading.Thread(target=read, daemon=True).start()
        try:
            while True:
                try:
                    line = lines.get(timeout=limit)
                except queue.Empty:
                    stop()
                    last = " | ".join(ln.strip() for ln in tail[-2:] if ln.strip()) or "no output"
                    raise SimulationError(f"LAMMPS ({cmd[0]}) printed nothing for {limit:g} s and was stopped as hung "
                                          f"(ROUGHDISKS_LMP_TIMEOUT sets the limit); last output: {last}") from None
                if line is None:
                    break
                tail = (tail + [line])[-20:]
                words = line.split()
                if progress and total_steps and len(words) == 3 and words[0].isdigit():  # thermo: step T21 temp
                    progress(int(words[0]))
                if line.startswith("Loop time of") and " procs " in line:  # "Loop time of 1.2 on 2 procs for ..."
                    tasks = int(line.split(" on ", 1)[1].split()[0])
        except BaseException:  # Ctrl-C or a failing progress callback: the child goes too
            stop()
            raise
    if proc.returncode != 0:
        # the folder is temporary and gone by the time the message is read: the reason is in it
        lines = [ln.strip() for ln in tail if ln.strip()]
        error = next((ln for ln in lines if ln.startswith("ERROR")), " | ".join(lines[-3:]) or "no output")
        how = f"killed by signal {-proc.returncode}" if proc.returncode < 0 else f"exit status {proc.returncode}"
        raise SimulationError(f"LAMMPS failed ({how}): {error}")
    return tasks


# --------------------------------------------------------------------------- two-disk collisions

#: first-contact phases the calibration averages over (a flow's contacts begin at any phase of a step)
PHASES = 64


def collisions(contact: Contact, angle_deg: float, phases, speed: float = 1.0, folder: Path | None = None) -> dict:
    """Collisions through LAMMPS, one pair of disks per entry of ``phases`` (all in one run,
    the pairs far apart): disk A at speed ``speed``, ``angle_deg`` from the line of centres,
    hits B at rest; first contact falls a fraction ``phase`` (in [0, 1)) of a time step
    before the first force evaluation that sees it (0: contact begins at a step boundary).
    Returns arrays, one value per pair: the normal restitution ``epsilon`` (relative normal
    speed after over before), the slip ratio ``B`` = g*/g (contact slip after over before),
    and B's velocity ``vB`` (pairs x 2) and spin ``wB``, and A's ``vA``, ``wA``."""
    phases = np.atleast_1d(np.asarray(phases, dtype=float))
    if not np.all((phases >= 0) & (phases < 1)):
        raise ValueError(f"phases must be in [0, 1); got {phases.min()!r}..{phases.max()!r}")
    phi = math.radians(angle_deg)
    vx, vy = speed * math.cos(phi), speed * math.sin(phi)
    # gap g along x closed in (1 - phase) of a step: contact begins `phase` of a step before the force sees it
    gaps = (1 - phases) * contact.dt * vx + 1e-12
    atoms = "\n".join(f"create_atoms    1 single 0 {3 * k} 0\ncreate_atoms    2 single {-(1 + float(g))!r} {3 * k} 0"
                       for k, g in enumerate(gaps))
    steps = int(math.ceil(3 * contact.contact_time / contact.dt)) + 2
    text = Template(resources.files("roughdisks").joinpath("data/collision.in").read_text()).substitute(
        pairs=len(phases), speed=speed, angle_deg=angle_deg, atoms=atoms, ymax=3 * len(phases),
        vx=repr(vx), vy=repr(vy), contact_law=contact.pair_coeff(), dt=repr(contact.dt), steps=steps)
    with tempfile.TemporaryDirectory(dir=folder) as tmp:
        _run_lmp(text, Path(tmp))
        rows = (Path(tmp) / "collision.dump").read_text().split("ITEM: ATOMS")[-1].strip().splitlines()[1:]
    d = np.array([r.split() for r in rows], dtype=float)  # id type x y vx vy omegaz, sorted by id
    b, a = d[0::2], d[1::2]  # ids 2k+1 = B, 2k+2 = A
    vrel = a[:, 4:6] - b[:, 4:6]
    g_after = vrel[:, 1] + 0.5 * (a[:, 6] + b[:, 6])  # normal (1, 0), tangent (0, 1), no spin before
    return {"epsilon": -vrel[:, 0] / vx, "B": g_after / vy if vy else np.zeros(len(phases)),
            "vA": a[:, 4:6], "vB": b[:, 4:6], "wA": a[:, 6], "wB": b[:, 6]}


def two_disk_collision(contact: Contact, angle_deg: float, speed: float = 1.0, folder: Path | None = None,
                       phase: float = 0.5) -> dict:
    """One collision (:func:`collisions`, first contact at ``phase`` of a step, by default
    mid-step), as a dict of floats."""
    got = collisions(contact, angle_deg, [phase], speed, folder)
    return {"angle_deg": angle_deg, "epsilon": float(got["epsilon"][0]), "B": float(got["B"][0]),
            "vA": got["vA"][0].tolist(), "vB": got["vB"][0].tolist(), "wA": float(got["wA"][0]),
            "wB": float(got["wB"][0])}


def phase_averaged_restitution(contact: Contact, phases: int = PHASES, folder: Path | None = None) -> dict:
    """The head-on restitution averaged over first-contact phases spread uniformly over one
    time step ((k + 1/2)/phases), what a flow sees: its ``mean``, ``std`` and ``min``, ``max``."""
    e = collisions(contact, 0.0, (np.arange(phases) + 0.5) / phases, folder=folder)["epsilon"]
    return {"mean": float(e.mean()), "std": float(e.std()), "min": float(e.min()), "max": float(e.max())}


_CALIBRATED: dict = {}


def calibrated(epsilon: float, mu: float = INFINITE_MU, kn: float = 2e5) -> Contact:
    """The contact whose head-on restitution, averaged over the phase of first contact within
    a time step (:func:`phase_averaged_restitution`) and measured in LAMMPS, is ``epsilon``
    (to 1e-6; a secant on the law's parameter, a few LAMMPS runs of 64 pairs, remembered per
    process).  At 50 steps per contact the restitution of a collision that begins at a step
    boundary is about 0.006 above the phase average (0.806 against 0.800 for a law parameter
    of 0.8): calibrating on that one collision gave flows whose restitution was 0.006 low."""
    key = (epsilon, mu, kn)
    if key not in _CALIBRATED:
        def measured(e_law):
            return phase_averaged_restitution(Contact(e_law, mu, kn))["mean"]

        x0, x1 = epsilon, max(1e-3, min(1.0, epsilon - (measured(epsilon) - epsilon)))
        f0, f1 = measured(x0) - epsilon, measured(x1) - epsilon
        for _ in range(8):
            if abs(f1) < 1e-6 or f1 == f0:
                break
            x0, x1, f0 = x1, min(1.0, max(1e-3, x1 - f1 * (x1 - x0) / (f1 - f0))), f1
            f1 = measured(x1) - epsilon
        _CALIBRATED[key] = Contact(x1, mu, kn)
    return _CALIBRATED[key]


# --------------------------------------------------------------------------- sheared system

@dataclass(frozen=True)
class Settings:
    """One state point.  ``disks`` is a target: the hexagonal start rounds it."""

    epsilon: float
    concentration: float
    mu: float = INFINITE_MU
    disks: int = 480
    strain: float = 60.0
    seed: int = 1
    kn: float = 2e5
    frames_strain: float = 1.0  # strain at the end saved as frames (distributions, impacts)

    def __post_init__(self):
        # epsilon = 1: no normal damping, and the tangential damping that destroys slip
        # is LAMMPS' multiple of it (Contact.xt), so the report's contact cannot be built
        checks = [("epsilon", self.epsilon, 0 < self.epsilon < 1, "(0, 1) (at 1 the contact has no damping, "
                   "and its tangential damping, which destroys slip, is a multiple of that)"),
                  # below 0.01 the box is so wide that its sheared edges cross the neighbour bins every
                  # step (measured: 16 disks at C = 1e-6 over 60 s for 3 strain units, 16 s at C = 0.1)
                  ("concentration", self.concentration, 0.01 <= self.concentration < 0.85, "[0.01, 0.85)"),
                  ("mu", self.mu, self.mu > 0, "(0, inf]"),
                  ("disks", self.disks, 16 <= self.disks <= 20000, "[16, 20000]"),
                  ("strain", self.strain, self.strain > self.frames_strain + 1, f"({self.frames_strain + 1:g}, inf)"),
                  ("kn", self.kn, self.kn >= 1e3, "[1e3, inf)")]
        for name, value, ok, rng in checks:
            if not ok or (isinstance(value, float) and math.isnan(value)):
                raise ValueError(f"{name} must be in {rng}; got {value!r}")
        if math.isinf(self.mu):
            object.__setattr__(self, "mu", INFINITE_MU)

    @property
    def contact(self) -> Contact:
        return calibrated(self.epsilon, self.mu, self.kn)

    @property
    def n_disks(self) -> int:
        """The number of disks the hexagonal start holds (2 nx ny)."""
        nx, ny, _ = self.lattice()
        return 2 * nx * ny

    def lattice(self) -> tuple[int, int, float]:
        """(nx, ny, a): a hexagonal lattice of 2 nx ny disks at concentration C in a near-square box."""
        rho = 4 * self.concentration / math.pi  # disks per unit area
        a = math.sqrt(2 / (rho * math.sqrt(3)))
        ny = max(2, round(math.sqrt(self.disks / (2 * math.sqrt(3)))))
        nx = max(2, round(self.disks / (2 * ny)))
        return nx, ny, a


def input_script(s: Settings) -> tuple[str, dict]:
    """The LAMMPS input for ``s`` and the derived run parameters."""
    nx, ny, a = s.lattice()
    c = s.contact
    row_every = max(10, int(round(0.05 / c.dt / 10)) * 10)  # a row of averages every ~0.05 strain
    steps_frames = int(round(s.frames_strain / c.dt))
    steps_main = int(round((s.strain - s.frames_strain) / c.dt / row_every)) * row_every
    frame_every = max(1, int(0.4 * c.contact_time / c.dt))  # every contact seen at least once
    params = dict(disks=s.n_disks, number_density=repr(4 * s.concentration / math.pi), nx=nx, ny=ny,
                  Ly=repr(ny * a * math.sqrt(3)), initial_temperature=0.1, seed=1000 + s.seed,
                  contact_law=c.pair_coeff(), thermo_every=row_every * 20, sample_every=10,
                  samples_per_row=row_every // 10, row_every=row_every, dt=repr(c.dt),
                  steps_main=steps_main, frame_every=frame_every, steps_frames=steps_frames,
                  ghost_cutoff=RDF_CUTOFF + 0.5, rdf_bins=int(round(RDF_CUTOFF / RDF_BIN)), rdf_cutoff=RDF_CUTOFF,
                  rdf_every=row_every // 5, rdf_repeat=100, rdf_block=20 * row_every)
    text = Template(resources.files("roughdisks").joinpath("data/shear.in").read_text()).substitute(params)
    return text, params


@dataclass
class Run:
    """One seed: the averaged series after the steady-state cut, and the frame statistics."""

    rows: np.ndarray  # strain, T21, T22, T21_kin, T22_kin, v2, Omega, w2, contacts, T11, T11_kin
    start: int  # first steady row
    rdf_strain: np.ndarray = None  # strain at the end of each block of g(r)
    rdf_r: np.ndarray = None
    rdf_g: np.ndarray = None  # block x bin
    ranks: int = 1  # MPI tasks, as LAMMPS reported them
    frames: dict = field(default_factory=dict)
    wall_time: float = 0.0


def run_seed(s: Settings, folder: Path | None = None, progress=None, ranks: int = 1) -> Run:
    """Run one seed of ``s`` in LAMMPS (on ``ranks`` MPI ranks) and reduce its output."""
    text, params = input_script(s)
    n = params["disks"]
    total = params["steps_main"] + params["steps_frames"]
    t0 = time.perf_counter()
    with tempfile.TemporaryDirectory(dir=folder) as tmp:
        tmp = Path(tmp)
        tasks = _run_lmp(text, tmp, progress, total, ranks)
        raw = np.loadtxt(tmp / "series.txt", comments="#")
        rdf_steps, rdf_r, rdf_g = _rdf(tmp / "rdf.txt")
        boxes, frames = _frames(tmp / "frames.dump", n)
    wall = time.perf_counter() - t0
    C, dt = s.concentration, s.contact.dt
    strain = raw[:, 0] * dt
    v2 = raw[:, 5] * (2 * n - 2) / (n * MASS)  # <|v - u|^2> from temp/deform (kB = 1, 2N - 2 dof)
    rows = np.column_stack([strain, -raw[:, 1] / C, raw[:, 2] / C, -raw[:, 3] / C, raw[:, 4] / C, v2,
                            raw[:, 6], raw[:, 7] - raw[:, 6] ** 2, raw[:, 8], raw[:, 9] / C, raw[:, 10] / C])
    start = mser5(rows[:, 1] + rows[:, 3])

    # frame statistics: the velocity profile, fluctuation distributions, impacts
    fl, sp, slopes, r2 = [], [], [], []
    for f in frames:
        slope, icpt = np.polyfit(f[:, 2], f[:, 3], 1)
        resid = f[:, 3] - (slope * f[:, 2] + icpt)
        slopes.append(slope)
        r2.append(1 - resid.var() / f[:, 3].var())
        fl.append(np.column_stack([resid, f[:, 4]]))
        sp.append(f[:, 5] - f[:, 5].mean())
    fl, sp = np.concatenate(fl), np.concatenate(sp)
    speed = np.hypot(fl[:, 0], fl[:, 1])
    nx, ny, a = s.lattice()
    imp = _impacts(boxes, frames, psi6_cutoff=1.25 * a)  # between the hexagonal shells a and sqrt(3) a
    theta = imp["theta"]
    window = (len(frames) - 1) * params["frame_every"] * dt
    stats = {
        "profile_slope": float(np.mean(slopes)), "profile_r2": float(np.mean(r2)),
        "speed_moment_ratio": _moments(speed),  # <s^4>/<s^2>^2: 1 constant magnitude, 2 for a 2-D Maxwellian
        "velocity_component_kurtosis": _moments(fl.ravel()),  # 1.5 constant magnitude, 3 Gaussian
        "spin_kurtosis": _moments(sp),  # 1 for +-w', 3 Gaussian
        "impacts": len(theta), "impact_rate": 2 * len(theta) / (n * window) if window else float("nan"),
        "speed_hist": np.histogram(speed / np.sqrt(np.mean(speed**2)), bins=30, range=(0, 3))[0].tolist(),
        "spin_hist": np.histogram(sp / np.sqrt(np.mean(sp**2)), bins=30, range=(-3, 3))[0].tolist(),
        **{k: v.tolist() for k, v in imp.items()},
    }
    return Run(rows=rows, start=start, frames=stats, wall_time=wall, rdf_strain=rdf_steps * dt, rdf_r=rdf_r,
               rdf_g=rdf_g, ranks=tasks)


def _blocks(x: np.ndarray, n: int = 10) -> np.ndarray:
    m = len(x) // n
    return x[: m * n].reshape(n, m).mean(axis=1)


def reduce_runs(s: Settings, runs: list[Run], slip: float | None = None) -> dict:
    """Means and block-average errors pooled over seeds, and the frame statistics pooled;
    ``slip`` is the contact law's measured B (:func:`slip_ratio`, taken as 0 if not given),
    which the Enskog dissipation rate takes."""
    cols = {"T21_star": 1, "T22_star": 2, "T21_kin": 3, "T22_kin": 4, "v2": 5, "Omega": 6, "w2": 7, "contacts": 8,
            "T11_star": 9, "T11_kin": 10}
    blocks = {k: np.concatenate([_blocks(r.rows[r.start:, i]) for r in runs]) for k, i in cols.items()}
    mean = {k: float(b.mean()) for k, b in blocks.items()}
    err = {k: float(b.std(ddof=1) / math.sqrt(len(b))) for k, b in blocks.items()}
    v_prime = math.sqrt(mean["v2"])
    w_prime = math.sqrt(mean["w2"])
    c = s.contact
    rate = mean["contacts"] / c.contact_time
    gap = gap_factor(s.concentration)
    theta = np.concatenate([r.frames["theta"] for r in runs])
    alpha = np.concatenate([r.frames["alpha"] for r in runs])
    # the pair distribution at contact: g(r) of the steady blocks, pooled; error from the per-seed values
    steady = [r.rdf_g[r.rdf_strain > r.rows[r.start, 0]] for r in runs]
    if not sum(len(st) for st in steady):  # a run too short for a steady block of g(r): all of them
        steady = [r.rdf_g for r in runs]
    g_mean = np.concatenate(steady).mean(axis=0)
    chi = contact_value(runs[0].rdf_r, g_mean)
    chi_blocks = [contact_value(runs[0].rdf_r, b) for st in steady for b in st]
    chi_err = float(np.std(chi_blocks, ddof=1) / math.sqrt(len(chi_blocks))) if len(chi_blocks) > 1 else float("nan")
    n = 4 * s.concentration / math.pi
    enskog_rate = 2 * n * chi * math.sqrt(math.pi / 2) * v_prime  # 2 n chi D sqrt(pi T/m), T/m = v'^2/2
    sv = np.concatenate([r.frames["slip_v"] for r in runs])
    sw = np.concatenate([r.frames["slip_w"] for r in runs])
    corr = float(np.corrcoef(sv, sw)[0, 1]) if len(sv) > 2 else float("nan")
    # the partners' spin fluctuations at impact, both orders (the correlation of a pair, not of A with B)
    sa = np.concatenate([r.frames["spin_a"] for r in runs])
    sb = np.concatenate([r.frames["spin_b"] for r in runs])
    pair_corr = float(np.corrcoef(np.r_[sa, sb], np.r_[sb, sa])[0, 1]) if len(sa) > 2 else float("nan")
    B = slip if slip is not None else 0.0
    enskog = enskog_loss(s.epsilon, s.mu, B, v_prime, w_prime, mean["Omega"], chi, n)
    T21_total = mean["T21_star"] + mean["T21_kin"]
    R = 1 / (2 * math.sqrt(2) * v_prime)
    a2 = np.arccos(np.clip(R * np.sin(2 * theta), -1, 1))
    out = {
        "epsilon": s.epsilon, "concentration": s.concentration, "mu": s.mu, "B": None,
        "N": s.n_disks, "strain": s.strain, "seeds": len(runs),
        "T21_star": mean["T21_star"], "T21_star_err": err["T21_star"],
        "T22_star": mean["T22_star"], "T22_star_err": err["T22_star"],
        "T21_star_total": mean["T21_star"] + mean["T21_kin"], "T22_star_total": mean["T22_star"] + mean["T22_kin"],
        "v_prime": v_prime, "w_prime": w_prime, "Tr_over_Tt": K / 4 * mean["w2"] / mean["v2"],
        "collision_rate": rate,
        "T11_star": mean["T11_star"], "T11_star_err": err["T11_star"], "T11_star_total": mean["T11_star"] + mean["T11_kin"],
        "chi_measured": chi, "chi_measured_err": chi_err, "collision_rate_over_enskog": _ratio(rate, enskog_rate),
        # measured loss per disk and unit time: the shear work T21 gamma / n (steady state), T21 = C T21*_total
        "dissipation_over_enskog": _ratio(s.concentration * T21_total / n, enskog["loss_rate"]),
        "spin_velocity_correlation": corr, "spin_pair_correlation": pair_corr,
        "psi6": float(np.mean(np.concatenate([r.frames["psi6"] for r in runs]))),
        # beyond the CSV columns
        "T11_star_total_err": math.hypot(err["T11_star"], err["T11_kin"]),
        "enskog_rate": enskog_rate, "enskog_rate_sheared": enskog["rate"], "enskog_loss_rate": enskog["loss_rate"],
        "psi6_max": float(np.max(np.concatenate([r.frames["psi6"] for r in runs]))),
        "T21_star_total_err": math.hypot(err["T21_star"], err["T21_kin"]),
        "T22_star_total_err": math.hypot(err["T22_star"], err["T22_kin"]),
        "v_prime_err": _ratio(err["v2"], 2 * v_prime), "w_prime_err": _ratio(err["w2"], 2 * w_prime),
        "Omega_over_gamma": mean["Omega"], "Omega_over_gamma_err": err["Omega"],
        "collision_rate_theory": v_prime / gap, "impact_rate": float(np.mean([r.frames["impact_rate"] for r in runs])),
        "steady_from_strain": [float(r.rows[r.start, 0]) for r in runs],
        "profile_slope": float(np.mean([r.frames["profile_slope"] for r in runs])),
        "profile_r2": float(np.mean([r.frames["profile_r2"] for r in runs])),
        "speed_moment_ratio": float(np.mean([r.frames["speed_moment_ratio"] for r in runs])),
        "velocity_component_kurtosis": float(np.mean([r.frames["velocity_component_kurtosis"] for r in runs])),
        "spin_kurtosis": float(np.mean([r.frames["spin_kurtosis"] for r in runs])),
        "impacts": int(len(theta)),
        "mean_sin2theta": float(np.mean(np.sin(2 * theta))) if len(theta) else float("nan"),
        "mean_sin2theta_theory": _theory_mean_sin2theta(R),
        "mean_abs_alpha_over_alpha2": float(np.mean(np.abs(alpha) / a2)) if len(theta) else float("nan"),
        "outside_collision_domain": float(np.mean(np.abs(alpha) > a2)) if len(theta) else float("nan"),
        "speed_hist": np.sum([r.frames["speed_hist"] for r in runs], axis=0).tolist(),
        "spin_hist": np.sum([r.frames["spin_hist"] for r in runs], axis=0).tolist(),
        "theta_hist": np.histogram(theta, bins=18, range=(0, math.pi))[0].tolist(),
        "alpha_over_alpha2_hist": np.histogram(alpha / a2, bins=20, range=(-1.5, 1.5))[0].tolist(),
        "kn": s.kn, "dt": c.dt, "contact_time": c.contact_time, "xt": c.xt,
        "wall_time_s": float(sum(r.wall_time for r in runs)), "ranks": max(r.ranks for r in runs),
    }
    return out


def _ratio(a: float, b: float) -> float:
    """a / b, NaN where b is 0 (no pair near contact in a run: chi = 0)."""
    return a / b if b else float("nan")


def enskog_loss(epsilon: float, mu: float, B: float, v_prime: float, w_prime: float, Omega: float, chi: float,
                n: float, samples: int = 2_000_000, seed: int = 1) -> dict:
    """Enskog's collision rate and energy loss per disk and unit time for uncorrelated pairs in
    simple shear (gamma = 1, D = 1, m = pi/4): each disk's velocity is the mean flow u = y x
    plus an isotropic Gaussian fluctuation with <|v - u|^2> = v'^2, its spin Omega plus a
    Gaussian fluctuation of variance w'^2, independently of every other disk; pairs meet at
    contact with density n^2 chi / 2.  The contact is hard and obeys Walton's law: normal
    restitution epsilon; a contact sticks, leaving slip B g_t, unless that needs a tangential
    impulse above mu times the normal one, and then slides.  Returns ``rate`` =
    n chi D <(g.k)+> integrated over contact directions k (collisions per disk and unit time)
    and ``loss_rate`` = (n chi D / 2) times the same integral of (g.k)+ dE (energy lost per
    disk and unit time).  Monte Carlo over ``samples`` pairs (fixed seed; relative error about
    0.3 %, measured against the analytic limit of fast fluctuations)."""
    rng = np.random.default_rng(seed)
    th = rng.uniform(0, 2 * math.pi, samples)
    k = np.stack([np.cos(th), np.sin(th)])  # from A to B; B sits at r_A + D k
    t = np.stack([-k[1], k[0]])  # z x k
    c = rng.normal(0.0, v_prime / math.sqrt(2), (2, 2, samples))  # (disk, component, sample)
    spin = Omega + rng.normal(0.0, w_prime, (2, samples))
    g = c[0] - c[1] + np.stack([-k[1], np.zeros(samples)])  # u(y_A) - u(y_B) = -D k_y x
    gn = np.einsum("is,is->s", g, k)  # approach speed, > 0 for a collision
    gt = np.einsum("is,is->s", g, t) + 0.5 * (spin[0] + spin[1])  # contact slip of A over B
    m_eff = MASS / 2
    m_t = m_eff * K / (1 + K)
    hit = gn > 0
    gn, gt = gn[hit], gt[hit]
    jn = m_eff * (1 + epsilon) * gn
    stick = m_t * (1 - B) * np.abs(gt) <= (mu if mu < INFINITE_MU else math.inf) * jn
    gt_after = np.where(stick, B * gt, gt - np.sign(gt) * mu * jn / m_t)
    loss = 0.5 * m_eff * (1 - epsilon**2) * gn**2 + 0.5 * m_t * (gt**2 - gt_after**2)
    integral = 2 * math.pi / samples  # the mean over contact directions times 2 pi
    return {"rate": n * chi * integral * float(np.sum(gn)),
            "loss_rate": 0.5 * n * chi * integral * float(np.sum(gn * loss))}


def slip_ratio(epsilon: float, mu: float, folder: Path | None = None, angle_deg: float = 10.0) -> float:
    """B of the contact law, as a two-disk collision measures it (a sticking impact)."""
    return two_disk_collision(calibrated(epsilon, mu), angle_deg, folder=folder)["B"]


def simulate(s: Settings, seeds: int = 2, progress_bar: bool = True, folder: Path | None = None,
             ranks: int = 1) -> dict:
    """All seeds of one state point, reduced; ``B`` measured by a two-disk collision.  With
    ``ranks`` > 1 each seed runs on that many MPI ranks (``mpirun -np``; the result's
    ``ranks`` is what LAMMPS reported)."""
    if not (isinstance(ranks, int) and 1 <= ranks <= 1024):
        raise ValueError(f"ranks must be an integer in [1, 1024]; got {ranks!r}")
    from tqdm import tqdm

    _, params = input_script(s)
    total = params["steps_main"] + params["steps_frames"]
    runs = []
    with tqdm(total=seeds * total, desc=f"LAMMPS eps={s.epsilon:g} C={s.concentration:g}", unit="step",
              unit_scale=True, delay=1.0, disable=not progress_bar, leave=False) as bar:
        for k in range(seeds):
            def progress(step, base=k * total):
                bar.n = base + step
                bar.refresh()

            runs.append(run_seed(replace(s, seed=s.seed + k), folder, progress, ranks))
    B = slip_ratio(s.epsilon, s.mu, folder)
    out = reduce_runs(s, runs, B)
    out["B"] = B
    return out


def lammps_version() -> str:
    text = subprocess.run([lmp_executable(), "-h"], capture_output=True, text=True).stdout
    for line in text.splitlines():  # "Large-scale Atomic/Molecular Massively Parallel Simulator - 22 Jul 2025 - Update 4"
        if "Parallel Simulator" in line and " - " in line:
            return line.split(" - ", 1)[1].strip()
    return "unknown"

