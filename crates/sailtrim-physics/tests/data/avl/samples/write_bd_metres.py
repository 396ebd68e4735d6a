#!/usr/bin/env python3
"""Writes `bd_metres.avl` and `fuseBD_metres.dat`: AVL's Bubble Dancer sample
(`bd.avl`, `fuseBD.dat`, lengths in inches: its `bd.mass` says
`Lunit = 0.0254 m`) with every length written in metres, number by number:
the header's Sref (times 0.0254²), Cref, Bref and Xref Yref Zref, each
TRANSLATE and YDUPLICATE, each SECTION's Xle Yle Zle Chord, and the body
file's coordinates.  Angles, counts, spacings and control data are kept.
The AFIL airfoils are unit-free (AVL normalises them).

    python3 write_bd_metres.py      # in this folder
"""

import os
import re

U = 0.0254
HERE = os.path.dirname(os.path.abspath(__file__))


def fmt(v):
    return repr(round(v, 12))


def scaled(line, factors):
    """The numbers of `line` times `factors` (None: kept), the comment kept."""
    body, _, comment = line.partition("!")
    tokens = body.split()
    out = []
    for i, t in enumerate(tokens):
        f = factors[i] if i < len(factors) else None
        out.append(fmt(float(t) * f) if f is not None else t)
    text = "  ".join(out)
    return text + ("   !" + comment if comment else "") + "\n"


def main():
    lines = open(os.path.join(HERE, "bd.avl")).read().splitlines(keepends=True)
    out = []
    data = [i for i, l in enumerate(lines) if l.strip() and not l.lstrip().startswith(("#", "!"))]
    # Header data lines: title, Mach, iYsym, Sref Cref Bref, Xref Yref Zref, CDp.
    header = {data[3]: [U * U, U, U], data[4]: [U, U, U]}
    pending = None
    for i, line in enumerate(lines):
        key = line.strip().upper()[:4]
        if i in header:
            out.append(scaled(line, header[i]))
            continue
        if pending and line.strip() and not line.lstrip().startswith(("#", "!")):
            out.append(scaled(line, pending))
            pending = None
            continue
        if key in ("TRAN", "YDUP", "SECT"):
            pending = {"TRAN": [U, U, U], "YDUP": [U], "SECT": [U, U, U, U]}[key]
        if key == "BFIL":
            pending = None
            out.append(line)
            continue
        if line.strip() == "fuseBD.dat":
            out.append("fuseBD_metres.dat\n")
            continue
        if line.startswith("Bubble Dancer"):
            out.append("Bubble Dancer RES, in metres (write_bd_metres.py)\n")
            continue
        out.append(line)
    open(os.path.join(HERE, "bd_metres.avl"), "w").write("".join(out))

    body = open(os.path.join(HERE, "fuseBD.dat")).read().splitlines()
    rows = [body[0]] + [
        "  ".join(fmt(float(v) * U) for v in l.split()) for l in body[1:] if l.strip()
    ]
    open(os.path.join(HERE, "fuseBD_metres.dat"), "w").write("\n".join(rows) + "\n")


if __name__ == "__main__":
    main()
