//! The wind-source FMU's variable table: the single source of truth for `modelDescription.xml`,
//! value-reference dispatch and start values.

use crate::fmi2::model::{terminal_kinds, units, ModelInfo, Terminal, UnitDef, Variable};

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

type V = Variable;

pub static VARIABLES: &[Variable] = &[
    // --- outputs ---
    V::output("U", vr::U, "m/s",
        "Wind speed U(t) = U_mean + u_fluct in turbulence mode (clipped at 0), else the constant, ramp, steps or table value")
        .with_min(0.0),
    V::output("psi", vr::PSI, "rad",
        "In-plane wind angle psi(t): psi_mean, or the table's psi_deg column when it has one")
        .with_display("deg"),
    V::output("u_fluct", vr::U_FLUCT, "m/s",
        "Along-wind turbulent fluctuation u(t) synthesised from the spectrum (0 unless mode = turbulence)"),
    // --- mode ---
    V::string_parameter("mode", vr::MODE, DEFAULT_MODE,
        "Wind signal: constant | ramp | steps | table | turbulence"),
    // --- constant and turbulence ---
    V::parameter("U_mean", vr::U_MEAN, DEFAULT_U_MEAN, "m/s",
        "Mean wind speed (modes constant and turbulence, >= 0)")
        .with_min(0.0),
    V::parameter("psi_mean", vr::PSI_MEAN, DEFAULT_PSI_MEAN, "rad",
        "In-plane wind angle psi, counter-clockwise from +x (every mode; table mode: unless the file has psi_deg)")
        .with_display("deg"),
    // --- ramp ---
    V::parameter("U_start", vr::U_START, DEFAULT_U_START, "m/s",
        "Ramp mode: wind speed up to t_ramp_start (>= 0)")
        .with_min(0.0),
    V::parameter("U_end", vr::U_END, DEFAULT_U_END, "m/s",
        "Ramp mode: wind speed from t_ramp_end on (>= 0)")
        .with_min(0.0),
    V::parameter("t_ramp_start", vr::T_RAMP_START, DEFAULT_T_RAMP_START, "s",
        "Ramp mode: time at which the linear ramp from U_start begins"),
    V::parameter("t_ramp_end", vr::T_RAMP_END, DEFAULT_T_RAMP_END, "s",
        "Ramp mode: time at which the ramp reaches U_end (>= t_ramp_start; equal = a step)"),
    // --- steps ---
    V::string_parameter("steps", vr::STEPS, DEFAULT_STEPS,
        "Steps mode: piecewise-constant wind speed as time:speed pairs [s:m/s], e.g. '0:5, 10:8, 20:12' (times strictly increasing; first value held before the first time)"),
    // --- table ---
    V::string_parameter("wind_file", vr::WIND_FILE, "",
        "Table mode: wind record CSV (header time,U[,psi_deg]; linear interpolation, held outside): absolute path or file URI; a relative path is resolved in the FMU's resources folder; empty = bundled synthetic example_wind_record.csv"),
    // --- turbulence ---
    V::parameter("turbulence_intensity", vr::INTENSITY, DEFAULT_INTENSITY, "1",
        "Turbulence mode: along-wind turbulence intensity I_u = sigma_u / U_mean (0 to 1)")
        .with_min(0.0)
        .with_max(1.0),
    V::parameter("length_scale", vr::LENGTH_SCALE, DEFAULT_LENGTH_SCALE, "m",
        "Turbulence mode: along-wind integral length scale L (> 0); the spectra satisfy S(0) = 4 sigma_u^2 L / U_mean")
        .with_min(0.0),
    V::string_parameter("spectrum", vr::SPECTRUM, DEFAULT_SPECTRUM,
        "Turbulence mode: target spectrum, kaimal (IEC 61400-1 form) | vonkarman"),
    V::integer_parameter("seed", vr::SEED, DEFAULT_SEED,
        "Turbulence mode: seed of the random phases (same seed and parameters = identical record)"),
    V::parameter("f_max", vr::F_MAX, DEFAULT_F_MAX, "Hz",
        "Turbulence mode: highest synthesised frequency (> 0; f_max * period components)")
        .with_min(0.0),
    V::parameter("period", vr::PERIOD, DEFAULT_PERIOD, "s",
        "Turbulence mode: the synthesised record repeats with this period; frequency spacing 1/period (> 0)")
        .with_min(0.0),
];

pub static UNITS: &[UnitDef] = &[
    units::ONE,
    units::M,
    units::S,
    units::M_PER_S,
    units::RAD,
    units::HZ,
];

/// The wind source's port.
pub static TERMINALS: &[Terminal] = &[Terminal {
    name: "wind",
    kind: terminal_kinds::WIND,
    description: "Wind speed and direction out",
    members: &[("U", "U"), ("psi", "psi")],
}];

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
    model_exchange: true,
    terminals: TERMINALS,
};
