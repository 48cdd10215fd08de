//! Variables declared once. A model lists each variable, or each indexed family such as
//! `sensor[k].p`, with its causality, type, unit, description and how it is read and written;
//! the model description, the README table and the model's get and set all come from that
//! list, so adding a variable is one entry.

use super::variables::{Causality, VarType, Variable, fmt_real};

/// Reads index k (0-based) of a variable family from the model.
pub type Getter<M, T> = fn(&M, usize) -> T;
/// Writes index k of a variable family; the error says why the value is refused.
pub type Setter<M, T> = fn(&mut M, usize, T) -> Result<(), String>;

/// How a variable is read and, for parameters and inputs, written.
pub enum Access<M> {
    Real(Getter<M, f64>, Option<Setter<M, f64>>),
    Integer(Getter<M, i32>, Option<Setter<M, i32>>),
    Boolean(Getter<M, bool>),
    String(Getter<M, String>, Option<Setter<M, String>>),
}

impl<M> Access<M> {
    fn var_type(&self) -> VarType {
        match self {
            Access::Real(..) => VarType::Real,
            Access::Integer(..) => VarType::Integer,
            Access::Boolean(_) => VarType::Boolean,
            Access::String(..) => VarType::String,
        }
    }
}

/// One declared variable or indexed family: `count` variables named with `[k]` replaced by
/// `[1]`..`[count]`, value references `value_reference + stride * (k - 1)`.
pub struct Declared<M> {
    pub name: &'static str,
    pub value_reference: u32,
    pub count: usize,
    pub stride: u32,
    pub causality: Causality,
    pub unit: Option<&'static str>,
    pub description: &'static str,
    pub range: Option<(f64, f64)>,
    pub declared_type: Option<&'static str>,
    pub access: Access<M>,
}

impl<M> Declared<M> {
    fn new(
        name: &'static str,
        value_reference: u32,
        causality: Causality,
        unit: Option<&'static str>,
        description: &'static str,
        access: Access<M>,
    ) -> Self {
        Self {
            name,
            value_reference,
            count: 1,
            stride: 1,
            causality,
            unit,
            description,
            range: None,
            declared_type: None,
            access,
        }
    }

    /// A Real parameter; its start value is what a new model reads.
    pub fn parameter(
        name: &'static str,
        vr: u32,
        unit: &'static str,
        description: &'static str,
        (get, set): (Getter<M, f64>, Setter<M, f64>),
    ) -> Self {
        let access = Access::Real(get, Some(set));
        Self::new(
            name,
            vr,
            Causality::Parameter,
            Some(unit),
            description,
            access,
        )
    }

    /// An Integer parameter (an enumeration with [`Declared::of_type`]).
    pub fn integer_parameter(
        name: &'static str,
        vr: u32,
        description: &'static str,
        (get, set): (Getter<M, i32>, Setter<M, i32>),
    ) -> Self {
        let access = Access::Integer(get, Some(set));
        Self::new(name, vr, Causality::Parameter, None, description, access)
    }

    /// A String parameter (a text the model parses; the setter says why one is refused).
    pub fn string_parameter(
        name: &'static str,
        vr: u32,
        description: &'static str,
        (get, set): (Getter<M, String>, Setter<M, String>),
    ) -> Self {
        let access = Access::String(get, Some(set));
        Self::new(name, vr, Causality::Parameter, None, description, access)
    }

    /// A Real input: as a parameter, but set by the master at every step.
    pub fn input(
        name: &'static str,
        vr: u32,
        unit: &'static str,
        description: &'static str,
        access: (Getter<M, f64>, Setter<M, f64>),
    ) -> Self {
        Self {
            causality: Causality::Input,
            ..Self::parameter(name, vr, unit, description, access)
        }
    }

    /// A Real output.
    pub fn output(
        name: &'static str,
        vr: u32,
        unit: &'static str,
        description: &'static str,
        get: Getter<M, f64>,
    ) -> Self {
        let access = Access::Real(get, None);
        Self::new(name, vr, Causality::Output, Some(unit), description, access)
    }

    /// An Integer output.
    pub fn integer_output(
        name: &'static str,
        vr: u32,
        description: &'static str,
        get: Getter<M, i32>,
    ) -> Self {
        let access = Access::Integer(get, None);
        Self::new(name, vr, Causality::Output, None, description, access)
    }

    /// A Boolean output.
    pub fn boolean_output(
        name: &'static str,
        vr: u32,
        description: &'static str,
        get: Getter<M, bool>,
    ) -> Self {
        let access = Access::Boolean(get);
        Self::new(name, vr, Causality::Output, None, description, access)
    }

    /// `count` variables of this family, their value references `stride` apart.
    pub fn indexed(self, count: usize, stride: u32) -> Self {
        Self {
            count,
            stride,
            ..self
        }
    }

    /// With a declared minimum and maximum.
    pub fn with_range(self, min: f64, max: f64) -> Self {
        Self {
            range: Some((min, max)),
            ..self
        }
    }

