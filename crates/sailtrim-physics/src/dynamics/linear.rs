//! Linearization about the trim and the eigenproblem.
//!
//! The state matrix `A = ∂f/∂x` is the fourth-order central difference of
//! the same right-hand side the simulation integrates (steps: 5 cm, 1 mm/s,
//! 1 µrad of tether angle, 10 µrad of attitude, 10 µrad/s), so the two agree
//! by construction; the aerodynamics inside are the lattice's superposition,
//! exact at every perturbed state. The eigenvalues come from nalgebra's real
//! Schur form of `A` restricted to the active states (the horizontal
//! position, on which nothing depends, is left out: it only adds zeros), and
//! each eigenvector from two steps of complex inverse iteration.
//!
//! Each mode is named from where its kinetic energy goes: the balloon's and
//! the sail's translation (along the wind at the balloon, across it, and
//! vertical) and the sail's rotation about its chord (x), span (y) and normal
//! (z) axes. A mode whose largest displacement is a cable's chord stretch is
//! named for it ("bob along the line"): the sail's heave there is the sag's.

use nalgebra::{Complex, DMatrix, DVector};

use super::model::{Configuration, Model};
use super::{DynamicsError, Mode, ModeComponent, MotionShare};

/// The fourth-order central difference `f'(0) ≈ [8(f(h) − f(−h)) − (f(2h) −
/// f(−2h))]/12h` of a vector-valued `f`.
pub(crate) fn central_difference<T, E>(f: impl Fn(f64) -> Result<T, E>, h: f64) -> Result<T, E>
where
    T: std::ops::Sub<Output = T> + std::ops::Mul<f64, Output = T>,
{
    Ok((f(h)? - f(-h)?) * (8.0 / (12.0 * h)) - (f(2.0 * h)? - f(-2.0 * h)?) * (1.0 / (12.0 * h)))
}

/// `A = ∂f/∂x` at `x0`, n × n over all states.
pub(crate) fn state_matrix(
    model: &Model,
    x0: &DVector<f64>,
) -> Result<DMatrix<f64>, DynamicsError> {
    let n = model.state_count();
    let names = model.state_names();
    let mut a = DMatrix::zeros(n, n);
    let zero = nalgebra::Vector3::zeros();
    for j in 0..n {
        let (name, unit) = names[j];
        let h = match unit {
            "m" => 0.05,
            "m/s" => 1e-3,
            "rad" if name.starts_with("tether") => 1e-6,
            "rad/s" if name.starts_with("tether") => 1e-7,
            "rad" => 1e-5,
            _ => 1e-5,
        };
        let f = |s: f64| -> Result<DVector<f64>, DynamicsError> {
            let mut x = x0.clone();
            x[j] += s;
            Ok(model.derivative(&x, zero)?.0)
        };
        let col = central_difference(f, h)?;
        a.set_column(j, &col);
    }
    Ok(a)
}

/// Eigenvalues of `a` (real), unsorted.
pub(crate) fn eigenvalues(a: &DMatrix<f64>) -> Result<Vec<Complex<f64>>, DynamicsError> {
    if a.iter().any(|v| !v.is_finite()) {
        return Err(DynamicsError::EigenvaluesNotConverged);
    }
    let schur = a
        .clone()
        .try_schur(f64::EPSILON, 10_000)
        .ok_or(DynamicsError::EigenvaluesNotConverged)?;
    Ok(schur.complex_eigenvalues().iter().copied().collect())
}

/// Right eigenvector of `a` for `lambda`, by inverse iteration (unit 2-norm).
pub(crate) fn eigenvector(a: &DMatrix<f64>, lambda: Complex<f64>) -> DVector<Complex<f64>> {
    let n = a.nrows();
    let scale = a.norm().max(1e-300);
    // Shift just off the eigenvalue so that the solve is regular.
    let shift = lambda + Complex::new(1e-10 * scale, 1e-10 * scale);
    let m = DMatrix::from_fn(n, n, |i, j| {
        Complex::new(a[(i, j)], 0.0)
            - if i == j {
                shift
            } else {
                Complex::new(0.0, 0.0)
            }
    });
    let lu = m.lu();
    let mut v = DVector::from_fn(n, |i, _| {
        Complex::new(1.0 + 0.1 * i as f64, 0.05 * i as f64)
    });
    for _ in 0..3 {
        if let Some(w) = lu.solve(&v) {
            let norm = w.norm();
            if norm.is_finite() && norm > 0.0 {
                v = w / Complex::new(norm, 0.0);
            }
        }
    }
    v
}

