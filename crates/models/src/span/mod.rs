//! The cable span as an FMU model: the wind and both ends' motion as inputs on top of
//! [`icedsection_physics::span`], as one continuous view: Model Exchange with exact directional
//! derivatives, and co-simulation by [`CoSim`]'s Dormand–Prince step.
//!
//! The model declares the largest state vector, 60 states: the amplitudes a_in, a_out, a_tw of
//! 10 modes per family, then their momenta. Only the modes its parameters use (n_in, n_out,
//! n_twist; no twist states for a quasi-static twist) are active; the others stay 0 with
//! ẋ = 0, and the co-simulation step integrates the active ones alone.

pub mod variables;

use std::path::PathBuf;
use std::sync::Arc;

use icedsection_fmi::bytes::{ByteReader, ByteWriter};
use icedsection_fmi::hold::FirstOrderHold;
use icedsection_fmi::{Clock, CoSim, Continuous, ModelError};
use icedsection_physics::span::{
    Direction, EndMotion, EndWork, SpanAero, SpanParams, SpanSystem, IN_PLANE, MAX_MODES,
    MAX_WIND_STATIONS, OUT_OF_PLANE, TWIST,
};
use icedsection_physics::{check_wind, SectionParams, Wind};

use crate::quasi_steady::{CoefficientTable, QuasiSteady};

/// Declared states: amplitudes, then momenta, each 3 families of MAX_MODES.
pub const DECLARED_STATES: usize = 6 * MAX_MODES;

/// Outputs computed from the current state and inputs.
#[derive(Debug, Clone, Default, PartialEq)]
struct Outputs {
    stations: [[f64; 3]; 3],
    tension_increment: f64,
    energy: f64,
    end_force: [[f64; 3]; 2],
    /// Twist amplitudes (states, or the quasi-static balance).
    twist: [f64; MAX_MODES],
    /// The `der(·)` values over the declared states, evaluated when first read (co-simulation
    /// does not need them).
    derivative: std::cell::OnceCell<Option<Vec<f64>>>,
}

#[derive(Debug, Clone)]
pub struct Span {
    resources: Option<PathBuf>,
    params: SpanParams,
    /// Output stations as fractions of the chord.
    stations: [f64; 3],
    /// Initial amplitude of the first mode of each family.
    initial: [f64; 3],
    wind: Wind,
    /// Wind speed stations along the chord (`wind_stations`, 0: U with the profile) and the
    /// speeds U_w_i there (docs/span.md, "Wind along the span").
    wind_stations: usize,
    station_speeds: [f64; MAX_WIND_STATIONS],
    /// End displacements (X, Y, Z of A, then of B) held with their velocities over a step.
    ends: FirstOrderHold<6>,
    /// End accelerations (X, Y, Z of A, then of B), held constant: used by the end forces only.
    end_accelerations: [f64; 6],
    table: CoefficientTable,
    /// The precomputed equations for `params` (rebuilt when they change before initialisation).
    system: Option<Arc<SpanSystem>>,
    clock: Clock,
    /// (q, p) of the active modes ([`SpanSystem`]'s state): amplitudes and generalised momenta.
    state: Vec<f64>,
    outputs: Outputs,
    last_pass: std::cell::RefCell<LastPass>,
}

const WIND_KNOWNS: usize = 3 + MAX_WIND_STATIONS;

/// The last right-hand side's knowns and what its pass of the loads gave. A step's outputs are
/// evaluated where its last stage was (Dormand–Prince's first-same-as-last point, at the same
/// end motion, wind and state to the bit), so they take that pass instead of a second one.
#[derive(Debug, Clone, Default)]
struct LastPass {
    system: Option<Arc<SpanSystem>>,
    ends: EndMotion,
    /// U, ψ, ϕ and the station speeds ([`Span::wind_knowns`]).
    wind: [f64; WIND_KNOWNS],
    state: Vec<f64>,
    derivative: Vec<f64>,
    work: Option<EndWork>,
}

