#!/usr/bin/env python3
"""The gain of polish over the swap result on the reference objects, per NLopt algorithm.

For each case, the swap solver's result (default settings) is polished with each algorithm at
the default budget through `holdfast search MODEL --solver polish --init ELEMENTS`, and the
relative gain in signed Q1 is printed as a Markdown table (the README's table).

    solvers/polish/measure_gains.py build/holdfast datasets
"""
import json
import subprocess
import sys

CASES = [  # model, points, mu, extra flags of the swap search
    ("lshape.xy", 4, 0.2, []),
    ("rectangle-3x1.xy", 3, 0.2, []),
    ("ellipse-2x1-400.xy", 3, 0.1, []),
    ("rectangle-3x1-256.xy", 4, 0.1, []),
    ("triangle.xy", 3, 0.3, ["--refine", "1"]),
    ("pawn-312.off", 7, 0.1, ["--max-visited", "100"]),
    ("octahedron.off", 4, 0.3, ["--refine", "1"]),
    ("tetrahedron-256.off", 4, 0.2, []),
    ("dodecahedron-60.off", 5, 0.2, []),
    ("cube.off", 4, 0.3, []),
]
ALGORITHMS = ["sbplx", "bobyqa", "cobyla", "nelder-mead", "direct"]


def run(holdfast, args):
    out = subprocess.run([holdfast] + args + ["--quiet", "--json"], capture_output=True, text=True, check=True)
    return json.loads(out.stdout)


def main():
    holdfast, datasets = sys.argv[1], sys.argv[2]
    print("| model | m | mu | swap signed Q1 | " + " | ".join(ALGORITHMS) + " |")
    print("|---|---|---|---|" + "---|" * len(ALGORITHMS))
    for name, points, mu, extra in CASES:
        common = [datasets + "/" + name, "--points", str(points), "--mu", str(mu)]
        swap = run(holdfast, ["search"] + common + extra)
        refine = extra[:2] if extra[:1] == ["--refine"] else []
        cells = []
        for algorithm in ALGORITHMS:
            polished = run(holdfast, ["search"] + common + refine + [
                "--solver", "polish", "--init", ",".join(map(str, swap["elements"])),
                "--polish-algorithm", algorithm])
            gain = (polished["signed_q1"] - swap["signed_q1"]) / abs(swap["signed_q1"])
            cells.append("%+.1f %% (%d)" % (100 * gain, polished["evaluations"]))
        print("| %s | %d | %g | %.4g | %s |" % (name + (" refined once" if refine else ""), points, mu,
                                               swap["signed_q1"], " | ".join(cells)))


if __name__ == "__main__":
    main()
