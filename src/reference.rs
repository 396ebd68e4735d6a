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
//! - profile drag cd0 = 0.012 (wing), 0.010 (tail): typical at Re ≈ 7e4.

use crate::wire::geometry::{GeometryDto, ParametricDto, PolarDto, TailDto, WingDto};
use crate::wire::vlm::{ConditionDto, VlmRequest};

/// The reference sail's geometry.
pub fn sail_geometry() -> GeometryDto {
    GeometryDto {
        parametric: Some(ParametricDto {
            wing: WingDto {
                span_m: 8.0,
                root_chord_m: 1.6,
                tip_chord_m: 1.0,
                quarter_chord_sweep_deg: 0.0,
                naca: Some("4412".into()),
                tip_twist_deg: 0.0,
                profile_polar: Some(PolarDto {
                    cd0: 0.012,
                    cd2: 0.0,
                }),
                chordwise_panels: 12,
                spanwise_panels: 40,
            },
            tail: Some(TailDto {
                span_m: 3.0,
                chord_m: 0.8,
                arm_m: 4.0,
                spanwise_center_m: Some(4.0),
                normal_offset_m: 0.0,
                elevator_chord_fraction: 0.35,
                naca: None,
                profile_polar: Some(PolarDto {
                    cd0: 0.010,
                    cd2: 0.0,
                }),
                chordwise_panels: 8,
                spanwise_panels: 16,
            }),
        }),
        ..GeometryDto::default()
    }
}

/// The reference sail in the VLM alone, at α = 4° with the elevator neutral.
pub fn vlm_request() -> VlmRequest {
    VlmRequest {
        geometry: sail_geometry(),
        condition: ConditionDto {
            alpha_deg: 4.0,
            controls_deg: [("elevator".to_string(), 0.0)].into_iter().collect(),
            ..ConditionDto::default()
        },
        trim: None,
    }
}
