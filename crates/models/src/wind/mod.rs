//! The wind source as an FMU model: wind speed U(t) and in-plane angle ψ(t) as pure functions of
//! time, from a constant, a ramp, steps, a CSV wind record or turbulence synthesised by
//! [`icedsection_physics::wind::spectrum`]. No states: its outputs follow the clock. See
//! docs/wind.md.

pub mod variables;

use std::path::PathBuf;
use std::sync::Arc;

use icedsection_fmi::bytes::{ByteReader, ByteWriter};
use icedsection_fmi::data_file::DataFile;
use icedsection_fmi::{Clock, CoSim, Continuous, ModelError};
use icedsection_physics::wind::series::{step_value, WindSeries};
use icedsection_physics::wind::spectrum::{Spectrum, Synthesis, TurbulenceParams};
use variables::DEFAULT_WIND_FILE;

/// The wind signal.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    Constant,
    Ramp,
    Steps,
    Table,
    Turbulence,
}

impl Mode {
    pub const NAMES: [&'static str; 5] = ["constant", "ramp", "steps", "table", "turbulence"];
    /// Every mode, in the order of [`Mode::NAMES`] (its values as the `mode` Enumeration).
    pub const ALL: [Mode; 5] = [
        Mode::Constant,
        Mode::Ramp,
        Mode::Steps,
        Mode::Table,
        Mode::Turbulence,
    ];

    pub fn parse(s: &str) -> Option<Self> {
        Some(match s {
            "constant" => Mode::Constant,
            "ramp" => Mode::Ramp,
            "steps" => Mode::Steps,
            "table" => Mode::Table,
            "turbulence" => Mode::Turbulence,
            _ => return None,
        })
    }

    pub fn name(self) -> &'static str {
        Self::NAMES[self as usize]
    }
}

/// Every parameter, as set (validated one by one at set time).
#[derive(Debug, Clone, PartialEq)]
pub struct Params {
    mode: Mode,
    u_mean: f64,
    psi_mean: f64,
    u_start: f64,
    u_end: f64,
    t_ramp_start: f64,
    t_ramp_end: f64,
    steps_text: String,
    steps: Vec<(f64, f64)>,
    wind_file: String,
    intensity: f64,
    length_scale: f64,
    spectrum: Spectrum,
    seed: i32,
    f_max: f64,
    period: f64,
}

impl Params {
    fn turbulence(&self) -> TurbulenceParams {
        TurbulenceParams {
            u_mean: self.u_mean,
            intensity: self.intensity,
            length_scale: self.length_scale,
            spectrum: self.spectrum,
            // The i32 seed's bit pattern (so -1 and 4294967295 would coincide; i32 cannot hold the
            // latter).
            seed: self.seed as u32 as u64,
            f_max: self.f_max,
            period: self.period,
        }
    }
}

/// What exitInitializationMode derived from the parameters.
#[derive(Debug, Clone, PartialEq)]
enum Source {
    Constant,
    Ramp,
    Steps,
    Table(Arc<DataFile<WindSeries>>),
    Turbulence(Arc<Synthesis>),
}

#[derive(Debug, Clone)]
pub struct WindSource {
    resources: Option<PathBuf>,
    params: Params,
    /// The parameters the source was prepared for, and the source.
    prepared: Option<(Params, Source)>,
    clock: Clock,
    /// U, psi, u_fluct at the clock's time.
    outputs: [f64; 3],
}

impl WindSource {
    fn load_series(&self) -> Result<DataFile<WindSeries>, ModelError> {
        let p = &self.params;
        Ok(DataFile::load(
            "wind_file",
            &p.wind_file,
            self.resources.as_deref(),
            DEFAULT_WIND_FILE,
            WindSeries::parse,
        )?)
    }

