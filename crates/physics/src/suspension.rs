//! A suspension insulator string as a rigid pendulum hanging from a moving crossarm, carrying the
//! ends of the two spans it joins (docs/suspension.md has the derivation and its sources).
//!
//! The string is a uniform rigid rod of length l and mass m_s with a point mass m_t at its tip
//! (clamp, yoke, weights), hinged at the crossarm point O without friction except a viscous
//! rotational damper c. Its direction, from O to the tip, is
//! ```text
//! e(φ_x, φ_y) = (sin φ_x cos φ_y, sin φ_y, −cos φ_x cos φ_y)      (X along the line, Y across, Z up)
//! ```
//! φ_x swings the tip along +X (along the line), φ_y along +Y (across it); e = (0, 0, −1) hangs
//! vertical. With the mass moments M = m_s + m_t, S = m_s l/2 + m_t l, I = m_s l²/3 + m_t l²
//! about O, the Lagrangian of the string with the crossarm acceleration a_O prescribed is
//! T − V = ½ M |Ȯ|² + S Ȯ·ė + ½ I |ė|² − g (M O_z + S e_z), and with the tip force F (the sum of
//! the two spans' end forces), w = l F − S (a_O + g ẑ) and the metric |ė|² = cos²φ_y φ̇_x² + φ̇_y²,
//! Lagrange's equations with Rayleigh's dissipation function ([Goldstein2002] §1.4–1.5) are
//! ```text
//! I cos φ_y φ̈_x = 2 I sin φ_y φ̇_x φ̇_y + e_x·w / cos φ_y − c cos φ_y φ̇_x
//! I φ̈_y        = −I sin φ_y cos φ_y φ̇_x² + e_y·w − c φ̇_y
//! ```
//! (e_x = ∂e/∂φ_x, e_y = ∂e/∂φ_y). The force the string puts on the crossarm follows from its
//! momentum M v_O + S ė: R = F − M (a_O + g ẑ) − S ë. In equilibrium e ∥ w, which along the line
//! is tan φ_x = ΔH / (W_s/2 + W_t + V) with ΔH the net horizontal span force, W_s = m_s g,
//! W_t = m_t g and V the spans' vertical load: the rigid-rod static swing of line design practice
//! ([Zhou2017]'s "design manual model"). Keys: docs/references.md.
//!
//! Everything is written once over [`Scalar`], so the same code gives the values (f64) and their
//! exact directional derivatives ([`Dual`]).

use std::ops::{Add, Div, Mul, Neg, Sub};

use crate::tower::TowerParams;
use crate::ParamError;

/// The largest |φ_y| accepted: the angle coordinates are singular at φ_y = ±90°.
pub const MAX_ACROSS_SWING: f64 = 1.4;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SuspensionParams {
    /// String length l from the crossarm hinge to the conductor clamp [m].
    pub length: f64,
    /// String mass m_s, uniform along its length [kg].
    pub string_mass: f64,
    /// Point mass m_t at the tip (clamp, yoke, counterweights) [kg].
    pub tip_mass: f64,
    /// Viscous rotational damping at the hinge c [N·m·s/rad].
    pub damping: f64,
    /// Gravitational acceleration g [m/s²].
    pub gravity: f64,
}

/// The mass moments of the string about the hinge.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Moments {
    /// M = m_s + m_t [kg].
    pub mass: f64,
    /// S = m_s l/2 + m_t l [kg·m].
    pub first: f64,
    /// I = m_s l²/3 + m_t l² [kg·m²].
    pub second: f64,
}

impl SuspensionParams {
    /// Checks every parameter; the first violation is returned with its name.
    pub fn validate(&self) -> Result<(), ParamError> {
        for (name, value) in [("l", self.length), ("g", self.gravity)] {
            if !(value.is_finite() && value > 0.0) {
                return Err(ParamError::new(name, value, "must be finite and > 0"));
            }
        }
        for (name, value) in [
            ("m_string", self.string_mass),
            ("m_tip", self.tip_mass),
            ("c_swing", self.damping),
        ] {
            if !(value.is_finite() && value >= 0.0) {
                return Err(ParamError::new(name, value, "must be finite and >= 0"));
            }
        }
        if self.string_mass + self.tip_mass <= 0.0 {
            return Err(ParamError::new(
                "m_string",
                self.string_mass,
                "m_string + m_tip must be > 0 (the string needs inertia)",
            ));
        }
        Ok(())
    }

