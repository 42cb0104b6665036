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

Measured after a steady state found by the MSER-5 rule on the shear stress
(the start of the series whose removal minimises the standard error of what
remains), with errors from 10 block averages per seed pooled over seeds:
collisional (contact virial) and total stresses in the report's units
T* = T / (rho_s d C D^2 gamma^2); v'/(D gamma) from ``temp/deform`` (the rms
fluctuation about the imposed profile); spins; the collision rate per disk,
mean contacts per disk over the contact time; and, from frames saved every
0.4 contact times at the end, the fluctuation distributions and the contact
and approach angles theta, alpha at impact, in the report's frame.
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

MASS = math.pi / 4  # a disk of diameter 1 and areal density 1
K = 0.5  # I / (m (D/2)^2) of a uniform disk
CO = 0.906  # the report's densest concentration, for s/D in the theory's rate v'/s
INFINITE_MU = 1e6
COLUMNS = ("epsilon", "concentration", "mu", "B", "N", "strain", "seeds", "T21_star", "T21_star_err",
           "T22_star", "T22_star_err", "T21_star_total", "T22_star_total", "v_prime", "w_prime", "Tr_over_Tt",
           "collision_rate")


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
    here = Path(sys.executable).parent / "lmp"
    found = str(here) if here.exists() else shutil.which("lmp")
    if not found:
        raise SimulationError('LAMMPS is not installed: pip install ".[dem]" in a checkout of roughdisks '
                              "(the dem extra)")
    return found


# --------------------------------------------------------------------------- the contact law

@dataclass(frozen=True)
class Contact:
    """Hooke normal spring kn with the damping of restitution ``epsilon_law``, and a
    tangential dashpot capped at mu F_n.  ``epsilon_law`` is what LAMMPS is given;
    :func:`calibrated` picks it so that a measured head-on collision gives the asked
    restitution (at 50 steps per contact the time step alone adds about 0.006)."""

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


_CALIBRATED: dict = {}


def calibrated(epsilon: float, mu: float = INFINITE_MU, kn: float = 2e5) -> Contact:
    """The contact whose head-on collision, measured in LAMMPS, has restitution ``epsilon``
    (to 1e-6; a secant on the law's parameter, a few two-disk runs, remembered per process)."""
    key = (epsilon, mu, kn)
    if key not in _CALIBRATED:
        def measured(e_law):
            return two_disk_collision(Contact(e_law, mu, kn), 0.0)["epsilon"]

        x0, x1 = epsilon, max(1e-3, min(1.0, epsilon - (measured(epsilon) - epsilon)))
        f0, f1 = measured(x0) - epsilon, measured(x1) - epsilon
        for _ in range(8):
            if abs(f1) < 1e-6 or f1 == f0:
                break
            x0, x1, f0 = x1, min(1.0, max(1e-3, x1 - f1 * (x1 - x0) / (f1 - f0))), f1
            f1 = measured(x1) - epsilon
        _CALIBRATED[key] = Contact(x1, mu, kn)
    return _CALIBRATED[key]


def _die_with_parent() -> None:
    """In the child, before exec (Linux): SIGTERM when roughdisks dies, whatever kills it
    (a SIGTERM or SIGKILL of roughdisks left LAMMPS running); elsewhere nothing."""
    try:
        ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass


def _run_lmp(script: str, folder: Path, progress=None, total_steps: int | None = None) -> None:
    (folder / "in.lmp").write_text(script)
    cmd = [lmp_executable(), "-in", "in.lmp", "-log", "log.lammps", "-echo", "none", "-nocite"]
    tail = []
    with subprocess.Popen(cmd, cwd=folder, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                          preexec_fn=_die_with_parent if sys.platform == "linux" else None) as proc:
        try:
            for line in proc.stdout:
                tail = (tail + [line])[-20:]
                words = line.split()
                if progress and total_steps and len(words) == 3 and words[0].isdigit():  # thermo: step T21 temp
                    progress(int(words[0]))
        except BaseException:  # Ctrl-C or a failing progress callback: the child goes too
            proc.kill()
            raise
    if proc.returncode != 0:
        # the folder is temporary and gone by the time the message is read: the reason is in it
        lines = [ln.strip() for ln in tail if ln.strip()]
        error = next((ln for ln in lines if ln.startswith("ERROR")), " | ".join(lines[-3:]) or "no output")
        how = f"killed by signal {-proc.returncode}" if proc.returncode < 0 else f"exit status {proc.returncode}"
        raise SimulationError(f"LAMMPS failed ({how}): {error}")


# --------------------------------------------------------------------------- two-disk collision

