"""Display helper shared by the notebooks: LaTeX in Jupyter, pretty text in a terminal."""

from __future__ import annotations

import sympy as sp


def _in_notebook() -> bool:
    try:
        from IPython import get_ipython
    except ImportError:
        return False
    shell = get_ipython()
    return shell is not None and shell.__class__.__name__ == "ZMQInteractiveShell"


def show(*objects) -> None:
    """Show SymPy objects as rendered math (Jupyter) or pretty-printed text (script)."""
    for obj in objects:
        if _in_notebook():
            from IPython.display import Math, display

            display(Math(sp.latex(obj)) if isinstance(obj, sp.Basic) else obj)
        else:
            print(sp.pretty(obj, use_unicode=True) if isinstance(obj, sp.Basic) else obj)
