#!/usr/bin/env python3
"""Generate AVL reference numbers for the sailtrim-physics VLM tests.

AVL 3.52 is run through the PyPI package `optvl` (a Python/f2py wrapper of
Drela & Youngren's AVL).  Usage, from any directory:

    pip install optvl==2.5.0 numpy
    python3 crates/sailtrim-physics/tests/data/avl/generate_reference.py

It reads `rect_ar6.avl` and `sail_reference.avl` next to this script and
(re)writes `reference.json` and `sail_reference_alpha4.st` (AVL's ST
stability-derivative listing) next to it.  See README.md for the conventions.

With `--issue12` it instead runs the AVL files of `issue12/` (one per import
mechanism of issue 12, and three complete aircraft) from inside that folder,
so that AFILE and BFILE names resolve as AVL resolves them, and (re)writes
`issue12/reference.json`.  For a file with a BODY it also runs the same file
with the BODY block removed (`without_body`), which is what sailtrim models.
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

HERE = os.path.dirname(os.path.abspath(__file__))
RECT = os.path.join(HERE, "rect_ar6.avl")
SAIL = os.path.join(HERE, "sail_reference.avl")
OUT = os.path.join(HERE, "reference.json")
# AVL's ST listing of sail_reference.avl at alpha = 4 deg (DERMATS output).
ST_SAIL = os.path.join(HERE, "sail_reference_alpha4.st")

# Newton tolerance of AVL's EXEC (default 2e-5).  For alpha/beta/deflection
# constraints the solve is linear and converges in one step; a tight value only
# matters for the trim case.
TOL = 1e-12


def f(x):
    """numpy scalar/0-d array -> plain float (JSON)."""
    return float(np.asarray(x).reshape(()))


def solver(path):
    return optvl.OVLSolver(geo_file=path)


def run(s, alpha=None, mach=None, deflections=None, trim_cm_with=None):
    """Set up one AVL run case on solver `s` and execute it."""
    if mach is not None:
        s.set_parameter("Mach", mach)
    if alpha is not None:
        s.set_variable("alpha", alpha)
    s.set_variable("beta", 0.0)
    for name, val in (deflections or {}).items():
        s.set_control_deflection(name, val)
    if trim_cm_with is not None:
        # AVL command  "D1 PM 0":  control variable D1 is driven so that Cm = 0
        s.set_constraint(trim_cm_with, "Cm", 0.0)
    s.execute_run(tol=TOL)


def forces(s):
    t = s.get_total_forces()
    return {
        # stability-axis lift (near field, Kutta-Joukowski on bound vortices)
        "CL": f(t["CL"]),
        # Trefftz-plane (far field) quantities
        "CDi_trefftz": f(t["CDff"]),
        "CL_trefftz": f(t["CLff"]),
        "CY_trefftz": f(t["CYff"]),
        # near-field induced drag (surface force integration), for information
        "CDi_nearfield": f(t["CDi"]),
        # body axes (AVL "NASA" body axes: x forward, y right, z down)
        "CX": f(t["CX"]),
        "CY": f(t["CY"]),
        "CZ": f(t["CZ"]),
        "Cl": f(t["Cl"]),
        "Cm": f(t["Cm"]),
        "Cn": f(t["Cn"]),
        # stability-axis roll and yaw moments (AVL Cl', Cn')
        "Cl_stab": f(t["Cl'"]),
        "Cn_stab": f(t["Cn'"]),
        # span efficiency from the Trefftz plane: (CLff^2+CYff^2)/(pi*AR*CDff), AR=Bref^2/Sref
        "e": f(t["e"]),
    }


def stab_derivs(s):
    d = s.get_stab_derivs()
    short = {
        "CL_alpha": d["dCL/dalpha"],
        "CD_alpha": d["dCD/dalpha"],
        "CY_alpha": d["dCY/dalpha"],
        "Cl_alpha": d["dCl'/dalpha"],
        "Cm_alpha": d["dCm/dalpha"],
        "Cn_alpha": d["dCn'/dalpha"],
        "CL_beta": d["dCL/dbeta"],
        "CY_beta": d["dCY/dbeta"],
        "Cl_beta": d["dCl'/dbeta"],
        "Cm_beta": d["dCm/dbeta"],
        "Cn_beta": d["dCn'/dbeta"],
        "CL_p": d["dCL/dp'"],
        "CY_p": d["dCY/dp'"],
        "Cl_p": d["dCl'/dp'"],
        "Cm_p": d["dCm/dp'"],
        "Cn_p": d["dCn'/dp'"],
        "CL_q": d["dCL/dq'"],
        "CY_q": d["dCY/dq'"],
        "Cl_q": d["dCl'/dq'"],
        "Cm_q": d["dCm/dq'"],
        "Cn_q": d["dCn'/dq'"],
        "CL_r": d["dCL/dr'"],
        "CY_r": d["dCY/dr'"],
        "Cl_r": d["dCl'/dr'"],
        "Cm_r": d["dCm/dr'"],
        "Cn_r": d["dCn'/dr'"],
        "x_np": d["neutral point"],
        "static_margin": d["static margin"],
    }
    return {k: f(v) for k, v in short.items()}


def body_axis_derivs(s):
    # AVL "SB" output: derivatives of body-axis coefficients w.r.t. the
    # normalised body-axis velocity/rate perturbations (u,v,w)/V and
    # (p b/2V, q c/2V, r b/2V), body axes x fwd, y right, z down.
    return {k.replace("/", "_").replace("d", "", 1): f(v) for k, v in s.get_body_axis_derivs().items()}


def control_derivs(s):
    # per degree of control deflection (AVL convention)
    out = {}
    for k, v in s.get_control_stab_derivs().items():
        func, ctrl = k[1:].split("/d", 1)  # "dCL/delevator" -> ("CL", "elevator")
        func = {"Cl'": "Cl_stab", "Cn'": "Cn_stab"}.get(func, func)
        out[f"{func}_d{ctrl}"] = f(v)
    return out


def surface_forces(s):
    out = {}
    for name, d in s.get_surface_forces().items():
        out[name] = {k: f(d[k]) for k in ["CL", "CD", "CY", "Cl", "Cm", "Cn", "area"]}
    return out


def strip_loading(s, surf):
    sd = s.get_strip_forces()[surf]
    idx0 = s.get_surface_names().index(surf)
    j0, j1 = s._get_surface_strip_indices(idx0)
    rle1 = s.get_avl_fort_arr("STRP_R", "RLE1")[j0:j1]
    rle2 = s.get_avl_fort_arr("STRP_R", "RLE2")[j0:j1]
    cl_lift = np.asarray(sd["CL"])  # AVL FS column "cl"  (CLSTRP)
    chord = np.asarray(sd["chord"])
    return {
        "y": [f(v) for v in sd["Y LE"]],
        "y_edge_1": [f(v) for v in rle1[:, 1]],
        "y_edge_2": [f(v) for v in rle2[:, 1]],
        "chord": [f(v) for v in chord],
        "width": [f(v) for v in sd["width"]],
        "c_cl": [f(v) for v in chord * cl_lift],
        "cl": [f(v) for v in cl_lift],
        "c_cn_avl": [f(v) for v in sd["spanloading"]],
        "cl_perp_avl": [f(v) for v in sd["CL perp"]],
        "ai_rad": [f(v) for v in sd["downwash"]],
    }


def mesh_info(s):
    return {"n_vortices": int(s.get_mesh_size()), "n_strips": int(s.get_num_strips())}


def set_trailing_leg_forces(s, on):
    """AVL's LTRFORCE switch: forces on the trailing legs' stretch over the
    surface (aero.f, SFFORC).  optvl 2.5.0 keeps it in the PLOT_L common
    block and starts with it off; the runs above use that default."""
    s.set_avl_fort_arr("PLOT_L", "LTRFORCE", 1 if on else 0)


def trailing_leg_record(path, **case):
    """The same run with LTRFORCE on: forces and derivatives."""
    s = solver(path)
    set_trailing_leg_forces(s, True)
    run(s, alpha=case["alpha_deg"], mach=case.get("mach", 0.0),
        deflections={"elevator": case["elevator_deg"]} if "elevator_deg" in case else None)
    rec = {"forces": forces(s), "stability_derivatives": stab_derivs(s)}
    if s.get_control_names():
        rec["control_derivatives_per_deg"] = control_derivs(s)
    return rec


def write_st_file(path, alpha, out):
    """AVL's stability-derivative listing (the text its OPER command ST
    writes: aoutput.f DERMATS) for the run at `alpha`, all controls at 0.
    optvl does not expose DERMATS, but its library exports it: it is called
    through ctypes in a child process whose standard output (Fortran unit 6)
    is the file, so that Fortran's own buffering is flushed at its exit."""
    import subprocess
    code = (
        "import ctypes, sys, optvl\n"
        f"s = optvl.OVLSolver(geo_file={path!r})\n"
        f"s.set_variable('alpha', {alpha!r}); s.set_variable('beta', 0.0)\n"
        "for c in s.get_control_names(): s.set_control_deflection(c, 0.0)\n"
        f"s.execute_run(tol={TOL!r})\n"
        "sys.stdout.flush()\n"
        "ctypes.CDLL(s.avl.__file__).dermats_(ctypes.byref(ctypes.c_int(6)))\n"
    )
    text = subprocess.run([sys.executable, "-c", code], cwd=os.path.dirname(out) or ".",
                          check=True, capture_output=True, text=True).stdout
    # The library prints a "mrftot: fileid = ..." trace before the listing.
    lines = text.splitlines()
    start = next(i for i, l in enumerate(lines) if l.strip() == "DERMATS")
    with open(out, "w") as fh:
        fh.write("\n".join(lines[start:]) + "\n")


