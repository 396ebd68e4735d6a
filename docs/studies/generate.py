#!/usr/bin/env python3
"""Writes the study files of docs/studies/ from the reference design.

Usage: cargo run --release -- example | python3 docs/studies/generate.py docs/studies

Each study is a sweep request (the body of POST /v1/sweep) with a title and
its plots; `sailtrim studies` runs them and writes their CSV and SVG files.
The thesis's chapter 5 settings: a 20 m/s wind difference between 35 and
20 km (the reference wind, 10 -> 30 m/s) and lift coefficients up to
CL_max = 1.0. Geometry follows the reference design (physics.md section 10):
straight quarter-chord line, taper 1.0/1.6, tether at 25 % of the root
chord, centre of mass 60 % of the span out at 30 % of the local chord.
"""
import copy
import json
import math
import sys

ROOT, TIP, SPAN = 1.6, 1.0, 8.0
TAPER = TIP / ROOT
AREA = SPAN * (ROOT + TIP) / 2  # 10.4 m^2
CLS = [round(0.1 + 0.05 * i, 2) for i in range(19)]  # 0.10 ... 1.00


def chord_at(root, tip, span, y):
    return root + (tip - root) * y / span


def cm_point(root, tip, span, fraction):
    """Centre of mass at `fraction` of the span, 30 % of the local chord."""
    y = fraction * span
    c = chord_at(root, tip, span, y)
    x_le = 0.25 * (root - c)  # straight quarter-chord line
    return [round(x_le + 0.3 * c, 6), round(y, 6), 0.0]


def planform(area, aspect_ratio):
    span = math.sqrt(aspect_ratio * area)
    root = 2 * area / (span * (1 + TAPER))
    return span, root, TAPER * root


def planform_set(span, root, tip, cm_fraction=0.6):
    w = "/sail/geometry/parametric/wing"
    return {
        f"{w}/span_m": round(span, 6),
        f"{w}/root_chord_m": round(root, 6),
        f"{w}/tip_chord_m": round(tip, 6),
        "/sail/geometry/parametric/tail/spanwise_center_m": round(span / 2, 6),
        "/sail/center_of_mass_m": cm_point(root, tip, span, cm_fraction),
        "/sail/tether_point_m": [round(0.25 * root, 6), 0.0, 0.0],
    }


def study(base, title, description, sweep, plots):
    s = {"base": base, "output": "summary", "estimate": True}
    s.update(sweep)
    return {"title": title, "description": description, "sweep": s, "plots": plots}


