"""Public API: evaluate the constitutive relations of a generated model.

Dtype rule: inputs are converted to float64 and results are float64, whatever
the input dtype (float32, integers, Python floats); scalar inputs give numpy
float64 scalars, array inputs broadcast like a numpy ufunc and give arrays.
NaN in an input propagates to the outputs that depend on it, silently.
Out-of-range entries raise ValueError naming the parameter, its valid range,
and (for arrays) the first bad index and value.
"""

from __future__ import annotations

import dataclasses
import functools
import math
import warnings
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from . import friction, kinetic
from .checks import (  # noqa: F401  (re-exported: the API's input rules)
    _SCALARS, B_MAX, K_MIN, MU_MIN, _as_float_array, _check_range, _real, _refuse_between, format_bound,
)
from .models import CONTACT, RUN_TIME, load_model, models_with, registry

#: densest area concentration of the report (hexagonal packing, rounded as printed)
CO_DEFAULT = 0.906
#: hexagonal close packing, the largest Co that makes sense
CO_MAX = math.pi / (2 * math.sqrt(3))


def _check_Co(Co) -> float:
    if isinstance(Co, bool) or not isinstance(Co, (int, float, np.floating, np.integer)):
        raise ValueError(f"Co must be a real number in (0, {format_bound(CO_MAX)}]; got {Co!r}")
    try:
        Co = float(Co)
    except OverflowError:
        raise ValueError(f"Co must be in (0, {format_bound(CO_MAX)}]; got an integer too large for a float") from None
    if not (0 < Co <= CO_MAX):
        raise ValueError(f"Co must be in (0, {format_bound(CO_MAX)}] (hexagonal packing, pi/(2 sqrt 3)); got {Co!r}")
    return Co


def _out_arrays(out, names: tuple, valid: tuple, shape: tuple, inputs: dict, contiguous: bool = False) -> dict:
    """The caller's output arrays (``out=``) of the outputs ``names``, checked once: {name: array}.

    ``out``: a result object (Result, Stresses, Derivatives, KineticResult: its fields that
    are not None) or a mapping of output names to arrays.  Every name in it must be one of
    ``valid`` (the result type's fields); arrays under names not computed are left untouched.
    Each array of ``names`` must be a numpy.ndarray (not masked) of dtype float64 and of
    ``shape`` (the inputs' broadcast shape, () for scalar inputs; or a mapping of output
    names to their shapes, where outputs differ, as a stress tensor's), writeable, C-contiguous
    if ``contiguous`` (the numba kernels write through a flat view), and share no memory with
    an input (``inputs``: parameter name -> the caller's argument) or another output.
    ValueError naming the output and what is wrong otherwise."""
    if dataclasses.is_dataclass(out) and not isinstance(out, type):
        given = {f.name: getattr(out, f.name) for f in dataclasses.fields(out)}
    elif isinstance(out, Mapping):
        given = dict(out)
    else:
        raise ValueError(f"out must be a result (such as roughdisks.Result) or a mapping of output names to "
                         f"arrays; got {type(out).__name__}")
    given = {k: v for k, v in given.items() if v is not None}
    unknown = next((k for k in given if k not in valid), None)
    if unknown is not None:
        raise ValueError(f"out[{unknown!r}] is not an output here; the outputs are {', '.join(valid)}")
    missing = [n for n in names if n not in given]
    if missing:
        raise ValueError(f"out has no array for {', '.join(missing)} (computed here: {', '.join(names)})")
    arrays = {}
    others = [(f"the input {k}", v) for k, v in inputs.items() if isinstance(v, np.ndarray)]
    for n in names:
        a, label = given[n], f"out[{n!r}]"
        if type(a) is not np.ndarray and (not isinstance(a, np.ndarray) or isinstance(a, np.ma.MaskedArray)):
            raise ValueError(f"{label} must be a numpy array (numpy.ndarray, not masked); got {type(a).__name__}")
        if a.dtype != _FLOAT64:
            raise ValueError(f"{label} must have dtype float64; got {a.dtype}")
        want = shape[n] if isinstance(shape, Mapping) else shape
        if a.shape != want:
            raise ValueError(f"{label} must have the inputs' broadcast shape {want}; got shape {a.shape}")
        flags = a.flags
        if not flags.writeable:
            raise ValueError(f"{label} is read-only; out arrays must be writeable")
        if contiguous and not flags.c_contiguous:
            raise ValueError(f"{label} must be C-contiguous with backend='numba' (numpy.ascontiguousarray); "
                             "the kernels write through its flat view")
        for other, x in others:  # may_share_memory: bounds only, cheap; shares_memory: exact
            if np.may_share_memory(a, x) and np.shares_memory(a, x):
                raise ValueError(f"{label} shares memory with {other}; out arrays must not overlap the inputs "
                                 "or each other")
        others.append((label, a))
        arrays[n] = a
    return arrays


