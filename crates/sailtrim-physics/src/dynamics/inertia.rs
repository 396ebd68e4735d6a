//! The sail's mass properties for the dynamics: mass, centre of mass and the
//! inertia tensor about the centre of mass, in geometry axes (x aft, y from
//! the tether end to the tip, z the wing normal).
//!
//! Three sources, in order of preference:
//! - the caller's six components `[Ixx, Iyy, Izz, Ixy, Ixz, Iyz]` about the
//!   CM, with AVL's sign convention for the products: `Ixy = ∫x·y dm`, so the
//!   tensor is `[[Ixx, −Ixy, −Ixz], [−Ixy, Iyy, −Iyz], [−Ixz, −Iyz, Izz]]`;
//! - the text of an AVL `.mass` file, summed as AVL's `MASGET` (amass.f)
//!   does: `Lunit = 0.0254 m` says one file length is 0.0254 of the named
//!   unit (likewise `Munit`, `Tunit`); masses, positions and inertias are
//!   scaled by them, and `g =` and `rho =` are in the *named* units, as AVL
//!   reads them (not scaled by `Lunit`). The names (m, cm, mm, km, in, ft,
//!   yd; kg, g, slug, lbm; s, ms, min) convert the result to SI, and
//!   [`AvlMass::length_unit_m`] is the file length in metres, by which the
//!   geometry of the AVL file (written in the same lengths) is scaled;
//!   `*` and `+` lines set per-column multipliers and adders for the rows
//!   after them; each data row is `mass x y z [Ixx Iyy Izz [Ixy Ixz Iyz]]`
//!   (the item's own inertia about its own centre), and the rows add up by
//!   the parallel-axis theorem. Comments start with `#` or `!` (also after
//!   the numbers on a row). Unlike AVL, which skips a bad line with a
//!   warning, a line that is not understood is an error naming it;
//! - an estimate from the planform when neither is given: the sail's mass
//!   spread uniformly over the lattice's strip areas (each strip a thin
//!   rectangle of its chord and width), taken about the given CM by the
//!   parallel-axis theorem. Real sails with ballast near the CM have less
//!   inertia than this, so the estimate is flagged.
//!
//! Parsing reads a `&str`; this module opens no file.

use nalgebra::Matrix3;

use crate::geometry::mesh::Lattice;
use crate::vector::Vec3;

/// Where the inertia came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InertiaSource {
    /// The caller's tensor.
    Given,
    /// Summed from an AVL `.mass` file.
    AvlMassFile,
    /// Estimated from the planform and mass: flag it to the user.
    PlanformEstimate,
}

/// Mass properties of the sail about its centre of mass, geometry axes, SI.
#[derive(Debug, Clone, PartialEq)]
pub struct Inertia {
    pub mass_kg: f64,
    /// Centre of mass, geometry axes, m.
    pub center_of_mass_m: Vec3,
    /// `[Ixx, Iyy, Izz, Ixy, Ixz, Iyz]` about the CM, kg·m², products as
    /// `+∫x·y dm` (AVL's convention, see the module docs).
    pub components_kg_m2: [f64; 6],
    pub source: InertiaSource,
}

/// What the caller gives for the inertia.
#[derive(Debug, Clone, PartialEq, Default)]
pub enum InertiaInput {
    /// `[Ixx, Iyy, Izz, Ixy, Ixz, Iyz]` about the CM, geometry axes, kg·m².
    Components([f64; 6]),
    /// The text of an AVL `.mass` file.
    AvlMass(String),
    /// Nothing: estimate from the planform.
    #[default]
    Estimate,
}

/// What an AVL `.mass` file holds once summed.
#[derive(Debug, Clone, PartialEq)]
pub struct AvlMass {
    pub inertia: Inertia,
    /// `g` of the file, m/s² (AVL's default 1 in the named units when absent).
    pub gravity_mps2: f64,
    /// `rho` of the file, kg/m³ (AVL's default 1 in the named units when absent).
    pub density_kg_m3: f64,
    /// One length of the file (and of its AVL geometry) in metres: `Lunit`
    /// times its unit's metres (1 when absent).
    pub length_unit_m: f64,
    /// Number of data rows summed.
    pub rows: usize,
}