def full_record(s, **case):
    rec = dict(case)
    rec["forces"] = forces(s)
    rec["stability_derivatives"] = stab_derivs(s)
    rec["body_axis_derivatives"] = body_axis_derivs(s)
    if s.get_control_names():
        rec["control_derivatives_per_deg"] = control_derivs(s)
        rec["deflections_deg"] = {k: f(v) for k, v in s.get_control_deflections().items()}
    rec["surfaces"] = surface_forces(s)
    return rec


def fd_checks(path, alpha, ctrl=None):
    """Finite-difference sanity checks of AVL's analytic derivatives (units)."""
    h = 0.01  # deg
    s = solver(path)
    run(s, alpha=alpha)
    ana = f(s.get_stab_derivs()["dCL/dalpha"])
    ana_cm = f(s.get_stab_derivs()["dCm/dalpha"])
    run(s, alpha=alpha + h)
    cp, mp = f(s.get_total_forces()["CL"]), f(s.get_total_forces()["Cm"])
    run(s, alpha=alpha - h)
    cm_, mm = f(s.get_total_forces()["CL"]), f(s.get_total_forces()["Cm"])
    out = {
        "alpha_deg": alpha,
        "CL_alpha_analytic_per_rad": ana,
        "CL_alpha_central_difference_per_rad": (cp - cm_) / (2 * math.radians(h)),
        "Cm_alpha_analytic_per_rad": ana_cm,
        "Cm_alpha_central_difference_per_rad": (mp - mm) / (2 * math.radians(h)),
    }
    if ctrl:
        s = solver(path)
        run(s, alpha=alpha, deflections={ctrl: 0.0})
        a = {k: f(v) for k, v in s.get_control_stab_derivs().items()}
        run(s, alpha=alpha, deflections={ctrl: h})
        cp, mp = f(s.get_total_forces()["CL"]), f(s.get_total_forces()["Cm"])
        run(s, alpha=alpha, deflections={ctrl: -h})
        cm_, mm = f(s.get_total_forces()["CL"]), f(s.get_total_forces()["Cm"])
        out[f"CL_d{ctrl}_analytic_per_deg"] = a[f"dCL/d{ctrl}"]
        out[f"CL_d{ctrl}_central_difference_per_deg"] = (cp - cm_) / (2 * h)
        out[f"Cm_d{ctrl}_analytic_per_deg"] = a[f"dCm/d{ctrl}"]
        out[f"Cm_d{ctrl}_central_difference_per_deg"] = (mp - mm) / (2 * h)
    return out


