//! The FMI 2.0.5 tables of allowed function calls, copied row by row from the standard's
//! source (docs/4_2_co-simulation_api.adoc §4.2.4 and docs/3_2_model_exchange_api.adoc §3.2.3 of
//! the fmi-standard repository, tag v2.0.5; the cell colour markup removed). A blank cell: not
//! allowed; `x`: allowed; a number: allowed under the standard's condition of that number, as the
//! legends below read it for these FMUs. docs/fmi-conformance.md lists the readings that are
//! choices.

use icedsection_fmi::instance::MachineState::{self, *};
use icedsection_fmi::state_table::{Allowed, Settable, StateTable};

/// Condition 1 (instantiated): "a variable with variability ≠ constant that has initial =
/// exact or approx": the parameters. Inputs too: the standard excludes them ("they do not have an
/// initial attribute") but fmpy sets their start values here and FMI 3.0.2 §2.3.2 includes them.
const START_VALUES: &[Settable] = &[Settable::Parameters, Settable::Inputs];
/// Condition 3 (Initialization Mode): "initial = exact, or causality = input".
const EXACT_OR_INPUT: &[Settable] = &[Settable::Parameters, Settable::Inputs];
/// Conditions 4 (Event Mode) and 6 (stepComplete): "causality = input, or (causality =
/// parameter and variability = tunable)".
const INPUT_OR_TUNABLE: &[Settable] = &[Settable::Inputs, Settable::TunableParameters];
/// Condition 5 (Continuous-Time Mode): "causality = input and variability = continuous, and for
/// a continuous-time state variable" (the state clause is the FMI 2.0.1 clarification).
const CONTINUOUS_INPUT_OR_STATE: &[Settable] =
    &[Settable::ContinuousInputs, Settable::ContinuousStates];

/// The numbered conditions common to both tables. 2 (Initialization Mode: "outputs or
/// InitialUnknowns") allows every variable here (each has a defined value there); 7 ("always,
/// but retrieved values are usable for debugging only") and 8 (stepFailed: "always, but if status
/// is other than fmi2Terminated, retrieved values are usable for debugging only") allow the
/// call.
fn common(cell: &str) -> Option<Allowed> {
    match cell {
        "1" => Some(Allowed::Variables(START_VALUES)),
        "2" | "7" => Some(Allowed::Yes),
        "3" => Some(Allowed::Variables(EXACT_OR_INPUT)),
        _ => None,
    }
}

fn co_simulation_legend(cell: &str) -> Option<Allowed> {
    match cell {
        "6" => Some(Allowed::Variables(INPUT_OR_TUNABLE)),
        "8" => Some(Allowed::Yes),
        c => common(c),
    }
}

fn model_exchange_legend(cell: &str) -> Option<Allowed> {
    match cell {
        "4" => Some(Allowed::Variables(INPUT_OR_TUNABLE)),
        "5" => Some(Allowed::Variables(CONTINUOUS_INPUT_OR_STATE)),
        // "only for a Pure Discrete-Time FMU" (fmi2SetTime in Event Mode).
        "8" => Some(Allowed::WithoutStates),
        c => common(c),
    }
}

