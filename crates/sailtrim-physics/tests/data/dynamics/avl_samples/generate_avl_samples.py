#!/usr/bin/env python3
"""AVL 3.52 free-flight eigenmodes of AVL's own sample aircraft, for tests/dynamics.rs.

AVL is run through PyPI `optvl` (f2py wrapper of Drela & Youngren's AVL 3.52,
double precision). Usage, from a directory other than /tmp:

    pip install optvl==2.5.0 numpy==2.4.6
    python3 crates/sailtrim-physics/tests/data/dynamics/avl_samples/generate_avl_samples.py

For each sample (`NAME.avl` + `NAME.mass`, as distributed with AVL 3.52) it
trims level flight at the airspeed of run case 1 of `NAME.run`: alpha from
CL = W/(qS), the elevator from Cm = 0 about the CG, the elevation angle set to
alpha (AVL's eigenmode analysis takes gravity's direction from it), AVL's
apparent mass off (AMASS = AINER = 0: the sailtrim model has none), LTRFORCE
off (optvl's default), and runs AVL's eigenmode analysis (MODE -> N). It does
so twice: with the header CDp of the file and with CDp = 0. It writes
`avl_samples.json` next to itself. The `.eig` files next to it are AVL's
distributed outputs (with its defaults: apparent mass on, the .run file's own
trims), kept for provenance only.
"""

import datetime
import importlib.metadata as md
import json
import os
import platform
import re
import sys

import numpy as np
import optvl

HERE = os.path.dirname(os.path.abspath(__file__))
SAMPLES = ["bd", "bd2", "supergee", "supra0", "plane"]
TOL = 1e-12


def f(x):
    return float(np.asarray(x).reshape(()))


def run_case_1_velocity(name):
    with open(os.path.join(HERE, name + ".run")) as fh:
        text = fh.read()
    return float(re.search(r"velocity\s*=\s*([-+0-9.Ee]+)", text).group(1))


def mass_file_lunit(name):
    """The number of the mass file's `Lunit` line (file lengths per named unit)."""
    with open(os.path.join(HERE, name + ".mass")) as fh:
        text = fh.read()
    return float(re.search(r"^\s*Lunit\s*=\s*([-+0-9.Ee]+)", text, re.M).group(1))


def case(name, velocity, zero_cdp):
    s = optvl.OVLSolver(
        geo_file=os.path.join(HERE, name + ".avl"),
        mass_file=os.path.join(HERE, name + ".mass"),
    )
    s.set_avl_fort_arr("MASS_R", "AMASS", np.zeros((3, 3)))
    s.set_avl_fort_arr("MASS_R", "AINER", np.zeros((3, 3)))
    s.set_avl_fort_arr("PLOT_L", "LTRFORCE", False)
    cdp_file = f(s.get_parameter("CD0"))
    if zero_cdp:
        s.set_parameter("CD0", 0.0)
    mass = f(s.get_parameter("mass"))
    g = f(s.get_parameter("grav.acc."))
    rho = f(s.get_parameter("density"))
    ref = s.get_reference_data()
    # AVL's dimensional results are in the mass file's unit names: Sref in
    # file lengths times Lunit.
    unitl = mass_file_lunit(name)
    sref = f(ref["Sref"]) * unitl**2
    cl = mass * g / (0.5 * rho * velocity**2 * sref)
    s.set_parameter("velocity", velocity)
    s.set_trim_condition("velocity", velocity)
    s.set_trim_condition("CL", cl)
    s.set_constraint("alpha", "CL", cl)
    s.set_constraint("elevator", "Cm", 0.0)
    s.execute_run(tol=TOL)
    forces = s.get_total_forces()
    alpha_deg = f(s.get_variable("alpha"))
    s.set_parameter("elevation", alpha_deg)
    s.execute_eigen_mode_calc()
    ev = s.get_eigenvalues()
    return {
        "cdp_of_file": cdp_file,
        "cdp": 0.0 if zero_cdp else cdp_file,
        "unitl": unitl,
        "velocity": velocity,
        "density": rho,
        "gravity": g,
        "mass": mass,
        "inertia_parval": {k: f(s.get_parameter(k)) for k in ["Ixx", "Iyy", "Izz", "Ixy", "Iyz", "Izx"]},
        "cg_file_units": [f(s.get_parameter(k)) for k in ["X cg", "Y cg", "Z cg"]],
        "CL": f(forces["CL"]),
        "CD": f(forces["CD"]),
        "alpha_deg": alpha_deg,
        "elevator_deg": f(s.get_control_deflection("elevator")),
        "eigenvalues_per_s": [[float(z.real), float(z.imag)] for z in ev if abs(z) > 0.0],
    }


def main():
    # AVL opens BFIL/AFILE files relative to the working directory.
    os.chdir(HERE)
    out = {
        "provenance": {
            "generator": "crates/sailtrim-physics/tests/data/dynamics/avl_samples/generate_avl_samples.py",
            "avl_version": 3.52,
            "optvl_version": md.version("optvl"),
            "numpy_version": np.__version__,
            "python_version": platform.python_version(),
            "date_utc": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ"),
            "exec_tol": TOL,
            "units": "AVL's: the mass file's unit names (SI for bd, bd2, supergee, supra0; ft, slug, s for plane)",
        },
        "samples": {},
    }
    for name in SAMPLES:
        v = run_case_1_velocity(name)
        out["samples"][name] = {
            "with_cdp": case(name, v, zero_cdp=False),
            "cdp_zero": case(name, v, zero_cdp=True),
        }
        for k, c in out["samples"][name].items():
            print(name, k, c["alpha_deg"], c["elevator_deg"], c["cdp"])
            for e in c["eigenvalues_per_s"]:
                print("   ", e)
    path = os.path.join(HERE, "avl_samples.json")
    with open(path, "w") as fh:
        json.dump(out, fh, indent=1)
        fh.write("\n")
    print(f"wrote {path}")


if __name__ == "__main__":
    sys.exit(main())
