//! Airfoil coordinate files (AVL's `AFILE`) and the mean camber line AVL
//! takes from them.
//!
//! [`Airfoil::parse`] reads the text of a coordinate file the way AVL's
//! `READBL` (airutil.f) does: an optional label line (any character other
//! than digits, signs, `.`, `,`, `E`, `D` or blanks makes the first line a
//! name), then `x y` pairs, one element only (a `999 999` line ends it).
//! Points are taken counter-clockwise (the order is reversed when the
//! enclosed area is negative, as `READBL` does), normally Selig's order:
//! trailing edge, upper surface, leading edge, lower surface, trailing edge.
//!
//! Lednicer's format (a label, a line with the upper and lower point counts,
//! then the upper surface and the lower surface each from leading to trailing
//! edge) is recognised and reordered into Selig's order. AVL 3.52 itself
//! reads the count line as a coordinate pair, so for such a file sailtrim's
//! camber line is the airfoil's and AVL's is not; [`Airfoil::format`] tells
//! the caller so it can warn.
//!
//! [`Airfoil::camber_slopes`] follows AVL's `GETCAM` (airutil.f) and the
//! `AFILE` branch of `INPUT` (ainput.f): spline the contour in arc length
//! (`SCALC`, `SEGSPL` with zero-third-derivative ends, spline.f), find the
//! leading edge as the leftmost point of the spline (`LEFIND`), normalise to
//! unit chord (`NORMIT`), take the mean of the upper and lower surfaces at
//! 50 cosine-spaced stations (`SINVRT` on each side), and tabulate the
//! camber slope by Akima's spline at 50 equally spaced stations over the
//! requested x/c range, which is then stretched over the whole chord
//! (`NRMLIZ`), as AVL does.

use std::sync::Arc;

use super::camber::{SlopeTable, akima};

/// How the coordinates were laid out in the file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AirfoilFormat {
    /// One contour (Selig's order, or its reverse), with or without a label:
    /// what AVL reads.
    Contour,
    /// Lednicer's: point counts, then the upper and the lower surface from
    /// the leading edge. AVL 3.52 misreads it (see the module documentation).
    Lednicer,
}

/// An airfoil contour, counter-clockwise.
#[derive(Debug, Clone, PartialEq)]
pub struct Airfoil {
    /// The label line, if the file has one.
    pub name: Option<String>,
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    pub format: AirfoilFormat,
    /// Points after a `999` separator (further elements), which AVL does not use.
    pub extra_elements: bool,
}

/// Why an airfoil file could not be used. Line numbers are 1-based lines of
/// the airfoil file's text.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AirfoilError {
    #[error("line {line}: expected an x y coordinate pair, found \"{found}\"")]
    NotACoordinate { line: usize, found: String },
    #[error("the file has {count} coordinate points; an airfoil needs at least 3")]
    TooFewPoints { count: usize },
    #[error(
        "the {end} two points coincide (line {line}); AVL stops there too (SEGSPL: {end} input point duplicated)"
    )]
    RepeatedPoint { line: usize, end: &'static str },
    #[error(
        "three consecutive points coincide (line {line}); a repeated point is a corner, AVL's SEGSPL would spline a one-point segment between two"
    )]
    TripledPoint { line: usize },
    #[error("{0}")]
    Degenerate(String),
}

/// Characters of a numeric first line (airutil.f `READBL`'s `NCHARS`).
fn numeric_line(line: &str) -> bool {
    line.chars().all(|c| "0123456789-+.,EDed \t".contains(c))
}

fn numbers(line: &str) -> Option<Vec<f64>> {
    line.split(|c: char| c.is_whitespace() || c == ',')
        .filter(|t| !t.is_empty())
        .map(|t| t.replace(['D', 'd'], "e").parse::<f64>().ok())
        .collect()
}