impl LastPass {
    /// The derivative and work of the last pass if it was at exactly these knowns.
    fn at(
        &self,
        system: &Arc<SpanSystem>,
        ends: &EndMotion,
        wind: &[f64; WIND_KNOWNS],
        state: &[f64],
    ) -> Option<(&[f64], &EndWork)> {
        let same = |a: &[f64], b: &[f64]| {
            a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
        };
        let motion = |e: &EndMotion| -> [f64; 12] {
            let [a, b] = e.displacement;
            let [va, vb] = e.velocity;
            [a, b, va, vb].concat().try_into().unwrap()
        };
        let hit = self.system.as_ref().is_some_and(|s| Arc::ptr_eq(s, system))
            && same(&motion(&self.ends), &motion(ends))
            && same(&self.wind, wind)
            && same(&self.state, state);
        hit.then_some(())
            .and_then(|_| self.work.as_ref().map(|w| (&self.derivative[..], w)))
    }
}

/// A direction of the knowns: the wind, the end motion and the 60 declared states.
#[derive(Debug, Clone)]
pub struct SpanDirection {
    wind: [f64; 3],
    stations: [f64; MAX_WIND_STATIONS],
    ends: EndMotion,
    state: Vec<f64>,
}

/// The derivative of every output and state derivative along a [`SpanDirection`].
#[derive(Debug, Clone)]
pub struct SpanTangent {
    stations: [[f64; 3]; 3],
    tension_increment: f64,
    energy: f64,
    end_force: [[f64; 3]; 2],
    /// q_in, q_out, q_tw, 10 each.
    amplitudes: [f64; 3 * MAX_MODES],
    /// Over the declared states.
    derivatives: Vec<f64>,
}

/// The ends' motion `dt` after the current time (X, Y, Z of A, then of B, held to first order;
/// the accelerations as set).
fn end_motion(hold: &FirstOrderHold<6>, accelerations: &[f64; 6], dt: f64) -> EndMotion {
    let ends = |v: [f64; 6]| [[v[0], v[1], v[2]], [v[3], v[4], v[5]]];
    EndMotion {
        displacement: ends(hold.at(dt)),
        velocity: ends(hold.rate),
        acceleration: ends(*accelerations),
    }
}

/// The cable span as an FMU model: co-simulation and Model Exchange from one continuous view.
pub type SpanModel = CoSim<Span>;

/// Declared index (in the 60 states) of each state of the physics' compact (q, p) for these
/// parameters: the active states, in the physics' order.
fn active_indices(p: &SpanParams) -> Vec<usize> {
    // (Before initialisation the counts are not validated yet: at most MAX_MODES are declared.)
    let [n_in, n_out, n_tw] = p.modes.map(|n| n.min(MAX_MODES));
    let n_tw = if p.quasi_static_twist { 0 } else { n_tw };
    let q: Vec<usize> = (0..n_in)
        .chain((0..n_out).map(|k| MAX_MODES + k))
        .chain((0..n_tw).map(|k| 2 * MAX_MODES + k))
        .collect();
    let p = q.iter().map(|i| 3 * MAX_MODES + i);
    q.iter().copied().chain(p).collect()
}

impl Span {
    fn end_motion(&self, dt: f64) -> EndMotion {
        end_motion(&self.ends, &self.end_accelerations, dt)
    }

    /// Absolute tolerances: 1e-3 rtol D for the translations, 1e-3 rtol rad for the twist, and
    /// those times the modal mass and the highest frequency for the momenta.
    fn atol(&self, system: &SpanSystem) -> Vec<f64> {
        let a = 1e-3 * self.clock.rtol();
        let d = self.params.section.diameter;
        let w_max = system.frequencies.iter().fold(0.0f64, |m, w| m.max(*w));
        let twist0 = system.offsets()[TWIST];
        let q: Vec<f64> = (0..system.n)
            .map(|k| if k < twist0 { a * d } else { a })
            .collect();
        let p = (0..system.n).map(|k| q[k] * system.mass()[(k, k)] * w_max);
        q.iter().copied().chain(p).collect()
    }

    /// The coefficient table `table` and the wind the loads see ([`SpanAero`]).
    fn aero<'a>(&'a self, table: &'a icedsection_physics::AeroTable) -> SpanAero<'a> {
        (
            table,
            &self.wind,
            &self.station_speeds[..self.wind_stations],
        )
    }

    /// What the loads take of the wind, as numbers: U, ψ, ϕ and the station speeds in use (the
    /// others 0).
    fn wind_knowns(&self) -> [f64; WIND_KNOWNS] {
        let mut k = [0.0; WIND_KNOWNS];
        k[..3].copy_from_slice(&[self.wind.speed, self.wind.psi, self.wind.phi]);
        k[3..3 + self.wind_stations].copy_from_slice(&self.station_speeds[..self.wind_stations]);
        k
    }

