//! The command line: argument types and the commands they run. Each command
//! returns its JSON output or a typed failure that `main` maps to an exit status.

use std::io::Read;
use std::path::PathBuf;

use clap::{Args, Parser, Subcommand};

use sailtrim_physics::geometry::avl::{AvlError, parse_avl_with};

use crate::reference;
use crate::run::{self, Run};
use crate::serve::{RequestLimits, ServeArgs};
use crate::sweep::SweepSettings;
use crate::wire::diagnostics::{Failure, ProblemType};
use crate::wire::dynamics::{SimulateRequest, SimulationLimits};
use crate::wire::geometry::Geometry;
use crate::wire::request::{AnalysisRequest, Sounding, SoundingFormat, Wind};
use crate::wire::sweep::{SweepRequest, SweepResponse, SweepResult};
use crate::wire::table;
use crate::wire::vlm::VlmRequest;
use crate::wire::wind_csv::wind_from_csv;
use crate::wire::{InputError, from_json_strict};
use sailtrim_physics::Budget;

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
        /// Also the modes of the motion about the trim (as `"dynamics": true`).
        #[arg(long)]
        dynamics: bool,
        /// The wind replacing the request's `wind`: a radiosonde sounding (Wyoming TEXT:LIST or TEXT:CSV, IGRA2 v2; detected by content) or a CSV table (`altitude_m,east_mps,north_mps` or `altitude_m,speed_mps,direction_deg`, meteorological direction).
        #[arg(long, value_name = "FILE")]
        wind: Option<PathBuf>,
        #[command(flatten)]
        limits: RequestLimits,
    },
    /// The modes of the motion about the trim, as a table (the analysis with `--dynamics`).
    Modes {
        /// JSON analysis request (`-` for standard input); absent: the reference design.
        file: Option<String>,
        /// The wind replacing the request's `wind`: a radiosonde sounding (Wyoming TEXT:LIST or TEXT:CSV, IGRA2 v2; detected by content) or a CSV table (`altitude_m,east_mps,north_mps` or `altitude_m,speed_mps,direction_deg`, meteorological direction).
        #[arg(long, value_name = "FILE")]
        wind: Option<PathBuf>,
        #[command(flatten)]
        limits: RequestLimits,
    },
    /// Nonlinear simulation about the trim (the body of `POST /v1/simulate`).
    Simulate(SimulateArgs),
    /// The chapter-3 closed forms for a design candidate (no vortex lattice).
    Estimate {
        /// JSON analysis request (`-` for standard input); absent: the reference design.
        file: Option<String>,
        /// The wind replacing the request's `wind`: a radiosonde sounding (Wyoming TEXT:LIST or TEXT:CSV, IGRA2 v2; detected by content) or a CSV table (`altitude_m,east_mps,north_mps` or `altitude_m,speed_mps,direction_deg`, meteorological direction).
        #[arg(long, value_name = "FILE")]
        wind: Option<PathBuf>,
        #[command(flatten)]
        limits: RequestLimits,
    },
    /// A parametric sweep (the body of `POST /v1/sweep`), written as CSV, NDJSON or JSON.
    Sweep(SweepArgs),
    /// Regenerates the design studies: each `*.json` study of DIR gets its CSV and SVG plots.
    Studies {
        /// Directory of study files.
        #[arg(default_value = "docs/studies")]
        dir: PathBuf,
        /// Solver threads (default: one per core).
        #[arg(long)]
        threads: Option<usize>,
    },
}

#[derive(Debug, Args)]
pub struct SweepArgs {
    /// JSON sweep request (`-` for standard input).
    pub file: String,
    /// Output format.
    #[arg(long, value_enum, default_value = "csv")]
    pub format: SweepFormat,
    /// Write here instead of standard output.
    #[arg(long, short)]
    pub output: Option<PathBuf>,
    /// Solver threads (default: one per core).
    #[arg(long)]
    pub threads: Option<usize>,
    /// Most points accepted.
    #[arg(long, default_value_t = 100_000)]
    pub max_points: usize,
    /// The limits of each point, as the service's (the deadline is per point).
    #[command(flatten)]
    pub limits: RequestLimits,
    /// Run only shard I of N (a contiguous block of the points; indices are kept),
    /// e.g. `--shard $(JOB_COMPLETION_INDEX)/100` in a Kubernetes Indexed Job.
    #[arg(long, value_name = "I/N")]
    pub shard: Option<String>,
}

