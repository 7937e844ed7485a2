//! The wind field along a line as an FMU model: at each of up to
//! [`icedsection_physics::wind::field::MAX_STATIONS`] stations the wind speed U_k(t), the
//! in-plane angle ψ_k and the along-wind fluctuation u_k(t), spatially coherent between the
//! stations, from [`icedsection_physics::wind::field`]. No states: its outputs follow the clock.
//! See docs/windfield.md.

pub mod variables;

use std::path::PathBuf;
use std::sync::Arc;

use icedsection_fmi::bytes::{ByteReader, ByteWriter};
use icedsection_fmi::{Clock, CoSim, Continuous, ModelError};
use icedsection_physics::wind::field::{per_station, FieldParams, FieldSynthesis, MAX_STATIONS};
use icedsection_physics::wind::spectrum::Spectrum;

/// Every parameter, as set (each validated when set; the rules across them at initialisation).
#[derive(Debug, Clone, PartialEq)]
pub struct Params {
    positions_text: String,
    positions: Vec<f64>,
    heights_text: String,
    /// One value for every station, or one per station.
    heights: Vec<f64>,
    offsets_text: String,
    /// [deg]: none, one for every station, or one per station.
    offsets: Vec<f64>,
    u_mean: f64,
    psi_mean: f64,
    z_ref: f64,
    alpha: f64,
    intensity: f64,
    length_scale: f64,
    spectrum: Spectrum,
    decay: f64,
    seed: i32,
    f_max: f64,
    period: f64,
}

impl Params {
    /// The physics' parameters and each station's angle ψ_k [rad], after the rules across the
    /// parameters (list lengths).
    fn field(&self) -> Result<(FieldParams, Vec<f64>), String> {
        let n = self.positions.len();
        let heights = per_station("heights", &self.heights_text, &self.heights, n)?;
        let offsets = if self.offsets.is_empty() {
            vec![0.0; n]
        } else {
            per_station("psi_offsets", &self.offsets_text, &self.offsets, n)?
        };
        let psi = offsets
            .iter()
            .map(|d| self.psi_mean + d.to_radians())
            .collect();
        let p = FieldParams {
            positions: self.positions.clone(),
            heights,
            reference_height: self.z_ref,
            profile_exponent: self.alpha,
            u_mean: self.u_mean,
            intensity: self.intensity,
            length_scale: self.length_scale,
            spectrum: self.spectrum,
            // The i32 seed's bit pattern, as the wind source's.
            seed: self.seed as u32 as u64,
            f_max: self.f_max,
            period: self.period,
            decay: self.decay,
        };
        Ok((p, psi))
    }
}

/// What exitInitializationMode derived from the parameters: the synthesis, each station's mean
/// speed and angle.
#[derive(Debug, Clone, PartialEq)]
struct Prepared {
    field: Arc<FieldSynthesis>,
    means: Vec<f64>,
    psi: Vec<f64>,
}

#[derive(Debug, Clone)]
pub struct WindField {
    params: Params,
    /// The parameters the field was prepared for, and the field.
    prepared: Option<(Params, Prepared)>,
    clock: Clock,
    /// (U_k, psi_k, u_fluct_k) of every station at the clock's time; 0 past the stations.
    outputs: [[f64; 3]; MAX_STATIONS],
    /// The time `outputs` were evaluated at, once initialised (the parameters are fixed then,
    /// so the outputs at the same time are the same: a step evaluates the field once).
    evaluated_at: Option<f64>,
}

