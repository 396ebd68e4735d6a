//! The `sailtrim` binary: parses arguments, runs a command, maps failures to
//! exit statuses (2: bad input).

use clap::Parser;

use sailtrim::cli::{Cli, run};

fn main() {
    let cli = Cli::parse();
    match run(cli.command) {
        Ok(out) => println!("{out}"),
        Err(e) => {
            eprintln!("error: {e}");
            std::process::exit(e.exit_code());
        }
    }
}