    /// The span's parameters as set.
    pub fn params(&self) -> &SpanParams {
        &self.params
    }

    /// The parameters the state was built with (those of the equations once built).
    fn state_params(&self) -> &SpanParams {
        self.system.as_ref().map_or(&self.params, |s| &s.params)
    }

    /// A vector over the active states spread over the declared ones (0 elsewhere).
    fn scatter(&self, active: &[f64]) -> Vec<f64> {
        let mut x = vec![0.0; DECLARED_STATES];
        let indices = self.active_states();
        if indices.len() == active.len() {
            for (&i, v) in indices.iter().zip(active) {
                x[i] = *v;
            }
        }
        x
    }

    fn gather(&self, x: &[f64]) -> Vec<f64> {
        self.active_states().iter().map(|&i| x[i]).collect()
    }

    /// The 60 declared states.
    fn states_declared(&self) -> Vec<f64> {
        self.scatter(&self.state)
    }

    /// der(·) of declared state `i` (NaN when the derivatives cannot be evaluated here).
    fn derivative_declared(&self, i: usize) -> f64 {
        let t = self.clock.time;
        self.outputs
            .derivative
            .get_or_init(|| self.derivatives_at(t, &self.states_declared()))
            .as_ref()
            .map_or(f64::NAN, |d| d[i])
    }

    /// Builds the equations if the parameters changed (validating them).
    fn ensure_system(&mut self) -> Result<Arc<SpanSystem>, ModelError> {
        if let Some(s) = &self.system {
            if s.params == self.params {
                return Ok(s.clone());
            }
        }
        let s = Arc::new(SpanSystem::new(self.params).map_err(|e| ModelError(e.0))?);
        self.system = Some(s.clone());
        Ok(s)
    }

    /// The state at rest in the reference configuration with the initial amplitudes.
    fn initial_state(&self, system: &SpanSystem) -> (Vec<f64>, Vec<String>) {
        let mut q = vec![0.0; system.n];
        let mut events = Vec::new();
        let offsets = system.offsets();
        for family in [IN_PLANE, OUT_OF_PLANE, TWIST] {
            let v = self.initial[family];
            let name = ["q_in1_0", "q_out1_0", "q_tw1_0"][family];
            if family == TWIST && self.params.quasi_static_twist {
                if v != 0.0 {
                    events.push(format!(
                        "{name} = {v} ignored: the twist is quasi-static (no twist state)"
                    ));
                }
            } else if self.params.modes[family] > 0 {
                q[offsets[family]] = v;
            } else if v != 0.0 {
                events.push(format!("{name} = {v} ignored: that family has no mode"));
            }
        }
        let state = system.state_from(&self.end_motion(0.0), &q, &vec![0.0; system.n]);
        (state, events)
    }

    fn compute_outputs(&mut self) -> Result<(), ModelError> {
        let system = self.system.as_ref().ok_or("span equations not built")?;
        let ends = self.end_motion(0.0);
        let table = self.table.data()?;
        let last = self.last_pass.borrow();
        let st = match last.at(system, &ends, &self.wind_knowns(), &self.state) {
            Some((derivative, work)) => system.evaluate_from(&ends, &self.state, derivative, work),
            None => system
                .evaluate(Some(self.aero(table)), &ends, &self.state)
                .ok_or("quasi-static twist: no torque balance found (torsional divergence)")?,
        };
        drop(last);
        let mut stations = [[0.0; 3]; 3];
        for (out, &xi) in stations.iter_mut().zip(&self.stations) {
            *out = system.displacement_at(&ends, &self.state, &st.twist, xi);
        }
        let mut twist = [0.0; MAX_MODES];
        for (t, v) in twist.iter_mut().zip(st.twist.iter()) {
            *t = *v;
        }
        self.outputs = Outputs {
            stations,
            tension_increment: st.tension_increment,
            energy: st.energy,
            end_force: st.end_force,
            twist,
            derivative: Default::default(),
        };
        Ok(())
    }

    /// Modal amplitude k of a family (0 when that mode is not modelled). The mode count is the
    /// one the state was built with: a count set since (before initialisation, or in the Error
    /// state, where the state is read as it is) has no amplitude in the state yet.
    fn amplitude(&self, family: usize, k: usize) -> f64 {
        match &self.system {
            Some(_) if family == TWIST => self.outputs.twist[k],
            Some(s) if k < s.params.modes[family] && self.state.len() == s.state_len() => {
                self.state[s.offsets()[family] + k]
            }
            _ => 0.0,
        }
    }
}