_FLOAT64 = np.dtype(np.float64)


def _filled(arrays: dict, values: dict) -> dict:
    """``arrays`` (from :func:`_out_arrays`) with ``values`` copied in (np.copyto), but
    those that already are the caller's arrays (written in place by a kernel)."""
    for n, a in arrays.items():
        if values[n] is not a:
            np.copyto(a, values[n])
    return arrays


@dataclass(frozen=True)
class Result:
    """Dimensionless outputs of one model (numpy float64 scalars or arrays).

    v_prime     v' / (D gamma)                        (eq 33)
    w_prime     w' / gamma                            (eq 34)
    R           D gamma / (2 sqrt(2) v')              (eq 16)
    T21_star    T21 / (rho_s d C D^2 gamma^2)         (eq 36a)
    T22_star    T22 / (rho_s d C D^2 gamma^2)         (eq 36b)
    Tr_over_Tt  rotational / translational fluctuation energy (eq 37-38)
    delta_M1, delta_M2   momentum transfer per collision / (m D gamma) (eq 23, 25)
    delta_E     energy loss per collision / (m D^2 gamma^2) (eq 32)

    With ``evaluate(..., outputs=...)`` the outputs not asked for are None
    (and absent from :meth:`as_dict`).
    """

    v_prime: np.ndarray | None = None
    w_prime: np.ndarray | None = None
    R: np.ndarray | None = None
    T21_star: np.ndarray | None = None
    T22_star: np.ndarray | None = None
    Tr_over_Tt: np.ndarray | None = None
    delta_M1: np.ndarray | None = None
    delta_M2: np.ndarray | None = None
    delta_E: np.ndarray | None = None

    def as_dict(self) -> dict:
        return {k: getattr(self, k) for k in self.__dataclass_fields__ if getattr(self, k) is not None}


RESULT_FIELDS = tuple(Result.__dataclass_fields__)


def _model_name(model: str, weighting: str) -> str:
    """The generated model of ``model`` under ``weighting`` (the registry's
    :meth:`~roughdisks.models.Model.generated`); ValueError naming what accepts it."""
    if weighting == "uniform":
        return model
    _check_choice("weighting", weighting)
    entry = registry().get(model) if isinstance(model, str) else None
    name = None if entry is None else entry.generated(weighting)
    if name is None:
        accepted = ", ".join(m.name for m in registry().values() if m.generated(weighting))
        raise ValueError(f"weighting={weighting!r} is derived for model {accepted} only; got model {model!r}")
    return name


#: the report's contact law: mu = inf (no sliding), B = 0, K = 1/2
REPORT_CONTACT = {"mu": math.inf, "B": 0.0, "K": 0.5}
#: the models whose contact law is chosen at run time (Walton's law, roughdisks.friction)
CONTACT_MODELS = tuple(CONTACT)


#: the closure choices, each with its values, the report's first: how collisions are
#: counted, the fluctuation distribution, the spin averaging of dM1, dM2, dE (the
#: report's mean spins, A5, or over Omega +- w'), the collision rate (free path v'/s,
#: or Enskog's dense-gas collisional transfer)
CHOICES = {"weighting": ("uniform", "flux"), "distribution": ("constant", "maxwellian"),
           "spins": ("mean", "fluctuating"), "rate": ("free_path", "enskog")}


