//! A sweep's results as one flat table: the CSV of `sailtrim sweep` and of
//! the studies. One row per point, in input order: its index and candidate,
//! one column per JSON pointer the sweep sets, the headline numbers of the
//! analysis, the closed-form estimate when asked for, and the error of a
//! failed point.

use serde_json::{Map, Value};

use super::sweep::{PointSummary, SweepPlan, SweepResult};

/// The closed-form columns (`estimate: true`).
const ESTIMATE_COLUMNS: [&str; 4] = [
    "closed_form_max_guidance_n",
    "closed_form_max_drift_mps",
    "closed_form_binding_limit",
    "closed_form_drift_mps",
];

/// The table's layout for one sweep.
#[derive(Debug, Clone, PartialEq)]
pub struct Columns {
    coordinates: Vec<String>,
    estimate: bool,
}

impl Columns {
    pub fn of(plan: &SweepPlan) -> Columns {
        let mut coordinates: Vec<String> = Vec::new();
        for p in &plan.points {
            for k in p.coordinates.keys() {
                if !coordinates.contains(k) {
                    coordinates.push(k.clone());
                }
            }
        }
        Columns {
            coordinates,
            estimate: plan.estimate,
        }
    }

    pub fn header(&self) -> Vec<String> {
        let mut h = vec!["index".to_string(), "candidate".to_string()];
        h.extend(self.coordinates.iter().cloned());
        h.push("status".into());
        h.extend(summary_keys());
        if self.estimate {
            h.extend(ESTIMATE_COLUMNS.iter().map(|s| s.to_string()));
        }
        h.push("error_type".into());
        h.push("error_detail".into());
        h
    }

    pub fn row(&self, r: &SweepResult) -> Vec<String> {
        let mut row = vec![r.index.to_string(), r.candidate.clone().unwrap_or_default()];
        row.extend(
            self.coordinates
                .iter()
                .map(|k| r.coordinates.get(k).map(cell).unwrap_or_default()),
        );
        row.push(if r.error.is_some() { "error" } else { "ok" }.into());
        let summary = r
            .summary
            .clone()
            .or_else(|| r.result.as_ref().map(PointSummary::of));
        let values = summary
            .and_then(|s| match serde_json::to_value(s) {
                Ok(Value::Object(m)) => Some(m),
                _ => None,
            })
            .unwrap_or_default();
        row.extend(
            summary_keys()
                .iter()
                .map(|k| values.get(k).map(cell).unwrap_or_default()),
        );
        if self.estimate {
            let e = r.estimate.as_ref();
            row.push(
                e.map(|e| e.maximum.guidance_force_n.to_string())
                    .unwrap_or_default(),
            );
            row.push(
                e.map(|e| e.maximum.cross_wind_drift_mps.to_string())
                    .unwrap_or_default(),
            );
            row.push(e.map(|e| name_of(&e.binding_limit)).unwrap_or_default());
            row.push(
                e.and_then(|e| e.at_requested_cl.as_ref())
                    .map(|t| t.cross_wind_drift_mps.to_string())
                    .unwrap_or_default(),
            );
        }
        match &r.error {
            Some(e) => {
                row.push(e.kind.clone());
                row.push(e.detail.clone());
            }
            None => {
                row.push(String::new());
                row.push(String::new());
            }
        }
        row
    }
}

/// The wire name of a unit enum variant (its JSON string).
fn name_of<T: serde::Serialize>(v: &T) -> String {
    match serde_json::to_value(v) {
        Ok(Value::String(s)) => s,
        _ => String::new(),
    }
}

/// The summary's field names, in their declared order.
fn summary_keys() -> Vec<String> {
    let probe = PointSummary {
        alpha_deg: 0.0,
        elevator_deg: 0.0,
        CL: 0.0,
        CD: 0.0,
        theta_x_deg: 0.0,
        cross_wind_force_n: 0.0,
        tether_tension_n: 0.0,
        cross_wind_drift_mps: 0.0,
        along_wind_drift_mps: 0.0,
        static_margin: 0.0,
        closed_form_static_margin: 0.0,
        stable: false,
        mass_arm_m: 0.0,
        lift_arm_m: 0.0,
        sail_altitude_m: 0.0,
        balloon_altitude_m: 0.0,
        dynamic_pressure_pa: 0.0,
        airspeed_mps: 0.0,
        max_section_cl: 0.0,
        reference_area_m2: 0.0,
        stall: false,
        section_stall: false,
        elevator_saturated: false,
        outside_wind_table: false,
        iterations: 0,
        binding_constraint: Some(super::response::BindingConstraint::None),
    };
    match serde_json::to_value(probe) {
        Ok(Value::Object(m)) => m.keys().cloned().collect(),
        _ => Vec::new(),
    }
}

/// One JSON value as a CSV cell: numbers and strings bare, the rest as JSON.
fn cell(v: &Value) -> String {
    match v {
        Value::String(s) => s.clone(),
        Value::Null => String::new(),
        Value::Number(_) | Value::Bool(_) => v.to_string(),
        other => other.to_string(),
    }
}

/// A parsed table (for the studies' plots and tests): the header and rows.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Table {
    pub header: Vec<String>,
    pub rows: Vec<Vec<String>>,
}

impl Table {
    pub fn new(columns: &Columns, results: &[SweepResult]) -> Table {
        Table {
            header: columns.header(),
            rows: results.iter().map(|r| columns.row(r)).collect(),
        }
    }

    /// Index of a column by name.
    pub fn column(&self, name: &str) -> Option<usize> {
        self.header.iter().position(|h| h == name)
    }

    /// The rows as maps from column name to cell.
    pub fn records(&self) -> Vec<Map<String, Value>> {
        self.rows
            .iter()
            .map(|r| {
                self.header
                    .iter()
                    .zip(r)
                    .map(|(h, c)| (h.clone(), Value::String(c.clone())))
                    .collect()
            })
            .collect()
    }

    /// A column's numbers (non-numbers as NaN).
    pub fn numbers(&self, name: &str) -> Option<Vec<f64>> {
        let i = self.column(name)?;
        Some(
            self.rows
                .iter()
                .map(|r| r.get(i).and_then(|c| c.parse().ok()).unwrap_or(f64::NAN))
                .collect(),
        )
    }

    /// The table as CSV text.
    pub fn to_csv(&self) -> Result<String, csv::Error> {
        let mut w = csv::Writer::from_writer(Vec::new());
        w.write_record(&self.header)?;
        for r in &self.rows {
            w.write_record(r)?;
        }
        let bytes = w
            .into_inner()
            .map_err(|e| csv::Error::from(e.into_error()))?;
        Ok(String::from_utf8_lossy(&bytes).into_owned())
    }

    /// Reads CSV text written by [`Table::to_csv`].
    pub fn from_csv(text: &str) -> Result<Table, csv::Error> {
        let mut r = csv::Reader::from_reader(text.as_bytes());
        let header = r.headers()?.iter().map(str::to_string).collect();
        let rows = r
            .records()
            .map(|rec| rec.map(|rec| rec.iter().map(str::to_string).collect()))
            .collect::<Result<_, _>>()?;
        Ok(Table { header, rows })
    }
}
