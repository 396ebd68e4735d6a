//! Meshing a [`Geometry`] into a vortex lattice: strips, panels, horseshoe
//! vortices, control points and flow-tangency normals.
//!
//! Each strip spans two spanwise edges; its panels carry a bound vortex on
//! their ¼-chord line from edge `a` to edge `b` and trailing legs from both ends
//! to +∞ along +x; the flow-tangency condition holds at the ¾-chord point at
//! mid-strip, on a normal rotated by the local twist and camber slope
//! (AVL's small-disturbance convention: the panels stay in the chord plane).

use super::{Camber, Geometry, GeometryError, GeometryLimits, ProfilePolar, Reference, Section};
use super::{Spacing, Surface, spanwise_yz};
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
            reference: geometry.reference,
        };
        for (index, surface) in geometry.surfaces.iter().enumerate() {
            let counts = strip_counts(surface);
            lattice.add_surface(surface, index, false, &counts);
            if let Some(y0) = surface.mirror_y_m {
                // The mirror's sections run in reverse order: it takes the
                // original's shares reversed, so that a tie in the sharing
                // falls on the mirror-image segment.
                let reversed: Vec<usize> = counts.iter().rev().copied().collect();
                lattice.add_surface(&mirror(surface, y0), index, true, &reversed);
            }
        }
        Ok(lattice)
    }

    pub fn panel_count(&self) -> usize {
        self.panels.len()
    }

    /// `∂n/∂δ` of panel `panel` for control `control`.
    pub fn control_normal(&self, panel: usize, control: usize) -> Vec3 {
        self.control_normal[panel * self.controls.len() + control]
    }

    /// Adds `surface` with `counts[k]` strips between its sections `k` and `k + 1`.
    fn add_surface(&mut self, surface: &Surface, source: usize, mirrored: bool, counts: &[usize]) {
        let first_strip = self.strips.len();
        let surface_index = self.surfaces.len();
        let chord_stations =
            chordwise_stations(surface.chordwise_spacing, surface.chordwise_panels);
        for (k, pair) in surface.sections.windows(2).enumerate() {
            let segment = Segment::new(&pair[0], &pair[1], &self.controls);
            for j in 0..counts[k] {
                let t0 = surface.spanwise_spacing.edge(j, counts[k]);
                let t1 = surface.spanwise_spacing.edge(j + 1, counts[k]);
                let tc = surface.spanwise_spacing.control(j, counts[k]);
                self.add_strip(
                    &segment,
                    [t0, tc, t1],
                    &chord_stations,
                    surface,
                    surface_index,
                );
            }
        }
        self.surfaces.push(LatticeSurface {
            name: if mirrored {
                format!("{} (mirror)", surface.name)
            } else {
                surface.name.clone()
            },
            source,
            mirrored,
            first_strip,
            strip_count: self.strips.len() - first_strip,
        });
    }

    fn add_strip(
        &mut self,
        seg: &Segment<'_>,
        [t0, tc, t1]: [f64; 3],
        chord_stations: &[ChordStation],
        surface: &Surface,
        surface_index: usize,
    ) {
        let tm = 0.5 * (t0 + t1);
        let (le_a, c_a) = seg.leading_edge_and_chord(t0);
        let (le_b, c_b) = seg.leading_edge_and_chord(t1);
        let (le_m, c_m) = seg.leading_edge_and_chord(tm);
        // Flow tangency is imposed at the spacing's control station `tc`.
        let (le_c, c_c) = seg.leading_edge_and_chord(tc);
        let twist = seg.a.twist_rad + tc * (seg.b.twist_rad - seg.a.twist_rad);
        let width = spanwise_yz(le_a, le_b).norm();
        let strip_index = self.strips.len();
        let first_panel = self.panels.len();
        let n_controls = self.controls.len();
        for &ChordStation {
            leading: f0,
            trailing: f1,
            vortex: fb,
            control: fc,
        } in chord_stations
        {
            let slope = Camber::blended_slope(&seg.a.camber, &seg.b.camber, tc, fc);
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
                // As AVL: a panel straddling the hinge deflects in
                // proportion to the part of it that lies aft of the hinge.
                let dn = seg.controls[c].as_ref().map_or(Vec3::zeros(), |h| {
                    let aft = ((f1 - h.hinge_fraction(tc)) / (f1 - f0)).clamp(0.0, 1.0);
                    h.axis.cross(&normal) * (h.gain(tc) * aft)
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
        });
    }
}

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
    hinge: [f64; 2],
    gains: [f64; 2],
    axis: Vec3,
}