impl Airfoil {
    /// Parses the text of a coordinate file (see the module documentation).
    pub fn parse(text: &str) -> Result<Airfoil, AirfoilError> {
        let lines: Vec<(usize, &str)> = text
            .lines()
            .enumerate()
            .map(|(i, l)| (i + 1, l.trim()))
            .collect();
        let mut rest = &lines[..];
        // Skip leading blank lines.
        while let Some(((_, l), tail)) = rest.split_first() {
            if !l.is_empty() {
                break;
            }
            rest = tail;
        }
        let mut name = None;
        if let Some(((_, l), tail)) = rest.split_first()
            && !numeric_line(l)
        {
            name = Some(l.to_string());
            rest = tail;
        }
        // Collect the number pairs with their lines.
        let mut pairs: Vec<(usize, f64, f64)> = Vec::new();
        let mut extra_elements = false;
        let mut ended = false;
        for &(number, l) in rest {
            if l.is_empty() {
                continue;
            }
            let v = numbers(l).ok_or_else(|| AirfoilError::NotACoordinate {
                line: number,
                found: l.to_string(),
            })?;
            if v.len() < 2 {
                return Err(AirfoilError::NotACoordinate {
                    line: number,
                    found: l.to_string(),
                });
            }
            if ended {
                extra_elements = true;
                break;
            }
            if v[0] == 999.0 {
                ended = true;
                continue;
            }
            pairs.push((number, v[0], v[1]));
        }
        // Lednicer: a label, then the two point counts.
        let mut format = AirfoilFormat::Contour;
        if name.is_some()
            && let Some(&(_, nu, nl)) = pairs.first()
            && nu >= 2.0
            && nl >= 2.0
            && nu.fract() == 0.0
            && nl.fract() == 0.0
            && (nu + nl) as usize == pairs.len() - 1
        {
            let (nu, nl) = (nu as usize, nl as usize);
            let upper = &pairs[1..=nu];
            let lower = &pairs[nu + 1..nu + 1 + nl];
            let mut contour: Vec<(usize, f64, f64)> = upper.iter().rev().copied().collect();
            let skip = usize::from(
                lower
                    .first()
                    .zip(upper.first())
                    .is_some_and(|(a, b)| a.1 == b.1 && a.2 == b.2),
            );
            contour.extend(lower.iter().skip(skip).copied());
            pairs = contour;
            format = AirfoilFormat::Lednicer;
        }
        if pairs.len() < 3 {
            return Err(AirfoilError::TooFewPoints { count: pairs.len() });
        }
        // A point repeated inside the contour is a corner: SCALC gives both
        // the same arc length and SEGSPL splines the runs on either side
        // separately. Only a repeated first or last point stops AVL, spline.f:
        //
        //       IF(S(1).EQ.S(2)  ) STOP 'SEGSPL:  First input point duplicated'
        //       IF(S(N).EQ.S(N-1)) STOP 'SEGSPL:  Last  input point duplicated'
        //       ISEG0 = 1
        //       DO 10 ISEG=2, N-2
        //         IF(S(ISEG).EQ.S(ISEG+1)) THEN
        //          NSEG = ISEG - ISEG0 + 1
        //          CALL SPLIND(X(ISEG0),XS(ISEG0),S(ISEG0),NSEG,-999.0,-999.0)
        //          ISEG0 = ISEG+1
        //         ENDIF
        //    10 CONTINUE
        //       NSEG = N - ISEG0 + 1
        //       CALL SPLIND(X(ISEG0),XS(ISEG0),S(ISEG0),NSEG,-999.0,-999.0)
        //
        // (READBL keeps every point it reads, so the same holds after the
        // clockwise reversal below, which swaps the two ends.)
        let same = |a: &(usize, f64, f64), b: &(usize, f64, f64)| a.1 == b.1 && a.2 == b.2;
        let n = pairs.len();
        if same(&pairs[0], &pairs[1]) {
            return Err(AirfoilError::RepeatedPoint {
                line: pairs[1].0,
                end: "first",
            });
        }
        if same(&pairs[n - 2], &pairs[n - 1]) {
            return Err(AirfoilError::RepeatedPoint {
                line: pairs[n - 1].0,
                end: "last",
            });
        }
        if let Some(w) = pairs
            .windows(3)
            .find(|w| same(&w[0], &w[1]) && same(&w[1], &w[2]))
        {
            // SEGSPL would spline a one-point segment between two joints.
            return Err(AirfoilError::TripledPoint { line: w[2].0 });
        }
        let mut x: Vec<f64> = pairs.iter().map(|p| p.1).collect();
        let mut y: Vec<f64> = pairs.iter().map(|p| p.2).collect();
        // READBL: a clockwise contour (negative area) is reversed.
        let area: f64 = x
            .windows(2)
            .zip(y.windows(2))
            .map(|(xs, ys)| {
                0.25 * ((xs[1] + xs[0]) * (ys[1] - ys[0]) - (ys[1] + ys[0]) * (xs[1] - xs[0]))
            })
            .sum();
        if area < 0.0 {
            x.reverse();
            y.reverse();
        }
        Ok(Airfoil {
            name,
            x,
            y,
            format,
            extra_elements,
        })
    }

