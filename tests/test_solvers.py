"""Into users' solvers (issue 11): only the outputs asked for, the printed formulas as a model."""

import numpy as np
import pytest

import roughdisks
from roughdisks.kernels import numpy_kernel
from roughdisks.report import printed_formulas

EPS = np.linspace(0.0, 1.0, 41)
C = np.linspace(0.05, 0.9, 41)


@pytest.mark.parametrize("model", ["paper", "exact", "series_r4", "printed"])
@pytest.mark.parametrize("outputs", [("T21_star",), ("T22_star", "v_prime"), ("w_prime", "R", "Tr_over_Tt")])
def test_a_subset_of_outputs_equals_the_full_evaluation(model, outputs):
    full = roughdisks.evaluate(EPS, C, model=model)
    part = roughdisks.evaluate(EPS, C, model=model, outputs=outputs)
    assert set(part.as_dict()) == set(outputs)
    for name in outputs:
        np.testing.assert_array_equal(getattr(part, name), getattr(full, name))
    others = set(full.as_dict()) - set(outputs)
    assert all(getattr(part, name) is None for name in others)
    scalar = roughdisks.evaluate(0.7, 0.4, model=model, outputs=outputs)
    assert all(float(getattr(scalar, n)) == float(getattr(roughdisks.evaluate(0.7, 0.4, model=model), n))
               for n in outputs)


def test_only_what_the_outputs_need_is_computed():
    shear = numpy_kernel("paper", ("T21_star",)).source
    assert "dM1_1" in shear and "inv_gap" in shear
    assert "dM2" not in shear and "w2_" not in shear  # T21* needs neither dM2 nor w'
    spin = numpy_kernel("exact", ("w_prime",)).source
    assert "_clenshaw" not in spin and "concentration" not in spin.split("\n", 1)[1]


@pytest.mark.parametrize("bad", [("T33",), "T33", (), [1], None.__class__])
def test_unknown_outputs_name_the_valid_ones(bad):
    with pytest.raises(ValueError, match=r"outputs must be names from R, v_prime, w_prime, .*Tr_over_Tt"):
        roughdisks.evaluate(0.8, 0.5, outputs=bad)


def test_printed_model_is_the_printed_formulas():
    """Against a hand transcription of eq 16, 23, 25, 32, 33, 34 (0.386), 36a, 36b, 38
    (the report's baseline function, written independently of the generator; it
    uses the naive (Co/C)^1/2 - 1, which loses about 1.5 digits by C = 0.85)."""
    E, CC = np.meshgrid(EPS, np.linspace(0.05, 0.85, 33))
    got = roughdisks.evaluate(E, CC, model="printed").as_dict()
    ref = printed_formulas(E, CC)
    for name, value in ref.items():
        np.testing.assert_allclose(got[name], value, rtol=1e-13, atol=0, err_msg=name)  # measured 2.9e-15 on AMD EPYC


def test_printed_model_says_which_number_it_corrects():
    from roughdisks.derivation import printed
    from roughdisks.models import load_model

    doc = load_model("printed").__doc__
    assert "0.372" in doc and "0.386" in doc and "misprint" in printed.__doc__
    assert load_model("printed").COEFFICIENTS["34/den/eps0"] == 0.386


def test_accuracy_never_picks_the_printed_transcription():
    from roughdisks.scene import choose_model, parse_scene

    sc = parse_scene({"scene": {"outputs": ["T21_star"], "accuracy": 0.5}, "material": {"epsilon": 0.8},
                      "flow": {"concentration": 0.5}}, "t")
    assert choose_model(sc)[0][0] != "printed"


# --------------------------------------------------------------------------- exact derivatives

def _richardson(f, x, h):
    """Central difference with one Richardson step: error O(h^4)."""
    d1 = (f(x + h) - f(x - h)) / (2 * h)
    d2 = (f(x + h / 2) - f(x - h / 2)) / h
    return (4 * d2 - d1) / 3


