//! Lifting-surface geometry in AVL's geometry axes, and its validation.
//!
//! Axes (used by every geometry type in this crate): **x aft** along the chord,
//! **y spanwise**, **z normal** to the reference plane, right-handed, metres.
//! A surface is a list of sections from one end of its span to the other; the
//! chord of every section lies along +x (AVL's convention: section twist and
//! camber rotate the flow-tangency normals, not the panels). The normal of a
//! surface is `x̂ × ŝ`, where `ŝ` is the spanwise direction from one section to
//! the next, projected on the y–z plane: a wing defined from −y to +y has its
//! normal (and its positive lift) along +z.
//!
//! Controls live on sections, as in AVL: a control acts on the strips between
//! two consecutive sections that both carry it. Its hinge lies at a chord
//! fraction (interpolated between the two sections); a positive deflection
//! turns the panels aft of the hinge by the right-hand rule about the hinge
//! axis, which by default runs along the hinge line in section order — for a
//! surface defined towards +y that is trailing edge down (towards −z).

pub mod airfoil;
pub mod avl;
mod camber;
pub mod mesh;
pub mod parametric;

pub use camber::Camber;

use crate::vector::Vec3;

/// How panel edges are distributed over an interval.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum Spacing {
    /// Equal intervals.
    Uniform,
    /// Bunched at both ends: `½(1 − cos πt)`.
    #[default]
    Cosine,
    /// Bunched at the end of the interval only: `sin(πt/2)`.
    Sine,
    /// Bunched at the start of the interval only: `1 − cos(πt/2)`.
    NegativeSine,
    /// AVL's spacing parameter (−3 … 3), blends included, exactly as AVL's
    /// `SPACER` (spanwise) and `CSPACER` (chordwise) in `sgutil.f` lay it:
    /// 0 and ±3 equal, ±1 cosine, +2 sine bunched at the start, −2 bunched at
    /// the end, and intermediate values the linear blend of their two
    /// neighbours. Chordwise, AVL's sine distributions are offset by a
    /// quarter panel, which [`Spacing::Sine`] and [`Spacing::NegativeSine`] are not.
    Avl(f64),
}

impl Spacing {
    /// The `k`-th of `n + 1` edge positions on [0, 1].
    pub fn edge(self, k: usize, n: usize) -> f64 {
        self.at(k as f64 / n as f64)
    }

    /// Where the control point of interval `k` of `n` goes: the spacing
    /// function at the interval's middle parameter, as AVL does. For cosine
    /// spacing this is the semicircle rule, which converges much faster than
    /// the midpoint of the two edges.
    pub fn control(self, k: usize, n: usize) -> f64 {
        self.at((k as f64 + 0.5) / n as f64)
    }

    fn at(self, t: f64) -> f64 {
        use std::f64::consts::{FRAC_PI_2, PI};
        match self {
            Spacing::Uniform => t,
            Spacing::Cosine => 0.5 * (1.0 - (PI * t).cos()),
            Spacing::Sine => (FRAC_PI_2 * t).sin(),
            Spacing::NegativeSine => 1.0 - (FRAC_PI_2 * t).cos(),
            Spacing::Avl(p) => {
                // AVL sgutil.f SPACER: blend weights of equal, cosine and sine.
                let [equal, cosine, sine] = avl_blend(p);
                let sine_part = if p >= 0.0 {
                    1.0 - (FRAC_PI_2 * t).cos()
                } else {
                    (FRAC_PI_2 * t).sin()
                };
                equal * t + cosine * 0.5 * (1.0 - (PI * t).cos()) + sine * sine_part
            }
        }
    }

    /// The same distribution run from the other end (for mirror images,
    /// whose sections are in reverse order).
    pub fn reversed(self) -> Spacing {
        match self {
            Spacing::Sine => Spacing::NegativeSine,
            Spacing::NegativeSine => Spacing::Sine,
            Spacing::Avl(p) => Spacing::Avl(-p),
            s => s,
        }
    }
}

/// AVL's blend weights (equal, cosine, sine) of a spacing parameter, as in
/// `SPACER` and `CSPACER` (sgutil.f).
pub(crate) fn avl_blend(p: f64) -> [f64; 3] {
    let a = p.abs();
    if a < 1.0 {
        [1.0 - a, a, 0.0]
    } else if a < 2.0 {
        [0.0, 2.0 - a, a - 1.0]
    } else {
        [a - 2.0, 0.0, 3.0 - a]
    }
}

