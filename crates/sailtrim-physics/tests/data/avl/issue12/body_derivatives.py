#!/usr/bin/env python3
"""AVL reference numbers for sideslip and rate derivatives of the issue-12 aircraft WITH their BODY.

What it runs: AVL 3.52 through the PyPI package `optvl` 2.5.0 (f2py wrapper of Drela &
Youngren's AVL), on a1_glider.avl, a2_flying_wing.avl (iYsym 0) and a3_canard.avl (iYsym 1),
each also with its BODY block removed (`without_body`, a temporary copy in this folder that is
deleted afterwards).  Mach is the file's (0 for all three), controls are all zero, Newton
tolerance 1e-12.  Conditions (alpha, beta in deg; rates are AVL run-case rates, STABILITY axes):
  a1, a2: (0, 0, no rates), (4, 0, no rates), (4, 3, pb/2V 0.02, qc/2V 0.01, rb/2V -0.015)
  a3:     (0, 0), (4, 0), (4, 0, qc/2V 0.01)
For each run it records optvl's total forces, get_stab_derivs() and get_body_axis_derivs()
(optvl's own key names), plus central differences of the totals over the same variables
(which expose two optvl/AVL quirks, see provenance.notes in the JSON).

Rerun (from anywhere; takes a few seconds):
    pip install optvl==2.5.0 numpy
    python3 crates/sailtrim-physics/tests/data/avl/issue12/body_derivatives.py
It (re)writes body_derivatives.json next to this script.  Generated with optvl 2.5.0,
numpy 2.4.6, Python 3.11.7.
"""

import datetime
import importlib.metadata as md
import json
import math
import os
import platform

import sys

import numpy as np
import optvl

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from generate_reference import strip_bodies  # noqa: E402  (the BODY blocks removed)

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "body_derivatives.json")
TOL = 1e-12  # AVL EXEC Newton tolerance
H = 1e-4  # central-difference step: rad for alpha/beta, unit normalized rate for p', q', r'

# condition = (alpha deg, beta deg, pb/2V, qc/2V, rb/2V), rates in stability axes
FULL = [(0.0, 0.0, 0.0, 0.0, 0.0), (4.0, 0.0, 0.0, 0.0, 0.0), (4.0, 3.0, 0.02, 0.01, -0.015)]
SYMMETRIC = [(0.0, 0.0, 0.0, 0.0, 0.0), (4.0, 0.0, 0.0, 0.0, 0.0), (4.0, 0.0, 0.0, 0.01, 0.0)]
CASES = {"a1_glider.avl": FULL, "a2_flying_wing.avl": FULL, "a3_canard.avl": SYMMETRIC}
# The glider again at a Mach number (Prandtl-Glauert in the body's strengths and kernel).
MACH_CASES = {"a1_glider.avl": 0.4}
VARS = ["alpha", "beta", "roll rate", "pitch rate", "yaw rate"]  # optvl set_variable names
DERIV_VARS = ["alpha", "beta", "p'", "q'", "r'"]  # the same, as named in get_stab_derivs keys


def f(x):
    return float(np.asarray(x).reshape(()))


def run(s, cond):
    for var, val in zip(VARS, cond):
        s.set_variable(var, val)
    for c in s.get_control_names():
        s.set_control_deflection(c, 0.0)
    s.execute_run(tol=TOL)
    return {k: f(v) for k, v in s.get_total_forces().items()}


def central_differences(s, cond, symmetric):
    """d(total)/d(var) by central differences, other variables (stability-axis rates) held."""
    out = {}
    for i, var in enumerate(DERIV_VARS):
        if symmetric and var in ("beta", "p'", "r'"):
            continue
        step = math.degrees(H) if i < 2 else H
        plus, minus = list(cond), list(cond)
        plus[i] += step
        minus[i] -= step
        fp, fm = run(s, plus), run(s, minus)
        for func in ["CL", "CD", "CY", "Cl'", "Cm", "Cn'"]:
            out[f"d{func}/d{var}"] = (fp[func] - fm[func]) / (2 * H)
    return out


def record(path, conds, symmetric, mach=None):
    runs = []
    for cond in conds:
        s = optvl.OVLSolver(geo_file=path)
        if mach is not None:
            s.set_parameter("Mach", mach)
        forces = run(s, cond)
        wrot = s.get_avl_fort_arr("CASE_R", "WROT")  # AVL geometry axes (x aft, y right, z up)
        ref = s.get_reference_data()
        runs.append({
            "alpha_deg": cond[0], "beta_deg": cond[1],
            "pb_2V": cond[2], "qc_2V": cond[3], "rb_2V": cond[4],
            "mach": f(s.get_parameter("Mach")),
            # the same rotation in body axes (x forward, y right, z down)
            "body_axis_rates": {"pb_2V": -f(wrot[0]) * f(ref["Bref"]) / 2,
                                "qc_2V": f(wrot[1]) * f(ref["Cref"]) / 2,
                                "rb_2V": -f(wrot[2]) * f(ref["Bref"]) / 2},
            "forces": forces,
            "stability_derivatives": {k: f(v) for k, v in s.get_stab_derivs().items()},
            "body_axis_derivatives": {k: f(v) for k, v in s.get_body_axis_derivs().items()},
            "central_differences": central_differences(s, cond, symmetric),
        })
    return {"runs": runs}