@pytest.mark.parametrize("eps,C", [(0.0, 0.3), (0.6, 0.5), (0.95, 0.8), (0.5, 0.9)])
def test_paper_derivatives_against_30_digit_differences_of_the_relations(eps, C):
    """Against mpmath differentiation (30 digits) of the paper relations, built from the
    symbolic derivation without the code generator's differentiation."""
    import mpmath as mp

    from roughdisks.derivation.config import PAPER
    from roughdisks.derivation.precise import relations_mp

    f = relations_mp(PAPER)
    got = roughdisks.derivatives(eps, C, model="paper")
    with mp.workdps(30):
        e, c, co = mp.mpf(eps), mp.mpf(C), mp.mpf(0.906)
        for out in ("T21_star", "T22_star"):
            d_c = mp.diff(lambda x: f[out](e, x, co), c)
            d_e = mp.diff(lambda x: f[out](x, c, co), e) if eps > 0 else mp.diff(lambda x: f[out](x, c, co), e, direction=1)
            # measured 2.5e-16 on AMD EPYC
            assert float(getattr(got, f"d{out}_dconcentration")) == pytest.approx(float(d_c), rel=1e-13)
            # measured 3.3e-16 on AMD EPYC
            assert float(getattr(got, f"d{out}_depsilon")) == pytest.approx(float(d_e), rel=1e-12)


@pytest.mark.parametrize("eps", [0.2, 0.8])
def test_exact_derivatives_against_differences_of_an_independent_closure(eps):
    """Against Richardson differences of the Gauss-Legendre closure of the raw
    collision map (no derivation code), d/deps through the exact model's Chebyshev block."""
    from roughdisks import references

    C = 0.6

    def ref(e, c):
        return references.outputs(lambda R, x: references.averages(R, x, n=64), e, C=c)

    got = roughdisks.derivatives(eps, C, model="exact")
    for out in ("T21_star", "T22_star"):
        d_c = _richardson(lambda c: ref(eps, c)[out], C, 1e-3)
        d_e = _richardson(lambda e: ref(e, C)[out], eps, 2.5e-3)  # O(h^4): ~3e-10 here
        # measured 2.8e-11 (the differences' truncation)
        assert float(getattr(got, f"d{out}_dconcentration")) == pytest.approx(d_c, rel=1e-9)
        # measured 2.5e-10 (the O(h^4) truncation); 10x margin
        assert float(getattr(got, f"d{out}_depsilon")) == pytest.approx(d_e, rel=3e-9)


def test_derivatives_broadcast_and_check_input():
    d = roughdisks.derivatives(EPS[:, None], C[None, :-1], model="printed")
    assert d.dT21_star_dconcentration.shape == (41, 40) and np.all(d.dT21_star_dconcentration > 0)
    with pytest.raises(ValueError, match=r"concentration must be in \(0, 0.906\)"):
        roughdisks.derivatives(0.5, 0.95)


# --------------------------------------------------------------------------- numba backend

@pytest.mark.parametrize("model", ["paper", "exact", "printed", "series_r8"])
def test_numba_backend_equals_numpy(model):
    E, CC = np.meshgrid(EPS, C[:-1])
    fused = roughdisks.evaluate(E, CC, model=model, backend="numba")
    plain = roughdisks.evaluate(E, CC, model=model)
    for name, value in plain.as_dict().items():
        np.testing.assert_allclose(getattr(fused, name), value, rtol=1e-14, atol=0, err_msg=name)  # measured 0
    one = roughdisks.evaluate(0.3, 0.6, model=model, backend="numba", outputs=("T22_star",))
    # measured 0
    assert float(one.T22_star) == pytest.approx(float(roughdisks.evaluate(0.3, 0.6, model=model).T22_star), rel=1e-14)


def test_numba_kernel_is_the_generated_statements_in_one_loop():
    from roughdisks.kernels import numba_kernel

    k = numba_kernel("exact", ("T21_star", "T22_star"))
    assert "for i in numba.prange(eps.shape[0]):" in k.source and "@numba.njit(cache=True" in k.source
    assert "w2_" not in k.source  # only what the outputs need
    assert k.path.parent.name == "numba" and k.path.read_text() == k.source  # on disk: numba caches beside it


def test_unknown_backend_is_refused():
    with pytest.raises(ValueError, match="backend must be 'numpy' or 'numba'; got 'cuda'"):
        roughdisks.evaluate(0.5, 0.5, backend="cuda")


def test_without_numba_the_error_names_the_extra():
    import subprocess
    import sys

    code = ("import sys; sys.modules['numba'] = None\nimport roughdisks\n"
            "try:\n    roughdisks.evaluate(0.5, 0.5, backend='numba')\nexcept ValueError as e:\n    print(e)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    # from a checkout (roughdisks is not on an index): pip install ".[numba]"
    assert out.strip() == 'backend="numba" needs numba: pip install ".[numba]" in a checkout of roughdisks (the numba extra)'