/// How the strips of a surface are laid along its span.
#[derive(Debug, Clone, PartialEq, Default)]
pub enum SpanwiseLayout {
    /// `spanwise_panels` shared among the segments in proportion to their
    /// span, `spanwise_spacing` applied to each segment (sailtrim's own).
    #[default]
    SharedBySpan,
    /// `spanwise_panels` laid once across the whole surface with
    /// `spanwise_spacing`, the nodes nearest each interior section moved onto
    /// it (AVL's surface-wide `Nspan Sspace`, amake.f `MAKESURF`).
    ///
    /// The spacing is laid along the sections' y–z arc length, or along
    /// `section_arc` (one entry per section, increasing from 0) when given:
    /// AVL measures that arc on the section coordinates as written, before
    /// `SCALE` (`YZLEN` from `XYZLES`), so a surface scaled unequally in y
    /// and z gets its strips shared among the segments as unscaled.
    WholeSurface { section_arc: Option<Vec<f64>> },
    /// One entry per segment (section k to k + 1): its own strip count and
    /// spacing (AVL's per-section `Nspan Sspace`). A count of 0 leaves a gap.
    PerSegment(Vec<SegmentStrips>),
}

/// Strips of one segment (AVL's per-section `Nspan Sspace`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SegmentStrips {
    pub strips: usize,
    pub spacing: Spacing,
}

/// Settings of a surface beyond its shape; [`Default`] is an ordinary
/// lifting surface.
#[derive(Debug, Clone, PartialEq)]
pub struct SurfaceOptions {
    pub spanwise_layout: SpanwiseLayout,
    /// Surfaces with the same component see each other without a vortex
    /// core, as a surface sees itself (AVL's `COMPONENT`); `None` is a
    /// component of its own (with its mirror image).
    pub component: Option<usize>,
    /// `false`: the surface sheds no wake (AVL's `NOWAKE`): the flow
    /// tangency at each strip's trailing-edge control point is replaced by
    /// a zero net circulation of the strip (asetup.f `SETUP`), so the strip
    /// carries no lift of its own but can carry a moment.
    pub sheds_wake: bool,
    /// `false`: neither the freestream (α, β) nor the body rates enter this
    /// surface's flow tangency, only the velocity induced by the other
    /// surfaces and the bodies (AVL's `NOALBE`, asetup.f `GUCALC`).
    pub sees_freestream: bool,
    /// `false`: the surface's forces, moments and Trefftz-plane drag are
    /// left out of the totals (AVL's `NOLOAD`).
    pub counts_loads: bool,
    /// The mirror copy stands for AVL's `iYsym = 1` image rather than a
    /// `YDUPLICATE` surface: in the Trefftz plane AVL's images induce without
    /// a vortex core on the real surfaces (atpforc.f `TPFORC`), so this copy
    /// and the real surfaces see each other without one.
    pub mirror_is_symmetry_image: bool,
}

impl Default for SurfaceOptions {
    fn default() -> Self {
        SurfaceOptions {
            spanwise_layout: SpanwiseLayout::default(),
            component: None,
            sheds_wake: true,
            sees_freestream: true,
            counts_loads: true,
            mirror_is_symmetry_image: false,
        }
    }
}

/// Settings of a section beyond its shape; [`Default`] changes nothing.
#[derive(Debug, Clone, PartialEq)]
pub struct SectionOptions {
    /// Section lift-slope factor (AVL's `CLAF`, 0 < f < 2): it moves the
    /// chordwise control points, AVL's way of scaling dcl/dα.
    pub lift_slope_factor: f64,
    /// Section profile-drag polar (AVL's `CDCL`); interpolated linearly to
    /// the strips between sections, a section without one counting as zeros,
    /// as AVL's `MAKESURF` does.
    pub cd_cl_polar: Option<CdClPolar>,
}

impl Default for SectionOptions {
    fn default() -> Self {
        SectionOptions {
            lift_slope_factor: 1.0,
            cd_cl_polar: None,
        }
    }
}

/// AVL's `CDCL` section polar (cdcl.f): three points of cd(cl), parabolic
/// between them with zero slope at the minimum-drag point, and a quadratic
/// drag rise of 0.05 per 0.2 of cl beyond the two outer points (stall).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CdClPolar {
    /// Negative-stall point (cl, cd).
    pub negative: [f64; 2],
    /// Minimum-drag point (cl, cd).
    pub minimum: [f64; 2],
    /// Positive-stall point (cl, cd).
    pub positive: [f64; 2],
}

