#!/usr/bin/env python3
"""Q1 against the number of points m, from a sweep: the paper's quality curve for one model.

    PYTHONPATH=build/python /usr/bin/python3 src/python/examples/q1_against_m.py [MODEL] [OUT.png]

Runs swap for m = 3..9 (2D) or 4..10 (3D) at mu 0.1 and 0.25 into a temporary run log, then
plots the best Q1 of each (m, mu) with matplotlib, or prints the table when matplotlib is not
installed.
"""

import os
import sys
import tempfile

import holdfast

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
model = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "datasets", "pawn-312.off")
out = sys.argv[2] if len(sys.argv) > 2 else "q1-against-m.png"
two_d = model.endswith((".xy", ".csv"))

config = {
    "name": "q1-against-m",
    "points": "3-9" if two_d else "4-10",
    "mu": [0.1, 0.25],
    "model": [{"path": os.path.abspath(model)}],
    "solver": [{"id": "swap"}],
    "limits": {"max-visited": 150},
}
with tempfile.TemporaryDirectory() as folder:
    rows = holdfast.sweep(config, output=os.path.join(folder, "runs"), as_dicts=True,
                          progress=lambda p: print("\r" + p["text"][:100].ljust(100), end="", file=sys.stderr))
print(file=sys.stderr)

curves = {}
for row in rows:
    best = curves.setdefault(row["mu"], {})
    best[row["points"]] = max(best.get(row["points"], 0.0), row["q1"])

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    print("matplotlib is not installed: the table instead")
    for mu, best in sorted(curves.items()):
        print(f"mu {mu}: " + ", ".join(f"m={m} Q1={q:.4f}" for m, q in sorted(best.items())))
    sys.exit(0)

figure, axes = plt.subplots(figsize=(6, 4))
for mu, best in sorted(curves.items()):
    ms = sorted(best)
    axes.plot(ms, [best[m] for m in ms], marker="o", label=f"mu = {mu}")
axes.set_xlabel("points m")
axes.set_ylabel("Q1")
axes.set_title(os.path.basename(model))
axes.legend()
figure.tight_layout()
figure.savefig(out, dpi=120)
print("wrote", out)