/// FMI 2.0.5 §4.2.4. Columns: start/end, instantiated, Initialization Mode, stepComplete,
/// stepInProgress, stepFailed, stepCanceled, terminated, error, fatal. The FMUs are never in
/// stepInProgress or stepCanceled (fmi2DoStep always completes before it returns) nor fatal (no
/// function returns fmi2Fatal).
pub static CO_SIMULATION: StateTable = StateTable::new(
    "FMI 2.0.5 §4.2.4 (co-simulation)",
    "
    |fmi2GetTypesPlatform |x |x |x |x |x |x |x |x |x |
    |fmi2GetVersion |x |x |x |x |x |x |x |x |x |
    |fmi2SetDebugLogging | |x |x |x |x |x |x |x |x |
    |fmi2Instantiate |x | | | | | | | | |
    |fmi2FreeInstance | |x |x |x | |x |x |x |x |
    |fmi2SetupExperiment | |x | | | | | | | |
    |fmi2EnterInitializationMode | |x | | | | | | | |
    |fmi2ExitInitializationMode | | |x | | | | | | |
    |fmi2Terminate | | | |x | |x | | | |
    |fmi2Reset | |x |x |x | |x |x |x |x |
    |fmi2GetReal | | |2 |x | |8 |7 |x |7 |
    |fmi2GetInteger | | |2 |x | |8 |7 |x |7 |
    |fmi2GetBoolean | | |2 |x | |8 |7 |x |7 |
    |fmi2GetString | | |2 |x | |8 |7 |x |7 |
    |fmi2SetReal | |1 |3 |6 | | | | | |
    |fmi2SetInteger | |1 |3 |6 | | | | | |
    |fmi2SetBoolean | |1 |3 |6 | | | | | |
    |fmi2SetString | |1 |3 |6 | | | | | |
    |fmi2GetFMUstate | |x |x |x | |8 |7 |x |7 |
    |fmi2SetFMUstate | |x |x |x | |x |x |x |x |
    |fmi2FreeFMUstate | |x |x |x | |x |x |x |x |
    |fmi2SerializedFMUstateSize | |x |x |x | |x |x |x |x |
    |fmi2SerializeFMUstate | |x |x |x | |x |x |x |x |
    |fmi2DeSerializeFMUstate | |x |x |x | |x |x |x |x |
    |fmi2GetDirectionalDerivative | | |x |x | |8 |7 |x |7 |
    |fmi2SetRealInputDerivatives | |x |x |x | | | | | |
    |fmi2GetRealOutputDerivatives | | | |x | |8 |x |x |7 |
    |fmi2DoStep | | | |x | | | | | |
    |fmi2CancelStep | | | | |x | | | | |
    |fmi2GetStatus | | | |x |x |x | |x | |
    |fmi2GetRealStatus | | | |x |x |x | |x | |
    |fmi2GetIntegerStatus | | | |x |x |x | |x | |
    |fmi2GetBooleanStatus | | | |x |x |x | |x | |
    |fmi2GetStringStatus | | | |x |x |x | |x | |
    ",
    &[
        &[],
        &[Instantiated],
        &[InitializationMode],
        &[StepComplete],
        &[],
        &[StepFailed],
        &[],
        &[Terminated],
        &[MachineState::Error],
        &[],
    ],
    co_simulation_legend,
    StepFailed,
    UNDECLARED,
);

