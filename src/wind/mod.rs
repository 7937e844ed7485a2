//! The wind-source FMU model: wind speed U(t) and in-plane angle ψ(t) as pure functions of time,
//! from a constant, a ramp, steps, a CSV wind record or synthesised turbulence
//! ([`spectrum`]). No C types here; the glue is in [`crate::fmi2`]. See docs/wind.md.

pub mod series;
pub mod spectrum;
pub mod variables;

use std::path::PathBuf;
use std::sync::Arc;

use crate::fmi2::bytes::{ByteReader, ByteWriter};
use crate::fmi2::continuous::{not_a_known, CoSim, Continuous};
use crate::fmi2::data_file::DataFile;
use crate::fmi2::model::{variable_name, ModelError, ModelInfo};
use series::{parse_steps, step_value, WindSeries};
use spectrum::{Spectrum, Synthesis, TurbulenceParams};
use variables::*;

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
struct Params {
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

impl Default for Params {
    fn default() -> Self {
        Params {
            mode: Mode::parse(DEFAULT_MODE).expect("valid default"),
            u_mean: DEFAULT_U_MEAN,
            psi_mean: DEFAULT_PSI_MEAN,
            u_start: DEFAULT_U_START,
            u_end: DEFAULT_U_END,
            t_ramp_start: DEFAULT_T_RAMP_START,
            t_ramp_end: DEFAULT_T_RAMP_END,
            steps_text: DEFAULT_STEPS.into(),
            steps: parse_steps(DEFAULT_STEPS).expect("valid default"),
            wind_file: String::new(),
            intensity: DEFAULT_INTENSITY,
            length_scale: DEFAULT_LENGTH_SCALE,
            spectrum: Spectrum::parse(DEFAULT_SPECTRUM).expect("valid default"),
            seed: DEFAULT_SEED,
            f_max: DEFAULT_F_MAX,
            period: DEFAULT_PERIOD,
        }
    }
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
    start_time: f64,
    time: f64,
    initialized: bool,
    /// U, psi, u_fluct at `time`.
    outputs: [f64; 3],
}

fn var_name(r: u32) -> &'static str {
    variable_name(VARIABLES, r)
}

/// Checks a Real parameter value; the error names the variable.
fn check_real(r: u32, v: f64) -> Result<f64, ModelError> {
    let name = var_name(r);
    let bad = |rule: &str| Err(ModelError(format!("{name} = {v} is invalid: {rule}")));
    if !v.is_finite() {
        return bad("must be finite");
    }
    match r {
        vr::U_MEAN | vr::U_START | vr::U_END if v < 0.0 => bad("must be >= 0"),
        vr::INTENSITY if !(0.0..=1.0).contains(&v) => bad("must be in [0, 1]"),
        vr::LENGTH_SCALE | vr::F_MAX | vr::PERIOD if v <= 0.0 => bad("must be > 0"),
        _ => Ok(v),
    }
}

fn one_of(name: &str, value: &str, allowed: &[&str]) -> ModelError {
    ModelError(format!(
        "{name} = '{value}' is invalid: must be one of {}",
        allowed.join(", ")
    ))
}

impl WindSource {
    /// Model-state format version (bump on any layout change).
    const STATE_VERSION: u32 = 1;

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

    fn serialize_params(w: &mut ByteWriter, p: &Params) {
        w.str(p.mode.name())
            .f64(p.u_mean)
            .f64(p.psi_mean)
            .f64(p.u_start)
            .f64(p.u_end)
            .f64(p.t_ramp_start)
            .f64(p.t_ramp_end)
            .str(&p.steps_text)
            .str(&p.wind_file)
            .f64(p.intensity)
            .f64(p.length_scale)
            .str(p.spectrum.name())
            .u32(p.seed as u32)
            .f64(p.f_max)
            .f64(p.period);
    }

