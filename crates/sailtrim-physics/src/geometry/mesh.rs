//! Meshing a [`Geometry`] into a vortex lattice: strips, panels, horseshoe
//! vortices, control points and flow-tangency normals.
//!
//! Each strip spans two spanwise edges; its panels carry a bound vortex on
//! their ¼-chord line from edge `a` to edge `b` and trailing legs from both ends
//! to +∞ along +x; the flow-tangency condition holds at the ¾-chord point at
//! mid-strip, on a normal rotated by the local twist and camber slope
//! (AVL's small-disturbance convention: the panels stay in the chord plane).
//!
//! Between two sections everything is interpolated as AVL's `MAKESURF`
//! (amake.f) does, at the strip's control station `f`: leading edge and
//! chord linearly; the incidence as `atan2` of the linearly interpolated
//! `c·sin θ` and `c·cos θ` (chord-weighted); the camber slope, the `CLAF`
//! factor and the hinge position weighted by chord; a control's gain
//! linearly. The strips of a segment are laid by the surface's
//! [`SpanwiseLayout`].

use super::{
    Body, Camber, CdClPolar, Geometry, GeometryError, GeometryLimits, Location, ProfilePolar,
    Reference,
};
use super::{Section, Spacing, SpanwiseLayout, Surface, avl_blend, spanwise_yz};
use crate::vector::{Vec3, unit_or_zero};

/// One panel of the lattice (geometry axes, metres).
#[derive(Debug, Clone, PartialEq)]
pub struct Panel {
    /// Index of the strip this panel belongs to.
    pub strip: usize,
    /// Bound-vortex start (edge `a`, ¼ of the panel chord).
    pub bound_a: Vec3,
    /// Bound-vortex end (edge `b`).
    pub bound_b: Vec3,
    /// Flow-tangency point (¾ of the panel chord, mid-strip).
    pub control_point: Vec3,
    /// Unit normal at the control point, twist and camber included, controls undeflected.
    pub normal: Vec3,
    /// Panel area, m².
    pub area_m2: f64,
}

impl Panel {
    /// Midpoint of the bound vortex.
    pub fn bound_midpoint(&self) -> Vec3 {
        (self.bound_a + self.bound_b) * 0.5
    }

    /// Where the bound vortex's Kutta–Joukowski force acts: the point of it at
    /// the control point's spanwise station (y–z projection), as AVL's vortex
    /// point. With cosine spanwise spacing that station is not mid-strip, and
    /// taking the velocity there keeps the near-field forces consistent with
    /// the flow-tangency and Trefftz stations.
    pub fn force_point(&self) -> Vec3 {
        let d = self.bound_b - self.bound_a;
        let r = self.control_point - self.bound_a;
        let f = (r.y * d.y + r.z * d.z) / (d.y * d.y + d.z * d.z);
        self.bound_a.lerp(&self.bound_b, f)
    }
}

/// One spanwise strip: a chordwise row of panels.
#[derive(Debug, Clone, PartialEq)]
pub struct Strip {
    /// Index into [`Lattice::surfaces`].
    pub surface: usize,
    /// First panel of the strip; its panels are consecutive.
    pub first_panel: usize,
    pub panel_count: usize,
    /// Leading edge at mid-strip.
    pub leading_edge_m: Vec3,
    /// Chord at mid-strip, m.
    pub chord_m: f64,
    /// Spanwise width in the y–z plane, m.
    pub width_m: f64,
    /// Strip area `chord · width`, m².
    pub area_m2: f64,
    /// Unit spanwise direction (y–z plane), from edge `a` to edge `b`.
    pub spanwise: Vec3,
    /// Unit normal of the chord plane, `x̂ × spanwise`.
    pub normal: Vec3,
    /// (y, z) of the trailing legs at edges `a` and `b`, for the Trefftz plane.
    pub trefftz_a: [f64; 2],
    pub trefftz_b: [f64; 2],
    /// (y, z) of the control station, where the Trefftz-plane wash is sampled.
    pub trefftz_control: [f64; 2],
    /// x of the trailing edge at edges `a` and `b`: where the trailing legs
    /// leave the surface (AVL's `RLE1(1) + CHORD1`, `RLE2(1) + CHORD2`).
    pub trailing_edge_x_m: [f64; 2],
    /// Profile polar of the surface.
    pub profile_polar: Option<ProfilePolar>,
    /// AVL's section CD(CL) polar interpolated to this strip, with AVL's
    /// strip chord (at the control station) and quarter-chord point there,
    /// where its drag acts (aero.f `SFFORC`).
    pub cd_cl: Option<StripCdCl>,
    /// The surface's [`super::SurfaceOptions::sheds_wake`].
    pub sheds_wake: bool,
    /// The surface's [`super::SurfaceOptions::sees_freestream`].
    pub sees_freestream: bool,
    /// The surface's [`super::SurfaceOptions::counts_loads`].
    pub counts_loads: bool,
}

