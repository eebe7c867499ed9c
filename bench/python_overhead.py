#!/usr/bin/env python3
"""What a call from Python costs beyond the library's own call (README, "Python").

    PYTHONPATH=build/python /usr/bin/python3 bench/python_overhead.py [REPEAT]

Every time is the calling thread's CPU time (time.thread_time, CLOCK_THREAD_CPUTIME_ID), which
other work on a busy machine does not advance; each is the best of 15 alternating rounds, as
timeit keeps, all in one run. Per call of evaluate(model, ids, mu=...), in microseconds:

  library   api::evaluate (the result as the JSON the CLI prints) on the same request in a C++
            loop (holdfast._library_evaluate_seconds): the baseline
  no JSON   api::evaluation_of_elements in a C++ loop: the library's work without writing a
            result, which is what evaluate() calls before writing its dict
  from Py   api::evaluate called once per iteration of a Python loop, with evaluate()'s
            arguments, request and GIL release but no result converted (holdfast._library_call,
            through pybind11's dispatch): what calling the same library function from an
            interpreter costs, the result aside
  Python    holdfast.evaluate from a Python loop
  e2e       Python - library: everything a call from Python adds, cache effects included
  binding   evaluate()'s own work around the library call, in a C++ loop on one result
            (holdfast._binding_seconds): the call's arguments as CPython hands them over, the
            model, the keywords' request (made once per set of keyword objects), the ids, the
            GIL released and taken back, the result as a dict with contacts_array
  dispatch  CPython's call, from a Python loop, of a builtin with evaluate()'s arguments that
            does nothing (holdfast._noop), as evaluate() is called (not through pybind11)

Then what the interpreter's work between calls does to the library's own call: api::evaluation_of_elements
on the square, once per iteration of a Python loop that also sums the first N items of a list,
minus the summing alone and the same call in a C++ loop (cold caches; about 1.5 us of it is the
arguments and the dispatch).

Then evaluate_many's throughput on 10,000 pawn sets (wall time, and per set: the batch's
overhead per set is the numpy columns' fill).
"""

import datetime
import os
import subprocess
import sys
import time

import numpy as np

import holdfast

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCALE = float(sys.argv[1]) if len(sys.argv) > 1 else 1.0  # more calls per round: steadier numbers
ROUNDS = 15


def python_seconds(function, model, ids, settings, repeat):
    started = time.thread_time()
    for _ in range(repeat):
        function(model, ids, **settings)
    return (time.thread_time() - started) / repeat


def best_rounds(model, ids, settings, repeat):
    rounds = {"library": [], "no_json": [], "from_python": [], "python": [], "binding": [], "dispatch": []}
    for _ in range(ROUNDS):
        rounds["library"].append(holdfast._library_evaluate_seconds(model, ids, repeat, **settings))
        rounds["no_json"].append(holdfast._library_evaluate_seconds(model, ids, repeat, False, **settings))
        rounds["from_python"].append(python_seconds(holdfast._library_call, model, ids, settings, repeat))
        rounds["python"].append(python_seconds(holdfast.evaluate, model, ids, settings, repeat))
        rounds["binding"].append(holdfast._binding_seconds(model, ids, 20 * repeat, **settings))
        rounds["dispatch"].append(python_seconds(holdfast._noop, model, ids, settings, 100 * repeat))
    return {key: min(values) * 1e6 for key, values in rounds.items()}


def interleaved(repeat):
    model = holdfast.load_model(os.path.join(ROOT, "datasets", "square.xy"))
    ids, items = [0, 1, 2, 3], list(range(50_000))

    def loop(count, call):
        started = time.thread_time()
        for _ in range(repeat):
            if call:
                holdfast._library_call(model, ids, False, mu=0.5)
            if count:
                sum(items[:count])
        return (time.thread_time() - started) / repeat

    cells = []
    for count in (0, 1_000, 10_000, 50_000):
        both, alone, library = [], [], []
        for _ in range(ROUNDS):
            library.append(holdfast._library_evaluate_seconds(model, ids, repeat, False, mu=0.5))
            both.append(loop(count, True))
            alone.append(loop(count, False))
        cells.append(f"{count}: {(min(both) - min(alone) - min(library)) * 1e6:.1f}")
    print("library call from a Python loop summing N list items between calls, us more than in C++: " + ", ".join(cells))


def main():
    commit = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
    print(f"# {datetime.datetime.now(datetime.timezone.utc):%Y-%m-%d %H:%M} UTC, commit {commit}, "
          f"Python {sys.version.split()[0]}, {os.cpu_count()} cores, load {os.getloadavg()[0]:.1f}, "
          f"best of {ROUNDS} alternating rounds")
    print(f"{'case (CPU us per call)':<36} {'library':>9} {'no JSON':>9} {'from Py':>9} {'Python':>9} {'e2e':>7} "
          f"{'binding':>8} {'dispatch':>9}")
    # evaluate computes Q2 too (qhull's volume): 0.2 ms for a contour, tens of ms in 3D
    cases = [
        ("square.xy", [0, 1, 2, 3], dict(mu=0.5), 200),
        ("rectangle-3x1-256.xy", [0, 64, 128, 192], dict(mu=0.2, cone_norm="unit-edge"), 200),
        ("cube.off", [0, 3, 6, 9], dict(mu=0.1), 5),
        ("pawn-1248.off", [0, 178, 356, 534, 712, 890, 1068], dict(mu=0.1), 2),
    ]
    for name, ids, settings, repeat in cases:
        model = holdfast.load_model(os.path.join(ROOT, "datasets", name))
        t = best_rounds(model, ids, settings, max(1, int(repeat * SCALE)))
        label = f"evaluate {name} m={len(ids)}"
        print(f"{label:<36} {t['library']:9.1f} {t['no_json']:9.1f} {t['from_python']:9.1f} {t['python']:9.1f} "
              f"{t['python'] - t['library']:7.1f} {t['binding']:8.2f} {t['dispatch']:9.2f}")

    interleaved(max(1, int(300 * SCALE)))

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