impl SegmentControl {
    fn hinge_fraction(&self, t: f64) -> f64 {
        self.hinge[0] + t * (self.hinge[1] - self.hinge[0])
    }
    fn gain(&self, t: f64) -> f64 {
        self.gains[0] + t * (self.gains[1] - self.gains[0])
    }
}

impl<'a> Segment<'a> {
    fn new(a: &'a Section, b: &'a Section, names: &[String]) -> Segment<'a> {
        let spanwise = unit_or_zero(spanwise_yz(a.leading_edge_m, b.leading_edge_m));
        let normal = Vec3::x().cross(&spanwise);
        let controls = names
            .iter()
            .map(|name| {
                let ca = a.controls.iter().find(|c| &c.name == name)?;
                let cb = b.controls.iter().find(|c| &c.name == name)?;
                let hinge_point =
                    |s: &Section, h: f64| s.leading_edge_m + Vec3::x() * (h * s.chord_m);
                let axis = ca.hinge_axis.unwrap_or_else(|| {
                    hinge_point(b, cb.hinge_chord_fraction)
                        - hinge_point(a, ca.hinge_chord_fraction)
                });
                Some(SegmentControl {
                    hinge: [ca.hinge_chord_fraction, cb.hinge_chord_fraction],
                    gains: [ca.gain, cb.gain],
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
/// Uniform, sine and negative-sine spacings use the ¼–¾ rule in each panel.
/// Cosine spacing follows AVL exactly: with Δθ = π/(4N+2) and
/// x = ½(1 − cos θ), panel i (1-based) starts at θ = (4i−3)Δθ (the first at
/// the leading edge, the last ending at the trailing edge), has its vortex at
/// (4i−2)Δθ and its control point at 4iΔθ — the arrangement that makes the
/// lattice exact for a flat plate and converge fast on cambered sections and
/// flaps.
fn chordwise_stations(spacing: Spacing, n: usize) -> Vec<ChordStation> {
    let cos_x = |theta: f64| 0.5 * (1.0 - theta.cos());
    (0..n)
        .map(|k| {
            if spacing == Spacing::Cosine {
                let d = std::f64::consts::PI / (4 * n + 2) as f64;
                let i = (k + 1) as f64;
                ChordStation {
                    leading: if k == 0 {
                        0.0
                    } else {
                        cos_x((4.0 * i - 3.0) * d)
                    },
                    trailing: if k + 1 == n {
                        1.0
                    } else {
                        cos_x((4.0 * i + 1.0) * d)
                    },
                    vortex: cos_x((4.0 * i - 2.0) * d),
                    control: cos_x(4.0 * i * d),
                }
            } else {
                let f0 = spacing.edge(k, n);
                let f1 = spacing.edge(k + 1, n);
                ChordStation {
                    leading: f0,
                    trailing: f1,
                    vortex: f0 + 0.25 * (f1 - f0),
                    control: f0 + 0.75 * (f1 - f0),
                }
            }
        })
        .collect()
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
/// that its normal is the mirror image of the original's.
fn mirror(surface: &Surface, y0: f64) -> Surface {
    let sections = surface
        .sections
        .iter()
        .rev()
        .map(|s| {
            let mut m = s.clone();
            m.leading_edge_m.y = 2.0 * y0 - s.leading_edge_m.y;
            for c in &mut m.controls {
                c.gain *= c.duplicate_sign;
                // A rotation axis is a pseudovector: its mirror image keeps the
                // component normal to the mirror plane and flips the others.
                c.hinge_axis = c.hinge_axis.map(|h| Vec3::new(-h.x, h.y, -h.z));
            }
            m
        })
        .collect();
    // Reversing the sections reverses each segment's spacing parameter: a
    // spacing bunched at one end must bunch at the other to stay an image.
    let spanwise_spacing = match surface.spanwise_spacing {
        Spacing::Sine => Spacing::NegativeSine,
        Spacing::NegativeSine => Spacing::Sine,
        s => s,
    };
    Surface {
        sections,
        spanwise_spacing,
        mirror_y_m: None,
        ..surface.clone()
    }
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
