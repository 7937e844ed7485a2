//! A line section: n spans (1 ≤ n ≤ [`MAX_SPANS`]) between two dead-end towers, hung on n − 1
//! suspension insulator strings whose crossarms are elastic tower tops, integrated as one
//! first-order system (docs/line-section.md has the derivation). No FMI types.
//!
//! * Span j (j = 0..n−1) is [`SpanSystem`] ([S002], [Irvine1981]); its end A is support j, its
//!   end B support j + 1 (keys of docs/references.md).
//! * Supports 0 and n are dead-end towers: the tower top of [`crate::tower`], three oscillators
//!   M ü = F − M ω² u − 2ζ M ω u̇ under the end force F of the one span they hold.
//! * Supports 1..n−1 are suspension strings on an elastic tower top
//!   ([`SuspensionParams::evaluate_on_tower`], [Goldstein2002]'s Lagrange equations of the rigid
//!   pendulum, docs/suspension.md): the string's tip, the clamp, is the end B of span k−1 and the
//!   end A of span k, and the tip force is the sum of both spans' end forces.
//!
//! The coupling is exact: the span ends move with the supports' points (displacement and
//! velocity from the supports' states), and the supports carry the spans' end forces. The end
//! forces contain the inertia of the spans' quasi-static shapes, linear in the end
//! accelerations a with a constant matrix G_j ([`SpanSystem::evaluate_with`]: the
//! mode-acceleration reactions), while the supports' accelerations are affine in their forces,
//! a_k = c_k + D_k F_k (a dead-end tower: D = 1/M; a string on a tower top: the tip acceleration
//! ä_tip = a_O + l ë, affine in the tip force for a given state). That algebraic loop is solved
//! exactly at every evaluation: with F = F⁰ + G a (F⁰ the end forces at a = 0),
//! ```text
//! (1 − D G) a = c + D F⁰
//! ```
//! a linear system of 3 (n + 1) unknowns, solved by LU. G is built once, column by column, from
//! the span's end forces at unit end accelerations minus those at zero (exact: the dependence is
//! affine); c_k and D_k from the supports' equations evaluated on dual numbers (exact).
//!
//! Energy (no wind, no damping): Σ_j (E_mech,j − F_s,j · u_ends,j) + Σ_k E_k is conserved, with
//! F_s,j the span's static end reactions (the linear part of its potential in the end
//! displacements, which E_mech leaves out) and E_k the support's energy (kinetic, springs, the
//! string's gravity).

use nalgebra::{DMatrix, DVector};

use crate::span::{
    Direction, EndMotion, Loads, SpanAero, SpanError, SpanParams, SpanSystem, MAX_WIND_STATIONS,
};
use crate::suspension::{Dual, Evaluation, Scalar, SuspensionParams, MAX_ACROSS_SWING};
use crate::tower::TowerParams;

/// Most spans of a section.
pub const MAX_SPANS: usize = 6;
/// States of a dead-end tower top: (x, y, z, ẋ, ẏ, ż).
pub const TOWER_STATES: usize = 6;
/// States of a suspension support: (φ_x, φ_y, φ̇_x, φ̇_y, x, y, z, ẋ, ẏ, ż) of the string and
/// its crossarm ([`crate::suspension::TowerStates`]).
pub const STRING_STATES: usize = 10;

/// A support of the section.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Support {
    /// A dead-end tower top (supports 0 and n).
    DeadEnd(TowerParams),
    /// A suspension string on an elastic tower top (supports 1..n−1).
    Suspension(SuspensionParams, TowerParams),
}

impl Support {
    pub fn tower(&self) -> &TowerParams {
        match self {
            Support::DeadEnd(t) | Support::Suspension(_, t) => t,
        }
    }

    pub fn state_len(&self) -> usize {
        match self {
            Support::DeadEnd(_) => TOWER_STATES,
            Support::Suspension(..) => STRING_STATES,
        }
    }
}

/// The parameters of a section: n spans and n + 1 supports (dead ends first and last).
#[derive(Debug, Clone, PartialEq)]
pub struct LineParams {
    pub spans: Vec<SpanParams>,
    pub supports: Vec<Support>,
}

