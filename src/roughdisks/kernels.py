"""Functions that compute only some outputs of a generated model, with numpy or numba.

Every generated module lists the statements of its ``evaluate`` (blocks, CSE
temporaries, intermediates) as ``STATEMENTS`` and its returned values as
``RETURNS``, each with the names it reads.  :func:`pruned` keeps the
statements the requested outputs need, transitively; from them

* :func:`numpy_kernel` compiles once per (model, outputs) a plain function of
  (epsilon, concentration, Co) returning a dict of just those outputs;
* :func:`numba_kernel` writes a module with the same statements inside one
  loop over the points, compiled by numba (``njit(cache=True, parallel=True)``:
  the points are split over numba's threads, ``NUMBA_NUM_THREADS``, and the
  loop is vectorised; each point's arithmetic is the numpy backend's, so the
  results do not depend on the thread count; the machine code is cached on
  disk beside the module, in the derivation cache folder or, with the cache
  off, a temporary folder for this process only, removed at its exit).

No SymPy is involved and nothing is hand-written: the code is the generated code.
"""

from __future__ import annotations

import atexit
import functools
import hashlib
import importlib.util
import os
import re
import shutil
import stat
import sys
import tempfile
import warnings
from pathlib import Path

import numpy as np

from .models import load_model
from .store import CacheWarning, usable_dir


def output_names(model: str) -> tuple[str, ...]:
    return tuple(name for name, _, _ in load_model(model).RETURNS)


def check_outputs(model: str, outputs) -> tuple[str, ...]:
    """``outputs`` as a tuple of valid names (a single name may be a string); ValueError otherwise."""
    valid = output_names(model)
    names = (outputs,) if isinstance(outputs, str) else outputs
    try:
        names = tuple(dict.fromkeys(names))
    except TypeError:
        names = None
    if not names or not all(isinstance(n, str) and n in valid for n in names):
        bad = outputs if names is None or not names else next(n for n in names if n not in valid)
        raise ValueError(f"outputs must be names from {', '.join(valid)}; got {bad!r}")
    return names


def pruned(model: str, outputs: tuple[str, ...]) -> tuple[list, list]:
    """([(target, code)] the outputs need, in order; [(output, code)] in the order asked)."""
    mod = load_model(model)
    statements = {target: (code, reads) for target, code, reads in mod.STATEMENTS}
    returns = {name: (code, reads) for name, code, reads in mod.RETURNS}
    needed, stack = set(), [n for o in outputs for n in returns[o][1]]
    while stack:
        name = stack.pop()
        if name in statements and name not in needed:
            needed.add(name)
            stack.extend(statements[name][1])
    return ([(t, code) for t, (code, _) in statements.items() if t in needed],
            [(o, returns[o][0]) for o in outputs])


@functools.lru_cache(maxsize=512)
def numpy_kernel(model: str, outputs: tuple[str, ...]):
    """kernel(epsilon, concentration, Co) -> {output: value} for just ``outputs``."""
    body, results = pruned(model, outputs)
    lines = ["def kernel(epsilon, concentration, Co):", *(f"    {t} = {code}" for t, code in body),
             "    return {", *(f"        {name!r}: {code}," for name, code in results), "    }"]
    source = "\n".join(lines) + "\n"
    namespace = dict(vars(load_model(model)))
    exec(compile(source, f"<roughdisks.kernels {model}: {', '.join(outputs)}>", "exec"), namespace)
    kernel = namespace["kernel"]
    kernel.source = source
    return kernel


# --------------------------------------------------------------------------- numba

def numba_source(model: str, outputs: tuple[str, ...]) -> str:
    """A module: the pruned statements inside one loop per point, for numba.

    A Chebyshev block ``_clenshaw(_NAME, epsilon)`` is written out as its
    recurrence with the coefficients inline (straight-line code, so the loop
    over points can use SIMD)."""
    mod = load_model(model)
    body, results = pruned(model, outputs)
    lines = [f"# roughdisks numba kernel: model {model} ({mod.INPUTS_SHA256}), outputs {', '.join(outputs)}",
             "# written from the generated module's STATEMENTS by roughdisks.kernels; do not edit", "",
             "import numba", "import numpy", "", "",
             "@numba.njit(cache=True, parallel=True)",
             f"def kernel(eps, conc, Co, {', '.join(f'out_{o}' for o in outputs)}):",
             "    for i in numba.prange(eps.shape[0]):", "        epsilon = eps[i]", "        concentration = conc[i]"]
    for target, code in body:
        match = re.fullmatch(r"_clenshaw\((_[A-Z0-9_]+), epsilon\)", code)
        lines += _clenshaw_lines(target, getattr(mod, match[1])) if match else [f"        {target} = {code}"]
    lines += [f"        out_{name}[i] = {code}" for name, code in results]
    return "\n".join(lines) + "\n"


