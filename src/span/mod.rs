//! The cable span as an FMI model: parameters, wind and end-motion inputs and outputs on top of
//! [`crate::physics::span`], as one continuous view ([`Continuous`]): Model Exchange with exact
//! directional derivatives, and co-simulation by [`CoSim`]'s Dormand–Prince step. No C types here.
//!
//! The model declares the largest state vector, 60 states: the amplitudes a_in, a_out, a_tw of
//! 10 modes per family, then their momenta. Only the modes its parameters use (n_in, n_out,
//! n_twist; no twist states for a quasi-static twist) are active; the others stay 0 with
//! ẋ = 0, and the co-simulation step integrates the active ones alone.

pub mod variables;

use std::path::PathBuf;
use std::sync::Arc;

use crate::fmi2::bytes::{ByteReader, ByteWriter};
use crate::fmi2::clock::Clock;
use crate::fmi2::continuous::{not_a_known, CoSim, Continuous};
use crate::fmi2::hold::FirstOrderHold;
use crate::fmi2::model::{ModelError, ModelInfo};
use crate::physics::span::{
    Direction, EndMotion, SpanParams, SpanSystem, IN_PLANE, MAX_MODES, OUT_OF_PLANE, TWIST,
};
use crate::physics::{check_wind, Wind};
use crate::section::{parse_load_formulation, set_wind_input, CoefficientTable, Section};
use crate::solver::check_rel_tol;
use variables::{vr, DEFAULT_MAX_STEPS, DEFAULT_REL_TOL, DEFAULT_STATIONS};

/// Declared states: amplitudes, then momenta, each 3 families of MAX_MODES.
const DECLARED_STATES: usize = 6 * MAX_MODES;
/// Last value reference of the states and of their derivatives.
const LAST_STATE: u32 = vr::A_IN + DECLARED_STATES as u32 - 1;
const LAST_DERIVATIVE: u32 = vr::DER_A_IN + DECLARED_STATES as u32 - 1;

/// Outputs computed from the current state and inputs.
#[derive(Debug, Clone, Default, PartialEq)]
struct Outputs {
    stations: [[f64; 3]; 3],
    tension_increment: f64,
    energy: f64,
    end_force: [[f64; 3]; 2],
    /// Twist amplitudes (states, or the quasi-static balance).
    twist: [f64; MAX_MODES],
    /// The `der(·)` values, evaluated when first read (co-simulation does not need them).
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
    /// End displacements (X, Y, Z of A, then of B) held with their velocities over a step.
    ends: FirstOrderHold<6>,
    table: CoefficientTable,
    /// The precomputed equations for `params` (rebuilt when they change before initialisation).
    system: Option<Arc<SpanSystem>>,
    clock: Clock,
    /// (q, p) of the active modes ([`SpanSystem`]'s state): amplitudes and generalised momenta.
    state: Vec<f64>,
    max_steps: i32,
    outputs: Outputs,
}

fn finite(name: &str, v: f64) -> Result<f64, ModelError> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(format!("{name} = {v} is invalid: must be finite").into())
    }
}

fn positive(name: &str, v: f64) -> Result<f64, ModelError> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(format!("{name} = {v} is invalid: must be finite and > 0").into())
    }
}

fn non_negative(name: &str, v: f64) -> Result<f64, ModelError> {
    if v.is_finite() && v >= 0.0 {
        Ok(v)
    } else {
        Err(format!("{name} = {v} is invalid: must be finite and >= 0").into())
    }
}

/// The ends' motion `dt` after the current time (X, Y, Z of A, then of B, held to first order).
fn end_motion(hold: &FirstOrderHold<6>, dt: f64) -> EndMotion {
    let d = hold.at(dt);
    let v = hold.rate;
    EndMotion {
        displacement: [[d[0], d[1], d[2]], [d[3], d[4], d[5]]],
        velocity: [[v[0], v[1], v[2]], [v[3], v[4], v[5]]],
    }
}

/// The cable span as an FMI model: co-simulation and Model Exchange from one continuous view.
pub type SpanModel = CoSim<Span>;

