//! The design studies of `docs/studies/`: each file is a sweep request with
//! a title and the plots to draw from its table. `sailtrim studies`
//! regenerates every study's CSV and SVG plots next to its file; the tests
//! in `tests/studies.rs` run the same files and check the thesis's
//! conclusions on their results.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::plot::{Chart, Series, render_svg};
use crate::sweep::{SweepSettings, run_collect};
use crate::wire::convert::AnalysisLimits;
use crate::wire::sweep::SweepRequest;
use crate::wire::table::{Columns, Table};
use crate::wire::{InputError, from_json};

/// One study file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StudyFile {
    pub title: String,
    /// What the study varies and why (shown in the README).
    #[serde(default)]
    pub description: String,
    pub sweep: SweepRequest,
    pub plots: Vec<PlotSpec>,
}

/// A chart of two table columns, one line per value of a third.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlotSpec {
    /// File name suffix: `<study>-<name>.svg`.
    pub name: String,
    pub title: String,
    /// Column of the x values.
    pub x: String,
    /// Column of the y values.
    pub y: String,
    /// Also draw this column (e.g. the closed form), as a second line per series.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub y_reference: Option<String>,
    /// Name of the reference lines in the legend.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub y_reference_label: Option<String>,
    /// Column whose values split the rows into lines (default: `candidate`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub series: Option<String>,
    /// Legend text with `{}` for the series value (default: the value).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub series_label: Option<String>,
    pub x_label: String,
    pub y_label: String,
}

/// Why a study could not be run or written.
#[derive(Debug, thiserror::Error)]
pub enum StudyError {
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("{path}: {source}")]
    Input { path: PathBuf, source: InputError },
    #[error("{path}: plot {plot}: {message}")]
    Plot {
        path: PathBuf,
        plot: String,
        message: String,
    },
}

/// A study's results: its table and its charts (file suffix, SVG).
#[derive(Debug, Clone)]
pub struct StudyOutput {
    pub table: Table,
    pub charts: Vec<(String, String)>,
    pub failed: usize,
}

/// Reads a study file.
pub fn read(path: &Path) -> Result<StudyFile, StudyError> {
    let text = std::fs::read_to_string(path).map_err(|source| StudyError::Io {
        path: path.into(),
        source,
    })?;
    from_json(&text).map_err(|source| StudyError::Input {
        path: path.into(),
        source,
    })
}

/// Runs a study on `threads` threads and draws its plots.
pub fn run(study: &StudyFile, path: &Path, threads: usize) -> Result<StudyOutput, StudyError> {
    let plan = study
        .sweep
        .plan(100_000)
        .map_err(|source| StudyError::Input {
            path: path.into(),
            source,
        })?;
    let columns = Columns::of(&plan);
    let settings = SweepSettings {
        limits: AnalysisLimits::default(),
        point_deadline_s: 60.0,
        budget: sailtrim_physics::Budget::unlimited(),
        stop: None,
    };
    let results = run_collect(plan, settings, threads, &|_| {});
    let failed = results.iter().filter(|r| r.error.is_some()).count();
    let table = Table::new(&columns, &results);
    let mut charts = Vec::new();
    for spec in &study.plots {
        let chart = chart(&table, spec).map_err(|message| StudyError::Plot {
            path: path.into(),
            plot: spec.name.clone(),
            message,
        })?;
        let svg = render_svg(&chart).map_err(|e| StudyError::Plot {
            path: path.into(),
            plot: spec.name.clone(),
            message: e.to_string(),
        })?;
        charts.push((spec.name.clone(), svg));
    }
    Ok(StudyOutput {
        table,
        charts,
        failed,
    })
}

