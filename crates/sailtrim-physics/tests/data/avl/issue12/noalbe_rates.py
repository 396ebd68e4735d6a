#!/usr/bin/env python3
"""AVL reference numbers for rate (and sideslip) derivatives of m09_flags.avl, whose canard is NOALBE.

Purpose: check how a NOALBE surface's flow tangency treats the body rotation.  AVL's GUCALC
(asetup.f) adds the unit onset only `IF(LVALBE(I))`, for the freestream (IU = 1..3) and for the
rotation (IU = 4..6, WUNIT stays 0 so RROT x WUNIT = 0) alike: a NOALBE control point sees
neither, only the other surfaces' (and bodies') induced velocity.

What it runs: AVL 3.52 through the PyPI package `optvl` 2.5.0, on m09_flags.avl (wing with
DESIGN/CONTROL, NOALBE canard, NOLOAD strut; iYsym 0, so the full conditions; no BODY, so no
`without_body`).  Mach 0, controls and design variables zero, Newton tolerance 1e-12.
Conditions (alpha, beta in deg; rates are AVL run-case rates, STABILITY axes):
  (0, 0, no rates), (4, 0, no rates), (4, 3, pb/2V 0.02, qc/2V 0.01, rb/2V -0.015)
Each run is recorded exactly as body_derivatives.py records it (it reuses that script's
record(), run() and central_differences(); conventions and notes as in body_derivatives.json).

Rerun (from anywhere; takes a second):
    pip install optvl==2.5.0 numpy
    python3 crates/sailtrim-physics/tests/data/avl/issue12/noalbe_rates.py
It (re)writes noalbe_rates.json next to this script.  Generated with optvl 2.5.0,
numpy 2.4.6, Python 3.11.7.
"""

import datetime
import importlib.metadata as md
import json
import os
import platform
import sys

import numpy as np
import optvl

sys.dont_write_bytecode = True  # leave no __pycache__ in the test-data folders
HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import body_derivatives as bd  # noqa: E402

OUT = os.path.join(HERE, "noalbe_rates.json")
NAME = "m09_flags.avl"


def main():
    os.chdir(HERE)
    s0 = optvl.OVLSolver(geo_file=NAME)
    g = s0.get_avl_fort_arr
    iysym = int(np.asarray(g("CASE_I", "IYSYM")).reshape(()))
    symmetric = iysym == 1
    conds = bd.SYMMETRIC if symmetric else bd.FULL
    out = {
        "provenance": {
            "generator": "tests/data/avl/issue12/noalbe_rates.py",
            "command": "python3 crates/sailtrim-physics/tests/data/avl/issue12/noalbe_rates.py",
            "avl_version": round(bd.f(g("CASE_R", "VERSION")), 2),
            "optvl_version": md.version("optvl"),
            "numpy_version": np.__version__,
            "python_version": platform.python_version(),
            "date_utc": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ"),
            "exec_tol": bd.TOL,
            "central_difference_step": bd.H,
            "iysym": iysym,
            "conventions": "as in body_derivatives.json (same record(), same keys and units)",
            "notes": [
                "m09_flags.avl: canard NOALBE (GUCALC applies neither the freestream nor the rotation "
                "onset at its control points), strut NOLOAD, wing DESIGN 'twist' (0 here). No BODY.",
                "With LNASA_SA on (default), optvl 2.5.0's analytic alpha derivatives at non-zero p' or "
                "r' use d(body rates)/d(alpha) with the wrong sign; use central_differences for the "
                "alpha derivatives of the run with rates (see body_derivatives.json).",
                "dCY/dbeta (analytic) omits the sideforce of the profile drag CDv (0 in this file).",
            ],
        },
        "cases": {NAME: bd.record(NAME, conds, symmetric)},
    }
    text = json.dumps(out, indent=1)
    assert "NaN" not in text and "Infinity" not in text
    with open(OUT, "w") as fh:
        fh.write(text + "\n")
    print("iYsym", iysym, "wrote", OUT)


if __name__ == "__main__":
    main()