impl CdClPolar {
    /// `cd` and `dcd/dcl` at `cl`. `cd` is cdcl.f `CDCL`'s; the slope is
    /// the exact derivative of that `cd` (in the stall regions `CDCL`'s own
    /// `CD_CL` is not: optvl's derivatives, generated by automatic
    /// differentiation of cdcl.f, are exact, and so are these). A polar whose
    /// cl values are out of order gives 0, as in AVL.
    pub fn drag(&self, cl: f64) -> (f64, f64) {
        const CLINC: f64 = 0.2;
        const CDINC: f64 = 0.05;
        let [clmin, cdmin] = self.negative;
        let [cl0, cd0] = self.minimum;
        let [clmax, cdmax] = self.positive;
        if clmax <= cl0 || cl0 <= clmin {
            return (0.0, 0.0);
        }
        let cdx1 = 2.0 * (cdmin - cd0) * (clmin - cl0) / (clmin - cl0).powi(2);
        let cdx2 = 2.0 * (cdmax - cd0) * (clmax - cl0) / (clmax - cl0).powi(2);
        let clfac = 1.0 / CLINC;
        if cl < clmin {
            (
                cdmin
                    + CDINC * (clfac * (cl - clmin)).powi(2)
                    + cdx1 * (1.0 - (cl - cl0) / (clmin - cl0)),
                2.0 * CDINC * clfac * clfac * (cl - clmin) - cdx1 / (clmin - cl0),
            )
        } else if cl < cl0 {
            (
                cd0 + (cdmin - cd0) * (cl - cl0).powi(2) / (clmin - cl0).powi(2),
                (cdmin - cd0) * 2.0 * (cl - cl0) / (clmin - cl0).powi(2),
            )
        } else if cl < clmax {
            (
                cd0 + (cdmax - cd0) * (cl - cl0).powi(2) / (clmax - cl0).powi(2),
                (cdmax - cd0) * 2.0 * (cl - cl0) / (clmax - cl0).powi(2),
            )
        } else {
            (
                cdmax + CDINC * (clfac * (cl - clmax)).powi(2)
                    - cdx2 * (1.0 - (cl - cl0) / (clmax - cl0)),
                2.0 * CDINC * clfac * clfac * (cl - clmax) + cdx2 / (clmax - cl0),
            )
        }
    }

    /// The six numbers in AVL's order (CLneg CDneg CLmin CDmin CLpos CDpos).
    pub(crate) fn to_array(self) -> [f64; 6] {
        [
            self.negative[0],
            self.negative[1],
            self.minimum[0],
            self.minimum[1],
            self.positive[0],
            self.positive[1],
        ]
    }

    pub(crate) fn from_array(a: [f64; 6]) -> CdClPolar {
        CdClPolar {
            negative: [a[0], a[1]],
            minimum: [a[2], a[3]],
            positive: [a[4], a[5]],
        }
    }
}

/// The largest profile-drag coefficient (`cd0`, `cd2`) a surface may have.
pub const MAX_PROFILE_CD: f64 = 10.0;

/// Profile-drag polar of a surface's sections: `cd = cd0 + cd2·cl²`, applied
/// strip by strip with the strip's local lift coefficient.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ProfilePolar {
    pub cd0: f64,
    pub cd2: f64,
}

/// A control surface's presence on one section (AVL's `CONTROL` line).
#[derive(Debug, Clone, PartialEq)]
pub struct SectionControl {
    /// Control name; the same name on several surfaces moves them together.
    pub name: String,
    /// Hinge position as a fraction of the local chord from the leading edge
    /// (0 ≤ h < 1: a trailing-edge control, aft of the hinge). A negative
    /// value is AVL's leading-edge control over `0 … −h` of the chord.
    pub hinge_chord_fraction: f64,
    /// Deflection of this surface per unit control deflection.
    pub gain: f64,
    /// Hinge axis; `None` runs it along the hinge line in section order.
    pub hinge_axis: Option<Vec3>,
    /// Gain multiplier on a mirrored copy (AVL's SgnDup: +1 symmetric, −1 antisymmetric).
    pub duplicate_sign: f64,
}

