//! The built-in reference design (physics.md §10): the default input of every
//! command. It is a choice made from the thesis's figures, not the thesis's
//! own design, which does not give sail area, span, tail or tether geometry.
//!
//! Where each number comes from:
//! - wing span 8 m, chords 1.6/1.0 m (10.4 m², AR ≈ 6.2): sized so that a
//!   50 kg sail has ≈ 4.8 kg/m², near the thesis's Helios-like 3.3 kg/m², and
//!   the chord Reynolds number at 20 km is ≈ 7e4 (the thesis's value);
//! - NACA 4412 camber: a common low-Reynolds cambered section (our choice);
//! - tail 3 m × 0.8 m, 4 m behind the wing root's leading edge, elevator on the
//!   aft 35 %: our choice, in proportion to the prototype's 2.4 m tail surface;
//! - profile drag cd0 = 0.012 (wing), 0.010 (tail): typical at Re ≈ 7e4;
//! - sail mass 50 kg: the thesis's heavier spanwise-CG case (its original
//!   design was ≈ 90 kg, its CG study used 10 and 50 kg);
//! - tether at the wing root (the upper end), 25 % of the root chord; centre
//!   of mass 60 % of the span below it at 30 % of the local chord (ballast
//!   near the lower end): our choice;
//! - CL_max 1.0 at Re ≈ 7e4 (thesis), elevator ±20° (our choice);
//! - balloon radius 50 m (volume 523 599 m³), drag coefficient 0.47, floating
//!   at 35 km with the sail hanging at zero lift; tether 15 km (thesis);
//! - wind 10 m/s at 20 km, 30 m/s at 35 km, from the west, linear between:
//!   the thesis's 20 m/s difference between 35 and 20 km;
//! - control CL = 0.8: below CL_max with a margin (our choice).

use crate::wire::geometry::{Geometry, Parametric, Polar, Tail, Wing};
use crate::wire::request::{
    AnalysisRequest, Balloon, Control, ControlMode, Sail, Tether, Wind, WindComponents, WindRow,
};
use crate::wire::vlm::{FlowCondition, VlmRequest};

/// The reference sail's geometry.
pub fn sail_geometry() -> Geometry {
    Geometry {
        parametric: Some(Parametric {
            wing: Wing {
                span_m: 8.0,
                root_chord_m: 1.6,
                tip_chord_m: 1.0,
                quarter_chord_sweep_deg: 0.0,
                naca: Some("4412".into()),
                tip_twist_deg: 0.0,
                profile_polar: Some(Polar {
                    cd0: 0.012,
                    cd2: 0.0,
                }),
                chordwise_panels: 12,
                spanwise_panels: 40,
            },
            tail: Some(Tail {
                span_m: 3.0,
                chord_m: 0.8,
                arm_m: 4.0,
                spanwise_center_m: Some(4.0),
                normal_offset_m: 0.0,
                elevator_chord_fraction: 0.35,
                naca: None,
                profile_polar: Some(Polar {
                    cd0: 0.010,
                    cd2: 0.0,
                }),
                chordwise_panels: 8,
                spanwise_panels: 16,
            }),
        }),
        ..Geometry::default()
    }
}

/// The reference sail in the VLM alone, at α = 4° with the elevator neutral.
pub fn vlm_request() -> VlmRequest {
    VlmRequest {
        geometry: sail_geometry(),
        condition: FlowCondition {
            alpha_deg: 4.0,
            controls_deg: [("elevator".to_string(), 0.0)].into_iter().collect(),
            ..FlowCondition::default()
        },
        trim: None,
    }
}

/// Span, chords and the wing's leading edge at a spanwise station of the
/// reference wing, for the centre of mass.
fn reference_center_of_mass_m() -> [f64; 3] {
    let (span, root, tip) = (8.0, 1.6, 1.0);
    let y = 0.6 * span;
    let chord = root + (tip - root) * y / span;
    // Straight quarter-chord line at x = 0.25·root.
    let leading_edge = 0.25 * root - 0.25 * chord;
    [leading_edge + 0.3 * chord, y, 0.0]
}

/// The reference design as an analysis request.
pub fn analysis_request() -> AnalysisRequest {
    AnalysisRequest {
        sail: Sail {
            mass_kg: 50.0,
            center_of_mass_m: reference_center_of_mass_m(),
            tether_point_m: [0.25 * 1.6, 0.0, 0.0],
            geometry: Some(sail_geometry()),
            cl_max: 1.0,
            section_cl_max: 1.2,
            elevator_limit_deg: 20.0,
            elevator_control: "elevator".into(),
            controls_deg: Default::default(),
        },
        balloon: Balloon {
            mass_kg: None,
            float_altitude_m: Some(35_000.0),
            volume_m3: None,
            radius_m: Some(50.0),
            drag_coefficient: 0.47,
        },
        tether: Tether {
            length_m: 15_000.0,
            linear_density_kg_m: 0.0,
            diameter_m: 0.0,
            normal_drag_coefficient: sailtrim_physics::tether::Cable::DEFAULT_NORMAL_DRAG,
            tangential_drag_coefficient: sailtrim_physics::tether::Cable::DEFAULT_TANGENTIAL_DRAG,
            steps: sailtrim_physics::tether::Cable::DEFAULT_STEPS,
            compare_massless: false,
        },
        wind: Wind {
            // The linear shear of 10 m/s at 20 km to 30 m/s at 35 km, continued
            // a kilometre beyond both so that the equilibrium stays inside the table.
            profile: [19_000.0, 20_000.0, 35_000.0, 36_000.0]
                .into_iter()
                .map(|h| {
                    WindRow::Components(WindComponents {
                        altitude_m: h,
                        east_mps: 10.0 + 20.0 * (h - 20_000.0) / 15_000.0,
                        north_mps: 0.0,
                    })
                })
                .collect(),
        },
        control: Control {
            mode: ControlMode::Cl,
            value: Some(0.8),
            variable: None,
        },
        aero_model: None,
        constants: None,
        solver: None,
    }
}

/// The reference design swept over its lift coefficient for two sail
/// masses: the example of `POST /v1/sweep`.
pub fn sweep_request() -> crate::wire::sweep::SweepRequest {
    use serde_json::json;
    crate::wire::sweep::SweepRequest {
        base: serde_json::to_value(analysis_request()).unwrap_or_default(),
        candidates: Vec::new(),
        grid: vec![
            crate::wire::sweep::GridAxis {
                pointer: "/sail/mass_kg".into(),
                values: vec![json!(10.0), json!(50.0)],
            },
            crate::wire::sweep::GridAxis {
                pointer: "/control/value".into(),
                values: vec![json!(0.2), json!(0.4), json!(0.6), json!(0.8), json!(1.0)],
            },
        ],
        output: crate::wire::sweep::SweepOutput::Summary,
        estimate: false,
    }
}
