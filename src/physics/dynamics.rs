//! Euler–Lagrange equations of motion, seed Eqs. (3)–(10), in this crate's conventions.
//!
//! Generalised coordinates q = (x, y, θ) of the rotation centre. The mass centre sits at
//! (x, y) + L_e (cos φ, sin φ) with φ = γ0 + θ (seed Eqs. 4–5, angles counter-clockwise), so with
//! T = ½ m (Ẋ_G² + Ẏ_G²) + ½ J θ̇² and V = ½ (k_x x² + k_y y² + k_θ θ²) (Eqs. 6–7):
//!
//! ```text
//! m ẍ            − m L_e sin φ θ̈ − m L_e cos φ θ̇² + c_x ẋ + k_x x = F_x      (Eq. 8)
//! m ÿ            + m L_e cos φ θ̈ − m L_e sin φ θ̇² + c_y ẏ + k_y y = F_y      (Eq. 9)
//! (J + m L_e²) θ̈ − m L_e sin φ ẍ + m L_e cos φ ÿ    + c_θ θ̇ + k_θ θ = M_θ    (Eq. 10)
//! ```
//!
//! The 3×3 mass matrix depends on θ and is factorised at every evaluation. A locked DOF keeps its
//! initial displacement and zero velocity: its row and column are replaced by the identity.
//!
//! The springs and dampers attach to a support (a tower or the rest of the cable) whose motion
//! q_s(t) may be prescribed: the structural terms are then c (q̇ − q̇_s) + k (q − q_s), and the
//! same force is the reaction the section transmits to the support. With the support at rest this
//! is exactly the seed's model.

use nalgebra::{Matrix3, Vector3};

use super::aero_table::AeroTable;
use super::aerodynamics::{aero_loads, AeroLoads, Wind};
use super::params::{SectionParams, THETA};

/// Number of first-order states: (x, y, θ, ẋ, ẏ, θ̇).
pub const STATE_LEN: usize = 6;
pub type State = [f64; STATE_LEN];

/// Mass matrix M(θ) of Eqs. (8)–(10).
pub fn mass_matrix(p: &SectionParams, theta: f64) -> Matrix3<f64> {
    let m = p.mass;
    let (s, c) = (p.gamma0 + theta).sin_cos();
    let ml = m * p.eccentricity;
    Matrix3::new(
        m,
        0.0,
        -ml * s,
        0.0,
        m,
        ml * c,
        -ml * s,
        ml * c,
        p.inertia + ml * p.eccentricity,
    )
}

/// Centripetal terms moved to the right-hand side: (m L_e cos φ θ̇², m L_e sin φ θ̇², 0).
fn centripetal(p: &SectionParams, theta: f64, omega: f64) -> Vector3<f64> {
    let (s, c) = (p.gamma0 + theta).sin_cos();
    let f = p.mass * p.eccentricity * omega * omega;
    Vector3::new(f * c, f * s, 0.0)
}

/// Displacement and velocity of the support the springs and dampers attach to.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Support {
    pub displacement: [f64; 3],
    pub velocity: [f64; 3],
}

impl Support {
    /// The seed's case: springs attached to ground.
    pub const AT_REST: Support = Support {
        displacement: [0.0; 3],
        velocity: [0.0; 3],
    };
}

/// Structural force the section exerts on its support through the springs and dampers,
/// k (q − q_s) + c (q̇ − q̇_s) (the reaction a tower or cable model receives).
pub fn support_reaction(p: &SectionParams, state: &State, support: &Support) -> [f64; 3] {
    let k = p.stiffness();
    let c = p.structural_damping();
    let mut r = [0.0; 3];
    for i in 0..3 {
        r[i] = k[i] * (state[i] - support.displacement[i])
            + c[i] * (state[3 + i] - support.velocity[i]);
    }
    r
}

/// Accelerations q̈ for given generalised loads `load` (aerodynamic plus any external), with the
/// springs attached to ground. Returns `None` when the mass matrix is not positive definite.
pub fn accelerations(p: &SectionParams, state: &State, load: [f64; 3]) -> Option<[f64; 3]> {
    accelerations_with_support(p, state, load, &Support::AT_REST)
}

/// Accelerations q̈ with the springs and dampers attached to a moving support.
pub fn accelerations_with_support(
    p: &SectionParams,
    state: &State,
    load: [f64; 3],
    support: &Support,
) -> Option<[f64; 3]> {
    let reaction = Vector3::from(support_reaction(p, state, support));
    let mut rhs = Vector3::from(load) + centripetal(p, state[THETA], state[5]) - reaction;
    let mut m = mass_matrix(p, state[THETA]);
    for i in 0..3 {
        if p.locked[i] {
            for j in 0..3 {
                m[(i, j)] = 0.0;
                m[(j, i)] = 0.0;
            }
            m[(i, i)] = 1.0;
            rhs[i] = 0.0;
        }
    }
    let a = m.cholesky()?.solve(&rhs);
    Some([a[0], a[1], a[2]])
}