ISSUE12 = os.path.join(HERE, "issue12")

# file -> (alpha values in degrees, iYsym-symmetric: lateral numbers not compared)
ISSUE12_CASES = {
    "m01_afile.avl": (0.0, 4.0),
    "m02_nspan.avl": (0.0, 4.0),
    "m03_interp.avl": (0.0, 4.0),
    "m04_cdp.avl": (0.0, 4.0),
    "m05_spacing.avl": (0.0, 4.0),
    "m06_freetext.avl": (0.0, 4.0),
    "m07_component.avl": (0.0, 4.0),
    "m08_claf_le.avl": (0.0, 4.0),
    "m09_flags.avl": (0.0, 4.0),
    "m10_nowake.avl": (0.0, 4.0),
    "m11_cdcl.avl": (0.0, 4.0, 12.0),
    "a1_glider.avl": (0.0, 3.0),
    "a2_flying_wing.avl": (0.0, 3.0),
    "a3_canard.avl": (0.0, 3.0),
}


def strip_bodies(text):
    """The AVL text without its BODY blocks (BODY up to the next SURFACE or the end)."""
    out, skipping = [], False
    for line in text.splitlines():
        key = line.strip()[:4].upper()
        if key == "BODY":
            skipping = True
        elif key == "SURF":
            skipping = False
        if not skipping:
            out.append(line)
    return "\n".join(out) + "\n"