def _clenshaw_lines(target: str, coeffs: tuple) -> list[str]:
    """``target`` = sum_k coeffs[k] T_k(2 epsilon - 1), the recurrence of chebyshev.clenshaw unrolled."""
    lines = [f"        {target}_t2 = 4.0 * epsilon - 2.0", f"        {target}_b1 = 0.0", f"        {target}_b2 = 0.0"]
    for c in coeffs[:0:-1]:
        lines.append(f"        {target}_b1, {target}_b2 = {c!r} + {target}_t2 * {target}_b1 - {target}_b2, {target}_b1")
    lines.append(f"        {target} = {coeffs[0]!r} + 0.5 * {target}_t2 * {target}_b1 - {target}_b2")
    return lines


@functools.lru_cache(maxsize=64)
def numba_kernel(model: str, outputs: tuple[str, ...]):
    """evaluate(epsilon, concentration, Co) -> {output: array}, one compiled loop."""
    try:
        import numba  # noqa: F401
    except ImportError:
        raise ValueError('backend="numba" needs numba: pip install ".[numba]" in a checkout of roughdisks '
                         "(the numba extra)") from None
    source = numba_source(model, outputs)
    digest = hashlib.sha256(source.encode()).hexdigest()[:16]
    folder = _kernel_folder()
    path = folder / f"kernel_{model}_{digest}.py"
    if not path.exists() or path.read_text() != source:
        from .files import write_file

        write_file(path, source)
    name = f"roughdisks_numba_{model}_{digest}"
    loop, first = _load_loop(path, name), True

    def evaluate(epsilon, concentration, Co, out=None):
        """{output: array}; ``out``: None (fresh arrays, one block) or one array per output,
        in the order of ``outputs``, C-contiguous, of the broadcast shape (unchecked: see
        roughdisks.api), which the loop writes into and which are returned."""
        nonlocal loop, first
        e, c = np.broadcast_arrays(np.asarray(epsilon, dtype=np.float64), np.asarray(concentration, dtype=np.float64))
        shape = e.shape
        e, c = np.ascontiguousarray(e).reshape(-1), np.ascontiguousarray(c).reshape(-1)
        if out is None:
            out = [row.reshape(shape) for row in np.empty((len(outputs), e.size))]
        flat = [a.reshape(-1) for a in out]  # views: the arrays are C-contiguous
        try:
            loop(e, c, float(Co), *flat)
        except Exception:  # the first call loads numba's cache: a corrupt, truncated or
            if not first:  # misplaced .nbi/.nbc (EOFError, UnpicklingError, ...) is removed
                raise      # and the kernel compiled afresh; any other failure comes back
            _forget_compiled(path)
            loop = _load_loop(path, name)
            loop(e, c, float(Co), *flat)
        first = False
        return dict(zip(outputs, out))

    evaluate.writes_out = True  # takes out= (roughdisks.api)

    evaluate.source = source
    evaluate.path = path
    return evaluate


def _load_loop(path: Path, name: str):
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    spec.loader.exec_module(module)
    return module.kernel


def _forget_compiled(path: Path) -> None:
    """Remove numba's cached machine code of the kernel module ``path`` (its index .nbi
    and data .nbc in ``__pycache__``, or whatever stands in their place)."""
    for p in (path.parent / "__pycache__").glob(f"{path.stem}.*"):
        if p.is_dir() and not p.is_symlink():
            shutil.rmtree(p, ignore_errors=True)
        else:
            p.unlink(missing_ok=True)


def _private(folder: Path) -> bool:
    """A folder (not a symlink) of this user's that no one else can write."""
    try:
        st = folder.lstat()
    except OSError:
        return False
    return stat.S_ISDIR(st.st_mode) and st.st_uid == os.getuid() and not st.st_mode & (stat.S_IWGRP | stat.S_IWOTH)


@functools.lru_cache(maxsize=1)
def _kernel_folder() -> Path:
    """The folder of the kernel modules, numba's cache (a pickle) in its ``__pycache__``:
    ``numba/`` in the cache folder (:mod:`roughdisks.store`) if it and its ``__pycache__`` are private
    (:func:`_private`; numba loads what it finds there), else, and with the cache off,
    a private temporary folder for this process only, removed at exit."""
    root = usable_dir()
    if root is not None:
        folder = root / "numba"
        try:
            folder.mkdir(mode=0o700, exist_ok=True)
            (folder / "__pycache__").mkdir(mode=0o700, exist_ok=True)
        except OSError:
            pass
        if _private(folder) and _private(folder / "__pycache__"):
            return folder
        warnings.warn(f"numba cache {folder / '__pycache__'}: not a private folder of this user's; "
                      "compiling into a temporary folder", CacheWarning, stacklevel=3)
    folder = Path(tempfile.mkdtemp(prefix="roughdisks-numba-"))
    atexit.register(shutil.rmtree, folder, ignore_errors=True)
    return folder