impl WindField {
    /// Checks the rules across the parameters and synthesises the field, unless already done
    /// for the same parameters; returns the event to log.
    fn prepare(&mut self) -> Result<Option<String>, ModelError> {
        if matches!(&self.prepared, Some((p, _)) if *p == self.params) {
            return Ok(None);
        }
        let (fp, psi) = self.params.field().map_err(ModelError)?;
        let field = FieldSynthesis::new(&fp).map_err(ModelError)?;
        let n = fp.stations();
        let means: Vec<f64> = (0..n).map(|k| fp.mean_speed(k)).collect();
        let list = |v: &[f64]| {
            v.iter()
                .map(|x| format!("{x}"))
                .collect::<Vec<_>>()
                .join(", ")
        };
        let event = format!(
            "wind field synthesised: {n} stations at s = {} m, mean speeds {} m/s; {} spectrum, \
             I_u = {}, L = {} m, coherence_decay = {}, seed = {}, {} frequencies up to {} Hz, \
             period {} s; variance of station 1 {:.6} m2/s2 (sigma_u^2 = {:.6})",
            list(&fp.positions),
            list(&means),
            fp.spectrum.name(),
            fp.intensity,
            fp.length_scale,
            fp.decay,
            self.params.seed,
            field.components,
            field.components as f64 / fp.period,
            fp.period,
            field.variance(0),
            fp.sigma2()
        );
        self.prepared = Some((
            self.params.clone(),
            Prepared {
                field: Arc::new(field),
                means,
                psi,
            },
        ));
        Ok(Some(event))
    }

    /// The outputs at time t, and the time they are for once initialised.
    fn set_outputs(&mut self, t: f64) {
        self.outputs = self.evaluate(t);
        self.evaluated_at = self.clock.initialized.then_some(t);
    }

    /// The outputs at time t from the prepared field (0 where there is no station, and
    /// everywhere before a field is prepared).
    fn evaluate(&self, t: f64) -> [[f64; 3]; MAX_STATIONS] {
        let mut out = [[0.0; 3]; MAX_STATIONS];
        let Some((_, p)) = &self.prepared else {
            return out;
        };
        let mut u = [0.0; MAX_STATIONS];
        p.field.eval_into(t, &mut u);
        for k in 0..p.means.len() {
            out[k] = [(p.means[k] + u[k]).max(0.0), p.psi[k], u[k]];
        }
        out
    }
}

impl Continuous for WindField {
    fn new(_resources: Option<PathBuf>) -> Self {
        WindField {
            params: Params {
                positions_text: String::new(),
                positions: Vec::new(),
                heights_text: String::new(),
                heights: Vec::new(),
                offsets_text: String::new(),
                offsets: Vec::new(),
                u_mean: 0.0,
                psi_mean: 0.0,
                z_ref: 0.0,
                alpha: 0.0,
                intensity: 0.0,
                length_scale: 0.0,
                spectrum: Spectrum::Kaimal,
                decay: 0.0,
                seed: 0,
                f_max: 0.0,
                period: 0.0,
            },
            prepared: None,
            clock: Clock::default(),
            outputs: [[0.0; 3]; MAX_STATIONS],
            evaluated_at: None,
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
        } else if self.evaluated_at == Some(self.clock.time) {
            return Ok(());
        }
        self.set_outputs(self.clock.time);
        Ok(())
    }

    fn exit_initialization(&mut self) -> Result<Vec<String>, ModelError> {
        let mut events: Vec<String> = self.prepare()?.into_iter().collect();
        self.clock.time = self.clock.start_time;
        self.clock.initialized = true;
        self.set_outputs(self.clock.time);
        events.push(format!(
            "initialised with {} stations at t = {}",
            self.params.positions.len(),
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
        self.set_outputs(t);
    }

    /// No states and no inputs: every known is refused by the table, every output's derivative
    /// is 0.
    fn direction(&self) {}

    fn tangent(&self, _d: &()) -> Result<(), ModelError> {
        Ok(())
    }

    /// The outputs are the wind at time t: explicit functions of time.
    const EXPLICIT_TIME: bool = true;

    const STATE_VERSION: u32 = 1;

    /// Whether a field was prepared for the current parameters (the field itself is
    /// re-derived from them; one prepared for parameters changed since is stale and is not
    /// kept).
    fn save(&self, w: &mut ByteWriter) {
        w.bool(matches!(&self.prepared, Some((p, _)) if *p == self.params));
    }

    fn restore(&mut self, r: &mut ByteReader) -> Result<(), ModelError> {
        self.prepared = None;
        if r.bool("field prepared")? {
            // Deterministic: the same amplitudes and phases from the same parameters.
            self.prepare()
                .map_err(|e| ModelError(format!("serialized state: {e}")))?;
        }
        self.set_outputs(self.clock.time);
        Ok(())
    }
}

/// The wind field as an FMI model (co-simulation and Model Exchange).
pub type WindFieldModel = CoSim<WindField>;

#[cfg(test)]
mod tests;
