//! AVL's stability-derivative listing — the text its OPER command `ST`
//! writes (aoutput.f, DERMATS: OUTTOT's totals, then the stability-axis
//! derivatives) — read into a [`DerivativeModel`], so that a designer can
//! run AVL and hand its numbers straight to the equilibrium. Pure text
//! parsing: the caller reads the file.
//!
//! Two layouts are read, both AVL's own:
//! - the machine-readable one (AVL 3.52 as optvl builds it): numbers, then
//!   `|` and their names, `  4.7115  -0.0224  | z' force CL  : CLa, CLb`;
//!   control derivatives are named `CLd*` under the control's name;
//! - the classic one: `name = value` pairs, `CLa =   4.711580`, with the
//!   controls numbered in a header line `elevator d1` and derivatives named
//!   `CLd1`.
//!
//! The model linearises AVL's run about its (α, β, δ): AVL's derivatives
//! are per radian of α and β and **per degree** of control deflection
//! (converted here), its Cl', Cn' and control derivatives are in stability
//! axes, moments about (Xref, Yref, Zref). Drag: AVL's Trefftz-plane CDff
//! plus its profile CDvis (as the lattice's CD), split as `cd0 + k·CL²` with
//! `k = 1/(π·AR·e)` from AVL's span efficiency. AVL's rate derivatives
//! (p, q, r) are read but a static model has no use for them. A listing in
//! AVL's geometric axes (`LNASA_SA` off) or its body-axis listing (`SB`) is
//! refused: their signs and axes are not those of a `Stability` model.

use super::aero::{DerivativeAxes, DerivativeModel};
use crate::vector::Vec3;

/// One named number of the listing, with its 1-based line.
#[derive(Debug, Clone, PartialEq)]
struct Entry {
    name: String,
    value: f64,
    line: usize,
}

/// A control surface of the listing, in AVL's order (`d1` first).
#[derive(Debug, Clone, PartialEq)]
pub struct StControl {
    pub name: String,
    /// The run's deflection, degrees (AVL's sign), when the listing gives it.
    pub deflection_deg: Option<f64>,
}

/// A parsed stability-derivative listing.
#[derive(Debug, Clone, PartialEq)]
pub struct AvlStability {
    entries: Vec<Entry>,
    /// The controls, `d1` first.
    pub controls: Vec<StControl>,
}

/// Why a listing cannot be read or turned into a model. Lines are 1-based
/// lines of the text given to [`parse_avl_st`].
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AvlStError {
    #[error("line {line}: {reason}")]
    Malformed { line: usize, reason: String },
    #[error("line {line}: {reason}")]
    Unsupported { line: usize, reason: String },
    #[error("the listing has no {name}: not the output of AVL's ST command, or cut short")]
    Missing { name: String },
    #[error("line {line}: {name} = {value} must be a positive number")]
    NotPositive {
        line: usize,
        name: String,
        value: f64,
    },
    #[error("no control named \"{name}\" in the listing; it has: {available}")]
    UnknownControl { name: String, available: String },
    #[error("the listing has several controls ({available}): name the elevator")]
    AmbiguousElevator { available: String },
}

/// Parses the text of an AVL `ST` listing (see the [module documentation](self)).
pub fn parse_avl_st(text: &str) -> Result<AvlStability, AvlStError> {
    let mut p = Parser::default();
    for (index, raw) in text.lines().enumerate() {
        p.line(index + 1, raw)?;
    }
    if !p.stability_axes {
        return Err(AvlStError::Missing {
            name: "\"Stability-axis derivatives\" section".into(),
        });
    }
    let st = AvlStability {
        entries: p.entries,
        controls: p.controls,
    };
    // A classic listing gives the deflections as `name = value` among the totals.
    let controls = st
        .controls
        .iter()
        .map(|c| StControl {
            deflection_deg: c.deflection_deg.or_else(|| st.value(&c.name)),
            name: c.name.clone(),
        })
        .collect();
    Ok(AvlStability { controls, ..st })
}