/// Kinetic-energy shares of a mode (see the module docs).
fn energy_shares(model: &Model, full: &DVector<Complex<f64>>) -> Vec<MotionShare> {
    let sail = &model.sail;
    let c3 = |i: usize| nalgebra::Vector3::new(full[i], full[i + 1], full[i + 2]);
    let r0 = model.body_to_enu0.matrix().map(|v| Complex::new(v, 0.0));
    let (along, across) = match &model.config {
        Configuration::Tethered(t) => {
            let h = |v: nalgebra::Vector3<f64>| {
                nalgebra::Vector3::new(v.x, v.y, 0.0)
                    .try_normalize(0.0)
                    .unwrap_or(v)
            };
            let along =
                nalgebra::Vector3::new(model.frame_velocity_mps.x, model.frame_velocity_mps.y, 0.0);
            let along = along
                .try_normalize(1e-12)
                .unwrap_or_else(|| h(t.along_wind));
            (along, nalgebra::Vector3::new(along.y, -along.x, 0.0))
        }
        Configuration::Free(_) => {
            let v = model.body_to_enu0 * nalgebra::Vector3::x();
            let along = nalgebra::Vector3::new(v.x, v.y, 0.0)
                .try_normalize(1e-12)
                .unwrap_or_else(nalgebra::Vector3::x);
            (along, nalgebra::Vector3::new(along.y, -along.x, 0.0))
        }
    };
    let up = nalgebra::Vector3::z();
    let cx = |v: nalgebra::Vector3<f64>| v.map(|c| Complex::new(c, 0.0));
    let e = |v: &nalgebra::Vector3<Complex<f64>>, d: nalgebra::Vector3<f64>| {
        let p = v.dot(&cx(d));
        p.norm_sqr()
    };
    let mut out = Vec::new();
    let (omega, cm_velocity) = match &model.config {
        Configuration::Tethered(t) => {
            let vb = c3(3);
            let swing = cx(t.along_wind) * full[8] + cx(t.across_wind) * full[9];
            let mut vt = vb + swing * Complex::new(t.length_m, 0.0);
            if t.cable.is_some() {
                vt += cx(t.direction0) * full[17];
            }
            let w = c3(13);
            let a = cx(sail.arm_body_m);
            let vcm = vt - r0 * w.cross(&a);
            if let Some(b) = t.balloon {
                let m = 0.5 * b.inertial_mass_kg;
                out.push(MotionShare::new("balloon_along_wind", m * e(&vb, along)));
                out.push(MotionShare::new("balloon_across_wind", m * e(&vb, across)));
                out.push(MotionShare::new("balloon_vertical", m * e(&vb, up)));
            }
            (w, vcm)
        }
        Configuration::Free(_) => (c3(9), c3(3)),
    };
    let m = 0.5 * sail.mass_kg;
    out.push(MotionShare::new(
        "sail_along_wind",
        m * e(&cm_velocity, along),
    ));
    out.push(MotionShare::new(
        "sail_across_wind",
        m * e(&cm_velocity, across),
    ));
    out.push(MotionShare::new("sail_vertical", m * e(&cm_velocity, up)));
    let iw = sail.inertia_body.map(|v| Complex::new(v, 0.0)) * omega;
    for (k, name) in [
        "sail_rotation_chord_x",
        "sail_rotation_span_y",
        "sail_rotation_normal_z",
    ]
    .iter()
    .enumerate()
    {
        out.push(MotionShare::new(
            name,
            0.5 * (omega[k].conj() * iw[k]).re.max(0.0),
        ));
    }
    let total: f64 = out.iter().map(|s| s.share).sum();
    if total > 0.0 {
        for s in &mut out {
            s.share /= total;
        }
    }
    out
}

fn share(shares: &[MotionShare], name: &str) -> f64 {
    shares
        .iter()
        .find(|s| s.motion == name)
        .map_or(0.0, |s| s.share)
}

