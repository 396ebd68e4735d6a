//! The built-in reference design (physics.md §10) as requests: the default
//! input of every command and the examples of the API. The design itself is
//! `sailtrim_physics::reference` (where each number comes from is said
//! there); this writes it in the wire's form (degrees, names, optional
//! fields), so the two cannot drift apart (a test here checks that the
//! request converts to the physics crate's reference problem).

use sailtrim_physics::reference as design;

use crate::wire::geometry::{Geometry, Parametric, Polar, Tail, Wing};
use crate::wire::request::{
    AnalysisRequest, Balloon, Control, ControlMode, Sail, Tether, Wind, WindComponents, WindRow,
};
use crate::wire::vlm::{FlowCondition, VlmRequest};

/// The reference sail's geometry.
pub fn sail_geometry() -> Geometry {
    let sail = design::sail();
    let (w, polar) = (
        &sail.wing,
        |p: Option<sailtrim_physics::geometry::ProfilePolar>| {
            p.map(|p| Polar {
                cd0: p.cd0,
                cd2: p.cd2,
            })
        },
    );
    Geometry {
        parametric: Some(Parametric {
            wing: Wing {
                span_m: w.span_m,
                root_chord_m: w.root_chord_m,
                tip_chord_m: w.tip_chord_m,
                quarter_chord_sweep_deg: w.quarter_chord_sweep_rad.to_degrees(),
                naca: Some(design::WING_NACA.into()),
                tip_twist_deg: w.tip_twist_rad.to_degrees(),
                profile_polar: polar(w.profile_polar),
                chordwise_panels: w.chordwise_panels,
                spanwise_panels: w.spanwise_panels,
            },
            // The tail is flat (no NACA designation).
            tail: sail.tail.as_ref().map(|t| Tail {
                span_m: t.span_m,
                chord_m: t.chord_m,
                arm_m: t.arm_m,
                spanwise_center_m: Some(t.spanwise_center_m),
                normal_offset_m: t.normal_offset_m,
                elevator_chord_fraction: t.elevator_chord_fraction,
                naca: None,
                profile_polar: polar(t.profile_polar),
                chordwise_panels: t.chordwise_panels,
                spanwise_panels: t.spanwise_panels,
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
        trailing_leg_forces: false,
    }
}

/// The reference design as an analysis request.
pub fn analysis_request() -> AnalysisRequest {
    AnalysisRequest {
        sail: Sail {
            mass_kg: design::SAIL_MASS_KG,
            center_of_mass_m: design::center_of_mass_m().into(),
            tether_point_m: design::tether_point_m().into(),
            geometry: Some(sail_geometry()),
            cl_max: design::CL_MAX,
            section_cl_max: design::SECTION_CL_MAX,
            elevator_limit_deg: design::ELEVATOR_LIMIT_DEG,
            elevator_control: design::ELEVATOR_CONTROL.into(),
            controls_deg: Default::default(),
            inertia_kg_m2: None,
            mass_avl: None,
        },
        balloon: Balloon {
            mass_kg: None,
            float_altitude_m: Some(design::FLOAT_ALTITUDE_M),
            volume_m3: None,
            radius_m: Some(design::BALLOON_RADIUS_M),
            drag_coefficient: design::BALLOON_DRAG_COEFFICIENT,
        },
        tether: Tether {
            length_m: design::TETHER_LENGTH_M,
            linear_density_kg_m: 0.0,
            diameter_m: 0.0,
            normal_drag_coefficient: sailtrim_physics::tether::Cable::DEFAULT_NORMAL_DRAG,
            tangential_drag_coefficient: sailtrim_physics::tether::Cable::DEFAULT_TANGENTIAL_DRAG,
            steps: sailtrim_physics::tether::Cable::DEFAULT_STEPS,
            compare_massless: false,
        },
        wind: Wind {
            profile: design::wind_rows()
                .into_iter()
                .map(|r| {
                    WindRow::Components(WindComponents {
                        altitude_m: r.altitude_m,
                        east_mps: r.east_mps,
                        north_mps: r.north_mps,
                    })
                })
                .collect(),
            sounding: None,
            beyond_data: Default::default(),
        },
        control: Control {
            mode: ControlMode::Cl,
            value: Some(design::CONTROL_CL),
            variable: None,
        },
        aero_model: None,
        constants: None,
        solver: None,
        dynamics: false,
    }
}

/// The reference design's motion from 0.1° along its first (least stable) mode:
/// the example of `POST /v1/simulate`.
pub fn simulate_request() -> crate::wire::dynamics::SimulateRequest {
    crate::wire::dynamics::SimulateRequest {
        analysis: analysis_request(),
        perturbation: Some(crate::wire::dynamics::PerturbationSpec {
            mode: Some(0),
            amplitude_deg: Some(0.1),
            states: Default::default(),
        }),
        gust: Vec::new(),
        duration_s: 20.0,
        time_step_s: 0.01,
        output_interval_s: 0.5,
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::wire::convert::AnalysisLimits;
    use sailtrim_physics::analysis::analyze;
    use sailtrim_physics::equilibrium::ControlMode as Mode;
    use sailtrim_physics::equilibrium::SailAero;

    /// The request is the physics crate's reference design, not a copy of
    /// it: converted, it is the same problem, and analysed, the same answer.
    #[test]
    fn the_example_request_converts_to_the_physics_reference_problem() {
        let limits = AnalysisLimits::default();
        let converted = crate::run::convert(
            &analysis_request(),
            &crate::run::Run::new(&limits, sailtrim_physics::Budget::unlimited()),
        )
        .expect("valid");
        let ours = &converted.problem;
        let theirs = design::problem(Mode::LiftCoefficient(design::CONTROL_CL)).expect("builds");
        assert_eq!(ours.sail, theirs.sail);
        assert_eq!(ours.balloon, theirs.balloon);
        assert_eq!(ours.tether_length_m, theirs.tether_length_m);
        assert_eq!(ours.wind.rows(), theirs.wind.rows());
        assert_eq!(ours.control, theirs.control);
        let (SailAero::Lattice(a), SailAero::Lattice(b)) = (&ours.aero, &theirs.aero) else {
            panic!("both are lattices");
        };
        assert_eq!(
            a.system.lattice().panels.len(),
            b.system.lattice().panels.len()
        );
        assert_eq!(a.center_of_mass_m, b.center_of_mass_m);
        let (x, y) = (
            analyze(ours, &converted.options).expect("converges"),
            analyze(&theirs, &converted.options).expect("converges"),
        );
        let (s, t) = (&x.equilibrium.state, &y.equilibrium.state);
        assert_eq!(s.theta_rad, t.theta_rad);
        assert_eq!(s.elevator_rad, t.elevator_rad);
        assert_eq!(s.tension_on_balloon_n, t.tension_on_balloon_n);
    }
}