def issue12_record(path, alphas):
    rec = {"runs": []}
    for a in alphas:
        s = solver(path)
        run(s, alpha=a, mach=0.0)
        t = s.get_total_forces()
        d = s.get_stab_derivs()
        r = {
            "alpha_deg": a,
            "CL": f(t["CL"]),
            "CD": f(t["CD"]),
            "CDff": f(t["CDff"]),
            "CDv": f(t["CDv"]),
            "CY": f(t["CY"]),
            "Cl": f(t["Cl"]),
            "Cm": f(t["Cm"]),
            "Cn": f(t["Cn"]),
            "CL_alpha": f(d["dCL/dalpha"]),
            "Cm_alpha": f(d["dCm/dalpha"]),
            "x_np": f(d["neutral point"]),
        }
        if s.get_control_names():
            r["control_derivatives_per_deg"] = control_derivs(s)
        rec["runs"].append(r)
    rec["mesh"] = mesh_info(solver(path))
    return rec


def issue12():
    os.chdir(ISSUE12)
    out = {
        "provenance": {
            "generator": "crates/sailtrim-physics/tests/data/avl/generate_reference.py --issue12",
            "avl_version": f(solver(os.path.join(HERE, "rect_ar6.avl")).get_avl_fort_arr("CASE_R", "VERSION")),
            "optvl_version": md.version("optvl"),
            "numpy_version": np.__version__,
            "python_version": platform.python_version(),
            "date_utc": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ"),
            "exec_tol": TOL,
            "units": "angles deg; alpha derivatives per rad; control derivatives per deg; x_np in file units",
        },
        "cases": {},
    }
    for name, alphas in ISSUE12_CASES.items():
        text = open(name).read()
        rec = issue12_record(name, alphas)
        if any(l.strip()[:4].upper() == "BODY" for l in text.splitlines()):
            bare = "_without_body_" + name
            with open(bare, "w") as fh:
                fh.write(strip_bodies(text))
            try:
                rec["without_body"] = issue12_record(bare, alphas)
            finally:
                os.remove(bare)
        out["cases"][name] = rec
        print(name, rec["runs"][-1]["CL"])
    with open(os.path.join(ISSUE12, "reference.json"), "w") as fh:
        json.dump(out, fh, indent=1)
        fh.write("\n")
    print("wrote", os.path.join(ISSUE12, "reference.json"))