    /// Checks the cross-parameter rules of the selected mode and derives its source (loads the
    /// file, synthesises the turbulence), unless already done for the same parameters.
    fn prepare(&mut self) -> Result<Option<String>, ModelError> {
        if matches!(&self.prepared, Some((p, _)) if *p == self.params) {
            return Ok(None);
        }
        let p = &self.params;
        let (source, event) = match p.mode {
            Mode::Constant => (
                Source::Constant,
                format!("constant wind U = {} m/s", p.u_mean),
            ),
            Mode::Ramp => {
                if p.t_ramp_end < p.t_ramp_start {
                    return Err(format!(
                        "t_ramp_end = {} is invalid: must be >= t_ramp_start = {}",
                        p.t_ramp_end, p.t_ramp_start
                    )
                    .into());
                }
                (
                    Source::Ramp,
                    format!(
                        "ramp from U = {} m/s at t = {} s to {} m/s at t = {} s",
                        p.u_start, p.t_ramp_start, p.u_end, p.t_ramp_end
                    ),
                )
            }
            Mode::Steps => (
                Source::Steps,
                format!("{} wind-speed steps '{}'", p.steps.len(), p.steps_text),
            ),
            Mode::Table => {
                // Reuse an already loaded record of the same file (e.g. restored from a state).
                let loaded = match &self.prepared {
                    Some((_, Source::Table(t))) if t.requested == p.wind_file => t.clone(),
                    _ => Arc::new(self.load_series()?),
                };
                let event = format!(
                    "wind record loaded from '{}': {} rows, t = {} .. {} s{}",
                    loaded.path.display(),
                    loaded.data.time.len(),
                    loaded.data.time[0],
                    loaded.data.time[loaded.data.time.len() - 1],
                    if loaded.data.psi.is_some() {
                        ", with psi_deg"
                    } else {
                        ""
                    }
                );
                (Source::Table(loaded), event)
            }
            Mode::Turbulence => {
                let tp = p.turbulence();
                let s = Synthesis::new(&tp).map_err(ModelError)?;
                let event = format!(
                    "turbulence synthesised: {} spectrum, U_mean = {} m/s, I_u = {}, L = {} m, \
                     seed = {}, {} components up to {} Hz, period {} s; variance {:.6} m2/s2 \
                     (target sigma_u^2 = {:.6})",
                    tp.spectrum.name(),
                    tp.u_mean,
                    tp.intensity,
                    tp.length_scale,
                    p.seed,
                    s.amplitudes.len(),
                    tp.f_max,
                    tp.period,
                    s.variance(),
                    tp.sigma2()
                );
                (Source::Turbulence(Arc::new(s)), event)
            }
        };
        self.prepared = Some((self.params.clone(), source));
        Ok(Some(event))
    }

    /// (U, psi, u_fluct) at time t from the prepared source.
    fn evaluate(&self, t: f64) -> [f64; 3] {
        let Some((p, source)) = &self.prepared else {
            let p = &self.params;
            return [p.u_mean, p.psi_mean, 0.0];
        };
        match source {
            Source::Constant => [p.u_mean, p.psi_mean, 0.0],
            Source::Ramp => {
                let u = if t <= p.t_ramp_start {
                    p.u_start
                } else if t >= p.t_ramp_end {
                    p.u_end
                } else {
                    p.u_start
                        + (p.u_end - p.u_start) * (t - p.t_ramp_start)
                            / (p.t_ramp_end - p.t_ramp_start)
                };
                [u, p.psi_mean, 0.0]
            }
            Source::Steps => [step_value(&p.steps, t), p.psi_mean, 0.0],
            Source::Table(s) => {
                let (u, psi) = s.data.at(t);
                [u, psi.unwrap_or(p.psi_mean), 0.0]
            }
            Source::Turbulence(s) => {
                let u = s.eval(t);
                [(p.u_mean + u).max(0.0), p.psi_mean, u]
            }
        }
    }
}

