"""The kinetic model and its rheology in C and Fortran (generated/c/roughdisks_kinetic.{c,h},
generated/fortran/roughdisks_kinetic.f90): compiled with -Wall -Werror, run, and held to the
numpy run time (roughdisks.evaluate(model="kinetic"), roughdisks.rheology) -- an independent
implementation of the same algorithm, in another language."""

import ctypes
import inspect
import math
import re
import subprocess

import numpy as np
import pytest

import roughdisks
from roughdisks import kinetic

from .helpers import environ
from .test_native import REPO, _blocks, compiler

GEN = REPO / "generated"
OUTPUTS = kinetic.OUTPUTS
RHEOLOGY = ("sigma_xx", "sigma_xy", "sigma_yy", "pressure", "shear_viscosity", "bulk_viscosity",
            "fluctuation_velocity")
#: (epsilon, C, mu, B, K): the B-law, finite friction with roughness, mu = 0 (no torque), B = 1
LAWS = [(0.8, 0.5, math.inf, 0.0, 0.5), (0.5, 0.2, 0.3, 0.4, 0.5), (0.9, 0.7, 1.0, -0.5, 0.4),
        (0.3, 0.05, 0.0, 0.0, 0.5), (0.95, 0.35, math.inf, 1.0, 0.5), (0.0, 0.6, 2.0, -1.0, 1.0)]
G = 1e-5  # 1/s, a sea-ice strain rate
#: (L in 1/s, C, fluctuation_source in W/kg): simple shear, pure shear, compression, rotation + shear,
#: L = 0 with a source, expansion (zero stress), a general gradient with a source
GRADIENTS = [([[0, G], [0, 0]], 0.6, 0.0), ([[G, 0], [0, -G]], 0.5, 0.0), ([[-G, 0], [0, -G]], 0.4, 0.0),
             ([[0, 2 * G], [-G, 0]], 0.6, 0.0), ([[0, 0], [0, 0]], 0.5, 1e-9), ([[G, 0], [0, G]], 0.5, 0.0),
             ([[0.3 * G, G], [0.2 * G, -0.5 * G]], 0.7, 1e-10)]
#: (epsilon, mu, B, K) of the rheology cases
RHEOLOGY_LAWS = [(0.8, math.inf, 0.0, 0.5), (0.6, 0.5, 0.3, 0.4)]
CELL = dict(thickness=1.0, diameter=100.0, density=917.0)  # m, m, kg/m^3
#: (what is wrong, the rheology's arguments after L): each must return ROUGHDISKS_BAD_INPUT = 1
BAD = [("epsilon NaN", (0.5, 1.0, 100.0, 917.0, math.nan, 1.0, 0.0, 0.5, 0.0)),
       ("epsilon > 1", (0.5, 1.0, 100.0, 917.0, 1.5, 1.0, 0.0, 0.5, 0.0)),
       ("C = 0", (0.0, 1.0, 100.0, 917.0, 0.8, 1.0, 0.0, 0.5, 0.0)),
       ("C above close packing", (0.91, 1.0, 100.0, 917.0, 0.8, 1.0, 0.0, 0.5, 0.0)),
       ("mu < 0", (0.5, 1.0, 100.0, 917.0, 0.8, -1.0, 0.0, 0.5, 0.0)),
       ("B > 1", (0.5, 1.0, 100.0, 917.0, 0.8, 1.0, 1.5, 0.5, 0.0)),
       ("K = 0", (0.5, 1.0, 100.0, 917.0, 0.8, 1.0, 0.0, 0.0, 0.0)),
       ("thickness = 0", (0.5, 0.0, 100.0, 917.0, 0.8, 1.0, 0.0, 0.5, 0.0)),
       ("diameter inf", (0.5, 1.0, math.inf, 917.0, 0.8, 1.0, 0.0, 0.5, 0.0)),
       ("density < 0", (0.5, 1.0, 100.0, -1.0, 0.8, 1.0, 0.0, 0.5, 0.0)),
       ("source < 0", (0.5, 1.0, 100.0, 917.0, 0.8, 1.0, 0.0, 0.5, -1e-9)),
       ("lossless at epsilon = 1", (0.5, 1.0, 100.0, 917.0, 1.0, 0.0, 0.0, 0.5, 0.0))]


@pytest.fixture(scope="module")
def no_tables(tmp_path_factory):
    """An empty cache for the numpy references: every point is solved, never read from a table."""
    with environ("ROUGHDISKS_CACHE_DIR", str(tmp_path_factory.mktemp("kinetic-cache"))):
        yield


@pytest.fixture(scope="module")
def kinetic_reference(no_tables):
    out = []
    for e, C, mu, B, K in LAWS:  # the direct solve: a table another test built in this process is 5e-11 off
        r = kinetic.kinetic_outputs(np.array([e]), np.array([C]), mu, B, K)
        out.append({k: float(r[k][0]) for k in OUTPUTS})
    return out


