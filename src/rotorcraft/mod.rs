//! The tethered rotorcraft as an FMU model: the linear 2DOF equations of the seed's Eq. (24) for
//! flat hover in still air, in seconds (t = τ m̂/Ω):
//!
//! ```text
//! M ẍ + C ẋ + K x = F u,   x = (θ, α_c), u = (Δθ0, Δζ),
//! M = [m](m̂/Ω)², C = [c] m̂/Ω, K = m̂[k], F = m̂[f]   (physics::rotorcraft::dimensional)
//! ```
//!
//! integrated as ż = A z + B u (z = (θ, α_c, θ̇, α̇_c)) by the project's Dormand–Prince 5(4)
//! solver, inputs held over a communication step. Outputs: the state, the cable-force
//! perturbation ΔF_c (Eq. 23 via Eqs. 21–22), the displacements Δx, Δz of the centre of gravity
//! (Eqs. 7–8) and the largest real part of the eigenvalues.

pub mod variables;

use std::path::PathBuf;

use nalgebra::{Matrix2, SMatrix};

use crate::fmi2::bytes::{ByteReader, ByteWriter};
use crate::fmi2::clock::Clock;
use crate::fmi2::continuous::{not_a_known, CoSim, Continuous};
use crate::fmi2::model::{check_finite, no_variable, variable_name, ModelError, ModelInfo};
use crate::physics::atmosphere::standard_atmosphere;
use crate::physics::rotorcraft::{
    cable_force, dimensional, displacement, matrices, Derivatives, Equilibrium, Rotorcraft,
};
use crate::solver::check_rel_tol;
use variables::vr;

/// The linear model of one parameter set, in seconds.
#[derive(Debug, Clone, PartialEq)]
pub struct Linear {
    pub eq: Equilibrium,
    pub derivatives: Derivatives,
    /// ż = A z + B u.
    pub a: SMatrix<f64, 4, 4>,
    pub b: SMatrix<f64, 4, 2>,
    /// ρ s A_r Ω² R² [N], R [m], m̂/Ω [s].
    pub force_unit: f64,
    pub radius: f64,
    pub time_unit: f64,
    /// Eigenvalues λ [1/s] (= roots s of Eq. 25 divided by m̂/Ω), decreasing real part.
    pub eigenvalues: Vec<nalgebra::Complex<f64>>,
}

impl Linear {
    /// Hover matrices for `p` with tailplane control derivatives `tail` = (x_ζ, z_ζ, m_ζ).
    pub fn new(p: &Rotorcraft, tail: [f64; 3]) -> Result<Self, String> {
        p.validate().map_err(|e| e.to_string())?;
        let (eq, derivatives) = p.hover_case(tail);
        let mats = matrices(&eq, &derivatives);
        let dim = dimensional(&mats, p.omega);
        let m_inv = dim
            .m
            .try_inverse()
            .ok_or("the mass matrix [m] of Eq. 24 is singular")?;
        let (mk, mc, mf) = (m_inv * dim.k, m_inv * dim.c, m_inv * dim.f);
        let mut a = SMatrix::<f64, 4, 4>::zeros();
        let mut b = SMatrix::<f64, 4, 2>::zeros();
        for i in 0..2 {
            a[(i, i + 2)] = 1.0;
            for j in 0..2 {
                a[(i + 2, j)] = -mk[(i, j)];
                a[(i + 2, j + 2)] = -mc[(i, j)];
                b[(i + 2, j)] = mf[(i, j)];
            }
        }
        let sc = p.scaling();
        let eigenvalues = crate::stability::tether::roots(&mats)
            .map_err(|e| e.to_string())?
            .into_iter()
            .map(|s| s / sc.time_unit)
            .collect();
        Ok(Self {
            eq,
            derivatives,
            a,
            b,
            force_unit: sc.force_unit,
            radius: p.radius,
            time_unit: sc.time_unit,
            eigenvalues,
        })
    }

    pub fn derivative(&self, z: &[f64; 4], u: [f64; 2]) -> [f64; 4] {
        let zd = self.a * SMatrix::<f64, 4, 1>::from_column_slice(z)
            + self.b * SMatrix::<f64, 2, 1>::new(u[0], u[1]);
        [zd[0], zd[1], zd[2], zd[3]]
    }

