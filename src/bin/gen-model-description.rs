//! Writes the modelDescription.xml and the OSP-IS `<model>_OspModelDescription.xml` of each
//! exported model from its variable table (`--check` compares instead; `--markdown` prints the
//! README's MpsTank variable table).

use mps_tank::fmi2::osp;
use mps_tank::fmi2::variables::{ModelInfo, markdown_table};
use mps_tank::fmi2::xml::model_description;
use mps_tank::models::{ship_roll, tank};

/// Each model and where its modelDescription.xml lives.
fn models() -> [(ModelInfo, &'static str); 2] {
    [
        (tank::model_info(), "modelDescription/modelDescription.xml"),
        (ship_roll::model_info(), "modelDescription/ShipRoll.xml"),
    ]
}

/// Every generated file: path relative to the crate and its text.
fn files() -> Vec<(String, String)> {
    let mut out = Vec::new();
    for (info, rel) in models() {
        out.push((rel.to_string(), model_description(&info)));
        if let Some(text) = osp::osp_model_description(&info) {
            out.push((format!("modelDescription/{}", osp::file_name(&info)), text));
        }
    }
    out
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if args.iter().any(|a| a == "--markdown") {
        print!("{}", markdown_table(&tank::model_info()));
        return;
    }
    let check = args.iter().any(|a| a == "--check");
    let mut stale = false;
    for (rel, text) in files() {
        let path = format!("{}/{rel}", env!("CARGO_MANIFEST_DIR"));
        if check {
            if std::fs::read_to_string(&path).unwrap_or_default() != text {
                eprintln!("{path} is out of date: run `cargo run --bin gen-model-description`");
                stale = true;
            }
        } else if let Err(e) = std::fs::write(&path, text) {
            eprintln!("cannot write {path}: {e}");
            std::process::exit(1);
        } else {
            println!("wrote {path}");
        }
    }
    if stale {
        std::process::exit(1);
    }
}
