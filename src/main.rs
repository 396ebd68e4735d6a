//! The `sailtrim` binary: parses arguments, serves HTTP (the default) or
//! runs a command, and maps failures to exit statuses (2: bad input, 3: no
//! equilibrium, 4: past the deadline, 1: the service could not run or is
//! unhealthy).

use std::io::Write;
use std::time::Duration;

use clap::Parser;

use sailtrim::cli::{Cli, Command, run};
use sailtrim::serve::{self, ServeArgs};

fn main() {
    let cli = Cli::parse();
    match cli.command {
        None => match ServeArgs::from_environment() {
            Ok(args) => serve_blocking(args),
            Err(e) => {
                eprintln!("error: {e}");
                std::process::exit(1);
            }
        },
        Some(Command::Serve(args)) => serve_blocking(args),
        Some(Command::Healthcheck { url, timeout_s }) => {
            match serve::healthcheck(&url, Duration::from_secs_f64(timeout_s.clamp(0.1, 60.0))) {
                Ok(()) => println!("healthy"),
                Err(e) => {
                    eprintln!("{e}");
                    std::process::exit(1);
                }
            }
        }
        Some(command) => match run(command) {
            // A closed pipe (`| head`) is not an error worth a panic.
            Ok(out) if out.is_empty() => {}
            Ok(out) => {
                let _ = writeln!(std::io::stdout(), "{out}");
            }
            Err(e) => {
                eprintln!("error: {e}");
                std::process::exit(e.exit_code());
            }
        },
    }
}

fn serve_blocking(args: ServeArgs) {
    serve::init_logging();
    let runtime = match tokio::runtime::Builder::new_multi_thread()
        .worker_threads(args.io_threads.max(1))
        .enable_all()
        .build()
    {
        Ok(r) => r,
        Err(e) => {
            eprintln!("cannot start the async runtime: {e}");
            std::process::exit(1);
        }
    };
    if let Err(e) = runtime.block_on(serve::serve(args)) {
        tracing::error!(error = %e, "the service stopped on an error");
        eprintln!("error: {e}");
        std::process::exit(1);
    }
}