/// A plain name from the energy shares (and, for translation, the speed of
/// the mode: one much faster than the line's pendulum is the sail's own
/// aerodynamic motion, named by its translation and its main rotation).
fn name_mode(model: &Model, shares: &[MotionShare], oscillatory: bool, frequency: f64) -> String {
    let rx = share(shares, "sail_rotation_chord_x");
    let ry = share(shares, "sail_rotation_span_y");
    let rz = share(shares, "sail_rotation_normal_z");
    let rot = rx + ry + rz;
    let free = matches!(model.config, Configuration::Free(_));
    if free {
        // Aircraft names: longitudinal or lateral motion, told apart by the
        // energy in the plane of symmetry; which of two longitudinal (or
        // lateral real) modes is which is decided in `name_free_flight`.
        let longitudinal = share(shares, "sail_along_wind") + share(shares, "sail_vertical") + ry;
        return match (longitudinal >= 0.5, oscillatory) {
            (true, true) => "longitudinal oscillation",
            (true, false) => "longitudinal aperiodic",
            (false, true) => "Dutch roll",
            (false, false) => "lateral aperiodic",
        }
        .into();
    }
    if rot >= 0.5 {
        if ry >= 0.6 * rot {
            return "sail pitch (about the span)".into();
        }
        if rx >= 0.2 * rot && rz >= 0.2 * rot {
            return "sail roll–yaw".into();
        }
        return if rx > rz {
            "sail roll (about the chord)"
        } else {
            "sail yaw (about the normal)"
        }
        .into();
    }
    let balloon = |n| share(shares, n);
    let (ba, bc, bv) = (
        balloon("balloon_along_wind"),
        balloon("balloon_across_wind"),
        balloon("balloon_vertical"),
    );
    let (sa, sc, sv) = (
        share(shares, "sail_along_wind"),
        share(shares, "sail_across_wind"),
        share(shares, "sail_vertical"),
    );
    let (along, across, vertical) = (ba + sa, bc + sc, bv + sv);
    let pendulum = match &model.config {
        Configuration::Tethered(t) => (crate::atmosphere::G0_MPS2 / t.length_m).sqrt(),
        Configuration::Free(_) => 0.0,
    };
    if frequency > 10.0 * pendulum && sa + sc + sv >= ba + bc + bv {
        let translation = if vertical >= along && vertical >= across {
            "heave"
        } else if along >= across {
            "surge along the wind"
        } else {
            "sway across the wind"
        };
        let rotation = if ry >= rx && ry >= rz {
            "pitch"
        } else if rx >= rz {
            "roll"
        } else {
            "yaw"
        };
        return format!("sail {translation} with {rotation}");
    }
    if vertical >= along && vertical >= across {
        if bv >= sv {
            "balloon heave"
        } else {
            "sail heave"
        }
        .into()
    } else if along >= across {
        if sa >= ba {
            "pendulum along the wind"
        } else {
            "balloon surge along the wind"
        }
        .into()
    } else if sc >= bc {
        "pendulum across the wind".into()
    } else {
        "balloon sway across the wind".into()
    }
}

/// Free flight: of two longitudinal oscillations the faster is the short
/// period and the slower the phugoid; of the lateral real modes the fastest
/// is the roll subsidence and the slowest the spiral.
fn name_free_flight(modes: &mut [Mode]) {
    let mut rename = |kind: &str, fast: &str, slow: &str| {
        let idx: Vec<usize> = (0..modes.len())
            .filter(|&i| modes[i].name == kind)
            .collect();
        let by = |i: &usize| modes[*i].natural_frequency_rad_s;
        if let (Some(&f), Some(&s)) = (
            idx.iter().max_by(|a, b| by(a).total_cmp(&by(b))),
            idx.iter().min_by(|a, b| by(a).total_cmp(&by(b))),
        ) {
            modes[f].name = fast.into();
            if s != f {
                modes[s].name = slow.into();
            }
        }
    };
    rename("longitudinal oscillation", "short period", "phugoid");
    rename("lateral aperiodic", "roll subsidence", "spiral");
}