#[derive(Default)]
struct Parser {
    entries: Vec<Entry>,
    controls: Vec<StControl>,
    /// In the machine-readable CONTROL block (the run's deflections).
    in_control_block: bool,
    /// In the machine-readable control derivatives, under control `Some(k)`.
    derivative_control: Option<usize>,
    after_control_count: bool,
    stability_axes: bool,
}

impl Parser {
    fn line(&mut self, line: usize, raw: &str) -> Result<(), AvlStError> {
        let text = raw.trim();
        if text.is_empty() {
            return Ok(());
        }
        let lower = text.to_ascii_lowercase();
        if lower.contains("geometric axis orientation") {
            return Err(AvlStError::Unsupported {
                line,
                reason: "the listing is in AVL's geometric axes (x aft, z up): write it with the standard (NASA) axes, AVL's default".into(),
            });
        }
        if lower.contains("geometry-axis derivatives") || lower.contains("body-axis derivatives") {
            return Err(AvlStError::Unsupported {
                line,
                reason:
                    "this is AVL's body-axis listing (SB); the stability-axis one (ST) is needed"
                        .into(),
            });
        }
        if lower.contains("stability-axis derivatives") {
            self.stability_axes = true;
        }
        // The spiral-stability ratio repeats derivative names ("Clb Cnr / Clr Cnb").
        if lower.contains("spiral") {
            return Ok(());
        }
        // Classic lines carry `|` as a separator too, but only they have `=`.
        if text.contains('=') {
            self.classic(line, text)
        } else if let Some((numbers, names)) = text.split_once('|') {
            self.machine_readable(line, numbers, names)
        } else {
            self.bare(line, text)
        }
    }

    fn push(&mut self, line: usize, name: &str, value: f64) {
        // First occurrence wins: the totals come before anything that repeats a name.
        if !self.entries.iter().any(|e| e.name == name) {
            self.entries.push(Entry {
                name: name.to_string(),
                value,
                line,
            });
        }
    }

    /// `v1 v2 … | label : name1, name2, …` (or `| name1, name2`).
    fn machine_readable(
        &mut self,
        line: usize,
        numbers: &str,
        names: &str,
    ) -> Result<(), AvlStError> {
        let values = numbers
            .split_whitespace()
            .map(|t| number(line, t))
            .collect::<Result<Vec<_>, _>>()?;
        let names = names.trim();
        if names.starts_with('#') {
            if names.contains("control") {
                self.derivative_control = None;
                self.in_control_block = false;
            }
            return Ok(());
        }
        let list = names.rsplit_once(':').map_or(names, |(_, n)| n);
        let list: Vec<&str> = list
            .split(',')
            .map(|n| n.split_whitespace().last().unwrap_or(""))
            .collect();
        if list.len() != values.len() {
            return Err(AvlStError::Malformed {
                line,
                reason: format!(
                    "{} numbers for {} names ({})",
                    values.len(),
                    list.len(),
                    list.join(", ")
                ),
            });
        }
        for (name, value) in list.into_iter().zip(values) {
            if let Some(stem) = name.strip_suffix('*') {
                let Some(k) = self.derivative_control else {
                    return Err(AvlStError::Malformed {
                        line,
                        reason: format!("a control derivative {name} before any control name"),
                    });
                };
                self.push(line, &format!("{stem}{}", k + 1), value);
            } else if is_name(name) {
                self.push(line, name, value);
            }
        }
        Ok(())
    }

    /// `name = value   name = value …`.
    fn classic(&mut self, line: usize, text: &str) -> Result<(), AvlStError> {
        let spaced = text.replace('=', " = ");
        let tokens: Vec<&str> = spaced.split_whitespace().collect();
        for (i, t) in tokens.iter().enumerate() {
            if *t != "=" {
                continue;
            }
            let (Some(name), Some(value)) =
                (i.checked_sub(1).map(|j| tokens[j]), tokens.get(i + 1))
            else {
                return Err(AvlStError::Malformed {
                    line,
                    reason: "an \"=\" without a name before it and a number after it".into(),
                });
            };
            if is_name(name) {
                let value = number(line, value)?;
                self.push(line, name, value);
            }
        }
        Ok(())
    }

