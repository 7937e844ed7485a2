//! The wind-source FMU's variable table: the single source of truth for `modelDescription.xml`,
//! value-reference dispatch and start values.

use crate::fmi2::model::{
    Causality::*, ModelInfo, Start, UnitDef, VarType, Variability::*, Variable,
};

/// Value references.
pub mod vr {
    // Outputs
    pub const U: u32 = 0;
    pub const PSI: u32 = 1;
    pub const U_FLUCT: u32 = 2;
    // Real parameters
    pub const U_MEAN: u32 = 100;
    pub const PSI_MEAN: u32 = 101;
    pub const U_START: u32 = 102;
    pub const U_END: u32 = 103;
    pub const T_RAMP_START: u32 = 104;
    pub const T_RAMP_END: u32 = 105;
    pub const INTENSITY: u32 = 110;
    pub const LENGTH_SCALE: u32 = 111;
    pub const F_MAX: u32 = 112;
    pub const PERIOD: u32 = 113;
    // String parameters
    pub const MODE: u32 = 200;
    pub const STEPS: u32 = 201;
    pub const WIND_FILE: u32 = 202;
    pub const SPECTRUM: u32 = 203;
    // Integer parameter
    pub const SEED: u32 = 210;
}

/// Default start values (also used by [`super::WindModel::new`]).
pub const DEFAULT_MODE: &str = "constant";
pub const DEFAULT_U_MEAN: f64 = 10.0;
pub const DEFAULT_PSI_MEAN: f64 = 0.0;
pub const DEFAULT_U_START: f64 = 0.0;
pub const DEFAULT_U_END: f64 = 20.0;
pub const DEFAULT_T_RAMP_START: f64 = 0.0;
pub const DEFAULT_T_RAMP_END: f64 = 60.0;
pub const DEFAULT_STEPS: &str = "0:5, 20:10, 40:15";
pub const DEFAULT_INTENSITY: f64 = 0.15;
pub const DEFAULT_LENGTH_SCALE: f64 = 100.0;
pub const DEFAULT_SPECTRUM: &str = "kaimal";
pub const DEFAULT_SEED: i32 = 1;
pub const DEFAULT_F_MAX: f64 = 5.0;
pub const DEFAULT_PERIOD: f64 = 3600.0;
/// File name of the bundled example record inside `resources/` (used when `wind_file` is empty).
pub const DEFAULT_WIND_FILE: &str = "example_wind_record.csv";

const fn real(
    name: &'static str,
    vr: u32,
    causality: crate::fmi2::Causality,
    start: Start,
    unit: &'static str,
    description: &'static str,
) -> Variable {
    Variable {
        name,
        vr,
        ty: VarType::Real,
        causality,
        variability: if matches!(causality, Output) {
            Continuous
        } else {
            Fixed
        },
        start,
        unit: Some(unit),
        display_unit: None,
        min: None,
        max: None,
        description,
        depends_on: &[],
    }
}

const fn output(
    name: &'static str,
    vr: u32,
    unit: &'static str,
    description: &'static str,
) -> Variable {
    real(name, vr, Output, Start::None, unit, description)
}

const fn param(
    name: &'static str,
    vr: u32,
    start: f64,
    unit: &'static str,
    description: &'static str,
) -> Variable {
    real(name, vr, Parameter, Start::Real(start), unit, description)
}

const fn with_display(mut v: Variable, display: &'static str) -> Variable {
    v.display_unit = Some(display);
    v
}

const fn with_min(mut v: Variable, min: f64) -> Variable {
    v.min = Some(min);
    v
}

const fn with_max(mut v: Variable, max: f64) -> Variable {
    v.max = Some(max);
    v
}

const fn string(
    name: &'static str,
    vr: u32,
    start: &'static str,
    description: &'static str,
) -> Variable {
    Variable {
        name,
        vr,
        ty: VarType::String,
        causality: Parameter,
        variability: Fixed,
        start: Start::String(start),
        unit: None,
        display_unit: None,
        min: None,
        max: None,
        description,
        depends_on: &[],
    }
}