/// Why mass properties were refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum InertiaError {
    #[error("mass file line {line}: {reason}")]
    MassFile { line: usize, reason: String },
    #[error("the mass file has no item with mass")]
    NoMass,
    #[error("inertia_kg_m2: {0}")]
    NotPhysical(String),
}

impl Inertia {
    /// The tensor about the CM in geometry axes, kg·m².
    pub fn tensor_geometry(&self) -> Matrix3<f64> {
        let [ixx, iyy, izz, ixy, ixz, iyz] = self.components_kg_m2;
        Matrix3::new(ixx, -ixy, -ixz, -ixy, iyy, -iyz, -ixz, -iyz, izz)
    }

    /// The tensor in sail body axes F (x forward, y towards the tether end,
    /// z normal): G → F is the half-turn `diag(−1, −1, 1)`, so `I_F = P·I_G·P`.
    pub fn tensor_body(&self) -> Matrix3<f64> {
        let p = Matrix3::from_diagonal(&Vec3::new(-1.0, -1.0, 1.0));
        p * self.tensor_geometry() * p
    }

    /// Checks that the tensor is a physical one: finite, symmetric positive
    /// definite, and its principal moments obey the triangle inequality.
    pub fn validate(&self) -> Result<(), InertiaError> {
        if !(self.mass_kg.is_finite() && self.mass_kg > 0.0) {
            return Err(InertiaError::NotPhysical(format!(
                "the mass must be positive, got {}",
                self.mass_kg
            )));
        }
        if self.components_kg_m2.iter().any(|c| !c.is_finite()) {
            return Err(InertiaError::NotPhysical(
                "every component must be finite".into(),
            ));
        }
        let t = self.tensor_geometry();
        let e = t.symmetric_eigenvalues();
        let (lo, hi) = (e.min(), e.max());
        if lo <= 1e-12 * hi.max(f64::MIN_POSITIVE) {
            return Err(InertiaError::NotPhysical(format!(
                "the tensor must be positive definite (principal moments {:.4e}, {:.4e}, {:.4e} kg·m²)",
                e[0], e[1], e[2]
            )));
        }
        let sum = e.sum();
        if e.iter().any(|&m| m > 0.5 * sum * (1.0 + 1e-9)) {
            return Err(InertiaError::NotPhysical(format!(
                "no body has these principal moments: one ({:.4e} kg·m²) exceeds the sum of the other two",
                hi
            )));
        }
        Ok(())
    }
}

/// Mass properties from the caller's input, the sail's mass and CM and (for
/// the estimate) its lattice.
pub fn resolve(
    input: &InertiaInput,
    mass_kg: f64,
    center_of_mass_m: Vec3,
    lattice: Option<&Lattice>,
) -> Result<Inertia, InertiaError> {
    let inertia = match input {
        InertiaInput::Components(c) => Inertia {
            mass_kg,
            center_of_mass_m,
            components_kg_m2: *c,
            source: InertiaSource::Given,
        },
        InertiaInput::AvlMass(text) => parse_avl_mass(text)?.inertia,
        InertiaInput::Estimate => match lattice {
            Some(l) => planform_estimate(l, mass_kg, center_of_mass_m),
            None => {
                return Err(InertiaError::NotPhysical(
                    "a sail without a lattice (the derivative model) needs inertia_kg_m2 or an AVL mass file".into(),
                ));
            }
        },
    };
    inertia.validate()?;
    Ok(inertia)
}

/// The planform estimate of the module docs.
pub fn planform_estimate(lattice: &Lattice, mass_kg: f64, center_of_mass_m: Vec3) -> Inertia {
    let area: f64 = lattice.strips.iter().map(|s| s.area_m2).sum();
    let mut t = Matrix3::zeros();
    for s in &lattice.strips {
        let m = mass_kg * s.area_m2 / area;
        // Thin rectangle: chord along x̂_c, width along the strip's span.
        let centre = s.leading_edge_m + Vec3::new(0.5 * s.chord_m, 0.0, 0.0);
        let span = s.spanwise.try_normalize(0.0).unwrap_or_else(Vec3::y);
        let chord_dir = Vec3::x();
        let (c2, w2) = (s.chord_m * s.chord_m, s.width_m * s.width_m);
        // Second moments about the strip centre: ∫ρρᵀ dm.
        let second = chord_dir * chord_dir.transpose() * (m * c2 / 12.0)
            + span * span.transpose() * (m * w2 / 12.0);
        let own = Matrix3::identity() * second.trace() - second;
        let d = centre - center_of_mass_m;
        t += own + (Matrix3::identity() * d.dot(&d) - d * d.transpose()) * m;
    }
    Inertia {
        mass_kg,
        center_of_mass_m,
        components_kg_m2: [
            t[(0, 0)],
            t[(1, 1)],
            t[(2, 2)],
            -t[(0, 1)],
            -t[(0, 2)],
            -t[(1, 2)],
        ],
        source: InertiaSource::PlanformEstimate,
    }
}

