//! The command line: argument types and the commands they run. Each command
//! returns its JSON output or a typed failure that `main` maps to an exit status.

use std::io::Read;
use std::path::PathBuf;

use clap::{Args, Parser, Subcommand};

use sailtrim_physics::geometry::GeometryLimits;

use crate::reference;
use crate::serve::ServeArgs;
use crate::wire::analysis::{self, AnalysisError, AnalysisLimits, AnalysisRequest};
use crate::wire::estimate;
use crate::wire::geometry::GeometryDto;
use crate::wire::vlm::{VlmRequest, analyze};
use crate::wire::{InputError, atmosphere::atmosphere, from_json};

#[derive(Debug, Parser)]
#[command(
    name = "sailtrim",
    version,
    about = "Design analysis of sails that guide high-altitude balloons"
)]
pub struct Cli {
    /// Without a command: serve HTTP (as `serve` with its defaults and environment).
    #[command(subcommand)]
    pub command: Option<Command>,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Serve the HTTP API (the default command).
    Serve(ServeArgs),
    /// Exit 0 if the service answers 200 at the URL (container health checks).
    Healthcheck {
        #[arg(long, default_value = "http://127.0.0.1:8080/healthz")]
        url: String,
        /// Seconds to wait.
        #[arg(long, default_value_t = 3.0)]
        timeout_s: f64,
    },
    /// US Standard Atmosphere 1976 at a geometric altitude (0–86 000 m), as JSON.
    Atmosphere {
        /// Geometric altitude above mean sea level, m.
        #[arg(allow_negative_numbers = true)]
        altitude_m: f64,
    },
    /// The vortex-lattice method alone: coefficients, derivatives, span loading.
    Vlm(VlmArgs),
    /// Prints a built-in example request.
    Example {
        /// Which request: `analyze` (the reference design) or `vlm` (its sail at α = 4°).
        #[arg(default_value = "analyze")]
        which: ExampleKind,
    },
    /// Full equilibrium analysis of a design candidate: trim, guidance, drift, stability.
    Analyze {
        /// JSON request file (`-` for standard input); absent: the reference design.
        file: Option<String>,
    },
    /// The chapter-3 closed forms for a design candidate (no vortex lattice).
    Estimate {
        /// JSON analysis request (`-` for standard input); absent: the reference design.
        file: Option<String>,
    },
}

#[derive(Debug, Clone, Copy, clap::ValueEnum)]
pub enum ExampleKind {
    Analyze,
    Vlm,
}

#[derive(Debug, Args)]
pub struct VlmArgs {
    /// JSON request file (`-` for standard input); absent: the reference sail.
    pub file: Option<String>,
    /// An AVL geometry file instead of a JSON request.
    #[arg(long, conflicts_with = "file")]
    pub avl: Option<PathBuf>,
    /// Angle of attack, degrees (overrides the request's).
    #[arg(long, allow_negative_numbers = true)]
    pub alpha_deg: Option<f64>,
    /// Sideslip, degrees (overrides the request's).
    #[arg(long, allow_negative_numbers = true)]
    pub beta_deg: Option<f64>,
    /// Mach number for Prandtl–Glauert.
    #[arg(long)]
    pub mach: Option<f64>,
    /// Control deflection NAME=DEG (repeatable).
    #[arg(
        long = "control",
        value_name = "NAME=DEG",
        allow_negative_numbers = true
    )]
    pub controls: Vec<String>,
    /// Trim this control to Cm = 0 at the given α.
    #[arg(long)]
    pub trim: Option<String>,
    /// Most panels accepted.
    #[arg(long, default_value_t = GeometryLimits::default().max_panels)]
    pub max_panels: usize,
}

/// Why a command failed.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    #[error("{0}")]
    Input(#[from] InputError),
    #[error("no equilibrium: {message}\n{diagnostics}")]
    NoEquilibrium {
        message: String,
        diagnostics: String,
    },
    #[error("cannot read {path}: {source}")]
    Read {
        path: String,
        source: std::io::Error,
    },
}