/// A strip's CD(CL) polar and where AVL applies it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StripCdCl {
    pub polar: CdClPolar,
    /// Strip area as AVL takes it: chord at the control station × width, m².
    pub area_m2: f64,
    /// Quarter-chord point at the control station, m.
    pub point_m: Vec3,
}

impl Strip {
    /// Quarter-chord point at mid-strip.
    pub fn quarter_chord_m(&self) -> Vec3 {
        self.leading_edge_m + Vec3::x() * (0.25 * self.chord_m)
    }
}

/// A surface of the lattice: a geometry surface or its mirrored copy.
#[derive(Debug, Clone, PartialEq)]
pub struct LatticeSurface {
    pub name: String,
    /// Index of the geometry surface this came from.
    pub source: usize,
    pub mirrored: bool,
    /// Surfaces of one component see each other without a vortex core: the
    /// geometry surface's [`super::SurfaceOptions::component`], or a
    /// component of its own (shared with its mirror image).
    pub component: usize,
    /// An AVL `iYsym = 1` image ([`super::SurfaceOptions::mirror_is_symmetry_image`]).
    pub symmetry_image: bool,
    pub first_strip: usize,
    pub strip_count: usize,
}

/// The meshed geometry the VLM solves on.
#[derive(Debug, Clone, PartialEq)]
pub struct Lattice {
    pub panels: Vec<Panel>,
    pub strips: Vec<Strip>,
    pub surfaces: Vec<LatticeSurface>,
    /// Control names; column `c` of [`Lattice::control_normal`] belongs to `controls[c]`.
    pub controls: Vec<String>,
    /// `∂n/∂δ` per radian of each control, row-major `[panel * controls.len() + c]`;
    /// zero where a control does not act.
    pub control_normal: Vec<Vec3>,
    /// AVL slender bodies, mirrored copies included (no panels of their own).
    pub bodies: Vec<Body>,
    pub reference: Reference,
}

impl Lattice {
    /// Validates `geometry` and meshes it.
    pub fn new(geometry: &Geometry, limits: &GeometryLimits) -> Result<Lattice, GeometryError> {
        geometry.validate(limits)?;
        let controls = geometry.control_names();
        let mut lattice = Lattice {
            panels: Vec::with_capacity(geometry.panel_count()),
            strips: Vec::new(),
            surfaces: Vec::new(),
            control_normal: Vec::new(),
            controls,
            bodies: geometry.bodies.clone(),
            reference: geometry.reference,
        };
        for (index, surface) in geometry.surfaces.iter().enumerate() {
            let stations = strip_stations(surface).map_err(|reason| GeometryError::Invalid {
                at: Location {
                    surface: Some(index),
                    field: "spanwise_panels",
                    ..Location::default()
                },
                reason,
            })?;
            lattice.add_surface(surface, index, None, &stations);
            if let Some(y0) = surface.mirror_y_m {
                // The mirror's sections run in reverse order, and so do its
                // strips: each is the image of the original's.
                let reversed: Vec<Vec<[f64; 3]>> = stations
                    .iter()
                    .rev()
                    .map(|seg| {
                        seg.iter()
                            .rev()
                            .map(|&[t0, tc, t1]| [1.0 - t1, 1.0 - tc, 1.0 - t0])
                            .collect()
                    })
                    .collect();
                lattice.add_surface(&mirror(surface, y0), index, Some(surface), &reversed);
            }
        }
        check_overlaps(geometry, &lattice)?;
        Ok(lattice)
    }

    pub fn panel_count(&self) -> usize {
        self.panels.len()
    }

    /// `∂n/∂δ` of panel `panel` for control `control`.
    pub fn control_normal(&self, panel: usize, control: usize) -> Vec3 {
        self.control_normal[panel * self.controls.len() + control]
    }