    /// Of a declared type (an enumeration).
    pub fn of_type(self, declared: &'static str) -> Self {
        Self {
            declared_type: Some(declared),
            ..self
        }
    }

    fn name_of(&self, k: usize) -> String {
        self.name.replace("[k]", &format!("[{}]", k + 1))
    }

    /// The start value of index k as XML text: parameters and inputs, read from `defaults`.
    fn start_of(&self, defaults: &M, k: usize) -> Option<String> {
        if self.causality == Causality::Output {
            return None;
        }
        Some(match &self.access {
            Access::Real(get, _) => fmt_real(get(defaults, k)),
            Access::Integer(get, _) => get(defaults, k).to_string(),
            Access::Boolean(get) => get(defaults, k).to_string(),
            Access::String(get, _) => get(defaults, k),
        })
    }
}

/// A type of variable values, and how its accessors are found.
pub trait Value: Clone + Default {
    const TYPE: VarType;
    fn getter<M>(access: &Access<M>) -> Option<Getter<M, Self>>;
    fn setter<M>(access: &Access<M>) -> Option<Setter<M, Self>>;
}

/// `Value` for a type whose variables are read and written through `Access::$variant`.
macro_rules! settable_value {
    ($t:ty, $variant:ident) => {
        impl Value for $t {
            const TYPE: VarType = VarType::$variant;
            fn getter<M>(access: &Access<M>) -> Option<Getter<M, Self>> {
                match access {
                    Access::$variant(get, _) => Some(*get),
                    _ => None,
                }
            }
            fn setter<M>(access: &Access<M>) -> Option<Setter<M, Self>> {
                match access {
                    Access::$variant(_, set) => *set,
                    _ => None,
                }
            }
        }
    };
}

settable_value!(f64, Real);
settable_value!(i32, Integer);
settable_value!(String, String);

impl Value for bool {
    const TYPE: VarType = VarType::Boolean;
    fn getter<M>(access: &Access<M>) -> Option<Getter<M, Self>> {
        match access {
            Access::Boolean(get) => Some(*get),
            _ => None,
        }
    }
    fn setter<M>(_: &Access<M>) -> Option<Setter<M, Self>> {
        None
    }
}

/// A model's declared variables and, per type, which declaration and index each value
/// reference belongs to (a master reads and writes values every step).
pub struct Table<M> {
    declared: Vec<Declared<M>>,
    index: [Vec<Option<(u16, u16)>>; 4],
}

impl<M> Table<M> {
    /// The table of `declared`. Panics if two variables of one type share a value reference
    /// or if a declaration's name has no `[k]` but more than one index (a unit test of each
    /// model builds its table).
    pub fn new(declared: Vec<Declared<M>>) -> Self {
        let mut index: [Vec<Option<(u16, u16)>>; 4] = Default::default();
        for (d, decl) in declared.iter().enumerate() {
            assert!(
                decl.count == 1 || decl.name.contains("[k]"),
                "{} has {} indices but no [k]",
                decl.name,
                decl.count
            );
            let table = &mut index[decl.access.var_type() as usize];
            for k in 0..decl.count {
                let vr = (decl.value_reference + decl.stride * k as u32) as usize;
                if table.len() <= vr {
                    table.resize(vr + 1, None);
                }
                assert!(table[vr].is_none(), "value reference {vr} is taken twice");
                table[vr] = Some((d as u16, k as u16));
            }
        }
        Self { declared, index }
    }

    /// Every variable, expanded, with start values from a model as created.
    pub fn variables(&self, defaults: &M) -> Vec<Variable> {
        let mut out = Vec::new();
        for d in &self.declared {
            for k in 0..d.count {
                out.push(Variable {
                    name: d.name_of(k),
                    value_reference: d.value_reference + d.stride * k as u32,
                    var_type: d.access.var_type(),
                    causality: d.causality,
                    description: d.description.to_string(),
                    unit: d.unit,
                    start: d.start_of(defaults, k),
                    min: d.range.map(|r| r.0),
                    max: d.range.map(|r| r.1),
                    declared_type: d.declared_type,
                });
            }
        }
        out
    }

    fn find(&self, var_type: VarType, vr: u32) -> Option<(&Declared<M>, usize)> {
        let (d, k) = self.index[var_type as usize].get(vr as usize).copied()??;
        Some((&self.declared[d as usize], k as usize))
    }

    /// The name of a variable, for messages.
    pub fn name(&self, var_type: VarType, vr: u32) -> Option<String> {
        self.find(var_type, vr).map(|(d, k)| d.name_of(k))
    }

    /// The value of a variable of type `T` (its zero where there is none).
    pub fn get<T: Value>(&self, model: &M, vr: u32) -> T {
        self.find(T::TYPE, vr)
            .and_then(|(d, k)| T::getter(&d.access).map(|get| get(model, k)))
            .unwrap_or_default()
    }