/// Everything the section model computes from one state, for outputs and the integrator.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Evaluation {
    pub aero: AeroLoads,
    /// q̈ = (ẍ, ÿ, θ̈).
    pub acceleration: [f64; 3],
}

/// Evaluates the section: aerodynamic loads at the current state, then Eqs. (8)–(10).
pub fn evaluate(
    p: &SectionParams,
    table: &AeroTable,
    wind: &Wind,
    state: &State,
) -> Option<Evaluation> {
    evaluate_with_support(p, table, wind, &Support::AT_REST, state)
}

/// [`evaluate`] with the springs attached to a moving support.
pub fn evaluate_with_support(
    p: &SectionParams,
    table: &AeroTable,
    wind: &Wind,
    support: &Support,
    state: &State,
) -> Option<Evaluation> {
    let aero = aero_loads(p, table, wind, state[THETA], [state[3], state[4], state[5]]);
    let acceleration = accelerations_with_support(p, state, aero.load, support)?;
    Some(Evaluation { aero, acceleration })
}

/// State derivative ṡ = (q̇, q̈); velocities of locked DOFs are forced to zero.
pub fn state_derivative(
    p: &SectionParams,
    table: &AeroTable,
    wind: &Wind,
    state: &State,
) -> Option<State> {
    state_derivative_with_support(p, table, wind, &Support::AT_REST, state)
}

/// [`state_derivative`] with the springs attached to a moving support.
pub fn state_derivative_with_support(
    p: &SectionParams,
    table: &AeroTable,
    wind: &Wind,
    support: &Support,
    state: &State,
) -> Option<State> {
    let e = evaluate_with_support(p, table, wind, support, state)?;
    let mut ds = [0.0; STATE_LEN];
    for i in 0..3 {
        ds[i] = if p.locked[i] { 0.0 } else { state[3 + i] };
        ds[3 + i] = e.acceleration[i];
    }
    Some(ds)
}

/// Mechanical energy T + V (Eqs. 6–7), conserved when U = 0 and ζ = 0.
pub fn mechanical_energy(p: &SectionParams, state: &State) -> f64 {
    mechanical_energy_with_support(p, state, &Support::AT_REST)
}

/// T + V with the spring energy measured from the support: V = ½ Σ k (q − q_s)².
pub fn mechanical_energy_with_support(p: &SectionParams, state: &State, support: &Support) -> f64 {
    let v = Vector3::new(state[3], state[4], state[5]);
    let kinetic = 0.5 * v.dot(&(mass_matrix(p, state[THETA]) * v));
    let k = p.stiffness();
    let potential: f64 = (0..3)
        .map(|i| 0.5 * k[i] * (state[i] - support.displacement[i]).powi(2))
        .sum();
    kinetic + potential
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mass_matrix_is_the_hessian_of_the_kinetic_energy() {
        // T = ½ m |v + θ̇ ẑ × L_e(cos φ, sin φ)|² + ½ J θ̇², checked directly.
        let p = SectionParams {
            eccentricity: 0.01,
            gamma0: 0.7,
            ..Default::default()
        };
        let theta = 0.3;
        let v = [0.4, -1.1, 2.5];
        let phi = p.gamma0 + theta;
        let vg = [
            v[0] - p.eccentricity * phi.sin() * v[2],
            v[1] + p.eccentricity * phi.cos() * v[2],
        ];
        let t_direct =
            0.5 * p.mass * (vg[0] * vg[0] + vg[1] * vg[1]) + 0.5 * p.inertia * v[2] * v[2];
        let vv = Vector3::from(v);
        let t_matrix = 0.5 * vv.dot(&(mass_matrix(&p, theta) * vv));
        assert!((t_direct - t_matrix).abs() < 1e-14);
    }

    #[test]
    fn locked_dof_has_zero_acceleration_and_does_not_drive_the_others() {
        let p = SectionParams {
            eccentricity: 0.01,
            locked: [false, true, true],
            ..Default::default()
        };
        let s = [0.01, 0.02, 0.1, 0.0, 0.0, 0.0];
        let a = accelerations(&p, &s, [0.0; 3]).unwrap();
        assert_eq!(a[1], 0.0);
        assert_eq!(a[2], 0.0);
        let k = p.stiffness();
        assert!((a[0] + k[0] * 0.01 / p.mass).abs() < 1e-12);
    }
}
