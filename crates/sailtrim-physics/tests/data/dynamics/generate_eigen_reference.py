#!/usr/bin/env python3
"""AVL 3.52 eigenmodes of the free-flight glider, for tests/dynamics.rs.

AVL is run through PyPI `optvl` (Python/f2py wrapper of Drela & Youngren's
AVL, double precision). Usage, from any directory other than /tmp (optvl
copies its library into a temporary package that the working directory must
not shadow):

    pip install optvl==2.5.0 numpy==2.4.6
    python3 crates/sailtrim-physics/tests/data/dynamics/generate_eigen_reference.py

It reads `glider.avl` and `glider.mass` next to this script and (re)writes
`eigen_reference.json` next to it. See README.md for what each case is.
"""

import datetime
import importlib.metadata as md
import json
import os
import platform
import sys

import numpy as np
import optvl

HERE = os.path.dirname(os.path.abspath(__file__))
GEO = os.path.join(HERE, "glider.avl")
MASS = os.path.join(HERE, "glider.mass")
OUT = os.path.join(HERE, "eigen_reference.json")

VELOCITY = 30.0  # m/s
TOL = 1e-12


def f(x):
    return float(np.asarray(x).reshape(()))


def case(apparent_mass, trailing_legs):
    """Level flight at VELOCITY, alpha from CL = W/(qS), elevator from Cm = 0, then AVL's eigenmodes."""
    s = optvl.OVLSolver(geo_file=GEO, mass_file=MASS)
    if not apparent_mass:
        # AVL adds the strips' apparent mass (APPGET) to the rigid body's; the
        # sailtrim model neglects it, so the reference can turn it off.
        s.set_avl_fort_arr("MASS_R", "AMASS", np.zeros((3, 3)))
        s.set_avl_fort_arr("MASS_R", "AINER", np.zeros((3, 3)))
    s.set_avl_fort_arr("PLOT_L", "LTRFORCE", bool(trailing_legs))
    mass = f(s.get_parameter("mass"))
    g = f(s.get_parameter("grav.acc."))
    rho = f(s.get_parameter("density"))
    ref = s.get_reference_data()
    sref = f(ref["Sref"])
    cl = mass * g / (0.5 * rho * VELOCITY**2 * sref)
    s.set_parameter("velocity", VELOCITY)
    s.set_trim_condition("velocity", VELOCITY)
    s.set_trim_condition("CL", cl)
    s.set_constraint("alpha", "CL", cl)
    s.set_constraint("elevator", "Cm", 0.0)
    s.execute_run(tol=TOL)
    forces = s.get_total_forces()
    alpha_deg = f(s.get_variable("alpha"))
    # Level flight: the body's elevation angle equals alpha. AVL's eigenmode
    # analysis takes the gravity direction from the run case's elevation
    # parameter, which the CL trim leaves at 0 (a 4-degree descent).
    s.set_parameter("elevation", alpha_deg)
    s.execute_eigen_mode_calc()
    ev = s.get_eigenvalues()
    vecs = s.get_eigenvectors()
    a_sys = s.get_system_matrix()
    return {
        "apparent_mass": apparent_mass,
        "trailing_leg_forces": bool(trailing_legs),
        "LTRFORCE_after_run": bool(s.get_avl_fort_arr("PLOT_L", "LTRFORCE")),
        "AMASS_m3": np.asarray(s.get_avl_fort_arr("MASS_R", "AMASS")).tolist(),
        "AINER_m5": np.asarray(s.get_avl_fort_arr("MASS_R", "AINER")).tolist(),
        "velocity_mps": VELOCITY,
        "density_kg_m3": rho,
        "gravity_mps2": g,
        "mass_kg": mass,
        "inertia_avl_parval": {k: f(s.get_parameter(k)) for k in ["Ixx", "Iyy", "Izz", "Ixy", "Iyz", "Izx"]},
        "cg_m": [f(s.get_parameter(k)) for k in ["X cg", "Y cg", "Z cg"]],
        "CL": f(forces["CL"]),
        "CD": f(forces["CD"]),
        "CDff": f(forces["CDff"]),
        "Cm": f(forces["Cm"]),
        "alpha_deg": alpha_deg,
        "elevation_deg": f(s.get_parameter("elevation")),
        "elevator_deg": f(s.get_control_deflection("elevator")),
        "eigenvalues_per_s": [[float(z.real), float(z.imag)] for z in ev],
        "eigenvectors": [[[float(z.real), float(z.imag)] for z in v] for v in vecs],
        "eigenvector_states": ["u", "w", "q", "theta", "v", "p", "r", "phi", "x", "y", "z", "psi"],
        "system_matrix": np.asarray(a_sys)[:12, :12].tolist(),
    }


def main():
    ref = {
        "provenance": {
            "generator": "crates/sailtrim-physics/tests/data/dynamics/generate_eigen_reference.py",
            "avl_version": 3.52,
            "optvl_version": md.version("optvl"),
            "numpy_version": np.__version__,
            "python_version": platform.python_version(),
            "date_utc": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ"),
            "exec_tol": TOL,
            "inputs": ["glider.avl", "glider.mass"],
        },
        "cases": {
            "rigid_body": case(apparent_mass=False, trailing_legs=False),
            "rigid_body_trailing_legs": case(apparent_mass=False, trailing_legs=True),
            "avl_default_with_apparent_mass": case(apparent_mass=True, trailing_legs=False),
        },
    }
    with open(OUT, "w") as fh:
        json.dump(ref, fh, indent=1)
        fh.write("\n")
    for name, c in ref["cases"].items():
        print(name, c["alpha_deg"], c["elevator_deg"], c["LTRFORCE_after_run"])
        for e in c["eigenvalues_per_s"]:
            print("   ", e)
    print(f"wrote {OUT}")


if __name__ == "__main__":
    sys.exit(main())