/// The chart of one plot: a line per series value, in order of appearance.
pub fn chart(table: &Table, spec: &PlotSpec) -> Result<Chart, String> {
    let column = |name: &str| {
        table.column(name).ok_or_else(|| {
            format!(
                "no column \"{name}\" (columns: {})",
                table.header.join(", ")
            )
        })
    };
    let x = column(&spec.x)?;
    let y = column(&spec.y)?;
    let reference = spec.y_reference.as_deref().map(column).transpose()?;
    let group = column(spec.series.as_deref().unwrap_or("candidate"))?;
    let number = |row: &[String], i: usize| {
        row.get(i)
            .and_then(|c| c.parse::<f64>().ok())
            .unwrap_or(f64::NAN)
    };
    let mut keys: Vec<String> = Vec::new();
    for row in &table.rows {
        if let Some(k) = row.get(group)
            && !keys.contains(k)
        {
            keys.push(k.clone());
        }
    }
    // Numbers in the legend to four decimals at most (a lattice's area is 4.9999983 m²).
    let short = |k: &str| match k.parse::<f64>() {
        Ok(v) => {
            let t = format!("{v:.4}");
            t.trim_end_matches('0').trim_end_matches('.').to_string()
        }
        Err(_) => k.to_string(),
    };
    let label = |k: &str| match &spec.series_label {
        Some(f) => f.replace("{}", &short(k)),
        None => short(k),
    };
    let mut series = Vec::new();
    for k in &keys {
        let rows: Vec<&Vec<String>> = table
            .rows
            .iter()
            .filter(|r| r.get(group) == Some(k))
            .collect();
        // Lines run along x, whatever order the sweep visited the points in.
        let line = |col: usize| {
            let mut points: Vec<(f64, f64)> = rows
                .iter()
                .map(|r| (number(r, x), number(r, col)))
                .collect();
            points.sort_by(|a, b| a.0.total_cmp(&b.0));
            points
        };
        series.push(Series {
            label: label(k),
            points: line(y),
        });
        if let Some(rc) = reference {
            series.push(Series {
                label: format!(
                    "{} ({})",
                    label(k),
                    spec.y_reference_label.as_deref().unwrap_or("reference")
                ),
                points: line(rc),
            });
        }
    }
    Ok(Chart {
        title: spec.title.clone(),
        x_label: spec.x_label.clone(),
        y_label: spec.y_label.clone(),
        series,
        width_px: 820,
        height_px: 480,
    })
}

/// What `regenerate` wrote for one study.
#[derive(Debug, Clone)]
pub struct Written {
    pub study: PathBuf,
    pub points: usize,
    pub failed: usize,
    pub files: Vec<PathBuf>,
}

/// The study files of a directory, by name.
pub fn files(dir: &Path) -> Result<Vec<PathBuf>, StudyError> {
    let entries = std::fs::read_dir(dir).map_err(|source| StudyError::Io {
        path: dir.into(),
        source,
    })?;
    let mut files: Vec<PathBuf> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "json"))
        .collect();
    files.sort();
    Ok(files)
}

/// Runs every study of `dir` and writes `<study>.csv` and `<study>-<plot>.svg` beside it.
pub fn regenerate(dir: &Path, threads: usize) -> Result<Vec<Written>, StudyError> {
    let mut written = Vec::new();
    for path in files(dir)? {
        let study = read(&path)?;
        let out = run(&study, &path, threads)?;
        let stem = path
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default();
        let write = |target: PathBuf, text: &str| {
            std::fs::write(&target, text).map_err(|source| StudyError::Io {
                path: target.clone(),
                source,
            })?;
            Ok::<PathBuf, StudyError>(target)
        };
        let csv = out.table.to_csv().map_err(|e| StudyError::Io {
            path: path.clone(),
            source: std::io::Error::other(e.to_string()),
        })?;
        let mut files = vec![write(dir.join(format!("{stem}.csv")), &csv)?];
        for (name, svg) in &out.charts {
            files.push(write(dir.join(format!("{stem}-{name}.svg")), svg)?);
        }
        written.push(Written {
            study: path,
            points: out.table.rows.len(),
            failed: out.failed,
            files,
        });
    }
    Ok(written)
}
