//! Runs one timed case of the accuracy study and prints one CSV row (scripts/chart drives it):
//!
//!     mps-study --case dam-break-front --variant improved --spacing 0.01
//!     mps-study --header        (the CSV header)      mps-study --list   (cases and variants)

use mps_tank::study::validation::{self, Case};

const HEADER: &str = "case,variant,spacing_m,error,wall_per_simulated_s,simulated_s,wall_s,substeps,fluid_particles,detail";

fn value<'a>(args: &'a [String], flag: &str) -> Option<&'a str> {
    args.iter()
        .position(|a| a == flag)
        .and_then(|i| args.get(i + 1))
        .map(String::as_str)
}

fn fail(message: &str) -> ! {
    eprintln!("mps-study: {message}");
    std::process::exit(2);
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if args.iter().any(|a| a == "--header") {
        println!("{HEADER}");
        return;
    }
    if args.iter().any(|a| a == "--list") {
        let cases: Vec<_> = Case::ALL.iter().map(|c| c.name()).collect();
        let variants: Vec<_> = validation::variants().iter().map(|v| v.name).collect();
        println!(
            "cases: {}\nvariants: {}",
            cases.join(" "),
            variants.join(" ")
        );
        return;
    }
    let case = value(&args, "--case")
        .and_then(Case::parse)
        .unwrap_or_else(|| fail("--case <name> is required (see --list)"));
    let variant = value(&args, "--variant")
        .and_then(validation::variant)
        .unwrap_or_else(|| fail("--variant <name> is required (see --list)"));
    let spacing: f64 = value(&args, "--spacing")
        .and_then(|s| s.parse().ok())
        .filter(|s: &f64| *s > 0.0)
        .unwrap_or_else(|| fail("--spacing <metres> is required"));
    match validation::run(case, &variant, spacing) {
        Ok(r) => println!(
            "{},{},{spacing},{:.6e},{:.4},{:.4},{:.3},{},{},\"{}\"",
            case.name(),
            variant.name,
            r.error,
            r.wall_per_simulated_second(),
            r.simulated_s,
            r.wall_s,
            r.substeps,
            r.fluid_particles,
            r.detail
        ),
        Err(e) => {
            println!(
                "{},{},{spacing},nan,nan,nan,nan,0,0,\"failed: {}\"",
                case.name(),
                variant.name,
                e.replace('"', "'")
            );
            std::process::exit(1);
        }
    }
}