/// FMI 2.0.5 §3.2.3. Columns: start/end, instantiated, Initialization Mode, Event Mode,
/// Continuous-Time Mode, terminated, error, fatal.
pub static MODEL_EXCHANGE: StateTable = StateTable::new(
    "FMI 2.0.5 §3.2.3 (Model Exchange)",
    "
    |fmi2GetTypesPlatform |x |x |x |x |x |x |x |
    |fmi2GetVersion |x |x |x |x |x |x |x |
    |fmi2SetDebugLogging | |x |x |x |x |x |x |
    |fmi2Instantiate |x | | | | | | |
    |fmi2FreeInstance | |x |x |x |x |x |x |
    |fmi2SetupExperiment | |x | | | | | |
    |fmi2EnterInitializationMode | |x | | | | | |
    |fmi2ExitInitializationMode | | |x | | | | |
    |fmi2Terminate | | | |x |x | | |
    |fmi2Reset | |x |x |x |x |x |x |
    |fmi2GetReal | | |2 |x |x |x |7 |
    |fmi2GetInteger | | |2 |x |x |x |7 |
    |fmi2GetBoolean | | |2 |x |x |x |7 |
    |fmi2GetString | | |2 |x |x |x |7 |
    |fmi2SetReal | |1 |3 |4 |5 | | |
    |fmi2SetInteger | |1 |3 |4 | | | |
    |fmi2SetBoolean | |1 |3 |4 | | | |
    |fmi2SetString | |1 |3 |4 | | | |
    |fmi2GetFMUstate | |x |x |x |x |x |7 |
    |fmi2SetFMUstate | |x |x |x |x |x |x |
    |fmi2FreeFMUstate | |x |x |x |x |x |x |
    |fmi2SerializedFMUstateSize | |x |x |x |x |x |x |
    |fmi2SerializeFMUstate | |x |x |x |x |x |x |
    |fmi2DeSerializeFMUstate | |x |x |x |x |x |x |
    |fmi2GetDirectionalDerivative | | |x |x |x |x |7 |
    |fmi2EnterEventMode | | | |x |x | | |
    |fmi2NewDiscreteStates | | | |x | | | |
    |fmi2EnterContinuousTimeMode | | | |x | | | |
    |fmi2CompletedIntegratorStep | | | | |x | | |
    |fmi2SetTime | | | |8 |x | | |
    |fmi2SetContinuousStates | | | | |x | | |
    |fmi2GetEventIndicators | | |x |x |x |x |7 |
    |fmi2GetContinuousStates | | |x |x |x |x |7 |
    |fmi2GetDerivatives | | |x |x |x |x |7 |
    |fmi2GetNominalsOfContinuousStates | |x |x |x |x |x |7 |
    ",
    &[
        &[],
        &[Instantiated],
        &[InitializationMode],
        &[EventMode],
        &[ContinuousTimeMode],
        &[Terminated],
        &[MachineState::Error],
        &[],
    ],
    model_exchange_legend,
    StepFailed,
    &[],
);

/// Functions for capabilities the FMUs do not declare (of co-simulation), with the
/// modelDescription.xml attribute that says so (FMI 2.0.5 §4.3.1).
const UNDECLARED: &[(&str, &str)] = &[(
    "fmi2CancelStep",
    "canRunAsynchronuously is false: fmi2DoStep always completes, there is nothing to cancel",
)];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn both_tables_parse_with_every_function_of_the_standard() {
        assert_eq!(CO_SIMULATION.validate(), Ok(34));
        assert_eq!(MODEL_EXCHANGE.validate(), Ok(35));
        // The functions the two share have rows in both; the interface-specific ones in one.
        assert!(CO_SIMULATION.row("fmi2GetStatus").is_some());
        assert!(MODEL_EXCHANGE.row("fmi2GetStatus").is_none());
        assert!(MODEL_EXCHANGE.row("fmi2DoStep").is_none());
        assert!(CO_SIMULATION.row("fmi2GetDerivatives").is_none());
        for (f, _) in CO_SIMULATION.undeclared_functions() {
            assert!(CO_SIMULATION.row(f).is_some(), "{f}");
        }
    }

    #[test]
    fn cells_read_as_the_legend_says() {
        let set = CO_SIMULATION.row("fmi2SetReal").unwrap();
        assert_eq!(set.cell(StepComplete), Allowed::Variables(INPUT_OR_TUNABLE));
        assert_eq!(set.cell(StepFailed), Allowed::No);
        let set = MODEL_EXCHANGE.row("fmi2SetReal").unwrap();
        assert_eq!(
            set.cell(ContinuousTimeMode),
            Allowed::Variables(CONTINUOUS_INPUT_OR_STATE)
        );
        let time = MODEL_EXCHANGE.row("fmi2SetTime").unwrap();
        assert_eq!(time.cell(EventMode), Allowed::WithoutStates);
        let get = MODEL_EXCHANGE.row("fmi2GetDerivatives").unwrap();
        assert_eq!(get.cell(InitializationMode), Allowed::Yes);
        assert_eq!(get.cell(MachineState::Error), Allowed::Yes);
    }
}