impl QuasiSteady for Span {
    fn wind(&self) -> &Wind {
        &self.wind
    }
    fn wind_mut(&mut self) -> &mut Wind {
        &mut self.wind
    }
    fn section(&self) -> &SectionParams {
        &self.params.section
    }
    fn section_mut(&mut self) -> &mut SectionParams {
        &mut self.params.section
    }
    fn table(&self) -> &CoefficientTable {
        &self.table
    }
    fn table_mut(&mut self) -> &mut CoefficientTable {
        &mut self.table
    }
    fn wind_direction(d: &mut SpanDirection) -> &mut [f64; 3] {
        &mut d.wind
    }
}

impl Continuous for Span {
    fn new(resources: Option<PathBuf>) -> Self {
        Self {
            resources,
            params: SpanParams::default(),
            stations: [0.0; 3],
            initial: [0.0; 3],
            wind: Wind {
                speed: 0.0,
                psi: 0.0,
                phi: 0.0,
            },
            wind_stations: 0,
            station_speeds: [0.0; MAX_WIND_STATIONS],
            ends: FirstOrderHold::default(),
            end_accelerations: [0.0; 6],
            table: CoefficientTable::default(),
            system: None,
            clock: Clock::default(),
            state: Vec::new(),
            outputs: Outputs::default(),
            last_pass: Default::default(),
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
            check_wind(self.params.section.load_formulation, &self.wind)?;
            self.table.ensure(self.resources.as_deref())?;
            let system = self.ensure_system()?;
            self.state = self.initial_state(&system).0;
        }
        self.compute_outputs()
    }

    fn exit_initialization(&mut self) -> Result<Vec<String>, ModelError> {
        check_wind(self.params.section.load_formulation, &self.wind)?;
        let mut events: Vec<String> = self
            .table
            .ensure(self.resources.as_deref())?
            .into_iter()
            .collect();
        let system = self.ensure_system()?;
        let (state, more) = self.initial_state(&system);
        events.extend(more);
        self.state = state;
        self.clock.time = self.clock.start_time;
        self.clock.initialized = true;
        self.compute_outputs()?;
        let f: Vec<String> = system
            .frequencies
            .iter()
            .take(6)
            .map(|w| format!("{:.4}", w / std::f64::consts::TAU))
            .collect();
        events.push(format!(
            "{}: T = {:.1} N, lambda^2 = {:.3}, {} modes, lowest frequencies [Hz] {}",
            self.clock.describe(),
            system.tension,
            system.lambda2,
            system.n,
            f.join(", ")
        ));
        Ok(events)
    }

    fn states(&self) -> Vec<f64> {
        self.states_declared()
    }

    /// 1 D for the translation amplitudes, 1 rad for the twist, those times the modal mass and
    /// the highest frequency for the momenta; 1 for the inactive states.
    fn nominals(&self) -> Vec<f64> {
        let mut x = vec![1.0; DECLARED_STATES];
        if let Some(system) = &self.system {
            let a = 1e-3 * self.clock.rtol();
            for (&i, atol) in self.active_states().iter().zip(self.atol(system)) {
                x[i] = atol / a;
            }
        }
        x
    }

    fn active_states(&self) -> Vec<usize> {
        active_indices(self.state_params())
    }

    /// Exactly the span solver's absolute tolerances ([`Span::atol`]).
    fn absolute_tolerances(&self) -> Vec<f64> {
        match &self.system {
            Some(system) => self.atol(system),
            None => vec![1e-3 * self.clock.rtol(); self.active_states().len()],
        }
    }

    /// The end motion is extrapolated with its velocities from the current time (the inputs as
    /// set at `t = time`).
    fn derivatives_at(&self, t: f64, x: &[f64]) -> Option<Vec<f64>> {
        Some(self.scatter(&self.active_derivatives_at(t, &self.gather(x))?))
    }

    /// The span's equations are those of its active states: no spreading to the declared ones.
    fn active_derivatives_at(&self, t: f64, xa: &[f64]) -> Option<Vec<f64>> {
        let system = self.system.as_ref()?;
        let table = self.table.data().ok()?;
        let ends = self.end_motion(t - self.clock.time);
        let (d, work) = system.derivative_and_work(Some(self.aero(table)), [0.0; 3], &ends, xa)?;
        let mut last = self.last_pass.borrow_mut();
        last.system = Some(system.clone());
        (last.ends, last.wind) = (ends, self.wind_knowns());
        last.state.clear();
        last.state.extend_from_slice(xa);
        last.derivative.clear();
        last.derivative.extend_from_slice(&d);
        last.work = Some(work);
        Some(d)
    }