    /// The camber-line slope table AVL builds for this airfoil over the
    /// chord range `x_min … x_max` (0 … 1 for the whole airfoil).
    pub fn camber_slopes(&self, x_min: f64, x_max: f64) -> Result<SlopeTable, AirfoilError> {
        const N: usize = 50;
        let (xc, yc) = mean_line(&self.x, &self.y, N)?;
        let (x0, x1) = (xc[0], xc[N - 1]);
        let mut xa = Vec::with_capacity(N);
        let mut slope = Vec::with_capacity(N);
        for i in 0..N {
            let xf = x_min + (x_max - x_min) * i as f64 / (N - 1) as f64;
            let x = x0 + xf * (x1 - x0);
            xa.push(x);
            slope.push(akima(&xc, &yc, x).1);
        }
        // NRMLIZ: the range is stretched over the whole chord.
        let (a, d) = (xa[0], xa[N - 1] - xa[0]);
        let d = if d == 0.0 { 1.0 } else { d };
        for v in &mut xa {
            *v = (*v - a) / d;
        }
        if xa.iter().chain(&slope).any(|v| !v.is_finite()) || xa.windows(2).any(|w| w[1] <= w[0]) {
            return Err(AirfoilError::Degenerate(
                "the camber line could not be taken from these coordinates (no leading edge found)"
                    .into(),
            ));
        }
        Ok(SlopeTable { x: xa, slope })
    }

    /// The contour read as an AVL body's side view (`BFILE`): `GETCAM`
    /// without normalisation at AVL's 50 stations, in the file's units: the
    /// x stations, the thread line (the mean line) and the diameter (upper
    /// minus lower), as ainput.f's `BFIL` branch takes them.
    pub(crate) fn body_line(&self) -> Result<ContourLine, AirfoilError> {
        let line = getcam(&self.x, &self.y, 50, false)?;
        let bad = line
            .x
            .iter()
            .chain(&line.camber)
            .chain(&line.thickness)
            .any(|v| !v.is_finite())
            || line.x.windows(2).any(|w| w[1] <= w[0]);
        if bad {
            return Err(AirfoilError::Degenerate(
                "no body shape could be taken from these coordinates (no nose found)".into(),
            ));
        }
        Ok(line)
    }

    /// [`Airfoil::camber_slopes`] as a [`super::Camber`].
    pub fn camber(&self, x_min: f64, x_max: f64) -> Result<super::Camber, AirfoilError> {
        Ok(super::Camber::Table(Arc::new(
            self.camber_slopes(x_min, x_max)?,
        )))
    }
}

/// AVL's `GETCAM` with `LNORM = .TRUE.`: `nc` points of the mean line.
fn mean_line(x0: &[f64], y0: &[f64], nc: usize) -> Result<(Vec<f64>, Vec<f64>), AirfoilError> {
    let line = getcam(x0, y0, nc, true)?;
    Ok((line.x, line.camber))
}

/// The stations, mean line and thickness AVL's `GETCAM` takes from a contour.
pub(crate) struct ContourLine {
    pub x: Vec<f64>,
    pub camber: Vec<f64>,
    /// Upper minus lower surface; 0 at the leading edge.
    pub thickness: Vec<f64>,
}