    /// Reads the parameters back through the same checks as the setters.
    fn deserialize_params(r: &mut ByteReader) -> Result<Params, ModelError> {
        let mut m = WindSource::new(None);
        let ctx = |e: ModelError| ModelError(format!("serialized state: {e}"));
        m.set_string(vr::MODE, &r.str("mode")?).map_err(ctx)?;
        for vref in [
            vr::U_MEAN,
            vr::PSI_MEAN,
            vr::U_START,
            vr::U_END,
            vr::T_RAMP_START,
            vr::T_RAMP_END,
        ] {
            m.set_real(vref, r.f64(var_name(vref))?).map_err(ctx)?;
        }
        m.set_string(vr::STEPS, &r.str("steps")?).map_err(ctx)?;
        m.set_string(vr::WIND_FILE, &r.str("wind_file")?)
            .map_err(ctx)?;
        for vref in [vr::INTENSITY, vr::LENGTH_SCALE] {
            m.set_real(vref, r.f64(var_name(vref))?).map_err(ctx)?;
        }
        m.set_string(vr::SPECTRUM, &r.str("spectrum")?)
            .map_err(ctx)?;
        m.set_integer(vr::SEED, r.u32("seed")? as i32)
            .map_err(ctx)?;
        for vref in [vr::F_MAX, vr::PERIOD] {
            m.set_real(vref, r.f64(var_name(vref))?).map_err(ctx)?;
        }
        Ok(m.params)
    }
}

impl Continuous for WindSource {
    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn new(resources: Option<PathBuf>) -> Self {
        let params = Params::default();
        let outputs = [params.u_mean, params.psi_mean, 0.0];
        WindSource {
            resources,
            params,
            prepared: None,
            start_time: 0.0,
            time: 0.0,
            initialized: false,
            outputs,
        }
    }

    fn get_real(&self, r: u32) -> Result<f64, ModelError> {
        let p = &self.params;
        Ok(match r {
            vr::U => self.outputs[0],
            vr::PSI => self.outputs[1],
            vr::U_FLUCT => self.outputs[2],
            vr::U_MEAN => p.u_mean,
            vr::PSI_MEAN => p.psi_mean,
            vr::U_START => p.u_start,
            vr::U_END => p.u_end,
            vr::T_RAMP_START => p.t_ramp_start,
            vr::T_RAMP_END => p.t_ramp_end,
            vr::INTENSITY => p.intensity,
            vr::LENGTH_SCALE => p.length_scale,
            vr::F_MAX => p.f_max,
            vr::PERIOD => p.period,
            _ => return Err(format!("no Real variable with value reference {r}").into()),
        })
    }

    fn set_real(&mut self, r: u32, v: f64) -> Result<(), ModelError> {
        let p = &mut self.params;
        let slot = match r {
            vr::U_MEAN => &mut p.u_mean,
            vr::PSI_MEAN => &mut p.psi_mean,
            vr::U_START => &mut p.u_start,
            vr::U_END => &mut p.u_end,
            vr::T_RAMP_START => &mut p.t_ramp_start,
            vr::T_RAMP_END => &mut p.t_ramp_end,
            vr::INTENSITY => &mut p.intensity,
            vr::LENGTH_SCALE => &mut p.length_scale,
            vr::F_MAX => &mut p.f_max,
            vr::PERIOD => &mut p.period,
            _ => return Err(format!("Real variable {r} ({}) cannot be set", var_name(r)).into()),
        };
        *slot = check_real(r, v)?;
        Ok(())
    }

    fn get_integer(&self, r: u32) -> Result<i32, ModelError> {
        match r {
            vr::SEED => Ok(self.params.seed),
            _ => Err(format!("no Integer variable with value reference {r}").into()),
        }
    }

    fn set_integer(&mut self, r: u32, v: i32) -> Result<(), ModelError> {
        match r {
            vr::SEED => {
                self.params.seed = v;
                Ok(())
            }
            _ => Err(format!("no Integer variable with value reference {r}").into()),
        }
    }

    fn get_string(&self, r: u32) -> Result<String, ModelError> {
        let p = &self.params;
        match r {
            vr::MODE => Ok(p.mode.name().into()),
            vr::STEPS => Ok(p.steps_text.clone()),
            vr::WIND_FILE => Ok(p.wind_file.clone()),
            vr::SPECTRUM => Ok(p.spectrum.name().into()),
            _ => Err(format!("no String variable with value reference {r}").into()),
        }
    }

    fn set_string(&mut self, r: u32, v: &str) -> Result<(), ModelError> {
        let p = &mut self.params;
        match r {
            vr::MODE => p.mode = Mode::parse(v).ok_or_else(|| one_of("mode", v, &Mode::NAMES))?,
            vr::SPECTRUM => {
                p.spectrum =
                    Spectrum::parse(v).ok_or_else(|| one_of("spectrum", v, &Spectrum::NAMES))?
            }
            vr::STEPS => {
                p.steps = parse_steps(v)
                    .map_err(|e| ModelError(format!("steps = '{v}' is invalid: {e}")))?;
                p.steps_text = v.to_owned();
            }
            vr::WIND_FILE => p.wind_file = v.to_owned(),
            _ => return Err(format!("no String variable with value reference {r}").into()),
        }
        Ok(())
    }

