//! The checked-in modelDescription.xml is the one the variable table generates.

use mps_tank::fmi2::variables::markdown_table;
use mps_tank::fmi2::xml::model_description;
use mps_tank::models::{ship_roll, tank};

#[test]
fn checked_in_xml_matches_the_variable_table() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/modelDescription/modelDescription.xml"
    );
    let on_disk = std::fs::read_to_string(path).expect("modelDescription.xml");
    assert!(
        on_disk == model_description(&tank::model_info()),
        "modelDescription.xml is out of date: run `cargo run --bin gen-model-description`"
    );
}

#[test]
fn checked_in_ship_roll_xml_matches_its_variable_table() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/modelDescription/ShipRoll.xml");
    let on_disk = std::fs::read_to_string(path).expect("ShipRoll.xml");
    assert!(
        on_disk == model_description(&ship_roll::model_info()),
        "ShipRoll.xml is out of date"
    );
}

#[test]
fn every_value_reference_is_unique_per_type() {
    let info = tank::model_info();
    for (i, a) in info.variables.iter().enumerate() {
        for b in &info.variables[i + 1..] {
            assert!(
                !(a.var_type == b.var_type && a.value_reference == b.value_reference),
                "{} and {}",
                a.name,
                b.name
            );
            assert_ne!(a.name, b.name);
        }
    }
}

#[test]
fn readme_variable_table_matches_the_variable_table() {
    let readme = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md"))
        .expect("README.md");
    let table = markdown_table(&tank::model_info());
    assert!(
        readme.contains(&table),
        "README.md's variable table is out of date: paste `cargo run --bin gen-model-description -- --markdown`"
    );
}

/// Each OSP-IS port is a real quasi-port: its variables exist with the unit the file states,
/// effort and displacement have opposite causality, components pair up one to one, and group
/// names are unique (libcosim finds nested groups by name). The checked-in files are current.
#[test]
fn osp_ports_pair_an_effort_with_a_displacement_of_opposite_causality() {
    use mps_tank::fmi2::osp;
    use mps_tank::fmi2::variables::Causality;
    for info in [tank::model_info(), ship_roll::model_info()] {
        assert!(
            !info.osp_ports.is_empty(),
            "{} declares no port",
            info.model_name
        );
        let mut names = std::collections::HashSet::new();
        for port in &info.osp_ports {
            assert_eq!(port.effort.len(), port.displacement.len(), "{}", port.name);
            let causality = |name: &str| {
                info.variable_named(name)
                    .unwrap_or_else(|| panic!("{}: no variable {name}", port.name))
                    .causality
            };
            let effort = causality(port.effort[0]);
            let displacement = causality(port.displacement[0]);
            assert!(
                matches!(
                    (effort, displacement),
                    (Causality::Output, Causality::Input) | (Causality::Input, Causality::Output)
                ),
                "{}: effort {effort:?}, displacement {displacement:?}",
                port.name
            );
            for v in &port.effort {
                assert_eq!(causality(v), effort, "{v}");
            }
            for v in &port.displacement {
                assert_eq!(causality(v), displacement, "{v}");
            }
            for group in ["", ".effort", ".displacement"] {
                assert!(names.insert(format!("{}{group}", port.name)));
            }
        }
        let text = osp::osp_model_description(&info).expect("ports");
        for port in &info.osp_ports {
            for v in port.effort.iter().chain(&port.displacement) {
                let unit = info.variable_named(v).and_then(|x| x.unit).expect("unit");
                assert!(text.contains(&format!("<Variable ref=\"{v}\" unit=\"{unit}\"/>")));
                assert!(text.contains(&format!("<Unit name=\"{unit}\">")));
            }
        }
        let path = format!(
            "{}/modelDescription/{}",
            env!("CARGO_MANIFEST_DIR"),
            osp::file_name(&info)
        );
        assert!(
            std::fs::read_to_string(&path).ok().as_deref() == Some(text.as_str()),
            "{path} is out of date: run `cargo run --bin gen-model-description`"
        );
    }
}

/// Every unit a variable names is declared in UnitDefinitions (fmpy refuses the FMU otherwise).
#[test]
fn every_unit_used_is_declared() {
    for info in [tank::model_info(), ship_roll::model_info()] {
        let declared: Vec<&str> = info.units.iter().map(|u| u.name).collect();
        for v in &info.variables {
            if let Some(unit) = v.unit {
                assert!(
                    declared.contains(&unit),
                    "{}: {} uses the undeclared unit {unit}",
                    info.model_name,
                    v.name
                );
            }
        }
    }
}

/// A master's GUI shows each description: what the variable is, its unit and range and a
/// pointer to the docs, in at most 200 characters (essays belong in the docs).
#[test]
fn every_variable_description_is_short() {
    for info in [tank::model_info(), ship_roll::model_info()] {
        for v in &info.variables {
            assert!(
                v.description.chars().count() <= 200,
                "{}: {} characters",
                v.name,
                v.description.chars().count()
            );
        }
    }
}
