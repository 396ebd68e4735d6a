//! The invariants of `ARCHITECTURE.md` that a reading of the source can
//! check: one run pipeline, one budget, a physics crate without I/O. Each
//! test names the files that break its rule.

use std::fs;
use std::path::{Path, PathBuf};

/// Every `.rs` file under `dir`, with its text up to its first
/// `#[cfg(test)]` (tests may build problems any way they like).
fn sources(dir: &str) -> Vec<(PathBuf, String)> {
    fn walk(dir: &Path, out: &mut Vec<(PathBuf, String)>) {
        let mut entries: Vec<_> = fs::read_dir(dir)
            .expect("readable source folder")
            .map(|e| e.expect("entry").path())
            .collect();
        entries.sort();
        for path in entries {
            if path.is_dir() {
                walk(&path, out);
            } else if path.extension().is_some_and(|e| e == "rs") {
                let text = fs::read_to_string(&path).expect("utf-8 source");
                let code = match text.find("#[cfg(test)]") {
                    Some(i) => text[..i].to_owned(),
                    None => text,
                };
                out.push((path, code));
            }
        }
    }
    let mut out = Vec::new();
    walk(&Path::new(env!("CARGO_MANIFEST_DIR")).join(dir), &mut out);
    out
}

/// The lines of `code` that are code (not comments) and contain `needle`.
fn uses<'a>(code: &'a str, needle: &str) -> Vec<&'a str> {
    code.lines()
        .filter(|l| {
            let t = l.trim_start();
            !t.starts_with("//") && t.contains(needle)
        })
        .collect()
}

fn relative(path: &Path) -> String {
    path.strip_prefix(env!("CARGO_MANIFEST_DIR"))
        .unwrap_or(path)
        .display()
        .to_string()
}

#[test]
fn every_entry_point_converts_and_analyses_through_src_run() {
    // The conversion (which meshes and factors under the budget), the
    // analysis, the closed forms and the dynamics are entered only by
    // `src/run.rs`, so every endpoint and command gets the same budget, the
    // same error mapping and the same finite check.
    let entries = [
        "to_problem_with(",
        "analyze_from(",
        "analysis::analyze(",
        "analysis::estimate(",
        "Dynamics::new(",
    ];
    let mut found = Vec::new();
    for (path, code) in sources("src") {
        if path.ends_with("src/run.rs") {
            continue;
        }
        for needle in entries {
            for line in uses(&code, needle) {
                if !line.contains("fn ") {
                    found.push(format!("{}: {}", relative(&path), line.trim()));
                }
            }
        }
    }
    assert!(
        found.is_empty(),
        "entered outside src/run.rs:\n{}",
        found.join("\n")
    );
}

#[test]
fn one_budget_carries_every_deadline() {
    // A deadline is a `sailtrim_physics::Budget`: no other struct holds an
    // instant to stop at, in the physics or at its edge.
    let mut found = Vec::new();
    for dir in ["src", "crates/sailtrim-physics/src"] {
        for (path, code) in sources(dir) {
            if path.ends_with("src/budget.rs") {
                continue;
            }
            for line in code.lines() {
                let t = line.trim();
                let field = t.starts_with("pub deadline:") || t.starts_with("deadline:");
                if field && t.contains("Instant") {
                    found.push(format!("{}: {t}", relative(&path)));
                }
            }
        }
    }
    assert!(
        found.is_empty(),
        "deadlines outside Budget:\n{}",
        found.join("\n")
    );
}

#[test]
fn the_physics_crate_has_no_io_http_or_json() {
    let manifest = fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("crates/sailtrim-physics/Cargo.toml"),
    )
    .expect("the physics manifest");
    let deps = manifest
        .split("[dependencies]")
        .nth(1)
        .and_then(|d| d.split("\n[").next())
        .unwrap_or("");
    for banned in ["serde", "tokio", "axum", "hyper", "tracing", "reqwest"] {
        assert!(
            !deps.lines().any(|l| l.trim_start().starts_with(banned)),
            "the physics crate depends on {banned}"
        );
    }
    let mut found = Vec::new();
    for (path, code) in sources("crates/sailtrim-physics/src") {
        for needle in [
            "std::fs",
            "std::net",
            "std::io::Read",
            "File::open",
            "serde",
        ] {
            for line in uses(&code, needle) {
                found.push(format!("{}: {}", relative(&path), line.trim()));
            }
        }
    }
    assert!(
        found.is_empty(),
        "I/O or JSON in the physics:\n{}",
        found.join("\n")
    );
}

#[test]
fn model_failures_are_typed_not_strings() {
    // A failure of the model (no dynamics, no equilibrium, a stopped budget)
    // is matched by variant to its problem type and pointer; a `String`
    // cause would be matched by text again. Parse errors may quote the text
    // they could not read.
    let enums = [
        (
            "crates/sailtrim-physics/src/dynamics/error.rs",
            "DynamicsError",
        ),
        (
            "crates/sailtrim-physics/src/analysis/error.rs",
            "AnalysisError",
        ),
        ("crates/sailtrim-physics/src/budget.rs", "Stopped"),
    ];
    for (file, name) in enums {
        let text = fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join(file))
            .unwrap_or_else(|e| panic!("{file}: {e}"));
        let start = text
            .find(&format!("pub enum {name} {{"))
            .unwrap_or_else(|| panic!("{file} defines {name}"));
        let body = &text[start..start + text[start..].find("\n}").expect("the enum ends")];
        let strings: Vec<&str> = uses(body, "String");
        assert!(
            strings.is_empty(),
            "{name} carries strings:\n{}",
            strings.join("\n")
        );
    }
}