@pytest.fixture(scope="module")
def rheology_reference(no_tables):
    out = []
    for L, C, q in GRADIENTS:
        for e, mu, B, K in RHEOLOGY_LAWS:
            r = roughdisks.rheology(np.array(L, float), C, epsilon=e, mu=mu, B=B, K=K, fluctuation_source=q, **CELL)
            out.append({"sigma_xx": r.stress[0, 0], "sigma_xy": r.stress[0, 1], "sigma_yy": r.stress[1, 1],
                        "pressure": r.pressure, "shear_viscosity": r.shear_viscosity,
                        "bulk_viscosity": r.bulk_viscosity, "fluctuation_velocity": r.fluctuation_velocity})
    return [{k: float(v) for k, v in ref.items()} for ref in out]


def rheology_cases():
    for L, C, q in GRADIENTS:
        for e, mu, B, K in RHEOLOGY_LAWS:
            yield (L[0][0], L[0][1], L[1][0], L[1][1], C, CELL["thickness"], CELL["diameter"], CELL["density"],
                   e, mu, B, K, q)


def assert_rheology_close(got, ref, L, rtol):
    """Stresses and pressure relative to the cell's largest, viscosities to that over |L|, v' relative;
    NaN exactly where the reference has NaN (no deviatoric or no isotropic strain rate)."""
    scale = max(abs(ref[k]) for k in RHEOLOGY[:4]) or 1.0
    unit = {k: scale for k in RHEOLOGY[:4]}
    unit.update(shear_viscosity=scale / (np.linalg.norm(L) or 1.0), bulk_viscosity=scale / (np.linalg.norm(L) or 1.0),
                fluctuation_velocity=ref["fluctuation_velocity"] or 1.0)
    for k in RHEOLOGY:
        assert np.isnan(got[k]) == np.isnan(ref[k]), k
        if not np.isnan(ref[k]):
            assert abs(got[k] - ref[k]) <= rtol * unit[k], (k, got[k], ref[k])


def assert_kinetic_close(got, ref, rtol):
    for k in OUTPUTS:
        assert np.isnan(got[k]) == np.isnan(ref[k]), k
        if not np.isnan(ref[k]):
            assert got[k] == pytest.approx(ref[k], rel=rtol, abs=rtol * abs(ref["T22_star_total"])), k


def test_native_calls_follow_the_derivations_argument_lists():
    """gaussian() and averages() take, in Python, C and Fortran, the derivation's argument lists in
    order (C and Fortran leave out what the expressions never read), and are called with them."""
    from roughdisks.derivation import kinetic as derived
    from roughdisks.generated import kinetic as generated

    lists = {"gaussian": derived.GAUSSIAN_ARGS, "averages": derived.AVERAGES_ARGS}
    for name, args in lists.items():
        assert tuple(inspect.signature(getattr(generated, name)).parameters) == args
    c = (GEN / "c" / "roughdisks_kinetic.c").read_text()
    f = (GEN / "fortran" / "roughdisks_kinetic.f90").read_text().replace("&\n", "")
    outputs = derived.gaussian_parameters()
    for name, args in lists.items():
        c_def = re.search(rf"static void rd_{name}\((.*?)\)\n", c).group(1).split(", ")[:-1]
        c_def = [a.split("[")[0].split()[-1] for a in c_def]
        f_def = [a.strip() for a in re.search(rf"subroutine rd_{name}\((.*?)\)", f).group(1).split(",")][:-1]
        assert c_def == f_def and c_def == [a for a in args if a in c_def], name
        assert name != "gaussian" or c_def == list(args)  # it reads every input (rho_spin too)
        for text, slot in ((c, "g[G_{}]"), (f, "g(G_{})")):
            called = re.findall(rf"rd_{name}\(([^;]*?)\)\s*(?:;|\n)", text)[-1]  # the call, after the definition
            assert [a.strip() for a in called.split(",")][:-1] == [slot.format(a) if a in outputs else a
                                                                   for a in c_def], (name, called)


# ---- C ----

@pytest.fixture(scope="module")
def c_kinetic(tmp_path_factory):
    lib = tmp_path_factory.mktemp("c-kinetic") / "libroughdisks_kinetic.so"
    subprocess.run([compiler("cc"), "-std=c99", "-Wall", "-Wextra", "-Werror", "-O2", "-shared", "-fPIC",
                    str(GEN / "c" / "roughdisks_kinetic.c"), "-lm", "-o", str(lib)],
                   check=True, capture_output=True, text=True)
    so = ctypes.CDLL(str(lib))
    d, p = ctypes.c_double, ctypes.POINTER(ctypes.c_double)
    so.roughdisks_kinetic_evaluate.restype = so.roughdisks_rheology.restype = ctypes.c_int
    so.roughdisks_kinetic_evaluate.argtypes = [d] * 5 + [p] * 11
    so.roughdisks_rheology.argtypes = [d] * 13 + [p] * 7
    return so