def two_disk_collision(contact: Contact, angle_deg: float, speed: float = 1.0, folder: Path | None = None) -> dict:
    """One collision through LAMMPS: disk A at speed ``speed``, ``angle_deg`` from the line of
    centres, hits B at rest.  Returns the measured normal restitution and slip ratio
    B = g*/g (contact slip after over before), and the post-collision state."""
    phi = math.radians(angle_deg)
    vx, vy = speed * math.cos(phi), speed * math.sin(phi)
    steps = int(math.ceil(3 * contact.contact_time / contact.dt))
    text = Template(resources.files("roughdisks").joinpath("data/collision.in").read_text()).substitute(
        speed=speed, angle_deg=angle_deg, xA=-(1 + 1e-9), vx=repr(vx), vy=repr(vy),
        contact_law=contact.pair_coeff(), dt=repr(contact.dt), steps=steps)
    with tempfile.TemporaryDirectory(dir=folder) as tmp:
        _run_lmp(text, Path(tmp))
        rows = (Path(tmp) / "collision.dump").read_text().split("ITEM: ATOMS")[-1].strip().splitlines()[1:]
    b, a = (np.array(r.split(), dtype=float) for r in rows)  # id 1 = B, id 2 = A
    vrel = a[3:5] - b[3:5]
    g_before = vy  # normal (1, 0), tangent (0, 1), no spin before
    g_after = vrel[1] + 0.5 * (a[5] + b[5])
    return {"angle_deg": angle_deg, "epsilon": float(-vrel[0] / vx), "B": float(g_after / g_before) if vy else 0.0,
            "vA": a[3:5].tolist(), "vB": b[3:5].tolist(), "wA": float(a[5]), "wB": float(b[5])}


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
                  ("concentration", self.concentration, 0 < self.concentration < 0.85, "(0, 0.85)"),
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
                  steps_main=steps_main, frame_every=frame_every, steps_frames=steps_frames)
    text = Template(resources.files("roughdisks").joinpath("data/shear.in").read_text()).substitute(params)
    return text, params


