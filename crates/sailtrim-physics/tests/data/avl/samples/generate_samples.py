#!/usr/bin/env python3
"""AVL 3.52's answers on AVL's own sample files (`samples/`), unchanged.

    python3 -m venv /tmp/venv-avl && /tmp/venv-avl/bin/pip install optvl==2.5.0 numpy
    /tmp/venv-avl/bin/python crates/sailtrim-physics/tests/data/avl/samples/generate_samples.py

Runs inside this folder (AVL resolves AFILE/BFILE names in its working
directory) and (re)writes `avl352.json`: for every file, alpha = 0, 4, 8 deg,
beta 0, no rates, controls 0, the file's own Mach number: CL, CDff, Cm,
CL_alpha (per rad) and x_np (AVL's neutral point, in the file's length unit);
and at alpha = 4 deg (`strips`) every strip's surface, leading-edge y and z at
its control point and circulation per unit speed (the sum of its chordwise
vortices' GAM, in the file's length unit), in AVL's strip order (a
YDUPLICATE image's strips in the order of the surface it copies).
`--mach0` adds the same runs with Mach 0 (`runs_mach0`).  About 5 s.
"""

import datetime
import importlib.metadata as md
import json
import os
import sys

import numpy as np
import optvl

HERE = os.path.dirname(os.path.abspath(__file__))
FILES = ["b737.avl", "supra.avl", "bd.avl"]
ALPHAS = [0.0, 4.0, 8.0]


def f(x):
    return float(np.asarray(x).reshape(()))


def runs(name, mach=None):
    out = []
    for alpha in ALPHAS:
        s = optvl.OVLSolver(geo_file=name)
        if mach is not None:
            s.set_parameter("Mach", mach)
        s.set_variable("alpha", alpha)
        s.set_variable("beta", 0.0)
        s.execute_run()
        t = s.get_total_forces()
        d = s.get_stab_derivs()
        out.append(
            {
                "alpha_deg": alpha,
                "CL": f(t["CL"]),
                "CDff": f(t["CDff"]),
                "Cm": f(t["Cm"]),
                "CL_alpha": f(d["dCL/dalpha"]),
                "x_np": f(d["neutral point"]),
            }
        )
    return out


def strips(name, alpha=4.0):
    s = optvl.OVLSolver(geo_file=name)
    s.set_variable("alpha", alpha)
    s.set_variable("beta", 0.0)
    s.execute_run()
    gam = s.get_avl_fort_arr("VRTX_R", "GAM")
    first = s.get_avl_fort_arr("STRP_I", "IJFRST")
    count = s.get_avl_fort_arr("STRP_I", "NVSTRP")
    rle = s.get_avl_fort_arr("STRP_R", "RLE")
    out = []
    j = 0
    for surface, data in s.get_strip_forces().items():
        for _ in range(len(data["chord"])):
            a = int(first[j]) - 1
            out.append(
                {
                    "surface": surface,
                    "y_le": float(rle[j, 1]),
                    "z_le": float(rle[j, 2]),
                    "circulation": float(gam[a : a + int(count[j])].sum()),
                }
            )
            j += 1
    return {"alpha_deg": alpha, "strips": out}


def main():
    os.chdir(HERE)
    doc = {
        "provenance": {
            "solver": "AVL 3.52 via PyPI optvl " + md.version("optvl"),
            "date_utc": datetime.datetime.now(datetime.timezone.utc).isoformat(),
            "command": "python3 generate_samples.py" + (" --mach0" if "--mach0" in sys.argv else ""),
        }
    }
    for name in FILES:
        case = {
            "source": "AVL 3.52 (PyPI optvl) on the unchanged file, alpha in degrees, beta 0, no rates, controls 0",
            "runs": runs(name),
            "strips": strips(name),
        }
        if "--mach0" in sys.argv:
            case["runs_mach0"] = runs(name, mach=0.0)
        doc[name.removesuffix(".avl")] = case
    with open(os.path.join(HERE, "avl352.json"), "w") as fh:
        json.dump(doc, fh, indent=1)
        fh.write("\n")


if __name__ == "__main__":
    main()