def c_call(fn, args, names):
    outs = [ctypes.c_double() for _ in names]
    status = fn(*args, *(ctypes.byref(o) for o in outs))
    return status, dict(zip(names, (o.value for o in outs)))


def test_c_kinetic_evaluate_equals_numpy(c_kinetic, kinetic_reference):
    for law, ref in zip(LAWS, kinetic_reference):
        status, got = c_call(c_kinetic.roughdisks_kinetic_evaluate, law, OUTPUTS)
        assert status == 0, law
        # C against numpy: measured 6.7e-16 (largest over the laws and outputs); 10x margin and more
        assert_kinetic_close(got, ref, 1e-14)


def test_c_rheology_equals_numpy(c_kinetic, rheology_reference):
    for args, ref in zip(rheology_cases(), rheology_reference):
        status, got = c_call(c_kinetic.roughdisks_rheology, args, RHEOLOGY)
        assert status == 0, args
        # C against numpy: measured 1.8e-15 of the cell's stress scale (the general gradient); 10x margin
        assert_rheology_close(got, ref, np.reshape(args[:4], (2, 2)), 3e-14)
    # expansion without a source: at rest, exactly zero stress (not an error)
    status, got = c_call(c_kinetic.roughdisks_rheology, (G, 0, 0, G, 0.5, 1.0, 100.0, 917.0, 0.8, math.inf, 0.0,
                                                          0.5, 0.0), RHEOLOGY)
    assert status == 0 and got["sigma_xx"] == got["sigma_xy"] == got["sigma_yy"] == got["pressure"] == 0


def test_c_bad_input_returns_the_code(c_kinetic):
    for what, rest in BAD:
        status, got = c_call(c_kinetic.roughdisks_rheology, (0.0, G, 0.0, 0.0, *rest), RHEOLOGY)
        assert status == 1, what
        assert all(np.isnan(v) for v in got.values()), what
    status, _ = c_call(c_kinetic.roughdisks_rheology, (math.inf, G, 0.0, 0.0, *BAD[0][1][:4], 0.8, 1.0, 0.0, 0.5,
                                                       0.0), RHEOLOGY)
    assert status == 1  # a gradient that is not finite
    for law in [(math.nan, 0.5, 1.0, 0.0, 0.5), (0.8, 0.95, 1.0, 0.0, 0.5), (1.0, 0.5, math.inf, -1.0, 0.5)]:
        status, got = c_call(c_kinetic.roughdisks_kinetic_evaluate, law, OUTPUTS)
        assert status == 1 and all(np.isnan(v) for v in got.values()), law


# ---- Fortran ----

FORTRAN_DRIVER = """\
program driver
  use, intrinsic :: iso_c_binding, only: c_double
  use roughdisks_kinetic, only: rheology, kinetic_evaluate
  implicit none
  integer :: n, m, i, status
  real(c_double) :: a(13), o(11)
  read (*, *) n, m
  do i = 1, n
    read (*, *) a(1:5)
    call kinetic_evaluate(a(1), a(2), a(3), a(4), a(5), o(1), o(2), o(3), o(4), o(5), o(6), o(7), o(8), &
                          o(9), o(10), o(11), status)
    print '(i2, 11es26.17e3)', status, o
  end do
  do i = 1, m
    read (*, *) a
    call rheology(a(1), a(2), a(3), a(4), a(5), a(6), a(7), a(8), a(9), a(10), a(11), a(12), a(13), &
                  o(1), o(2), o(3), o(4), o(5), o(6), o(7), status)
    print '(i2, 7es26.17e3)', status, o(1:7)
  end do
end program driver
"""


def _fortran_number(x: float) -> str:
    return "Infinity" if x == math.inf else "NaN" if math.isnan(x) else repr(float(x))