#: named combinations of closure choices (the registry's run-time models with a preset):
#: model name -> (the model, its choices)
PRESETS = {m.name: (m.base, dict(m.preset)) for m in RUN_TIME if m.preset}
#: old model names still taken, with a DeprecationWarning: old -> new
RENAMED = {"exact_kinetic": "exact_flux_maxwellian"}


def current_name(model):
    """``model``, or the name it was renamed to (with a DeprecationWarning)."""
    if isinstance(model, str) and model in RENAMED:
        warnings.warn(f"model {model!r} is now {RENAMED[model]!r} (the report's framework with flux weighting, "
                      "Maxwellian fluctuations and fluctuating spins; the kinetic theory is model='kinetic')",
                      DeprecationWarning, stacklevel=3)
        return RENAMED[model]
    return model
_REPORT_CHOICES = {k: values[0] for k, values in CHOICES.items()}


def _preset(model: str, given: dict) -> tuple[str, dict]:
    """(model, every closure choice): the report's, then a named combination's, then those
    ``given``; ValueError if one given contradicts the combination (a choice it does
    not fix, such as exact_flux_maxwellian's rate, is free)."""
    if model not in PRESETS:
        return model, {**_REPORT_CHOICES, **given}
    base, fixed = PRESETS[model]
    for k, v in given.items():
        if k in fixed and v != fixed[k]:
            raise ValueError(f"model {model!r} fixes {k}={fixed[k]!r}; got {k}={v!r}")
    return base, {**_REPORT_CHOICES, **given, **fixed}


def _check_choice(name: str, value) -> None:
    """ValueError naming the closure choice ``name`` and its values, unless ``value`` is one."""
    if not isinstance(value, str) or value not in CHOICES[name]:
        raise ValueError(f"{name} must be {' or '.join(map(repr, CHOICES[name]))}; got {value!r}")


def _contact(model: str, mu, B, K, spins: str = "mean", distribution: str = "constant", rate: str = "free_path",
             weighting: str = "uniform"):
    """The checked (mu, B, K) arrays, or None when they and the closure choices are the
    report's everywhere (then the generated model applies as it is)."""
    chosen = {"weighting": weighting, "distribution": distribution, "spins": spins, "rate": rate}
    for name, value in chosen.items():
        _check_choice(name, value)
    if rate == "enskog" and weighting != "flux":
        raise ValueError("rate='enskog' counts collisions by their approach speed, which is weighting='flux'; "
                         f"got weighting={weighting!r}")
    values = {"mu": _real("mu", mu, 0.0, math.inf, False, False, allow_inf=True),
              "B": _real("B", B, -1.0, 1.0, False, False), "K": _real("K", K, K_MIN, 1.0, False, False)}
    # eq 9 (w') loses digits as the torque vanishes, like 1e-17/(1 - B)^2 and faster as
    # mu -> 0, until it returns 0: the ranges below keep w' within 5e-11 (measured)
    _refuse_between("mu", values["mu"], 0.0, MU_MIN, f"0 or in [{format_bound(MU_MIN)}, inf]")
    _refuse_between("B", values["B"], B_MAX, 1.0, f"in [-1, {format_bound(B_MAX)}] or 1")
    differs = [k for k in ("spins", "distribution", "rate") if chosen[k] != _REPORT_CHOICES[k]]
    if not differs and all(np.all(values[k] == v) for k, v in REPORT_CONTACT.items()):
        return None
    for name in differs:
        value = chosen[name]
        if model not in CONTACT_MODELS:
            raise ValueError(f"{name}={value!r} needs model {' or '.join(map(repr, CONTACT_MODELS))}; got model "
                             f"{model!r} (the generated models are derived with the report's {name})")
    if model not in CONTACT_MODELS:
        raise ValueError(f"mu, B and K other than the report's (mu=inf, B=0, K=0.5) need model "
                         f"{' or '.join(map(repr, CONTACT_MODELS))}; model {model!r} is derived for the report's only")
    return values["mu"], values["B"], values["K"]


