//! A support (tower top) for co-simulation with the section or the span FMU: three uncoupled
//! single-DOF oscillators
//! ```text
//! M ẍ + 2ζ_x M ω_x ẋ + M ω_x² x = L_span R_x + F_x      (likewise y)
//! M z̈ + 2ζ_z M ω_z ż + M ω_z² z = F_z                    (z up)
//! ```
//! where R is the reaction per unit length the section transmits through its springs (its outputs
//! R_x, R_y) and F a force applied directly (a span's end force F_A_*, F_B_*). Inputs are held
//! constant over a communication step. The six states (x, y, ẋ, ẏ, z, ż) are one continuous
//! view ([`Continuous`]): the same right-hand side serves Model Exchange and the error-controlled
//! co-simulation step, and, being linear, is its own exact directional derivative.

pub mod variables;

use std::f64::consts::TAU;
use std::path::PathBuf;

use crate::fmi2::bytes::{ByteReader, ByteWriter};
use crate::fmi2::clock::Clock;
use crate::fmi2::continuous::{not_a_known, CoSim, Continuous};
use crate::fmi2::model::{check_finite, variable_name, ModelError, ModelInfo};
use crate::solver::check_rel_tol;
use variables::vr;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TowerParams {
    pub mass: f64,
    /// Natural frequencies along x, y, z [Hz].
    pub frequency: [f64; 3],
    /// Damping ratios along x, y, z.
    pub damping_ratio: [f64; 3],
    pub span_length: f64,
}

impl TowerParams {
    fn validate(&self) -> Result<(), ModelError> {
        for (name, v) in [
            ("M", self.mass),
            ("f_x", self.frequency[0]),
            ("f_y", self.frequency[1]),
            ("f_z", self.frequency[2]),
            ("span_length", self.span_length),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(format!("{name} = {v} is invalid: must be finite and > 0").into());
            }
        }
        for (name, v) in [
            ("zeta_x", self.damping_ratio[0]),
            ("zeta_y", self.damping_ratio[1]),
            ("zeta_z", self.damping_ratio[2]),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(format!("{name} = {v} is invalid: must be finite and >= 0").into());
            }
        }
        Ok(())
    }

    /// Acceleration along direction `i` (0 = x, 1 = y, 2 = z) at displacement `u`, velocity `v`
    /// under the total force `force` [N].
    fn acceleration(&self, i: usize, u: f64, v: f64, force: f64) -> f64 {
        let w = TAU * self.frequency[i];
        force / self.mass - 2.0 * self.damping_ratio[i] * w * v - w * w * u
    }

    /// Total horizontal force [N]: span_length · R + F along x and y.
    pub fn horizontal_force(&self, r: [f64; 2], f: [f64; 3]) -> [f64; 2] {
        [0, 1].map(|i| self.span_length * r[i] + f[i])
    }

    /// ṡ for s = (x, y, ẋ, ẏ) under the constant horizontal force `force` [N].
    pub fn derivative(&self, s: &[f64; 4], force: [f64; 2]) -> [f64; 4] {
        let mut ds = [s[2], s[3], 0.0, 0.0];
        for i in 0..2 {
            ds[2 + i] = self.acceleration(i, s[i], s[2 + i], force[i]);
        }
        ds
    }

    /// ṡ for s = (z, ż) under the constant vertical force `force` [N].
    pub fn derivative_z(&self, s: &[f64; 2], force: f64) -> [f64; 2] {
        [s[1], self.acceleration(2, s[0], s[1], force)]
    }
}

/// The continuous states (x, y, ẋ, ẏ, z, ż), in the order of the `der(·)` variables.
type States = [f64; 6];

#[derive(Debug, Clone)]
pub struct Tower {
    params: TowerParams,
    reaction: [f64; 2],
    /// Direct force inputs F_x, F_y, F_z [N].
    force: [f64; 3],
    initial: States,
    state: States,
    clock: Clock,
}

