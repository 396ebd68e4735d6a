//! Mean camber lines: the flat plate, the NACA 4-digit family, and a
//! tabulated slope (an airfoil file's mean line, as AVL samples it).

use std::sync::Arc;

/// A section's mean camber line, used only through its slope at the control points.
#[derive(Debug, Clone, PartialEq, Default)]
pub enum Camber {
    #[default]
    FlatPlate,
    /// NACA 4-digit mean line: maximum camber `max_camber` (fraction of chord,
    /// the first digit / 100) at `max_camber_position` (fraction of chord,
    /// the second digit / 10).
    Naca4 {
        max_camber: f64,
        max_camber_position: f64,
    },
    /// Camber-line slope dz/dx tabulated at chord fractions `x` (ascending,
    /// 0 to 1), read between the points by AVL's Akima spline (sgutil.f
    /// `AKIMA`), as AVL's `MAKESURF` reads its `SASEC` table.
    Table(Arc<SlopeTable>),
}

/// Camber-line slopes at chord fractions.
#[derive(Debug, Clone, PartialEq)]
pub struct SlopeTable {
    pub x: Vec<f64>,
    pub slope: Vec<f64>,
}

impl Camber {
    /// Parses the four digits of a NACA 4-digit designation (`"4412"`); the
    /// thickness digits are accepted and ignored (a VLM uses the camber line only).
    pub fn naca(designation: &str) -> Result<Camber, String> {
        let d = designation.trim();
        let digits: Vec<u32> = d.chars().filter_map(|c| c.to_digit(10)).collect();
        if digits.len() != 4 || d.chars().count() != 4 {
            return Err(format!(
                "expected a NACA 4-digit designation such as \"4412\", got \"{d}\""
            ));
        }
        let m = f64::from(digits[0]) / 100.0;
        let p = f64::from(digits[1]) / 10.0;
        if m == 0.0 {
            return Ok(Camber::FlatPlate);
        }
        if p == 0.0 {
            return Err(format!(
                "NACA {d}: a cambered section needs a non-zero camber position (second digit)"
            ));
        }
        Ok(Camber::Naca4 {
            max_camber: m,
            max_camber_position: p,
        })
    }

    pub(crate) fn validate(&self) -> Result<(), String> {
        match *self {
            Camber::FlatPlate => Ok(()),
            Camber::Table(ref t) => {
                if t.x.len() < 2 || t.x.len() != t.slope.len() {
                    return Err(
                        "a camber table needs at least 2 points, as many slopes as x".into(),
                    );
                }
                if t.x.iter().chain(&t.slope).any(|v| !v.is_finite()) {
                    return Err("a camber table must hold finite numbers".into());
                }
                if t.x.windows(2).any(|w| w[1] <= w[0]) {
                    return Err("a camber table's chord fractions must increase".into());
                }
                Ok(())
            }
            Camber::Naca4 {
                max_camber,
                max_camber_position,
            } => {
                if !max_camber.is_finite() || !(0.0..=0.2).contains(&max_camber) {
                    return Err(format!(
                        "max_camber must be within [0, 0.2] of the chord, got {max_camber}"
                    ));
                }
                if !max_camber_position.is_finite() || !(0.05..=0.95).contains(&max_camber_position)
                {
                    return Err(format!(
                        "max_camber_position must be within [0.05, 0.95] of the chord, got {max_camber_position}"
                    ));
                }
                Ok(())
            }
        }
    }

    /// Slope dz/dx of the camber line at chord fraction `x` (0 at the leading edge).
    pub fn slope(&self, x: f64) -> f64 {
        match *self {
            Camber::FlatPlate => 0.0,
            Camber::Table(ref t) => akima(&t.x, &t.slope, x).0,
            Camber::Naca4 {
                max_camber: m,
                max_camber_position: p,
            } => {
                if x < p {
                    2.0 * m / (p * p) * (p - x)
                } else {
                    2.0 * m / ((1.0 - p) * (1.0 - p)) * (p - x)
                }
            }
        }
    }