/// AVL's `GETCAM` (airutil.f): at `nc` cosine-spaced stations from the
/// leading edge (the leftmost point of the arc-length spline) to the
/// trailing edge (the mean of the first and last points), the mean and the
/// difference of the upper and lower surfaces; with `normalise` (`LNORM`)
/// the contour is first scaled to unit chord with its leading edge at 0.
fn getcam(x0: &[f64], y0: &[f64], nc: usize, normalise: bool) -> Result<ContourLine, AirfoilError> {
    let n = x0.len();
    let mut x = x0.to_vec();
    let mut y = y0.to_vec();
    let mut s = arc_length(&x, &y);
    if s[n - 1] <= 0.0 {
        return Err(AirfoilError::Degenerate("the contour has no length".into()));
    }
    let xp = segment_spline(&x, &s);
    let yp = segment_spline(&y, &s);
    let mut sle = leading_edge(&x, &xp, &s);
    let xle = seval(sle, &x, &xp, &s);
    let xte = 0.5 * (x[0] + x[n - 1]);
    if xte - xle == 0.0 {
        return Err(AirfoilError::Degenerate(
            "the leading and trailing edges coincide".into(),
        ));
    }
    if normalise {
        // NORMIT: unit chord, leading edge at x = 0 (the derivatives dX/dS keep).
        let dnorm = 1.0 / (xte - xle);
        for i in 0..n {
            x[i] = (x[i] - xle) * dnorm;
            y[i] *= dnorm;
            s[i] *= dnorm;
        }
        sle *= dnorm;
    }
    let xle = seval(sle, &x, &xp, &s);
    let yle = seval(sle, &y, &yp, &s);
    let xte = 0.5 * (x[0] + x[n - 1]);
    let mut line = ContourLine {
        x: vec![xle],
        camber: vec![yle],
        thickness: vec![0.0],
    };
    // The side offsets are absolute arc lengths, in file units when not
    // normalised, as in AVL.
    let mut su = sle - 0.01;
    let mut sl = sle + 0.01;
    let fnc1 = (nc - 1) as f64;
    for i in 2..=nc {
        let xout =
            xle + (xte - xle) * 0.5 * (1.0 - (std::f64::consts::PI * (i - 1) as f64 / fnc1).cos());
        su = sinvrt(su, xout, &x, &xp, &s);
        let yu = seval(su, &y, &yp, &s);
        sl = sinvrt(sl, xout, &x, &xp, &s);
        let yl = seval(sl, &y, &yp, &s);
        line.x.push(xout);
        line.camber.push(0.5 * (yu + yl));
        line.thickness.push(yu - yl);
    }
    Ok(line)
}

/// spline.f `SCALC`.
fn arc_length(x: &[f64], y: &[f64]) -> Vec<f64> {
    let mut s = vec![0.0; x.len()];
    for i in 1..x.len() {
        s[i] = s[i - 1] + (x[i] - x[i - 1]).hypot(y[i] - y[i - 1]);
    }
    s
}

/// spline.f `SEGSPL`: `SPLIND` with zero-third-derivative ends on each run
/// of points between repeated arc-length values.
fn segment_spline(x: &[f64], s: &[f64]) -> Vec<f64> {
    let n = x.len();
    let mut xs = vec![0.0; n];
    let mut start = 0;
    for i in 1..n.saturating_sub(2) {
        if s[i] == s[i + 1] {
            let d = spline_zero_third(&x[start..=i], &s[start..=i]);
            xs[start..=i].copy_from_slice(&d);
            start = i + 1;
        }
    }
    let d = spline_zero_third(&x[start..], &s[start..]);
    xs[start..].copy_from_slice(&d);
    xs
}