impl Continuous for WindSource {
    fn new(resources: Option<PathBuf>) -> Self {
        WindSource {
            resources,
            params: Params {
                mode: Mode::Constant,
                u_mean: 0.0,
                psi_mean: 0.0,
                u_start: 0.0,
                u_end: 0.0,
                t_ramp_start: 0.0,
                t_ramp_end: 0.0,
                steps_text: String::new(),
                steps: Vec::new(),
                wind_file: String::new(),
                intensity: 0.0,
                length_scale: 0.0,
                spectrum: Spectrum::Kaimal,
                seed: 0,
                f_max: 0.0,
                period: 0.0,
            },
            prepared: None,
            clock: Clock::default(),
            outputs: [0.0; 3],
        }
    }

    fn clock(&self) -> &Clock {
        &self.clock
    }

    fn clock_mut(&mut self) -> &mut Clock {
        &mut self.clock
    }

    fn update_outputs(&mut self) -> Result<(), ModelError> {
        if !self.clock.initialized {
            self.prepare()?;
        }
        self.outputs = self.evaluate(self.clock.time);
        Ok(())
    }

    fn exit_initialization(&mut self) -> Result<Vec<String>, ModelError> {
        let mut events: Vec<String> = self.prepare()?.into_iter().collect();
        self.clock.time = self.clock.start_time;
        self.clock.initialized = true;
        self.outputs = self.evaluate(self.clock.time);
        events.push(format!(
            "initialised in mode {} at t = {}",
            self.params.mode.name(),
            self.clock.time
        ));
        Ok(events)
    }

    // No continuous states: the outputs are a function of the time only.
    fn states(&self) -> Vec<f64> {
        Vec::new()
    }

    fn nominals(&self) -> Vec<f64> {
        Vec::new()
    }

    fn derivatives_at(&self, _t: f64, _x: &[f64]) -> Option<Vec<f64>> {
        Some(Vec::new())
    }

    fn set_point(&mut self, t: f64, _x: &[f64], _advance_inputs: bool) {
        self.clock.time = t;
        self.outputs = self.evaluate(t);
    }

    /// No states and no inputs: every known is refused by the table, every output's derivative
    /// is 0.
    fn direction(&self) {}

    fn tangent(&self, _d: &()) -> Result<(), ModelError> {
        Ok(())
    }

    /// The outputs are the wind at time t: explicit functions of time.
    const EXPLICIT_TIME: bool = true;

    /// 2: the variables' values written by the table.
    const STATE_VERSION: u32 = 2;

    /// Whether a source was prepared and, for a table, the record's text (amplitudes and phases
    /// are re-derived from the parameters).
    fn save(&self, w: &mut ByteWriter) {
        match &self.prepared {
            None => {
                w.bool(false);
            }
            Some((_, source)) => {
                w.bool(true);
                match source {
                    Source::Table(t) => t.write(w.bool(true)),
                    _ => {
                        w.bool(false);
                    }
                };
            }
        }
    }

    fn restore(&mut self, r: &mut ByteReader) -> Result<(), ModelError> {
        self.prepared = None;
        if r.bool("source prepared")? {
            if r.bool("table present")? {
                if self.params.mode != Mode::Table {
                    return Err("serialized state: a wind record outside table mode".into());
                }
                let table = Arc::new(DataFile::read(r, WindSeries::parse)?);
                self.prepared = Some((self.params.clone(), Source::Table(table)));
            } else if self.params.mode == Mode::Table {
                return Err("serialized state: table mode without its wind record".into());
            } else {
                // Deterministic: the same amplitudes and phases from the same parameters.
                self.prepare()
                    .map_err(|e| ModelError(format!("serialized state: {e}")))?;
            }
        }
        self.outputs = self.evaluate(self.clock.time);
        Ok(())
    }
}

/// The wind source as an FMI model (co-simulation and Model Exchange).
pub type WindModel = CoSim<WindSource>;

#[cfg(test)]
mod tests;