impl CliError {
    /// Exit status: 2 for bad input, 3 when no equilibrium was found.
    pub fn exit_code(&self) -> i32 {
        match self {
            CliError::NoEquilibrium { .. } => 3,
            _ => 2,
        }
    }
}

fn read_text(path: &str) -> Result<String, CliError> {
    let mut text = String::new();
    let result = if path == "-" {
        std::io::stdin().read_to_string(&mut text).map(|_| ())
    } else {
        std::fs::read_to_string(path).map(|t| text = t)
    };
    result.map_err(|source| CliError::Read {
        path: path.to_string(),
        source,
    })?;
    Ok(text)
}

fn to_json<T: serde::Serialize>(value: &T) -> String {
    // Serialising our own plain structs of finite numbers cannot fail.
    serde_json::to_string_pretty(value).unwrap_or_else(|e| format!("{{\"error\": \"{e}\"}}"))
}

/// Runs a command and returns what it prints.
pub fn run(command: Command) -> Result<String, CliError> {
    match command {
        Command::Serve(_) | Command::Healthcheck { .. } => Ok(String::new()),
        Command::Atmosphere { altitude_m } => Ok(to_json(&atmosphere(altitude_m, "altitude_m")?)),
        Command::Example { which } => match which {
            ExampleKind::Analyze => Ok(to_json(&reference::analysis_request())),
            ExampleKind::Vlm => Ok(to_json(&reference::vlm_request())),
        },
        Command::Vlm(args) => vlm(args),
        Command::Estimate { file } => {
            let request = analysis_request(file)?;
            Ok(to_json(&estimate::estimate(
                &request,
                &AnalysisLimits::default(),
            )?))
        }
        Command::Analyze { file } => {
            let request = analysis_request(file)?;
            let problem = request.to_problem(&AnalysisLimits::default())?;
            match analysis::analyze(&problem) {
                Ok(r) => Ok(to_json(&r)),
                Err(AnalysisError::Input(e)) => Err(e.into()),
                Err(AnalysisError::NoEquilibrium {
                    message,
                    diagnostics,
                }) => Err(CliError::NoEquilibrium {
                    message,
                    diagnostics: to_json(&diagnostics),
                }),
                Err(AnalysisError::Deadline) => Err(CliError::NoEquilibrium {
                    message: "the solve ran past its deadline".into(),
                    diagnostics: "{}".into(),
                }),
            }
        }
    }
}

fn analysis_request(file: Option<String>) -> Result<AnalysisRequest, CliError> {
    Ok(match file {
        Some(path) => from_json::<AnalysisRequest>(&read_text(&path)?)?,
        None => reference::analysis_request(),
    })
}

fn vlm(args: VlmArgs) -> Result<String, CliError> {
    let mut request = if let Some(path) = &args.avl {
        let path = path.display().to_string();
        VlmRequest {
            geometry: GeometryDto {
                avl: Some(read_text(&path)?),
                ..GeometryDto::default()
            },
            condition: Default::default(),
            trim: None,
        }
    } else if let Some(path) = &args.file {
        from_json::<VlmRequest>(&read_text(path)?)?
    } else {
        reference::vlm_request()
    };
    let c = &mut request.condition;
    if let Some(a) = args.alpha_deg {
        c.alpha_deg = a;
    }
    if let Some(b) = args.beta_deg {
        c.beta_deg = b;
    }
    if args.mach.is_some() {
        c.mach = args.mach;
    }
    for spec in &args.controls {
        let (name, deg) = spec
            .split_once('=')
            .and_then(|(n, d)| Some((n.trim(), d.trim().parse::<f64>().ok()?)))
            .ok_or_else(|| {
                InputError::field("--control", format!("expected NAME=DEG, got \"{spec}\""))
            })?;
        c.controls_deg.insert(name.to_string(), deg);
    }
    if args.trim.is_some() {
        request.trim = args.trim.clone();
    }
    let limits = GeometryLimits {
        max_panels: args.max_panels,
    };
    let problem = request.to_problem(&limits)?;
    Ok(to_json(&analyze(&problem, &request)?))
}