    /// Adds `surface` with the strips `stations[k]` (`[t0, tc, t1]` along
    /// the segment) between its sections `k` and `k + 1`; `original` is the
    /// surface a mirror image was made from.
    fn add_surface(
        &mut self,
        surface: &Surface,
        source: usize,
        original: Option<&Surface>,
        stations: &[Vec<[f64; 3]>],
    ) {
        let first_strip = self.strips.len();
        let surface_index = self.surfaces.len();
        let nseg = surface.sections.len() - 1;
        for (k, pair) in surface.sections.windows(2).enumerate() {
            // AVL takes a control's SgnDup from the first section of the
            // original's interval (amake.f MAKESURF: VREFL from ICL).
            let sign_from = original.map(|o| &o.sections[nseg - 1 - k]);
            let segment = Segment::new(&pair[0], &pair[1], &self.controls, sign_from);
            for &t in &stations[k] {
                self.add_strip(&segment, t, surface, surface_index);
            }
        }
        self.surfaces.push(LatticeSurface {
            name: if original.is_some() {
                format!("{} (mirror)", surface.name)
            } else {
                surface.name.clone()
            },
            source,
            mirrored: original.is_some(),
            component: surface.options.component.unwrap_or(OWN_COMPONENT + source),
            symmetry_image: original.is_some() && surface.options.mirror_is_symmetry_image,
            first_strip,
            strip_count: self.strips.len() - first_strip,
        });
    }

    fn add_strip(
        &mut self,
        seg: &Segment<'_>,
        [t0, tc, t1]: [f64; 3],
        surface: &Surface,
        surface_index: usize,
    ) {
        let tm = 0.5 * (t0 + t1);
        let (le_a, c_a) = seg.leading_edge_and_chord(t0);
        let (le_b, c_b) = seg.leading_edge_and_chord(t1);
        let (le_m, c_m) = seg.leading_edge_and_chord(tm);
        // Flow tangency is imposed at the spacing's control station `tc`.
        let (le_c, c_c) = seg.leading_edge_and_chord(tc);
        let twist = seg.twist(tc);
        let claf = seg.chord_weighted(
            tc,
            seg.a.options.lift_slope_factor,
            seg.b.options.lift_slope_factor,
        );
        let chord_stations =
            chordwise_stations(surface.chordwise_spacing, surface.chordwise_panels, claf);
        let width = spanwise_yz(le_a, le_b).norm();
        let strip_index = self.strips.len();
        let first_panel = self.panels.len();
        let n_controls = self.controls.len();
        let chords = [seg.a.chord_m, seg.b.chord_m, c_c];
        for &ChordStation {
            leading: f0,
            trailing: f1,
            vortex: fb,
            control: fc,
        } in &chord_stations
        {
            let slope = Camber::blended_slope(&seg.a.camber, &seg.b.camber, chords, tc, fc);
            // Nose-up twist tilts the normal aft (towards +x), a camber
            // line rising aft tilts it forward: φ = atan(dz/dx) − twist.
            let phi = slope.atan() - twist;
            let bound_a = le_a + Vec3::x() * (c_a * fb);
            let bound_b = le_b + Vec3::x() * (c_b * fb);
            let normal = panel_normal(seg.normal, phi, bound_b - bound_a);
            self.panels.push(Panel {
                strip: strip_index,
                bound_a,
                bound_b,
                control_point: le_c + Vec3::x() * (c_c * fc),
                normal,
                area_m2: (f1 - f0) * c_m * width,
            });
            for c in 0..n_controls {
                // As AVL (MAKESURF, DCONTROL): a panel deflects in proportion
                // to the part of it that lies on the control, aft of the
                // hinge for a trailing-edge control, ahead of it for a
                // leading-edge one (negative hinge position).
                let dn = seg.controls[c].as_ref().map_or(Vec3::zeros(), |h| {
                    let [from, to] = h.extent(tc, chords);
                    let frac = |x: f64| ((x - f0) / (f1 - f0)).clamp(0.0, 1.0);
                    h.axis.cross(&normal) * (h.gain(tc) * (frac(to) - frac(from)))
                });
                self.control_normal.push(dn);
            }
        }
        self.strips.push(Strip {
            surface: surface_index,
            first_panel,
            panel_count: chord_stations.len(),
            leading_edge_m: le_m,
            chord_m: c_m,
            width_m: width,
            area_m2: c_m * width,
            spanwise: seg.spanwise,
            normal: seg.normal,
            trefftz_a: [le_a.y, le_a.z],
            trefftz_b: [le_b.y, le_b.z],
            trefftz_control: [le_c.y, le_c.z],
            trailing_edge_x_m: [le_a.x + c_a, le_b.x + c_b],
            profile_polar: surface.profile_polar,
            cd_cl: seg.cd_cl(tc).map(|polar| StripCdCl {
                polar,
                area_m2: c_c * width,
                point_m: le_c + Vec3::x() * (0.25 * c_c),
            }),
            sheds_wake: surface.options.sheds_wake,
            sees_freestream: surface.options.sees_freestream,
            counts_loads: surface.options.counts_loads,
        });
    }
}

