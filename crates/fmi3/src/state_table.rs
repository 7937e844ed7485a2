//! The FMI 3.0.2 table of allowed function calls, for Model Exchange and co-simulation in one.
//! FMI 3.0 gives no such table: each state's section lists its "Allowed Function Calls" (§2.3
//! for the common states, §3.2.1 Continuous-Time Mode, §4.2.1 Step Mode), and this table writes
//! those lists in FMI 2.0's notation, one row per function; the comments cite the section of
//! every group. Blank: not allowed; `x`: allowed; `m` / `c`: for Model Exchange / co-simulation
//! instances only; a number: a setter's rule of that state (legend below). docs/fmi-conformance.md
//! lists the readings that are choices.
//!
//! Columns: start (no instance yet), Instantiated, Initialization Mode, Event Mode,
//! Continuous-Time Mode, Step Mode, Terminated. An fmi3Error moves the FMU to Terminated (§2.3.1,
//! "If any function called in super state FMU State Settable returns fmi3Error, the FMU enters
//! state Terminated"), so the Error state reads the Terminated column. The FMUs never enter
//! Configuration, Reconfiguration, Intermediate Update or Clock Activation Mode (no structural
//! parameters, no intermediate update, no scheduled execution), nor co-simulation's Event Mode
//! (hasEventMode is false).

use icedsection_fmi::instance::{Interface, MachineState::*};
use icedsection_fmi::state_table::{Allowed, Settable, StateTable};

/// Instantiated (§2.3.2): "variability ≠ constant and initial = exact or approx [inputs,
/// parameters …]".
const START_VALUES: &[Settable] = &[Settable::Parameters, Settable::Inputs];
/// Initialization Mode (§2.3.3): "variability ≠ constant and initial = exact [inputs,
/// parameters …]".
const EXACT: &[Settable] = &[Settable::Parameters, Settable::Inputs];
/// Event Mode (§2.3.5): "causality = input, causality = parameter and variability = tunable,
/// and continuous-time states with reinit = false" (no state of these FMUs declares reinit).
const EVENT: &[Settable] = &[
    Settable::Inputs,
    Settable::TunableParameters,
    Settable::ContinuousStates,
];
/// Continuous-Time Mode (§3.2.1): "causality = input and variability = continuous, and
/// continuous-time states" (the second clause since fmi-standard PR 1956, in 3.0.2).
const CONTINUOUS_TIME: &[Settable] = &[Settable::ContinuousInputs, Settable::ContinuousStates];
/// Step Mode (§4.2.1): "causality = input, or causality = parameter and variability =
/// tunable".
const STEP: &[Settable] = &[Settable::Inputs, Settable::TunableParameters];

fn legend(cell: &str) -> Option<Allowed> {
    Some(match cell {
        "m" => Allowed::Only(Interface::ModelExchange),
        "c" => Allowed::Only(Interface::CoSimulation),
        // Getters in Instantiated: "Get variable start values as defined in
        // modelDescription.xml" (§2.3.2, table of equations).
        "s" => Allowed::StartValues,
        "1" => Allowed::Variables(START_VALUES),
        "2" => Allowed::Variables(EXACT),
        "3" => Allowed::Variables(EVENT),
        "4" => Allowed::Variables(CONTINUOUS_TIME),
        "5" => Allowed::Variables(STEP),
        _ => return None,
    })
}

