//! The iced-section model as an FMI model: parameters, inputs, outputs and `doStep` on top of the
//! physics core and the Dormand–Prince solver. No C types here; the glue is in [`crate::fmi2`].

pub mod variables;

use std::path::PathBuf;
use std::sync::Arc;

use crate::fmi2::bytes::{ByteReader, ByteWriter};
use crate::fmi2::data_file::DataFile;
use crate::fmi2::model::{check_finite, variable_name, Model, ModelError, ModelInfo, StepError};
use crate::physics::{
    evaluate_with_support, mechanical_energy_with_support, state_derivative_with_support,
    support_reaction, AeroTable, SectionParams, State, Support, Wind,
};
use crate::solver::{check_rel_tol, Dopri5};
use variables::{
    vr, DEFAULT_MAX_STEPS, DEFAULT_PHI, DEFAULT_PSI, DEFAULT_REL_TOL, DEFAULT_TABLE_FILE, DEFAULT_U,
};

/// Outputs computed from the current state and inputs.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
struct Outputs {
    load: [f64; 3],
    alpha: f64,
    u_rel: f64,
    reynolds: f64,
    energy: f64,
    reaction: [f64; 3],
}

#[derive(Debug, Clone)]
pub struct SectionModel {
    resources: Option<PathBuf>,
    params: SectionParams,
    initial: State,
    wind: Wind,
    /// Support motion as last set (or extrapolated, see [`SectionModel::commit_support`]).
    support: Support,
    /// Time since `support` was set: the support is at q_s + q̇_s · age (first-order hold).
    support_age: f64,
    table_param: String,
    table: Option<Arc<DataFile<AeroTable>>>,
    rel_tol: f64,
    tolerance_from_master: Option<f64>,
    max_steps: i32,
    start_time: f64,
    time: f64,
    state: State,
    solver: Dopri5,
    initialized: bool,
    outputs: Outputs,
}

/// Wraps an angle to [−π, π).
fn wrap_angle(a: f64) -> f64 {
    (a + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI
}

impl SectionModel {
    fn var_name(vr: u32) -> &'static str {
        variable_name(variables::VARIABLES, vr)
    }

    /// Loads the table if the parameter changed since the last load.
    fn ensure_table(&mut self) -> Result<Option<String>, ModelError> {
        if matches!(&self.table, Some(t) if t.requested == self.table_param) {
            return Ok(None);
        }
        let loaded = DataFile::load(
            "coefficient_table",
            &self.table_param,
            self.resources.as_deref(),
            DEFAULT_TABLE_FILE,
            AeroTable::parse,
        )?;
        let msg = format!(
            "coefficient table loaded from '{}'{}",
            loaded.path.display(),
            if loaded.data.has_reynolds_axis() {
                " (with Reynolds-number axis)"
            } else {
                ""
            }
        );
        self.table = Some(Arc::new(loaded));
        Ok(Some(msg))
    }

    fn effective_rtol(&self) -> f64 {
        self.tolerance_from_master.unwrap_or(self.rel_tol)
    }

    /// Absolute tolerances scaled to the section: D for displacements, 1 rad for rotation.
    fn atol(&self) -> [f64; 6] {
        let rtol = self.effective_rtol();
        let w = self.params.omega().into_iter().fold(0.0, f64::max);
        let d = self.params.diameter;
        let a = 1e-3 * rtol;
        [a * d, a * d, a, a * d * w, a * d * w, a * w]
    }

    /// Support position `dt` after the support inputs were set, extrapolated with their velocity.
    fn support_after(&self, dt: f64) -> Support {
        let mut s = self.support;
        for i in 0..3 {
            s.displacement[i] += s.velocity[i] * dt;
        }
        s
    }

    /// Before a support input changes, fold the extrapolation into the stored displacement, so a
    /// master that connects only the velocities still moves the support consistently.
    fn commit_support(&mut self) {
        if self.support_age != 0.0 {
            self.support = self.support_after(self.support_age);
            self.support_age = 0.0;
        }
    }

    fn compute_outputs(&mut self) -> Result<(), ModelError> {
        let table = &self
            .table
            .as_ref()
            .ok_or("coefficient table not loaded")?
            .data;
        let support = self.support_after(self.support_age);
        let e = evaluate_with_support(&self.params, table, &self.wind, &support, &self.state)
            .ok_or_else(|| {
                ModelError("mass matrix is not positive definite: check m, J and L_e".into())
            })?;
        self.outputs = Outputs {
            load: e.aero.load,
            alpha: wrap_angle(e.aero.alpha),
            u_rel: e.aero.flow.u_rel,
            reynolds: e.aero.reynolds,
            energy: mechanical_energy_with_support(&self.params, &self.state, &support),
            reaction: support_reaction(&self.params, &self.state, &support),
        };
        Ok(())
    }

    /// Setting a start value before initialisation also sets the current state.
    fn set_initial(&mut self, i: usize, v: f64) {
        self.initial[i] = v;
        if !self.initialized {
            self.state[i] = v;
        }
    }

    fn serialize_params(w: &mut ByteWriter, p: &SectionParams) {
        w.f64(p.mass)
            .f64(p.inertia)
            .f64(p.diameter)
            .f64(p.air_density)
            .f64(p.kinematic_viscosity)
            .f64(p.eccentricity)
            .f64(p.gamma0)
            .f64(p.r_delta)
            .f64(p.delta);
        for i in 0..3 {
            w.f64(p.frequency[i])
                .f64(p.damping_ratio[i])
                .bool(p.locked[i]);
        }
    }

    fn deserialize_params(r: &mut ByteReader) -> Result<SectionParams, String> {
        let mut p = SectionParams {
            mass: r.f64("m")?,
            inertia: r.f64("J")?,
            diameter: r.f64("D")?,
            air_density: r.f64("rho")?,
            kinematic_viscosity: r.f64("nu")?,
            eccentricity: r.f64("L_e")?,
            gamma0: r.f64("gamma0")?,
            r_delta: r.f64("R_delta")?,
            delta: r.f64("delta")?,
            ..SectionParams::default()
        };
        for i in 0..3 {
            p.frequency[i] = r.f64("frequency")?;
            p.damping_ratio[i] = r.f64("damping ratio")?;
            p.locked[i] = r.bool("lock")?;
        }
        p.validate().map_err(|e| format!("serialized state: {e}"))?;
        Ok(p)
    }

    /// Model-state format version (bump on any layout change).
    const STATE_VERSION: u32 = 2;
}