/// Component numbers of surfaces without one start here, far above any
/// that a file gives.
const OWN_COMPONENT: usize = 1 << 40;

/// Unit normal of a panel whose cambered, twisted chord line is tilted by
/// `phi` (rising aft for φ > 0) from the chord plane of normal `plane_normal`,
/// with bound vortex `bound`: AVL's ENCALC (amake.f) takes the normal ⊥ the
/// tilted chord vector `EC = x̂·cos φ + n·sin φ` and the panel's own bound
/// leg `EB`. On a tapered wing the bound legs away from the quarter chord
/// are swept, and the normal of a cambered panel then leans spanwise
/// (`n_y ∝ sin φ · EB_x`): only a sideways air velocity (sideslip, a yaw
/// rate acting on surfaces ahead or behind the reference point) feels it.
fn panel_normal(plane_normal: Vec3, phi: f64, bound: Vec3) -> Vec3 {
    let chord = Vec3::x() * phi.cos() + plane_normal * phi.sin();
    let n = unit_or_zero(chord.cross(&unit_or_zero(bound)));
    if n == Vec3::zeros() {
        plane_normal * phi.cos() - Vec3::x() * phi.sin()
    } else {
        n
    }
}

/// The part of a surface between two consecutive sections.
struct Segment<'a> {
    a: &'a Section,
    b: &'a Section,
    spanwise: Vec3,
    normal: Vec3,
    /// Per lattice control: the hinge data if both sections carry it.
    controls: Vec<Option<SegmentControl>>,
}

struct SegmentControl {
    /// Signed hinge fractions at the two sections (negative: leading-edge control).
    hinge: [f64; 2],
    gains: [f64; 2],
    axis: Vec3,
}

impl SegmentControl {
    /// The chord fractions `[from, to]` the control covers at station `t`:
    /// AVL interpolates the hinge as a length, `c_a h_a (1 − t) + c_b h_b t`,
    /// and its sign picks a trailing-edge (h ≥ 0: h … 1) or leading-edge
    /// (h < 0: 0 … −h) control (amake.f MAKESURF, XHD).
    fn extent(&self, t: f64, [ca, cb, c]: [f64; 3]) -> [f64; 2] {
        let xhd = ca * self.hinge[0] * (1.0 - t) + cb * self.hinge[1] * t;
        if xhd >= 0.0 {
            [xhd / c, 1.0]
        } else {
            [0.0, -xhd / c]
        }
    }
    fn gain(&self, t: f64) -> f64 {
        self.gains[0] + t * (self.gains[1] - self.gains[0])
    }
}

