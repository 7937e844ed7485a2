//! The support tower (tower top) as an FMU model: the three oscillators of
//! [`icedsection_physics::tower`] driven by a section's reaction per unit length and a span's end
//! force, inputs held constant over a communication step. The six states (x, y, ẋ, ẏ, z, ż) are
//! one continuous view: the same right-hand side serves Model Exchange and the error-controlled
//! co-simulation step and, being linear, is its own exact directional derivative.

pub mod variables;

use std::f64::consts::TAU;
use std::path::PathBuf;

use icedsection_fmi::{Clock, CoSim, Continuous, ModelError};
use icedsection_physics::tower::TowerParams;

/// The continuous states (x, y, ẋ, ẏ, z, ż), in the order of the `der(·)` variables.
type States = [f64; 6];

#[derive(Debug, Clone)]
pub struct Tower {
    params: TowerParams,
    /// The section's reaction per unit length R_x, R_y [N/m].
    reaction: [f64; 2],
    /// Direct force inputs F_x, F_y, F_z [N].
    force: [f64; 3],
    initial: States,
    state: States,
    clock: Clock,
}

/// The support tower as an FMU model: co-simulation and Model Exchange from one continuous view.
pub type TowerModel = CoSim<Tower>;

/// A direction of the knowns: states, reactions and forces.
#[derive(Debug, Clone, Copy, Default)]
pub struct Direction {
    state: States,
    reaction: [f64; 2],
    force: [f64; 3],
}

/// The derivative of the states, their rates and the energy along a direction.
#[derive(Debug, Clone, Copy)]
pub struct Tangent {
    state: States,
    derivative: States,
    energy: f64,
}

/// (displacement, velocity) state indices and the frequency index of x, y, z.
const AXES: [(usize, usize, usize); 3] = [(0, 2, 0), (1, 3, 1), (4, 5, 2)];

impl Tower {
    /// ṡ for the states `s` under the reactions `r` and direct forces `f`.
    fn rhs(&self, s: &[f64], r: [f64; 2], f: [f64; 3]) -> States {
        self.params.rhs(s, r, f)
    }

    /// The oscillators' mechanical energy Σ ½ M (u̇² + ω² u²) over x, y, z (kinetic plus the
    /// spring's, of M ü + 2ζMωu̇ + Mω²u = F in [`icedsection_physics::tower`]): its rate is
    /// Σ F u̇ − 2ζMω u̇², the loads' power less the damping's.
    fn energy(&self, s: &States) -> f64 {
        let m = self.params.mass;
        AXES.iter()
            .map(|&(u, v, f)| {
                let w = TAU * self.params.frequency[f];
                0.5 * m * (s[v] * s[v] + w * w * s[u] * s[u])
            })
            .sum()
    }

    /// The energy's derivative along the state direction `d`.
    fn energy_tangent(&self, d: &States) -> f64 {
        let (m, s) = (self.params.mass, &self.state);
        AXES.iter()
            .map(|&(u, v, f)| {
                let w = TAU * self.params.frequency[f];
                m * (s[v] * d[v] + w * w * s[u] * d[u])
            })
            .sum()
    }
}

impl Continuous for Tower {
    fn new(_resources: Option<PathBuf>) -> Self {
        Self {
            params: TowerParams {
                mass: 0.0,
                frequency: [0.0; 3],
                damping_ratio: [0.0; 3],
                span_length: 0.0,
            },
            reaction: [0.0; 2],
            force: [0.0; 3],
            initial: [0.0; 6],
            state: [0.0; 6],
            clock: Clock::default(),
        }
    }

    fn clock(&self) -> &Clock {
        &self.clock
    }

    fn clock_mut(&mut self) -> &mut Clock {
        &mut self.clock
    }

    /// Before initialisation the state is the initial one (what Initialization Mode reads).
    fn update_outputs(&mut self) -> Result<(), ModelError> {
        if !self.clock.initialized {
            self.params
                .validate()
                .map_err(|e| ModelError(e.to_string()))?;
            self.state = self.initial;
        }
        Ok(())
    }

    fn exit_initialization(&mut self) -> Result<Vec<String>, ModelError> {
        self.params
            .validate()
            .map_err(|e| ModelError(e.to_string()))?;
        self.state = self.initial;
        self.clock.time = self.clock.start_time;
        self.clock.initialized = true;
        Ok(vec![self.clock.describe()])
    }

    fn states(&self) -> Vec<f64> {
        self.state.to_vec()
    }

    /// 1 mm and 1 mm/s scaled by the natural frequencies.
    fn nominals(&self) -> Vec<f64> {
        let p = &self.params;
        let w_h = TAU * p.frequency[0].max(p.frequency[1]);
        let w_z = TAU * p.frequency[2];
        let a = 1e-3;
        vec![a, a, a * w_h, a * w_h, a, a * w_z]
    }

    /// Inputs are held constant over a communication step.
    fn derivatives_at(&self, _t: f64, x: &[f64]) -> Option<Vec<f64>> {
        Some(self.rhs(x, self.reaction, self.force).to_vec())
    }

    fn set_point(&mut self, t: f64, x: &[f64], _advance_inputs: bool) {
        self.clock.time = t;
        self.state.copy_from_slice(x);
    }

    fn direction(&self) -> Direction {
        Direction::default()
    }

    /// Linear and homogeneous: the right-hand side of the direction.
    fn tangent(&self, d: &Direction) -> Result<Tangent, ModelError> {
        Ok(Tangent {
            state: d.state,
            derivative: self.rhs(&d.state, d.reaction, d.force),
            energy: self.energy_tangent(&d.state),
        })
    }

    /// 4: the variables' values written by the table.
    const STATE_VERSION: u32 = 4;
}

#[cfg(test)]
mod tests {
    use super::variables::vr;
    use super::*;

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
        // A state of an older layout is refused with its version named (the first four bytes).
        let mut v1 = bytes.clone();
        v1[0..4].copy_from_slice(&2u32.to_le_bytes());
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
