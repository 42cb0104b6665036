"""The tables of ``docs/validation.md`` that quote the dataset's metadata (``dem.json``)
and its kinetic-theory columns (``dem.csv``), each written from the committed files;
``tests/test_validation.py`` keeps the document's copies current.

Units are the dataset's: D = 1, rho_s d = 1 (m = pi/4), gamma = 1; stresses in
T* = T / (rho_s d C D^2 gamma^2).
"""

from __future__ import annotations

import math

import numpy as np

from . import dem, kinetic


def mu_text(mu: float) -> str:
    """A table's μ: ∞ for the dataset's stand-in for infinite friction."""
    return "∞" if mu >= dem.INFINITE_MU else f"{mu:g}"


def calibration_table(meta: dict) -> str:
    """Per (ε, μ): the law parameter LAMMPS is given, and the head-on restitution averaged
    over first-contact phases, its spread and range, and at a step boundary."""
    lines = ["| ε | μ | law parameter | ε over 64 phases (mean) | spread (std) | min – max | ε at a step boundary |",
             "|---|---|---|---|---|---|---|"]
    for r in meta["calibration"]:
        lines.append(f"| {r['epsilon']:g} | {mu_text(r['mu'])} | {r['epsilon_law']:.6f} | {r['epsilon_phase_mean']:.6f} "
                     f"| {r['epsilon_phase_std']:.4f} | {r['epsilon_phase_min']:.4f} – {r['epsilon_phase_max']:.4f} "
                     f"| {r['epsilon_at_step_boundary']:.4f} |")
    return "\n".join(lines) + "\n"


def collision_table(meta: dict) -> str:
    """The two-disk collisions (means over 16 phases of first contact) against A1a-f."""
    lines = ["| μ | ε | impact angle | ε measured | B measured | V*_BN LAMMPS | V*_BN (A1a–f) | ω*_B LAMMPS "
             "| ω*_B (A1a–f) |", "|---|---|---|---|---|---|---|---|---|"]
    for r in meta["collisions"]:
        lines.append(f"| {mu_text(r['mu'])} | {r['epsilon']:g} | {r['angle_deg']:g}° | {r['epsilon_measured']:.4f} "
                     f"| {r['B_measured']:.4f} | {r['vB_normal']:.5f} | {r['vB_normal_theory']:.5f} "
                     f"| {r['wB']:.5f} | {r['wB_theory']:.5f} |")
    return "\n".join(lines) + "\n"


def checked_groups(meta: dict) -> dict:
    """{(ε, C, μ): (the dataset's point, [its hard-disk checks])} for every checked point."""
    groups = {}
    for h in meta["hard_disk"]:
        key = (h["epsilon"], h["concentration"], h["mu"])
        if key not in groups:
            groups[key] = (next(p for p in meta["points"] if (p["epsilon"], p["concentration"], p["mu"]) == key), [])
        groups[key][1].append(h)
    return groups


#: the outputs extrapolated to rigid contacts
RIGID = ("T21_star", "T22_star", "T11_star", "T21_star_total", "T22_star_total", "v_prime", "w_prime", "Tr_over_Tt",
         "collision_rate")


def rigid_limit(runs: list[dict]) -> dict:
    """The outputs :data:`RIGID` of runs at several stiffnesses kn (one N), each fitted linear in
    the contact time (proportional to kn^(-1/2)) by least squares and taken at zero contact time;
    and, for an output whose runs carry a standard error (name_err), the limit's, propagated
    through the fit (the runs independent)."""
    t = np.array([r["kn"] ** -0.5 for r in runs])
    weights = np.linalg.pinv(np.column_stack([np.ones_like(t), t]))[0]  # the limit is weights @ values
    out = {k: float(weights @ np.array([r[k] for r in runs])) for k in RIGID}
    out.update({f"{k}_err": float(np.sqrt(weights**2 @ np.array([r[f"{k}_err"] for r in runs]) ** 2))
                for k in RIGID if all(f"{k}_err" in r for r in runs)})
    return out


def rigid_points(meta: dict) -> dict:
    """{(ε, C, μ): :func:`rigid_limit` of the point's runs at the dataset's stiffness and stiffer}
    for every point run at two or more stiffnesses from the dataset's kn up (the leading
    correction is linear in the contact time only as it tends to 0: softer runs are left out)."""
    out = {}
    for key, (ref, checks) in checked_groups(meta).items():
        stiff = [ref] + [h for h in checks if h["N"] == ref["N"] and h["kn"] > ref["kn"]]
        if len(stiff) >= 2:
            out[key] = rigid_limit(stiff)
    return out