    fn setup_experiment(&mut self, _tolerance: Option<f64>, start_time: f64) {
        self.start_time = start_time;
        self.time = start_time;
    }

    fn update_outputs(&mut self) -> Result<(), ModelError> {
        if !self.initialized {
            self.prepare()?;
        }
        self.outputs = self.evaluate(self.time);
        Ok(())
    }

    fn exit_initialization(&mut self) -> Result<Vec<String>, ModelError> {
        let mut events: Vec<String> = self.prepare()?.into_iter().collect();
        self.time = self.start_time;
        self.initialized = true;
        self.outputs = self.evaluate(self.time);
        events.push(format!(
            "initialised in mode {} at t = {}",
            self.params.mode.name(),
            self.time
        ));
        Ok(events)
    }

    fn time(&self) -> f64 {
        self.time
    }

    // No continuous states: the outputs are a function of the time only.
    fn states(&self) -> Vec<f64> {
        Vec::new()
    }

    fn nominals(&self) -> Vec<f64> {
        Vec::new()
    }

    fn rtol(&self) -> f64 {
        1e-6
    }

    fn max_steps(&self) -> usize {
        1
    }

    fn derivatives_at(&self, _t: f64, _x: &[f64]) -> Option<Vec<f64>> {
        Some(Vec::new())
    }

    fn set_point(&mut self, t: f64, _x: &[f64], _advance_inputs: bool) {
        self.time = t;
        self.outputs = self.evaluate(t);
    }

    /// No states and no inputs: every seed names something that is not a known.
    fn directional_derivative(&self, seeds: &[(u32, f64)]) -> Result<Vec<(u32, f64)>, ModelError> {
        if let Some(&(known, _)) = seeds.first() {
            return Err(not_a_known(&INFO, known));
        }
        Ok([vr::U, vr::PSI, vr::U_FLUCT].map(|r| (r, 0.0)).to_vec())
    }

    fn serialize(&self) -> Vec<u8> {
        let mut w = ByteWriter::default();
        w.u32(Self::STATE_VERSION);
        Self::serialize_params(&mut w, &self.params);
        // The prepared source: its parameters (amplitudes and phases are re-derived from them)
        // and, for a table, the file's text.
        match &self.prepared {
            None => {
                w.bool(false);
            }
            Some((p, source)) => {
                w.bool(true);
                Self::serialize_params(&mut w, p);
                match source {
                    Source::Table(t) => t.write(w.bool(true)),
                    _ => {
                        w.bool(false);
                    }
                };
            }
        }
        w.f64(self.start_time).f64(self.time).bool(self.initialized);
        w.bytes
    }

    fn deserialize(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        let mut r = ByteReader::new(bytes);
        r.expect_version("model state version", Self::STATE_VERSION)?;
        let mut m = self.clone();
        m.params = Self::deserialize_params(&mut r)?;
        let prepared = if r.bool("source prepared")? {
            let p = Self::deserialize_params(&mut r)?;
            let table = if r.bool("table present")? {
                Some(Arc::new(DataFile::read(&mut r, WindSeries::parse)?))
            } else {
                None
            };
            Some((p, table))
        } else {
            None
        };
        m.start_time = r.f64("start time")?;
        m.time = r.f64("time")?;
        m.initialized = r.bool("initialized")?;
        r.finish()?;
        if !(m.start_time.is_finite() && m.time.is_finite()) {
            return Err("serialized state contains non-finite times".into());
        }
        // Re-derive the source from its parameters (deterministic: the same amplitudes and
        // phases), with the table from the stored text rather than the file.
        m.prepared = None;
        match prepared {
            None => {}
            Some((p, Some(t))) => {
                if p.mode != Mode::Table {
                    return Err("serialized state: a wind record outside table mode".into());
                }
                m.prepared = Some((p, Source::Table(t)));
            }
            Some((p, None)) => {
                if p.mode == Mode::Table {
                    return Err("serialized state: table mode without its wind record".into());
                }
                let current = std::mem::replace(&mut m.params, p);
                m.prepare()
                    .map_err(|e| ModelError(format!("serialized state: {e}")))?;
                m.params = current;
            }
        }
        m.outputs = m.evaluate(m.time);
        *self = m;
        Ok(())
    }
}

/// The wind source as an FMI model (co-simulation and Model Exchange).
pub type WindModel = CoSim<WindSource>;

#[cfg(test)]
mod tests;