/// spline.f `SPLIND(X,XS,S,N,-999,-999)` solved by `TRISOL`.
fn spline_zero_third(x: &[f64], s: &[f64]) -> Vec<f64> {
    let n = x.len();
    if n < 2 {
        return vec![0.0; n];
    }
    let (mut a, mut b, mut c, mut d) = (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    for i in 1..n - 1 {
        let dsm = s[i] - s[i - 1];
        let dsp = s[i + 1] - s[i];
        b[i] = dsp;
        a[i] = 2.0 * (dsm + dsp);
        c[i] = dsm;
        d[i] = 3.0 * ((x[i + 1] - x[i]) * dsm / dsp + (x[i] - x[i - 1]) * dsp / dsm);
    }
    a[0] = 1.0;
    c[0] = 1.0;
    d[0] = 2.0 * (x[1] - x[0]) / (s[1] - s[0]);
    b[n - 1] = 1.0;
    a[n - 1] = 1.0;
    d[n - 1] = 2.0 * (x[n - 1] - x[n - 2]) / (s[n - 1] - s[n - 2]);
    if n == 2 {
        a[n - 1] = 2.0;
        d[n - 1] = 3.0 * (x[n - 1] - x[n - 2]) / (s[n - 1] - s[n - 2]);
    }
    for k in 1..n {
        c[k - 1] /= a[k - 1];
        d[k - 1] /= a[k - 1];
        a[k] -= b[k] * c[k - 1];
        d[k] -= b[k] * d[k - 1];
    }
    d[n - 1] /= a[n - 1];
    for k in (0..n - 1).rev() {
        d[k] -= c[k] * d[k + 1];
    }
    d
}

/// The interval (i − 1, i) of `s` holding `ss`, as spline.f's evaluators find it.
fn interval(ss: f64, s: &[f64]) -> usize {
    let (mut low, mut i) = (0usize, s.len() - 1);
    while i - low > 1 {
        let mid = (i + low) / 2;
        if ss < s[mid] {
            i = mid;
        } else {
            low = mid;
        }
    }
    i
}

/// spline.f `SEVAL`, `DEVAL`, `D2VAL`: value and first two derivatives.
fn spline_eval(ss: f64, x: &[f64], xs: &[f64], s: &[f64]) -> [f64; 3] {
    let i = interval(ss, s);
    let ds = s[i] - s[i - 1];
    let t = (ss - s[i - 1]) / ds;
    let cx1 = ds * xs[i - 1] - x[i] + x[i - 1];
    let cx2 = ds * xs[i] - x[i] + x[i - 1];
    let value = t * x[i] + (1.0 - t) * x[i - 1] + (t - t * t) * ((1.0 - t) * cx1 - t * cx2);
    let d1 =
        (x[i] - x[i - 1] + (1.0 - 4.0 * t + 3.0 * t * t) * cx1 + t * (3.0 * t - 2.0) * cx2) / ds;
    let d2 = ((6.0 * t - 4.0) * cx1 + (6.0 * t - 2.0) * cx2) / (ds * ds);
    [value, d1, d2]
}

fn seval(ss: f64, x: &[f64], xs: &[f64], s: &[f64]) -> f64 {
    spline_eval(ss, x, xs, s)[0]
}

/// airutil.f `LEFIND`: where dX/dS = 0 near the leftmost input point.
fn leading_edge(x: &[f64], xp: &[f64], s: &[f64]) -> f64 {
    let n = x.len();
    let first_rise = (1..n).find(|&i| x[i] > x[i - 1]).unwrap_or(n - 1);
    let guess = s[first_rise - 1];
    let sref = s[n - 1] - s[0];
    let mut sle = guess;
    for _ in 0..20 {
        let [_, res, resp] = spline_eval(sle, x, xp, s);
        let dsle = -res / resp;
        if !dsle.is_finite() {
            return guess;
        }
        sle += dsle;
        if (dsle / sref).abs() < 1e-5 {
            return sle;
        }
    }
    guess
}

/// spline.f `SINVRT`: S where X(S) = `xi`, by Newton from `si`; the start
/// value is returned if it does not converge in 10 steps.
fn sinvrt(si: f64, xi: f64, x: &[f64], xs: &[f64], s: &[f64]) -> f64 {
    let mut v = si;
    let span = s[s.len() - 1] - s[0];
    for _ in 0..10 {
        let [val, d, _] = spline_eval(v, x, xs, s);
        let ds = -(val - xi) / d;
        if !ds.is_finite() {
            return si;
        }
        v += ds;
        if (ds / span).abs() < 1e-5 {
            return v;
        }
    }
    si
}

#[cfg(test)]
mod tests {
    use super::*;

    /// NACA 4-digit coordinates (x, y) in Selig order, `n` points a side.
    fn naca4(m: f64, p: f64, t: f64, n: usize) -> String {
        let mut upper = Vec::new();
        let mut lower = Vec::new();
        for i in 0..=n {
            let beta = std::f64::consts::PI * i as f64 / n as f64;
            let x = 0.5 * (1.0 - beta.cos());
            let yt = 5.0
                * t
                * (0.2969 * x.sqrt() - 0.126 * x - 0.3516 * x * x + 0.2843 * x.powi(3)
                    - 0.1036 * x.powi(4));
            let (yc, dyc) = if x < p {
                (
                    m / (p * p) * (2.0 * p * x - x * x),
                    2.0 * m / (p * p) * (p - x),
                )
            } else {
                (
                    m / ((1.0 - p) * (1.0 - p)) * (1.0 - 2.0 * p + 2.0 * p * x - x * x),
                    2.0 * m / ((1.0 - p) * (1.0 - p)) * (p - x),
                )
            };
            let th = dyc.atan();
            upper.push((x - yt * th.sin(), yc + yt * th.cos()));
            lower.push((x + yt * th.sin(), yc - yt * th.cos()));
        }
        let mut text = String::from("NACA test\n");
        for (x, y) in upper.iter().rev() {
            text += &format!("{x:.8} {y:.8}\n");
        }
        for (x, y) in lower.iter().skip(1) {
            text += &format!("{x:.8} {y:.8}\n");
        }
        text
    }

    #[test]
    fn the_mean_line_of_a_thin_naca_4401_file_has_the_analytic_slope() {
        // Thin, so that the mean of the surfaces at equal x is the mean line.
        let a = Airfoil::parse(&naca4(0.04, 0.4, 0.01, 80)).unwrap();
        assert_eq!(a.name.as_deref(), Some("NACA test"));
        let t = a.camber_slopes(0.0, 1.0).unwrap();
        let exact = super::super::Camber::naca("4412").unwrap();
        for x in [0.1, 0.25, 0.6, 0.8] {
            let got = akima(&t.x, &t.slope, x).0;
            // The mean of the surfaces at equal x is not the mean line at
            // that x (the thickness is laid normal to it): close, not equal.
            assert!(
                (got - exact.slope(x)).abs() < 0.01,
                "x {x}: {got} vs {}",
                exact.slope(x)
            );
        }
    }

    #[test]
    fn a_symmetric_airfoil_has_no_camber_and_order_does_not_matter() {
        let text = naca4(0.0, 0.4, 0.12, 40);
        let a = Airfoil::parse(&text).unwrap();
        let t = a.camber_slopes(0.0, 1.0).unwrap();
        assert!(t.slope.iter().all(|s| s.abs() < 1e-9), "{:?}", t.slope);
        // Unlabelled and clockwise: the same contour.
        let body: Vec<&str> = text.lines().skip(1).collect();
        let reversed: String = body.iter().rev().map(|l| format!("{l}\n")).collect();
        let b = Airfoil::parse(&reversed).unwrap();
        assert_eq!(b.name, None);
        assert_eq!(b.x, a.x);
    }

    #[test]
    fn lednicer_files_are_reordered_and_flagged() {
        let text = "LEDNICER\n3. 3.\n\n0 0\n0.5 0.1\n1 0\n\n0 0\n0.5 -0.05\n1 0\n";
        let a = Airfoil::parse(text).unwrap();
        assert_eq!(a.format, AirfoilFormat::Lednicer);
        assert_eq!(a.x, vec![1.0, 0.5, 0.0, 0.5, 1.0]);
        assert_eq!(a.y, vec![0.0, 0.1, 0.0, -0.05, 0.0]);
    }

    #[test]
    fn bad_files_are_errors_with_their_line() {
        assert_eq!(
            Airfoil::parse("name\n1 0\n0.5 x\n"),
            Err(AirfoilError::NotACoordinate {
                line: 3,
                found: "0.5 x".into()
            })
        );
        assert!(matches!(
            Airfoil::parse("1 0\n0 0\n"),
            Err(AirfoilError::TooFewPoints { count: 2 })
        ));
    }
}