def _walton(epsilon, concentration, Co: float, contact, weighting: str, outputs, spins: str = "mean",
            distribution: str = "constant", rate: str = "free_path", out=None) -> Result:
    """evaluate() with Walton's law (:mod:`roughdisks.friction`); ``out``: as evaluate's,
    filled from the computed outputs (np.copyto)."""
    from .kernels import check_outputs, output_names

    eps = _real("epsilon", epsilon, 0.0, 1.0, False, False)
    conc = _real("concentration", concentration, 0.0, Co, True, True)
    # the run-time path has the exact model's outputs
    names = None if outputs is None else check_outputs("exact", outputs)
    if all(type(v) is float for v in (eps, conc, *contact)):  # one point, checked: in float arithmetic
        values = friction.point(eps, conc, Co, *contact, weighting=weighting, spins=spins, distribution=distribution,
                                rate=rate, names=names)
        if out is not None:
            return Result(**_filled(_out_arrays(out, names or output_names("exact"), RESULT_FIELDS, (), {}), values))
        return Result(**{k: np.float64(values[k]) for k in names or values})
    arrays = {"epsilon": eps, "concentration": conc, "mu": contact[0], "B": contact[1], "K": contact[2]}
    try:
        shape = np.broadcast_shapes(*(np.shape(a) for a in arrays.values()))
    except ValueError:
        raise ValueError("epsilon, concentration, mu, B and K must broadcast together; got shapes "
                         + ", ".join(f"{k} {np.shape(a)}" for k, a in arrays.items())) from None
    given = None if out is None else _out_arrays(out, names or output_names("exact"), RESULT_FIELDS, shape, arrays)
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        values = friction.outputs(eps, conc, Co, *contact, weighting=weighting, spins=spins,
                                  distribution=distribution, rate=rate, names=names)
    if given is not None:
        return Result(**_filled(given, {k: np.reshape(v, shape) for k, v in values.items()}))
    return Result(**{k: (np.float64(values[k]) if shape == () else values[k].reshape(shape)) for k in names or values})