/// The displacement components of a mode in metres of motion of a material
/// point: balloon position as is, tether angles × ℓ, sail rotations × the
/// half span (chord and normal axes) or the chord (span axis); normalised to
/// the largest, phases relative to it.
fn components(model: &Model, full: &DVector<Complex<f64>>) -> (Vec<ModeComponent>, Complex<f64>) {
    let names = model.state_names();
    let (_, chord, span) = model.aero.reference();
    let mut metres: Vec<(usize, Complex<f64>)> = Vec::new();
    for (i, (name, unit)) in names.iter().enumerate() {
        if *unit != "m" && *unit != "rad" {
            continue;
        }
        if name.ends_with("_east") || name.ends_with("_north") {
            continue;
        }
        let scale = if name.starts_with("tether") {
            match &model.config {
                Configuration::Tethered(t) => t.length_m,
                Configuration::Free(_) => 1.0,
            }
        } else if name.ends_with("span_y") {
            chord
        } else if *unit == "rad" {
            0.5 * span
        } else {
            1.0
        };
        metres.push((i, full[i] * scale));
    }
    let biggest = metres
        .iter()
        .map(|(_, c)| *c)
        .max_by(|a, b| a.norm().total_cmp(&b.norm()))
        .unwrap_or(Complex::new(1.0, 0.0));
    let reference = if biggest.norm() > 0.0 {
        biggest
    } else {
        Complex::new(1.0, 0.0)
    };
    let mut out: Vec<ModeComponent> = metres
        .iter()
        .map(|&(i, c)| {
            let z = c / reference;
            ModeComponent {
                state: names[i].0,
                magnitude: z.norm(),
                phase_rad: z.arg(),
            }
        })
        .filter(|c| c.magnitude >= 0.05)
        .collect();
    out.sort_by(|a, b| b.magnitude.total_cmp(&a.magnitude));
    out.truncate(5);
    (out, reference)
}

/// The modes of `a_full` (all states) from its active block.
pub(crate) fn modes(model: &Model, a_full: &DMatrix<f64>) -> Result<Vec<Mode>, DynamicsError> {
    let active = model.active_states();
    let na = active.len();
    let a = DMatrix::from_fn(na, na, |i, j| a_full[(active[i], active[j])]);
    let mut values = eigenvalues(&a)?;
    values.sort_by(|x, y| x.re.total_cmp(&y.re).reverse().then(y.im.total_cmp(&x.im)));
    let radius = values.iter().map(|v| v.norm()).fold(0.0, f64::max);
    let neutral_tol = 1e-9 * radius.max(1e-300);
    let n = model.state_count();
    let mut out = Vec::new();
    for &lambda in &values {
        // One mode per conjugate pair: keep the one with positive frequency.
        if lambda.im < -neutral_tol {
            continue;
        }
        let oscillatory = lambda.im > neutral_tol;
        let lambda = if oscillatory {
            lambda
        } else {
            Complex::new(lambda.re, 0.0)
        };
        let v = eigenvector(&a, lambda);
        let mut full = DVector::from_element(n, Complex::new(0.0, 0.0));
        for (k, &i) in active.iter().enumerate() {
            full[i] = v[k];
        }
        let shares = energy_shares(model, &full);
        let (components, reference) = components(model, &full);
        let normalised = full.map(|c| c / reference);
        let sigma = lambda.re;
        let neutral = lambda.norm() <= neutral_tol;
        let name = if neutral {
            "neutral".to_string()
        } else if components
            .first()
            .is_some_and(|c| c.state == "cable_chord_stretch")
        {
            // The energy names the sail's motion; what moves it is the sag.
            "bob along the line (the cable's sag)".to_string()
        } else {
            name_mode(model, &shares, oscillatory, lambda.norm())
        };
        let omega = lambda.im;
        out.push(Mode {
            eigenvalue_per_s: lambda,
            name,
            oscillatory,
            period_s: oscillatory.then(|| 2.0 * std::f64::consts::PI / omega),
            time_to_half_s: (sigma < -neutral_tol).then(|| std::f64::consts::LN_2 / -sigma),
            time_to_double_s: (sigma > neutral_tol).then(|| std::f64::consts::LN_2 / sigma),
            damping_ratio: if lambda.norm() > 0.0 {
                -sigma / lambda.norm()
            } else {
                0.0
            },
            natural_frequency_rad_s: lambda.norm(),
            neutral,
            energy_shares: shares,
            components,
            eigenvector: normalised.iter().copied().collect(),
        });
    }
    if matches!(model.config, Configuration::Free(_)) {
        name_free_flight(&mut out);
    }
    Ok(out)
}