    pub fn moments(&self) -> Moments {
        let (l, ms, mt) = (self.length, self.string_mass, self.tip_mass);
        Moments {
            mass: ms + mt,
            first: ms * l / 2.0 + mt * l,
            second: ms * l * l / 3.0 + mt * l * l,
        }
    }

    /// Small-amplitude swing frequency ω = √((g S + l V) / I) [rad/s] under a constant vertical
    /// tip load V (down, N) with the crossarm at rest; V = 0: √(g / l_eff), l_eff = I / S.
    pub fn swing_frequency(&self, vertical_load: f64) -> f64 {
        let m = self.moments();
        ((self.gravity * m.first + self.length * vertical_load) / m.second).sqrt()
    }

    /// The static swing along the line, tan φ_x = ΔH / (W_s/2 + W_t + V), under the net
    /// horizontal force ΔH along X and the vertical load V (down) [rad].
    pub fn static_swing(&self, delta_h: f64, vertical_load: f64) -> f64 {
        let w = self.gravity * (self.string_mass / 2.0 + self.tip_mass) + vertical_load;
        delta_h.atan2(w)
    }
}

/// A number the equations can be written over: f64, or a dual number carrying a derivative.
pub trait Scalar:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    fn constant(v: f64) -> Self;
    fn sin(self) -> Self;
    fn cos(self) -> Self;
    fn value(self) -> f64;
}

impl Scalar for f64 {
    fn constant(v: f64) -> Self {
        v
    }
    fn sin(self) -> Self {
        f64::sin(self)
    }
    fn cos(self) -> Self {
        f64::cos(self)
    }
    fn value(self) -> f64 {
        self
    }
}

/// A forward-mode dual number v + d ε (ε² = 0): d is the exact derivative along one direction.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Dual {
    pub v: f64,
    pub d: f64,
}

impl Dual {
    pub fn new(v: f64, d: f64) -> Self {
        Self { v, d }
    }
}

impl Add for Dual {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        Self::new(self.v + o.v, self.d + o.d)
    }
}
impl Sub for Dual {
    type Output = Self;
    fn sub(self, o: Self) -> Self {
        Self::new(self.v - o.v, self.d - o.d)
    }
}
impl Mul for Dual {
    type Output = Self;
    fn mul(self, o: Self) -> Self {
        Self::new(self.v * o.v, self.d * o.v + self.v * o.d)
    }
}
impl Div for Dual {
    type Output = Self;
    fn div(self, o: Self) -> Self {
        Self::new(self.v / o.v, (self.d * o.v - self.v * o.d) / (o.v * o.v))
    }
}
impl Neg for Dual {
    type Output = Self;
    fn neg(self) -> Self {
        Self::new(-self.v, -self.d)
    }
}
impl Scalar for Dual {
    fn constant(v: f64) -> Self {
        Self::new(v, 0.0)
    }
    fn sin(self) -> Self {
        Self::new(self.v.sin(), self.d * self.v.cos())
    }
    fn cos(self) -> Self {
        Self::new(self.v.cos(), -self.d * self.v.sin())
    }
    fn value(self) -> f64 {
        self.v
    }
}

/// The states (φ_x, φ_y, φ̇_x, φ̇_y).
pub type States<T> = [T; 4];

/// What the string does at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Evaluation<T> {
    /// (φ̇_x, φ̇_y, φ̈_x, φ̈_y).
    pub derivative: [T; 4],
    /// The tip's position relative to the hinge minus its hanging position, l (e − e(0)) [m].
    pub tip_offset: [T; 3],
    /// The tip's velocity relative to the hinge, l ė [m/s].
    pub tip_velocity: [T; 3],
    /// The force the string puts on the crossarm R = F − M (a_O + g ẑ) − S ë [N].
    pub reaction: [T; 3],
    /// The axial force at the hinge, R·e (> 0: tension) [N].
    pub tension: T,
}

