#!/usr/bin/env python3
"""AVL 3.52's elevator derivatives of m11_cdcl.avl by central differences of
AVL's own forces: the reference for sailtrim's elevator derivatives of a file
with CDCL section polars.

Why: optvl 2.5.0 (AVL 3.52, the latest release on PyPI) reports Cm, CD, CX
and CZ per degree of a control that are not the derivatives of the forces it
computes when strips carry CDCL polars. In SFFORC (aero.f) the strip lift's
control sensitivity that feeds the viscous drag's derivative is formed as
`CLV_D = ULIFT.CF_D + ULIFT_D.CF`, and `ULIFT_D` is never assigned (it reads
as (cos a, 0, 0) in this build, fitted over all strips to 1e-13); optvl's
development source drops the term. The error scales with the polar's slope,
so it is largest in the stall branches: Cm per degree of elevator is off by
7e-4 relative at alpha 0, 2.4e-3 at 4 and a factor 2.2 at 12 (CD's even has
the wrong sign there). CL's control derivative and every alpha derivative
are right (AVL's analytic values equal these differences to 1e-12). So the
test compares sailtrim with AVL's finite differences for Cm and CD, and with
`reference.json` for the rest.

Usage (runs as generate_reference.py does: a fresh OVLSolver per run, beta 0,
Mach 0, execute_run(tol=1e-12), from inside issue12/):

    pip install optvl==2.5.0 numpy
    python3 crates/sailtrim-physics/tests/data/avl/issue12/elevator_fd.py

(Re)writes `m11_cdcl_elevator_fd.json` next to this script.
"""

import datetime
import importlib.metadata as md
import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
import generate_reference as G  # noqa: E402  (solver, run, control_derivs, f)

AVL_FILE = os.path.join(HERE, "m11_cdcl.avl")
OUT = os.path.join(HERE, "m11_cdcl_elevator_fd.json")
ALPHAS = (0.0, 4.0, 12.0)
# Central differences in the elevator, degrees; the two must agree (the
# forces are smooth in the deflection within a polar branch).
STEPS = (1e-3, 1e-2)
KEYS = ("CL", "CD", "Cm", "CDv", "CDff")


def forces(alpha, elevator):
    s = G.solver(AVL_FILE)
    G.run(s, alpha=alpha, mach=0.0, deflections={"elevator": elevator})
    t = s.get_total_forces()
    return s, {k: G.f(t[k]) for k in KEYS}


def main():
    os.chdir(HERE)
    runs = []
    for alpha in ALPHAS:
        s0, _ = forces(alpha, 0.0)
        analytic = G.control_derivs(s0)
        fd = {}
        for h in STEPS:
            _, p = forces(alpha, h)
            _, m = forces(alpha, -h)
            d = {k: (p[k] - m[k]) / (2 * h) for k in KEYS}
            # sailtrim's CD is the Trefftz-plane CDi plus the profile drag.
            d["CDff_plus_CDv"] = d["CDff"] + d["CDv"]
            fd[f"{h:g}"] = d
        a, b = fd[f"{STEPS[0]:g}"], fd[f"{STEPS[1]:g}"]
        for k in ("CL", "Cm", "CDff_plus_CDv"):
            assert abs(a[k] - b[k]) <= 1e-8 * max(abs(a[k]), 1e-4), (alpha, k, a[k], b[k])
        runs.append(
            {
                "alpha_deg": alpha,
                "central_difference_per_deg": fd,
                "avl_reported_per_deg": {
                    "CL": analytic["CL_delevator"],
                    "CD": analytic["CD_delevator"],
                    "Cm": analytic["Cm_delevator"],
                },
            }
        )
    out = {
        "provenance": {
            "generator": "crates/sailtrim-physics/tests/data/avl/issue12/elevator_fd.py",
            "avl_version": "3.52 (as bundled in optvl)",
            "optvl_version": md.version("optvl"),
            "numpy_version": md.version("numpy"),
            "date_utc": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ"),
            "file": "m11_cdcl.avl",
            "note": "central differences of AVL's total forces in the elevator (degrees) at "
            "beta 0, Mach 0; avl_reported_per_deg is AVL's own control derivative, wrong "
            "for CD and Cm with CDCL polars (see the script's docstring)",
        },
        "runs": runs,
    }
    with open(OUT, "w") as fh:
        json.dump(out, fh, indent=1)
        fh.write("\n")
    for r in runs:
        fd = r["central_difference_per_deg"][f"{STEPS[0]:g}"]
        rep = r["avl_reported_per_deg"]
        print(
            f"alpha {r['alpha_deg']:5.1f}: Cm_de FD {fd['Cm']:.12f} reported {rep['Cm']:.12f}; "
            f"CD_de FD(CDff+CDv) {fd['CDff_plus_CDv']:.12f} reported {rep['CD']:.12f}; "
            f"CL_de FD {fd['CL']:.12f} reported {rep['CL']:.12f}"
        )
    print("wrote", OUT)


if __name__ == "__main__":
    main()