@pytest.fixture(scope="module")
def fortran_run(tmp_path_factory):
    """The driver compiled with gfortran -std=f2008 -Wall -Werror, run on every case at once:
    (kinetic rows, rheology rows), each (status, outputs)."""
    tmp = tmp_path_factory.mktemp("fortran-kinetic")
    exe = tmp / "driver"
    (tmp / "driver.f90").write_text(FORTRAN_DRIVER)
    subprocess.run([compiler("gfortran"), "-std=f2008", "-Wall", "-Werror", "-O2", "-J", str(tmp),
                    str(GEN / "fortran" / "roughdisks_kinetic.f90"), str(tmp / "driver.f90"), "-o", str(exe)],
                   check=True, capture_output=True, text=True)
    laws = [*LAWS, (math.nan, 0.5, 1.0, 0.0, 0.5)]
    cells = [*rheology_cases(), *((0.0, G, 0.0, 0.0, *rest) for _, rest in BAD), WEAK]
    stdin = f"{len(laws)} {len(cells)}\n" + "".join(" ".join(map(_fortran_number, row)) + "\n" for row in [*laws, *cells])
    out = subprocess.run([str(exe)], input=stdin, capture_output=True, text=True, check=True).stdout.splitlines()
    rows = [(int(line.split()[0]), [float(x) for x in line.split()[1:]]) for line in out]
    return rows[:len(laws)], rows[len(laws):]


def test_fortran_kinetic_evaluate_equals_numpy(fortran_run, kinetic_reference):
    rows, _ = fortran_run
    for law, ref, (status, values) in zip(LAWS, kinetic_reference, rows):
        assert status == 0, law
        # Fortran against numpy: measured 6.5e-16 (largest over the laws and outputs); 10x margin and more
        assert_kinetic_close(dict(zip(OUTPUTS, values)), ref, 1e-14)
    assert rows[-1][0] == 1 and all(np.isnan(rows[-1][1]))  # epsilon NaN: bad input


def test_fortran_rheology_equals_numpy(fortran_run, rheology_reference):
    _, rows = fortran_run
    for args, ref, (status, values) in zip(rheology_cases(), rheology_reference, rows):
        assert status == 0, args
        # Fortran against numpy: measured 1.5e-15 of the cell's stress scale; 10x margin and more
        assert_rheology_close(dict(zip(RHEOLOGY, values)), ref, np.reshape(args[:4], (2, 2)), 3e-14)
    for (what, _), (status, values) in zip(BAD, rows[len(rheology_reference):-1], strict=True):
        assert status == 1 and all(np.isnan(values)), what


#: a compression of 1e-7 of the rate scale against an expansion, C = 0.8, epsilon = 0.2: no root
#: from any start.  roughdisks.rheology takes it as at rest with a RuntimeWarning (checked once, at
#: this gradient and at 1e5 times it:
#: 19 failed solves, ~6 s of numpy, too slow to repeat here); C and Fortran return 3 and zero stress
WEAK = (G, 0.0, 0.0, -1e-7 * G, 0.8, 1.0, 100.0, 917.0, 0.2, math.inf, 0.0, 0.5, 0.0)


def test_weak_compression_is_at_rest_with_its_own_code(c_kinetic, fortran_run):
    status, got = c_call(c_kinetic.roughdisks_rheology, WEAK, RHEOLOGY)
    assert status == 3
    assert got["sigma_xx"] == got["sigma_xy"] == got["sigma_yy"] == got["pressure"] == 0
    status, values = fortran_run[1][-1]
    assert status == 3 and values[:4] == [0, 0, 0, 0]


def test_documented_examples_compile_and_run(tmp_path, no_tables):
    doc = (REPO / "docs" / "rheology.md").read_text()
    section = doc.split("## From C and Fortran", 1)[1].split("\n## ", 1)[0]
    (tmp_path / "example.c").write_text(_blocks(section, "c")[0])
    (tmp_path / "example.f90").write_text(_blocks(section, "fortran")[0])
    subprocess.run([compiler("cc"), "-std=c99", "-Wall", "-Werror", "-O2", "-I", str(GEN / "c"),
                    str(tmp_path / "example.c"), str(GEN / "c" / "roughdisks_kinetic.c"), "-lm", "-o",
                    str(tmp_path / "ex_c")], check=True, capture_output=True, text=True)
    line = subprocess.run([str(tmp_path / "ex_c")], capture_output=True, text=True, check=True).stdout
    subprocess.run([compiler("gfortran"), "-std=f2008", "-Wall", "-Werror", "-O2", "-J", str(tmp_path),
                    str(GEN / "fortran" / "roughdisks_kinetic.f90"), str(tmp_path / "example.f90"), "-o",
                    str(tmp_path / "ex_f")], check=True, capture_output=True, text=True)
    out = subprocess.run([str(tmp_path / "ex_f")], capture_output=True, text=True, check=True).stdout
    ref = roughdisks.rheology(np.array([[0.0, 1e-5], [0.0, 0.0]]), 0.6, epsilon=0.8, mu=0.5, **CELL)
    # as the rheology tests: measured 1.8e-16 (C and Fortran)
    assert float(line.split("=")[1].split()[0]) == pytest.approx(float(ref.stress[0, 1]), rel=1e-14)
    assert float(out) == pytest.approx(float(ref.stress[0, 1]), rel=1e-14)