def plot(name, title, x, y, x_label, y_label, **extra):
    p = {"name": name, "title": title, "x": x, "y": y, "x_label": x_label, "y_label": y_label}
    p.update(extra)
    return p


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "docs/studies"
    base = json.load(sys.stdin)
    studies = {}

    ars = [3.0, 4.5, 6.0, 8.0, 10.0, 12.0]
    studies["aspect-ratio"] = study(
        base,
        "Aspect ratio at fixed area (10.4 m², 50 kg)",
        "The reference planform stretched to aspect ratios 3-12 at its own area and taper, "
        "swept over CL 0.1-1.0. A wing of low aspect ratio sheds more downwash: it needs a "
        "larger angle of attack, and pays more induced drag, for the same drift.",
        {
            "candidates": [
                {"label": f"AR {ar:g}", "set": planform_set(*planform(AREA, ar))} for ar in ars
            ],
            "grid": [{"pointer": "/control/value", "values": CLS}],
        },
        [
            plot("alpha", "Angle of attack needed for a drift", "cross_wind_drift_mps", "alpha_deg",
                 "cross-wind drift, m/s", "angle of attack, deg"),
            plot("drift", "Drift against lift coefficient", "CL",
                 "cross_wind_drift_mps", "CL", "cross-wind drift, m/s"),
        ],
    )

    tethers = [0.0, 0.2, 0.4, 0.6, 0.8]
    studies["tether-location"] = study(
        base,
        "Tether chordwise location (reference sail)",
        "The tether attachment moved along the root chord from the leading edge to mid-chord "
        "(0-50 %), swept over CL 0.1-1.0. The elevator trims the sail about a different "
        "point; the drift barely changes except at high CL.",
        {
            "grid": [
                {"pointer": "/sail/tether_point_m/0", "values": tethers},
                {"pointer": "/control/value", "values": CLS},
            ]
        },
        [
            plot("elevator", "Trim elevator", "CL", "elevator_deg", "CL", "elevator, deg",
                 series="/sail/tether_point_m/0", series_label="tether at x = {} m"),
            plot("drift", "Drift", "CL", "cross_wind_drift_mps", "CL", "cross-wind drift, m/s",
                 series="/sail/tether_point_m/0", series_label="tether at x = {} m"),
        ],
    )

    areas = [5.0, 7.5, 10.4, 15.0, 20.0]
    masses = [10.0, 20.0, 40.0, 60.0, 90.0]
    candidates = []
    for m in masses:
        for a in areas:
            s = planform_set(*[v * math.sqrt(a / AREA) for v in (SPAN, ROOT, TIP)])
            s["/sail/mass_kg"] = m
            candidates.append({"label": f"{m:g} kg", "set": s})
    for a in areas:
        s = planform_set(*[v * math.sqrt(a / AREA) for v in (SPAN, ROOT, TIP)])
        s["/sail/mass_kg"] = round(3.3 * a, 6)
        candidates.append({"label": "Helios-like 3.3 kg/m²", "set": s})
    best = copy.deepcopy(base)
    best["control"] = {"mode": "max_cross_wind_drift", "variable": "cl"}
    studies["mass-area"] = study(
        best,
        "Sail mass and wing area, at the best control setting",
        "Corners of sail mass 10-90 kg and wing area 5-20 m² (the reference planform scaled), "
        "and the Helios-like mass-to-area ratio of 3.3 kg/m², each at the CL that maximizes the "
        "cross-wind drift within CL_max, section cl_max, the elevator limit and a taut tether.",
        {"candidates": candidates},
        [
            plot("drift-area", "Best drift against wing area", "reference_area_m2",
                 "cross_wind_drift_mps", "wing area, m²", "best cross-wind drift, m/s"),
            plot("drift-mass", "Best drift against sail mass", "/sail/mass_kg",
                 "cross_wind_drift_mps", "sail mass, kg", "best cross-wind drift, m/s",
                 series="reference_area_m2", series_label="S = {} m²"),
        ],
    )

    fractions = [0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0]
    studies["spanwise-cm"] = study(
        base,
        "Spanwise centre of mass, 10 kg and 50 kg sails (CL 0.8)",
        "The centre of mass moved from 20 % to 100 % of the span below the tether point (at 30 % "
        "of the local chord), for a 10 kg and a 50 kg sail at CL 0.8. A longer mass arm rights "
        "the sail against the roll its lift causes.",
        {
            "candidates": [{"label": f"{m:g} kg", "set": {"/sail/mass_kg": m}} for m in (10.0, 50.0)],
            "grid": [
                {"pointer": "/sail/center_of_mass_m",
                 "values": [cm_point(ROOT, TIP, SPAN, f) for f in fractions]},
            ],
        },
        [
            plot("drift", "Drift against the centre of mass's spanwise position", "mass_arm_m",
                 "cross_wind_drift_mps", "spanwise distance of the centre of mass from the tether, m",
                 "cross-wind drift, m/s",
                 y_reference="closed_form_max_drift_mps", y_reference_label="closed-form maximum"),
            plot("margin", "Static margin", "mass_arm_m", "static_margin",
                 "spanwise distance of the centre of mass from the tether, m",
                 "static margin, chords"),
        ],
    )

    dynamic = copy.deepcopy(base)
    dynamic["dynamics"] = True
    dyn = study(
        dynamic,
        "Dynamic against static stability: tether chordwise position and spanwise centre of mass (CL 0.8)",
        "The tether attachment moved along the root chord (0-50 %) and the centre of mass from "
        "20 % to 100 % of the span (at 30 % of the local chord), for the 50 kg reference sail at "
        "CL 0.8 with its planform-estimated inertia. Each point has the static margin and the "
        "damping ratio of its least-damped mode (issue 13): where the two disagree, the static "
        "margin alone misjudges the design.",
        {
            "grid": [
                {"pointer": "/sail/tether_point_m/0", "values": tethers},
                {"pointer": "/sail/center_of_mass_m",
                 "values": [cm_point(ROOT, TIP, SPAN, f) for f in fractions]},
            ]
        },
        [
            plot("damping", "Least damping ratio", "mass_arm_m", "least_damping_ratio",
                 "spanwise distance of the centre of mass from the tether, m",
                 "damping ratio of the least-damped mode",
                 series="/sail/tether_point_m/0", series_label="tether at x = {} m"),
            plot("margin", "Static margin", "mass_arm_m", "static_margin",
                 "spanwise distance of the centre of mass from the tether, m",
                 "static margin, chords",
                 series="/sail/tether_point_m/0", series_label="tether at x = {} m"),
            plot("map", "Least damping ratio against static margin", "static_margin",
                 "least_damping_ratio", "static margin, chords",
                 "damping ratio of the least-damped mode",
                 series="/sail/tether_point_m/0", series_label="tether at x = {} m"),
        ],
    )
    dyn["sweep"]["estimate"] = False
    studies["dynamic-stability"] = dyn

    for name, s in studies.items():
        with open(f"{out}/{name}.json", "w", encoding="utf-8") as f:
            json.dump(s, f, indent=1, ensure_ascii=False)
            f.write("\n")
        print(f"wrote {out}/{name}.json")


if __name__ == "__main__":
    main()