/// Declared index (in [`variables::STATES`]) of each state of the physics' compact (q, p) for
/// these parameters: the active states, in the physics' order.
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
    /// Model-state format version (bump on any layout change). 3: the solver step is kept by
    /// `CoSim`.
    const STATE_VERSION: u32 = 3;

    fn var_name(r: u32) -> &'static str {
        variables::VARIABLES
            .iter()
            .find(|v| v.vr == r)
            .map_or("?", |v| v.name)
    }

    fn end_motion(&self, dt: f64) -> EndMotion {
        end_motion(&self.ends, dt)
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
        let st = system
            .evaluate(Some((table, &self.wind)), &ends, &self.state)
            .ok_or("quasi-static twist: no torque balance found (torsional divergence)")?;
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

    /// Modal amplitude k of a family (0 when that mode is not modelled).
    fn amplitude(&self, family: usize, k: usize) -> f64 {
        match &self.system {
            Some(_) if family == TWIST => self.outputs.twist[k],
            Some(s) if k < self.params.modes[family] && self.state.len() == s.state_len() => {
                self.state[s.offsets()[family] + k]
            }
            _ => 0.0,
        }
    }

    fn serialize_params(w: &mut ByteWriter, p: &SpanParams) {
        w.f64(p.length)
            .f64(p.chord_angle)
            .f64(p.tension)
            .f64(p.sag)
            .f64(p.axial_stiffness)
            .f64(p.torsional_stiffness)
            .f64(p.gravity)
            .f64(p.reference_rotation);
        Section::serialize_params(w, &p.section);
        for i in 0..3 {
            w.f64(p.damping_ratio[i]).u32(p.modes[i] as u32);
        }
        w.f64(p.profile.height_a)
            .f64(p.profile.reference_height)
            .f64(p.profile.exponent)
            .u32(p.gauss_points as u32)
            .bool(p.quasi_static_twist);
    }

    fn deserialize_params(r: &mut ByteReader) -> Result<SpanParams, String> {
        let mut p = SpanParams {
            length: r.f64("L")?,
            chord_angle: r.f64("chord_angle")?,
            tension: r.f64("T")?,
            sag: r.f64("sag")?,
            axial_stiffness: r.f64("EA")?,
            torsional_stiffness: r.f64("GJ")?,
            gravity: r.f64("g")?,
            reference_rotation: r.f64("theta_ref")?,
            section: Section::deserialize_params(r)?,
            ..SpanParams::default()
        };
        for i in 0..3 {
            p.damping_ratio[i] = r.f64("damping ratio")?;
            p.modes[i] = r.u32("mode count")? as usize;
        }
        p.profile.height_a = r.f64("z_A")?;
        p.profile.reference_height = r.f64("z_ref")?;
        p.profile.exponent = r.f64("alpha_profile")?;
        p.gauss_points = r.u32("n_gauss")? as usize;
        p.quasi_static_twist = r.bool("twist_quasi_static")?;
        Ok(p)
    }
}