impl<'a> Segment<'a> {
    /// `sign_from`: for a mirror image, the original section whose SgnDup
    /// multiplies the gains.
    fn new(
        a: &'a Section,
        b: &'a Section,
        names: &[String],
        sign_from: Option<&Section>,
    ) -> Segment<'a> {
        let spanwise = unit_or_zero(spanwise_yz(a.leading_edge_m, b.leading_edge_m));
        let normal = Vec3::x().cross(&spanwise);
        let controls = names
            .iter()
            .map(|name| {
                let ca = a.controls.iter().find(|c| &c.name == name)?;
                let cb = b.controls.iter().find(|c| &c.name == name)?;
                // AVL's default hinge vector runs along the hinge line, the
                // hinge taken at |h|·c (MAKESURF).
                let hinge_point =
                    |s: &Section, h: f64| s.leading_edge_m + Vec3::x() * (h.abs() * s.chord_m);
                let axis = ca.hinge_axis.unwrap_or_else(|| {
                    hinge_point(b, cb.hinge_chord_fraction)
                        - hinge_point(a, ca.hinge_chord_fraction)
                });
                let sign = match sign_from {
                    None => 1.0,
                    Some(s) => s
                        .controls
                        .iter()
                        .find(|c| &c.name == name)
                        .map_or(1.0, |c| c.duplicate_sign),
                };
                Some(SegmentControl {
                    hinge: [ca.hinge_chord_fraction, cb.hinge_chord_fraction],
                    gains: [ca.gain * sign, cb.gain * sign],
                    axis: unit_or_zero(axis),
                })
            })
            .collect();
        Segment {
            a,
            b,
            spanwise,
            normal,
            controls,
        }
    }

    fn leading_edge_and_chord(&self, t: f64) -> (Vec3, f64) {
        (
            self.a.leading_edge_m.lerp(&self.b.leading_edge_m, t),
            self.a.chord_m + t * (self.b.chord_m - self.a.chord_m),
        )
    }

    /// Incidence at `t`: `atan2` of the interpolated chord projections
    /// (amake.f MAKESURF: "incidence angle is set by ATAN of chord
    /// projections, not by linear interpolation of AINC").
    fn twist(&self, t: f64) -> f64 {
        let (ca, cb) = (self.a.chord_m, self.b.chord_m);
        let (sa, cosa) = self.a.twist_rad.sin_cos();
        let (sb, cosb) = self.b.twist_rad.sin_cos();
        let sin = ca * sa + t * (cb * sb - ca * sa);
        let cos = ca * cosa + t * (cb * cosb - ca * cosa);
        sin.atan2(cos)
    }

    /// The CD(CL) polar at `t`: AVL interpolates the six numbers linearly,
    /// a section without a polar counting as zeros, and the strip has a
    /// polar when the interpolated minimum drag is not zero (MAKESURF, CLCD).
    fn cd_cl(&self, t: f64) -> Option<CdClPolar> {
        let (a, b) = (self.a.options.cd_cl_polar, self.b.options.cd_cl_polar);
        if a.is_none() && b.is_none() {
            return None;
        }
        let pa = a.map_or([0.0; 6], CdClPolar::to_array);
        let pb = b.map_or([0.0; 6], CdClPolar::to_array);
        let mut p = [0.0; 6];
        for k in 0..6 {
            p[k] = (1.0 - t) * pa[k] + t * pb[k];
        }
        (p[3] != 0.0).then(|| CdClPolar::from_array(p))
    }

    /// `(1 − t)(c_a/c)·va + t(c_b/c)·vb` (MAKESURF's CLAFC, SLOPEC).
    fn chord_weighted(&self, t: f64, va: f64, vb: f64) -> f64 {
        let (ca, cb) = (self.a.chord_m, self.b.chord_m);
        let c = ca + t * (cb - ca);
        (1.0 - t) * (ca / c) * va + t * (cb / c) * vb
    }
}

/// Chordwise positions (fractions of the local chord) of one panel row.
#[derive(Debug, Clone, Copy, PartialEq)]
struct ChordStation {
    leading: f64,
    trailing: f64,
    vortex: f64,
    control: f64,
}

/// Chordwise panel edges, bound-vortex and control-point positions.
///
/// Uniform, cosine and AVL spacings are AVL's `CSPACER` (sgutil.f) with the
/// strip's `CLAF` factor: for cosine, with Δθ = π/(4N+2) and
/// x = ½(1 − cos θ), panel i (1-based) starts at θ = (4i−3)Δθ (the first at
/// the leading edge, the last ending at the trailing edge), has its vortex at
/// (4i−2)Δθ and its control point at (4i−2+2·CLAF)Δθ — the arrangement that
/// makes the lattice exact for a flat plate and converge fast on cambered
/// sections and flaps; uniform puts them at ¼ and ½ + ¼·CLAF... of each
/// panel (¾ for CLAF 1). Sine and negative-sine spacings (not AVL's) use the
/// ¼–¾ rule in each panel.
fn chordwise_stations(spacing: Spacing, n: usize, claf: f64) -> Vec<ChordStation> {
    let parameter = match spacing {
        Spacing::Uniform => 0.0,
        Spacing::Cosine => 1.0,
        Spacing::Avl(p) => p,
        Spacing::Sine | Spacing::NegativeSine => {
            return (0..n)
                .map(|k| {
                    let f0 = spacing.edge(k, n);
                    let f1 = spacing.edge(k + 1, n);
                    ChordStation {
                        leading: f0,
                        trailing: f1,
                        vortex: f0 + 0.25 * (f1 - f0),
                        control: f0 + 0.75 * (f1 - f0),
                    }
                })
                .collect();
        }
    };
    cspacer(n, parameter, claf)
}