/// One spanwise station of a surface.
#[derive(Debug, Clone, PartialEq)]
pub struct Section {
    /// Leading-edge point, metres, geometry axes.
    pub leading_edge_m: Vec3,
    /// Chord along +x, metres (> 0).
    pub chord_m: f64,
    /// Incidence about the spanwise axis, radians, positive nose up (towards +normal).
    pub twist_rad: f64,
    /// Mean camber line.
    pub camber: Camber,
    /// Controls whose span starts, continues or ends here.
    pub controls: Vec<SectionControl>,
    pub options: SectionOptions,
}

/// A lifting surface: sections in spanwise order and how to panel it.
#[derive(Debug, Clone, PartialEq)]
pub struct Surface {
    pub name: String,
    pub sections: Vec<Section>,
    pub chordwise_panels: usize,
    pub chordwise_spacing: Spacing,
    /// Total spanwise strips over the surface, shared among its segments by span.
    pub spanwise_panels: usize,
    pub spanwise_spacing: Spacing,
    /// Mirror a copy about the plane `y = value` (AVL's YDUPLICATE).
    pub mirror_y_m: Option<f64>,
    /// Profile drag polar; `None` is an inviscid surface.
    pub profile_polar: Option<ProfilePolar>,
    pub options: SurfaceOptions,
}

/// Reference quantities for coefficients.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reference {
    pub area_m2: f64,
    pub chord_m: f64,
    pub span_m: f64,
    /// Default moment reference point, geometry axes.
    pub point_m: Vec3,
    /// Parasite drag coefficient (based on `area_m2`) added along the
    /// freestream, with no moment (AVL's header `CDp`, aero.f `AERO`); 0 for none.
    pub cd_parasite: f64,
}

/// A set of lifting surfaces (and AVL slender bodies) with reference quantities.
#[derive(Debug, Clone, PartialEq)]
pub struct Geometry {
    pub surfaces: Vec<Surface>,
    /// AVL's slender bodies (`BODY`), each a source/doublet line; mirrored
    /// copies are bodies of their own. Only an AVL file gives any.
    pub bodies: Vec<Body>,
    pub reference: Reference,
}

/// A slender body of revolution as AVL 3.52 models it (its `BODY`): a line
/// of nodes from nose to tail, each with the local radius, carrying
/// sources and cross-flow doublets set by the onset flow alone (see
/// [`crate::vlm`] and docs/physics.md §13).
#[derive(Debug, Clone, PartialEq)]
pub struct Body {
    pub name: String,
    /// Nodes, nose to tail, geometry axes, m (at least two).
    pub nodes_m: Vec<Vec3>,
    /// Radius at each node, m (≥ 0).
    pub radii_m: Vec<f64>,
    /// Multiplier on the body's sources and doublets: 1, or ½ for each of the
    /// two halves AVL's `iYsym = 1` makes of a body whose nose is near the
    /// symmetry plane (but not on it) or beyond it (aic.f `SRDSET`, `SDFAC`).
    pub strength: f64,
}

/// The most bodies a geometry may have, mirrored copies included (AVL's `NBMAX`).
pub const MAX_BODIES: usize = 20;
/// The most nodes on one body (AVL's `KLMAX`).
pub const MAX_BODY_NODES: usize = 101;

impl Body {
    /// The body mirrored about the plane `y = y0`.
    pub fn mirrored(&self, y0: f64) -> Body {
        Body {
            name: format!("{} (mirror)", self.name),
            nodes_m: self
                .nodes_m
                .iter()
                .map(|p| Vec3::new(p.x, 2.0 * y0 - p.y, p.z))
                .collect(),
            radii_m: self.radii_m.clone(),
            strength: self.strength,
        }
    }

    fn validate(&self, index: usize) -> Result<(), GeometryError> {
        let at = |field| {
            move || Location {
                body: Some(index),
                field,
                ..Location::default()
            }
        };
        if self.nodes_m.len() > MAX_BODY_NODES {
            return Err(GeometryError::Invalid {
                at: at("nodes_m")(),
                reason: format!(
                    "{} nodes, more than AVL's {MAX_BODY_NODES}",
                    self.nodes_m.len()
                ),
            });
        }
        if self.nodes_m.len() < 2 || self.radii_m.len() != self.nodes_m.len() {
            return Err(GeometryError::TooFew {
                at: at("nodes_m")(),
                value: self.nodes_m.len().min(self.radii_m.len()),
                min: 2,
            });
        }
        for p in &self.nodes_m {
            vec_finite(*p, at("nodes_m"))?;
        }
        for &r in &self.radii_m {
            if !(r.is_finite() && r >= 0.0) {
                return Err(GeometryError::OutOfRange {
                    at: at("radii_m")(),
                    value: r,
                    min: 0.0,
                    max: f64::INFINITY,
                });
            }
        }
        let s = finite(self.strength, at("strength"))?;
        if !(0.0..=1.0).contains(&s) {
            return Err(GeometryError::OutOfRange {
                at: at("strength")(),
                value: s,
                min: 0.0,
                max: 1.0,
            });
        }
        Ok(())
    }
}