def evaluate(epsilon, concentration, *, model: str = "paper", Co: float = CO_DEFAULT,
             outputs=None, backend: str = "numpy", weighting: str | None = None,
             mu=math.inf, B=0.0, K=0.5, spins: str | None = None, distribution: str | None = None,
             rate: str | None = None, closure: str = "gaussian", g0="henderson", dissipation_factor=1.0,
             spin_velocity_correlation=0.0, spin_pair_correlation=0.0, out=None):
    """Evaluate the outputs of ``model`` at restitution ``epsilon`` and area concentration.

    epsilon: coefficient of restitution, in [0, 1].
    concentration: area concentration C, in (0, Co).
    Co: densest area concentration, in (0, pi/(2 sqrt 3)]; the report uses 0.906.
    outputs: None (all nine) or names from Result's fields: only those, and the
    subexpressions they share, are computed (:mod:`roughdisks.kernels`).
    backend: "numpy" (array operations) or "numba" (the same generated
    statements in one compiled loop per point; the numba extra; the first call
    of a model compiles, about a second, cached on disk for later processes).
    weighting: "uniform" (the report: every collision of the domain counts
    alike) or "flux" (each counts with its approach speed, as a collision
    integral does; derived for the exact model: model="exact").
    mu, B, K: the contact law (Walton's): Coulomb friction coefficient mu, 0 or
    in [1e-6, inf], tangential restitution B in [-1, 0.999] or 1 (slip after a
    sticking contact = B x slip before) and K = (radius of gyration / radius)^2
    in [1e-100, 1] (closer to mu = 0, B = 1 or K = 0 float64 cannot resolve eq 9
    or eq 14; a point whose collisions dissipate too little, R < 1e-4, is a
    ValueError too).  The report's law is mu = inf, B = 0, K = 1/2, the only one the
    other models are derived for; other values need model="exact" and are
    evaluated by :mod:`roughdisks.friction` (numpy backend; w_prime and
    Tr_over_Tt are NaN where collisions exert no torque, mu = 0 or B = 1).
    spins: "mean" (the report, A5: dM1, dM2, dE with the mean spins) or
    "fluctuating" (averaged over the spins Omega +- w' as well, so w' enters
    the energy balance and the v', w' closure is coupled; model="exact", by
    :mod:`roughdisks.friction`, with any mu, B, K).
    distribution: "constant" (the report: relative fluctuation of magnitude
    sqrt(2) v', spins +-w') or "maxwellian" (Gaussian, same second moments;
    model="exact", any mu, B, K).
    rate: "free_path" (the report: collisions at v'/s, T = p (v'/s) dM, eq 10-14)
    or "enskog" (dense-gas collisional transfer, pair rate (1/2) n^2 D g0(C) times
    the approach speed, Henderson's g0 = (1 - 7C/16)/(1 - C)^2, momentum carried
    across a line by the contact vector's component normal to it; the energy
    balance with the same rate; needs weighting="flux"; model="exact").
    weighting, spins, distribution, rate: None (the default) is the report's
    choice, or the one model="exact_flux_maxwellian" fixes.
    model="exact_flux_maxwellian" names the combination closest to the simulations:
    exact with weighting="flux", distribution="maxwellian", spins="fluctuating"
    (any of these given otherwise is a ValueError; rate is free).
    model="kinetic": Enskog's dense-gas kinetic theory, kinetic and collisional
    stress, solved with an anisotropic Gaussian (:mod:`roughdisks.kinetic`; returns a
    :class:`roughdisks.kinetic.KineticResult`); it takes mu, B, K, closure
    ("gaussian") and g0 ("henderson" or "shy", the pair distribution at contact, or
    the contact value itself, e.g. a measured one), dissipation_factor (the
    collisional energy loss over Enskog's uncorrelated rate, a measured correlation;
    1 by default and for every other model) and spin_velocity_correlation (of a pair's
    spins with its tangential velocity at contact, a measured input in (-1, 1); 0 by
    default and for every other model) and spin_pair_correlation (of the two partners'
    spins at contact, a measured input in (-1, 1]; 0 by default and for every other
    model), not Co, outputs, backend or the closure choices
    of the report's framework.
    Array arguments broadcast against each other like a numpy ufunc.
    out: None (fresh arrays) or the caller's output arrays, filled and returned (the
    returned Result holds these very arrays), numpy's convention: a Result (its fields
    that are not None) or a mapping of output names to arrays, one for each output
    computed (every one, or those of ``outputs``; arrays under other output names are
    left untouched and absent from the returned Result), each a float64 numpy array of
    the inputs' broadcast shape (0-d arrays for scalar inputs), writeable, sharing no
    memory with an input or another output, and C-contiguous with backend="numba".
    Checked once, before computing; ValueError naming the output otherwise.  The numba
    kernels (the report's law) write straight into them; elsewhere the values are
    computed as without ``out`` and copied in (np.copyto), bit for bit the same.
    With model="kinetic" out must hold every output of KineticResult.
    """
    model = current_name(model)
    if model == "kinetic":
        return _kinetic(epsilon, concentration, Co=Co, outputs=outputs, backend=backend, weighting=weighting,
                        spins=spins, distribution=distribution, rate=rate, closure=closure, g0=g0, mu=mu, B=B, K=K,
                        dissipation_factor=dissipation_factor,
                        spin_velocity_correlation=spin_velocity_correlation,
                        spin_pair_correlation=spin_pair_correlation, out=out)
    for name, value, neutral in (("dissipation_factor", dissipation_factor, 1),
                                 ("spin_velocity_correlation", spin_velocity_correlation, 0),
                                 ("spin_pair_correlation", spin_pair_correlation, 0)):
        if not (type(value) in _SCALARS and value == neutral):
            raise ValueError(f"{name} is the kinetic model's (model='kinetic'); model {model!r} takes none, "
                             f"got {value!r}")
    # fast path: the report's contact law and closure choices, as plain numbers and names
    report = (type(mu) is float and mu == math.inf and type(B) in _SCALARS and B == 0 and type(K) in _SCALARS
              and K == 0.5 and spins in (None, "mean") and distribution in (None, "constant")
              and rate in (None, "free_path") and model not in PRESETS)
    contact = None
    if report:
        weighting = "uniform" if weighting is None else weighting
    else:
        given = {k: v for k, v in (("weighting", weighting), ("spins", spins), ("distribution", distribution),
                                   ("rate", rate)) if v is not None}
        model, choices = _preset(model, given)
        weighting, spins, distribution, rate = (choices[k] for k in ("weighting", "spins", "distribution", "rate"))
        contact = _contact(model, mu, B, K, spins, distribution, rate, weighting)
    if contact is not None:
        if backend != "numpy":
            raise ValueError(f"backend must be 'numpy' with mu, B, K other than the report's or "
                             f"spins='fluctuating'; got {backend!r}")
        return _walton(epsilon, concentration, _check_Co(Co), contact, weighting, outputs, spins, distribution, rate,
                       out)
    model = _model_name(model, weighting)
    mod = load_model(model)
    Co = _check_Co(Co)
    fn, want = mod.evaluate, None
    if backend not in ("numpy", "numba"):
        raise ValueError(f"backend must be 'numpy' or 'numba'; got {backend!r}")
    if outputs is not None or backend == "numba" or out is not None:
        from .kernels import check_outputs, numba_kernel, numpy_kernel, output_names

        names = output_names(model) if outputs is None else check_outputs(model, outputs)
        if outputs is not None or backend == "numba":
            fn = (numba_kernel if backend == "numba" else numpy_kernel)(model, names)
        if out is not None:
            want = functools.partial(_out_arrays, out, names, RESULT_FIELDS, contiguous=backend == "numba")
    return Result(**_call(fn, epsilon, concentration, Co, want))


