//! `sailtrim modes`: the modes of an analysis as a table a person reads —
//! one line per mode with its eigenvalue, period, time to half or double,
//! damping ratio and name, then its largest components.

use crate::wire::dynamics::Dynamics;
use crate::wire::response::AnalysisResponse;

fn or_dash(v: Option<f64>, decimals: usize) -> String {
    v.map_or("—".into(), |v| format!("{v:.decimals$}"))
}

/// The modes of `r` (an analysis with dynamics) as text.
pub fn table(r: &AnalysisResponse) -> String {
    let Some(d) = &r.dynamics else {
        return "no dynamics in this analysis".into();
    };
    let mut out = header(d, r);
    if let Some(f) = &d.failure {
        out.push_str(&format!("\nthe modes could not be computed: {f}\n"));
        return out;
    }
    out.push_str(&format!(
        "\n{:>3}  {:>11} {:>11}  {:>9}  {:>10}  {:>10}  {:>8}  {}\n",
        "#", "σ 1/s", "ω rad/s", "period s", "half s", "double s", "ζ", "mode"
    ));
    for m in &d.modes {
        let mark = if Some(m.index) == d.least_damped_mode {
            " ← least damped"
        } else if m.neutral {
            " (neutral)"
        } else {
            ""
        };
        out.push_str(&format!(
            "{:>3}  {:>11.4e} {:>11.4e}  {:>9}  {:>10}  {:>10}  {:>8.4}  {}{}\n",
            m.index,
            m.eigenvalue_per_s[0],
            m.eigenvalue_per_s[1],
            or_dash(m.period_s, 2),
            or_dash(m.time_to_half_s, 2),
            or_dash(m.time_to_double_s, 2),
            m.damping_ratio,
            m.name,
            mark
        ));
        let parts: Vec<String> = m
            .components
            .iter()
            .map(|c| {
                format!(
                    "{} {:.2} ∠{:.0}°",
                    c.state, c.relative_magnitude, c.phase_deg
                )
            })
            .collect();
        out.push_str(&format!("{:>5}{}\n", "", parts.join(", ")));
    }
    out
}

fn header(d: &Dynamics, r: &AnalysisResponse) -> String {
    let i = &d.inertia;
    let t = &i.inertia_kg_m2;
    let verdict = match d.dynamically_stable {
        Some(true) => "dynamically stable",
        Some(false) => "dynamically UNSTABLE",
        None => "dynamic stability unknown",
    };
    format!(
        "{verdict}; statically {} (static margin {:.4})\ninertia ({:?}{}): Ixx {:.4} Iyy {:.4} Izz {:.4} Ixy {:.4} Ixz {:.4} Iyz {:.4} kg·m², mass {:.3} kg{}",
        if r.stability.stable {
            "stable"
        } else {
            "unstable"
        },
        r.stability.static_margin,
        i.source,
        if i.estimated { ", estimated" } else { "" },
        t.ixx,
        t.iyy,
        t.izz,
        t.ixy,
        t.ixz,
        t.iyz,
        i.mass_kg,
        if d.cable_approximated {
            "\nthe cable enters as its quasi-static stiffness (its chord's stretch is a state)"
        } else {
            ""
        }
    )
}
