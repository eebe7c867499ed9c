#!/usr/bin/env python3
"""The main job from Python: 7 fixturing points on the pawn at friction 0.1, then a look at them.

    PYTHONPATH=build/python /usr/bin/python3 src/python/examples/main_job.py [MODEL]
"""

import os
import sys

import holdfast

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
path = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "datasets", "pawn-1248.off")

model = holdfast.load_model(path)
print(model, "rho", model.rho)


def show(event):
    # The CLI's progress line, rewritten in place.
    print("\r" + str(event)[:100].ljust(100), end="", file=sys.stderr, flush=True)


result = holdfast.search(model, points=7, mu=0.1, max_visited=300, progress=show)
print(file=sys.stderr)
print("elements", result["elements"], "Q1", result["q1"], "status", result["status"])
print("contacts (point, inward normal):")
print(result["contacts_array"])

# The same set evaluated again, with more friction, and checked by linear programming.
print("Q1 at mu 0.3:", holdfast.evaluate(model, result["elements"], mu=0.3)["q1"])
checked = holdfast.check(model, result["elements"], mu=0.1)
print("LP check:", checked["verdict"], "kernel Q1", checked["kernel_q1"], "LP Q1", checked["lp_q1"])
