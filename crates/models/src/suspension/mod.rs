//! The suspension point (an intermediate tower's insulator string) as an FMU model: the rigid
//! pendulum of [`icedsection_physics::suspension`] under the end forces of the two spans it
//! joins, hanging from a crossarm whose motion is prescribed (inputs) or is the elastic tower
//! top of SupportTower's physics (`evaluate_on_tower`), inputs held constant over a
//! communication step. The ten states (φ_x, φ_y, ω_x, ω_y and the tower top's x, y, z, ẋ, ẏ, ż,
//! at rest when prescribed) are one continuous view for Model Exchange and the error-controlled
//! co-simulation step; the directional derivatives are exact (dual numbers through the same
//! equations).

pub mod variables;

use std::f64::consts::TAU;
use std::path::PathBuf;

use icedsection_fmi::{Clock, CoSim, Continuous, ModelError};
use icedsection_physics::suspension::{
    Dual, Evaluation, Scalar, SuspensionParams, TowerStates, MAX_ACROSS_SWING,
};
use icedsection_physics::tower::TowerParams;

/// The continuous states (φ_x, φ_y, ω_x, ω_y, then the tower top's x, y, z, ẋ, ẏ, ż), in the
/// order of the `der(·)` variables. The tower top's six rest (derivative 0) when the crossarm's
/// motion is prescribed.
type States = TowerStates<f64>;

/// What the crossarm is: its motion given by inputs, or the elastic tower top of SupportTower.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(i32)]
pub enum Crossarm {
    Prescribed = 0,
    Elastic = 1,
}

impl Crossarm {
    pub const ALL: [Crossarm; 2] = [Crossarm::Prescribed, Crossarm::Elastic];
}

#[derive(Debug, Clone)]
pub struct Suspension {
    params: SuspensionParams,
    crossarm_kind: Crossarm,
    /// The tower top of the elastic crossarm (span_length unused).
    tower: TowerParams,
    /// Span k's end force at its end B, then span k+1's at its end A (X, Y, Z) [N].
    force: [f64; 6],
    /// The prescribed crossarm hinge's displacement, velocity and acceleration (X, Y, Z each).
    crossarm: [f64; 9],
    initial: States,
    state: States,
    clock: Clock,
}

/// The suspension point as an FMU model: co-simulation and Model Exchange from one view.
pub type SuspensionModel = CoSim<Suspension>;

/// A direction of the knowns: states, span forces and crossarm motion.
#[derive(Debug, Clone, Copy, Default)]
pub struct Direction {
    state: States,
    force: [f64; 6],
    crossarm: [f64; 9],
}

/// The derivative of every unknown along a direction.
#[derive(Debug, Clone, Copy)]
pub struct Tangent {
    state: States,
    derivative: States,
    /// The clamp's displacement and velocity (X, Y, Z each).
    clamp: [f64; 6],
    reaction: [f64; 3],
    tension: f64,
    energy: f64,
}

/// Everything the outputs read at one instant, over f64 or dual numbers.
struct Instant<T> {
    string: Evaluation<T>,
    derivative: TowerStates<T>,
    /// The hinge's displacement and velocity (X, Y, Z each).
    hinge: [T; 6],
    energy: T,
}

impl Suspension {
    /// The tip force: the sum of both spans' end forces.
    fn tip_force<T: Scalar>(force: &[T; 6]) -> [T; 3] {
        std::array::from_fn(|i| force[i] + force[3 + i])
    }

    /// The string (and tower top) at states `s` under the span forces `f` and the prescribed
    /// crossarm motion `c` (displacement, velocity, acceleration).
    fn instant<T: Scalar>(&self, s: &TowerStates<T>, f: &[T; 6], c: &[T; 9]) -> Instant<T> {
        let zero = T::constant(0.0);
        let tip = Self::tip_force(f);
        let string_states = [s[0], s[1], s[2], s[3]];
        match self.crossarm_kind {
            Crossarm::Prescribed => {
                let string = self
                    .params
                    .evaluate(&string_states, tip, [c[6], c[7], c[8]]);
                let d = string.derivative;
                Instant {
                    string,
                    derivative: [d[0], d[1], d[2], d[3], zero, zero, zero, zero, zero, zero],
                    hinge: std::array::from_fn(|i| c[i]),
                    energy: self.params.energy(&string_states, tip),
                }
            }
            Crossarm::Elastic => {
                let (string, a) = self.params.evaluate_on_tower(&self.tower, s, tip);
                let d = string.derivative;
                Instant {
                    string,
                    derivative: [d[0], d[1], d[2], d[3], s[7], s[8], s[9], a[0], a[1], a[2]],
                    hinge: std::array::from_fn(|i| s[4 + i]),
                    energy: self.params.energy_on_tower(&self.tower, s, tip),
                }
            }
        }
    }