/// Limits that keep a lattice affordable.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GeometryLimits {
    /// Most panels (mirrored copies included) a lattice may have.
    pub max_panels: usize,
}

impl Default for GeometryLimits {
    fn default() -> Self {
        GeometryLimits { max_panels: 20_000 }
    }
}

/// Where in a geometry a problem was found: indices and a field name, which
/// the wire layer turns into a JSON pointer.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Location {
    pub surface: Option<usize>,
    /// An AVL body ([`Geometry::bodies`]).
    pub body: Option<usize>,
    pub section: Option<usize>,
    pub control: Option<usize>,
    /// Field name as the domain type spells it (`chord_m`, `spanwise_panels`, …).
    pub field: &'static str,
}

impl std::fmt::Display for Location {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if let Some(s) = self.surface {
            write!(f, "surfaces[{s}].")?;
        }
        if let Some(b) = self.body {
            write!(f, "bodies[{b}].")?;
        }
        if let Some(s) = self.section {
            write!(f, "sections[{s}].")?;
        }
        if let Some(c) = self.control {
            write!(f, "controls[{c}].")?;
        }
        write!(f, "{}", self.field)
    }
}

/// Why a geometry was rejected.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GeometryError {
    #[error("{at}: must be a finite number")]
    NotFinite { at: Location },
    #[error("{at}: must be positive, got {value}")]
    NotPositive { at: Location, value: f64 },
    #[error("{at}: must be within [{min}, {max}], got {value}")]
    OutOfRange {
        at: Location,
        value: f64,
        min: f64,
        max: f64,
    },
    #[error("{at}: must be at least {min}, got {value}")]
    TooFew {
        at: Location,
        value: usize,
        min: usize,
    },
    #[error("{at}: the lattice would have {count} panels, more than the limit of {limit}")]
    TooManyPanels {
        at: Location,
        count: usize,
        limit: usize,
    },
    #[error(
        "{at}: sections must advance along the span (section {section} does not move spanwise from, or turns back on, the one before it)"
    )]
    SectionsOutOfOrder { at: Location, section: usize },
    #[error("{at}: {reason}")]
    Invalid { at: Location, reason: String },
    /// Two surfaces occupy the same place (a copy, or one lying on the
    /// other): the lattice would count the lift twice.
    #[error("{at} overlaps {other}: {reason}")]
    Overlap {
        at: Location,
        /// The other surface (boxed to keep the error small).
        other: Box<Location>,
        reason: String,
    },
}

impl GeometryError {
    /// Where the problem is.
    pub fn location(&self) -> &Location {
        match self {
            GeometryError::NotFinite { at }
            | GeometryError::NotPositive { at, .. }
            | GeometryError::OutOfRange { at, .. }
            | GeometryError::TooFew { at, .. }
            | GeometryError::TooManyPanels { at, .. }
            | GeometryError::SectionsOutOfOrder { at, .. }
            | GeometryError::Invalid { at, .. }
            | GeometryError::Overlap { at, .. } => at,
        }
    }
}

fn finite(value: f64, at: impl Fn() -> Location) -> Result<f64, GeometryError> {
    crate::check::finite(value).map_err(|_| GeometryError::NotFinite { at: at() })
}

fn positive(value: f64, at: impl Fn() -> Location) -> Result<f64, GeometryError> {
    finite(value, &at)?;
    crate::check::positive(value).map_err(|_| GeometryError::NotPositive { at: at(), value })
}

fn vec_finite(v: Vec3, at: impl Fn() -> Location) -> Result<Vec3, GeometryError> {
    if crate::vector::is_finite(&v) {
        Ok(v)
    } else {
        Err(GeometryError::NotFinite { at: at() })
    }
}