fn dot<T: Scalar>(a: [T; 3], b: [T; 3]) -> T {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

impl SuspensionParams {
    /// The direction e and its first and second partial derivatives at (φ_x, φ_y):
    /// (e, e_x, e_y, e_xx, e_xy, e_yy).
    #[allow(clippy::type_complexity)]
    pub fn direction<T: Scalar>(phi_x: T, phi_y: T) -> [[T; 3]; 6] {
        let (sx, cx, sy, cy) = (phi_x.sin(), phi_x.cos(), phi_y.sin(), phi_y.cos());
        let zero = T::constant(0.0);
        [
            [sx * cy, sy, -(cx * cy)],
            [cx * cy, zero, sx * cy],
            [-(sx * sy), cy, cx * sy],
            [-(sx * cy), zero, cx * cy],
            [-(cx * sy), zero, -(sx * sy)],
            [-(sx * cy), -sy, cx * cy],
        ]
    }

    /// The equations of motion, the tip's motion and the crossarm reaction at states `s` under
    /// the tip force `f` (the sum of both spans' end forces, N) and the crossarm acceleration
    /// `a` (m/s²).
    pub fn evaluate<T: Scalar>(&self, s: &States<T>, f: [T; 3], a: [T; 3]) -> Evaluation<T> {
        let c = |v: f64| T::constant(v);
        let m = self.moments();
        let (l, big_s, big_i) = (c(self.length), c(m.first), c(m.second));
        let [e, ex, ey, exx, exy, eyy] = Self::direction(s[0], s[1]);
        let (wx, wy) = (s[2], s[3]);
        let (sy, cy) = (s[1].sin(), s[1].cos());
        // w = l F − S (a_O + g ẑ): the tip force's and the string's inertia-and-weight moments.
        let g_up = [a[0], a[1], a[2] + c(self.gravity)];
        let w: [T; 3] = std::array::from_fn(|i| l * f[i] - big_s * g_up[i]);
        let damping = c(self.damping);
        let two = c(2.0);
        let ddx = (two * big_i * sy * wx * wy + dot(ex, w) / cy - damping * cy * wx) / (big_i * cy);
        let ddy = (-(big_i * sy * cy * wx * wx) + dot(ey, w) - damping * wy) / big_i;
        // ë = e_x φ̈_x + e_y φ̈_y + e_xx φ̇_x² + 2 e_xy φ̇_x φ̇_y + e_yy φ̇_y².
        let acc: [T; 3] = std::array::from_fn(|i| {
            ex[i] * ddx + ey[i] * ddy + exx[i] * wx * wx + two * exy[i] * wx * wy + eyy[i] * wy * wy
        });
        let mass = c(m.mass);
        let reaction: [T; 3] = std::array::from_fn(|i| f[i] - mass * g_up[i] - big_s * acc[i]);
        let down = [c(0.0), c(0.0), c(-1.0)];
        Evaluation {
            derivative: [wx, wy, ddx, ddy],
            tip_offset: std::array::from_fn(|i| l * (e[i] - down[i])),
            tip_velocity: std::array::from_fn(|i| l * (ex[i] * wx + ey[i] * wy)),
            reaction,
            tension: dot(reaction, e),
        }
    }

    /// Mechanical energy relative to the hinge, ½ I |ė|² + g S e_z − l F·e, conserved when the
    /// crossarm is at rest, F is constant and c = 0 [J].
    /// Written over [`Scalar`]: its dual gives the exact directional derivative.
    pub fn energy<T: Scalar>(&self, s: &States<T>, f: [T; 3]) -> T {
        let c = |v: f64| T::constant(v);
        let m = self.moments();
        let [e, ..] = Self::direction(s[0], s[1]);
        let wx = s[1].cos() * s[2];
        let speed2 = wx * wx + s[3] * s[3];
        c(0.5 * m.second) * speed2 + c(self.gravity * m.first) * e[2] - c(self.length) * dot(f, e)
    }
}

/// The states on an elastic crossarm: (φ_x, φ_y, φ̇_x, φ̇_y, x, y, z, ẋ, ẏ, ż), the hinge's
/// displacement and velocity last.
pub type TowerStates<T> = [T; 10];

impl SuspensionParams {
    /// The string on an elastic crossarm: the hinge is the tower top of `tower` (its modal mass
    /// M_c and oscillators along x, y, z; `span_length` unused), carrying the string only. The
    /// hinge's acceleration is then an unknown: with the spring-damper force
    /// K u + C u̇ = M_c (ω² u + 2ζω u̇) per direction, the tower's (M_c + M) Ö + S ë = F − M g ẑ −
    /// (K u + C u̇) and the string's equations (1)–(2), linear in Ö, give
    /// [(M_c + M) 1 − (S²/I) P] Ö = R₀ − (K u + C u̇), P = 1 − e eᵀ, with R₀ the reaction (3) at
    /// Ö = 0; its inverse is P / (M_c + M − S²/I) + e eᵀ / (M_c + M) (docs/suspension.md).
    /// Returns the string's evaluation at that Ö and Ö itself.
    pub fn evaluate_on_tower<T: Scalar>(
        &self,
        tower: &TowerParams,
        s: &TowerStates<T>,
        f: [T; 3],
    ) -> (Evaluation<T>, [T; 3]) {
        let c = |v: f64| T::constant(v);
        let string = [s[0], s[1], s[2], s[3]];
        let zero = c(0.0);
        let free = self.evaluate(&string, f, [zero; 3]);
        let [e, ..] = Self::direction(s[0], s[1]);
        let mc = c(tower.mass);
        let r: [T; 3] = std::array::from_fn(|i| {
            let w = std::f64::consts::TAU * tower.frequency[i];
            let spring =
                mc * (c(w * w) * s[4 + i] + c(2.0 * tower.damping_ratio[i] * w) * s[7 + i]);
            free.reaction[i] - spring
        });
        let m = self.moments();
        let total = tower.mass + m.mass;
        let along = dot(e, r);
        let transverse = c(total - m.first * m.first / m.second);
        let a: [T; 3] =
            std::array::from_fn(|i| (r[i] - e[i] * along) / transverse + e[i] * along / c(total));
        (self.evaluate(&string, f, a), a)
    }

    /// ṡ on an elastic crossarm.
    pub fn rhs_on_tower<T: Scalar>(
        &self,
        tower: &TowerParams,
        s: &TowerStates<T>,
        f: [T; 3],
    ) -> TowerStates<T> {
        let (ev, a) = self.evaluate_on_tower(tower, s, f);
        let d = ev.derivative;
        [d[0], d[1], d[2], d[3], s[7], s[8], s[9], a[0], a[1], a[2]]
    }

    /// Mechanical energy of string and tower top, conserved with c = 0, ζ = 0 and constant F:
    /// ½ M_c |u̇|² + ½ M_c Σ ω² u² + ½ M |u̇|² + S u̇·ė + ½ I |ė|² + g (M z + S e_z) − F·(u + l e).
    /// Written over [`Scalar`]: its dual gives the exact directional derivative.
    pub fn energy_on_tower<T: Scalar>(
        &self,
        tower: &TowerParams,
        s: &TowerStates<T>,
        f: [T; 3],
    ) -> T {
        let c = |v: f64| T::constant(v);
        let m = self.moments();
        let [e, ex, ey, ..] = Self::direction(s[0], s[1]);
        let u = [s[4], s[5], s[6]];
        let v = [s[7], s[8], s[9]];
        let e_dot: [T; 3] = std::array::from_fn(|i| ex[i] * s[2] + ey[i] * s[3]);
        let mut spring = c(0.0);
        for (i, &ui) in u.iter().enumerate() {
            let w = std::f64::consts::TAU * tower.frequency[i];
            spring = spring + c(0.5 * tower.mass * w * w) * ui * ui;
        }
        c(0.5 * (tower.mass + m.mass)) * dot(v, v)
            + c(m.first) * dot(v, e_dot)
            + c(0.5 * m.second) * dot(e_dot, e_dot)
            + spring
            + c(self.gravity) * (c(m.mass) * u[2] + c(m.first) * e[2])
            - dot(f, std::array::from_fn(|i| u[i] + c(self.length) * e[i]))
    }
}

#[cfg(test)]
mod tests;