#[derive(Debug, Args)]
pub struct SimulateArgs {
    /// JSON simulation request (`-` for standard input); absent: the reference design along its first mode.
    pub file: Option<String>,
    /// Output format.
    #[arg(long, value_enum, default_value = "json")]
    pub format: SimulateFormat,
    /// Write here instead of standard output.
    #[arg(long, short)]
    pub output: Option<PathBuf>,
    #[command(flatten)]
    pub limits: RequestLimits,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum SimulateFormat {
    /// The response of `POST /v1/simulate`.
    Json,
    /// One row per sample: time, states, outputs.
    Csv,
    /// A plot of the angles over time.
    Svg,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum SweepFormat {
    /// One row per point, in input order (see `wire::table`).
    Csv,
    /// One JSON result per line, in input order.
    Ndjson,
    /// One JSON document (the answer of `POST /v1/sweep` without streaming).
    Json,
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
    /// An AVL geometry file instead of a JSON request; its AFILE airfoil files are read relative to its folder.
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
    /// Include the forces on the trailing legs (AVL's LTRFORCE; AVL 3.52 starts without them).
    #[arg(long)]
    pub trailing_leg_forces: bool,
    #[command(flatten)]
    pub limits: RequestLimits,
}

/// Why a command failed.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    /// The one vocabulary of the service: invalid input, no equilibrium, past the deadline.
    #[error("{}", describe(.0))]
    Failure(Box<Failure>),
    #[error("cannot read {path}: {source}")]
    Read {
        path: String,
        source: std::io::Error,
    },
    /// An airfoil file that an AVL file's AFILE line names and that cannot be read.
    #[error("{avl}: line {line}: AFILE \"{file}\": cannot read {path}: {source}")]
    Airfoil {
        avl: String,
        line: usize,
        file: String,
        path: String,
        source: std::io::Error,
    },
    #[error("study: {0}")]
    Study(String),
    #[error("cannot write {path}: {source}")]
    Write {
        path: String,
        source: std::io::Error,
    },
}

impl From<Failure> for CliError {
    fn from(f: Failure) -> CliError {
        CliError::Failure(Box::new(f))
    }
}

impl From<InputError> for CliError {
    fn from(e: InputError) -> CliError {
        CliError::Failure(Box::new(e.into()))
    }
}

/// A failure as the command line prints it: the title and detail, each
/// field by pointer, and the diagnostics as JSON.
fn describe(f: &Failure) -> String {
    let mut out = match f.problem_type() {
        ProblemType::NoEquilibrium => format!("no equilibrium: {}", f.detail),
        ProblemType::MalformedJson => format!("malformed JSON: {}", f.detail),
        ProblemType::InvalidRequest => f
            .errors
            .iter()
            .map(|e| {
                if e.pointer.is_empty() {
                    e.message.clone()
                } else {
                    format!("{}: {}", e.pointer, e.message)
                }
            })
            .collect::<Vec<_>>()
            .join("\n"),
        _ => format!("{}: {}", f.title.to_lowercase(), f.detail),
    };
    if let Some(d) = &f.diagnostics {
        out.push('\n');
        out.push_str(&to_json(d));
    }
    out
}

impl CliError {
    /// Exit status: 2 for bad input, 3 when no equilibrium was found, 4 past the deadline.
    pub fn exit_code(&self) -> i32 {
        match self {
            CliError::Failure(f) => match f.problem_type() {
                ProblemType::NoEquilibrium => 3,
                ProblemType::DeadlineExceeded => 4,
                _ => 2,
            },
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

/// The geometry of the AVL file at `path`, with the text of every airfoil
/// file its AFILE lines name. A relative name is taken relative to the
/// `.avl` file's folder: AVL opens it relative to its working directory,
/// which is that folder when AVL is run there, as its samples are; an
/// absolute name is used as it is. A file that cannot be read is an error
/// naming the AFILE line, the name and the path tried.
fn avl_geometry(path: &std::path::Path) -> Result<Geometry, CliError> {
    use std::cell::RefCell;
    use std::collections::BTreeMap;

    let shown = path.display().to_string();
    let text = read_text(&shown)?;
    let folder = path.parent().unwrap_or(std::path::Path::new(""));
    let airfoils: RefCell<BTreeMap<String, String>> = RefCell::default();
    let unreadable: RefCell<BTreeMap<String, (String, std::io::Error)>> = RefCell::default();
    let read = |name: &str| {
        let file = folder.join(name);
        match std::fs::read_to_string(&file) {
            Ok(t) => {
                airfoils.borrow_mut().insert(name.to_string(), t.clone());
                Some(t)
            }
            Err(e) => {
                unreadable
                    .borrow_mut()
                    .insert(name.to_string(), (file.display().to_string(), e));
                None
            }
        }
    };
    // Other errors are the request's to report (with their line), once the
    // geometry is converted.
    if let Err(AvlError::MissingAirfoil { line, file, .. }) = parse_avl_with(&text, &read)
        && let Some((tried, source)) = unreadable.borrow_mut().remove(&file)
    {
        return Err(CliError::Airfoil {
            avl: shown,
            line,
            file,
            path: tried,
            source,
        });
    }
    Ok(Geometry {
        avl: Some(text),
        airfoils: airfoils.into_inner(),
        ..Geometry::default()
    })
}

fn to_json<T: serde::Serialize>(value: &T) -> String {
    // Serialising our own plain structs of finite numbers cannot fail.
    serde_json::to_string_pretty(value).unwrap_or_else(|e| format!("{{\"error\": \"{e}\"}}"))
}

/// Runs a command and returns what it prints.
pub fn run(command: Command) -> Result<String, CliError> {
    match command {
        Command::Serve(_) | Command::Healthcheck { .. } => Ok(String::new()),
        Command::Sweep(args) => sweep(&args).map(|()| String::new()),
        Command::Studies { dir, threads } => {
            let written = crate::study::regenerate(&dir, threads.unwrap_or_else(cores))
                .map_err(|e| CliError::Study(e.to_string()))?;
            Ok(written
                .iter()
                .map(|w| {
                    format!(
                        "{}: {} points, {} failed -> {}",
                        w.study.display(),
                        w.points,
                        w.failed,
                        w.files
                            .iter()
                            .map(|f| f.display().to_string())
                            .collect::<Vec<_>>()
                            .join(", ")
                    )
                })
                .collect::<Vec<_>>()
                .join("\n"))
        }
        Command::Atmosphere { altitude_m } => {
            Ok(to_json(&run::atmosphere(altitude_m, "altitude_m")?))
        }
        Command::Example { which } => match which {
            ExampleKind::Analyze => Ok(to_json(&reference::analysis_request())),
            ExampleKind::Vlm => Ok(to_json(&reference::vlm_request())),
        },
        Command::Vlm(args) => vlm(args),
        Command::Estimate { file, wind, limits } => {
            let request = analysis_request(file, wind)?;
            let budget = budget(&limits)?;
            Ok(to_json(&run::estimate(
                &request,
                &Run::new(&limits.analysis(), budget),
            )?))
        }
        Command::Analyze {
            file,
            dynamics,
            wind,
            limits,
        } => {
            let mut request = analysis_request(file, wind)?;
            request.dynamics |= dynamics;
            let budget = budget(&limits)?;
            let (response, _) = run::analysis(&request, &Run::new(&limits.analysis(), budget))?;
            Ok(to_json(&response))
        }
        Command::Modes { file, wind, limits } => {
            let mut request = analysis_request(file, wind)?;
            request.dynamics = true;
            let budget = budget(&limits)?;
            let (response, _) = run::analysis(&request, &Run::new(&limits.analysis(), budget))?;
            Ok(crate::modes::table(&response))
        }
        Command::Simulate(args) => simulate(&args),
    }
}

/// The budget of a single command's request, whose lattice may be built
/// on every core of the machine (the answer is the same on any number).
fn budget(limits: &RequestLimits) -> Result<Budget, CliError> {
    let threads = std::thread::available_parallelism().map_or(1, usize::from);
    limits
        .budget_from_now()
        .map(|b| b.with_threads(threads))
        .map_err(|m| InputError::field("--deadline-s", m).into())
}

/// The request of `file` (or the reference design), with the wind of
/// `wind` (a sounding or a CSV table) when one is given.
fn analysis_request(
    file: Option<String>,
    wind: Option<PathBuf>,
) -> Result<AnalysisRequest, CliError> {
    let mut request = match file {
        Some(path) => from_json_strict::<AnalysisRequest>(&read_text(&path)?)?,
        None => reference::analysis_request(),
    };
    if let Some(path) = wind {
        let shown = path.display().to_string();
        let text = read_text(&shown)?;
        let name = format!("--wind {shown}");
        let beyond_data = request.wind.beyond_data;
        request.wind = if sailtrim_winds::detect(&text).is_some() {
            // Read here so that an error names the file; the request carries the text.
            let sounding = Sounding {
                format: SoundingFormat::Auto,
                text,
            };
            crate::wire::sounding::read(&sounding)
                .map_err(|e| InputError::field(&name, e.message))?;
            Wind {
                profile: Vec::new(),
                sounding: Some(sounding),
                beyond_data,
            }
        } else {
            wind_from_csv(&text, &name)?
        };
        request.wind.beyond_data = beyond_data;
    }
    Ok(request)
}

fn simulate(args: &SimulateArgs) -> Result<String, CliError> {
    let request = match &args.file {
        Some(path) => from_json_strict::<SimulateRequest>(&read_text(path)?)?,
        None => reference::simulate_request(),
    };
    let budget = budget(&args.limits)?;
    let r = run::simulate(
        &request,
        &Run::new(&args.limits.analysis(), budget),
        &SimulationLimits::default(),
    )?;
    let text = match args.format {
        SimulateFormat::Json => to_json(&r),
        SimulateFormat::Csv => r
            .to_csv()
            .map_err(|e| Failure::new(ProblemType::Internal, e.to_string()))?,
        SimulateFormat::Svg => run::simulation_svg(&r)?,
    };
    match &args.output {
        // `main` ends the output with its own newline.
        None => Ok(text.trim_end().to_string()),
        Some(p) => {
            std::fs::write(p, text).map_err(|source| CliError::Write {
                path: p.display().to_string(),
                source,
            })?;
            Ok(String::new())
        }
    }
}

fn vlm(args: VlmArgs) -> Result<String, CliError> {
    let mut request = if let Some(path) = &args.avl {
        VlmRequest {
            geometry: avl_geometry(path)?,
            condition: Default::default(),
            trim: None,
            trailing_leg_forces: false,
        }
    } else if let Some(path) = &args.file {
        from_json_strict::<VlmRequest>(&read_text(path)?)?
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
    if args.trailing_leg_forces {
        request.trailing_leg_forces = true;
    }
    let budget = budget(&args.limits)?;
    let limits = args.limits.analysis().geometry;
    Ok(to_json(&run::aero(&request, &limits, &budget)?))
}

/// Writes rows in input order as the points finish (out of order).
struct OrderedWriter {
    out: Box<dyn std::io::Write + Send>,
    format: SweepFormat,
    columns: table::Columns,
    next: usize,
    pending: std::collections::BTreeMap<usize, SweepResult>,
    all: Vec<SweepResult>,
    error: Option<std::io::Error>,
}

impl OrderedWriter {
    fn push(&mut self, r: SweepResult) {
        self.pending.insert(r.index, r);
        while let Some(r) = self.pending.remove(&self.next) {
            self.next += 1;
            let written = match self.format {
                SweepFormat::Csv => {
                    let mut w = csv::WriterBuilder::new()
                        .has_headers(false)
                        .from_writer(Vec::new());
                    let _ = w.write_record(self.columns.row(&r));
                    let bytes = w.into_inner().unwrap_or_default();
                    self.out.write_all(&bytes)
                }
                SweepFormat::Ndjson => {
                    let line = serde_json::to_string(&r).unwrap_or_default();
                    writeln!(self.out, "{line}")
                }
                SweepFormat::Json => {
                    self.all.push(r);
                    Ok(())
                }
            };
            if let Err(e) = written
                && self.error.is_none()
            {
                self.error = Some(e);
            }
        }
    }
}

/// `sailtrim sweep`: runs on this machine's cores with a progress bar on a terminal.
fn sweep(args: &SweepArgs) -> Result<(), CliError> {
    use std::io::Write;
    let request: SweepRequest = from_json_strict(&read_text(&args.file)?)?;
    let shard = match &args.shard {
        None => None,
        Some(spec) => {
            let parsed = spec
                .split_once('/')
                .and_then(|(i, n)| Some((i.trim().parse().ok()?, n.trim().parse().ok()?)));
            match parsed {
                Some(p) => Some(p),
                None => {
                    return Err(InputError::field(
                        "--shard",
                        format!("expected I/N, got \"{spec}\""),
                    )
                    .into());
                }
            }
        }
    };
    let plan = request.plan_shard(args.max_points, shard)?;
    let first = plan.points.first().map_or(0, |p| p.index);
    budget(&args.limits)?;
    let n = plan.points.len();
    let threads = args.threads.unwrap_or_else(cores).max(1);
    let path = args
        .output
        .as_ref()
        .map_or("standard output".to_string(), |p| p.display().to_string());
    let write_error = |source| CliError::Write {
        path: path.clone(),
        source,
    };
    let mut out: Box<dyn Write + Send> = match &args.output {
        Some(p) => Box::new(std::io::BufWriter::new(
            std::fs::File::create(p).map_err(write_error)?,
        )),
        None => Box::new(std::io::BufWriter::new(std::io::stdout())),
    };
    let columns = table::Columns::of(&plan);
    if args.format == SweepFormat::Csv {
        let mut w = csv::Writer::from_writer(Vec::new());
        let _ = w.write_record(columns.header());
        out.write_all(&w.into_inner().unwrap_or_default())
            .map_err(write_error)?;
    }
    // Hidden by indicatif when standard error is not a terminal.
    let bar = indicatif::ProgressBar::new(n as u64);
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{spinner} {bar:40} {pos}/{len} points  {per_sec}  eta {eta}  {msg}",
        )
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    let writer = std::sync::Mutex::new(OrderedWriter {
        out,
        format: args.format,
        columns,
        next: first,
        pending: Default::default(),
        all: Vec::new(),
        error: None,
    });
    let failed = std::sync::atomic::AtomicUsize::new(0);
    let started = std::time::Instant::now();
    let settings = SweepSettings {
        limits: args.limits.analysis(),
        point_deadline_s: args.limits.deadline_s,
        budget: Budget::unlimited(),
        stop: None,
    };
    crate::sweep::run_collect_with(plan, settings, threads, &|r: SweepResult| {
        if r.error.is_some() {
            let f = failed.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
            bar.set_message(format!("{f} failed"));
        }
        bar.inc(1);
        if let Ok(mut w) = writer.lock() {
            w.push(r);
        }
    });
    bar.finish_and_clear();
    let elapsed = started.elapsed().as_secs_f64();
    let mut w = writer.into_inner().unwrap_or_else(|e| e.into_inner());
    let failed = failed.into_inner();
    if args.format == SweepFormat::Json {
        let doc = SweepResponse {
            points: n,
            succeeded: n - failed,
            failed,
            elapsed_s: elapsed,
            results: std::mem::take(&mut w.all),
        };
        let text = to_json(&doc);
        writeln!(w.out, "{text}").map_err(write_error)?;
    }
    if let Some(e) = w.error.take() {
        return Err(write_error(e));
    }
    w.out.flush().map_err(write_error)?;
    eprintln!(
        "{} of {n} points solved, {failed} failed, in {elapsed:.2} s ({:.1} points/s on {threads} thread{})",
        n - failed,
        n as f64 / elapsed.max(1e-9),
        if threads == 1 { "" } else { "s" }
    );
    Ok(())
}

fn cores() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}
