//! Geometry on the wire: a parametric sail, explicit surfaces, or AVL text
//! (with the text of the airfoil files its `AFILE` lines name), converted
//! into a validated [`Lattice`], with the AVL import's warnings.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use sailtrim_physics::Vec3;
use sailtrim_physics::geometry::avl::{AvlError, parse_avl_within};
use sailtrim_physics::geometry::mesh::Lattice;
use sailtrim_physics::geometry::parametric::{ParametricSail, TailParams, WingParams};
use sailtrim_physics::geometry::{
    self as physics, Camber, GeometryError, GeometryLimits, Location,
};

use super::warning::Warning;
use super::{InputError, pointer_token};

/// A sail or wing geometry: exactly one of `parametric`, `surfaces` (with
/// `reference`) or `avl`.
///
/// Geometry axes (AVL's): x aft along the chord, y spanwise, z normal, metres.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct Geometry {
    /// The built-in parametric sail: a wing and an optional tail.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub parametric: Option<Parametric>,
    /// Explicit lifting surfaces (with `reference`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub surfaces: Option<Vec<Surface>>,
    /// Reference quantities for `surfaces` (the parametric sail and AVL files bring their own).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reference: Option<Reference>,
    /// The text of an AVL 3.x geometry file (AVL 3.52's format; what is approximated comes back in the response's `warnings`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub avl: Option<String>,
    /// With `avl`: the text of each airfoil file its `AFILE` lines name (and each body file its `BFILE` lines name), keyed by the file name exactly as the line writes it (quotes removed), e.g. {"naca2412.dat": "NACA 2412\n1.0 0.0013\n…"}.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub airfoils: BTreeMap<String, String>,
    /// With `avl`: metres per length unit of the AVL file (default 1; 0.0254 for a file in inches, 0.3048 in feet). Every length of the file is multiplied by it (the reference area by its square); AVL's coefficients do not depend on it, the forces in newtons and the balance with the tether do. A sail outside 0.5–50 m of span or 0.1–500 m² of area is warned about.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub avl_length_unit_m: Option<f64>,
}

/// The span of a plausible balloon sail, m: outside it a geometry is warned
/// about (most often an AVL file in inches or millimetres given without
/// `avl_length_unit_m`).
pub const PLAUSIBLE_SAIL_SPAN_M: (f64, f64) = (0.5, 50.0);
/// The area of a plausible balloon sail, m² (see [`PLAUSIBLE_SAIL_SPAN_M`]).
pub const PLAUSIBLE_SAIL_AREA_M2: (f64, f64) = (0.1, 500.0);

/// A wing (root at y = 0, the tether end; tip at y = span) and an optional tail.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct Parametric {
    /// The wing.
    pub wing: Wing,
    /// The tail with its elevator (absent: a wing alone, which trims itself).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tail: Option<Tail>,
}

