//! A support (tower top) for co-simulation with the section FMU: two uncoupled single-DOF
//! oscillators M ẍ + 2ζMω ẋ + Mω² x = L_span R_x (and likewise in y), where R is the reaction
//! per unit length the section transmits through its springs (its outputs R_x, R_y). Inputs are
//! held constant over a communication step.

pub mod variables;

use std::f64::consts::TAU;
use std::path::PathBuf;

use crate::fmi2::bytes::{ByteReader, ByteWriter};
use crate::fmi2::clock::Clock;
use crate::fmi2::model::{check_finite, variable_name, Model, ModelError, ModelInfo, StepError};
use crate::solver::{check_rel_tol, Dopri5};
use variables::vr;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TowerParams {
    pub mass: f64,
    pub frequency: [f64; 2],
    pub damping_ratio: [f64; 2],
    pub span_length: f64,
}

impl TowerParams {
    fn validate(&self) -> Result<(), ModelError> {
        for (name, v) in [
            ("M", self.mass),
            ("f_x", self.frequency[0]),
            ("f_y", self.frequency[1]),
            ("span_length", self.span_length),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(format!("{name} = {v} is invalid: must be finite and > 0").into());
            }
        }
        for (name, v) in [
            ("zeta_x", self.damping_ratio[0]),
            ("zeta_y", self.damping_ratio[1]),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(format!("{name} = {v} is invalid: must be finite and >= 0").into());
            }
        }
        Ok(())
    }

    /// ṡ for s = (x, y, ẋ, ẏ) under the constant reaction `r` per unit length.
    pub fn derivative(&self, s: &[f64; 4], r: [f64; 2]) -> [f64; 4] {
        let mut ds = [s[2], s[3], 0.0, 0.0];
        for i in 0..2 {
            let w = TAU * self.frequency[i];
            ds[2 + i] = self.span_length * r[i] / self.mass
                - 2.0 * self.damping_ratio[i] * w * s[2 + i]
                - w * w * s[i];
        }
        ds
    }
}

#[derive(Debug, Clone)]
pub struct TowerModel {
    params: TowerParams,
    reaction: [f64; 2],
    initial: [f64; 4],
    state: [f64; 4],
    clock: Clock,
    solver: Dopri5<[f64; 4]>,
}

impl TowerModel {
    const STATE_VERSION: u32 = 1;

    fn rtol(&self) -> f64 {
        self.clock.rtol()
    }

    fn new_solver(&self) -> Dopri5<[f64; 4]> {
        let rtol = self.rtol();
        let w = TAU * self.params.frequency[0].max(self.params.frequency[1]);
        let a = 1e-6 * rtol;
        Dopri5::new(rtol, [a, a, a * w, a * w])
    }
}