/// Sums an AVL `.mass` file (see the module docs).
pub fn parse_avl_mass(text: &str) -> Result<AvlMass, InertiaError> {
    let mut fac = [1.0; 10];
    let mut add = [0.0; 10];
    let (mut unit_l, mut unit_m) = (1.0, 1.0);
    // The SI value of each named unit (m, kg, s when unnamed).
    let (mut name_l, mut name_m, mut name_t) = (1.0, 1.0, 1.0);
    let (mut gee, mut rho) = (1.0, 1.0);
    let mut s_m = 0.0;
    let mut s_x = Vec3::zeros();
    let mut s_xx = Matrix3::<f64>::zeros();
    let mut s_i = [0.0; 6];
    let mut rows = 0;
    for (k, raw) in text.lines().enumerate() {
        let line = k + 1;
        let err = |reason: String| InertiaError::MassFile { line, reason };
        let first = raw.chars().next();
        if matches!(first, Some('#') | Some('!')) {
            continue;
        }
        let body = raw.split('!').next().unwrap_or("").trim();
        if body.is_empty() {
            continue;
        }
        if let Some(rest) = body.strip_prefix('*').or_else(|| body.strip_prefix('+')) {
            let values = numbers(rest).map_err(err)?;
            if values.len() > 10 {
                return Err(InertiaError::MassFile {
                    line,
                    reason: format!("at most 10 columns, got {}", values.len()),
                });
            }
            let target = if body.starts_with('*') {
                &mut fac
            } else {
                &mut add
            };
            target[..values.len()].copy_from_slice(&values);
            continue;
        }
        if let Some(eq) = body.find('=') {
            let key = body[..eq].trim();
            let mut words = body[eq + 1..].split_whitespace();
            let value = words
                .next()
                .ok_or_else(|| err(format!("no value after \"{key} =\"")))
                .and_then(|v| number(v).map_err(err))?;
            let mut unit = |table: &[(&str, f64)], what: &str| match words.next() {
                None => Ok(1.0),
                Some(name) => table
                    .iter()
                    .find(|(n, _)| *n == name)
                    .map(|(_, si)| *si)
                    .ok_or_else(|| {
                        err(format!(
                            "unknown {what} unit \"{name}\" (known: {})",
                            table.iter().map(|(n, _)| *n).collect::<Vec<_>>().join(", ")
                        ))
                    }),
            };
            // AVL matches these keys as substrings of the text before "=",
            // in this order (MASGET); "g" last but one, as there.
            if key.contains("Lunit") {
                unit_l = value;
                name_l = unit(LENGTH_UNITS, "length")?;
            } else if key.contains("Munit") {
                unit_m = value;
                name_m = unit(MASS_UNITS, "mass")?;
            } else if key.contains("Tunit") {
                // Its value scales no data of the file.
                name_t = unit(TIME_UNITS, "time")?;
            } else if key.contains('g') {
                gee = value;
            } else if key.contains("rho") {
                rho = value;
            } else {
                return Err(err(format!("unknown parameter \"{key}\"")));
            }
            if !(value.is_finite() && value > 0.0) {
                return Err(err(format!("\"{key}\" must be positive, got {value}")));
            }
            continue;
        }
        let values = numbers(body).map_err(err)?;
        if values.len() < 4 || values.len() > 10 {
            return Err(err(format!(
                "a mass row holds mass x y z [Ixx Iyy Izz [Ixy Ixz Iyz]] (4 to 10 numbers), got {}",
                values.len()
            )));
        }
        let mut v = [0.0; 10];
        v[..values.len()].copy_from_slice(&values);
        let v: [f64; 10] = std::array::from_fn(|i| fac[i] * v[i] + add[i]);
        let m = v[0];
        let r = Vec3::new(v[1], v[2], v[3]);
        s_m += m;
        s_x += r * m;
        s_xx += r * r.transpose() * m;
        for (s, x) in s_i.iter_mut().zip(&v[4..]) {
            *s += x;
        }
        rows += 1;
    }
    if s_m.abs() <= 0.0 || !s_m.is_finite() {
        return Err(InertiaError::NoMass);
    }
    let cg = s_x / s_m;
    let c = s_xx - cg * cg.transpose() * s_m;
    let (xx, yy, zz) = (c[(0, 0)], c[(1, 1)], c[(2, 2)]);
    let i = [
        s_i[0] + yy + zz,
        s_i[1] + zz + xx,
        s_i[2] + xx + yy,
        s_i[3] + c[(0, 1)],
        s_i[4] + c[(0, 2)],
        s_i[5] + c[(1, 2)],
    ];
    // AVL scales the file's data by the unit values into the named units;
    // `g` and `rho` are already in the named units.
    let length_unit_m = unit_l * name_l;
    let mass_unit_kg = unit_m * name_m;
    let inertia_unit = mass_unit_kg * length_unit_m * length_unit_m;
    Ok(AvlMass {
        inertia: Inertia {
            mass_kg: s_m * mass_unit_kg,
            center_of_mass_m: cg * length_unit_m,
            components_kg_m2: i.map(|x| x * inertia_unit),
            source: InertiaSource::AvlMassFile,
        },
        gravity_mps2: gee * name_l / (name_t * name_t),
        density_kg_m3: rho * name_m / name_l.powi(3),
        length_unit_m,
        rows,
    })
}