    fn set_point(&mut self, t: f64, x: &[f64], advance_inputs: bool) {
        if advance_inputs {
            self.ends.advance(t - self.clock.time);
        }
        self.clock.time = t;
        self.state = self.gather(x);
        self.outputs.derivative = Default::default();
    }

    fn direction(&self) -> SpanDirection {
        SpanDirection {
            wind: [0.0; 3],
            stations: [0.0; MAX_WIND_STATIONS],
            ends: EndMotion::default(),
            state: vec![0.0; DECLARED_STATES],
        }
    }

    fn tangent(&self, d: &SpanDirection) -> Result<SpanTangent, ModelError> {
        let system = self
            .system
            .as_ref()
            .ok_or("directional derivatives need the span's equations (initialise first)")?;
        let table = self.table.data()?;
        let d_state = self.gather(&d.state);
        let direction = Direction {
            wind: d.wind,
            stations: d.stations,
            ends: d.ends,
            state: &d_state,
        };
        let t = system
            .tangent(
                self.aero(table),
                &self.end_motion(0.0),
                &self.state,
                &direction,
            )
            .map_err(|e| ModelError(format!("directional derivative: {e}")))?;
        // Stations are linear in (end motion, amplitudes, twist).
        let mut stations = [[0.0; 3]; 3];
        for (out, &xi) in stations.iter_mut().zip(&self.stations) {
            *out = system.displacement_at(&d.ends, &d_state, &t.twist, xi);
        }
        let d_x = self.scatter(&d_state);
        let amplitudes = std::array::from_fn(|i| {
            let (family, k) = (i / MAX_MODES, i % MAX_MODES);
            match family {
                TWIST => t.twist.get(k).copied().unwrap_or(0.0),
                _ => d_x[i],
            }
        });
        Ok(SpanTangent {
            stations,
            tension_increment: t.tension_increment,
            energy: t.energy,
            end_force: t.end_force,
            amplitudes,
            derivatives: self.scatter(&t.derivative),
        })
    }

    /// 4: the variables' values written by the table.
    const STATE_VERSION: u32 = 4;

    fn save(&self, w: &mut ByteWriter) {
        w.f64(self.ends.age);
        self.table.write(w);
        w.u32(self.state.len() as u32);
        for v in &self.state {
            w.f64(*v);
        }
    }

    fn restore(&mut self, r: &mut ByteReader) -> Result<(), ModelError> {
        self.ends.age = r.f64("end motion age")?;
        self.table.read(r)?;
        let len = r.u32("state length")? as usize;
        self.state = (0..len).map(|_| r.f64("state")).collect::<Result<_, _>>()?;
        if !self.clock.initialized {
            // Before initialisation the state is derived from the parameters (recomputed when
            // read), and they may still be ones initialisation refuses.
            return Ok(());
        }
        self.params
            .validate()
            .map_err(|e| format!("serialized state: {e}"))?;
        if !self.table.is_loaded() {
            return Err("serialized state of an initialised model has no coefficient table".into());
        }
        if !(self.ends.age.is_finite() && self.state.iter().all(|v| v.is_finite())) {
            return Err("serialized state contains non-finite values".into());
        }
        let system = self.ensure_system()?;
        if self.state.len() != system.state_len() {
            return Err(format!(
                "serialized state has {} values, the span's parameters need {}",
                self.state.len(),
                system.state_len()
            )
            .into());
        }
        self.compute_outputs()
    }
}

#[cfg(test)]
mod tests {
    use super::variables::vr;
    use super::*;
    use icedsection_fmi::testing::{
        assert_corrupt_state_is_rejected, assert_round_trip_continues_identically,
    };

    fn resources() -> PathBuf {
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fmu/resources")
    }

    fn initialised() -> SpanModel {
        let mut m = SpanModel::new(Some(resources()));
        m.set_real(vr::Q_IN1_0, 0.2).unwrap();
        m.set_real(vr::PSI, 0.6).unwrap();
        m.set_integer(vr::N_IN, 2).unwrap();
        m.exit_initialization().unwrap();
        m
    }