def _kinetic(epsilon, concentration, *, Co, outputs, backend, closure, g0, mu, B, K, dissipation_factor=1.0,
             spin_velocity_correlation=0.0, spin_pair_correlation=0.0, out=None, **choices):
    """evaluate(model="kinetic"): the report framework's choices are refused, not ignored;
    ``out`` is filled from the computed outputs (np.copyto; the solver allocates its own)."""
    for name, value in choices.items():
        if value is not None:
            raise ValueError(f"{name}={value!r} is a closure choice of the report's framework; model 'kinetic' "
                             f"takes closure= and g0= instead")
    if Co != CO_DEFAULT or outputs is not None or backend != "numpy":
        raise ValueError("model 'kinetic' takes no Co, outputs or backend (its concentration range is "
                         f"(0, {format_bound(CO_MAX)}), every output is computed, numpy only)")
    fields = kinetic.OUTPUTS
    given = None if out is None else _kinetic_out(out, fields, fields, epsilon, concentration, closure=closure,
                                                  g0=g0, mu=mu, B=B, K=K, dissipation_factor=dissipation_factor,
                                                  spin_velocity_correlation=spin_velocity_correlation,
                                                  spin_pair_correlation=spin_pair_correlation)
    res = kinetic.evaluate(epsilon, concentration, closure=closure, g0=g0, mu=mu, B=B, K=K,
                           dissipation_factor=dissipation_factor, spin_velocity_correlation=spin_velocity_correlation,
                           spin_pair_correlation=spin_pair_correlation)
    return res if given is None else kinetic.KineticResult(**_filled(given, res.as_dict()))


def _kinetic_out(out, names, valid, epsilon, concentration, closure="gaussian", g0="henderson", mu=math.inf, B=0.0,
                 K=0.5, dissipation_factor=1.0, spin_velocity_correlation=0.0, spin_pair_correlation=0.0, **_):
    """:func:`_out_arrays` for the kinetic model, after its input checks (the shape is theirs)."""
    shape = kinetic._checked(epsilon, concentration, closure, g0, mu, B, K, dissipation_factor,
                             spin_velocity_correlation, spin_pair_correlation)[0].shape
    inputs = {"epsilon": epsilon, "concentration": concentration, "mu": mu, "B": B, "K": K,
              "dissipation_factor": dissipation_factor, "spin_velocity_correlation": spin_velocity_correlation,
              "spin_pair_correlation": spin_pair_correlation}
    return _out_arrays(out, names, valid, shape, inputs)