pub static VARIABLES: &[Variable] = &[
    // --- outputs ---
    with_min(output("U", vr::U, "m/s",
        "Wind speed U(t) = U_mean + u_fluct in turbulence mode (clipped at 0), else the constant, ramp, steps or table value"), 0.0),
    with_display(output("psi", vr::PSI, "rad",
        "In-plane wind angle psi(t): psi_mean, or the table's psi_deg column when it has one"), "deg"),
    output("u_fluct", vr::U_FLUCT, "m/s",
        "Along-wind turbulent fluctuation u(t) synthesised from the spectrum (0 unless mode = turbulence)"),
    // --- mode ---
    string("mode", vr::MODE, DEFAULT_MODE,
        "Wind signal: constant | ramp | steps | table | turbulence"),
    // --- constant and turbulence ---
    with_min(param("U_mean", vr::U_MEAN, DEFAULT_U_MEAN, "m/s",
        "Mean wind speed (modes constant and turbulence, >= 0)"), 0.0),
    with_display(param("psi_mean", vr::PSI_MEAN, DEFAULT_PSI_MEAN, "rad",
        "In-plane wind angle psi, counter-clockwise from +x (every mode; table mode: unless the file has psi_deg)"), "deg"),
    // --- ramp ---
    with_min(param("U_start", vr::U_START, DEFAULT_U_START, "m/s",
        "Ramp mode: wind speed up to t_ramp_start (>= 0)"), 0.0),
    with_min(param("U_end", vr::U_END, DEFAULT_U_END, "m/s",
        "Ramp mode: wind speed from t_ramp_end on (>= 0)"), 0.0),
    param("t_ramp_start", vr::T_RAMP_START, DEFAULT_T_RAMP_START, "s",
        "Ramp mode: time at which the linear ramp from U_start begins"),
    param("t_ramp_end", vr::T_RAMP_END, DEFAULT_T_RAMP_END, "s",
        "Ramp mode: time at which the ramp reaches U_end (>= t_ramp_start; equal = a step)"),
    // --- steps ---
    string("steps", vr::STEPS, DEFAULT_STEPS,
        "Steps mode: piecewise-constant wind speed as time:speed pairs [s:m/s], e.g. '0:5, 10:8, 20:12' (times strictly increasing; first value held before the first time)"),
    // --- table ---
    string("wind_file", vr::WIND_FILE, "",
        "Table mode: wind record CSV (header time,U[,psi_deg]; linear interpolation, held outside): absolute path or file URI; a relative path is resolved in the FMU's resources folder; empty = bundled synthetic example_wind_record.csv"),
    // --- turbulence ---
    with_max(with_min(param("turbulence_intensity", vr::INTENSITY, DEFAULT_INTENSITY, "1",
        "Turbulence mode: along-wind turbulence intensity I_u = sigma_u / U_mean (0 to 1)"), 0.0), 1.0),
    with_min(param("length_scale", vr::LENGTH_SCALE, DEFAULT_LENGTH_SCALE, "m",
        "Turbulence mode: along-wind integral length scale L (> 0); the spectra satisfy S(0) = 4 sigma_u^2 L / U_mean"), 0.0),
    string("spectrum", vr::SPECTRUM, DEFAULT_SPECTRUM,
        "Turbulence mode: target spectrum, kaimal (IEC 61400-1 form) | vonkarman"),
    Variable {
        name: "seed",
        vr: vr::SEED,
        ty: VarType::Integer,
        causality: Parameter,
        variability: Fixed,
        start: Start::Integer(DEFAULT_SEED),
        unit: None,
        display_unit: None,
        min: None,
        max: None,
        description: "Turbulence mode: seed of the random phases (same seed and parameters = identical record)",
        depends_on: &[],
    },
    with_min(param("f_max", vr::F_MAX, DEFAULT_F_MAX, "Hz",
        "Turbulence mode: highest synthesised frequency (> 0; f_max * period components)"), 0.0),
    with_min(param("period", vr::PERIOD, DEFAULT_PERIOD, "s",
        "Turbulence mode: the synthesised record repeats with this period; frequency spacing 1/period (> 0)"), 0.0),
];

pub static UNITS: &[UnitDef] = &[
    UnitDef {
        name: "1",
        kg: 0,
        m: 0,
        s: 0,
        rad: 0,
        display: &[],
    },
    UnitDef {
        name: "m",
        kg: 0,
        m: 1,
        s: 0,
        rad: 0,
        display: &[],
    },
    UnitDef {
        name: "s",
        kg: 0,
        m: 0,
        s: 1,
        rad: 0,
        display: &[],
    },
    UnitDef {
        name: "m/s",
        kg: 0,
        m: 1,
        s: -1,
        rad: 0,
        display: &[],
    },
    UnitDef {
        name: "rad",
        kg: 0,
        m: 0,
        s: 0,
        rad: 1,
        display: &[("deg", 57.295_779_513_082_32)],
    },
    UnitDef {
        name: "Hz",
        kg: 0,
        m: 0,
        s: -1,
        rad: 0,
        display: &[],
    },
];

pub static INFO: ModelInfo = ModelInfo {
    model_name: "WindSource",
    model_identifier: "WindSource",
    guid: "{9ac2f478-63b5-430e-9c98-8060ca16a91f}",
    description:
        "Wind source: wind speed and in-plane angle as functions of time (constant, ramp, \
                  steps, a CSV wind record, or Kaimal / von Karman turbulence synthesised \
                  reproducibly from a seed)",
    version: env!("CARGO_PKG_VERSION"),
    variables: VARIABLES,
    units: UNITS,
    default_experiment: (0.0, 600.0, 1e-6, 0.05),
};