pub static TABLE: StateTable = StateTable::new(
    "FMI 3.0.2 §2.3, §3.2.1, §4.2.1",
    "
    |fmi3GetVersion |x |x |x |x |x |x |x

    §2.3.1 FMU State Settable (every state): the instance's life and its FMU states.
    |fmi3InstantiateModelExchange |x | | | | | |
    |fmi3InstantiateCoSimulation |x | | | | | |
    |fmi3InstantiateScheduledExecution |x | | | | | |
    |fmi3FreeInstance | |x |x |x |x |x |x
    |fmi3SetDebugLogging | |x |x |x |x |x |x
    |fmi3Reset | |x |x |x |x |x |x
    |fmi3GetFMUState | |x |x |x |x |x |x
    |fmi3SetFMUState | |x |x |x |x |x |x
    |fmi3FreeFMUState | |x |x |x |x |x |x
    |fmi3SerializedFMUStateSize | |x |x |x |x |x |x
    |fmi3SerializeFMUState | |x |x |x |x |x |x
    |fmi3DeserializeFMUState | |x |x |x |x |x |x

    §2.3.2 Instantiated; §2.3.3 Initialization Mode; §2.3.4 Initialized (Event, Continuous-Time,
    Step Mode): fmi3Terminate; §3.2.1: fmi3EnterEventMode from Continuous-Time Mode (in Step Mode
    only with eventModeUsed, which these FMUs refuse).
    |fmi3EnterInitializationMode | |x | | | | |
    |fmi3ExitInitializationMode | | |x | | | |
    |fmi3EnterEventMode | | | | |x | |
    |fmi3Terminate | | | |x |x |x |

    Getters: §2.3.2 (start values), §2.3.3, §2.3.5, §3.2.1, §4.2.1, §2.3.9 Terminated. Setters:
    each state's rule. Clocks only in Event Mode (§2.3.5), clock intervals and shifts in
    Initialization (§2.3.3) and Event Mode; these FMUs have no variables of those types.
    |fmi3GetFloat32 | |s |x |x |x |x |x
    |fmi3GetFloat64 | |s |x |x |x |x |x
    |fmi3GetInt8 | |s |x |x |x |x |x
    |fmi3GetUInt8 | |s |x |x |x |x |x
    |fmi3GetInt16 | |s |x |x |x |x |x
    |fmi3GetUInt16 | |s |x |x |x |x |x
    |fmi3GetInt32 | |s |x |x |x |x |x
    |fmi3GetUInt32 | |s |x |x |x |x |x
    |fmi3GetInt64 | |s |x |x |x |x |x
    |fmi3GetUInt64 | |s |x |x |x |x |x
    |fmi3GetBoolean | |s |x |x |x |x |x
    |fmi3GetString | |s |x |x |x |x |x
    |fmi3GetBinary | |s |x |x |x |x |x
    |fmi3SetFloat32 | |1 |2 |3 |4 |5 |
    |fmi3SetFloat64 | |1 |2 |3 |4 |5 |
    |fmi3SetInt8 | |1 |2 |3 |4 |5 |
    |fmi3SetUInt8 | |1 |2 |3 |4 |5 |
    |fmi3SetInt16 | |1 |2 |3 |4 |5 |
    |fmi3SetUInt16 | |1 |2 |3 |4 |5 |
    |fmi3SetInt32 | |1 |2 |3 |4 |5 |
    |fmi3SetUInt32 | |1 |2 |3 |4 |5 |
    |fmi3SetInt64 | |1 |2 |3 |4 |5 |
    |fmi3SetUInt64 | |1 |2 |3 |4 |5 |
    |fmi3SetBoolean | |1 |2 |3 |4 |5 |
    |fmi3SetString | |1 |2 |3 |4 |5 |
    |fmi3SetBinary | |1 |2 |3 |4 |5 |
    |fmi3GetClock | | | |x | | |
    |fmi3SetClock | | | |x | | |
    |fmi3GetIntervalDecimal | | |x |x | | |
    |fmi3GetIntervalFraction | | |x |x | | |
    |fmi3GetShiftDecimal | | |x | | | |
    |fmi3GetShiftFraction | | |x | | | |
    |fmi3SetIntervalDecimal | | |x | | | |
    |fmi3SetIntervalFraction | | |x | | | |
    |fmi3SetShiftDecimal | | |x | | | |
    |fmi3SetShiftFraction | | |x | | | |

    §2.2.11: variable dependencies, once instantiated; partial derivatives: §2.3.3, §2.3.5,
    §3.2.1, §4.2.1, §2.3.9.
    |fmi3GetNumberOfVariableDependencies | |x |x |x |x |x |x
    |fmi3GetVariableDependencies | |x |x |x |x |x |x
    |fmi3GetDirectionalDerivative | | |x |x |x |x |x
    |fmi3GetAdjointDerivative | | |x |x |x |x |x

    §2.3.2, §2.3.5: Configuration Mode (these FMUs have no structural parameters); §2.3.5:
    discrete states and the way out of Event Mode.
    |fmi3EnterConfigurationMode | |x | |x | |x |
    |fmi3ExitConfigurationMode | | | | | | |
    |fmi3EvaluateDiscreteStates | | | |x | | |
    |fmi3UpdateDiscreteStates | | | |x | | |
    |fmi3EnterContinuousTimeMode | | | |m | | |
    |fmi3EnterStepMode | | | |c | | |

    Model Exchange: §3.2.1 Continuous-Time Mode; the state vectors also in §2.3.3 (ME only),
    §2.3.4 (nominals in every initialised state), §2.3.5 and §2.3.9 (not allowed in
    co-simulation); the counts in §2.3.2 and §2.3.5 (ME only).
    |fmi3CompletedIntegratorStep | | | | |x | |
    |fmi3SetTime | | | | |x | |
    |fmi3SetContinuousStates | | | | |x | |
    |fmi3GetContinuousStateDerivatives | | |m |m |x | |m
    |fmi3GetEventIndicators | | |m |m |x | |m
    |fmi3GetContinuousStates | | |m |m |x | |m
    |fmi3GetNominalsOfContinuousStates | | |m |m |x | |m
    |fmi3GetNumberOfContinuousStates | |m | |m | | |
    |fmi3GetNumberOfEventIndicators | |m | |m | | |

    Co-simulation: §4.2.1 Step Mode, §2.3.9 (output derivatives: not allowed in Model Exchange);
    scheduled execution's Clock Activation Mode (§5.2) is never entered.
    |fmi3GetOutputDerivatives | | | | | |x |c
    |fmi3DoStep | | | | | |x |
    |fmi3ActivateModelPartition | | | | | | |
    ",
    &[
        &[],
        &[Instantiated],
        &[InitializationMode],
        &[EventMode],
        &[ContinuousTimeMode],
        &[StepComplete],
        &[Terminated, Error],
    ],
    legend,
    StepComplete,
    UNDECLARED,
);