/// sgutil.f `CSPACER`: AVL's chordwise stations for spacing parameter `p`.
fn cspacer(n: usize, p: f64, claf: f64) -> Vec<ChordStation> {
    use std::f64::consts::PI;
    let [f0, f1, f2] = avl_blend(p);
    let dth1 = PI / (4 * n + 2) as f64;
    let dth2 = 0.5 * PI / (4 * n + 1) as f64;
    let dxc0 = 1.0 / (4 * n) as f64;
    let point = |i: usize| {
        // [panel start, vortex, control] of panel i (1-based).
        let xc0 = (4 * i - 4) as f64 * dxc0;
        let uniform = [xc0, xc0 + dxc0, xc0 + dxc0 + 2.0 * dxc0 * claf];
        let th1 = (4 * i - 3) as f64 * dth1;
        let c = |th: f64| 0.5 * (1.0 - th.cos());
        let cosine = [c(th1), c(th1 + dth1), c(th1 + dth1 + 2.0 * dth1 * claf)];
        let sine = if p > 0.0 {
            let th2 = (4 * i - 3) as f64 * dth2;
            let f = |th: f64| 1.0 - th.cos();
            [f(th2), f(th2 + dth2), f(th2 + dth2 + 2.0 * dth2 * claf)]
        } else {
            let th2 = (4 * i - 4) as f64 * dth2;
            [
                th2.sin(),
                (th2 + dth2).sin(),
                (th2 + dth2 + 2.0 * dth2 * claf).sin(),
            ]
        };
        let mut out = [0.0; 3];
        for k in 0..3 {
            out[k] = f0 * uniform[k] + f1 * cosine[k] + f2 * sine[k];
        }
        out
    };
    let pts: Vec<[f64; 3]> = (1..=n).map(point).collect();
    (0..n)
        .map(|k| ChordStation {
            leading: if k == 0 { 0.0 } else { pts[k][0] },
            trailing: if k + 1 == n { 1.0 } else { pts[k + 1][0] },
            vortex: pts[k][1],
            control: pts[k][2],
        })
        .collect()
}

/// The strips of every segment of `surface`: `[t0, tc, t1]` (edges and
/// control station) as fractions along the segment. An error says why AVL's
/// whole-surface layout cannot be aligned with the sections.
fn strip_stations(surface: &Surface) -> Result<Vec<Vec<[f64; 3]>>, String> {
    let per_segment = |counts: &[(usize, Spacing)]| {
        counts
            .iter()
            .map(|&(n, sp)| {
                (0..n)
                    .map(|j| [sp.edge(j, n), sp.control(j, n), sp.edge(j + 1, n)])
                    .collect()
            })
            .collect()
    };
    match &surface.options.spanwise_layout {
        SpanwiseLayout::SharedBySpan => {
            let counts: Vec<(usize, Spacing)> = strip_counts(surface)
                .into_iter()
                .map(|n| (n, surface.spanwise_spacing))
                .collect();
            Ok(per_segment(&counts))
        }
        SpanwiseLayout::PerSegment(list) => {
            let counts: Vec<(usize, Spacing)> =
                list.iter().map(|s| (s.strips, s.spacing)).collect();
            Ok(per_segment(&counts))
        }
        SpanwiseLayout::WholeSurface { section_arc } => {
            whole_surface_stations(surface, section_arc.as_deref())
        }
    }
}

