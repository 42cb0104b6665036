"""The model registry (roughdisks.models.registry, issue 26): one place from a model name
to what computes it and what it offers, read by the API, the CLI, derivatives() and
coefficients; each capability checked against the generated files themselves."""

import subprocess
import sys
from itertools import product
from pathlib import Path

import pytest

import roughdisks
import roughdisks.generated
from roughdisks import friction
from roughdisks.models import all_models, load_model, models_with, registry

REPO = Path(__file__).resolve().parents[1]


def test_every_generated_model_has_the_capabilities_the_registry_names():
    """derivatives: the module has them; coefficients: its report forms are not empty;
    native: its C and Fortran files are in generated/; a weighting variant: a generated
    module derived under that weighting."""
    models = registry()
    assert tuple(models) == all_models() and all_models()[-2:] == ("exact_flux_maxwellian", "kinetic")
    for name in roughdisks.generated.MODELS:
        m, mod = models[name], load_model(name)
        assert m.route == "generated" and m.module == name
        assert m.derivatives == callable(getattr(mod, "derivatives", None)), name
        assert m.coefficients == bool(mod.COEFFICIENTS), name
        assert m.native == (REPO / f"generated/c/roughdisks_{name}.c").exists() \
            == (REPO / f"generated/fortran/roughdisks_{name}.f90").exists(), name
        for weighting, variant in m.variants:
            assert load_model(variant).CONFIG["weighting"] == weighting, (name, variant)
    assert models["exact"].generated("flux") == "exact_flux" and models["paper"].generated("flux") is None
    assert not models["exact_flux_maxwellian"].derivatives and models["kinetic"].derivatives


def test_every_closure_choice_names_a_run_time_module_that_is_generated():
    for weighting, distribution, spins, rate, finite in product(("uniform", "flux"), ("constant", "maxwellian"),
                                                                ("mean", "fluctuating"), ("free_path", "enskog"),
                                                                (False, True)):
        choices = friction.Choices(weighting, distribution, spins, rate)
        assert choices.module(finite) in roughdisks.generated.CONTACT, choices
        assert choices.generated(finite).CONFIG["weighting"] == weighting


def test_what_a_model_lacks_is_refused_naming_the_models_that_have_it():
    """(Was: derivatives of exact_flux_maxwellian said the model was unknown, and
    coefficients of exact_flux printed a table of zeros.)"""
    with pytest.raises(ValueError, match=r"^derivatives are derived for models paper, .*kinetic; "
                                         r"got model 'exact_flux_maxwellian'$"):
        roughdisks.derivatives(0.5, 0.5, model="exact_flux_maxwellian")
    from roughdisks.coefficients import table

    assert "exact_flux" not in models_with("coefficients") and "exact" in models_with("coefficients")
    with pytest.raises(ValueError, match=r"^model must be one of paper, .* \(the models with the report's "
                                         r"coefficients\); got 'exact_flux'$"):
        table("exact_flux")
    done = subprocess.run([sys.executable, "-m", "roughdisks.cli", "coefficients", "--model", "exact_flux"],
                          capture_output=True, text=True)
    assert done.returncode == 2 and len(done.stderr.strip().splitlines()) == 1 and "exact_flux" in done.stderr
