"""Every notebook executes: as a Jupyter notebook (jupytext -> nbclient, a
failing cell fails the test) and as a plain script."""

import os
import subprocess
import sys

import pytest

NOTEBOOKS = ["collision", "averages", "constitutive", "speed_vs_error", "friction_and_choices", "sea_ice_shear_zone"]


@pytest.mark.parametrize("name", NOTEBOOKS)
def test_notebook_executes(repo, name, tmp_path):
    import jupytext
    from nbclient import NotebookClient

    nb = jupytext.read(repo / "notebooks" / f"{name}.py")
    NotebookClient(nb, timeout=120, kernel_name="python3", resources={"metadata": {"path": str(tmp_path)}}).execute()
    outputs = [o for cell in nb.cells if cell.cell_type == "code" for o in cell.get("outputs", [])]
    assert not [o for o in outputs if o.get("output_type") == "error"]
    kinds = {key for o in outputs for key in o.get("data", {})}
    assert "image/png" in kinds or name == "collision" and "text/latex" in kinds


@pytest.mark.parametrize("name", NOTEBOOKS)
def test_notebook_runs_as_a_plain_script(repo, name, tmp_path):
    env = {**os.environ, "MPLBACKEND": "Agg"}
    done = subprocess.run([sys.executable, str(repo / "notebooks" / f"{name}.py")],
                          capture_output=True, text=True, cwd=tmp_path, env=env)
    assert done.returncode == 0, done.stderr[-2000:]
