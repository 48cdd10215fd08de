//! modelDescription.xml written with quick-xml from the variable table.

use super::variables::{Causality, ModelInfo, Unit, VarType};
use quick_xml::Writer;
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};
use std::io::Cursor;

pub(crate) type W = Writer<Cursor<Vec<u8>>>;

pub(crate) fn start(w: &mut W, name: &str, attrs: &[(&str, &str)]) -> std::io::Result<()> {
    let mut e = BytesStart::new(name);
    for (k, v) in attrs {
        e.push_attribute((*k, *v));
    }
    w.write_event(Event::Start(e))
}

pub(crate) fn empty(w: &mut W, name: &str, attrs: &[(&str, &str)]) -> std::io::Result<()> {
    let mut e = BytesStart::new(name);
    for (k, v) in attrs {
        e.push_attribute((*k, *v));
    }
    w.write_event(Event::Empty(e))
}

pub(crate) fn end(w: &mut W, name: &str) -> std::io::Result<()> {
    w.write_event(Event::End(BytesEnd::new(name)))
}

/// `<UnitDefinitions>` with SI base-unit exponents (the same form in FMI and OSP-IS files).
pub(crate) fn unit_definitions<'a>(
    w: &mut W,
    units: impl IntoIterator<Item = &'a Unit>,
) -> std::io::Result<()> {
    start(w, "UnitDefinitions", &[])?;
    for u in units {
        start(w, "Unit", &[("name", u.name)])?;
        let (kg, m, s, rad) = (
            u.kg.to_string(),
            u.m.to_string(),
            u.s.to_string(),
            u.rad.to_string(),
        );
        let mut attrs: Vec<(&str, &str)> = Vec::new();
        for (k, v, n) in [
            ("kg", &kg, u.kg),
            ("m", &m, u.m),
            ("s", &s, u.s),
            ("rad", &rad, u.rad),
        ] {
            if n != 0 {
                attrs.push((k, v.as_str()));
            }
        }
        empty(w, "BaseUnit", &attrs)?;
        end(w, "Unit")?;
    }
    end(w, "UnitDefinitions")?;
    Ok(())
}

/// The XML text of a model's description.
pub fn model_description(info: &ModelInfo) -> String {
    render(info).expect("writing XML into memory cannot fail")
}

fn render(info: &ModelInfo) -> std::io::Result<String> {
    let mut w = Writer::new_with_indent(Cursor::new(Vec::new()), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    start(
        &mut w,
        "fmiModelDescription",
        &[
            ("fmiVersion", "2.0"),
            ("modelName", info.model_name),
            ("guid", info.guid),
            ("description", info.description),
            (
                "generationTool",
                concat!("mps-tank ", env!("CARGO_PKG_VERSION")),
            ),
            ("version", info.version),
            ("variableNamingConvention", "structured"),
            ("numberOfEventIndicators", "0"),
        ],
    )?;
    empty(
        &mut w,
        "CoSimulation",
        &[
            ("modelIdentifier", info.model_identifier),
            ("needsExecutionTool", "false"),
            ("canHandleVariableCommunicationStepSize", "true"),
            ("canInterpolateInputs", "true"),
            ("maxOutputDerivativeOrder", "0"),
            ("canRunAsynchronuously", "false"),
            ("canBeInstantiatedOnlyOncePerProcess", "false"),
            ("canNotUseMemoryManagementFunctions", "true"),
            ("canGetAndSetFMUstate", "true"),
            ("canSerializeFMUstate", "true"),
            ("providesDirectionalDerivative", "false"),
        ],
    )?;
    unit_definitions(&mut w, &info.units)?;
    if !info.enumerations.is_empty() {
        start(&mut w, "TypeDefinitions", &[])?;
        for e in &info.enumerations {
            start(&mut w, "SimpleType", &[("name", e.name)])?;
            start(&mut w, "Enumeration", &[])?;
            for (name, value, description) in &e.items {
                empty(
                    &mut w,
                    "Item",
                    &[
                        ("name", name),
                        ("value", &value.to_string()),
                        ("description", description),
                    ],
                )?;
            }
            end(&mut w, "Enumeration")?;
            end(&mut w, "SimpleType")?;
        }
        end(&mut w, "TypeDefinitions")?;
    }
    start(&mut w, "LogCategories", &[])?;
    for (name, description) in &info.log_categories {
        empty(
            &mut w,
            "Category",
            &[("name", name), ("description", description)],
        )?;
    }
    end(&mut w, "LogCategories")?;
    empty(
        &mut w,
        "DefaultExperiment",
        &[
            ("startTime", "0"),
            ("stopTime", &info.default_stop.to_string()),
            ("stepSize", &info.default_step.to_string()),
        ],
    )?;
    start(&mut w, "ModelVariables", &[])?;
    for v in &info.variables {
        let vr = v.value_reference.to_string();
        let variability = match (v.causality, v.var_type) {
            (Causality::Parameter, _) => "fixed",
            (_, VarType::Real) => "continuous",
            _ => "discrete",
        };
        let mut attrs = vec![
            ("name", v.name.as_str()),
            ("valueReference", vr.as_str()),
            ("description", v.description.as_str()),
            ("causality", v.causality.xml_name()),
            ("variability", variability),
        ];
        match v.causality {
            Causality::Parameter => attrs.push(("initial", "exact")),
            Causality::Output => attrs.push(("initial", "calculated")),
            Causality::Input => {}
        }
        start(&mut w, "ScalarVariable", &attrs)?;
        let element = if v.declared_type.is_some() {
            "Enumeration"
        } else {
            v.var_type.xml_name()
        };
        let (min, max) = (v.min.map(|x| x.to_string()), v.max.map(|x| x.to_string()));
        let mut inner: Vec<(&str, &str)> = Vec::new();
        if let Some(t) = v.declared_type {
            inner.push(("declaredType", t));
        }
        if let Some(u) = v.unit {
            inner.push(("unit", u));
        }
        if let Some(m) = &min {
            inner.push(("min", m));
        }
        if let Some(m) = &max {
            inner.push(("max", m));
        }
        if let Some(s) = &v.start {
            inner.push(("start", s));
        }
        empty(&mut w, element, &inner)?;
        end(&mut w, "ScalarVariable")?;
    }
    end(&mut w, "ModelVariables")?;
    start(&mut w, "ModelStructure", &[])?;
    let outputs: Vec<String> = info
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(i, _)| (i + 1).to_string())
        .collect();
    if !outputs.is_empty() {
        start(&mut w, "Outputs", &[])?;
        for i in &outputs {
            empty(&mut w, "Unknown", &[("index", i)])?;
        }
        end(&mut w, "Outputs")?;
        start(&mut w, "InitialUnknowns", &[])?;
        for i in &outputs {
            empty(&mut w, "Unknown", &[("index", i)])?;
        }
        end(&mut w, "InitialUnknowns")?;
    }
    end(&mut w, "ModelStructure")?;
    end(&mut w, "fmiModelDescription")?;
    let mut text = String::from_utf8(w.into_inner().into_inner()).expect("UTF-8");
    text.push('\n');
    Ok(text)
}
