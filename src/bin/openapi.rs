//! Writes the OpenAPI document the code generates to `openapi/openapi.json`
//! (or prints it with `--stdout`): `cargo run --bin openapi`.

fn main() {
    let doc = sailtrim::api::openapi::document_json();
    if std::env::args().any(|a| a == "--stdout") {
        print!("{doc}");
        return;
    }
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/openapi/openapi.json");
    if let Err(e) = std::fs::write(path, doc) {
        eprintln!("cannot write {path}: {e}");
        std::process::exit(1);
    }
    println!("wrote {path}");
}