/// An AVL spacing parameter must be finite and within −3 … 3 (AVL's range).
fn validate_spacing(s: Spacing, at: impl Fn() -> Location) -> Result<(), GeometryError> {
    if let Spacing::Avl(p) = s {
        finite(p, &at)?;
        if p.abs() > 3.0 {
            return Err(GeometryError::OutOfRange {
                at: at(),
                value: p,
                min: -3.0,
                max: 3.0,
            });
        }
    }
    Ok(())
}

/// Spanwise direction of a segment, projected on the y–z plane.
pub(crate) fn spanwise_yz(a: Vec3, b: Vec3) -> Vec3 {
    Vec3::new(0.0, b.y - a.y, b.z - a.z)
}

impl Surface {
    /// Panels of this surface including its mirrored copy.
    pub fn panel_count(&self) -> usize {
        let copies = if self.mirror_y_m.is_some() { 2 } else { 1 };
        self.chordwise_panels
            .saturating_mul(self.spanwise_panels)
            .saturating_mul(copies)
    }
}

impl Geometry {
    /// The same geometry with every length multiplied by `unit` (metres per
    /// length unit of the source, e.g. 0.0254 for an AVL file in inches):
    /// section leading edges and chords, mirror planes, body nodes and
    /// radii, the reference chord, span and point, and the reference area by
    /// `unit²`. Angles, directions (hinge axes), counts, spacings and
    /// coefficients are unit-free and kept. AVL itself never scales: its
    /// coefficients do not depend on the unit, and neither do sailtrim's; the
    /// dimensional forces and the mass properties do.
    pub fn scaled(&self, unit: f64) -> Geometry {
        let mut g = self.clone();
        for surface in &mut g.surfaces {
            for section in &mut surface.sections {
                section.leading_edge_m *= unit;
                section.chord_m *= unit;
            }
            if let Some(y) = &mut surface.mirror_y_m {
                *y *= unit;
            }
            if let SpanwiseLayout::WholeSurface {
                section_arc: Some(arc),
            } = &mut surface.options.spanwise_layout
            {
                for a in arc {
                    *a *= unit;
                }
            }
        }
        for body in &mut g.bodies {
            for p in &mut body.nodes_m {
                *p *= unit;
            }
            for r in &mut body.radii_m {
                *r *= unit;
            }
        }
        let r = &mut g.reference;
        r.area_m2 *= unit * unit;
        r.chord_m *= unit;
        r.span_m *= unit;
        r.point_m *= unit;
        g
    }

    /// Total panels of the lattice this geometry meshes into.
    pub fn panel_count(&self) -> usize {
        self.surfaces
            .iter()
            .fold(0usize, |n, s| n.saturating_add(s.panel_count()))
    }

    /// Names of all controls, in order of first appearance.
    pub fn control_names(&self) -> Vec<String> {
        let mut names: Vec<String> = Vec::new();
        for surface in &self.surfaces {
            for section in &surface.sections {
                for c in &section.controls {
                    if !names.contains(&c.name) {
                        names.push(c.name.clone());
                    }
                }
            }
        }
        names
    }

    /// Checks every value a lattice depends on; the first problem found is returned.
    pub fn validate(&self, limits: &GeometryLimits) -> Result<(), GeometryError> {
        let reference_at = |field| {
            move || Location {
                field,
                ..Location::default()
            }
        };
        positive(self.reference.area_m2, reference_at("reference.area_m2"))?;
        positive(self.reference.chord_m, reference_at("reference.chord_m"))?;
        positive(self.reference.span_m, reference_at("reference.span_m"))?;
        vec_finite(self.reference.point_m, reference_at("reference.point_m"))?;
        let cdp = finite(
            self.reference.cd_parasite,
            reference_at("reference.cd_parasite"),
        )?;
        if cdp < 0.0 {
            return Err(GeometryError::OutOfRange {
                at: reference_at("reference.cd_parasite")(),
                value: cdp,
                min: 0.0,
                max: f64::INFINITY,
            });
        }
        if self.surfaces.is_empty() {
            return Err(GeometryError::TooFew {
                at: reference_at("surfaces")(),
                value: 0,
                min: 1,
            });
        }
        for (i, surface) in self.surfaces.iter().enumerate() {
            surface.validate(i)?;
        }
        for (i, body) in self.bodies.iter().enumerate() {
            body.validate(i)?;
        }
        if self.bodies.len() > MAX_BODIES {
            return Err(GeometryError::Invalid {
                at: Location {
                    body: Some(MAX_BODIES),
                    ..Location::default()
                },
                reason: format!(
                    "{} bodies (mirror images included), more than AVL's {MAX_BODIES}",
                    self.bodies.len()
                ),
            });
        }
        self.check_reference_scale()?;
        let count = self.panel_count();
        if count > limits.max_panels {
            return Err(GeometryError::TooManyPanels {
                at: reference_at("surfaces")(),
                count,
                limit: limits.max_panels,
            });
        }
        Ok(())
    }
}