    /// Lines without numbers named: section keywords, control names.
    fn bare(&mut self, line: usize, text: &str) -> Result<(), AvlStError> {
        let tokens: Vec<&str> = text.split_whitespace().collect();
        if text == "CONTROL" {
            self.in_control_block = true;
            self.after_control_count = false;
            return Ok(());
        }
        if text == "DESIGN" {
            self.in_control_block = false;
            return Ok(());
        }
        // Classic control header: `elevator  d1   aileron  d2`.
        let numbered: Vec<(usize, &str)> = tokens
            .windows(2)
            .filter_map(|w| {
                let k = w[1].strip_prefix('d')?.parse::<usize>().ok()?;
                (k >= 1).then_some((k, w[0]))
            })
            .collect();
        if !numbered.is_empty() && numbered.len() * 2 == tokens.len() {
            for (k, name) in numbered {
                self.control_at(k - 1, name);
            }
            return Ok(());
        }
        if self.in_control_block {
            // The count, then one `deflection name` line per control.
            match tokens.as_slice() {
                [count] if !self.after_control_count && count.parse::<usize>().is_ok() => {
                    self.after_control_count = true;
                }
                [value, name] => {
                    let value = number(line, value)?;
                    let k = self.control_index(name);
                    self.controls[k].deflection_deg = Some(value);
                }
                _ => {}
            }
            return Ok(());
        }
        // Machine-readable derivatives: a control's name, then its `CLd*` lines.
        if let [name] = tokens.as_slice()
            && self.stability_axes
            && is_name(name)
            && name.parse::<f64>().is_err()
        {
            self.derivative_control = Some(self.control_index(name));
        }
        Ok(())
    }

    fn control_index(&mut self, name: &str) -> usize {
        match self.controls.iter().position(|c| c.name == name) {
            Some(k) => k,
            None => {
                self.controls.push(StControl {
                    name: name.to_string(),
                    deflection_deg: None,
                });
                self.controls.len() - 1
            }
        }
    }

    fn control_at(&mut self, k: usize, name: &str) {
        while self.controls.len() <= k {
            self.controls.push(StControl {
                name: String::new(),
                deflection_deg: None,
            });
        }
        self.controls[k].name = name.to_string();
    }
}

/// AVL's names: a letter, then letters, digits, `'`, `/` or `*`.
fn is_name(s: &str) -> bool {
    let mut chars = s.chars();
    chars.next().is_some_and(|c| c.is_ascii_alphabetic())
        && chars.all(|c| c.is_ascii_alphanumeric() || matches!(c, '\'' | '/' | '*' | '_'))
}

fn number(line: usize, token: &str) -> Result<f64, AvlStError> {
    match token.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        _ => Err(AvlStError::Malformed {
            line,
            reason: format!("\"{token}\" is not a finite number"),
        }),
    }
}

impl AvlStability {
    /// The number AVL printed as `name` (`"CLa"`, `"Cl'tot"`, `"Sref"`,
    /// `"CLd1"` for control 1's CL derivative), as printed (degrees for
    /// angles, per degree for controls).
    pub fn value(&self, name: &str) -> Option<f64> {
        self.entry(name).map(|e| e.value)
    }

    fn entry(&self, name: &str) -> Option<&Entry> {
        self.entries.iter().find(|e| e.name == name)
    }

    fn require(&self, name: &str) -> Result<f64, AvlStError> {
        self.value(name).ok_or_else(|| AvlStError::Missing {
            name: name.to_string(),
        })
    }

    fn positive(&self, name: &str) -> Result<f64, AvlStError> {
        let v = self.require(name)?;
        if v > 0.0 {
            Ok(v)
        } else {
            Err(AvlStError::NotPositive {
                line: self.entry(name).map_or(0, |e| e.line),
                name: name.to_string(),
                value: v,
            })
        }
    }

    fn available(&self) -> String {
        if self.controls.is_empty() {
            "no controls".into()
        } else {
            let names: Vec<&str> = self.controls.iter().map(|c| c.name.as_str()).collect();
            names.join(", ")
        }
    }

