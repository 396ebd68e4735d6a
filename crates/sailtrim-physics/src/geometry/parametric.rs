//! The parametric sail: a wing and an optional tail described by a handful of
//! numbers, expanded into [`Surface`]s.
//!
//! Layout in geometry axes: the wing runs from its root at y = 0 (the tether
//! end, which hangs uppermost) to its tip at y = span; its root leading edge is
//! the origin. The tail is a second surface in the plane z = `normal_offset_m`,
//! its leading edge `arm_m` behind the wing root's leading edge, centred
//! spanwise on `spanwise_center_m`, with an elevator on its aft part.

use super::{
    Camber, Geometry, GeometryError, Location, ProfilePolar, Reference, Section, SectionControl,
    Spacing, Surface,
};
use crate::vector::Vec3;

/// Name of the tail's control in a parametric sail.
pub const ELEVATOR: &str = "elevator";

/// Wing planform.
#[derive(Debug, Clone, PartialEq)]
pub struct WingParams {
    pub span_m: f64,
    pub root_chord_m: f64,
    pub tip_chord_m: f64,
    /// Sweep of the quarter-chord line, radians, positive tip aft.
    pub quarter_chord_sweep_rad: f64,
    pub camber: Camber,
    /// Incidence of the tip relative to the root, radians (washout negative).
    pub tip_twist_rad: f64,
    pub profile_polar: Option<ProfilePolar>,
    pub chordwise_panels: usize,
    pub spanwise_panels: usize,
}

/// Tail planform (a rectangle) and its elevator.
#[derive(Debug, Clone, PartialEq)]
pub struct TailParams {
    pub span_m: f64,
    pub chord_m: f64,
    /// Distance from the wing root's leading edge to the tail's leading edge, along x, m.
    pub arm_m: f64,
    /// Spanwise position of the tail's centre, m from the wing root.
    pub spanwise_center_m: f64,
    /// Offset of the tail plane along the wing normal (z), m.
    pub normal_offset_m: f64,
    /// Elevator chord as a fraction of the tail chord (0 < f < 1).
    pub elevator_chord_fraction: f64,
    pub camber: Camber,
    pub profile_polar: Option<ProfilePolar>,
    pub chordwise_panels: usize,
    pub spanwise_panels: usize,
}

/// A wing and an optional tail.
#[derive(Debug, Clone, PartialEq)]
pub struct ParametricSail {
    pub wing: WingParams,
    pub tail: Option<TailParams>,
}

fn at(field: &'static str) -> Location {
    Location {
        field,
        ..Location::default()
    }
}

fn check_positive(v: f64, field: &'static str) -> Result<(), GeometryError> {
    check_finite(v, field)?;
    crate::check::positive(v)
        .map(|_| ())
        .map_err(|_| GeometryError::NotPositive {
            at: at(field),
            value: v,
        })
}

fn check_finite(v: f64, field: &'static str) -> Result<(), GeometryError> {
    crate::check::finite(v)
        .map(|_| ())
        .map_err(|_| GeometryError::NotFinite { at: at(field) })
}

impl WingParams {
    /// Wing area, m².
    pub fn area_m2(&self) -> f64 {
        0.5 * (self.root_chord_m + self.tip_chord_m) * self.span_m
    }

    /// Mean aerodynamic chord of the trapezoid, m.
    pub fn mean_aerodynamic_chord_m(&self) -> f64 {
        let l = self.tip_chord_m / self.root_chord_m;
        2.0 / 3.0 * self.root_chord_m * (1.0 + l + l * l) / (1.0 + l)
    }

    /// Leading edge of the wing at spanwise station `y` (0 ≤ y ≤ span), and the chord there.
    pub fn leading_edge_and_chord(&self, y: f64) -> (Vec3, f64) {
        let t = y / self.span_m;
        let c = self.root_chord_m + t * (self.tip_chord_m - self.root_chord_m);
        let x_quarter = 0.25 * self.root_chord_m + y * self.quarter_chord_sweep_rad.tan();
        (Vec3::new(x_quarter - 0.25 * c, y, 0.0), c)
    }
}

