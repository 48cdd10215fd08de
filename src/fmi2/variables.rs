//! The variable table: one description per model variable. The XML writer, the README table
//! and the ABI's checks all read this, so they cannot drift apart.

/// Base type of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    String,
}

impl VarType {
    pub fn xml_name(self) -> &'static str {
        match self {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
            VarType::String => "String",
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    Input,
    Output,
}

impl Causality {
    pub fn xml_name(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            Causality::Output => "output",
        }
    }
}

/// One model variable.
#[derive(Clone, Debug, PartialEq)]
pub struct Variable {
    pub name: String,
    pub value_reference: u32,
    pub var_type: VarType,
    pub causality: Causality,
    pub description: String,
    /// Unit name (declared in the unit definitions), Real only.
    pub unit: Option<&'static str>,
    /// Start value as XML text (parameters and inputs).
    pub start: Option<String>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// Name of a declared type (an enumeration), if any.
    pub declared_type: Option<&'static str>,
}

/// A unit: name and SI base-unit exponents (kg, m, s, rad).
#[derive(Clone, Debug, PartialEq)]
pub struct Unit {
    pub name: &'static str,
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    pub rad: i32,
}

impl Unit {
    pub const fn new(name: &'static str, kg: i32, m: i32, s: i32, rad: i32) -> Self {
        Self {
            name,
            kg,
            m,
            s,
            rad,
        }
    }
}

/// An enumeration type (name, items with values).
#[derive(Clone, Debug, PartialEq)]
pub struct Enumeration {
    pub name: &'static str,
    pub items: Vec<(&'static str, i32, &'static str)>,
}

/// The kind of an OSP-IS quasi-port: an effort (force or torque) paired with a displacement
/// of opposite causality, so that two models connect by one group connection.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum OspPortKind {
    /// Force + LinearDisplacement.
    LinearMechanicalQuasi,
    /// Torque + AngularDisplacement.
    AngularMechanicalQuasi,
}

impl OspPortKind {
    /// Element names: the port, its effort group and its displacement group.
    pub fn xml_names(self) -> (&'static str, &'static str, &'static str) {
        match self {
            OspPortKind::LinearMechanicalQuasi => {
                ("LinearMechanicalQuasiPort", "Force", "LinearDisplacement")
            }
            OspPortKind::AngularMechanicalQuasi => (
                "AngularMechanicalQuasiPort",
                "Torque",
                "AngularDisplacement",
            ),
        }
    }
}

/// One OSP-IS port (written to `<model>_OspModelDescription.xml`). Group names must be unique
/// within the model: libcosim looks nested groups up by name.
#[derive(Clone, Debug, PartialEq)]
pub struct OspPort {
    pub kind: OspPortKind,
    pub name: &'static str,
    /// Variables of the effort group (force / torque), in component order.
    pub effort: Vec<&'static str>,
    /// Variables of the displacement group, in the same component order.
    pub displacement: Vec<&'static str>,
}

/// Everything the XML and the ABI need to know about a model.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelInfo {
    pub model_name: &'static str,
    pub model_identifier: &'static str,
    pub guid: &'static str,
    pub description: &'static str,
    pub version: &'static str,
    pub units: Vec<Unit>,
    pub enumerations: Vec<Enumeration>,
    pub log_categories: Vec<(&'static str, &'static str)>,
    pub default_step: f64,
    pub default_stop: f64,
    pub variables: Vec<Variable>,
    /// OSP-IS ports over the variables above.
    pub osp_ports: Vec<OspPort>,
}

/// The causality and position in the variable list of every (type, value reference), in one
/// table per type indexed by the value reference: a master reads and writes values every step,
/// and even a binary search (its mispredicted branches) cost a fair share of a linear model's
/// step.
#[derive(Clone, Debug)]
pub struct CausalityIndex([Vec<Option<(Causality, u32)>>; 4]);

impl CausalityIndex {
    pub fn new(info: &ModelInfo) -> Self {
        let mut tables: [Vec<Option<(Causality, u32)>>; 4] = Default::default();
        for (n, v) in info.variables.iter().enumerate() {
            let table = &mut tables[v.var_type as usize];
            let at = v.value_reference as usize;
            if table.len() <= at {
                table.resize(at + 1, None);
            }
            table[at] = Some((v.causality, n as u32));
        }
        Self(tables)
    }

    pub fn causality(&self, var_type: VarType, vr: u32) -> Option<Causality> {
        self.entry(var_type, vr).map(|(c, _)| c)
    }

    /// The position of the variable in the model's variable list.
    pub fn position(&self, var_type: VarType, vr: u32) -> Option<usize> {
        self.entry(var_type, vr).map(|(_, n)| n as usize)
    }

    fn entry(&self, var_type: VarType, vr: u32) -> Option<(Causality, u32)> {
        self.0[var_type as usize]
            .get(vr as usize)
            .copied()
            .flatten()
    }
}

impl ModelInfo {
    pub fn variable(&self, var_type: VarType, vr: u32) -> Option<&Variable> {
        self.variables
            .iter()
            .find(|v| v.var_type == var_type && v.value_reference == vr)
    }

    pub fn variable_named(&self, name: &str) -> Option<&Variable> {
        self.variables.iter().find(|v| v.name == name)
    }
}

/// Shortest text that reads back as the same f64.
pub fn fmt_real(v: f64) -> String {
    format!("{v}")
}

/// The variable table as Markdown (README): one row per variable, sensors and gauges folded
/// into their first index where the pattern repeats.
pub fn markdown_table(info: &ModelInfo) -> String {
    let mut out = String::from(
        "| name | causality | type | unit | start | description |\n|---|---|---|---|---|---|\n",
    );
    let mut seen = std::collections::HashSet::new();
    for v in &info.variables {
        // sensor[3].p -> sensor[k].p: list each repeated pattern once.
        let pattern = fold_index(&v.name);
        if !seen.insert(pattern.clone()) {
            continue;
        }
        let ty = if v.declared_type.is_some() {
            "Enumeration"
        } else {
            v.var_type.xml_name()
        };
        let start = match (&v.start, pattern != v.name) {
            (Some(_), true) => "see XML".to_string(),
            (Some(s), false) => s.clone(),
            (None, _) => String::new(),
        };
        out += &format!(
            "| `{pattern}` | {} | {ty} | {} | {start} | {} |\n",
            v.causality.xml_name(),
            v.unit.unwrap_or(""),
            v.description
        );
    }
    out
}

fn fold_index(name: &str) -> String {
    match (name.find('['), name.find(']')) {
        (Some(a), Some(b)) if b > a => format!("{}[k]{}", &name[..a], &name[b + 1..]),
        _ => name.to_string(),
    }
}