    /// The index of the elevator: the control named `elevator`, or the only
    /// control when `None` (no elevator when the listing has none).
    fn elevator(&self, elevator: Option<&str>) -> Result<Option<usize>, AvlStError> {
        match elevator {
            Some(name) => self
                .controls
                .iter()
                .position(|c| c.name == name)
                .map(Some)
                .ok_or_else(|| AvlStError::UnknownControl {
                    name: name.to_string(),
                    available: self.available(),
                }),
            None => match self.controls.len() {
                0 => Ok(None),
                1 => Ok(Some(0)),
                _ => Err(AvlStError::AmbiguousElevator {
                    available: self.available(),
                }),
            },
        }
    }

    /// The [`DerivativeModel`] (stability axes) that reproduces AVL's totals
    /// at its run's (α, β, δ) and AVL's derivatives about it, with the
    /// moments about AVL's (Xref, Yref, Zref) and the loads reported about
    /// `center_of_mass_m` (geometry axes, as the AVL file's coordinates). The
    /// elevator is the control named `elevator` (or the only one); the
    /// other controls stay at the run's deflections.
    pub fn derivative_model(
        &self,
        elevator: Option<&str>,
        center_of_mass_m: Vec3,
    ) -> Result<DerivativeModel, AvlStError> {
        let r = |n: &str| self.require(n);
        let (area, chord, span) = (
            self.positive("Sref")?,
            self.positive("Cref")?,
            self.positive("Bref")?,
        );
        let reference = Vec3::new(r("Xref")?, r("Yref")?, r("Zref")?);
        let per_deg = 180.0 / std::f64::consts::PI;
        let alpha = r("Alpha")?.to_radians();
        let beta = r("Beta")?.to_radians();
        // Derivatives: per radian for α and β, per degree for the controls.
        let slope = |n: &str| -> Result<[f64; 3], AvlStError> {
            Ok([r(&format!("{n}a"))?, r(&format!("{n}b"))?, 0.0])
        };
        let mut d = [
            slope("CL")?,
            slope("CY")?,
            slope("Cl")?,
            slope("Cm")?,
            slope("Cn")?,
        ];
        let mut deflection = 0.0;
        if let Some(k) = self.elevator(elevator)? {
            for (row, n) in d.iter_mut().zip(["CL", "CY", "Cl", "Cm", "Cn"]) {
                row[2] = r(&format!("{n}d{}", k + 1))? * per_deg;
            }
            deflection = self.controls[k].deflection_deg.unwrap_or(0.0).to_radians();
        }
        let totals = [
            r("CLtot")?,
            r("CYtot")?,
            r("Cl'tot")?,
            r("Cmtot")?,
            r("Cn'tot")?,
        ];
        // The constant of each linear form: the total minus the run's terms.
        let constant = |total: f64, row: &[f64; 3]| {
            total - row[0] * alpha - row[1] * beta - row[2] * deflection
        };
        let c: Vec<f64> = totals
            .iter()
            .zip(&d)
            .map(|(t, row)| constant(*t, row))
            .collect();
        let e = r("e")?;
        let k = if e > 0.0 {
            area / (std::f64::consts::PI * span * span * e)
        } else {
            0.0
        };
        let cd = r("CDff")? + self.value("CDvis").unwrap_or(0.0);
        let cl = totals[0];
        Ok(DerivativeModel {
            area_m2: area,
            chord_m: chord,
            span_m: span,
            axes: DerivativeAxes::Stability,
            moment_reference_m: reference,
            center_of_mass_m,
            cl0: c[0],
            cl_alpha: d[0][0],
            cl_beta: d[0][1],
            cl_de: d[0][2],
            cd0: cd - k * cl * cl,
            k,
            cd_de2: 0.0,
            cy0: c[1],
            cy_alpha: d[1][0],
            cy_beta: d[1][1],
            cy_de: d[1][2],
            roll0: c[2],
            roll_alpha: d[2][0],
            roll_beta: d[2][1],
            roll_de: d[2][2],
            pitch0: c[3],
            pitch_alpha: d[3][0],
            pitch_beta: d[3][1],
            pitch_de: d[3][2],
            yaw0: c[4],
            yaw_alpha: d[4][0],
            yaw_beta: d[4][1],
            yaw_de: d[4][2],
        })
    }
}