def main():
    os.chdir(HERE)  # BFILE / AFILE names resolve relative to the working directory
    s0 = optvl.OVLSolver(geo_file="a1_glider.avl")
    g = s0.get_avl_fort_arr
    out = {
        "provenance": {
            "generator": "tests/data/avl/issue12/body_derivatives.py",
            "command": "python3 crates/sailtrim-physics/tests/data/avl/issue12/body_derivatives.py",
            "avl_version": round(f(g("CASE_R", "VERSION")), 2),
            "optvl_version": md.version("optvl"),
            "numpy_version": np.__version__,
            "python_version": platform.python_version(),
            "date_utc": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ"),
            "exec_tol": TOL,
            "central_difference_step": H,
            "avl_defaults": {  # as optvl starts; none is changed here
                "LNFLD_WV": bool(g("CASE_L", "LNFLD_WV")),
                "SRCORE": f(g("CASE_R", "SRCORE")),
                "LTRFORCE": bool(g("PLOT_L", "LTRFORCE")),
                "LBFORCE": bool(g("CASE_L", "LBFORCE")),
                "LNASA_SA": bool(g("CASE_L", "LNASA_SA")),
                "LSA_RATES": bool(g("CASE_L", "LSA_RATES")),
                "VRCOREC": f(g("CASE_R", "VRCOREC")),
                "VRCOREW": f(g("CASE_R", "VRCOREW")),
            },
            "conventions": {
                "angles": "alpha_deg, beta_deg in degrees; beta > 0 = wind from the right (CY_beta < 0)",
                "rates": "pb_2V, qc_2V, rb_2V are AVL run-case rates (optvl set_variable 'roll rate', "
                         "'pitch rate', 'yaw rate'): STABILITY axes (x along V projected on the symmetry "
                         "plane, y right, z down; NASA sign). body_axis_rates: the same rotation in body "
                         "axes x forward, y right, z down",
                "forces": "optvl get_total_forces keys. CL, CD (CDi near field + CDv profile), CDff, CLff, "
                          "CYff (Trefftz plane): stability/wind axes. CX, CY, CZ: body axes x fwd, y right, "
                          "z down. Cl, Cm, Cn: body axes (AVL Cltot, Cmtot, Cntot). Cl', Cn': stability "
                          "axes (Cl' = Cl cos a + Cn sin a, Cn' = Cn cos a - Cl sin a). Moments about XYZref, "
                          "per Sref*Bref (Cl, Cn) or Sref*Cref (Cm)",
                "stability_derivatives": "optvl get_stab_derivs keys, d(CL, CD, CY, Cl', Cm, Cn')/d(alpha, "
                                         "beta, p', q', r'): per radian for alpha, beta; per unit "
                                         "p'b/2V, q'c/2V, r'b/2V (stability-axis rates) for p', q', r'; "
                                         "Cl', Cn' stability axes. Also spiral/lateral parameter, static "
                                         "margin, neutral point (file length units)",
                "body_axis_derivatives": "optvl get_body_axis_derivs keys (AVL SB listing), d(CX..Cn)/d(u, v, w, "
                                         "p, q, r): body axes x fwd, y right, z down; per unit u/V, v/V, w/V "
                                         "and pb/2V, qc/2V, rb/2V (body-axis rates)",
                "central_differences": "of get_total_forces over the stability_derivatives variables, the "
                                       "others held (stability-axis rates fixed); beta, p', r' skipped for iYsym=1",
            },
            "mach_cases": "the same runs of a1_glider.avl at Mach 0.4 (set_parameter('Mach')); at M > 0 AVL's "
                          "reported body-force derivatives (BDFORC FB_U) leave the 1/beta out of the onset's x "
                          "derivative, so compare them with central_differences",
            "notes": [
                "dCY/dbeta (analytic) omits the sideforce of the profile drag CDv: the central difference "
                "of CY is lower by CDv (CDp, 0.008 for a1, 0.006 for a2).",
                "With LNASA_SA on (default), optvl 2.5.0's analytic alpha derivatives at non-zero p' or r' "
                "use d(body rates)/d(alpha) with the wrong sign (calc_stab_derivs WROT_A lacks DIR); with "
                "LNASA_SA off they match central differences when there is no body. With a body and q' != 0, "
                "dCL/dalpha and dCD/dalpha also differ from the central differences (either axis option). "
                "Use central_differences for the alpha derivatives of runs with rates.",
                "The body also changes the lattice loading (CLff, CDff change), so 'with minus without body' "
                "is the body's whole effect, not only the slender-body force on the body itself.",
            ],
        },
        "cases": {},
    }
    def with_and_without(name, conds, symmetric, mach=None):
        rec = record(name, conds, symmetric, mach)
        bare = "_without_body_" + name
        with open(bare, "w") as fh:
            fh.write(strip_bodies(open(name).read()))
        try:
            rec["without_body"] = record(bare, conds, symmetric, mach)
        finally:
            os.remove(bare)
        print(name, mach, rec["runs"][-1]["forces"]["CL"], rec["without_body"]["runs"][-1]["forces"]["CL"])
        return rec

    for name, conds in CASES.items():
        out["cases"][name] = with_and_without(name, conds, conds is SYMMETRIC)
    out["mach_cases"] = {}
    for name, mach in MACH_CASES.items():
        rec = with_and_without(name, FULL, False, mach)
        rec["mach"] = mach
        out["mach_cases"][name] = rec
    with open(OUT, "w") as fh:
        json.dump(out, fh, indent=1)
        fh.write("\n")
    print("wrote", OUT)


if __name__ == "__main__":
    main()