/// A section's parameter error, naming the span or support.
#[derive(Debug, Clone, PartialEq)]
pub struct LineError(pub String);

impl std::fmt::Display for LineError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for LineError {}

/// What the section does at one instant.
#[derive(Debug, Clone, PartialEq)]
pub struct LineEvaluation {
    /// d/dt of the whole state.
    pub derivative: Vec<f64>,
    /// Each span's end forces on its supports (A, then B; global X, Y, Z) [N].
    pub end_forces: Vec<[[f64; 3]; 2]>,
    /// Each span's tension increment h [N] and mechanical energy E_mech [J].
    pub tension_increments: Vec<f64>,
    pub span_energies: Vec<f64>,
    /// Each span's twist amplitudes.
    pub twists: Vec<DVector<f64>>,
    /// Each support point's (clamp or tower top) displacement, velocity, acceleration.
    pub points: Vec<[[f64; 3]; 3]>,
    /// Each support's force on its tower top (a string's crossarm reaction; a dead end: the
    /// span's end force) [N].
    pub tower_forces: Vec<[f64; 3]>,
    /// Each string's axial force at the crossarm (0 at dead ends) [N].
    pub string_tensions: Vec<f64>,
    /// Σ spans (E_mech − F_s · u_ends) + Σ supports' energies [J].
    pub energy: f64,
}

/// The exact first-order change of every field of a [`LineEvaluation`] along a direction of
/// the state (the same shape).
pub type LineTangent = LineEvaluation;

/// The equations of a section, built once.
#[derive(Debug, Clone)]
pub struct LineSystem {
    pub spans: Vec<SpanSystem>,
    pub supports: Vec<Support>,
    span_offsets: Vec<usize>,
    support_offsets: Vec<usize>,
    len: usize,
    /// ∂F/∂a of each span: rows F_A (X, Y, Z), F_B; columns a_A, a_B.
    inertia: Vec<[[f64; 6]; 6]>,
    /// Each span's static end reactions at the reference (global).
    static_forces: Vec<[[f64; 3]; 2]>,
    /// The assembled G over the support points' accelerations (3 (n + 1) square).
    coupling: DMatrix<f64>,
}

/// The displacement of a string's clamp from hanging vertical, its velocity, and the tip
/// acceleration a_O + l ë for the string's evaluation `ev` and hinge acceleration `a`.
fn clamp_acceleration<T: Scalar>(
    string: &SuspensionParams,
    s: &[T; STRING_STATES],
    ev: &Evaluation<T>,
    a: [T; 3],
) -> [T; 3] {
    let [_, ex, ey, exx, exy, eyy] = SuspensionParams::direction(s[0], s[1]);
    let (wx, wy) = (s[2], s[3]);
    let (ddx, ddy) = (ev.derivative[2], ev.derivative[3]);
    let two = T::constant(2.0);
    let l = T::constant(string.length);
    std::array::from_fn(|i| {
        a[i] + l
            * (ex[i] * ddx
                + ey[i] * ddy
                + exx[i] * wx * wx
                + two * exy[i] * wx * wy
                + eyy[i] * wy * wy)
    })
}

/// The displacement and velocity of a support's point (tower top, or string clamp) at its
/// states `s`.
fn point_of<T: Scalar>(support: &Support, s: &[T]) -> [[T; 3]; 2] {
    match support {
        Support::DeadEnd(_) => [[s[0], s[1], s[2]], [s[3], s[4], s[5]]],
        Support::Suspension(p, _) => {
            let [e, ex, ey, ..] = SuspensionParams::direction(s[0], s[1]);
            let l = T::constant(p.length);
            let one = T::constant(1.0);
            [
                [s[4] + l * e[0], s[5] + l * e[1], s[6] + l * (e[2] + one)],
                std::array::from_fn(|i| s[7 + i] + l * (ex[i] * s[2] + ey[i] * s[3])),
            ]
        }
    }
}