impl Model for SectionModel {
    fn info() -> &'static ModelInfo {
        &variables::INFO
    }

    fn new(resources: Option<PathBuf>) -> Self {
        let params = SectionParams::default();
        Self {
            resources,
            params,
            initial: [0.0; 6],
            wind: Wind {
                speed: DEFAULT_U,
                psi: DEFAULT_PSI,
                phi: DEFAULT_PHI,
            },
            support: Support::AT_REST,
            support_age: 0.0,
            table_param: String::new(),
            table: None,
            rel_tol: DEFAULT_REL_TOL,
            tolerance_from_master: None,
            max_steps: DEFAULT_MAX_STEPS,
            start_time: 0.0,
            time: 0.0,
            state: [0.0; 6],
            solver: Dopri5::new(DEFAULT_REL_TOL, [0.0; 6]),
            initialized: false,
            outputs: Outputs::default(),
        }
    }

    fn get_real(&self, r: u32) -> Result<f64, ModelError> {
        let p = &self.params;
        let o = &self.outputs;
        Ok(match r {
            vr::U => self.wind.speed,
            vr::PSI => self.wind.psi,
            vr::PHI => self.wind.phi,
            vr::X_S..=vr::THETA_S => self.support.displacement[(r - vr::X_S) as usize],
            vr::VX_S..=vr::OMEGA_S => self.support.velocity[(r - vr::VX_S) as usize],
            vr::X..=vr::OMEGA => self.state[(r - vr::X) as usize],
            vr::FX | vr::FY | vr::MZ => o.load[(r - vr::FX) as usize],
            vr::ALPHA => o.alpha,
            vr::U_REL => o.u_rel,
            vr::RE => o.reynolds,
            vr::ENERGY => o.energy,
            vr::R_X..=vr::R_THETA => o.reaction[(r - vr::R_X) as usize],
            vr::MASS => p.mass,
            vr::INERTIA => p.inertia,
            vr::DIAMETER => p.diameter,
            vr::RHO => p.air_density,
            vr::NU => p.kinematic_viscosity,
            vr::L_E => p.eccentricity,
            vr::GAMMA0 => p.gamma0,
            vr::R_DELTA => p.r_delta,
            vr::DELTA => p.delta,
            vr::F_X | vr::F_Y | vr::F_THETA => p.frequency[(r - vr::F_X) as usize],
            vr::ZETA_X | vr::ZETA_Y | vr::ZETA_THETA => p.damping_ratio[(r - vr::ZETA_X) as usize],
            vr::X0..=vr::OMEGA0 => self.initial[(r - vr::X0) as usize],
            vr::REL_TOL => self.rel_tol,
            _ => {
                return Err(ModelError(format!(
                    "no Real variable with value reference {r}"
                )))
            }
        })
    }

    fn set_real(&mut self, r: u32, v: f64) -> Result<(), ModelError> {
        let name = Self::var_name(r);
        match r {
            vr::U => {
                if !(v.is_finite() && v >= 0.0) {
                    return Err(format!(
                        "U = {v} is invalid: wind speed must be finite and >= 0 (set psi for the direction)"
                    )
                    .into());
                }
                self.wind.speed = v;
            }
            vr::PSI => self.wind.psi = check_finite(name, v)?,
            vr::PHI => self.wind.phi = check_finite(name, v)?,
            vr::X_S..=vr::OMEGA_S => {
                let v = check_finite(name, v)?;
                self.commit_support();
                match r {
                    vr::X_S..=vr::THETA_S => self.support.displacement[(r - vr::X_S) as usize] = v,
                    _ => self.support.velocity[(r - vr::VX_S) as usize] = v,
                }
            }
            vr::X0..=vr::OMEGA0 => self.set_initial((r - vr::X0) as usize, check_finite(name, v)?),
            vr::REL_TOL => self.rel_tol = check_rel_tol(v)?,
            _ => {
                let mut p = self.params;
                let slot = match r {
                    vr::MASS => &mut p.mass,
                    vr::INERTIA => &mut p.inertia,
                    vr::DIAMETER => &mut p.diameter,
                    vr::RHO => &mut p.air_density,
                    vr::NU => &mut p.kinematic_viscosity,
                    vr::L_E => &mut p.eccentricity,
                    vr::GAMMA0 => &mut p.gamma0,
                    vr::R_DELTA => &mut p.r_delta,
                    vr::DELTA => &mut p.delta,
                    vr::F_X | vr::F_Y | vr::F_THETA => &mut p.frequency[(r - vr::F_X) as usize],
                    vr::ZETA_X | vr::ZETA_Y | vr::ZETA_THETA => {
                        &mut p.damping_ratio[(r - vr::ZETA_X) as usize]
                    }
                    _ => return Err(format!("Real variable {r} ({name}) cannot be set").into()),
                };
                *slot = v;
                p.validate().map_err(|e| ModelError(e.to_string()))?;
                self.params = p;
            }
        }
        Ok(())
    }

    fn get_integer(&self, r: u32) -> Result<i32, ModelError> {
        match r {
            vr::MAX_STEPS => Ok(self.max_steps),
            _ => Err(format!("no Integer variable with value reference {r}").into()),
        }
    }

    fn set_integer(&mut self, r: u32, v: i32) -> Result<(), ModelError> {
        match r {
            vr::MAX_STEPS if v >= 1 => {
                self.max_steps = v;
                Ok(())
            }
            vr::MAX_STEPS => Err(format!("max_steps = {v} is invalid: must be >= 1").into()),
            _ => Err(format!("no Integer variable with value reference {r}").into()),
        }
    }

    fn get_boolean(&self, r: u32) -> Result<bool, ModelError> {
        match r {
            vr::LOCK_X..=vr::LOCK_THETA => Ok(self.params.locked[(r - vr::LOCK_X) as usize]),
            _ => Err(format!("no Boolean variable with value reference {r}").into()),
        }
    }

    fn set_boolean(&mut self, r: u32, v: bool) -> Result<(), ModelError> {
        match r {
            vr::LOCK_X..=vr::LOCK_THETA => {
                self.params.locked[(r - vr::LOCK_X) as usize] = v;
                Ok(())
            }
            _ => Err(format!("no Boolean variable with value reference {r}").into()),
        }
    }

    fn get_string(&self, r: u32) -> Result<String, ModelError> {
        match r {
            vr::TABLE => Ok(self.table_param.clone()),
            _ => Err(format!("no String variable with value reference {r}").into()),
        }
    }

    fn set_string(&mut self, r: u32, v: &str) -> Result<(), ModelError> {
        match r {
            vr::TABLE => {
                self.table_param = v.to_owned();
                Ok(())
            }
            _ => Err(format!("no String variable with value reference {r}").into()),
        }
    }

    fn setup_experiment(&mut self, tolerance: Option<f64>, start_time: f64) {
        self.tolerance_from_master = tolerance;
        self.start_time = start_time;
        self.time = start_time;
    }

    fn update_outputs(&mut self) -> Result<(), ModelError> {
        if !self.initialized {
            self.params
                .validate()
                .map_err(|e| ModelError(e.to_string()))?;
            self.ensure_table()?;
        }
        self.compute_outputs()
    }

    fn exit_initialization(&mut self) -> Result<Vec<String>, ModelError> {
        self.params
            .validate()
            .map_err(|e| ModelError(e.to_string()))?;
        let mut events: Vec<String> = self.ensure_table()?.into_iter().collect();
        self.state = self.initial;
        for (i, name) in ["vx0", "vy0", "omega0"].iter().enumerate() {
            if self.params.locked[i] && self.state[3 + i] != 0.0 {
                events.push(format!(
                    "{name} = {} ignored: that DOF is locked",
                    self.state[3 + i]
                ));
                self.state[3 + i] = 0.0;
            }
        }
        self.time = self.start_time;
        self.solver = Dopri5::new(self.effective_rtol(), self.atol());
        self.initialized = true;
        self.compute_outputs()?;
        events.push(format!(
            "initialised at t = {} with rtol = {:e}{}",
            self.time,
            self.effective_rtol(),
            if self.tolerance_from_master.is_some() {
                " (from fmi2SetupExperiment)"
            } else {
                " (parameter rel_tol)"
            }
        ));
        Ok(events)
    }

    fn time(&self) -> f64 {
        self.time
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<(), StepError> {
        let table = &self
            .table
            .as_ref()
            .expect("initialised models have a table")
            .data;
        let (p, wind) = (self.params, self.wind);
        let mut solver = self.solver;
        solver.max_steps = self.max_steps as usize;
        let (t0, t_end) = (self.time, t + h);
        let age0 = self.support_age;
        let result = solver.integrate(
            |ts, s| {
                let support = self.support_after(age0 + (ts - t0));
                state_derivative_with_support(&p, table, &wind, &support, s)
            },
            t0,
            self.state,
            t_end,
        );
        match result {
            Ok((state, _stats)) => {
                self.state = state;
                self.time = t_end;
                self.support_age = age0 + (t_end - t0);
                self.solver = solver;
                self.compute_outputs().map_err(|e| StepError::Discard(e.0))
            }
            Err(e) => Err(StepError::Discard(format!(
                "integration from t = {t} to {t_end} failed: {e}; state kept at t = {t}"
            ))),
        }
    }

    fn serialize(&self) -> Vec<u8> {
        let mut w = ByteWriter::default();
        w.u32(Self::STATE_VERSION);
        Self::serialize_params(&mut w, &self.params);
        for v in self.initial {
            w.f64(v);
        }
        w.f64(self.wind.speed).f64(self.wind.psi).f64(self.wind.phi);
        for v in self
            .support
            .displacement
            .iter()
            .chain(&self.support.velocity)
        {
            w.f64(*v);
        }
        w.f64(self.support_age);
        w.str(&self.table_param);
        w.bool(self.table.is_some());
        if let Some(t) = &self.table {
            t.write(&mut w);
        }
        w.f64(self.rel_tol);
        w.opt_f64(self.tolerance_from_master);
        w.u32(self.max_steps as u32)
            .f64(self.start_time)
            .f64(self.time);
        for v in self.state {
            w.f64(v);
        }
        w.f64(self.solver.h_next).bool(self.initialized);
        w.bytes
    }

    fn deserialize(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        let mut r = ByteReader::new(bytes);
        r.expect_version("model state version", Self::STATE_VERSION)?;
        let mut m = self.clone();
        m.params = Self::deserialize_params(&mut r)?;
        for v in m.initial.iter_mut() {
            *v = r.f64("initial state")?;
        }
        m.wind = Wind {
            speed: r.f64("U")?,
            psi: r.f64("psi")?,
            phi: r.f64("phi")?,
        };
        for v in m.support.displacement.iter_mut() {
            *v = r.f64("support displacement")?;
        }
        for v in m.support.velocity.iter_mut() {
            *v = r.f64("support velocity")?;
        }
        m.support_age = r.f64("support age")?;
        m.table_param = r.str("coefficient_table")?;
        m.table = if r.bool("table present")? {
            Some(Arc::new(DataFile::read(&mut r, AeroTable::parse)?))
        } else {
            None
        };
        m.rel_tol = r.f64("rel_tol")?;
        m.tolerance_from_master = r.opt_f64("tolerance")?;
        m.max_steps = i32::try_from(r.u32("max_steps")?).map_err(|_| "max_steps out of range")?;
        m.start_time = r.f64("start time")?;
        m.time = r.f64("time")?;
        for v in m.state.iter_mut() {
            *v = r.f64("state")?;
        }
        let h_next = r.f64("solver step")?;
        m.initialized = r.bool("initialized")?;
        r.finish()?;
        if m.initialized && m.table.is_none() {
            return Err("serialized state of an initialised model has no coefficient table".into());
        }
        if m.state.iter().chain(&m.initial).any(|v| !v.is_finite()) {
            return Err("serialized state contains non-finite values".into());
        }
        m.solver = Dopri5::new(m.effective_rtol(), m.atol());
        m.solver.h_next = h_next;
        if m.table.is_some() {
            m.compute_outputs()?;
        }
        *self = m;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn resources() -> PathBuf {
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("fmu/resources")
    }

    fn initialised() -> SectionModel {
        let mut m = SectionModel::new(Some(resources()));
        m.set_real(vr::Y0, 0.01).unwrap();
        m.set_real(vr::PSI, 0.6).unwrap();
        m.exit_initialization().unwrap();
        m
    }

    #[test]
    fn serialize_round_trip_restores_everything_and_continues_identically() {
        let mut a = initialised();
        a.do_step(0.0, 0.37).unwrap();
        let bytes = a.serialize();
        let mut b = SectionModel::new(None);
        b.deserialize(&bytes).unwrap();
        assert_eq!(b.serialize(), bytes);
        a.do_step(0.37, 1.0).unwrap();
        b.do_step(0.37, 1.0).unwrap();
        assert_eq!(a.state, b.state);
        assert_eq!(a.outputs, b.outputs);
    }

    #[test]
    fn corrupt_state_is_rejected_and_model_unchanged() {
        let a = initialised();
        let mut bytes = a.serialize();
        let mut b = initialised();
        b.set_real(vr::U, 3.0).unwrap();
        let before = b.serialize();
        assert!(b.deserialize(&bytes[..bytes.len() - 3]).is_err());
        bytes[0] = 99;
        assert!(b.deserialize(&bytes).unwrap_err().0.contains("version 99"));
        assert_eq!(b.serialize(), before);
    }

    #[test]
    fn invalid_values_are_rejected_with_the_variable_name() {
        let mut m = SectionModel::new(Some(resources()));
        let e = m.set_real(vr::MASS, -1.0).unwrap_err();
        assert!(e.0.starts_with("m = -1"), "{e}");
        assert_eq!(m.get_real(vr::MASS).unwrap(), 1.8);
        let e = m.set_real(vr::U, f64::NAN).unwrap_err();
        assert!(e.0.starts_with("U = NaN"), "{e}");
        let e = m.set_real(vr::ZETA_Y, f64::INFINITY).unwrap_err();
        assert!(e.0.contains("zeta_y"), "{e}");
        assert!(m.set_real(9999, 1.0).is_err());
    }

    #[test]
    fn missing_or_malformed_table_names_the_file() {
        let mut m = SectionModel::new(Some(resources()));
        m.set_string(vr::TABLE, "/nonexistent/coeffs.csv").unwrap();
        let e = m.exit_initialization().unwrap_err();
        assert!(e.0.contains("/nonexistent/coeffs.csv"), "{e}");
        let dir = std::env::temp_dir().join(format!("icedsection-test-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let bad = dir.join("bad.csv");
        std::fs::write(&bad, "alpha_deg,CD,CL,CM\n0,1,0,0\n90,1,oops,0\n").unwrap();
        m.set_string(vr::TABLE, &format!("file://{}", bad.display()))
            .unwrap();
        let e = m.exit_initialization().unwrap_err();
        assert!(e.0.contains(&format!("{}:3:", bad.display())), "{e}");
    }
}
