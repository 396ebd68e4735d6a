#!/usr/bin/env python3
"""Writes the new-geometry sweeps of issue 14 from `sailtrim example` on stdin.

    cargo run --release -- example | python3 benches/sweeps/generate.py benches/sweeps

Every point is a new lattice: a grid of wing span (100 values, 6.00 to 9.96 m)
times root chord (1.20 to 1.99 m), on the reference design (608 panels),
`output: summary`. new-geometry-1000.json has 10 chords, new-geometry-10000.json
100 chords.
"""
import json
import os
import sys


def sweep(base, chords):
    return {
        "base": base,
        "grid": [
            {"pointer": "/sail/geometry/parametric/wing/span_m",
             "values": [round(6.0 + 0.04 * i, 2) for i in range(100)]},
            {"pointer": "/sail/geometry/parametric/wing/root_chord_m",
             "values": [round(1.2 + 0.79 * k / max(chords - 1, 1), 4) for k in range(chords)]},
        ],
        "output": "summary",
    }


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
    base = json.load(sys.stdin)
    for chords in (10, 100):
        path = os.path.join(out, f"new-geometry-{100 * chords}.json")
        with open(path, "w") as fh:
            json.dump(sweep(base, chords), fh, indent=1)
            fh.write("\n")
        print(f"wrote {path}", file=sys.stderr)


if __name__ == "__main__":
    main()