    /// (ΔF_c [N], Δx [m], Δz [m]) at state `z` under inputs `u`.
    pub fn outputs(&self, z: &[f64; 4], u: [f64; 2]) -> [f64; 3] {
        let zd = self.derivative(z, u);
        let tu = self.time_unit;
        let f_c = cable_force(
            &self.eq,
            &self.derivatives,
            [z[0], z[1]],
            [z[2] * tu, z[3] * tu],
            [zd[2] * tu * tu, zd[3] * tu * tu],
            u,
        );
        let d = displacement(&self.eq, z[0], z[1]);
        [
            f_c * self.force_unit,
            d[0] * self.radius,
            d[1] * self.radius,
        ]
    }

    /// max Re λ [1/s].
    pub fn growth_rate(&self) -> f64 {
        self.eigenvalues
            .iter()
            .map(|l| l.re)
            .fold(f64::NEG_INFINITY, f64::max)
    }

    /// The dimensional second-order matrices (for tests and documentation).
    pub fn second_order(&self) -> (Matrix2<f64>, Matrix2<f64>, Matrix2<f64>) {
        let mut mk = Matrix2::zeros();
        let mut mc = Matrix2::zeros();
        for i in 0..2 {
            for j in 0..2 {
                mk[(i, j)] = -self.a[(i + 2, j)];
                mc[(i, j)] = -self.a[(i + 2, j + 2)];
            }
        }
        (
            mk,
            mc,
            Matrix2::new(
                self.b[(2, 0)],
                self.b[(2, 1)],
                self.b[(3, 0)],
                self.b[(3, 1)],
            ),
        )
    }
}

#[derive(Debug, Clone)]
pub struct TetheredRotorcraft {
    params: Rotorcraft,
    standard_atmosphere: bool,
    tail: [f64; 3],
    inputs: [f64; 2],
    initial: [f64; 4],
    state: [f64; 4],
    clock: Clock,
    /// The linear model and the outputs (ΔF_c, Δx, Δz) last computed.
    linear: Option<Linear>,
    outputs: [f64; 3],
}

fn name_of(r: u32) -> &'static str {
    variable_name(variables::VARIABLES, r)
}

impl TetheredRotorcraft {
    /// 2: the solver step moved to `CoSim`.
    const STATE_VERSION: u32 = 2;

    /// The machine with the density the model uses (standard atmosphere at ℓ_c R when chosen).
    pub fn effective_params(&self) -> Result<Rotorcraft, ModelError> {
        let mut p = self.params;
        if self.standard_atmosphere {
            p.air_density = standard_atmosphere(p.l_c * p.radius)
                .map_err(|e| format!("l_c = {} with standard_atmosphere: {e}", p.l_c))?
                .density;
        }
        p.validate().map_err(|e| ModelError(e.0))?;
        Ok(p)
    }

    fn build_linear(&self) -> Result<Linear, ModelError> {
        Linear::new(&self.effective_params()?, self.tail).map_err(ModelError)
    }

    fn param_slot(p: &mut Rotorcraft, r: u32) -> Option<&mut f64> {
        Some(match r {
            vr::LIFT_SLOPE => &mut p.lift_slope,
            vr::BLADE_INERTIA => &mut p.blade_inertia,
            vr::BLADES => &mut p.blades,
            vr::CHORD => &mut p.chord,
            vr::K2 => &mut p.k2,
            vr::L_R => &mut p.l_r,
            vr::H_R => &mut p.h_r,
            vr::H_P => &mut p.h_p,
            vr::L_C => &mut p.l_c,
            vr::MASS => &mut p.mass,
            vr::RADIUS => &mut p.radius,
            vr::PROFILE_DRAG => &mut p.profile_drag,
            vr::OMEGA => &mut p.omega,
            vr::ROTORS => &mut p.rotors,
            vr::GAMMA => &mut p.thrust_to_weight,
            vr::RHO => &mut p.air_density,
            _ => return None,
        })
    }

    /// The linear model in use (after initialisation).
    pub fn linear(&self) -> Option<&Linear> {
        self.linear.as_ref()
    }
}

