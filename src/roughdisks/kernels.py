"""Functions that compute only some outputs of a generated model.

Every generated module lists the statements of its ``evaluate`` (blocks, CSE
temporaries, intermediates) as ``STATEMENTS`` and its returned values as
``RETURNS``, each with the names it reads.  :func:`numpy_kernel` keeps the
statements the requested outputs need, transitively, and compiles them once
per (model, outputs) into a plain function of (epsilon, concentration, Co)
returning a dict of just those outputs.  No SymPy is involved: the code is the
generated code, pruned.
"""

from __future__ import annotations

import functools

from .models import load_model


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


@functools.lru_cache(maxsize=512)
def numpy_kernel(model: str, outputs: tuple[str, ...]):
    """kernel(epsilon, concentration, Co) -> {output: value} for just ``outputs``."""
    mod = load_model(model)
    statements = {target: (code, reads) for target, code, reads in mod.STATEMENTS}
    wanted = [(name, code, reads) for name, code, reads in mod.RETURNS if name in outputs]
    wanted.sort(key=lambda r: outputs.index(r[0]))
    needed, stack = set(), [n for _, _, reads in wanted for n in reads]
    while stack:
        name = stack.pop()
        if name in statements and name not in needed:
            needed.add(name)
            stack.extend(statements[name][1])
    lines = ["def kernel(epsilon, concentration, Co):"]
    lines += [f"    {t} = {code}" for t, (code, _) in statements.items() if t in needed]
    lines += ["    return {", *(f"        {name!r}: {code}," for name, code, _ in wanted), "    }"]
    namespace = dict(vars(mod))
    exec(compile("\n".join(lines) + "\n", f"<roughdisks.kernels {model}: {', '.join(outputs)}>", "exec"), namespace)
    kernel = namespace["kernel"]
    kernel.source = "\n".join(lines) + "\n"
    return kernel
