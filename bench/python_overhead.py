#!/usr/bin/env python3
"""What a call from Python costs beyond the library's own call (README, "Python").

    PYTHONPATH=build/python /usr/bin/python3 bench/python_overhead.py [REPEAT]

For each case it times holdfast.evaluate(model, ids, mu=0.1) from Python and the library's
api::evaluate on the same request in a C++ loop (holdfast._library_evaluate_seconds), and prints
both per call and their difference: the binding's overhead (keywords to a request, ids, the
result's JSON as a dict, contacts_array). Then evaluate_many's throughput on 10,000 pawn sets.
The best of 7 rounds is kept, as timeit does: the other rounds measure the machine's other work.
"""

import datetime
import os
import subprocess
import sys
import time

import numpy as np

import holdfast

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
REPEAT = int(sys.argv[1]) if len(sys.argv) > 1 else 2000
ROUNDS = 7


def best_of(function):
    return min(function() for _ in range(ROUNDS))


def python_seconds(model, ids, settings):
    def once():
        started = time.perf_counter()
        for _ in range(REPEAT):
            holdfast.evaluate(model, ids, **settings)
        return (time.perf_counter() - started) / REPEAT

    return best_of(once)


def main():
    commit = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
    print(f"# {datetime.datetime.now(datetime.timezone.utc):%Y-%m-%d %H:%M} UTC, commit {commit}, "
          f"Python {sys.version.split()[0]}, {os.cpu_count()} cores, {REPEAT} calls x best of {ROUNDS}")
    print(f"{'case':<34} {'library us':>11} {'Python us':>10} {'overhead us':>12}")
    cases = [
        ("square.xy", [0, 1, 2, 3], dict(mu=0.5)),
        ("cube.off", [0, 3, 6, 9], dict(mu=0.1)),
        ("pawn-1248.off", [0, 178, 356, 534, 712, 890, 1068], dict(mu=0.1)),
    ]
    for name, ids, settings in cases:
        model = holdfast.load_model(os.path.join(ROOT, "datasets", name))
        library = best_of(lambda: holdfast._library_evaluate_seconds(model, ids, REPEAT, **settings))
        python = python_seconds(model, ids, settings)
        label = f"evaluate {name} m={len(ids)}"
        print(f"{label:<34} {library * 1e6:11.2f} {python * 1e6:10.2f} {(python - library) * 1e6:12.2f}")

    model = holdfast.load_model(os.path.join(ROOT, "datasets", "pawn-1248.off"))
    rng = np.random.default_rng(1)
    sets = np.array([rng.choice(model.element_count, 7, replace=False) for _ in range(10_000)])
    for threads in (1, 0):
        started = time.perf_counter()
        columns = holdfast.evaluate_many(model, sets, threads=threads, mu=0.1)
        seconds = time.perf_counter() - started
        print(f"evaluate_many pawn-1248 10,000 x 7, threads {threads}: {seconds:.3f} s "
              f"({seconds / len(sets) * 1e6:.1f} us a set, {columns['force_closure'].mean():.0%} force closure)")


if __name__ == "__main__":
    main()
