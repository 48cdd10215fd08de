//! `<model>_OspModelDescription.xml` (OSP-IS, namespace MSMI/OSPModelDescription 0.1), written
//! from the model's port table so that a system can be wired by port instead of by variable.
//! libcosim reads it from beside the FMU (or beside the system structure file); the build also
//! packs a copy into the FMU's root so the FMU carries its own port declaration.

use super::variables::{ModelInfo, OspPort};
use super::xml::{W, empty, end, start, unit_definitions};
use quick_xml::Writer;
use quick_xml::events::{BytesDecl, Event};
use std::io::Cursor;

pub const NAMESPACE: &str = "http://opensimulationplatform.com/MSMI/OSPModelDescription";

/// File name libcosim looks for: `<modelName>_OspModelDescription.xml`.
pub fn file_name(info: &ModelInfo) -> String {
    format!("{}_OspModelDescription.xml", info.model_name)
}

/// The OSP-IS model description, or None when the model declares no ports.
pub fn osp_model_description(info: &ModelInfo) -> Option<String> {
    if info.osp_ports.is_empty() {
        return None;
    }
    Some(render(info).expect("writing XML into memory cannot fail"))
}

fn render(info: &ModelInfo) -> std::io::Result<String> {
    let mut w = Writer::new_with_indent(Cursor::new(Vec::new()), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    start(
        &mut w,
        "OspModelDescription",
        &[("xmlns", NAMESPACE), ("version", "0.1")],
    )?;
    // Only the units the ports use, so the file stands on its own.
    let used: Vec<&str> = info
        .osp_ports
        .iter()
        .flat_map(|p| p.effort.iter().chain(&p.displacement))
        .filter_map(|name| info.variable_named(name).and_then(|v| v.unit))
        .collect();
    unit_definitions(&mut w, info.units.iter().filter(|u| used.contains(&u.name)))?;
    start(&mut w, "VariableGroups", &[])?;
    for port in &info.osp_ports {
        write_port(&mut w, info, port)?;
    }
    end(&mut w, "VariableGroups")?;
    end(&mut w, "OspModelDescription")?;
    let mut text = String::from_utf8(w.into_inner().into_inner()).expect("UTF-8");
    text.push('\n');
    Ok(text)
}

fn write_port(w: &mut W, info: &ModelInfo, port: &OspPort) -> std::io::Result<()> {
    let (port_el, effort_el, displacement_el) = port.kind.xml_names();
    start(w, port_el, &[("name", port.name)])?;
    let groups = [
        (effort_el, "effort", &port.effort),
        (displacement_el, "displacement", &port.displacement),
    ];
    for (element, suffix, vars) in groups {
        let group_name = format!("{}.{suffix}", port.name);
        start(w, element, &[("name", &group_name)])?;
        for name in vars.iter() {
            let unit = info.variable_named(name).and_then(|v| v.unit);
            let mut attrs = vec![("ref", *name)];
            if let Some(u) = unit {
                attrs.push(("unit", u));
            }
            empty(w, "Variable", &attrs)?;
        }
        end(w, element)?;
    }
    end(w, port_el)
}