    #[test]
    fn a_steps_outputs_take_its_last_stages_pass_of_the_loads() {
        // After a step the outputs' knowns are the last right-hand side's to the bit (held end
        // motion moving, wind stations on), so update_outputs makes no second pass; an input set
        // since is a miss, and the outputs are then those of a fresh evaluation.
        let mut m = initialised();
        m.set_integer(vr::WIND_STATIONS, 3).unwrap();
        m.set_real(vr::VZ_B, 0.01).unwrap();
        for k in 0..3 {
            m.do_step(0.01 * k as f64, 0.01).unwrap();
        }
        // Whether the outputs' knowns now are those of the last right-hand side.
        let hit = |s: &Span| {
            let system = s.system.as_ref().unwrap();
            let ends = s.end_motion(0.0);
            let last = s.last_pass.borrow();
            last.at(system, &ends, &s.wind_knowns(), &s.state).is_some()
        };
        let span = m.inner();
        assert!(hit(span));
        let system = span.system.as_ref().unwrap();
        let table = span.table.data().unwrap();
        let fresh = system
            .evaluate(Some(span.aero(table)), &span.end_motion(0.0), &span.state)
            .unwrap();
        assert_eq!(span.outputs.end_force, fresh.end_force);
        assert_eq!(span.outputs.energy, fresh.energy);
        m.set_real(vr::U_W + 1, 12.0).unwrap();
        assert!(!hit(m.inner()));
    }

    #[test]
    fn serialize_round_trip_restores_everything_and_continues_identically() {
        let mut a = initialised();
        a.set_real(vr::VZ_B, 0.01).unwrap();
        a.do_step(0.0, 0.37).unwrap();
        assert_round_trip_continues_identically(a, 0.37, 1.0);
    }

    #[test]
    fn corrupt_state_is_rejected_and_model_unchanged() {
        let mut b = initialised();
        b.set_real(vr::U, 3.0).unwrap();
        assert_corrupt_state_is_rejected(&initialised(), b);
    }

    #[test]
    fn invalid_values_are_rejected_with_the_variable_name() {
        let mut m = SpanModel::new(Some(resources()));
        let e = m.set_real(vr::EA, -1.0).unwrap_err();
        assert!(e.0.starts_with("EA = -1"), "{e}");
        assert_eq!(m.get_real(vr::EA).unwrap(), 2.9e7);
        let e = m.set_integer(vr::N_OUT, 11).unwrap_err();
        assert!(e.0.starts_with("n_out = 11"), "{e}");
        let e = m.set_real(vr::S_2, 1.5).unwrap_err();
        assert!(e.0.starts_with("s_2 = 1.5"), "{e}");
        // Cross-checks at initialisation name the variable too.
        m.set_real(vr::SAG, 40.0).unwrap();
        let e = m.exit_initialization().unwrap_err();
        assert!(e.0.starts_with("sag = 40"), "{e}");
        m.set_real(vr::SAG, 0.0).unwrap();
        for r in [vr::N_IN, vr::N_OUT, vr::N_TWIST] {
            m.set_integer(r, 0).unwrap();
        }
        let e = m.exit_initialization().unwrap_err();
        assert!(e.0.contains("at least one mode"), "{e}");
    }

    #[test]
    fn unmodelled_modes_read_zero_and_a_lone_initial_amplitude_is_reported() {
        let mut m = SpanModel::new(Some(resources()));
        m.set_integer(vr::N_OUT, 0).unwrap();
        m.set_real(vr::Q_OUT1_0, 0.1).unwrap();
        let events = m.exit_initialization().unwrap();
        assert!(events.iter().any(|e| e.contains("q_out1_0 = 0.1 ignored")));
        assert_eq!(m.get_real(vr::Q_OUT).unwrap(), 0.0);
        assert_eq!(m.get_real(vr::Q_IN + 3).unwrap(), 0.0);
    }

