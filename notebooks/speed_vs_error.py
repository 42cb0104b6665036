# ---
# jupyter:
#   jupytext:
#     formats: py:percent
#   kernelspec:
#     display_name: Python 3
#     language: python
#     name: python3
# ---

# %% [markdown]
# # Speed against error
#
# `roughdisks report` measures every rung of the ladder and the references; this
# notebook runs it at its quick settings (small sizes, seconds), so the numbers
# are indicative; `docs/report/report.md` holds a full run.

# %%
import tempfile
from pathlib import Path

import matplotlib.pyplot as plt

from roughdisks import report

out = Path(tempfile.mkdtemp())
md, png = report.run(out, report.QUICK, progress=lambda message: None)
table = md.read_text()
print("\n".join(line for line in table.splitlines() if "T22_star" in line or line.startswith("| model")))

# %% [markdown]
# The Pareto plot (error against time per point):

# %%
fig, ax = plt.subplots(figsize=(8, 5.5))
ax.imshow(plt.imread(png))
ax.axis("off")
fig.tight_layout()