    /// The setter of a variable of type `T` and its index, or why it cannot be set.
    pub fn setter<T: Value>(&self, vr: u32) -> Result<(Setter<M, T>, usize), String> {
        let found = self.find(T::TYPE, vr);
        match found.and_then(|(d, k)| T::setter(&d.access).map(|set| (set, k))) {
            Some(s) => Ok(s),
            None => Err(not_settable(found.map(|(d, k)| d.name_of(k)), vr)),
        }
    }

    /// The index k of an input of this value reference, if it is one.
    pub fn input_index(&self, vr: u32) -> Option<(&'static str, usize)> {
        self.find(VarType::Real, vr)
            .filter(|(d, _)| d.causality == Causality::Input)
            .map(|(d, k)| (d.name, k))
    }
}

fn not_settable(name: Option<String>, vr: u32) -> String {
    match name {
        Some(name) => format!("{name} cannot be set"),
        None => format!("value reference {vr} cannot be set"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Default)]
    struct Toy {
        length: f64,
        probes: [f64; 3],
        mode: i32,
        healthy: bool,
    }

    fn table() -> Table<Toy> {
        Table::new(vec![
            Declared::parameter(
                "tank.length",
                1,
                "m",
                "Length",
                (
                    |m: &Toy, _| m.length,
                    |m: &mut Toy, _, v| {
                        m.length = v;
                        Ok(())
                    },
                ),
            ),
            Declared::parameter(
                "probe[k].x",
                10,
                "m",
                "Probe position",
                (
                    |m: &Toy, k| m.probes[k],
                    |m: &mut Toy, k, v| {
                        m.probes[k] = v;
                        Ok(())
                    },
                ),
            )
            .indexed(3, 2),
            Declared::integer_parameter(
                "mode",
                1,
                "Mode",
                (
                    |m: &Toy, _| m.mode,
                    |m: &mut Toy, _, v| {
                        (0..2)
                            .contains(&v)
                            .then(|| m.mode = v)
                            .ok_or("mode must be 0 or 1".to_string())
                    },
                ),
            ),
            Declared::output("probe[k].p", 100, "Pa", "Pressure", |m: &Toy, k| {
                m.probes[k] * 2.0
            })
            .indexed(3, 1),
            Declared::boolean_output("healthy", 1, "Health", |m: &Toy, _| m.healthy),
        ])
    }

    #[test]
    fn families_expand_with_their_value_references_and_start_values() {
        let t = table();
        let defaults = Toy {
            length: 2.5,
            probes: [0.1, 0.2, 0.3],
            ..Default::default()
        };
        let v = t.variables(&defaults);
        let names: Vec<&str> = v.iter().map(|v| v.name.as_str()).collect();
        assert_eq!(
            names,
            [
                "tank.length",
                "probe[1].x",
                "probe[2].x",
                "probe[3].x",
                "mode",
                "probe[1].p",
                "probe[2].p",
                "probe[3].p",
                "healthy"
            ]
        );
        let vrs: Vec<u32> = v.iter().map(|v| v.value_reference).collect();
        assert_eq!(vrs, [1, 10, 12, 14, 1, 100, 101, 102, 1]);
        assert_eq!(v[0].start.as_deref(), Some("2.5"));
        assert_eq!(v[3].start.as_deref(), Some("0.3"));
        assert_eq!(v[4].start.as_deref(), Some("0"));
        assert_eq!(v[5].start, None, "outputs have no start value");
    }

    #[test]
    fn get_and_set_reach_the_declared_field_and_name_it_in_errors() {
        let t = table();
        let mut m = Toy::default();
        let (set, k) = t.setter::<f64>(12).unwrap();
        set(&mut m, k, 0.7).unwrap();
        assert_eq!(m.probes, [0.0, 0.7, 0.0]);
        assert_eq!(t.get::<f64>(&m, 12), 0.7);
        assert_eq!(t.get::<f64>(&m, 101), 1.4);
        assert_eq!(
            t.setter::<f64>(101).unwrap_err(),
            "probe[2].p cannot be set"
        );
        assert_eq!(
            t.setter::<f64>(11).unwrap_err(),
            "value reference 11 cannot be set"
        );
        let (set, k) = t.setter::<i32>(1).unwrap();
        assert_eq!(set(&mut m, k, 5).unwrap_err(), "mode must be 0 or 1");
        set(&mut m, k, 1).unwrap();
        assert_eq!(t.get::<i32>(&m, 1), 1);
        assert_eq!(t.name(VarType::Real, 14).as_deref(), Some("probe[3].x"));
        assert!(!t.get::<bool>(&m, 1));
    }

    #[test]
    #[should_panic(expected = "taken twice")]
    fn a_value_reference_taken_twice_is_refused() {
        Table::<Toy>::new(vec![
            Declared::output("a", 5, "m", "", |_, _| 0.0),
            Declared::output("b[k]", 4, "m", "", |_, _| 0.0).indexed(2, 1),
        ]);
    }
}