@dataclass(frozen=True)
class Derivatives:
    """Exact derivatives of the dimensionless stresses (numpy float64 scalars or arrays).

    dT21_star_dconcentration, dT22_star_dconcentration   d T* / d C
    dT21_star_depsilon, dT22_star_depsilon               d T* / d epsilon
    T* = T / (rho_s d C D^2 gamma^2) (eq 36), C the area concentration, epsilon
    the restitution; the derivatives are taken with Co fixed.
    """

    dT21_star_dconcentration: np.ndarray
    dT22_star_dconcentration: np.ndarray
    dT21_star_depsilon: np.ndarray
    dT22_star_depsilon: np.ndarray

    def as_dict(self) -> dict:
        return {k: getattr(self, k) for k in self.__dataclass_fields__}


DERIVATIVE_FIELDS = tuple(Derivatives.__dataclass_fields__)


def derivatives(epsilon, concentration, *, model: str = "paper", Co: float = CO_DEFAULT,
                weighting: str = "uniform", out=None, **law) -> Derivatives:
    """dT21*/dC, dT22*/dC, dT21*/deps, dT22*/deps of ``model``, differentiated
    symbolically when the code was generated (for ``exact``, through its
    Chebyshev block).  Inputs, ranges, weighting and broadcasting as :func:`evaluate`.
    model="kinetic" (with ``law``: mu, B, K, g0) differentiates its run-time table's
    series (:mod:`roughdisks.kinetic_table`; the first call at a law builds the table);
    there dT*/dC and dT*/deps are those of the collisional stresses, T21_star and T22_star.
    out: None or the caller's arrays of all four, as :func:`evaluate`'s, filled (np.copyto)."""
    if current_name(model) == "kinetic":
        from .kinetic import derivatives as kinetic_derivatives

        given = None if out is None else _kinetic_out(out, DERIVATIVE_FIELDS, DERIVATIVE_FIELDS, epsilon,
                                                      concentration, **law)
        values = kinetic_derivatives(epsilon, concentration, **law)
        return Derivatives(**(values if given is None else _filled(given, values)))
    if law:
        raise ValueError(f"derivatives of model {model!r} take no {', '.join(law)} (the report's law only)")
    if isinstance(model, str) and model in registry() and not registry()[model].derivatives:
        raise ValueError(f"derivatives are derived for models {', '.join(models_with('derivatives'))}; "
                         f"got model {model!r}")
    mod = load_model(_model_name(model, weighting))
    want = None if out is None else functools.partial(_out_arrays, out, DERIVATIVE_FIELDS, DERIVATIVE_FIELDS)
    return Derivatives(**_call(mod.derivatives, epsilon, concentration, _check_Co(Co), want))


def _call(fn, epsilon, concentration, Co: float, want=None) -> dict:
    """``fn(epsilon, concentration, Co)`` after the input checks, as float64 scalars
    or full-shape arrays of the broadcast shape.  ``want``: None, or (shape, inputs) ->
    the caller's checked output arrays (:func:`_out_arrays`), which are filled (by ``fn``
    itself if it ``writes_out``) and returned."""
    eps = _real("epsilon", epsilon, 0.0, 1.0, False, False)
    conc = _real("concentration", concentration, 0.0, Co, True, True)
    if type(eps) is float and type(conc) is float:  # fast path: Python numbers, checked
        if want is not None:
            return _filled(want((), {}), fn(eps, conc, Co))
        return {k: np.float64(v) for k, v in fn(eps, conc, Co).items()}
    inputs = {"epsilon": eps, "concentration": conc}
    try:
        eps, conc = np.broadcast_arrays(eps, conc)
    except ValueError:
        raise ValueError(f"epsilon and concentration must broadcast together; got shapes "
                         f"{eps.shape} and {conc.shape}") from None
    given = None if want is None else want(eps.shape, inputs)
    with np.errstate(invalid="ignore"):  # NaN inputs propagate silently
        if given is not None and getattr(fn, "writes_out", False):
            out = fn(eps, conc, Co, out=list(given.values()))
        else:
            out = fn(eps, conc, Co)
    if given is not None:
        return _filled(given, out)
    if eps.ndim == 0:
        return {k: np.float64(v) for k, v in out.items()}
    fields, seen = {}, {id(eps), id(conc)}
    for k, v in out.items():
        if not (isinstance(v, np.ndarray) and v.shape == eps.shape and v.dtype == np.float64) or id(v) in seen:
            v = np.broadcast_to(np.asarray(v, dtype=np.float64), eps.shape).copy()  # own, full-shape array
        seen.add(id(v))
        fields[k] = v
    return fields