impl ParametricSail {
    /// Expands the parameters into surfaces. The reference area is the wing
    /// area, the reference chord its mean aerodynamic chord, the reference span
    /// its span, and the reference point the root quarter chord.
    pub fn to_geometry(&self) -> Result<Geometry, GeometryError> {
        let w = &self.wing;
        check_positive(w.span_m, "wing.span_m")?;
        check_positive(w.root_chord_m, "wing.root_chord_m")?;
        check_positive(w.tip_chord_m, "wing.tip_chord_m")?;
        check_finite(w.quarter_chord_sweep_rad, "wing.quarter_chord_sweep_deg")?;
        check_finite(w.tip_twist_rad, "wing.tip_twist_deg")?;
        if w.quarter_chord_sweep_rad.abs() >= 80f64.to_radians() {
            return Err(GeometryError::OutOfRange {
                at: at("wing.quarter_chord_sweep_deg"),
                value: w.quarter_chord_sweep_rad.to_degrees(),
                min: -80.0,
                max: 80.0,
            });
        }
        let section = |y: f64, twist: f64, camber: Camber| {
            let (le, c) = w.leading_edge_and_chord(y);
            Section {
                leading_edge_m: le,
                chord_m: c,
                twist_rad: twist,
                camber,
                controls: Vec::new(),
                options: Default::default(),
            }
        };
        let mut surfaces = vec![Surface {
            name: "wing".into(),
            sections: vec![
                section(0.0, 0.0, w.camber.clone()),
                section(w.span_m, w.tip_twist_rad, w.camber.clone()),
            ],
            chordwise_panels: w.chordwise_panels,
            chordwise_spacing: Spacing::Cosine,
            spanwise_panels: w.spanwise_panels,
            spanwise_spacing: Spacing::Cosine,
            mirror_y_m: None,
            profile_polar: w.profile_polar,
            options: Default::default(),
        }];
        if let Some(t) = &self.tail {
            check_positive(t.span_m, "tail.span_m")?;
            check_positive(t.chord_m, "tail.chord_m")?;
            check_finite(t.arm_m, "tail.arm_m")?;
            check_finite(t.spanwise_center_m, "tail.spanwise_center_m")?;
            check_finite(t.normal_offset_m, "tail.normal_offset_m")?;
            let f = t.elevator_chord_fraction;
            check_finite(f, "tail.elevator_chord_fraction")?;
            if !(f > 0.0 && f < 1.0) {
                return Err(GeometryError::OutOfRange {
                    at: at("tail.elevator_chord_fraction"),
                    value: f,
                    min: 0.0,
                    max: 1.0,
                });
            }
            let elevator = SectionControl {
                name: ELEVATOR.into(),
                hinge_chord_fraction: 1.0 - f,
                gain: 1.0,
                hinge_axis: None,
                duplicate_sign: 1.0,
            };
            let tail_section = |y: f64| Section {
                leading_edge_m: Vec3::new(t.arm_m, y, t.normal_offset_m),
                chord_m: t.chord_m,
                twist_rad: 0.0,
                camber: t.camber.clone(),
                controls: vec![elevator.clone()],
                options: Default::default(),
            };
            surfaces.push(Surface {
                name: "tail".into(),
                sections: vec![
                    tail_section(t.spanwise_center_m - 0.5 * t.span_m),
                    tail_section(t.spanwise_center_m + 0.5 * t.span_m),
                ],
                chordwise_panels: t.chordwise_panels,
                chordwise_spacing: Spacing::Cosine,
                spanwise_panels: t.spanwise_panels,
                spanwise_spacing: Spacing::Cosine,
                mirror_y_m: None,
                profile_polar: t.profile_polar,
                options: Default::default(),
            });
        }
        Ok(Geometry {
            bodies: Vec::new(),
            surfaces,
            reference: Reference {
                area_m2: w.area_m2(),
                chord_m: w.mean_aerodynamic_chord_m(),
                span_m: w.span_m,
                point_m: Vec3::new(0.25 * w.root_chord_m, 0.0, 0.0),
                cd_parasite: 0.0,
            },
        })
    }
}