impl Continuous for Span {
    fn info() -> &'static ModelInfo {
        &variables::INFO
    }

    fn new(resources: Option<PathBuf>) -> Self {
        let mut params = SpanParams::default();
        params.section.gamma0 = variables::DEFAULT_GAMMA0;
        Self {
            resources,
            params,
            stations: DEFAULT_STATIONS,
            initial: [0.0; 3],
            wind: Wind {
                speed: 10.0,
                psi: 0.0,
                phi: std::f64::consts::FRAC_PI_2,
            },
            ends: FirstOrderHold::default(),
            table: CoefficientTable::default(),
            system: None,
            clock: Clock::new(DEFAULT_REL_TOL),
            state: Vec::new(),
            max_steps: DEFAULT_MAX_STEPS,
            outputs: Outputs::default(),
        }
    }

    fn get_real(&self, r: u32) -> Result<f64, ModelError> {
        let p = &self.params;
        let s = &p.section;
        let o = &self.outputs;
        Ok(match r {
            vr::U => self.wind.speed,
            vr::PSI => self.wind.psi,
            vr::PHI => self.wind.phi,
            vr::X_A..=vr::Z_A => self.ends.value[(r - vr::X_A) as usize],
            vr::VX_A..=vr::VZ_A => self.ends.rate[(r - vr::VX_A) as usize],
            vr::X_B..=vr::Z_B => self.ends.value[3 + (r - vr::X_B) as usize],
            vr::VX_B..=vr::VZ_B => self.ends.rate[3 + (r - vr::VX_B) as usize],
            vr::STATION..=108 => {
                let i = (r - vr::STATION) as usize;
                o.stations[i / 3][i % 3]
            }
            vr::TENSION_INCREMENT => o.tension_increment,
            vr::TENSION => p.static_tension() + o.tension_increment,
            vr::ENERGY => o.energy,
            vr::F_A..=125 => {
                let i = (r - vr::F_A) as usize;
                o.end_force[i / 3][i % 3]
            }
            vr::Q_IN..=159 => {
                let i = (r - vr::Q_IN) as usize;
                self.amplitude(i / MAX_MODES, i % MAX_MODES)
            }
            vr::A_IN..=LAST_STATE => self.states()[(r - vr::A_IN) as usize],
            vr::DER_A_IN..=LAST_DERIVATIVE => {
                let t = self.clock.time;
                o.derivative
                    .get_or_init(|| self.derivatives_at(t, &self.states()))
                    .as_ref()
                    .ok_or_else(|| format!("the derivatives cannot be evaluated at t = {t}"))?
                    [(r - vr::DER_A_IN) as usize]
            }
            vr::LENGTH => p.length,
            vr::CHORD_ANGLE => p.chord_angle,
            vr::T0 => p.tension,
            vr::SAG => p.sag,
            vr::EA => p.axial_stiffness,
            vr::GJ => p.torsional_stiffness,
            vr::GRAVITY => p.gravity,
            vr::MASS => s.mass,
            vr::INERTIA => s.inertia,
            vr::DIAMETER => s.diameter,
            vr::RHO => s.air_density,
            vr::NU => s.kinematic_viscosity,
            vr::L_E => s.eccentricity,
            vr::GAMMA0 => s.gamma0,
            vr::R_DELTA => s.r_delta,
            vr::DELTA => s.delta,
            vr::THETA_REF => p.reference_rotation,
            vr::ZETA_IN..=vr::ZETA_TWIST => p.damping_ratio[(r - vr::ZETA_IN) as usize],
            vr::Z_A_GROUND => p.profile.height_a,
            vr::Z_REF => p.profile.reference_height,
            vr::ALPHA_PROFILE => p.profile.exponent,
            vr::S_1..=vr::S_3 => self.stations[(r - vr::S_1) as usize],
            vr::Q_IN1_0..=vr::Q_TW1_0 => self.initial[(r - vr::Q_IN1_0) as usize],
            vr::REL_TOL => self.clock.rel_tol,
            _ => return Err(format!("no Real variable with value reference {r}").into()),
        })
    }

    fn set_real(&mut self, r: u32, v: f64) -> Result<(), ModelError> {
        let name = Self::var_name(r);
        let p = &mut self.params;
        let s = &mut p.section;
        match r {
            vr::U..=vr::PHI => set_wind_input(
                &mut self.wind,
                (r - vr::U) as usize,
                v,
                s.load_formulation,
                self.clock.initialized,
            )?,
            vr::X_A..=vr::Z_A => self
                .ends
                .set_value((r - vr::X_A) as usize, finite(name, v)?),
            vr::VX_A..=vr::VZ_A => self
                .ends
                .set_rate((r - vr::VX_A) as usize, finite(name, v)?),
            vr::X_B..=vr::Z_B => self
                .ends
                .set_value(3 + (r - vr::X_B) as usize, finite(name, v)?),
            vr::VX_B..=vr::VZ_B => self
                .ends
                .set_rate(3 + (r - vr::VX_B) as usize, finite(name, v)?),
            vr::LENGTH => p.length = positive(name, v)?,
            vr::CHORD_ANGLE => p.chord_angle = finite(name, v)?,
            vr::T0 => p.tension = positive(name, v)?,
            vr::SAG => p.sag = non_negative(name, v)?,
            vr::EA => p.axial_stiffness = positive(name, v)?,
            vr::GJ => p.torsional_stiffness = positive(name, v)?,
            vr::GRAVITY => p.gravity = positive(name, v)?,
            vr::MASS => s.mass = positive(name, v)?,
            vr::INERTIA => s.inertia = positive(name, v)?,
            vr::DIAMETER => s.diameter = positive(name, v)?,
            vr::RHO => s.air_density = positive(name, v)?,
            vr::NU => s.kinematic_viscosity = positive(name, v)?,
            vr::L_E => s.eccentricity = non_negative(name, v)?,
            vr::GAMMA0 => s.gamma0 = finite(name, v)?,
            vr::R_DELTA => s.r_delta = non_negative(name, v)?,
            vr::DELTA => s.delta = finite(name, v)?,
            vr::THETA_REF => p.reference_rotation = finite(name, v)?,
            vr::ZETA_IN..=vr::ZETA_TWIST => {
                p.damping_ratio[(r - vr::ZETA_IN) as usize] = non_negative(name, v)?
            }
            vr::Z_A_GROUND => p.profile.height_a = finite(name, v)?,
            vr::Z_REF => p.profile.reference_height = positive(name, v)?,
            vr::ALPHA_PROFILE => p.profile.exponent = finite(name, v)?,
            vr::S_1..=vr::S_3 => {
                if !(0.0..=1.0).contains(&v) {
                    return Err(format!("{name} = {v} is invalid: must be in [0, 1]").into());
                }
                self.stations[(r - vr::S_1) as usize] = v;
            }
            vr::Q_IN1_0..=vr::Q_TW1_0 => {
                self.initial[(r - vr::Q_IN1_0) as usize] = finite(name, v)?
            }
            vr::REL_TOL => self.clock.rel_tol = check_rel_tol(v)?,
            _ => return Err(format!("Real variable {r} ({name}) cannot be set").into()),
        }
        Ok(())
    }

    fn get_integer(&self, r: u32) -> Result<i32, ModelError> {
        let p = &self.params;
        match r {
            vr::N_IN..=vr::N_TWIST => Ok(p.modes[(r - vr::N_IN) as usize] as i32),
            vr::N_GAUSS => Ok(p.gauss_points as i32),
            vr::MAX_STEPS => Ok(self.max_steps),
            vr::LOAD_FORMULATION => Ok(p.section.load_formulation.code()),
            _ => Err(format!("no Integer variable with value reference {r}").into()),
        }
    }

    fn set_integer(&mut self, r: u32, v: i32) -> Result<(), ModelError> {
        let name = Self::var_name(r);
        let in_range = |lo: i32, hi: i32| {
            if (lo..=hi).contains(&v) {
                Ok(v as usize)
            } else {
                Err(ModelError(format!(
                    "{name} = {v} is invalid: must be in [{lo}, {hi}]"
                )))
            }
        };
        match r {
            vr::N_IN..=vr::N_TWIST => {
                self.params.modes[(r - vr::N_IN) as usize] = in_range(0, MAX_MODES as i32)?
            }
            vr::N_GAUSS => self.params.gauss_points = in_range(0, 400)?,
            vr::MAX_STEPS => self.max_steps = in_range(1, i32::MAX)? as i32,
            vr::LOAD_FORMULATION => {
                self.params.section.load_formulation = parse_load_formulation(v)?
            }
            _ => return Err(format!("no Integer variable with value reference {r}").into()),
        }
        Ok(())
    }

    fn get_boolean(&self, r: u32) -> Result<bool, ModelError> {
        match r {
            vr::TWIST_QUASI_STATIC => Ok(self.params.quasi_static_twist),
            _ => Err(format!("no Boolean variable with value reference {r}").into()),
        }
    }

    fn set_boolean(&mut self, r: u32, v: bool) -> Result<(), ModelError> {
        match r {
            vr::TWIST_QUASI_STATIC => {
                self.params.quasi_static_twist = v;
                Ok(())
            }
            _ => Err(format!("no Boolean variable with value reference {r}").into()),
        }
    }

    fn get_string(&self, r: u32) -> Result<String, ModelError> {
        match r {
            vr::TABLE => Ok(self.table.param.clone()),
            _ => Err(format!("no String variable with value reference {r}").into()),
        }
    }

    fn set_string(&mut self, r: u32, v: &str) -> Result<(), ModelError> {
        match r {
            vr::TABLE => {
                self.table.param = v.to_owned();
                Ok(())
            }
            _ => Err(format!("no String variable with value reference {r}").into()),
        }
    }

    fn setup_experiment(&mut self, tolerance: Option<f64>, start_time: f64) {
        self.clock.setup(tolerance, start_time);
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

    fn time(&self) -> f64 {
        self.clock.time
    }

    fn states(&self) -> Vec<f64> {
        self.scatter(&self.state)
    }

    /// 1 D for the translation amplitudes, 1 rad for the twist, those times the modal mass and
    /// the highest frequency for the momenta (the tolerance scale of state version 2); 1 for the
    /// inactive states.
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

    /// Exactly the absolute tolerances of the span's solver before Model Exchange ([`Span::atol`]).
    fn absolute_tolerances(&self) -> Vec<f64> {
        match &self.system {
            Some(system) => self.atol(system),
            None => vec![1e-3 * self.clock.rtol(); self.active_states().len()],
        }
    }

    fn rtol(&self) -> f64 {
        self.clock.rtol()
    }

    fn max_steps(&self) -> usize {
        self.max_steps as usize
    }

    /// The end motion is extrapolated with its velocities from the current time (the inputs as
    /// set at `t = time()`).
    fn derivatives_at(&self, t: f64, x: &[f64]) -> Option<Vec<f64>> {
        let system = self.system.as_ref()?;
        let table = self.table.data().ok()?;
        let ends = self.end_motion(t - self.clock.time);
        let d = system.derivative(table, &self.wind, &ends, &self.gather(x))?;
        Some(self.scatter(&d))
    }

    /// The span's equations are those of its active states: no spreading to the declared ones.
    fn active_derivatives_at(&self, t: f64, xa: &[f64]) -> Option<Vec<f64>> {
        let system = self.system.as_ref()?;
        let table = self.table.data().ok()?;
        let ends = self.end_motion(t - self.clock.time);
        system.derivative(table, &self.wind, &ends, xa)
    }

    fn set_point(&mut self, t: f64, x: &[f64], advance_inputs: bool) {
        if advance_inputs {
            self.ends.advance(t - self.clock.time);
        }
        self.clock.time = t;
        self.state = self.gather(x);
        self.outputs.derivative = Default::default();
    }

    fn directional_derivative(&self, seeds: &[(u32, f64)]) -> Result<Vec<(u32, f64)>, ModelError> {
        let system = self
            .system
            .as_ref()
            .ok_or("directional derivatives need the span's equations (initialise first)")?;
        let table = self.table.data()?;
        let (mut d_wind, mut d_ends, mut dx) =
            ([0.0; 3], [[0.0; 3]; 4], vec![0.0; DECLARED_STATES]);
        for &(known, seed) in seeds {
            let i = |first: u32| (known - first) as usize;
            match known {
                vr::U..=vr::PHI => d_wind[i(vr::U)] += seed,
                vr::X_A..=vr::Z_A => d_ends[0][i(vr::X_A)] += seed,
                vr::X_B..=vr::Z_B => d_ends[1][i(vr::X_B)] += seed,
                vr::VX_A..=vr::VZ_A => d_ends[2][i(vr::VX_A)] += seed,
                vr::VX_B..=vr::VZ_B => d_ends[3][i(vr::VX_B)] += seed,
                vr::A_IN..=LAST_STATE => dx[i(vr::A_IN)] += seed,
                _ => return Err(not_a_known(&variables::INFO, known)),
            }
        }
        let d_ends = EndMotion {
            displacement: [d_ends[0], d_ends[1]],
            velocity: [d_ends[2], d_ends[3]],
        };
        let d_state = self.gather(&dx);
        let direction = Direction {
            wind: d_wind,
            ends: d_ends,
            state: &d_state,
        };
        let d = system
            .tangent(
                (table, &self.wind),
                &self.end_motion(0.0),
                &self.state,
                &direction,
            )
            .map_err(|e| ModelError(format!("directional derivative: {e}")))?;
        // Stations are linear in (end motion, amplitudes, twist).
        let stations = self.stations.iter().enumerate().flat_map(|(k, &xi)| {
            let v = system.displacement_at(&d_ends, &d_state, &d.twist, xi);
            (0..3).map(move |i| (vr::STATION + 3 * k as u32 + i as u32, v[i]))
        });
        let forces = (0..6).map(|i| (vr::F_A + i as u32, d.end_force[i / 3][i % 3]));
        let d_x = self.scatter(&d_state);
        let amplitudes = (0..3 * MAX_MODES).map(|i| {
            let (family, k) = (i / MAX_MODES, i % MAX_MODES);
            let v = match family {
                TWIST => d.twist.get(k).copied().unwrap_or(0.0),
                _ => d_x[i],
            };
            (vr::Q_IN + i as u32, v)
        });
        let derivatives = self.scatter(&d.derivative);
        Ok(stations
            .chain([
                (vr::TENSION_INCREMENT, d.tension_increment),
                (vr::TENSION, d.tension_increment),
                (vr::ENERGY, d.energy),
            ])
            .chain(forces)
            .chain(amplitudes)
            .chain((0..DECLARED_STATES).map(|i| (vr::DER_A_IN + i as u32, derivatives[i])))
            .collect())
    }

    fn serialize(&self) -> Vec<u8> {
        let mut w = ByteWriter::default();
        w.u32(Self::STATE_VERSION);
        Self::serialize_params(&mut w, &self.params);
        for v in self.stations.iter().chain(&self.initial) {
            w.f64(*v);
        }
        w.f64(self.wind.speed).f64(self.wind.psi).f64(self.wind.phi);
        self.ends.write(&mut w);
        self.table.write(&mut w);
        w.u32(self.max_steps as u32);
        w.u32(self.state.len() as u32);
        for v in &self.state {
            w.f64(*v);
        }
        self.clock.write(&mut w);
        w.bytes
    }

    fn deserialize(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        let mut r = ByteReader::new(bytes);
        r.expect_version("model state version", Self::STATE_VERSION)?;
        let mut m = self.clone();
        m.params = Self::deserialize_params(&mut r)?;
        for v in m.stations.iter_mut().chain(m.initial.iter_mut()) {
            *v = r.f64("stations and initial amplitudes")?;
        }
        m.wind = Wind {
            speed: r.f64("U")?,
            psi: r.f64("psi")?,
            phi: r.f64("phi")?,
        };
        m.ends = FirstOrderHold::read(&mut r, "end motion")?;
        m.table = CoefficientTable::read(&mut r)?;
        m.max_steps = i32::try_from(r.u32("max_steps")?).map_err(|_| "max_steps out of range")?;
        let len = r.u32("state length")? as usize;
        m.state = (0..len).map(|_| r.f64("state")).collect::<Result<_, _>>()?;
        let clock = Clock::read(&mut r)?;
        // Each value passes its setter's rule (the glue checks); the whole set only has to be
        // consistent once initialised, as for the setters.
        if clock.initialized {
            m.params
                .validate()
                .map_err(|e| format!("serialized state: {e}"))?;
        }
        m.clock = clock;
        r.finish()?;
        if m.clock.initialized && !m.table.is_loaded() {
            return Err("serialized state of an initialised model has no coefficient table".into());
        }
        // (Before initialisation the state is derived from the parameters, recomputed when read.)
        if m.clock.initialized && m.state.iter().any(|v| !v.is_finite()) {
            return Err("serialized state contains non-finite values".into());
        }
        // Before initialisation the parameters may still be ones initialisation refuses: the
        // state is restored as it was taken (its outputs are recomputed when next read).
        if m.clock.initialized {
            let system = m.ensure_system()?;
            if m.state.len() != system.state_len() {
                return Err(format!(
                    "serialized state has {} values, the span's parameters need {}",
                    m.state.len(),
                    system.state_len()
                )
                .into());
            }
            m.compute_outputs()?;
        }
        *self = m;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi2::model::Model;
    use crate::fmi2::state_tests::{
        assert_corrupt_state_is_rejected, assert_round_trip_continues_identically,
    };

    fn resources() -> PathBuf {
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("fmu/resources")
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
        // The model's bytes (version first) follow the 8-byte length of `CoSim`'s blob.
        assert_corrupt_state_is_rejected(&initialised(), b, 8);
    }

    #[test]
    fn invalid_values_are_rejected_with_the_variable_name() {
        let mut m = SpanModel::new(Some(resources()));
        let e = m.set_real(vr::EA, -1.0).unwrap_err();
        assert!(e.0.starts_with("EA = -1"), "{e}");
        assert_eq!(m.get_real(vr::EA).unwrap(), 2.9e7);
        let e = m.set_integer(vr::N_OUT, 11).unwrap_err();
        assert!(e.0.starts_with("n_out = 11"), "{e}");
        let e = m.set_real(vr::S_1 + 1, 1.5).unwrap_err();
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
            4,
            "1 in-plane + 1 out-of-plane mode, no twist state"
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