@dataclass(frozen=True)
class Stresses:
    """Dimensional stresses, force per unit length (N/m in SI): the collisional T21, T22
    of every model; with model="kinetic" also the totals (kinetic + collisional) and
    the normal stress along the flow (None for the report's models, collisional only)."""

    T21: np.ndarray  # shear stress
    T22: np.ndarray  # normal stress
    T21_total: np.ndarray | None = None
    T22_total: np.ndarray | None = None
    T11_total: np.ndarray | None = None


def stresses(D, d, rho_s, shear_rate, epsilon, concentration, *, model: str = "paper",
             Co: float = CO_DEFAULT, out=None, **law) -> Stresses:
    """T21 and T22 (eq 35) from disk diameter D, thickness d, density rho_s,
    shear rate du/dx2, restitution epsilon and area concentration.  ``law``: the
    keywords of :func:`evaluate` for the contact law and closure (mu, B, K, g0, ...).

    T = rho_s d C D^2 gamma^2 T* (eq 36).  Consistent units give the stress
    in force per unit length (D, d in m, rho_s in kg/m^3, shear rate in 1/s: N/m).
    out: None or the caller's arrays, as :func:`evaluate`'s (a Stresses or a mapping),
    for T21 and T22 (and, with model="kinetic", T21_total, T22_total, T11_total), of
    the broadcast shape of all the inputs; written in place (np.multiply(..., out=)); the
    dimensionless outputs are computed afresh as without ``out``.
    """
    dims = {}
    for name, value in (("D", D), ("d", d), ("rho_s", rho_s), ("shear_rate", shear_rate)):
        arr = _as_float_array(name, value)
        _check_range(name, arr, 0.0, math.inf, True, True, allow_nan=False)
        dims[name] = arr
    res = evaluate(epsilon, concentration, model=model, Co=Co, **law)
    conc = _as_float_array("concentration", concentration)
    shapes = {"D": dims["D"].shape, "d": dims["d"].shape, "rho_s": dims["rho_s"].shape,
              "shear_rate": dims["shear_rate"].shape, "epsilon x concentration": np.shape(res.T21_star)}
    try:
        np.broadcast_shapes(*shapes.values())
    except ValueError:
        raise ValueError("D, d, rho_s, shear_rate, epsilon and concentration must broadcast together; got shapes "
                         + ", ".join(f"{k} {v}" for k, v in shapes.items())) from None
    scale = dims["rho_s"] * dims["d"] * conc * dims["D"] ** 2 * dims["shear_rate"] ** 2
    stars = {"T21": res.T21_star, "T22": res.T22_star, **{f"{k}_total": getattr(res, f"{k}_star_total")
                                                          for k in ("T21", "T22", "T11")
                                                          if hasattr(res, f"{k}_star_total")}}
    if out is None:
        return Stresses(**{k: scale * v for k, v in stars.items()})
    inputs = {"D": D, "d": d, "rho_s": rho_s, "shear_rate": shear_rate, "epsilon": epsilon,
              "concentration": concentration, **{k: law[k] for k in ("mu", "B", "K") if k in law}}
    given = _out_arrays(out, tuple(stars), STRESS_FIELDS, np.broadcast_shapes(*shapes.values()), inputs)
    for k, v in stars.items():
        np.multiply(scale, v, out=given[k])
    return Stresses(**given)


STRESS_FIELDS = tuple(Stresses.__dataclass_fields__)
