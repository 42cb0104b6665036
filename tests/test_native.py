"""C and Fortran output: compiled with -Wall -Werror, run, and held to the numpy modules."""

import ctypes
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from roughdisks import derivation
from roughdisks.derivation.config import MODELS
from roughdisks.models import load_model

NAMES = ("R", "v_prime", "w_prime", "delta_M1", "delta_M2", "delta_E", "T21_star", "T22_star", "Tr_over_Tt",
         "dT21_star_dconcentration", "dT22_star_dconcentration", "dT21_star_depsilon", "dT22_star_depsilon")
REPO = Path(__file__).resolve().parents[1]
rng = np.random.default_rng(7)
EPS = np.concatenate([[0.0, 1.0, 0.5], rng.uniform(0, 1, 197)])
CONC = np.concatenate([[0.906 * (1 - 1e-12), 1e-6, 0.5], rng.uniform(0.01, 0.9, 197)])


def reference(model):
    mod = load_model(model)
    return {**mod.evaluate(EPS, CONC, 0.906), **mod.derivatives(EPS, CONC, 0.906)}


def compiler(name):
    path = shutil.which(name)
    assert path, f"{name} is needed for these tests (.ci/run installs it)"
    return path


@pytest.mark.parametrize("lang", ["c", "fortran"])
def test_committed_native_code_is_up_to_date(repo, session_cache, lang):
    diff = derivation.diff_files(derivation.render_all(lang=lang), repo / "generated" / lang)
    assert diff == "", f"generated/{lang} is stale; run `roughdisks derive --lang {lang}`:\n" + diff


@pytest.fixture(scope="module")
def c_library(tmp_path_factory):
    out = tmp_path_factory.mktemp("c")
    sources = sorted((REPO / "generated" / "c").glob("*.c"))
    lib = out / "libroughdisks.so"
    subprocess.run([compiler("cc"), "-std=c99", "-Wall", "-Wextra", "-Werror", "-O2", "-shared", "-fPIC",
                    *map(str, sources), "-lm", "-o", str(lib)], check=True, capture_output=True, text=True)
    return ctypes.CDLL(str(lib))


@pytest.mark.parametrize("model", sorted(MODELS))
def test_c_equals_numpy(c_library, model):
    ref = reference(model)
    n = EPS.size
    outs = {k: np.empty(n) for k in NAMES}
    ptr = ctypes.POINTER(ctypes.c_double)
    fn = getattr(c_library, f"roughdisks_{model}_evaluate")
    fn.restype = None
    fn(ctypes.c_size_t(n), EPS.ctypes.data_as(ptr), CONC.ctypes.data_as(ptr), ctypes.c_double(0.906),
       *(outs[k].ctypes.data_as(ptr) for k in NAMES))
    one = getattr(c_library, f"roughdisks_{model}_T22_star")
    one.restype, one.argtypes = ctypes.c_double, [ctypes.c_double] * 3
    for k in NAMES:
        # C against numpy: measured 2.3e-15 on AMD EPYC; 10x margin
        np.testing.assert_allclose(outs[k], np.broadcast_to(ref[k], (n,)), rtol=3e-14, atol=0, err_msg=k)
    # measured 1.3e-15 on AMD EPYC; 10x margin
    assert [one(e, c, 0.906) for e, c in zip(EPS[:20], CONC[:20])] == pytest.approx(ref["T22_star"][:20], rel=3e-14)


FORTRAN_DRIVER = """\
program driver
  use, intrinsic :: iso_c_binding, only: c_double
  use roughdisks_{model}, only: evaluate
  implicit none
  integer :: n, i
  real(c_double), allocatable :: e(:), c(:), o(:, :)
  read (*, *) n
  allocate (e(n), c(n), o(13, n))
  do i = 1, n
    read (*, *) e(i), c(i)
  end do
  call evaluate(e, c, 0.906d0, o(1, :), o(2, :), o(3, :), o(4, :), o(5, :), o(6, :), o(7, :), o(8, :), &
                o(9, :), o(10, :), o(11, :), o(12, :), o(13, :))
  do i = 1, n
    print '(13es26.17e3)', o(:, i)
  end do
end program driver
"""


@pytest.mark.parametrize("model", ["paper", "exact", "printed", "series_r6"])
def test_fortran_equals_numpy(repo, tmp_path, model):
    exe = tmp_path / "driver"
    (tmp_path / "driver.f90").write_text(FORTRAN_DRIVER.format(model=model))
    subprocess.run([compiler("gfortran"), "-std=f2008", "-Wall", "-Werror", "-O2", "-J", str(tmp_path),
                    str(repo / "generated" / "fortran" / f"roughdisks_{model}.f90"), str(tmp_path / "driver.f90"),
                    "-o", str(exe)], check=True, capture_output=True, text=True)
    stdin = f"{EPS.size}\n" + "".join(f"{float(e)!r} {float(c)!r}\n" for e, c in zip(EPS, CONC))
    out = subprocess.run([str(exe)], input=stdin, capture_output=True, text=True, check=True).stdout
    got = np.array([[float(x) for x in line.split()] for line in out.splitlines()])
    ref = reference(model)
    for j, k in enumerate(NAMES):
        # measured 8.0e-16 on AMD EPYC
        np.testing.assert_allclose(got[:, j], np.broadcast_to(ref[k], (EPS.size,)), rtol=1e-14, atol=0, err_msg=k)


def _blocks(text, lang):
    return re.findall(rf"```{lang}\n(.*?)```", text, re.S)


def test_documented_examples_compile_and_run(repo, tmp_path):
    doc = (repo / "docs" / "c_fortran.md").read_text()
    (tmp_path / "example.c").write_text(_blocks(doc, "c")[0])
    (tmp_path / "example.f90").write_text(_blocks(doc, "fortran")[0])
    gen = repo / "generated"
    subprocess.run([compiler("cc"), "-std=c99", "-Wall", "-Werror", "-O2", "-I", str(gen / "c"),
                    str(tmp_path / "example.c"), str(gen / "c" / "roughdisks_exact.c"), "-lm", "-o",
                    str(tmp_path / "ex_c")], check=True, capture_output=True, text=True)
    lines = subprocess.run([str(tmp_path / "ex_c")], capture_output=True, text=True, check=True).stdout.splitlines()
    exact = load_model("exact")
    # measured 0
    assert float(lines[0].split("=")[1]) == pytest.approx(float(exact.T21_star(0.8, 0.5, 0.906)), rel=1e-15)
    subprocess.run([compiler("gfortran"), "-std=f2008", "-Wall", "-Werror", "-O2", "-J", str(tmp_path),
                    str(gen / "fortran" / "roughdisks_paper.f90"), str(tmp_path / "example.f90"), "-o",
                    str(tmp_path / "ex_f")], check=True, capture_output=True, text=True)
    out = subprocess.run([str(tmp_path / "ex_f")], capture_output=True, text=True, check=True).stdout.split()
    paper = load_model("paper")
    # measured 0
    np.testing.assert_allclose([float(x) for x in out[:3]], paper.T21_star(0.8, np.array([0.3, 0.5, 0.7]), 0.906),
                               rtol=1e-15)