impl Geometry {
    /// The largest extent of the sections (leading and trailing edges) and
    /// the bodies (nodes ± radius), metres.
    pub fn size_m(&self) -> f64 {
        let sections = self
            .surfaces
            .iter()
            .flat_map(|s| &s.sections)
            .flat_map(|c| {
                [
                    c.leading_edge_m,
                    c.leading_edge_m + Vec3::new(c.chord_m, 0.0, 0.0),
                ]
            });
        let bodies = self.bodies.iter().flat_map(|b| {
            b.nodes_m
                .iter()
                .zip(&b.radii_m)
                .flat_map(|(p, r)| [p - Vec3::repeat(*r), p + Vec3::repeat(*r)])
        });
        let points = sections.chain(bodies);
        let (mut lo, mut hi) = (Vec3::repeat(f64::INFINITY), Vec3::repeat(f64::NEG_INFINITY));
        for p in points {
            lo = lo.inf(&p);
            hi = hi.sup(&p);
        }
        let extent = hi - lo;
        if crate::vector::is_finite(&extent) {
            extent.max()
        } else {
            0.0
        }
    }

    /// Reference quantities within a factor 10⁶ of the surfaces' own size: one
    /// far out of scale (an AVL `Sref` of 1e-320) makes every coefficient
    /// overflow or vanish, which is a typo, not a design.
    fn check_reference_scale(&self) -> Result<(), GeometryError> {
        const FACTOR: f64 = 1e6;
        let size = self.size_m();
        if size <= 0.0 {
            return Ok(());
        }
        let r = &self.reference;
        for (field, value, scale) in [
            ("reference.area_m2", r.area_m2, size * size),
            ("reference.chord_m", r.chord_m, size),
            ("reference.span_m", r.span_m, size),
        ] {
            let (min, max) = (scale / FACTOR, scale * FACTOR);
            if !(min..=max).contains(&value) {
                return Err(GeometryError::OutOfRange {
                    at: Location {
                        field,
                        ..Location::default()
                    },
                    value,
                    min,
                    max,
                });
            }
        }
        Ok(())
    }
}