def mser5(x: np.ndarray) -> int:
    """MSER-5 truncation: the start (a multiple of 5) that minimises the standard error
    of the mean of what remains, searched over the first half of the series."""
    n = len(x) // 5
    b = x[: 5 * n].reshape(n, 5).mean(axis=1)
    best, start = math.inf, 0
    for d in range(n // 2):
        tail = b[d:]
        se = tail.var() / len(tail) ** 2
        if se < best:
            best, start = se, d
    return 5 * start


def _frames(path: Path, disks: int):
    """(box, data) per saved frame: box = (xlo, xhi, ylo, yhi, xy), data = id x y vx vy omegaz."""
    text = path.read_text().split("ITEM: TIMESTEP")[1:]
    boxes, data = [], []
    for chunk in text:
        lines = chunk.splitlines()
        bounds = [list(map(float, lines[i].split())) for i in (5, 6)]
        xlo_b, xhi_b, xy = bounds[0]
        ylo, yhi = bounds[1][:2]
        xlo, xhi = xlo_b - min(0.0, xy), xhi_b - max(0.0, xy)  # LAMMPS prints the bounding box
        boxes.append((xlo, xhi, ylo, yhi, xy))
        data.append(np.array(" ".join(lines[9: 9 + disks]).split(), dtype=float).reshape(disks, 6))
    return boxes, data


def _impacts(boxes, frames):
    """Contact angle theta in [0, pi] (A above B) and approach angle alpha of the
    relative fluctuation, from the frame before each new contact."""
    theta, alpha, w_rel = [], [], []
    prev_pairs, prev = set(), None
    for box, f in zip(boxes, frames):
        xlo, xhi, ylo, yhi, xy = box
        lx, ly = xhi - xlo, yhi - ylo
        x, y = f[:, 1], f[:, 2]
        dy = y[:, None] - y[None, :]
        shift = np.round(dy / ly)
        dy -= shift * ly
        dx = x[:, None] - x[None, :] - shift * xy
        dx -= np.round(dx / lx) * lx
        i, j = np.nonzero(np.triu((dx * dx + dy * dy) < 1.0, 1))
        pairs = set(zip(i.tolist(), j.tolist()))
        if prev is not None:
            pbox, pf = prev
            slope, icpt = np.polyfit(pf[:, 2], pf[:, 3], 1)
            for a, b in pairs - prev_pairs:
                ddx, ddy = dx[a, b], dy[a, b]  # vector from b to a, now; direction at impact
                if ddy < 0:
                    a, b, ddx, ddy = b, a, -ddx, -ddy
                th = math.atan2(ddy, ddx)
                u_a = pf[a, 3] - (slope * pf[a, 2] + icpt)
                u_b = pf[b, 3] - (slope * pf[b, 2] + icpt)
                w = np.array([u_a - u_b, pf[a, 4] - pf[b, 4]])
                n = -np.array([math.cos(th), math.sin(th)])
                p = np.array([math.sin(th), -math.cos(th)])
                theta.append(th)
                alpha.append(math.atan2(w @ p, w @ n))
                w_rel.append(float(np.hypot(*w)))
        prev_pairs, prev = pairs, (box, f)
    return np.array(theta), np.array(alpha), np.array(w_rel)


def _moments(x: np.ndarray) -> float:
    return float(np.mean(x**4) / np.mean(x**2) ** 2)


@dataclass
class Run:
    """One seed: the averaged series after the steady-state cut, and the frame statistics."""

    rows: np.ndarray  # strain, T21, T22, T21_kin, T22_kin, v2, Omega, w2, contacts
    start: int  # first steady row
    frames: dict = field(default_factory=dict)
    wall_time: float = 0.0


def run_seed(s: Settings, folder: Path | None = None, progress=None) -> Run:
    """Run one seed of ``s`` in LAMMPS and reduce its output."""
    text, params = input_script(s)
    n = params["disks"]
    total = params["steps_main"] + params["steps_frames"]
    t0 = time.perf_counter()
    with tempfile.TemporaryDirectory(dir=folder) as tmp:
        tmp = Path(tmp)
        _run_lmp(text, tmp, progress, total)
        raw = np.loadtxt(tmp / "series.txt", comments="#")
        boxes, frames = _frames(tmp / "frames.dump", n)
    wall = time.perf_counter() - t0
    C, dt = s.concentration, s.contact.dt
    strain = raw[:, 0] * dt
    v2 = raw[:, 5] * (2 * n - 2) / (n * MASS)  # <|v - u|^2> from temp/deform (kB = 1, 2N - 2 dof)
    rows = np.column_stack([strain, -raw[:, 1] / C, raw[:, 2] / C, -raw[:, 3] / C, raw[:, 4] / C, v2,
                            raw[:, 6], raw[:, 7] - raw[:, 6] ** 2, raw[:, 8]])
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
    theta, alpha, w_rel = _impacts(boxes, frames)
    window = (len(frames) - 1) * params["frame_every"] * dt
    stats = {
        "profile_slope": float(np.mean(slopes)), "profile_r2": float(np.mean(r2)),
        "speed_moment_ratio": _moments(speed),  # <s^4>/<s^2>^2: 1 constant magnitude, 2 for a 2-D Maxwellian
        "velocity_component_kurtosis": _moments(fl.ravel()),  # 1.5 constant magnitude, 3 Gaussian
        "spin_kurtosis": _moments(sp),  # 1 for +-w', 3 Gaussian
        "impacts": len(theta), "impact_rate": 2 * len(theta) / (n * window) if window else float("nan"),
        "speed_hist": np.histogram(speed / np.sqrt(np.mean(speed**2)), bins=30, range=(0, 3))[0].tolist(),
        "spin_hist": np.histogram(sp / np.sqrt(np.mean(sp**2)), bins=30, range=(-3, 3))[0].tolist(),
        "theta": theta.tolist(), "alpha": alpha.tolist(), "w_rel": w_rel.tolist(),
    }
    return Run(rows=rows, start=start, frames=stats, wall_time=wall)


def _blocks(x: np.ndarray, n: int = 10) -> np.ndarray:
    m = len(x) // n
    return x[: m * n].reshape(n, m).mean(axis=1)


def reduce_runs(s: Settings, runs: list[Run]) -> dict:
    """Means and block-average errors pooled over seeds, and the frame statistics pooled."""
    cols = {"T21_star": 1, "T22_star": 2, "T21_kin": 3, "T22_kin": 4, "v2": 5, "Omega": 6, "w2": 7, "contacts": 8}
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
        # beyond the CSV columns
        "T21_star_total_err": math.hypot(err["T21_star"], err["T21_kin"]),
        "T22_star_total_err": math.hypot(err["T22_star"], err["T22_kin"]),
        "v_prime_err": err["v2"] / (2 * v_prime), "w_prime_err": err["w2"] / (2 * w_prime),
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
        "wall_time_s": float(sum(r.wall_time for r in runs)),
    }
    return out


def _theory_mean_sin2theta(R: float, n: int = 2000) -> float:
    """<sin 2 theta> over the report's collision domain (weight 2 alpha2(theta) in theta)."""
    t = (np.arange(n) + 0.5) * math.pi / n
    a2 = np.arccos(np.clip(R * np.sin(2 * t), -1, 1))
    return float(np.sum(np.sin(2 * t) * a2) / np.sum(a2))


def slip_ratio(epsilon: float, mu: float, folder: Path | None = None, angle_deg: float = 10.0) -> float:
    """B of the contact law, as a two-disk collision measures it (a sticking impact)."""
    return two_disk_collision(calibrated(epsilon, mu), angle_deg, folder=folder)["B"]


def simulate(s: Settings, seeds: int = 2, progress_bar: bool = True, folder: Path | None = None) -> dict:
    """All seeds of one state point, reduced; ``B`` measured by a two-disk collision."""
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

            runs.append(run_seed(replace(s, seed=s.seed + k), folder, progress))
    out = reduce_runs(s, runs)
    out["B"] = slip_ratio(s.epsilon, s.mu, folder)
    return out


def lammps_version() -> str:
    text = subprocess.run([lmp_executable(), "-h"], capture_output=True, text=True).stdout
    for line in text.splitlines():  # "Large-scale Atomic/Molecular Massively Parallel Simulator - 22 Jul 2025 - Update 4"
        if "Parallel Simulator" in line and " - " in line:
            return line.split(" - ", 1)[1].strip()
    return "unknown"