    /// Slope at a strip between two sections, at fraction `t` from `a`,
    /// weighted by chord as AVL's `MAKESURF` does (amake.f: `SLOPEC =
    /// (1−f)(c_a/c)·s_a + f(c_b/c)·s_b`): the camber *height* is what varies
    /// linearly along a linearly tapered chord.
    pub fn blended_slope(a: &Camber, b: &Camber, chords: [f64; 3], t: f64, x: f64) -> f64 {
        let [ca, cb, c] = chords;
        (1.0 - t) * (ca / c) * a.slope(x) + t * (cb / c) * b.slope(x)
    }
}

/// AVL's Akima interpolation (sgutil.f `AKIMA`, H. Youngren 1981): value and
/// slope at `xx` of the locally fitted cubic through `(x, y)`, `x` ascending;
/// quadratic extrapolation beyond the ends.
pub(crate) fn akima(x: &[f64], y: &[f64], xx: f64) -> (f64, f64) {
    let n = x.len().min(y.len());
    if n == 0 {
        return (0.0, 0.0);
    }
    if n == 1 || x[0] == x[n - 1] {
        return (y[0], 0.0);
    }
    // Binary search, 0-based: i is the point at or below xx (clamped).
    let order = if x[0] > x[n - 1] { -1.0 } else { 1.0 };
    let (mut bot, mut top) = (0usize, n - 1);
    let xxo = xx * order;
    loop {
        let step = (top - bot) / 2;
        let i = bot + step;
        if xxo >= x[i] * order {
            bot = i;
        } else {
            top = i;
        }
        if step == 0 {
            break;
        }
    }
    let i = bot.min(n - 2);
    // d[j] = slope of segment (k-1, k), k = i + j - 1 (0-based), j = 0..5.
    let mut d = [f64::NAN; 5];
    for (j, dj) in d.iter_mut().enumerate() {
        let k = i as isize + j as isize - 1;
        if k >= 1 && (k as usize) < n {
            let k = k as usize;
            *dj = (y[k] - y[k - 1]) / (x[k] - x[k - 1]);
        }
    }
    if n == 2 {
        d[1] = d[2];
    }
    if i + 2 >= n {
        d[3] = 2.0 * d[2] - d[1];
    }
    if i + 3 >= n {
        d[4] = 2.0 * d[3] - d[2];
    }
    if i < 1 {
        d[1] = 2.0 * d[2] - d[3];
    }
    if i < 2 {
        d[0] = 2.0 * d[1] - d[2];
    }
    let mut t = [0.0; 2];
    for (j, tj) in t.iter_mut().enumerate() {
        let mut a = (d[j + 3] - d[j + 2]).abs();
        let mut b = (d[j + 1] - d[j]).abs();
        if a + b == 0.0 {
            a = 1.0;
            b = 1.0;
        }
        *tj = (a * d[j + 1] + b * d[j + 2]) / (a + b);
    }
    if xx == x[i + 1] {
        return (y[i + 1], t[1]);
    }
    let h = x[i + 1] - x[i];
    let dx = xx - x[i];
    let p1 = t[0];
    let p2 = (3.0 * d[2] - 2.0 * t[0] - t[1]) / h;
    let p3 = (t[0] + t[1] - 2.0 * d[2]) / (h * h);
    (
        y[i] + dx * (p1 + dx * (p2 + dx * p3)),
        p1 + dx * (2.0 * p2 + dx * 3.0 * p3),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn naca_4412_slope_vanishes_at_maximum_camber() {
        let c = Camber::naca("4412").unwrap();
        assert!(c.slope(0.4).abs() < 1e-15);
        assert!((c.slope(0.0) - 0.2).abs() < 1e-12);
    }

    #[test]
    fn symmetric_sections_are_flat() {
        assert_eq!(Camber::naca("0012").unwrap(), Camber::FlatPlate);
        assert!(Camber::naca("44x2").is_err());
    }
}