/// The support tower as an FMI model: co-simulation and Model Exchange from one continuous view.
pub type TowerModel = CoSim<Tower>;

impl Tower {
    /// 3: one continuous state vector (x, y, ẋ, ẏ, z, ż), the solver step kept by `CoSim`.
    const STATE_VERSION: u32 = 3;

    /// ṡ for the states `s` under the reactions `r` and direct forces `f`. Linear and homogeneous
    /// in (s, r, f), so it is also its own exact directional derivative.
    fn rhs(p: &TowerParams, s: &[f64], r: [f64; 2], f: [f64; 3]) -> States {
        let h = p.derivative(
            &[s[0], s[1], s[2], s[3]],
            p.horizontal_force(r, [f[0], f[1], 0.0]),
        );
        let z = p.derivative_z(&[s[4], s[5]], f[2]);
        [h[0], h[1], h[2], h[3], z[0], z[1]]
    }
}

impl Continuous for Tower {
    fn info() -> &'static ModelInfo {
        &variables::INFO
    }

    fn new(_resources: Option<PathBuf>) -> Self {
        Self {
            params: TowerParams {
                mass: 500.0,
                frequency: [2.0, 2.0, 2.0],
                damping_ratio: [0.02, 0.02, 0.02],
                span_length: 100.0,
            },
            reaction: [0.0; 2],
            force: [0.0; 3],
            initial: [0.0; 6],
            state: [0.0; 6],
            clock: Clock::new(1e-8),
        }
    }

    fn get_real(&self, r: u32) -> Result<f64, ModelError> {
        let p = &self.params;
        Ok(match r {
            vr::R_X | vr::R_Y => self.reaction[(r - vr::R_X) as usize],
            vr::FORCE_X..=vr::FORCE_Z => self.force[(r - vr::FORCE_X) as usize],
            vr::X..=vr::VZ => self.state[(r - vr::X) as usize],
            vr::DER_X..=vr::DER_VZ => {
                Self::rhs(p, &self.state, self.reaction, self.force)[(r - vr::DER_X) as usize]
            }
            vr::MASS => p.mass,
            vr::F_X | vr::F_Y => p.frequency[(r - vr::F_X) as usize],
            vr::F_Z => p.frequency[2],
            vr::ZETA_X | vr::ZETA_Y => p.damping_ratio[(r - vr::ZETA_X) as usize],
            vr::ZETA_Z => p.damping_ratio[2],
            vr::SPAN => p.span_length,
            vr::X0..=vr::VZ0 => self.initial[(r - vr::X0) as usize],
            vr::REL_TOL => self.clock.rel_tol,
            _ => return Err(format!("no Real variable with value reference {r}").into()),
        })
    }

    fn set_real(&mut self, r: u32, v: f64) -> Result<(), ModelError> {
        let name = variable_name(variables::VARIABLES, r);
        match r {
            vr::R_X | vr::R_Y => self.reaction[(r - vr::R_X) as usize] = check_finite(name, v)?,
            vr::FORCE_X..=vr::FORCE_Z => {
                self.force[(r - vr::FORCE_X) as usize] = check_finite(name, v)?;
            }
            vr::X0..=vr::VZ0 => {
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
                    vr::F_Z => &mut p.frequency[2],
                    vr::ZETA_X | vr::ZETA_Y => &mut p.damping_ratio[(r - vr::ZETA_X) as usize],
                    vr::ZETA_Z => &mut p.damping_ratio[2],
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
        // Outputs are states, derivatives are computed when read: nothing to cache.
        self.params.validate()
    }

    fn exit_initialization(&mut self) -> Result<Vec<String>, ModelError> {
        self.params.validate()?;
        self.state = self.initial;
        self.clock.time = self.clock.start_time;
        self.clock.initialized = true;
        Ok(vec![self.clock.describe()])
    }

    fn time(&self) -> f64 {
        self.clock.time
    }

    fn states(&self) -> Vec<f64> {
        self.state.to_vec()
    }

    /// 1 mm and 1 mm/s scaled by the natural frequencies (the tolerance scale of state version 2).
    fn nominals(&self) -> Vec<f64> {
        let p = &self.params;
        let w_h = TAU * p.frequency[0].max(p.frequency[1]);
        let w_z = TAU * p.frequency[2];
        let a = 1e-3;
        vec![a, a, a * w_h, a * w_h, a, a * w_z]
    }

    fn rtol(&self) -> f64 {
        self.clock.rtol()
    }

    fn max_steps(&self) -> usize {
        100_000
    }

    /// Inputs are held constant over a communication step.
    fn derivatives_at(&self, _t: f64, x: &[f64]) -> Option<Vec<f64>> {
        Some(Self::rhs(&self.params, x, self.reaction, self.force).to_vec())
    }

    fn set_point(&mut self, t: f64, x: &[f64], _advance_inputs: bool) {
        self.clock.time = t;
        self.state.copy_from_slice(x);
    }

    fn directional_derivative(&self, seeds: &[(u32, f64)]) -> Result<Vec<(u32, f64)>, ModelError> {
        let (mut ds, mut dr, mut df) = ([0.0; 6], [0.0; 2], [0.0; 3]);
        for &(known, seed) in seeds {
            match known {
                vr::X..=vr::VZ => ds[(known - vr::X) as usize] += seed,
                vr::R_X | vr::R_Y => dr[(known - vr::R_X) as usize] += seed,
                vr::FORCE_X..=vr::FORCE_Z => df[(known - vr::FORCE_X) as usize] += seed,
                _ => return Err(not_a_known(&variables::INFO, known)),
            }
        }
        let d_der = Self::rhs(&self.params, &ds, dr, df);
        Ok((0..6)
            .map(|i| (vr::X + i as u32, ds[i]))
            .chain((0..6).map(|i| (vr::DER_X + i as u32, d_der[i])))
            .collect())
    }

    fn serialize(&self) -> Vec<u8> {
        let mut w = ByteWriter::default();
        let p = &self.params;
        w.u32(Self::STATE_VERSION).f64(p.mass);
        for i in 0..3 {
            w.f64(p.frequency[i]).f64(p.damping_ratio[i]);
        }
        w.f64(p.span_length);
        for v in self
            .reaction
            .iter()
            .chain(&self.force)
            .chain(&self.initial)
            .chain(&self.state)
        {
            w.f64(*v);
        }
        self.clock.write(&mut w);
        w.bytes
    }

    fn deserialize(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        let mut r = ByteReader::new(bytes);
        r.expect_version("model state version", Self::STATE_VERSION)?;
        let mut m = self.clone();
        m.params.mass = r.f64("M")?;
        for i in 0..3 {
            m.params.frequency[i] = r.f64("frequency")?;
            m.params.damping_ratio[i] = r.f64("damping ratio")?;
        }
        m.params.span_length = r.f64("span_length")?;
        for v in m
            .reaction
            .iter_mut()
            .chain(m.force.iter_mut())
            .chain(m.initial.iter_mut())
            .chain(m.state.iter_mut())
        {
            *v = r.f64("state")?;
        }
        let clock = Clock::read(&mut r)?;
        m.clock = clock;
        r.finish()?;
        m.params.validate()?;
        *self = m;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi2::model::Model;

    #[test]
    fn constant_reaction_gives_the_static_deflection_and_damped_frequency() {
        let mut m = TowerModel::new(None);
        m.set_real(vr::R_X, 10.0).unwrap();
        m.exit_initialization().unwrap();
        let p = m.inner().params;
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
        m.set_real(vr::FORCE_Z, -800.0).unwrap();
        m.set_real(vr::ZETA_Z, 0.07).unwrap();
        m.exit_initialization().unwrap();
        m.do_step(0.0, 0.3).unwrap();
        let bytes = m.serialize();
        let mut n = TowerModel::new(None);
        n.deserialize(&bytes).unwrap();
        assert_eq!(n.serialize(), bytes);
        // The restored instance continues exactly like the original.
        m.do_step(0.3, 0.2).unwrap();
        n.do_step(0.3, 0.2).unwrap();
        for r in [vr::X, vr::Y, vr::Z, vr::VZ] {
            assert_eq!(m.get_real(r).unwrap(), n.get_real(r).unwrap());
        }
        assert!(m.get_real(vr::Z).unwrap() < 0.0);
        // A version-2 state (separate x-y and z solvers) is refused with its version named: the
        // model's bytes follow the 8-byte length of the blob `CoSim` wraps them in.
        let mut v1 = bytes.clone();
        v1[8..12].copy_from_slice(&2u32.to_le_bytes());
        assert!(n.deserialize(&v1).unwrap_err().0.contains("version"));
        assert!(n.deserialize(&bytes[..bytes.len() - 1]).is_err());
        let e = n.set_real(vr::MASS, 0.0).unwrap_err();
        assert!(e.0.starts_with("M = 0"), "{e}");
        assert!(n.set_real(vr::R_X, f64::NAN).unwrap_err().0.contains("R_x"));
        for (r, v, prefix) in [
            (vr::F_Z, 0.0, "f_z = 0"),
            (vr::ZETA_Z, -0.1, "zeta_z = -0.1"),
            (vr::FORCE_Z, f64::INFINITY, "F_z = inf"),
            (vr::Z0, f64::NAN, "z0 = NaN"),
        ] {
            let e = n.set_real(r, v).unwrap_err();
            assert!(e.0.starts_with(prefix), "{e}");
        }
        assert_eq!(
            n.get_real(vr::F_Z).unwrap(),
            2.0,
            "a rejected value is not applied"
        );
    }

    /// Runs `steps` steps of `h` and returns (t, x, y, z) after each.
    fn run(m: &mut TowerModel, steps: usize, h: f64) -> Vec<[f64; 4]> {
        let mut t = 0.0;
        (0..steps)
            .map(|_| {
                m.do_step(t, h).unwrap();
                t += h;
                let g = |r| m.get_real(r).unwrap();
                [t, g(vr::X), g(vr::Y), g(vr::Z)]
            })
            .collect()
    }

    #[test]
    fn constant_vertical_force_gives_the_static_deflection() {
        let mut m = TowerModel::new(None);
        for (r, v) in [(vr::MASS, 2000.0), (vr::F_Z, 3.0), (vr::ZETA_Z, 0.5)] {
            m.set_real(r, v).unwrap();
        }
        let weight = -1765.8;
        m.set_real(vr::FORCE_Z, weight).unwrap();
        m.exit_initialization().unwrap();
        let w = TAU * 3.0;
        let z_static = weight / (2000.0 * w * w);
        let last = *run(&mut m, 1000, 0.01).last().unwrap();
        // ζ = 0.5 at 3 Hz: the transient is e^{-94} after 10 s.
        assert!(
            (last[3] - z_static).abs() < 1e-9 * z_static.abs(),
            "{last:?}"
        );
        assert!((z_static + 2.485e-3).abs() < 1e-6, "{z_static}");
        assert_eq!((last[1], last[2]), (0.0, 0.0), "x and y stay at rest");
        assert!(m.get_real(vr::VZ).unwrap().abs() < 1e-12);
    }

    #[test]
    fn free_decay_in_z_has_the_damped_frequency_and_logarithmic_decrement() {
        let mut m = TowerModel::new(None);
        let (f, zeta) = (2.5, 0.03);
        for (r, v) in [(vr::F_Z, f), (vr::ZETA_Z, zeta), (vr::Z0, 0.01)] {
            m.set_real(r, v).unwrap();
        }
        m.exit_initialization().unwrap();
        let h = 1e-3;
        let z: Vec<[f64; 2]> = run(&mut m, 8000, h).iter().map(|r| [r[0], r[3]]).collect();
        // Upward zero crossings (linear interpolation) give the damped period.
        let crossings: Vec<f64> = z
            .windows(2)
            .filter(|w| w[0][1] < 0.0 && w[1][1] >= 0.0)
            .map(|w| w[0][0] + h * w[0][1] / (w[0][1] - w[1][1]))
            .collect();
        let n = crossings.len() - 1;
        let period = (crossings[n] - crossings[0]) / n as f64;
        let wd = TAU * f * (1.0 - zeta * zeta).sqrt();
        assert!((TAU / period - wd).abs() < 1e-5 * wd, "{period}");
        // Successive maxima: ln(z_k / z_{k+1}) = 2πζ/√(1−ζ²).
        let peaks: Vec<f64> = z
            .windows(3)
            .filter(|w| w[1][1] > w[0][1] && w[1][1] >= w[2][1])
            .map(|w| w[1][1])
            .collect();
        let decrement = (peaks[0] / peaks[peaks.len() - 1]).ln() / (peaks.len() - 1) as f64;
        let expected = TAU * zeta / (1.0 - zeta * zeta).sqrt();
        assert!(
            (decrement - expected).abs() < 1e-3 * expected,
            "{decrement}"
        );
        assert!(peaks.len() > 15);
    }

    #[test]
    fn direct_forces_add_to_the_reaction_and_z_does_not_touch_x_y() {
        let base = |m: &mut TowerModel| {
            m.set_real(vr::R_X, 10.0).unwrap();
            m.set_real(vr::R_Y, -4.0).unwrap();
        };
        let mut a = TowerModel::new(None);
        base(&mut a);
        a.exit_initialization().unwrap();
        let ra = run(&mut a, 200, 0.01);
        // A vertical force, a vertical initial condition and another f_z leave x, y unchanged
        // to the integration tolerance (one error-controlled solver carries all six states).
        let mut b = TowerModel::new(None);
        base(&mut b);
        for (r, v) in [(vr::FORCE_Z, -900.0), (vr::Z0, 0.02), (vr::F_Z, 7.0)] {
            b.set_real(r, v).unwrap();
        }
        b.exit_initialization().unwrap();
        let rb = run(&mut b, 200, 0.01);
        let scale = ra.iter().map(|p| p[1].abs()).fold(0.0, f64::max);
        for (p, q) in ra.iter().zip(&rb) {
            assert!((p[1] - q[1]).abs() < 1e-7 * scale && (p[2] - q[2]).abs() < 1e-7 * scale);
            assert_eq!(p[3], 0.0);
        }
        assert!(rb.iter().any(|r| r[3] != 0.0));
        // F_x = span_length * R_x drives x like the reaction does (100 m * 10 N/m = 1000 N).
        let mut c = TowerModel::new(None);
        c.set_real(vr::FORCE_X, 1000.0).unwrap();
        c.set_real(vr::FORCE_Y, -400.0).unwrap();
        c.exit_initialization().unwrap();
        let rc = run(&mut c, 200, 0.01);
        for (p, q) in ra.iter().zip(&rc) {
            assert_eq!((p[1], p[2]), (q[1], q[2]));
        }
        // Both together: the sum (100 m * 5 N/m + 500 N, 100 m * (-2 N/m) - 200 N, both exact).
        let mut d = TowerModel::new(None);
        for (r, v) in [
            (vr::R_X, 5.0),
            (vr::FORCE_X, 500.0),
            (vr::R_Y, -2.0),
            (vr::FORCE_Y, -200.0),
        ] {
            d.set_real(r, v).unwrap();
        }
        d.exit_initialization().unwrap();
        let rd = run(&mut d, 200, 0.01);
        assert_eq!(ra, rd);
    }
}