impl Continuous for TetheredRotorcraft {
    fn info() -> &'static ModelInfo {
        &variables::INFO
    }

    fn new(_resources: Option<PathBuf>) -> Self {
        let mut m = Self {
            params: crate::physics::rotorcraft::DEFAULT_MACHINE,
            standard_atmosphere: false,
            tail: [0.0; 3],
            inputs: [0.0; 2],
            initial: [0.0; 4],
            state: [0.0; 4],
            clock: Clock::new(1e-10),
            linear: None,
            outputs: [0.0; 3],
        };
        m.linear = m.build_linear().ok();
        m
    }

    fn get_real(&self, r: u32) -> Result<f64, ModelError> {
        let mut p = self.params;
        if let Some(v) = Self::param_slot(&mut p, r) {
            return Ok(*v);
        }
        Ok(match r {
            vr::D_THETA0 | vr::D_ZETA => self.inputs[(r - vr::D_THETA0) as usize],
            vr::THETA..=vr::OMEGA_ALPHA => self.state[(r - vr::THETA) as usize],
            vr::D_F_C..=vr::D_Z => self.outputs[(r - vr::D_F_C) as usize],
            vr::DER_THETA..=vr::DER_OMEGA_ALPHA => self.linear.as_ref().map_or(f64::NAN, |lin| {
                lin.derivative(&self.state, self.inputs)[(r - vr::DER_THETA) as usize]
            }),
            vr::GROWTH_RATE => self.linear.as_ref().map_or(f64::NAN, Linear::growth_rate),
            vr::X_ZETA..=vr::M_ZETA => self.tail[(r - vr::X_ZETA) as usize],
            vr::THETA_START..=vr::OMEGA_ALPHA_START => self.initial[(r - vr::THETA_START) as usize],
            vr::REL_TOL => self.clock.rel_tol,
            _ => return Err(format!("no Real variable with value reference {r}").into()),
        })
    }

    fn set_real(&mut self, r: u32, v: f64) -> Result<(), ModelError> {
        let name = name_of(r);
        match r {
            vr::D_THETA0 | vr::D_ZETA => {
                self.inputs[(r - vr::D_THETA0) as usize] = check_finite(name, v)?
            }
            vr::X_ZETA..=vr::M_ZETA => {
                self.tail[(r - vr::X_ZETA) as usize] = check_finite(name, v)?
            }
            vr::THETA_START..=vr::OMEGA_ALPHA_START => {
                let i = (r - vr::THETA_START) as usize;
                self.initial[i] = check_finite(name, v)?;
                if !self.clock.initialized {
                    self.state[i] = self.initial[i];
                }
            }
            vr::REL_TOL => self.clock.rel_tol = check_rel_tol(v)?,
            _ => {
                let mut p = self.params;
                let slot = Self::param_slot(&mut p, r)
                    .ok_or_else(|| format!("Real variable {r} ({name}) cannot be set"))?;
                *slot = v;
                p.validate().map_err(|e| ModelError(e.0))?;
                self.params = p;
            }
        }
        Ok(())
    }

    fn get_boolean(&self, r: u32) -> Result<bool, ModelError> {
        match r {
            vr::STANDARD_ATMOSPHERE => Ok(self.standard_atmosphere),
            _ => Err(no_variable("Boolean", r)),
        }
    }
    fn set_boolean(&mut self, r: u32, v: bool) -> Result<(), ModelError> {
        match r {
            vr::STANDARD_ATMOSPHERE => {
                self.standard_atmosphere = v;
                Ok(())
            }
            _ => Err(no_variable("Boolean", r)),
        }
    }

    fn setup_experiment(&mut self, tolerance: Option<f64>, start_time: f64) {
        self.clock.setup(tolerance, start_time);
    }

    fn update_outputs(&mut self) -> Result<(), ModelError> {
        if !self.clock.initialized {
            // Parameters may still change: rebuild (and validate) the linear model.
            self.linear = Some(self.build_linear()?);
        }
        if let Some(lin) = &self.linear {
            self.outputs = lin.outputs(&self.state, self.inputs);
        }
        Ok(())
    }

    fn exit_initialization(&mut self) -> Result<Vec<String>, ModelError> {
        let lin = self.build_linear()?;
        self.state = self.initial;
        self.clock.time = self.clock.start_time;
        self.outputs = lin.outputs(&self.state, self.inputs);
        let msg = format!(
            "initialised at t = {} with rtol = {:e}: l_p = {:.4}, m_hat = {:.3}, rho = {:.4} kg/m3, \
             largest Re(lambda) = {:.4e} 1/s",
            self.clock.time,
            self.rtol(),
            lin.eq.l_p,
            lin.eq.m_hat,
            self.effective_params()?.air_density,
            lin.growth_rate()
        );
        self.linear = Some(lin);
        self.clock.initialized = true;
        Ok(vec![msg])
    }

    fn time(&self) -> f64 {
        self.clock.time
    }

    fn states(&self) -> Vec<f64> {
        self.state.to_vec()
    }

    /// Angles and rates of order 1e-3 (absolute tolerances well below the requested accuracy).
    fn nominals(&self) -> Vec<f64> {
        vec![1e-3; 4]
    }

    fn rtol(&self) -> f64 {
        self.clock.rtol()
    }

    fn max_steps(&self) -> usize {
        100_000
    }

    /// Inputs are held constant over a communication step; before initialisation (no linear
    /// model of fixed parameters yet) there is nothing to evaluate.
    fn derivatives_at(&self, _t: f64, x: &[f64]) -> Option<Vec<f64>> {
        let z: &[f64; 4] = x.try_into().ok()?;
        Some(self.linear.as_ref()?.derivative(z, self.inputs).to_vec())
    }

    fn set_point(&mut self, t: f64, x: &[f64], _advance_inputs: bool) {
        self.clock.time = t;
        self.state.copy_from_slice(x);
    }

    /// ż = A z + B u and the outputs are linear and homogeneous in (z, u): their directional
    /// derivative is their value at the seed.
    fn directional_derivative(&self, seeds: &[(u32, f64)]) -> Result<Vec<(u32, f64)>, ModelError> {
        let lin = self
            .linear
            .as_ref()
            .ok_or("directional derivatives need the linear model of valid parameters")?;
        let (mut dz, mut du) = ([0.0; 4], [0.0; 2]);
        for &(known, seed) in seeds {
            match known {
                vr::THETA..=vr::OMEGA_ALPHA => dz[(known - vr::THETA) as usize] += seed,
                vr::D_THETA0 | vr::D_ZETA => du[(known - vr::D_THETA0) as usize] += seed,
                _ => return Err(not_a_known(&variables::INFO, known)),
            }
        }
        let d_der = lin.derivative(&dz, du);
        let d_out = lin.outputs(&dz, du);
        Ok((0..4)
            .map(|i| (vr::THETA + i as u32, dz[i]))
            .chain((0..4).map(|i| (vr::DER_THETA + i as u32, d_der[i])))
            .chain((0..3).map(|i| (vr::D_F_C + i as u32, d_out[i])))
            .chain([(vr::GROWTH_RATE, 0.0)])
            .collect())
    }

    fn serialize(&self) -> Vec<u8> {
        let mut w = ByteWriter::default();
        w.u32(Self::STATE_VERSION);
        let mut p = self.params;
        for r in vr::LIFT_SLOPE..=vr::RHO {
            w.f64(*Self::param_slot(&mut p, r).expect("parameter slot"));
        }
        w.bool(self.standard_atmosphere);
        for v in self
            .tail
            .iter()
            .chain(&self.inputs)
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
        for v in vr::LIFT_SLOPE..=vr::RHO {
            *Self::param_slot(&mut m.params, v).expect("parameter slot") = r.f64(name_of(v))?;
        }
        m.standard_atmosphere = r.bool("standard_atmosphere")?;
        for v in m
            .tail
            .iter_mut()
            .chain(m.inputs.iter_mut())
            .chain(m.initial.iter_mut())
            .chain(m.state.iter_mut())
        {
            *v = r.f64("state")?;
        }
        let clock = Clock::read(&mut r)?;
        m.clock = clock;
        r.finish()?;
        // Before initialisation the parameters may still be ones exit initialisation refuses:
        // such a state is restored as it was taken, without its linear model.
        m.linear = match m.build_linear() {
            Ok(lin) => Some(lin),
            Err(_) if !m.clock.initialized => None,
            Err(e) => return Err(e),
        };
        if let Some(lin) = &m.linear {
            m.outputs = lin.outputs(&m.state, m.inputs);
        }
        *self = m;
        Ok(())
    }
}

/// The tethered rotorcraft as an FMI model (co-simulation and Model Exchange).
pub type RotorcraftModel = CoSim<TetheredRotorcraft>;

#[cfg(test)]
mod tests;