def main():
    if "--issue12" in sys.argv[1:]:
        return issue12()
    ref = {}
    s0 = solver(RECT)
    ref["provenance"] = {
        "generator": "crates/sailtrim-physics/tests/data/avl/generate_reference.py",
        "command": "python3 crates/sailtrim-physics/tests/data/avl/generate_reference.py",
        "avl_version": f(s0.get_avl_fort_arr("CASE_R", "VERSION")),
        "optvl_version": md.version("optvl"),
        "numpy_version": np.__version__,
        "python_version": platform.python_version(),
        "date_utc": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ"),
        "axes_defaults": {
            "LNASA_SA": bool(s0.get_avl_fort_arr("CASE_L", "LNASA_SA")),
            "LSA_RATES": bool(s0.get_avl_fort_arr("CASE_L", "LSA_RATES")),
            "LTRFORCE": bool(s0.get_avl_fort_arr("PLOT_L", "LTRFORCE")),
        },
        "exec_tol": TOL,
    }
    ref["units"] = {
        "angles_in_inputs": "deg",
        "alpha_beta_derivatives": "per rad",
        "rate_derivatives": "per unit p b/(2V), q c/(2V), r b/(2V) (stability axes)",
        "control_derivatives": "per deg of control deflection",
        "x_np": "same length unit as the .avl geometry (AVL x axis, aft positive)",
        "span_loading": "y, chord, c_cl in geometry length units; cl dimensionless",
    }

    # ---------------------------------------------------------------- rect_ar6
    rect = {
        "file": "rect_ar6.avl",
        "Sref": 6.0, "Cref": 1.0, "Bref": 6.0, "XYZref": [0.25, 0.0, 0.0],
        "lattice": "16 chordwise (Cspace 1.0) x 60 spanwise (Sspace 1.0), single surface y=-3..+3",
        "mesh": mesh_info(s0),
        "runs": [],
    }
    for a in (0.0, 5.0):
        s = solver(RECT)
        run(s, alpha=a, mach=0.0)
        rec = full_record(s, alpha_deg=a, beta_deg=0.0, mach=0.0)
        rec["trailing_leg_forces"] = trailing_leg_record(RECT, alpha_deg=a, mach=0.0)
        rect["runs"].append(rec)
    rect["mach_sweep"] = []
    for m in (0.0, 0.3, 0.5):
        s = solver(RECT)
        run(s, alpha=0.0, mach=m)
        rect["mach_sweep"].append({
            "mach": m, "alpha_deg": 0.0,
            "CL_alpha": f(s.get_stab_derivs()["dCL/dalpha"]),
            "Cm_alpha": f(s.get_stab_derivs()["dCm/dalpha"]),
            "x_np": f(s.get_stab_derivs()["neutral point"]),
        })
    rect["checks"] = fd_checks(RECT, 5.0)
    ref["rect_ar6"] = rect

    # ---------------------------------------------------------- sail_reference
    s = solver(SAIL)
    sail = {
        "file": "sail_reference.avl",
        "Sref": 10.4, "Cref": 1.3, "Bref": 8.0, "XYZref": [0.4, 0.0, 0.0],
        "lattice": "Wing 12 chordwise x 40 spanwise (cos/cos), Tail 8 x 16 (cos/cos)",
        "surfaces": s.get_surface_names(),
        "controls": s.get_control_names(),
        "mesh": mesh_info(s),
        "runs": [],
    }
    for a, de in ((0.0, 0.0), (4.0, 0.0), (8.0, 0.0), (4.0, 5.0)):
        s = solver(SAIL)
        run(s, alpha=a, mach=0.0, deflections={"elevator": de})
        rec = full_record(s, alpha_deg=a, beta_deg=0.0, mach=0.0, elevator_deg=de)
        rec["trailing_leg_forces"] = trailing_leg_record(SAIL, alpha_deg=a, mach=0.0, elevator_deg=de)
        sail["runs"].append(rec)
        if a == 4.0 and de == 0.0:
            sail["span_loading_wing_alpha4"] = strip_loading(s, "Wing")
            sail["span_loading_tail_alpha4"] = strip_loading(s, "Tail")

    s = solver(SAIL)
    run(s, alpha=4.0, mach=0.0, trim_cm_with="elevator")
    tf = forces(s)
    sail["trim_alpha4_Cm0"] = {
        "avl_command": "A A 4 ; D1 PM 0 ; X",
        "alpha_deg": f(s.get_variable("alpha")),
        "elevator_deg": f(s.get_control_deflection("elevator")),
        "CL": tf["CL"],
        "Cm": tf["Cm"],
        "CDi_trefftz": tf["CDi_trefftz"],
        "e": tf["e"],
        "stability_derivatives": stab_derivs(s),
    }
    sail["checks"] = fd_checks(SAIL, 4.0, ctrl="elevator")
    ref["sail_reference"] = sail

    write_st_file(SAIL, 4.0, ST_SAIL)

    with open(OUT, "w") as fh:
        json.dump(ref, fh, indent=1)
        fh.write("\n")
    print(f"wrote {OUT}")


if __name__ == "__main__":
    sys.exit(main())