/// Length units an AVL mass file may name, in metres.
const LENGTH_UNITS: &[(&str, f64)] = &[
    ("m", 1.0),
    ("cm", 0.01),
    ("mm", 0.001),
    ("km", 1000.0),
    ("in", 0.0254),
    ("ft", 0.3048),
    ("yd", 0.9144),
];
/// Mass units an AVL mass file may name, in kilograms.
const MASS_UNITS: &[(&str, f64)] = &[
    ("kg", 1.0),
    ("g", 0.001),
    ("slug", 14.593_902_937_206_364),
    ("lbm", 0.453_592_37),
    ("lb", 0.453_592_37),
];
/// Time units an AVL mass file may name, in seconds.
const TIME_UNITS: &[(&str, f64)] = &[("s", 1.0), ("ms", 0.001), ("min", 60.0)];

fn number(s: &str) -> Result<f64, String> {
    s.replace(['D', 'd'], "e")
        .parse::<f64>()
        .ok()
        .filter(|v| v.is_finite())
        .ok_or_else(|| format!("\"{s}\" is not a number"))
}

fn numbers(s: &str) -> Result<Vec<f64>, String> {
    s.split(|c: char| c.is_whitespace() || c == ',')
        .filter(|t| !t.is_empty())
        .map(number)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_point_masses_sum_by_the_parallel_axis_theorem() {
        let text = "Lunit = 0.1 m\nMunit = 2 kg\n 1 0 1 0\n 1 0 -1 0 ! comment\n";
        let m = parse_avl_mass(text).unwrap();
        assert_eq!(m.rows, 2);
        assert!((m.inertia.mass_kg - 4.0).abs() < 1e-12);
        // Two 2 kg masses 0.1 m either side of the CM along y.
        let [ixx, iyy, izz, ..] = m.inertia.components_kg_m2;
        assert!((ixx - 0.04).abs() < 1e-12 && iyy.abs() < 1e-15 && (izz - 0.04).abs() < 1e-12);
    }

    #[test]
    fn a_line_that_is_not_understood_is_named() {
        let e = parse_avl_mass("1 2 3 4\nabc 1 2 3\n").unwrap_err();
        assert!(matches!(e, InertiaError::MassFile { line: 2, .. }));
    }

    #[test]
    fn an_impossible_tensor_is_refused() {
        let i = Inertia {
            mass_kg: 1.0,
            center_of_mass_m: Vec3::zeros(),
            components_kg_m2: [1.0, 1.0, 3.0, 0.0, 0.0, 0.0],
            source: InertiaSource::Given,
        };
        assert!(i.validate().is_err());
    }
}