impl Model for TowerModel {
    fn info() -> &'static ModelInfo {
        &variables::INFO
    }

    fn new(_resources: Option<PathBuf>) -> Self {
        Self {
            params: TowerParams {
                mass: 500.0,
                frequency: [2.0, 2.0],
                damping_ratio: [0.02, 0.02],
                span_length: 100.0,
            },
            reaction: [0.0; 2],
            initial: [0.0; 4],
            state: [0.0; 4],
            clock: Clock::new(1e-8),
            solver: Dopri5::new(1e-8, [0.0; 4]),
        }
    }

    fn get_real(&self, r: u32) -> Result<f64, ModelError> {
        let p = &self.params;
        Ok(match r {
            vr::R_X | vr::R_Y => self.reaction[(r - vr::R_X) as usize],
            vr::X..=vr::VY => self.state[(r - vr::X) as usize],
            vr::MASS => p.mass,
            vr::F_X | vr::F_Y => p.frequency[(r - vr::F_X) as usize],
            vr::ZETA_X | vr::ZETA_Y => p.damping_ratio[(r - vr::ZETA_X) as usize],
            vr::SPAN => p.span_length,
            vr::X0..=vr::VY0 => self.initial[(r - vr::X0) as usize],
            vr::REL_TOL => self.clock.rel_tol,
            _ => return Err(format!("no Real variable with value reference {r}").into()),
        })
    }

    fn set_real(&mut self, r: u32, v: f64) -> Result<(), ModelError> {
        let name = variable_name(variables::VARIABLES, r);
        match r {
            vr::R_X | vr::R_Y => self.reaction[(r - vr::R_X) as usize] = check_finite(name, v)?,
            vr::X0..=vr::VY0 => {
                let i = (r - vr::X0) as usize;
                self.initial[i] = check_finite(name, v)?;
                if !self.clock.initialized {
                    self.state[i] = self.initial[i];
                }
            }
            vr::REL_TOL => self.clock.rel_tol = check_rel_tol(v)?,
            _ => {
                let mut p = self.params;
                let slot = match r {
                    vr::MASS => &mut p.mass,
                    vr::F_X | vr::F_Y => &mut p.frequency[(r - vr::F_X) as usize],
                    vr::ZETA_X | vr::ZETA_Y => &mut p.damping_ratio[(r - vr::ZETA_X) as usize],
                    vr::SPAN => &mut p.span_length,
                    _ => return Err(format!("Real variable {r} ({name}) cannot be set").into()),
                };
                *slot = v;
                p.validate()?;
                self.params = p;
            }
        }
        Ok(())
    }

    fn setup_experiment(&mut self, tolerance: Option<f64>, start_time: f64) {
        self.clock.setup(tolerance, start_time);
    }

    fn update_outputs(&mut self) -> Result<(), ModelError> {
        // Outputs are states: nothing to compute.
        self.params.validate()
    }

    fn exit_initialization(&mut self) -> Result<Vec<String>, ModelError> {
        self.params.validate()?;
        self.state = self.initial;
        self.clock.time = self.clock.start_time;
        self.solver = self.new_solver();
        self.clock.initialized = true;
        Ok(vec![format!(
            "initialised at t = {} with rtol = {:e}",
            self.clock.time,
            self.rtol()
        )])
    }

    fn time(&self) -> f64 {
        self.clock.time
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<(), StepError> {
        let (p, r) = (self.params, self.reaction);
        let mut solver = self.solver;
        match solver.integrate(
            |_, s| Some(p.derivative(s, r)),
            self.clock.time,
            self.state,
            t + h,
        ) {
            Ok((state, _)) => {
                self.state = state;
                self.clock.time = t + h;
                self.solver = solver;
                Ok(())
            }
            Err(e) => Err(StepError::Discard(format!(
                "integration from t = {t} to {} failed: {e}; state kept at t = {t}",
                t + h
            ))),
        }
    }

    fn serialize(&self) -> Vec<u8> {
        let mut w = ByteWriter::default();
        let p = &self.params;
        w.u32(Self::STATE_VERSION).f64(p.mass);
        for i in 0..2 {
            w.f64(p.frequency[i])
                .f64(p.damping_ratio[i])
                .f64(self.reaction[i]);
        }
        w.f64(p.span_length);
        for v in self.initial.iter().chain(&self.state) {
            w.f64(*v);
        }
        self.clock.write(&mut w, self.solver.h_next);
        w.bytes
    }

    fn deserialize(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        let mut r = ByteReader::new(bytes);
        r.expect_version("model state version", Self::STATE_VERSION)?;
        let mut m = self.clone();
        m.params.mass = r.f64("M")?;
        for i in 0..2 {
            m.params.frequency[i] = r.f64("frequency")?;
            m.params.damping_ratio[i] = r.f64("damping ratio")?;
            m.reaction[i] = r.f64("reaction")?;
        }
        m.params.span_length = r.f64("span_length")?;
        for v in m.initial.iter_mut().chain(m.state.iter_mut()) {
            *v = r.f64("state")?;
        }
        let (clock, h_next) = Clock::read(&mut r)?;
        m.clock = clock;
        r.finish()?;
        m.params.validate()?;
        m.solver = m.new_solver();
        m.solver.h_next = h_next;
        *self = m;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn constant_reaction_gives_the_static_deflection_and_damped_frequency() {
        let mut m = TowerModel::new(None);
        m.set_real(vr::R_X, 10.0).unwrap();
        m.exit_initialization().unwrap();
        let p = m.params;
        let w = TAU * p.frequency[0];
        let x_static = p.span_length * 10.0 / (p.mass * w * w);
        // Step response of a damped oscillator from rest: x(t) = x_s (1 − e^{−ζωt}(cos ω_d t +
        // ζ/√(1−ζ²) sin ω_d t)).
        let z = p.damping_ratio[0];
        let wd = w * (1.0 - z * z).sqrt();
        let mut t = 0.0;
        for _ in 0..300 {
            m.do_step(t, 0.01).unwrap();
            t += 0.01;
            let exact = x_static
                * (1.0
                    - (-z * w * t).exp()
                        * ((wd * t).cos() + z / (1.0 - z * z).sqrt() * (wd * t).sin()));
            assert!(
                (m.get_real(vr::X).unwrap() - exact).abs() < 1e-7 * x_static,
                "t = {t}"
            );
        }
        assert_eq!(m.get_real(vr::Y).unwrap(), 0.0);
    }

    #[test]
    fn serialize_round_trip_and_bad_parameters() {
        let mut m = TowerModel::new(None);
        m.set_real(vr::R_Y, -3.0).unwrap();
        m.exit_initialization().unwrap();
        m.do_step(0.0, 0.3).unwrap();
        let bytes = m.serialize();
        let mut n = TowerModel::new(None);
        n.deserialize(&bytes).unwrap();
        assert_eq!(n.serialize(), bytes);
        assert!(n.deserialize(&bytes[..bytes.len() - 1]).is_err());
        let e = n.set_real(vr::MASS, 0.0).unwrap_err();
        assert!(e.0.starts_with("M = 0"), "{e}");
        assert!(n.set_real(vr::R_X, f64::NAN).unwrap_err().0.contains("R_x"));
    }
}