/// AVL's surface-wide spanwise layout (amake.f MAKESURF, `NVS > 0`): the
/// spacing laid once over the whole y–z arc length, then the node nearest
/// each interior section moved onto it by stretching the nodes on either
/// side ("fudged ... so that nodes match up exactly with interior sections").
/// The arc is `section_arc` when given (AVL's `YZLEN`, measured before
/// `SCALE`), else the sections' own y–z arc length.
fn whole_surface_stations(
    surface: &Surface,
    section_arc: Option<&[f64]>,
) -> Result<Vec<Vec<[f64; 3]>>, String> {
    let secs = &surface.sections;
    let nsec = secs.len();
    let yz: Vec<f64> = match section_arc {
        Some(arc) if arc.len() == nsec => arc.to_vec(),
        Some(arc) => {
            return Err(format!(
                "{} section arc lengths for {nsec} sections",
                arc.len()
            ));
        }
        None => {
            let mut yz = vec![0.0; nsec];
            for k in 1..nsec {
                yz[k] = yz[k - 1]
                    + spanwise_yz(secs[k - 1].leading_edge_m, secs[k].leading_edge_m).norm();
            }
            yz
        }
    };
    let n = surface.spanwise_panels;
    let sp = surface.spanwise_spacing;
    let total = yz[nsec - 1];
    let mut ypt: Vec<f64> = (0..=n).map(|i| total * sp.edge(i, n)).collect();
    let mut ycp: Vec<f64> = (0..n).map(|i| total * sp.control(i, n)).collect();
    let npt = n + 1;
    let mut loc = vec![0usize; nsec];
    for k in 1..nsec - 1 {
        let mut best = 1.0e9;
        for (i, &y) in ypt.iter().enumerate() {
            let d = (yz[k] - y).abs();
            if d < best {
                best = d;
                loc[k] = i;
            }
        }
    }
    loc[nsec - 1] = npt - 1;
    let too_few = |k: usize| {
        format!(
            "cannot align the {n} spanwise strips with section {k}: two sections fall on the same              strip edge (AVL stops here too; give more strips)"
        )
    };
    for k in 1..nsec - 1 {
        let (i1, i2) = (loc[k - 1], loc[k]);
        if i1 == i2 {
            return Err(too_few(k));
        }
        let y1 = ypt[i1];
        let scale = (yz[k] - yz[k - 1]) / (ypt[i2] - ypt[i1]);
        for y in &mut ypt[i1..i2] {
            *y = yz[k - 1] + scale * (*y - y1);
        }
        for y in &mut ycp[i1..i2] {
            *y = yz[k - 1] + scale * (*y - y1);
        }
        let (i1, i2) = (loc[k], loc[k + 1]);
        if i1 == i2 {
            return Err(too_few(k));
        }
        let y1 = ypt[i1];
        let scale = (ypt[i2] - yz[k]) / (ypt[i2] - ypt[i1]);
        for y in &mut ypt[i1..i2] {
            *y = yz[k] + scale * (*y - y1);
        }
        for y in &mut ycp[i1..i2] {
            *y = yz[k] + scale * (*y - y1);
        }
    }
    Ok((0..nsec - 1)
        .map(|k| {
            let (l, r) = (loc[k], loc[k + 1]);
            let span = ypt[r] - ypt[l];
            (l..r)
                .map(|i| {
                    let f = |y: f64| (y - ypt[l]) / span;
                    [f(ypt[i]), f(ycp[i]), f(ypt[i + 1])]
                })
                .collect()
        })
        .collect())
}

/// The strips of each segment of `surface`, shared by span.
fn strip_counts(surface: &Surface) -> Vec<usize> {
    let spans: Vec<f64> = surface
        .sections
        .windows(2)
        .map(|w| spanwise_yz(w[0].leading_edge_m, w[1].leading_edge_m).norm())
        .collect();
    share_strips(surface.spanwise_panels, &spans)
}

/// Shares `total` strips among segments in proportion to their span, at least one each.
fn share_strips(total: usize, spans: &[f64]) -> Vec<usize> {
    let sum: f64 = spans.iter().sum();
    let n = spans.len();
    let mut counts: Vec<usize> = spans
        .iter()
        .map(|s| ((total as f64) * s / sum).round().max(1.0) as usize)
        .collect();
    // Round-off can leave the sum a strip or two off `total`: adjust the
    // segments whose share per strip is worst.
    while counts.iter().sum::<usize>() > total {
        let k = (0..n)
            .filter(|&k| counts[k] > 1)
            .max_by(|&i, &j| {
                (counts[i] as f64 / spans[i]).total_cmp(&(counts[j] as f64 / spans[j]))
            })
            .unwrap_or(0);
        counts[k] -= 1;
    }
    while counts.iter().sum::<usize>() < total {
        let k = (0..n)
            .max_by(|&i, &j| {
                (spans[i] / counts[i] as f64).total_cmp(&(spans[j] / counts[j] as f64))
            })
            .unwrap_or(0);
        counts[k] += 1;
    }
    counts
}