def hard_disk_table(meta: dict) -> str:
    """The reference point (ε = 0.8, C = 0.5, μ = ∞) and the dense points run at half the
    stiffness too, each beside its stiffness and size changes; the rigid limit (each output
    linear in the contact time, which goes as kn^(-1/2), taken at 0) fitted over the runs from
    the dataset's stiffness up and over all of them; and the kinetic model's values there
    (Henderson's χ, the point's measured B)."""
    lines = ["| run | T21* | T22* | T11* | v′/(Dγ) | w′/γ | Tr/Tt | χ measured | ψ6 |",
             "|---|---|---|---|---|---|---|---|---|"]
    rigid = rigid_points(meta)
    for (e, c, mu), (ref, changes) in checked_groups(meta).items():
        if not any(h["kn"] < ref["kn"] for h in changes):
            continue  # (a dense row run only stiffer: the rigid-limit table of the kinetic model)
        for name, p in [(f"ε = {e:g}, C = {c:g}: reference (kn = {ref['kn']:g}, N = {ref['N']})", ref)] + \
                [(h["change"].split(" at ")[0] + f" (N = {h['N']})", h) for h in changes]:
            lines.append(f"| {name} | {p['T21_star']:.4f} ± {p['T21_star_err']:.4f} | {p['T22_star']:.4f} ± "
                         f"{p['T22_star_err']:.4f} | {p['T11_star']:.4f} ± {p['T11_star_err']:.4f} | "
                         f"{p['v_prime']:.4f} ± {p['v_prime_err']:.4f} | {p['w_prime']:.4f} ± {p['w_prime_err']:.4f} "
                         f"| {p['Tr_over_Tt']:.4f} | {p['chi_measured']:.3f} ± {p['chi_measured_err']:.3f} "
                         f"| {p['psi6']:.3f} |")
        every = [ref] + [h for h in changes if h["N"] == ref["N"]]
        for label, r in (("from kn up", rigid.get((e, c, mu))), ("all stiffnesses", rigid_limit(every))):
            if r is not None:
                lines.append(f"| rigid limit (linear in contact time, {label}) | {r['T21_star']:.4f} ± "
                             f"{r['T21_star_err']:.4f} | {r['T22_star']:.4f} ± {r['T22_star_err']:.4f} | "
                             f"{r['T11_star']:.4f} ± {r['T11_star_err']:.4f} | {r['v_prime']:.4f} ± "
                             f"{r['v_prime_err']:.4f} | {r['w_prime']:.4f} ± {r['w_prime_err']:.4f} "
                             f"| {r['Tr_over_Tt']:.4f} | | |")
        theory = kinetic.evaluate(e, c, B=ref["B"])  # the kinetic model, Henderson's chi, the point's measured B
        lines.append(f"| kinetic model (Henderson's χ, measured B) | {theory.T21_star:.4f} | {theory.T22_star:.4f} "
                     f"| {theory.T11_star:.4f} | {theory.v_prime:.4f} | {theory.w_prime:.4f} "
                     f"| {theory.Tr_over_Tt:.4f} | | |")
    return "\n".join(lines) + "\n"


def statistics_table(meta: dict) -> str:
    """The report's assumptions measured at each infinite-friction point."""
    lines = ["| ε | C | ⟨\\|v′\\|⁴⟩/⟨\\|v′\\|²⟩² (1 const., 2 Maxwell) | spin kurtosis (1 ±w′, 3 Gauss) | ⟨sin 2θ⟩ sim "
             "| ⟨sin 2θ⟩ report | ⟨\\|α\\|/α2⟩ sim (report 0.5) | impacts outside the report's domain | Ω/γ |",
             "|---|---|---|---|---|---|---|---|---|"]
    for p in sorted((p for p in meta["points"] if p["mu"] >= dem.INFINITE_MU),
                    key=lambda p: (p["epsilon"], p["concentration"])):
        lines.append(f"| {p['epsilon']:g} | {p['concentration']:g} | {p['speed_moment_ratio']:.2f} "
                     f"| {p['spin_kurtosis']:.2f} | {p['mean_sin2theta']:.3f} | {p['mean_sin2theta_theory']:.3f} "
                     f"| {p['mean_abs_alpha_over_alpha2']:.3f} | {100 * p['outside_collision_domain']:.1f} % "
                     f"| {p['Omega_over_gamma']:.3f} ± {p['Omega_over_gamma_err']:.3f} |")
    return "\n".join(lines) + "\n"


def henderson(concentration: float) -> float:
    """Henderson's contact value of hard disks, chi = (1 - 7C/16) / (1 - C)^2."""
    return (1 - 7 * concentration / 16) / (1 - concentration) ** 2


def inputs_table(rows: list[dict]) -> str:
    """The kinetic theory's inputs at every row: T11*, the normal-stress difference, chi
    measured beside Henderson's, the rate and dissipation over Enskog's, the spin-velocity
    correlation at impact and psi6."""
    lines = ["| ε | C | μ | T11* | T11* total | (T11* − T22*)/T22* total | χ measured | χ Henderson | rate / Enskog "
             "| dissipation / Enskog | spin–velocity correlation | ψ6 |", "|---|---|---|" + "---|" * 9]
    for r in rows:
        t22 = r["T22_star_total"]
        diff = (r["T11_star_total"] - t22) / t22 if t22 else math.nan
        lines.append(f"| {r['epsilon']:g} | {r['concentration']:g} | {mu_text(r['mu'])} | {r['T11_star']:.4g} ± "
                     f"{r['T11_star_err']:.2g} | {r['T11_star_total']:.4g} | {diff:+.3f} | {r['chi_measured']:.3g} ± "
                     f"{r['chi_measured_err']:.2g} | {henderson(r['concentration']):.3g} "
                     f"| {r['collision_rate_over_enskog']:.3g} | {r['dissipation_over_enskog']:.3g} "
                     f"| {r['spin_velocity_correlation']:+.3f} | {r['psi6']:.3f} |")
    return "\n".join(lines) + "\n"