impl Surface {
    fn validate(&self, index: usize) -> Result<(), GeometryError> {
        let at = |field| {
            move || Location {
                surface: Some(index),
                field,
                ..Location::default()
            }
        };
        if self.sections.len() < 2 {
            return Err(GeometryError::TooFew {
                at: at("sections")(),
                value: self.sections.len(),
                min: 2,
            });
        }
        for (field, n) in [
            ("chordwise_panels", self.chordwise_panels),
            ("spanwise_panels", self.spanwise_panels),
        ] {
            if n == 0 {
                return Err(GeometryError::TooFew {
                    at: at(field)(),
                    value: n,
                    min: 1,
                });
            }
        }
        let segments = self.sections.len() - 1;
        match &self.options.spanwise_layout {
            SpanwiseLayout::PerSegment(list) => {
                if list.len() != segments {
                    return Err(GeometryError::Invalid {
                        at: at("options.spanwise_layout")(),
                        reason: format!(
                            "{} per-segment strip counts for {segments} segments",
                            list.len()
                        ),
                    });
                }
                let total: usize = list.iter().map(|s| s.strips).sum();
                if total != self.spanwise_panels {
                    return Err(GeometryError::Invalid {
                        at: at("spanwise_panels")(),
                        reason: format!(
                            "{} strips, but the per-segment counts add up to {total}",
                            self.spanwise_panels
                        ),
                    });
                }
                for s in list {
                    validate_spacing(s.spacing, at("options.spanwise_layout"))?;
                }
            }
            SpanwiseLayout::WholeSurface {
                section_arc: Some(arc),
            } if arc.len() != self.sections.len()
                || arc.iter().any(|a| !a.is_finite())
                || arc.windows(2).any(|w| w[1] < w[0]) =>
            {
                return Err(GeometryError::Invalid {
                    at: at("options.spanwise_layout")(),
                    reason: format!(
                        "{} section arc lengths for {} sections; they must be finite and increasing",
                        arc.len(),
                        self.sections.len()
                    ),
                });
            }
            _ if self.spanwise_panels < segments => {
                return Err(GeometryError::TooFew {
                    at: at("spanwise_panels")(),
                    value: self.spanwise_panels,
                    min: segments,
                });
            }
            _ => {}
        }
        validate_spacing(self.chordwise_spacing, at("chordwise_spacing"))?;
        validate_spacing(self.spanwise_spacing, at("spanwise_spacing"))?;
        if let Some(y) = self.mirror_y_m {
            finite(y, at("mirror_y_m"))?;
        }
        if let Some(p) = self.profile_polar {
            for (field, v) in [("profile_polar.cd0", p.cd0), ("profile_polar.cd2", p.cd2)] {
                finite(v, at(field))?;
                // A flat plate across the flow has cd ≈ 2: a section's profile
                // drag beyond MAX_PROFILE_CD is a unit slip, and overflows the loads.
                if !(0.0..=MAX_PROFILE_CD).contains(&v) {
                    return Err(GeometryError::OutOfRange {
                        at: at(field)(),
                        value: v,
                        min: 0.0,
                        max: MAX_PROFILE_CD,
                    });
                }
            }
        }
        let mut previous_dir: Option<Vec3> = None;
        for (k, section) in self.sections.iter().enumerate() {
            section.validate(index, k)?;
            if k == 0 {
                continue;
            }
            let d = spanwise_yz(self.sections[k - 1].leading_edge_m, section.leading_edge_m);
            let scale = self.sections[k - 1].chord_m.max(section.chord_m);
            let out_of_order =
                d.norm() <= 1e-9 * scale || previous_dir.is_some_and(|p| p.dot(&d) <= 0.0);
            if out_of_order {
                return Err(GeometryError::SectionsOutOfOrder {
                    at: Location {
                        surface: Some(index),
                        section: Some(k),
                        field: "leading_edge_m",
                        control: None,
                        body: None,
                    },
                    section: k,
                });
            }
            previous_dir = Some(d);
        }
        Ok(())
    }
}

impl Section {
    fn validate(&self, surface: usize, section: usize) -> Result<(), GeometryError> {
        let at = |field| {
            move || Location {
                surface: Some(surface),
                section: Some(section),
                field,
                control: None,
                body: None,
            }
        };
        vec_finite(self.leading_edge_m, at("leading_edge_m"))?;
        positive(self.chord_m, at("chord_m"))?;
        finite(self.twist_rad, at("twist_deg"))?;
        let f = finite(
            self.options.lift_slope_factor,
            at("options.lift_slope_factor"),
        )?;
        if !(f > 0.0 && f < 2.0) {
            return Err(GeometryError::OutOfRange {
                at: at("options.lift_slope_factor")(),
                value: f,
                min: 0.0,
                max: 2.0,
            });
        }
        self.camber
            .validate()
            .map_err(|reason| GeometryError::Invalid {
                at: at("camber")(),
                reason,
            })?;
        for (c, control) in self.controls.iter().enumerate() {
            let at = |field| {
                move || Location {
                    surface: Some(surface),
                    section: Some(section),
                    control: Some(c),
                    field,
                    body: None,
                }
            };
            if control.name.trim().is_empty() {
                return Err(GeometryError::Invalid {
                    at: at("name")(),
                    reason: "a control needs a name".into(),
                });
            }
            let h = finite(control.hinge_chord_fraction, at("hinge_chord_fraction"))?;
            if !(-1.0..1.0).contains(&h) {
                return Err(GeometryError::OutOfRange {
                    at: at("hinge_chord_fraction")(),
                    value: h,
                    min: -1.0,
                    max: 1.0,
                });
            }
            finite(control.gain, at("gain"))?;
            finite(control.duplicate_sign, at("duplicate_sign"))?;
            if let Some(axis) = control.hinge_axis {
                vec_finite(axis, at("hinge_axis"))?;
                if axis.norm() == 0.0 {
                    return Err(GeometryError::Invalid {
                        at: at("hinge_axis")(),
                        reason: "a hinge axis must not be the zero vector".into(),
                    });
                }
            }
        }
        Ok(())
    }
}