/// The energy of a string and its tower top, [`SuspensionParams::energy_on_tower`] without the
/// tip force's potential (the spans carry that), over [`Scalar`] for its exact derivative.
fn string_energy<T: Scalar>(p: &SuspensionParams, t: &TowerParams, s: &[T]) -> T {
    let c = T::constant;
    let m = p.moments();
    let [e, ex, ey, ..] = SuspensionParams::direction(s[0], s[1]);
    let dot = |a: [T; 3], b: [T; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let v = [s[7], s[8], s[9]];
    let e_dot: [T; 3] = std::array::from_fn(|i| ex[i] * s[2] + ey[i] * s[3]);
    let mut spring = c(0.0);
    for i in 0..3 {
        let w = std::f64::consts::TAU * t.frequency[i];
        spring = spring + c(0.5 * t.mass * w * w) * s[4 + i] * s[4 + i];
    }
    c(0.5 * (t.mass + m.mass)) * dot(v, v)
        + c(m.first) * dot(v, e_dot)
        + c(0.5 * m.second) * dot(e_dot, e_dot)
        + spring
        + c(p.gravity) * (c(m.mass) * s[6] + c(m.first) * e[2])
}

/// Tower-top acceleration without the carried force: −ω² u − 2ζω u̇ per direction.
fn tower_free_acceleration(t: &TowerParams, u: &[f64], v: &[f64]) -> [f64; 3] {
    std::array::from_fn(|i| {
        let w = std::f64::consts::TAU * t.frequency[i];
        -w * w * u[i] - 2.0 * t.damping_ratio[i] * w * v[i]
    })
}

impl LineSystem {
    pub fn new(params: &LineParams) -> Result<Self, LineError> {
        let n = params.spans.len();
        if n == 0 || n > MAX_SPANS {
            return Err(LineError(format!(
                "n_spans = {n} is invalid: must be in [1, {MAX_SPANS}]"
            )));
        }
        if params.supports.len() != n + 1 {
            return Err(LineError(format!(
                "{} supports for {n} spans: give n + 1",
                params.supports.len()
            )));
        }
        for (k, s) in params.supports.iter().enumerate() {
            let dead_end = k == 0 || k == n;
            let named = |e: crate::ParamError| LineError(format!("support{k}.{e}"));
            match s {
                Support::DeadEnd(t) if dead_end => t.validate().map_err(named)?,
                Support::Suspension(p, t) if !dead_end => {
                    t.validate().map_err(named)?;
                    p.validate().map_err(named)?
                }
                _ => {
                    return Err(LineError(format!(
                        "support{k}: supports 0 and n are dead-end towers, the others suspension strings"
                    )))
                }
            }
        }
        let spans = params
            .spans
            .iter()
            .enumerate()
            .map(|(j, p)| {
                SpanSystem::new(*p).map_err(|SpanError(e)| LineError(format!("span{}.{e}", j + 1)))
            })
            .collect::<Result<Vec<_>, _>>()?;
        let mut offset = 0;
        let span_offsets = spans
            .iter()
            .map(|s| {
                let o = offset;
                offset += s.state_len();
                o
            })
            .collect();
        let support_offsets = params
            .supports
            .iter()
            .map(|s| {
                let o = offset;
                offset += s.state_len();
                o
            })
            .collect();
        // G_j: columns from unit end accelerations (the end forces are affine in them).
        let rest = EndMotion::default();
        let mut inertia = Vec::with_capacity(n);
        let mut static_forces = Vec::with_capacity(n);
        for s in &spans {
            let zero = vec![0.0; s.state_len()];
            let base = s
                .evaluate_with(None, [0.0; 3], &rest, &zero)
                .ok_or_else(|| LineError("span at rest: no twist balance".into()))?
                .end_force;
            let mut g = [[0.0; 6]; 6];
            for c in 0..6 {
                let mut ends = rest;
                ends.acceleration[c / 3][c % 3] = 1.0;
                let f = s
                    .evaluate_with(None, [0.0; 3], &ends, &zero)
                    .ok_or_else(|| LineError("span at rest: no twist balance".into()))?
                    .end_force;
                for (r, row) in g.iter_mut().enumerate() {
                    row[c] = f[r / 3][r % 3] - base[r / 3][r % 3];
                }
            }
            inertia.push(g);
            static_forces.push(base);
        }
        let size = 3 * (n + 1);
        let mut coupling = DMatrix::zeros(size, size);
        for (j, g) in inertia.iter().enumerate() {
            for r in 0..6 {
                for c in 0..6 {
                    // Rows: the force at support j (end A) or j + 1 (end B); columns likewise.
                    coupling[(3 * j + r, 3 * j + c)] += g[r][c];
                }
            }
        }
        Ok(Self {
            spans,
            supports: params.supports.clone(),
            span_offsets,
            support_offsets,
            len: offset,
            inertia,
            static_forces,
            coupling,
        })
    }

    pub fn n_spans(&self) -> usize {
        self.spans.len()
    }

    /// Length of the whole state: the spans' (q, p), then the supports' states.
    pub fn state_len(&self) -> usize {
        self.len
    }

    /// Where span j's and support k's states start.
    pub fn span_offset(&self, j: usize) -> usize {
        self.span_offsets[j]
    }

    pub fn support_offset(&self, k: usize) -> usize {
        self.support_offsets[k]
    }

    /// The states of span j and of support k.
    pub fn span_state<'a>(&self, x: &'a [f64], j: usize) -> &'a [f64] {
        &x[self.span_offsets[j]..self.span_offsets[j] + self.spans[j].state_len()]
    }

    pub fn support_state<'a>(&self, x: &'a [f64], k: usize) -> &'a [f64] {
        let o = self.support_offsets[k];
        &x[o..o + self.supports[k].state_len()]
    }

    /// Span j's static end reactions (A, B; global) at the reference configuration.
    pub fn static_forces(&self, j: usize) -> [[f64; 3]; 2] {
        self.static_forces[j]
    }

    /// ∂(end forces)/∂(end accelerations) of span j (rows F_A, F_B; columns a_A, a_B).
    pub fn inertia(&self, j: usize) -> [[f64; 6]; 6] {
        self.inertia[j]
    }

    /// The displacement and velocity of support k's point (tower top, or string clamp).
    pub fn point(&self, x: &[f64], k: usize) -> [[f64; 3]; 2] {
        point_of(&self.supports[k], self.support_state(x, k))
    }

    /// Span j's end motion for support points `points` (displacement, velocity, acceleration).
    fn ends(points: &[[[f64; 3]; 3]], j: usize) -> EndMotion {
        EndMotion {
            displacement: [points[j][0], points[j + 1][0]],
            velocity: [points[j][1], points[j + 1][1]],
            acceleration: [points[j][2], points[j + 1][2]],
        }
    }

    /// Support k's point acceleration as c + D f for the force f it carries: (c, D by columns).
    fn support_affine(&self, x: &[f64], k: usize) -> ([f64; 3], [[f64; 3]; 3]) {
        let s = self.support_state(x, k);
        match &self.supports[k] {
            Support::DeadEnd(t) => {
                let c = tower_free_acceleration(t, &s[0..3], &s[3..6]);
                let mut d = [[0.0; 3]; 3];
                for (i, col) in d.iter_mut().enumerate() {
                    col[i] = 1.0 / t.mass;
                }
                (c, d)
            }
            Support::Suspension(p, t) => {
                let accel = |f: [Dual; 3]| {
                    let sd: [Dual; STRING_STATES] = std::array::from_fn(|i| Dual::constant(s[i]));
                    let (ev, a) = p.evaluate_on_tower(t, &sd, f);
                    clamp_acceleration(p, &sd, &ev, a)
                };
                let c = accel([Dual::constant(0.0); 3]).map(|v| v.v);
                let d = std::array::from_fn(|i| {
                    let f = std::array::from_fn(|m| Dual::new(0.0, if m == i { 1.0 } else { 0.0 }));
                    accel(f).map(|v| v.d)
                });
                (c, d)
            }
        }
    }

    /// The algebraic loop's matrix 1 − D G and right-hand side c + D F for the supports' D at
    /// `x`, the forces `f` and the supports' free parts `free(k)` (c, or its derivative).
    fn loop_system(
        &self,
        x: &[f64],
        f: &DVector<f64>,
        free: impl Fn(usize) -> [f64; 3],
    ) -> (DMatrix<f64>, DVector<f64>) {
        let size = 3 * (self.n_spans() + 1);
        let mut matrix = DMatrix::identity(size, size);
        let mut rhs = DVector::zeros(size);
        for k in 0..=self.n_spans() {
            let (_, d) = self.support_affine(x, k);
            let c = free(k);
            for r in 0..3 {
                let mut v = c[r];
                for (m, col) in d.iter().enumerate() {
                    v += col[r] * f[3 * k + m];
                    for cc in 0..size {
                        matrix[(3 * k + r, cc)] -= col[r] * self.coupling[(3 * k + m, cc)];
                    }
                }
                rhs[3 * k + r] = v;
            }
        }
        (matrix, rhs)
    }

    /// The whole section at state `x` with span j's loads `loads[j]` (None: still air).
    ///
    /// The wind seam: each span takes one [`Loads`]: one wind direction, and its speed uniform
    /// (times the profile) or interpolated between stations along the span ([`SpanAero`]).
    pub fn evaluate(&self, loads: &[Loads], x: &[f64]) -> Option<LineEvaluation> {
        let n = self.n_spans();
        let mut points: Vec<[[f64; 3]; 3]> = (0..=n)
            .map(|k| {
                let [u, v] = self.point(x, k);
                [u, v, [0.0; 3]]
            })
            .collect();
        // F⁰: the end forces at zero end accelerations.
        let mut base = Vec::with_capacity(n);
        let mut derivative = vec![0.0; self.len];
        for j in 0..n {
            let ends = Self::ends(&points, j);
            let state = self.span_state(x, j);
            let s = &self.spans[j];
            // One pass of the span's loads for its rates and its end forces.
            let (d, work) = s.derivative_and_work(loads[j], [0.0; 3], &ends, state)?;
            derivative[self.span_offsets[j]..self.span_offsets[j] + d.len()].copy_from_slice(&d);
            base.push(s.evaluate_from(&ends, state, &d, &work));
        }
        let mut f0 = DVector::zeros(3 * (n + 1));
        for (j, st) in base.iter().enumerate() {
            for e in 0..2 {
                for i in 0..3 {
                    f0[3 * (j + e) + i] += st.end_force[e][i];
                }
            }
        }
        // (1 − D G) a = c + D F⁰.
        let (matrix, rhs) = self.loop_system(x, &f0, |k| self.support_affine(x, k).0);
        let a = matrix.lu().solve(&rhs)?;
        let forces = &f0 + &self.coupling * &a;
        for (k, p) in points.iter_mut().enumerate() {
            p[2] = [a[3 * k], a[3 * k + 1], a[3 * k + 2]];
        }
        let mut end_forces = Vec::with_capacity(n);
        let mut energy = 0.0;
        for (j, st) in base.iter().enumerate() {
            let g = &self.inertia[j];
            let aj: [f64; 6] = std::array::from_fn(|c| a[3 * j + c]);
            let f: [[f64; 3]; 2] = std::array::from_fn(|e| {
                std::array::from_fn(|i| {
                    st.end_force[e][i] + (0..6).map(|c| g[3 * e + i][c] * aj[c]).sum::<f64>()
                })
            });
            end_forces.push(f);
            let fs = &self.static_forces[j];
            energy += st.energy
                - (0..2)
                    .map(|e| (0..3).map(|i| fs[e][i] * points[j + e][0][i]).sum::<f64>())
                    .sum::<f64>();
        }
        let mut tower_forces = Vec::with_capacity(n + 1);
        let mut string_tensions = Vec::with_capacity(n + 1);
        for k in 0..=n {
            let f = [forces[3 * k], forces[3 * k + 1], forces[3 * k + 2]];
            let s = self.support_state(x, k);
            let o = self.support_offsets[k];
            match &self.supports[k] {
                Support::DeadEnd(t) => {
                    derivative[o..o + 3].copy_from_slice(&s[3..6]);
                    derivative[o + 3..o + 6].copy_from_slice(&points[k][2]);
                    let spring: f64 = (0..3)
                        .map(|i| {
                            let w = std::f64::consts::TAU * t.frequency[i];
                            0.5 * t.mass * (s[3 + i] * s[3 + i] + w * w * s[i] * s[i])
                        })
                        .sum();
                    energy += spring;
                    tower_forces.push(f);
                    string_tensions.push(0.0);
                }
                Support::Suspension(p, t) => {
                    if !(s[1].is_finite() && s[1].abs() < MAX_ACROSS_SWING) {
                        return None;
                    }
                    let st: [f64; STRING_STATES] = s.try_into().ok()?;
                    let (ev, _) = p.evaluate_on_tower(t, &st, f);
                    let d = p.rhs_on_tower(t, &st, f);
                    derivative[o..o + STRING_STATES].copy_from_slice(&d);
                    energy += string_energy(p, t, &st);
                    tower_forces.push(ev.reaction);
                    string_tensions.push(ev.tension);
                }
            }
        }
        if !derivative.iter().all(|v| v.is_finite()) {
            return None;
        }
        Some(LineEvaluation {
            derivative,
            end_forces,
            tension_increments: base.iter().map(|s| s.tension_increment).collect(),
            span_energies: base.iter().map(|s| s.energy).collect(),
            twists: base.into_iter().map(|s| s.twist).collect(),
            points,
            tower_forces,
            string_tensions,
            energy,
        })
    }

    /// The exact directional derivative of [`LineSystem::evaluate`] at `x` along `dx`, with
    /// every span's coefficient table and wind `aero[j]` (the spans' exact tangents need the
    /// aerodynamics: a table and a wind, U = 0 for still air). Composed from the parts' exact
    /// derivatives: each span's [`SpanSystem::tangent`] at the solved end accelerations, along
    /// the supports' point motion (dual numbers); the loop's derivative from
    /// (1 − D G) da = (dc + dD F) + D dF⁰ with the same matrix, dc + dD F from the supports'
    /// equations on dual numbers at the solved forces; then the supports' equations on dual
    /// numbers along (dx, dF).
    pub fn tangent(
        &self,
        aero: &[SpanAero],
        x: &[f64],
        dx: &[f64],
    ) -> Result<LineTangent, LineError> {
        let n = self.n_spans();
        let loads: Vec<Loads> = aero.iter().copied().map(Some).collect();
        let ev = self
            .evaluate(&loads, x)
            .ok_or_else(|| LineError("the section cannot be evaluated at this state".into()))?;
        let dual = |k: usize| -> Vec<Dual> {
            let (s, d) = (self.support_state(x, k), self.support_state(dx, k));
            s.iter().zip(d).map(|(&v, &dv)| Dual::new(v, dv)).collect()
        };
        let mut d_points: Vec<[[f64; 3]; 3]> = (0..=n)
            .map(|k| {
                let [u, v] = point_of(&self.supports[k], &dual(k));
                [u.map(|c| c.d), v.map(|c| c.d), [0.0; 3]]
            })
            .collect();
        let mut derivative = vec![0.0; self.len];
        let mut span_tangents = Vec::with_capacity(n);
        let mut df0 = DVector::zeros(3 * (n + 1));
        for j in 0..n {
            let ends = Self::ends(&ev.points, j);
            let mut d_ends = Self::ends(&d_points, j);
            d_ends.acceleration = [[0.0; 3]; 2];
            let direction = Direction {
                wind: [0.0; 3],
                stations: [0.0; MAX_WIND_STATIONS],
                ends: d_ends,
                state: self.span_state(dx, j),
            };
            let t = self.spans[j]
                .tangent(aero[j], &ends, self.span_state(x, j), &direction)
                .map_err(|SpanError(e)| LineError(format!("span{}: {e}", j + 1)))?;
            let o = self.span_offsets[j];
            derivative[o..o + t.derivative.len()].copy_from_slice(&t.derivative);
            for e in 0..2 {
                for i in 0..3 {
                    df0[3 * (j + e) + i] += t.end_force[e][i];
                }
            }
            span_tangents.push(t);
        }
        let mut forces = DVector::zeros(3 * (n + 1));
        for k in 0..=n {
            let f = &ev.tower_forces[k];
            let carried: [f64; 3] = match &self.supports[k] {
                Support::DeadEnd(_) => *f,
                // The spans' force on the clamp, not the string's on the crossarm.
                Support::Suspension(..) => {
                    std::array::from_fn(|i| ev.end_forces[k - 1][1][i] + ev.end_forces[k][0][i])
                }
            };
            for i in 0..3 {
                forces[3 * k + i] = carried[i];
            }
        }
        let free_derivative = |k: usize| -> [f64; 3] {
            let s = self.support_state(x, k);
            let d = self.support_state(dx, k);
            match &self.supports[k] {
                Support::DeadEnd(t) => tower_free_acceleration(t, &d[0..3], &d[3..6]),
                Support::Suspension(p, t) => {
                    let sd: [Dual; STRING_STATES] = std::array::from_fn(|i| Dual::new(s[i], d[i]));
                    let f = std::array::from_fn(|i| Dual::constant(forces[3 * k + i]));
                    let (e, a) = p.evaluate_on_tower(t, &sd, f);
                    clamp_acceleration(p, &sd, &e, a).map(|v| v.d)
                }
            }
        };
        let (matrix, rhs) = self.loop_system(x, &df0, free_derivative);
        let da = matrix
            .lu()
            .solve(&rhs)
            .ok_or_else(|| LineError("the acceleration loop is singular".into()))?;
        let dforces = &df0 + &self.coupling * &da;
        for (k, p) in d_points.iter_mut().enumerate() {
            p[2] = [da[3 * k], da[3 * k + 1], da[3 * k + 2]];
        }
        let mut end_forces = Vec::with_capacity(n);
        let mut energy = 0.0;
        for (j, t) in span_tangents.iter().enumerate() {
            let g = &self.inertia[j];
            let aj: [f64; 6] = std::array::from_fn(|c| da[3 * j + c]);
            end_forces.push(std::array::from_fn(|e| {
                std::array::from_fn(|i| {
                    t.end_force[e][i] + (0..6).map(|c| g[3 * e + i][c] * aj[c]).sum::<f64>()
                })
            }));
            let fs = &self.static_forces[j];
            energy += t.energy
                - (0..2)
                    .map(|e| {
                        (0..3)
                            .map(|i| fs[e][i] * d_points[j + e][0][i])
                            .sum::<f64>()
                    })
                    .sum::<f64>();
        }
        let mut tower_forces = Vec::with_capacity(n + 1);
        let mut string_tensions = Vec::with_capacity(n + 1);
        for k in 0..=n {
            let s = self.support_state(x, k);
            let d = self.support_state(dx, k);
            let o = self.support_offsets[k];
            let df = [dforces[3 * k], dforces[3 * k + 1], dforces[3 * k + 2]];
            match &self.supports[k] {
                Support::DeadEnd(t) => {
                    derivative[o..o + 3].copy_from_slice(&d[3..6]);
                    derivative[o + 3..o + 6].copy_from_slice(&d_points[k][2]);
                    energy += (0..3)
                        .map(|i| {
                            let w = std::f64::consts::TAU * t.frequency[i];
                            t.mass * (s[3 + i] * d[3 + i] + w * w * s[i] * d[i])
                        })
                        .sum::<f64>();
                    tower_forces.push(df);
                    string_tensions.push(0.0);
                }
                Support::Suspension(p, t) => {
                    let sd: [Dual; STRING_STATES] = std::array::from_fn(|i| Dual::new(s[i], d[i]));
                    let f = std::array::from_fn(|i| Dual::new(forces[3 * k + i], df[i]));
                    let (e, _) = p.evaluate_on_tower(t, &sd, f);
                    let r = p.rhs_on_tower(t, &sd, f);
                    for (i, v) in r.iter().enumerate() {
                        derivative[o + i] = v.d;
                    }
                    energy += string_energy(p, t, &sd).d;
                    tower_forces.push(e.reaction.map(|v| v.d));
                    string_tensions.push(e.tension.d);
                }
            }
        }
        Ok(LineTangent {
            derivative,
            end_forces,
            tension_increments: span_tangents.iter().map(|t| t.tension_increment).collect(),
            span_energies: span_tangents.iter().map(|t| t.energy).collect(),
            twists: span_tangents.into_iter().map(|t| t.twist).collect(),
            points: d_points,
            tower_forces,
            string_tensions,
            energy,
        })
    }

    /// d/dt of the state ([`LineSystem::evaluate`]).
    pub fn derivative(&self, loads: &[Loads], x: &[f64]) -> Option<Vec<f64>> {
        self.evaluate(loads, x).map(|e| e.derivative)
    }

    /// The configuration coordinates (the states that are positions): each span's amplitudes
    /// q, each support's displacement (and a string's φ_x, φ_y).
    fn positions(&self) -> Vec<usize> {
        let mut idx = Vec::new();
        for (j, s) in self.spans.iter().enumerate() {
            idx.extend((0..s.n).map(|i| self.span_offsets[j] + i));
        }
        for (k, s) in self.supports.iter().enumerate() {
            let o = self.support_offsets[k];
            match s {
                Support::DeadEnd(_) => idx.extend(o..o + 3),
                Support::Suspension(..) => idx.extend([o, o + 1, o + 4, o + 5, o + 6]),
            }
        }
        idx
    }

    /// The rates of the momenta / velocities paired with [`LineSystem::positions`].
    fn rates(&self) -> Vec<usize> {
        let mut idx = Vec::new();
        for (j, s) in self.spans.iter().enumerate() {
            idx.extend((0..s.n).map(|i| self.span_offsets[j] + s.n + i));
        }
        for (k, s) in self.supports.iter().enumerate() {
            let o = self.support_offsets[k];
            match s {
                Support::DeadEnd(_) => idx.extend(o + 3..o + 6),
                Support::Suspension(..) => idx.extend([o + 2, o + 3, o + 7, o + 8, o + 9]),
            }
        }
        idx
    }

    /// The static equilibrium at rest under `loads` (still air: None for every span), by
    /// Newton's method on the momentum rates and accelerations over the configuration
    /// coordinates, with a Jacobian from central differences of the exact right-hand side (a
    /// study and test helper, not used in time stepping: the FMU starts from its initial state).
    pub fn static_equilibrium(&self, loads: &[Loads]) -> Result<Vec<f64>, LineError> {
        let (pos, rates) = (self.positions(), self.rates());
        let mut x = vec![0.0; self.len];
        let residual = |x: &[f64]| -> Result<DVector<f64>, LineError> {
            let d = self
                .derivative(loads, x)
                .ok_or_else(|| LineError("static equilibrium: not evaluable".into()))?;
            Ok(DVector::from_iterator(
                rates.len(),
                rates.iter().map(|&i| d[i]),
            ))
        };
        for _ in 0..60 {
            let r = residual(&x)?;
            let mut jac = DMatrix::zeros(rates.len(), pos.len());
            for (c, &i) in pos.iter().enumerate() {
                let step = 1e-6 * (1e-3 + x[i].abs());
                let (mut xp, mut xm) = (x.clone(), x.clone());
                xp[i] += step;
                xm[i] -= step;
                let col = (residual(&xp)? - residual(&xm)?) / (2.0 * step);
                jac.set_column(c, &col);
            }
            let dx = jac
                .lu()
                .solve(&(-&r))
                .ok_or_else(|| LineError("static equilibrium: singular Jacobian".into()))?;
            for (&i, d) in pos.iter().zip(dx.iter()) {
                x[i] += d;
            }
            let largest = pos.iter().fold(0.0f64, |m, &i| m.max(x[i].abs()));
            if dx.amax() < 1e-12 * (1e-3 + largest) {
                return Ok(x);
            }
        }
        Err(LineError(
            "static equilibrium: Newton did not converge in 60 iterations".into(),
        ))
    }
}

#[cfg(test)]
mod tests;