    fn instant_at(&self, s: &States) -> Instant<f64> {
        self.instant(s, &self.force, &self.crossarm)
    }

    /// The string at the current state and inputs.
    fn evaluation(&self) -> Evaluation<f64> {
        self.instant_at(&self.state).string
    }

    fn energy(&self) -> f64 {
        self.instant_at(&self.state).energy
    }

    /// The clamp's displacement and velocity: the hinge's plus the string's.
    fn clamp(&self) -> [f64; 6] {
        clamp_of(&self.instant_at(&self.state))
    }
}

fn clamp_of<T: Scalar>(x: &Instant<T>) -> [T; 6] {
    let e = &x.string;
    std::array::from_fn(|i| {
        x.hinge[i]
            + if i < 3 {
                e.tip_offset[i]
            } else {
                e.tip_velocity[i - 3]
            }
    })
}

impl Continuous for Suspension {
    fn new(_resources: Option<PathBuf>) -> Self {
        Self {
            params: SuspensionParams {
                length: 0.0,
                string_mass: 0.0,
                tip_mass: 0.0,
                damping: 0.0,
                gravity: 0.0,
            },
            crossarm_kind: Crossarm::Prescribed,
            tower: TowerParams {
                mass: 0.0,
                frequency: [0.0; 3],
                damping_ratio: [0.0; 3],
                span_length: 1.0,
            },
            force: [0.0; 6],
            crossarm: [0.0; 9],
            initial: [0.0; 10],
            state: [0.0; 10],
            clock: Clock::default(),
        }
    }

    fn clock(&self) -> &Clock {
        &self.clock
    }

    fn clock_mut(&mut self) -> &mut Clock {
        &mut self.clock
    }

    fn exit_initialization(&mut self) -> Result<Vec<String>, ModelError> {
        self.params
            .validate()
            .map_err(|e| ModelError(e.to_string()))?;
        if self.crossarm_kind == Crossarm::Elastic {
            self.tower
                .validate()
                .map_err(|e| ModelError(e.to_string()))?;
        }
        self.state = self.initial;
        self.clock.time = self.clock.start_time;
        self.clock.initialized = true;
        Ok(vec![self.clock.describe()])
    }

    fn states(&self) -> Vec<f64> {
        self.state.to_vec()
    }

    /// 1 mrad and 1 mrad times the free swing frequency; 1 mm and 1 mm times each tower
    /// frequency.
    fn nominals(&self) -> Vec<f64> {
        let finite = |w: f64| if w.is_finite() && w > 0.0 { w } else { 1.0 };
        let w = finite(self.params.swing_frequency(0.0));
        let mut n = vec![1e-3, 1e-3, 1e-3 * w, 1e-3 * w, 1e-3, 1e-3, 1e-3];
        n.extend(self.tower.frequency.map(|f| 1e-3 * finite(TAU * f)));
        n
    }

    /// Inputs are held constant over a communication step; not evaluable where the across-line
    /// swing reaches the coordinates' singularity.
    fn derivatives_at(&self, _t: f64, x: &[f64]) -> Option<Vec<f64>> {
        let s: States = x.try_into().ok()?;
        if !(s[1].is_finite() && s[1].abs() < MAX_ACROSS_SWING) {
            return None;
        }
        let d = self.instant_at(&s).derivative;
        d.iter().all(|v| v.is_finite()).then(|| d.to_vec())
    }

    fn set_point(&mut self, t: f64, x: &[f64], _advance_inputs: bool) {
        self.clock.time = t;
        self.state.copy_from_slice(x);
    }

    fn direction(&self) -> Direction {
        Direction::default()
    }

    /// The equations evaluated on dual numbers seeded with the direction.
    fn tangent(&self, d: &Direction) -> Result<Tangent, ModelError> {
        let s: TowerStates<Dual> = std::array::from_fn(|i| Dual::new(self.state[i], d.state[i]));
        let f: [Dual; 6] = std::array::from_fn(|i| Dual::new(self.force[i], d.force[i]));
        let c: [Dual; 9] = std::array::from_fn(|i| Dual::new(self.crossarm[i], d.crossarm[i]));
        let x = self.instant(&s, &f, &c);
        Ok(Tangent {
            state: d.state,
            derivative: x.derivative.map(|v| v.d),
            clamp: clamp_of(&x).map(|v| v.d),
            reaction: x.string.reaction.map(|v| v.d),
            tension: x.string.tension.d,
            energy: x.energy.d,
        })
    }

    /// 2: the crossarm choice, the tower top's parameters and its six states.
    const STATE_VERSION: u32 = 2;
}

#[cfg(test)]
mod tests;