    #[test]
    fn quasi_static_twist_is_an_output_not_a_state() {
        let mut m = SpanModel::new(Some(resources()));
        m.set_boolean(vr::TWIST_QUASI_STATIC, true).unwrap();
        m.set_integer(vr::N_TWIST, 3).unwrap();
        m.set_real(vr::Q_TW1_0, 0.1).unwrap();
        m.set_real(vr::THETA_REF, -0.66).unwrap();
        m.set_real(vr::U, 12.0).unwrap();
        let events = m.exit_initialization().unwrap();
        assert!(
            events.iter().any(|e| e.contains("q_tw1_0 = 0.1 ignored")),
            "{events:?}"
        );
        assert_eq!(
            m.inner().state.len(),
            16,
            "5 in-plane + 3 out-of-plane modes (the defaults), no twist state"
        );
        // The bundled table's moment twists the section in the wind at once.
        let twist = m.get_real(vr::Q_TW).unwrap();
        assert!(twist.abs() > 1e-6, "{twist}");
        m.do_step(0.0, 0.5).unwrap();
        assert_eq!(
            m.get_real(vr::STATION + 5).unwrap(),
            m.inner().outputs.stations[1][2]
        );
        let bytes = m.serialize();
        let mut b = SpanModel::new(None);
        b.deserialize(&bytes).unwrap();
        assert!(b.inner().params.quasi_static_twist);
        assert_eq!(b.get_real(vr::Q_TW).unwrap(), m.get_real(vr::Q_TW).unwrap());
    }

    /// The station speeds U_w_i are knowns of the directional derivatives (their seeds reach
    /// the physics' tangent): central differences of the outputs over fresh instances, whose
    /// initial state does not depend on the wind; without stations their columns are zero.
    #[test]
    fn station_speeds_are_knowns_of_the_directional_derivatives() {
        let make = |stations: i32, speeds: [f64; 3]| {
            let mut m = SpanModel::new(Some(resources()));
            m.set_integer(vr::WIND_STATIONS, stations).unwrap();
            for (i, u) in speeds.iter().enumerate() {
                m.set_real(vr::U_W + i as u32, *u).unwrap();
            }
            m.set_real(vr::Q_IN1_0, 0.05).unwrap();
            m.set_real(vr::L_E, 0.004).unwrap();
            m.set_real(vr::PSI, 0.4).unwrap();
            m.exit_initialization().unwrap();
            m
        };
        let speeds = [10.0, 12.0, 15.0];
        let unknowns = [
            vr::F_A + 1,
            vr::F_B + 1,
            vr::ENERGY,
            vr::DER_P_IN + 10,
            vr::Q_TW,
        ];
        let m = make(3, speeds);
        for k in 0..3 {
            let exact = m
                .directional_derivative(&[(vr::U_W + k as u32, 1.0)], &unknowns)
                .unwrap();
            let eps = 1e-5;
            let at = |e: f64| {
                let mut v = speeds;
                v[k] += e;
                let m = make(3, v);
                unknowns.map(|u| m.get_real(u).unwrap())
            };
            let (p, q) = (at(eps), at(-eps));
            for i in 0..unknowns.len() {
                let fd = (p[i] - q[i]) / (2.0 * eps);
                assert!(
                    (exact[i] - fd).abs() <= 1e-6 * (1.0 + fd.abs()),
                    "U_w_{}: unknown {}: {} vs {fd}",
                    k + 1,
                    unknowns[i],
                    exact[i]
                );
            }
            assert!(exact[0].abs() > 1e-3, "the station moves F_A_Y: {exact:?}");
        }
        let uniform = make(0, speeds);
        let d = uniform
            .directional_derivative(&[(vr::U_W + 1, 1.0)], &unknowns)
            .unwrap();
        assert!(d.iter().all(|v| *v == 0.0), "{d:?}");
        let mut n = SpanModel::new(Some(resources()));
        let e = n.set_integer(vr::WIND_STATIONS, 1).unwrap_err();
        assert!(e.0.starts_with("wind_stations = 1"), "{e}");
    }

    /// Issue 13, defect 2 in the span (same `aero_loads`): the seed formulation refuses ϕ = 0,
    /// the Macdonald & Larose one runs it.
    #[test]
    fn wind_along_the_cable_needs_the_macdonald_larose_formulation() {
        let mut m = SpanModel::new(Some(resources()));
        m.set_real(vr::PHI, 0.0).unwrap();
        let e = m.exit_initialization().unwrap_err();
        assert!(
            e.0.starts_with("phi = 0") && e.0.contains("load_formulation"),
            "{e}"
        );
        m.set_integer(vr::LOAD_FORMULATION, 1).unwrap();
        m.exit_initialization().unwrap();
        m.do_step(0.0, 0.02).unwrap();
        let mut n = initialised();
        assert!(n.set_real(vr::PHI, 1e-6).is_err());
    }
}