/// Functions for capabilities the FMUs do not declare, with what says so.
const UNDECLARED: &[(&str, &str)] = &[
    (
        "fmi3GetNumberOfVariableDependencies",
        "providesPerElementDependencies is false: the dependencies are in modelDescription.xml",
    ),
    (
        "fmi3GetVariableDependencies",
        "providesPerElementDependencies is false: the dependencies are in modelDescription.xml",
    ),
    (
        "fmi3EnterConfigurationMode",
        "the FMU has no structural parameters",
    ),
    (
        "fmi3ExitConfigurationMode",
        "the FMU has no structural parameters",
    ),
    (
        "fmi3EvaluateDiscreteStates",
        "providesEvaluateDiscreteStates is false",
    ),
    (
        "fmi3ActivateModelPartition",
        "the FMU has no ScheduledExecution interface",
    ),
];

#[cfg(test)]
mod tests {
    use super::*;
    use icedsection_fmi::instance::MachineState;

    #[test]
    fn the_table_parses_with_a_row_for_every_exported_function() {
        let n = TABLE.validate().unwrap();
        assert!(n >= 75, "{n} rows");
        let exports = include_str!("lib.rs");
        let exported: Vec<&str> = exports
            .split(|c: char| !c.is_alphanumeric())
            .filter(|w| w.starts_with("fmi3") && w.len() > 6)
            .filter(|w| w.chars().nth(4).is_some_and(|c| c.is_uppercase()))
            .collect();
        for f in exported {
            if f.starts_with("fmi3Get") || f.starts_with("fmi3Set") || f.contains("Mode") {
                assert!(TABLE.row(f).is_some(), "{f} has no row");
            }
        }
        for (f, _) in TABLE.undeclared_functions() {
            assert!(TABLE.row(f).is_some(), "{f}");
        }
    }

    #[test]
    fn error_reads_as_terminated_and_model_exchange_cells_know_the_interface() {
        for row in TABLE.rows() {
            assert_eq!(
                row.cell(MachineState::Error),
                row.cell(Terminated),
                "{}",
                row.function
            );
        }
        let get = TABLE.row("fmi3GetContinuousStateDerivatives").unwrap();
        assert_eq!(
            get.cell(InitializationMode),
            Allowed::Only(Interface::ModelExchange)
        );
        let set = TABLE.row("fmi3SetFloat64").unwrap();
        assert_eq!(
            set.cell(ContinuousTimeMode),
            Allowed::Variables(CONTINUOUS_TIME)
        );
        assert_eq!(set.cell(Terminated), Allowed::No);
    }
}