/// The mirror image of `surface` about `y = y0`, sections in reverse order so
/// that its normal is the mirror image of the original's. Control gains are
/// left as they are: the SgnDup of the original's interval is applied per
/// segment (see [`Lattice::add_surface`]).
fn mirror(surface: &Surface, y0: f64) -> Surface {
    let sections = surface
        .sections
        .iter()
        .rev()
        .map(|s| {
            let mut m = s.clone();
            m.leading_edge_m.y = 2.0 * y0 - s.leading_edge_m.y;
            for c in &mut m.controls {
                // A rotation axis is a pseudovector: its mirror image keeps the
                // component normal to the mirror plane and flips the others.
                c.hinge_axis = c.hinge_axis.map(|h| Vec3::new(-h.x, h.y, -h.z));
            }
            m
        })
        .collect();
    // Reversing the sections reverses each segment's spacing parameter: a
    // spacing bunched at one end must bunch at the other to stay an image.
    Surface {
        sections,
        spanwise_spacing: surface.spanwise_spacing.reversed(),
        mirror_y_m: None,
        ..surface.clone()
    }
}

/// Refuses two surfaces that occupy the same place: a control point of one
/// lying on a segment of another (coplanar within 1e-6 of the chord, inside
/// its outline). A surface and its own mirror image are not compared, and
/// neither are surfaces that merely touch along an edge.
fn check_overlaps(geometry: &Geometry, lattice: &Lattice) -> Result<(), GeometryError> {
    struct Quad {
        corners: [Vec3; 4],
        normal: Vec3,
        scale: f64,
    }
    let mut quads: Vec<(usize, Quad)> = Vec::new();
    for (index, surface) in geometry.surfaces.iter().enumerate() {
        let mut add = |sections: &[Section]| {
            for w in sections.windows(2) {
                let (a, b) = (&w[0], &w[1]);
                let corners = [
                    a.leading_edge_m,
                    a.leading_edge_m + Vec3::x() * a.chord_m,
                    b.leading_edge_m + Vec3::x() * b.chord_m,
                    b.leading_edge_m,
                ];
                let normal =
                    unit_or_zero((corners[2] - corners[0]).cross(&(corners[3] - corners[1])));
                quads.push((
                    index,
                    Quad {
                        corners,
                        normal,
                        scale: a.chord_m.max(b.chord_m),
                    },
                ));
            }
        };
        add(&surface.sections);
        if let Some(y0) = surface.mirror_y_m {
            add(&mirror(surface, y0).sections);
        }
    }
    let inside = |q: &Quad, p: Vec3| {
        let d = (p - q.corners[0]).dot(&q.normal);
        if d.abs() > 1e-6 * q.scale {
            return false;
        }
        // Inside the (convex) outline: the same side of every edge.
        let mut sign = 0.0;
        for k in 0..4 {
            let e = q.corners[(k + 1) % 4] - q.corners[k];
            let s = e.cross(&(p - q.corners[k])).dot(&q.normal);
            if s.abs() <= 1e-9 * q.scale * q.scale {
                return false;
            }
            if sign == 0.0 {
                sign = s.signum();
            } else if s.signum() != sign {
                return false;
            }
        }
        true
    };
    for panel in &lattice.panels {
        let strip = &lattice.strips[panel.strip];
        let own = lattice.surfaces[strip.surface].source;
        for (other, q) in &quads {
            if *other != own && inside(q, panel.control_point) {
                let at = |s: usize| Location {
                    surface: Some(s),
                    field: "sections",
                    ..Location::default()
                };
                return Err(GeometryError::Overlap {
                    at: at(own.min(*other)),
                    other: Box::new(at(own.max(*other))),
                    reason: format!(
                        "surfaces \"{}\" and \"{}\" lie on each other (a control point of one is on the other), \
                         so their lift would be counted twice",
                        geometry.surfaces[own].name, geometry.surfaces[*other].name
                    ),
                });
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn strips_are_shared_in_proportion_to_span() {
        assert_eq!(share_strips(10, &[1.0, 1.0]), vec![5, 5]);
        assert_eq!(share_strips(10, &[3.0, 1.0]).iter().sum::<usize>(), 10);
        assert_eq!(share_strips(3, &[10.0, 0.01, 0.01]), vec![1, 1, 1]);
    }
}