fn default_wing_chordwise() -> usize {
    12
}
fn default_wing_spanwise() -> usize {
    40
}
fn default_tail_chordwise() -> usize {
    8
}
fn default_tail_spanwise() -> usize {
    16
}
fn default_elevator_fraction() -> f64 {
    0.35
}
fn one() -> f64 {
    1.0
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct Wing {
    /// Span from the root (y = 0, the tether end) to the tip, m.
    pub span_m: f64,
    /// Chord at the root, m.
    pub root_chord_m: f64,
    /// Chord at the tip, m (linear taper between).
    pub tip_chord_m: f64,
    /// Sweep of the quarter-chord line, degrees, positive tip aft.
    #[serde(default)]
    pub quarter_chord_sweep_deg: f64,
    /// NACA 4-digit designation of the camber line ("4412"); absent: flat plate.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub naca: Option<String>,
    /// Tip incidence relative to the root, degrees.
    #[serde(default)]
    pub tip_twist_deg: f64,
    /// Section profile drag polar (absent: no profile drag).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub profile_polar: Option<Polar>,
    /// Vortex-lattice panels along the chord (default 12; cosine spacing).
    #[serde(default = "default_wing_chordwise")]
    pub chordwise_panels: usize,
    /// Vortex-lattice strips along the span (default 40; cosine spacing).
    #[serde(default = "default_wing_spanwise")]
    pub spanwise_panels: usize,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct Tail {
    /// Tail span, m.
    pub span_m: f64,
    /// Tail chord, m (untapered).
    pub chord_m: f64,
    /// Wing-root leading edge to tail leading edge, along x, m.
    pub arm_m: f64,
    /// Spanwise centre of the tail, m from the wing root; default mid-span.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub spanwise_center_m: Option<f64>,
    /// Offset of the tail plane along z, m.
    #[serde(default)]
    pub normal_offset_m: f64,
    /// Elevator chord as a fraction of the tail chord, hinged ahead of the trailing edge (default 0.35); its control is named "elevator".
    #[serde(default = "default_elevator_fraction")]
    pub elevator_chord_fraction: f64,
    /// NACA 4-digit designation of the tail's camber line; absent: flat plate.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub naca: Option<String>,
    /// Section profile drag polar of the tail (absent: no profile drag).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub profile_polar: Option<Polar>,
    /// Vortex-lattice panels along the tail chord (default 8).
    #[serde(default = "default_tail_chordwise")]
    pub chordwise_panels: usize,
    /// Vortex-lattice strips along the tail span (default 16).
    #[serde(default = "default_tail_spanwise")]
    pub spanwise_panels: usize,
}

/// Profile drag polar `cd = cd0 + cd2·cl²`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct Polar {
    /// Profile drag coefficient at zero section lift.
    pub cd0: f64,
    /// Profile drag growth with the square of the section lift coefficient (default 0).
    #[serde(default)]
    pub cd2: f64,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default, utoipa::ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum Spacing {
    Uniform,
    #[default]
    Cosine,
    /// Bunched at the end of each interval.
    Sine,
    /// Bunched at the start of each interval.
    NegativeSine,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct Surface {
    /// Name of the surface (as in an AVL file).
    pub name: String,
    /// Sections from one end of the surface to the other (at least 2), in order along the span.
    pub sections: Vec<Section>,
    /// Vortex-lattice panels along the chord.
    pub chordwise_panels: usize,
    /// Distribution of the chordwise panels (default cosine).
    #[serde(default)]
    pub chordwise_spacing: Spacing,
    /// Vortex-lattice strips across the whole surface, shared between its section intervals by span.
    pub spanwise_panels: usize,
    /// Distribution of the spanwise strips within each interval (default cosine).
    #[serde(default)]
    pub spanwise_spacing: Spacing,
    /// Mirror a copy about y = value (AVL's YDUPLICATE).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mirror_y_m: Option<f64>,
    /// Section profile drag polar of the surface (absent: no profile drag).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub profile_polar: Option<Polar>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct Section {
    /// Leading-edge point, geometry axes [x aft, y span, z normal], m.
    pub leading_edge_m: [f64; 3],
    /// Chord, m (> 0).
    pub chord_m: f64,
    /// Incidence about the spanwise axis, degrees, positive leading edge up (AVL's Ainc).
    #[serde(default)]
    pub twist_deg: f64,
    /// NACA 4-digit designation of the camber line; absent: flat plate.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub naca: Option<String>,
    /// Control surfaces hinged at this section (AVL's CONTROL lines), interpolated to the next section with the same control.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub controls: Vec<SectionControl>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct SectionControl {
    /// Control name; sections sharing a name form one control.
    pub name: String,
    /// Hinge position as a fraction of the chord from the leading edge (AVL's Xhinge), in (0, 1).
    pub hinge_chord_fraction: f64,
    /// Deflection of this surface per unit control deflection (default 1).
    #[serde(default = "one")]
    pub gain: f64,
    /// Hinge axis direction, geometry axes (absent: along the hinge line between the sections).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hinge_axis: Option<[f64; 3]>,
    /// Sign of the deflection on the mirrored copy (AVL's SgnDup, default 1).
    #[serde(default = "one")]
    pub duplicate_sign: f64,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct Reference {
    /// Reference area S of the coefficients, m².
    pub area_m2: f64,
    /// Reference chord c (of Cm and q̂), m.
    pub chord_m: f64,
    /// Reference span b (of Cl, Cn, p̂ and r̂), m.
    pub span_m: f64,
    /// Moment reference point, geometry axes, m.
    pub point_m: [f64; 3],
}

/// A converted geometry, the Mach number an AVL file may have brought and
/// what its import approximated.
#[derive(Debug, Clone)]
pub struct ConvertedGeometry {
    pub geometry: physics::Geometry,
    pub avl_mach: Option<f64>,
    pub warnings: Vec<Warning>,
}

fn camber(naca: &Option<String>, pointer: String) -> Result<Camber, InputError> {
    match naca {
        None => Ok(Camber::FlatPlate),
        Some(d) => Camber::naca(d).map_err(|m| InputError::field(pointer, m)),
    }
}

fn polar(p: &Option<Polar>) -> Option<physics::ProfilePolar> {
    p.map(|p| physics::ProfilePolar {
        cd0: p.cd0,
        cd2: p.cd2,
    })
}

fn spacing(s: Spacing) -> physics::Spacing {
    match s {
        Spacing::Uniform => physics::Spacing::Uniform,
        Spacing::Cosine => physics::Spacing::Cosine,
        Spacing::Sine => physics::Spacing::Sine,
        Spacing::NegativeSine => physics::Spacing::NegativeSine,
    }
}

impl Geometry {
    /// Converts and validates; `base` is the JSON pointer of this object.
    pub fn to_geometry(
        &self,
        base: &str,
        limits: &GeometryLimits,
    ) -> Result<ConvertedGeometry, InputError> {
        let given = [
            self.parametric.is_some(),
            self.surfaces.is_some(),
            self.avl.is_some(),
        ];
        if given.iter().filter(|g| **g).count() != 1 {
            return Err(InputError::field(
                base,
                "give exactly one of `parametric`, `surfaces` (with `reference`) or `avl`",
            ));
        }
        if self.avl.is_none() && self.avl_length_unit_m.is_some() {
            return Err(InputError::field(
                format!("{base}/avl_length_unit_m"),
                "`avl_length_unit_m` is the length unit of an `avl` geometry; the other forms are in metres",
            ));
        }
        if self.avl.is_none() && !self.airfoils.is_empty() {
            return Err(InputError::field(
                format!("{base}/airfoils"),
                "airfoil files are the AFILE airfoils of an `avl` geometry; the other forms name their camber by `naca`",
            ));
        }
        if let Some(p) = &self.parametric {
            let geometry = p
                .to_params(&format!("{base}/parametric"))?
                .to_geometry()
                .map_err(|e| parametric_error(&e, &format!("{base}/parametric")))?;
            return Ok(ConvertedGeometry {
                geometry,
                avl_mach: None,
                warnings: Vec::new(),
            });
        }
        if let Some(text) = &self.avl {
            let airfoil = |name: &str| self.airfoils.get(name).cloned();
            let unit = self.avl_length_unit(base)?;
            let file = parse_avl_within(text, &airfoil, limits).map_err(|e| avl_error(&e, base))?;
            let pointer = format!("{base}/avl");
            let geometry = if unit == 1.0 {
                file.geometry
            } else {
                file.geometry.scaled(unit)
            };
            let mut warnings: Vec<Warning> = file
                .warnings
                .iter()
                .map(|w| Warning::avl(w, &pointer))
                .collect();
            warnings.extend(implausible_size(&geometry, base, self.avl_length_unit_m));
            return Ok(ConvertedGeometry {
                geometry,
                avl_mach: Some(file.mach),
                warnings,
            });
        }
        self.explicit_surfaces(base)
    }

    /// `avl_length_unit_m`, validated (finite, > 0); 1 when not given.
    fn avl_length_unit(&self, base: &str) -> Result<f64, InputError> {
        match self.avl_length_unit_m {
            None => Ok(1.0),
            Some(u) if u.is_finite() && u > 0.0 => Ok(u),
            Some(u) => Err(InputError::field(
                format!("{base}/avl_length_unit_m"),
                format!(
                    "the AVL file's length unit must be a finite length > 0 in metres (0.0254 for inches), not {u}"
                ),
            )),
        }
    }

    /// The `surfaces` form, with its `reference`.
    fn explicit_surfaces(&self, base: &str) -> Result<ConvertedGeometry, InputError> {
        let surfaces = self.surfaces.as_deref().unwrap_or_default();
        let reference = self.reference.ok_or_else(|| {
            InputError::field(
                format!("{base}/reference"),
                "`surfaces` need a `reference` (area_m2, chord_m, span_m, point_m)",
            )
        })?;
        let mut out = Vec::with_capacity(surfaces.len());
        for (i, s) in surfaces.iter().enumerate() {
            let mut sections = Vec::with_capacity(s.sections.len());
            for (k, sec) in s.sections.iter().enumerate() {
                let at = format!("{base}/surfaces/{i}/sections/{k}");
                sections.push(physics::Section {
                    leading_edge_m: Vec3::from(sec.leading_edge_m),
                    chord_m: sec.chord_m,
                    twist_rad: sec.twist_deg.to_radians(),
                    camber: camber(&sec.naca, format!("{at}/naca"))?,
                    controls: sec
                        .controls
                        .iter()
                        .map(|c| physics::SectionControl {
                            name: c.name.clone(),
                            hinge_chord_fraction: c.hinge_chord_fraction,
                            gain: c.gain,
                            hinge_axis: c.hinge_axis.map(Vec3::from),
                            duplicate_sign: c.duplicate_sign,
                        })
                        .collect(),
                    options: Default::default(),
                });
            }
            out.push(physics::Surface {
                name: s.name.clone(),
                sections,
                chordwise_panels: s.chordwise_panels,
                chordwise_spacing: spacing(s.chordwise_spacing),
                spanwise_panels: s.spanwise_panels,
                spanwise_spacing: spacing(s.spanwise_spacing),
                mirror_y_m: s.mirror_y_m,
                profile_polar: polar(&s.profile_polar),
                options: Default::default(),
            });
        }
        Ok(ConvertedGeometry {
            geometry: physics::Geometry {
                bodies: Vec::new(),
                surfaces: out,
                reference: physics::Reference {
                    area_m2: reference.area_m2,
                    chord_m: reference.chord_m,
                    span_m: reference.span_m,
                    point_m: Vec3::from(reference.point_m),
                    cd_parasite: 0.0,
                },
            },
            avl_mach: None,
            warnings: Vec::new(),
        })
    }

    /// Converts, validates and meshes; the conversion's Mach number and
    /// warnings come with the lattice.
    pub fn to_lattice(
        &self,
        base: &str,
        limits: &GeometryLimits,
    ) -> Result<(Lattice, ConvertedGeometry), InputError> {
        let converted = self.to_geometry(base, limits)?;
        let lattice =
            Lattice::new(&converted.geometry, limits).map_err(|e| self.lattice_error(&e, base))?;
        Ok((lattice, converted))
    }

    /// Where a failure to mesh this geometry lies, `base` being its pointer.
    pub fn lattice_error(&self, e: &GeometryError, base: &str) -> InputError {
        if self.parametric.is_some() {
            parametric_error(e, &format!("{base}/parametric"))
        } else if self.avl.is_some() {
            InputError::field(format!("{base}/avl"), e.to_string())
        } else {
            geometry_error(e, base)
        }
    }
}

impl Parametric {
    fn to_params(&self, base: &str) -> Result<ParametricSail, InputError> {
        let w = &self.wing;
        let wing = WingParams {
            span_m: w.span_m,
            root_chord_m: w.root_chord_m,
            tip_chord_m: w.tip_chord_m,
            quarter_chord_sweep_rad: w.quarter_chord_sweep_deg.to_radians(),
            camber: camber(&w.naca, format!("{base}/wing/naca"))?,
            tip_twist_rad: w.tip_twist_deg.to_radians(),
            profile_polar: polar(&w.profile_polar),
            chordwise_panels: w.chordwise_panels,
            spanwise_panels: w.spanwise_panels,
        };
        let tail = match &self.tail {
            None => None,
            Some(t) => Some(TailParams {
                span_m: t.span_m,
                chord_m: t.chord_m,
                arm_m: t.arm_m,
                spanwise_center_m: t.spanwise_center_m.unwrap_or(0.5 * w.span_m),
                normal_offset_m: t.normal_offset_m,
                elevator_chord_fraction: t.elevator_chord_fraction,
                camber: camber(&t.naca, format!("{base}/tail/naca"))?,
                profile_polar: polar(&t.profile_polar),
                chordwise_panels: t.chordwise_panels,
                spanwise_panels: t.spanwise_panels,
            }),
        };
        Ok(ParametricSail { wing, tail })
    }
}

fn field_pointer(field: &str) -> String {
    let field = match field {
        "camber" => "naca",
        f => f,
    };
    field
        .split('.')
        .map(|t| format!("/{}", pointer_token(t)))
        .collect()
}

/// A geometry error on explicit surfaces, as a JSON pointer below `base`.
fn geometry_error(e: &GeometryError, base: &str) -> InputError {
    let Location {
        surface,
        section,
        control,
        field,
        ..
    } = e.location();
    let mut p = base.to_string();
    if let Some(s) = surface {
        p.push_str(&format!("/surfaces/{s}"));
    }
    if let Some(s) = section {
        p.push_str(&format!("/sections/{s}"));
    }
    if let Some(c) = control {
        p.push_str(&format!("/controls/{c}"));
    }
    if !field.is_empty() {
        p.push_str(&field_pointer(field));
    }
    InputError::field(p, message_without_location(e))
}

/// A geometry error of the parametric sail: surface 0 is the wing, 1 the tail.
fn parametric_error(e: &GeometryError, base: &str) -> InputError {
    let loc = e.location();
    let mut p = base.to_string();
    match loc.surface {
        Some(0) => p.push_str("/wing"),
        Some(_) => p.push_str("/tail"),
        None => {}
    }
    if loc.section.is_none() && loc.field != "surfaces" {
        p.push_str(&field_pointer(loc.field));
    }
    InputError::field(p, message_without_location(e))
}

/// The error's message without the location prefix that `Display` adds.
fn message_without_location(e: &GeometryError) -> String {
    let text = e.to_string();
    let prefix = format!("{}: ", e.location());
    text.strip_prefix(&prefix).unwrap_or(&text).to_string()
}

/// An AVL import failure below the geometry at `base`: a missing or
/// unusable airfoil file at its entry of `airfoils`, anything else at `avl`
/// (the message names the line).
fn avl_error(e: &AvlError, base: &str) -> InputError {
    match e {
        AvlError::MissingAirfoil {
            line,
            keyword,
            file,
        } => InputError::field(
            format!("{base}/airfoils/{}", pointer_token(file)),
            format!(
                "AVL file line {line}: {keyword} \"{file}\": no text was given for this file; \
                 add it to `airfoils` under the name \"{file}\""
            ),
        ),
        AvlError::Airfoil { file, keyword, .. } if keyword == "AFILE" || keyword == "BFILE" => {
            InputError::field(
                format!("{base}/airfoils/{}", pointer_token(file)),
                format!("AVL file: {e}"),
            )
        }
        _ => InputError::field(format!("{base}/avl"), format!("AVL file: {e}")),
    }
}

/// The span (extent along y, mirrored copies included) and the planform
/// area (each segment's mean chord times its length in the y–z plane,
/// mirrored copies included) of a geometry's lifting surfaces.
pub fn sail_span_and_area(geometry: &physics::Geometry) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    let mut area = 0.0;
    for s in &geometry.surfaces {
        let copies = if s.mirror_y_m.is_some() { 2.0 } else { 1.0 };
        for section in &s.sections {
            let y = section.leading_edge_m.y;
            lo = lo.min(y);
            hi = hi.max(y);
            if let Some(y0) = s.mirror_y_m {
                lo = lo.min(2.0 * y0 - y);
                hi = hi.max(2.0 * y0 - y);
            }
        }
        for w in s.sections.windows(2) {
            let d = w[1].leading_edge_m - w[0].leading_edge_m;
            area += copies * 0.5 * (w[0].chord_m + w[1].chord_m) * d.y.hypot(d.z);
        }
    }
    let span = if hi >= lo { hi - lo } else { 0.0 };
    (span, area)
}

/// A warning when an AVL geometry, in metres after its unit, is no
/// plausible balloon sail ([`PLAUSIBLE_SAIL_SPAN_M`], [`PLAUSIBLE_SAIL_AREA_M2`]).
fn implausible_size(
    geometry: &physics::Geometry,
    base: &str,
    unit: Option<f64>,
) -> Option<Warning> {
    let (span, area) = sail_span_and_area(geometry);
    let (s0, s1) = PLAUSIBLE_SAIL_SPAN_M;
    let (a0, a1) = PLAUSIBLE_SAIL_AREA_M2;
    if (s0..=s1).contains(&span) && (a0..=a1).contains(&area) {
        return None;
    }
    let hint = match unit {
        None => {
            "; AVL files carry no unit and this one was read in metres: give `avl_length_unit_m` \
             (0.0254 for inches, 0.3048 for feet, 0.001 for millimetres) if it is in another unit"
                .to_string()
        }
        Some(u) => format!(" with `avl_length_unit_m` = {u}"),
    };
    Some(Warning::field(
        format!("{base}/avl_length_unit_m"),
        format!(
            "the AVL geometry is {span:.3} m in span and {area:.3} m² in area, outside a balloon sail's \
             plausible {s0}–{s1} m and {a0}–{a1} m²{hint}"
        ),
    ))
}
