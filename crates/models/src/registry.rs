//! The one list of models: the FMU library exports the one chosen at build time, packaging and
//! the build scripts take the list from here (`fmu-pack list`).

use icedsection_fmi::{Continuous, ModelInfo, VariableSpec};

/// Calls `$callback!` with every registered model as `(key, Type)`: the key is the model's name
/// on the command line and in `FMU_MODEL`, the type its [`icedsection_fmi::Continuous`] model.
/// A new model is one folder and one line here.
#[macro_export]
macro_rules! registered_models {
    ($callback:ident) => {
        $callback! {
            ("line", $crate::line::Line),
            ("rotorcraft", $crate::rotorcraft::TetheredRotorcraft),
            ("section", $crate::section::Section),
            ("span", $crate::span::Span),
            ("suspension", $crate::suspension::Suspension),
            ("tower", $crate::tower::Tower),
            ("wind", $crate::wind::WindSource),
            ("windfield", $crate::windfield::WindField),
        }
    };
}

/// A registered model, seen without its type.
pub struct Registered {
    /// The name on the command line and in `FMU_MODEL`.
    pub key: &'static str,
    pub info: &'static ModelInfo,
    /// `maxOutputDerivativeOrder`: 0 for a model whose outputs are explicit functions of time
    /// ([`Continuous::EXPLICIT_TIME`]).
    pub max_output_derivative_order: i32,
    variables_of: fn() -> &'static [VariableSpec],
}

impl Registered {
    /// The model's variables, in declaration order.
    pub fn variables(&self) -> &'static [VariableSpec] {
        (self.variables_of)()
    }

    /// The state derivatives `der(x)` in state order, each with its state's value reference.
    pub fn derivatives(&self) -> impl Iterator<Item = (&'static VariableSpec, u32)> {
        self.variables()
            .iter()
            .filter_map(|v| v.derivative_of.map(|s| (v, s)))
    }
}

fn max_output_derivative_order<M: Continuous>() -> i32 {
    match M::EXPLICIT_TIME {
        true => 0,
        false => icedsection_fmi::cosim::MAX_OUTPUT_DERIVATIVE_ORDER,
    }
}

fn variables_of<M: Continuous>() -> &'static [VariableSpec] {
    M::table().variables()
}

/// Every registered model, in registry order.
pub fn models() -> Vec<Registered> {
    macro_rules! list {
        ($(($key:literal, $model:ty)),* $(,)?) => {
            vec![$(Registered {
                key: $key,
                info: <$model as icedsection_fmi::Variables>::table().info,
                max_output_derivative_order: max_output_derivative_order::<$model>(),
                variables_of: variables_of::<$model>,
            }),*]
        };
    }
    registered_models!(list)
}

/// The registered model with command-line name `key`.
pub fn find(key: &str) -> Result<Registered, String> {
    let keys: Vec<&str> = models().iter().map(|m| m.key).collect();
    models()
        .into_iter()
        .find(|m| m.key == key)
        .ok_or_else(|| format!("unknown model '{key}' (known: {})", keys.join(", ")))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Building a table checks it against itself (value references, names, accessors, start
    /// values, seeds and tangents, dependencies); every registered table is built here.
    #[test]
    fn every_table_builds_and_every_identifier_is_unique() {
        let all = models();
        for m in &all {
            assert!(!m.variables().is_empty(), "{}", m.key);
        }
        let mut ids: Vec<&str> = all.iter().map(|m| m.info.model_identifier).collect();
        ids.sort();
        ids.dedup();
        assert_eq!(ids.len(), all.len());
    }
}
