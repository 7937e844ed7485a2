//! An inclined, shallow, elastic iced cable span between two supports ([S002], whose equations
//! were lost in the text the project worked from; rebuilt from the sources it cites; keys of
//! docs/references.md). No FMI types.
//!
//! * Cable statics and linear dynamics: [Irvine1974], [Irvine1981] (*Cable Structures*)
//!   ch. 2–4: parabolic sag, quasi-static stretching with the tension increment
//!   h = (EA/L_e) ∫ (Y0' y' + ½ (x'² + y'²)) ds (the span-averaged strain), λ² parameter;
//!   an inclined chord is treated as in [Irvine1981] §3.6: load normal to the chord q = m g cos θ_c,
//!   tension uniform in the dynamics, its chord-wise variation m g sin θ_c carried to the ends.
//! * Twist, ice eccentricity and quasi-steady loads on the curved beam: [Luongo2007],
//!   [Luongo2008], [Luongo2009]: stretching and longitudinal motion statically condensed (their
//!   "reduced equations"), which gives the quadratic and cubic nonlinearities of [S002];
//!   twist coupled to translation by the offset mass centre (inertia, gravity) and by the
//!   aerodynamic angle of attack. [Rega2004] reviews these cable models.
//! * The solution is split into a quasi-static part carrying the support motion and a dynamic
//!   part on Galerkin sine modes ([S002], its Eqs. 27–32; [Irvine1981]'s quasi-static shape for a
//!   support displacement).
//!
//! Frames (docs/span.md, "Conventions"): global X horizontal along the line from end A to end B, Y
//! horizontal across it, Z up. Chord direction e_1 = (cos θ_c, 0, sin θ_c); in-plane normal
//! e_y = (−sin θ_c, 0, cos θ_c); out-of-plane e_x = Y. (e_x, e_y, e_1) is right-handed, so each
//! station is a cross-section of the section model with x = out-of-plane, y = in-plane normal,
//! θ = twist about e_1, and the section's aerodynamics ([`aero_loads`]) apply unchanged.
//!
//! Fields, s ∈ [0, L] along the chord, ξ = s/L:
//! ```text
//! y(s,t) = y_A (1−ξ) + y_B ξ + c_P ξ(1−ξ) + Σ_k a_k sin kπξ        in-plane (from the sag Y0)
//! x(s,t) = x_A (1−ξ) + x_B ξ              + Σ_k b_k sin kπξ        out-of-plane
//! θ(s,t) =                                   Σ_k c_k sin kπξ        twist (ends held)
//! Y0 = −(q/2T) s (L−s),   c_P = h_qs q L²/(2T²),   h_qs = (EA/L_e) Δu_1 / (1 + λ²/12)
//! ```
//! with Δu_1 the chord-wise relative end displacement. The first three terms are the linear
//! static response to the end displacements (the quasi-static part); the sine amplitudes are the
//! dynamic part. Lagrange's equations with the kinetic energy
//! T = ½ ∫ (ẋ, ẏ, θ̇)ᵀ M_s (ẋ, ẏ, θ̇) ds (M_s the section's mass matrix at the reference,
//! [`mass_matrix`]: the eccentricity coupling is linear in the dynamic twist) and the potential
//! ```text
//! V = ½ T ∫ (x'² + y'²) + (L_e/2EA) h² + ½ GJ ∫ θ'² + m g cos θ_c L_e ∫ (sin(γ0+θ) − sin γ0 − θ cos γ0)
//! ```
//! (the weight's linear work cancels T ∫ Y0' y', [Irvine1981] eq. 4.3; the reference configuration is
//! in equilibrium, the gravity torque of the offset mass being held by a pre-twist) give, for the
//! dynamic coordinates q with momenta p = M q̇ + B v_qs (v_qs: quasi-static velocities),
//! ```text
//! q̇ = M⁻¹ (p − B v_qs),    ṗ = −∂V/∂q − C q̇ + ∫ Φᵀ (F_x, F_y, M_θ) ds
//! ```
//! The momentum form needs the support velocity, not its acceleration. C is modal: each linear
//! mode i of (K, M) gets 2 ζ_i ω_i. The loads are the section's quasi-steady loads at
//! Gauss–Legendre points, with the local twist in the angle of attack and the local wind speed.

use std::f64::consts::PI;
use std::fmt;

use nalgebra::{Cholesky, DMatrix, DVector, Dyn, SymmetricEigen};

use icedsection_numerics::quadrature::gauss_legendre;

use crate::section::aero_derivatives::aero_derivatives;
use crate::section::aero_table::AeroTable;
use crate::section::aerodynamics::{LoadContext, Wind};
use crate::section::dynamics::mass_matrix;
use crate::section::params::{SectionParams, THETA, X, Y};

/// Most modes per family (in-plane, out-of-plane, twist).
/// The chord angles of a shallow cable: |chord_angle| < 1.2 rad (69°).
pub const MAX_CHORD_ANGLE: f64 = 1.2;
pub const MAX_MODES: usize = 10;
/// The modes a span starts with (in-plane, out-of-plane, twist): five in-plane sines give
/// Irvine's first three in-plane frequencies within 0.41 % for every λ² (the worst near
/// λ² = 150), three out-of-plane sines the first three out-of-plane ones exactly, one twist sine
/// the first twist mode (docs/span.md, "Modes and their error").
pub const DEFAULT_MODES: [usize; 3] = [5, 3, 1];
/// Index of each mode family.
pub const IN_PLANE: usize = 0;
pub const OUT_OF_PLANE: usize = 1;
pub const TWIST: usize = 2;
pub const FAMILY_NAMES: [&str; 3] = ["in-plane", "out-of-plane", "twist"];

/// Wind speed along the span: U(s) = U (z(s)/z_ref)^α (power law), z(s) the height of the
/// deformed-at-rest cable above ground. α = 0: uniform.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WindProfile {
    /// Height of end A above ground [m].
    pub height_a: f64,
    /// Height at which U is given [m].
    pub reference_height: f64,
    /// Power-law exponent α [-].
    pub exponent: f64,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpanParams {
    /// Chord length L between the supports [m].
    pub length: f64,
    /// Chord angle θ_c above the horizontal, end B higher when positive [rad].
    pub chord_angle: f64,
    /// Static chord tension T at mid-span [N] (used when `sag` is 0).
    pub tension: f64,
    /// Mid-span sag d normal to the chord [m]; > 0 sets T = q L² / (8 d).
    pub sag: f64,
    /// Axial stiffness EA [N].
    pub axial_stiffness: f64,
    /// Torsional stiffness GJ [N·m²].
    pub torsional_stiffness: f64,
    /// Gravitational acceleration g [m/s²].
    pub gravity: f64,
    /// The cross-section: mass incl. ice, J about the mass centre, eccentricity L_e and γ0 in the
    /// reference configuration, D, ρ, ν, R_δ, δ (its `frequency`, `damping_ratio`, `locked` are
    /// not used by the span).
    pub section: SectionParams,
    /// Rotation of the cross-section (its ice) in the reference configuration: the still-air
    /// angle of attack is ψ − θ_ref [rad].
    pub reference_rotation: f64,
    /// Structural damping ratio of the modes of each family [-].
    pub damping_ratio: [f64; 3],
    /// Number of sine modes of each family (in-plane, out-of-plane, twist), each ≤ MAX_MODES.
    pub modes: [usize; 3],
    /// Twist without inertia: its amplitudes follow from the torque balance at every instant
    /// instead of being states (see [`SpanSystem::twist_amplitudes`]).
    pub quasi_static_twist: bool,
    pub profile: WindProfile,
    /// Gauss points for the loads along the span (0: [`default_gauss_points`]).
    pub gauss_points: usize,
}

impl Default for SpanParams {
    /// A 200 m ACSR span of the section's default conductor: T = 25 kN (sag 3.5 m, λ² ≈ 23),
    /// EA = 29 MN, GJ = 100 N·m² (first twist mode ≈ 1.8 Hz), [`DEFAULT_MODES`].
    fn default() -> Self {
        Self {
            length: 200.0,
            chord_angle: 0.0,
            tension: 25_000.0,
            sag: 0.0,
            axial_stiffness: 2.9e7,
            torsional_stiffness: 100.0,
            gravity: 9.81,
            section: SectionParams::default(),
            reference_rotation: 0.0,
            damping_ratio: [0.005; 3],
            modes: DEFAULT_MODES,
            quasi_static_twist: false,
            profile: WindProfile {
                height_a: 20.0,
                reference_height: 20.0,
                exponent: 0.0,
            },
            gauss_points: 0,
        }
    }
}

/// A parameter outside its range, or a reference configuration that cannot be used.
#[derive(Debug, Clone, PartialEq)]
pub struct SpanError(pub String);

impl fmt::Display for SpanError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for SpanError {}

fn invalid(name: &str, value: f64, requirement: &str) -> SpanError {
    SpanError(format!("{name} = {value} is invalid: {requirement}"))
}

impl SpanParams {
    /// Load per unit length normal to the chord, q = m g cos θ_c [N/m].
    pub fn normal_load(&self) -> f64 {
        self.section.mass * self.gravity * self.chord_angle.cos()
    }

    /// Static chord tension T [N] (from the sag when one is given).
    pub fn static_tension(&self) -> f64 {
        if self.sag > 0.0 {
            self.normal_load() * self.length * self.length / (8.0 * self.sag)
        } else {
            self.tension
        }
    }

    pub fn validate(&self) -> Result<(), SpanError> {
        self.section
            .validate()
            .map_err(|e| SpanError(e.to_string()))?;
        for (name, v) in [
            ("L", self.length),
            ("EA", self.axial_stiffness),
            ("GJ", self.torsional_stiffness),
            ("g", self.gravity),
            ("z_ref", self.profile.reference_height),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(invalid(name, v, "must be finite and > 0"));
            }
        }
        if !(self.sag.is_finite() && self.sag >= 0.0) {
            return Err(invalid("sag", self.sag, "must be finite and >= 0"));
        }
        if self.sag == 0.0 && !(self.tension.is_finite() && self.tension > 0.0) {
            return Err(invalid("T", self.tension, "must be finite and > 0"));
        }
        if self.sag > 0.125 * self.length {
            return Err(invalid(
                "sag",
                self.sag,
                "the shallow-cable model needs sag <= L/8",
            ));
        }
        if !(self.chord_angle.is_finite() && self.chord_angle.abs() < MAX_CHORD_ANGLE) {
            return Err(invalid(
                "chord_angle",
                self.chord_angle,
                "must be within +-1.2 rad (69 deg): steeper chords are not shallow cables",
            ));
        }
        for (i, name) in ["zeta_in", "zeta_out", "zeta_twist"].iter().enumerate() {
            let v = self.damping_ratio[i];
            if !(v.is_finite() && v >= 0.0) {
                return Err(invalid(name, v, "must be finite and >= 0"));
            }
        }
        for (name, v) in [
            ("theta_ref", self.reference_rotation),
            ("alpha_profile", self.profile.exponent),
            ("z_A", self.profile.height_a),
        ] {
            if !v.is_finite() {
                return Err(invalid(name, v, "must be finite"));
            }
        }
        for (i, name) in ["n_in", "n_out", "n_twist"].iter().enumerate() {
            if self.modes[i] > MAX_MODES {
                return Err(SpanError(format!(
                    "{name} = {} is invalid: at most {MAX_MODES} modes",
                    self.modes[i]
                )));
            }
        }
        if self.modes.iter().sum::<usize>() == 0 {
            return Err(SpanError(
                "n_in = n_out = n_twist = 0 is invalid: the span needs at least one mode".into(),
            ));
        }
        if self.gauss_points > 400 {
            return Err(SpanError(format!(
                "n_gauss = {} is invalid: at most 400",
                self.gauss_points
            )));
        }
        Ok(())
    }
}

/// Most wind-speed stations along a span ([`SpanAero`]).
pub const MAX_WIND_STATIONS: usize = 5;

/// Quasi-steady aerodynamics: the coefficient table, the wind, and the wind speeds at m
/// stations along the chord (docs/span.md, "Wind along the span"). Empty (m = 0): the speed at
/// s is U (z(s)/z_ref)^α ([`WindProfile`]). 2 ≤ m ≤ [`MAX_WIND_STATIONS`]: the stations lie at
/// ξ_i = i/(m−1), i = 0..m−1 (both ends included), the speed between two of them is linear in
/// ξ, and U of the wind is not used (its ψ and ϕ are, span-wide).
pub type SpanAero<'a> = (&'a AeroTable, &'a Wind, &'a [f64]);

/// Optional quasi-steady aerodynamics ([`SpanAero`]; None: still air).
pub type Loads<'a> = Option<SpanAero<'a>>;

/// Checks a station count m of [`SpanAero`]: 0 or 2..=[`MAX_WIND_STATIONS`].
pub fn check_wind_stations(m: usize) -> Result<(), SpanError> {
    if m == 1 || m > MAX_WIND_STATIONS {
        return Err(SpanError(format!(
            "wind_stations = {m} is invalid: 0 (U with the power-law profile) or 2..={MAX_WIND_STATIONS}"
        )));
    }
    Ok(())
}

/// Displacements, velocities and accelerations of the two ends in the global frame (X, Y, Z);
/// index 0 = A, 1 = B. The motion of the span needs only the displacements and velocities (the
/// momentum form); the accelerations enter the end forces alone, as the inertia of the
/// quasi-static part ([`SpanSystem::evaluate`]).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct EndMotion {
    pub displacement: [[f64; 3]; 2],
    pub velocity: [[f64; 3]; 2],
    pub acceleration: [[f64; 3]; 2],
}

/// The quasi-static part: coefficients of the end shapes (1−ξ, ξ, ξ(1−ξ) for y; 1−ξ, ξ for x),
/// their rates and accelerations, and the chord-wise relative end displacement Δu_1.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct QuasiStatic {
    pub y: [f64; 3],
    pub x: [f64; 2],
    pub y_rate: [f64; 3],
    pub x_rate: [f64; 2],
    pub y_acceleration: [f64; 3],
    pub x_acceleration: [f64; 2],
    pub chord_stretch: f64,
}

impl QuasiStatic {
    /// The quasi-static velocities v_qs = (ẏ coefficients, ẋ coefficients).
    pub fn rates(&self) -> [f64; 5] {
        let ([a, b, c], [d, e]) = (self.y_rate, self.x_rate);
        [a, b, c, d, e]
    }

    /// Their accelerations v̇_qs, in the same order.
    pub fn accelerations(&self) -> [f64; 5] {
        let ([a, b, c], [d, e]) = (self.y_acceleration, self.x_acceleration);
        [a, b, c, d, e]
    }
}

/// Irvine's symmetric in-plane frequencies ω̄ = ω L / √(T/m), ascending: the roots of
/// tan(ω̄/2) = ω̄/2 − (4/λ²)(ω̄/2)³ ([Irvine1974] eq. 21; [Irvine1981] eq. 4.17), one
/// per branch of the tangent, by bisection. The closed form the Galerkin model is checked against.
pub fn irvine_symmetric(lambda2: f64, count: usize) -> Vec<f64> {
    let f = |w: f64| (0.5 * w).tan() - 0.5 * w + 4.0 / lambda2 * (0.5 * w).powi(3);
    let mut roots = Vec::with_capacity(count);
    let mut j = 0;
    while roots.len() < count {
        // ω̄/2 in ((j − ½)π, (j + ½)π): tan runs from −∞ to +∞ and f increases there.
        let (mut lo, mut hi) = (
            2.0 * ((j as f64 - 0.5) * PI + 1e-12).max(1e-9),
            2.0 * ((j as f64 + 0.5) * PI - 1e-12),
        );
        if f(lo) < 0.0 && f(hi) > 0.0 {
            for _ in 0..200 {
                let mid = 0.5 * (lo + hi);
                if f(mid) > 0.0 {
                    hi = mid
                } else {
                    lo = mid
                }
            }
            roots.push(0.5 * (lo + hi));
        }
        j += 1;
    }
    roots
}

/// The Gauss–Legendre points for the loads when `n_gauss` = 0: 2 n_max + 12 for n_max sines in
/// the largest family. The N-point rule is exact for polynomials of degree 2N − 1, and a product
/// of two basis functions (sin kπξ sin jπξ with k + j ≤ 2 n_max, the end shapes' polynomials
/// times sines) is a polynomial to 1e-13 at a degree growing like π n_max (its Chebyshev
/// coefficients on [0, 1] are Bessel values J_m((k+j)π/2), which vanish fast past
/// m = (k+j)π/2). 2 n_max + 12 is the smallest such rule, with one point to spare, that
/// integrates every such product to 1e-13 for n_max = 1 … 10 (`tests/span_physics.rs`): the part
/// of the loads linear in the fields (gravity, uniform loads, the linearised aerodynamic damping
/// and stiffness with constant coefficients) is integrated exactly, and the nonlinear rest
/// converges with the count (ibid.). The former 4 n_max + 8 cost 1.5x the points at 10 modes.
pub fn default_gauss_points(modes: [usize; 3]) -> usize {
    2 * modes.iter().copied().max().unwrap_or(1) + 12
}

/// Shape function k of a sine family at ξ: (value, d/dξ).
fn sine(k: usize, xi: f64) -> (f64, f64) {
    let w = k as f64 * PI;
    let (s, c) = (w * xi).sin_cos();
    (s, w * c)
}

/// sin kπξ for k = 1 … MAX_MODES from one sine and cosine, by rotating (cos, sin) of kπξ by πξ
/// (rounding errors grow like k, not faster).
fn sines(xi: f64) -> [f64; MAX_MODES] {
    let (s1, c1) = (PI * xi).sin_cos();
    let (mut s, mut c) = (s1, c1);
    std::array::from_fn(|_| {
        let out = s;
        (s, c) = (s * c1 + c * s1, c * c1 - s * s1);
        out
    })
}

/// Quasi-static shapes (value, d/dξ): 1 − ξ, ξ, ξ(1 − ξ).
fn end_shape(i: usize, xi: f64) -> (f64, f64) {
    match i {
        0 => (1.0 - xi, -1.0),
        1 => (xi, 1.0),
        _ => (xi * (1.0 - xi), 1.0 - 2.0 * xi),
    }
}

/// Basis function i (value, d/dξ) of a field with `n_qs` quasi-static shapes before its sines.
fn basis(n_qs: usize, i: usize, xi: f64) -> (f64, f64) {
    if i < n_qs {
        end_shape(i, xi)
    } else {
        sine(i + 1 - n_qs, xi)
    }
}

/// The span's equations with every matrix precomputed: built once per initialisation.
#[derive(Debug, Clone)]
pub struct SpanSystem {
    pub params: SpanParams,
    /// Static chord tension T [N], normal load q [N/m], EA/L_e [N/m], λ², effective length L_e.
    pub tension: f64,
    pub normal_load: f64,
    pub stretch_stiffness: f64,
    pub lambda2: f64,
    pub effective_length: f64,
    /// Dynamic coordinates (states): n_in in-plane, n_out out-of-plane, then n_twist twist
    /// amplitudes unless the twist is quasi-static.
    pub n: usize,
    /// For a quasi-static twist: the twist stiffness GJ ∫φ'φ' + gravity, factorised.
    twist_stiffness: Option<Cholesky<f64, Dyn>>,
    offsets: [usize; 3],
    mass: DMatrix<f64>,
    /// p = M q̇ + B v_qs with v_qs = (ẏ_A, ẏ_B, ċ_P, ẋ_A, ẋ_B).
    qs_coupling: DMatrix<f64>,
    damping: DMatrix<f64>,
    stiffness: DMatrix<f64>,
    /// Linear undamped modes of (K, M), ascending: ω [rad/s], family, M-normalised shapes.
    pub frequencies: Vec<f64>,
    pub mode_families: Vec<usize>,
    pub mode_shapes: DMatrix<f64>,
    /// What the right-hand side multiplies, row-major: ∫ ψ_i' ψ_j' ds over the y basis
    /// (3 end shapes + n_in sines) and the x basis (2 + n_out), ∫ Y0' ψ_i' ds over the y basis,
    /// ∫ φ_j' φ_k' ds of the twist sines, M, M⁻¹, C, B (n × 5) and the kinetic-energy matrix of
    /// the quasi-static velocities M_qs.
    g1_y_rows: SparseRows,
    g1_x_rows: SparseRows,
    g_y_row: Vec<f64>,
    g1_t_rows: SparseRows,
    mass_rows: SparseRows,
    mass_inverse: SparseRows,
    damping_rows: SparseRows,
    coupling_rows: Vec<f64>,
    qs_mass_rows: Vec<f64>,
    /// m g cos θ_c L_e: the offset mass's weight normal to the chord times its lever arm.
    gravity_coefficient: f64,
    /// Load stations: s, weight, wind factor, and the shape functions there, one row per point
    /// (the y basis, the x basis, the twist sines; [`SpanSystem::station`]).
    gauss_s: Vec<f64>,
    gauss_w: Vec<f64>,
    wind_factor: Vec<f64>,
    /// The linear interpolation between wind stations at each Gauss point, for every station
    /// count m = 2..=MAX_WIND_STATIONS (row m − 2): (i, w) with U(ξ_g) = U_i + w (U_{i+1} − U_i).
    station_weights: Vec<(usize, f64)>,
    stations: Vec<f64>,
    station_width: usize,
    /// The same shape functions transposed, one contiguous row per basis function over all the
    /// points (`shape_rows`), and times the Gauss weights (`weighted_rows`): the fields at the
    /// points and the loads' work over the basis are dense mat-vecs ([`SpanSystem::generalised_forces`]).
    shape_rows: Vec<f64>,
    weighted_rows: Vec<f64>,
    /// [`SpanSystem::chord_frame`], computed once (every right-hand side needs it).
    frame: [[f64; 3]; 3],
}

/// Gauss points the right-hand side handles at a time (its stack buffers' length).
const CHUNK: usize = 32;

/// The largest coefficient vectors: the y basis (3 end shapes and the in-plane sines), the x
/// basis (2 end shapes and the out-of-plane sines) and the dynamic coordinates. The right-hand
/// side works on stack arrays of these sizes.
const NY: usize = 3 + MAX_MODES;
const NX: usize = 2 + MAX_MODES;
const NQ: usize = 3 * MAX_MODES;

/// Σ a_i b_i over the shorter of the two, in four interleaved partial sums (which vectorise).
fn dot(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len().min(b.len());
    let (a, b) = (&a[..n], &b[..n]);
    let mut partial = [0.0; 4];
    let (chunks_a, chunks_b) = (a.chunks_exact(4), b.chunks_exact(4));
    let tail: f64 = chunks_a
        .remainder()
        .iter()
        .zip(chunks_b.remainder())
        .map(|(x, y)| x * y)
        .sum();
    for (x, y) in chunks_a.zip(chunks_b) {
        for i in 0..4 {
            partial[i] += x[i] * y[i];
        }
    }
    (partial[0] + partial[2]) + (partial[1] + partial[3]) + tail
}

/// A square matrix by its entries that matter, row by row: the Galerkin matrices are mostly
/// zeros by the orthogonality of the sines (M, M⁻¹, G₁ of the sines and twist, much of C), which
/// their quadrature leaves as noise of ~1e-17 of the diagonal. Entries within 1e-13 of the
/// geometric mean of their row's and column's diagonal entries are dropped: a product changes by
/// less than rounding and costs its nonzeros instead of n².
#[derive(Debug, Clone)]
struct SparseRows {
    /// Row i's entries are `entries[starts[i]..starts[i + 1]]`, (column, value).
    starts: Vec<usize>,
    entries: Vec<(usize, f64)>,
}

impl SparseRows {
    fn new(m: &DMatrix<f64>) -> Self {
        let mut starts = vec![0];
        let mut entries = Vec::new();
        for i in 0..m.nrows() {
            for j in 0..m.ncols() {
                let (v, scale) = (m[(i, j)], (m[(i, i)] * m[(j, j)]).abs().sqrt());
                if v != 0.0 && (i == j || v.abs() > 1e-13 * scale) {
                    entries.push((j, v));
                }
            }
            starts.push(entries.len());
        }
        Self { starts, entries }
    }

    /// `out = m x` (`out.len()` rows).
    fn mul(&self, x: &[f64], out: &mut [f64]) {
        for (i, o) in out.iter_mut().enumerate() {
            *o = self.entries[self.starts[i]..self.starts[i + 1]]
                .iter()
                .map(|&(j, v)| v * x[j])
                .sum();
        }
    }
}

/// The tension increment of a cable that cannot push: the elastic increment h_e = (EA/L_e) ε
/// while the total tension T + h_e is positive, −T (a slack cable, zero tension) below.
/// The unilateral ("no compression") constitutive law of the slack-cable literature
/// ([Hall2015], docs/references.md: the segment tension of lumped-mass mooring codes; docs/span.md "A cable cannot push"), applied
/// to the span-averaged tension of the quasi-static stretching: the whole span goes slack at once.
pub fn slack_tension_increment(tension: f64, h_elastic: f64) -> f64 {
    h_elastic.max(-tension)
}

/// The stretching energy W(h_e) × EA/L_e whose derivative dW/dε is the slack tension increment
/// ([`slack_tension_increment`]): h_e²/2 while taut, −(T h_e + T²/2) once slack (continuous with
/// its first derivative at h_e = −T).
fn stretching_energy(tension: f64, h_elastic: f64) -> f64 {
    if h_elastic >= -tension {
        0.5 * h_elastic * h_elastic
    } else {
        -(tension * h_elastic + 0.5 * tension * tension)
    }
}

/// A matrix's entries row by row.
fn rows(m: &DMatrix<f64>) -> Vec<f64> {
    m.transpose().as_slice().to_vec()
}

/// The interval and weight of the linear interpolation at ξ between m wind stations at
/// ξ_i = i/(m−1): (i, w) with U(ξ) = U_i + w (U_{i+1} − U_i), w ∈ [0, 1].
fn station_weight(m: usize, xi: f64) -> (usize, f64) {
    let t = xi * (m - 1) as f64;
    let i = (t.floor() as usize).min(m - 2);
    (i, t - i as f64)
}

/// The shape functions at one Gauss point ([`SpanSystem::station`]).
struct Station<'a> {
    y: &'a [f64],
    x: &'a [f64],
    twist: &'a [f64],
}

/// The largest row of shape functions at a Gauss point (y basis, x basis, twist sines).
const STATION: usize = NY + NX + MAX_MODES;

impl Station<'_> {
    /// Adds the load (F_x, F_y, M_θ) at this point, times the Gauss weight `w`, to the loads'
    /// work over the basis: ∫ ψ F_y ds over the y basis, ∫ ψ F_x ds over the x basis,
    /// ∫ φ M_θ ds over the twist sines.
    fn add_load(&self, w: f64, load: [f64; 3], work: &mut [f64; STATION]) {
        let (y, rest) = work.split_at_mut(self.y.len());
        let (x, twist) = rest.split_at_mut(self.x.len());
        for (segment, shapes, f) in [
            (y, self.y, w * load[Y]),
            (x, self.x, w * load[X]),
            (twist, self.twist, w * load[THETA]),
        ] {
            for (a, s) in segment.iter_mut().zip(shapes) {
                *a += s * f;
            }
        }
    }
}

/// The span at one state and end motion: the quasi-static part, the fields' coefficients over
/// the y and x bases (end shapes first, then the sines) and their rates, the amplitudes' rates
/// q̇, G₁ c and the tension increment h. All but h are linear in (ends, state).
#[derive(Debug, Clone, Copy, Default)]
struct Kinematics {
    /// The elastic tension increment (EA/L_e) × strain, which may fall below −T.
    h_elastic: f64,
    qs: QuasiStatic,
    cy: [f64; NY],
    cx: [f64; NX],
    vy: [f64; NY],
    vx: [f64; NX],
    rates: [f64; NQ],
    gy: [f64; NY],
    gx: [f64; NX],
    h: f64,
}

/// Everything the outputs need at one instant.
#[derive(Debug, Clone, PartialEq)]
pub struct SpanState {
    /// Dynamic tension increment h [N].
    pub tension_increment: f64,
    /// Force each end puts on its support (global X, Y, Z) [N]: A, B.
    pub end_force: [[f64; 3]; 2],
    /// Mechanical energy T + V [J].
    pub energy: f64,
    /// Twist amplitudes (states, or the quasi-static balance).
    pub twist: DVector<f64>,
}

/// A direction in the span's knowns: wind (dU, dψ, dϕ), the station speeds' changes (the first m
/// of a [`SpanAero`] with m stations count), end motion (displacements and velocities) and state
/// (dq, dp).
#[derive(Debug, Clone, Copy)]
pub struct Direction<'a> {
    pub wind: [f64; 3],
    pub stations: [f64; MAX_WIND_STATIONS],
    pub ends: EndMotion,
    pub state: &'a [f64],
}

/// The exact first-order change along a [`Direction`] of the right-hand side and of what
/// [`SpanSystem::evaluate`] gives.
#[derive(Debug, Clone, PartialEq)]
pub struct SpanTangent {
    /// d/dt (q, p).
    pub derivative: Vec<f64>,
    pub tension_increment: f64,
    pub end_force: [[f64; 3]; 2],
    pub energy: f64,
    pub twist: DVector<f64>,
}

/// The exact derivatives of the distributed load (F_x, F_y, M_θ) at one Gauss point: with respect
/// to the velocity (ẋ, ẏ, θ̇), the twist θ (aerodynamic and gravity torque) and the wind (U at
/// the reference height, ψ, ϕ).
#[derive(Debug, Clone, Copy)]
struct PointLoadDerivatives {
    d_velocity: [[f64; 3]; 3],
    d_theta: [f64; 3],
    d_wind: [[f64; 3]; 3],
}

/// Generalised forces without damping: on the translation amplitudes (in-plane, then
/// out-of-plane), on the twist amplitudes, and the loads' work ∫ ψ F ds on the end shapes
/// (y: 1−ξ, ξ, ξ(1−ξ); x: 1−ξ, ξ), which the end forces need; `stretch_shape` the generalised
/// force on the stretch parabola's coefficient c_P without its inertia, ∫ ξ(1−ξ) F_y ds − ∂V/∂c_P
/// (the chord-wise end forces', [`SpanSystem::end_forces_chord_frame`]).
#[derive(Debug, Clone, Copy, Default)]
struct GeneralisedForces {
    translation: [f64; 2 * MAX_MODES],
    twist: [f64; MAX_MODES],
    end_shapes: [f64; 5],
    stretch_shape: f64,
}

/// What the outputs need of a pass of the loads besides the right-hand side
/// ([`SpanSystem::derivative_and_work`]): the loads' work on the end shapes and the stretch
/// parabola's generalised force, and the twist amplitudes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EndWork {
    end_shapes: [f64; 5],
    stretch_shape: f64,
    twist: [f64; MAX_MODES],
}

impl SpanSystem {
    pub fn new(params: SpanParams) -> Result<Self, SpanError> {
        params.validate()?;
        let p = &params;
        let l = p.length;
        let t = p.static_tension();
        let q = p.normal_load();
        let ea = p.axial_stiffness;
        let sag = q * l * l / (8.0 * t);
        if sag > 0.125 * l {
            return Err(SpanError(format!(
                "T = {t} is invalid: the sag q L^2/(8T) = {sag:.3} m exceeds L/8 (not a shallow cable)"
            )));
        }
        // [Irvine1981] eq. 2.26: L_e = ∫ (ds/dx)³ dx ≈ L (1 + 8 (d/L)²).
        let effective_length = l * (1.0 + 8.0 * (sag / l).powi(2));
        let stretch_stiffness = ea / effective_length;
        let lambda2 = (q * l / t).powi(2) * l * stretch_stiffness / t;
        let [n_in, n_out, n_tw] = p.modes;
        let n_tw_states = if p.quasi_static_twist { 0 } else { n_tw };
        let n = n_in + n_out + n_tw_states;
        let offsets = [0, n_in, n_in + n_out];

        // Exact integration of the matrices: products of sines up to 2 MAX_MODES π and quadratics.
        let (xs, ws) = gauss_legendre(4 * MAX_MODES + 24, 0.0, 1.0);
        let basis_y = |xi: f64, i: usize| basis(3, i, xi);
        let basis_x = |xi: f64, i: usize| basis(2, i, xi);
        let gram = |size: usize, f: &dyn Fn(f64, usize) -> (f64, f64), deriv: bool| {
            DMatrix::from_fn(size, size, |i, j| {
                xs.iter()
                    .zip(&ws)
                    .map(|(&xi, &w)| {
                        let (a, b) = (f(xi, i), f(xi, j));
                        if deriv {
                            w * a.1 * b.1 / l
                        } else {
                            w * a.0 * b.0 * l
                        }
                    })
                    .sum()
            })
        };
        let g1_y = gram(3 + n_in, &basis_y, true);
        let g1_x = gram(2 + n_out, &basis_x, true);
        let g1_t = gram(n_tw, &|xi, i| sine(i + 1, xi), true);
        // ∫ Y0' ψ' ds with Y0' = −(q/2T)(L − 2s): zero for the end shapes (a rigid motion does
        // not stretch the cable), −(q/T) ∫ ψ for shapes vanishing at the ends.
        let g_y = DVector::from_fn(3 + n_in, |i, _| {
            xs.iter()
                .zip(&ws)
                .map(|(&xi, &w)| w * (-q / (2.0 * t) * l * (1.0 - 2.0 * xi)) * basis_y(xi, i).1)
                .sum::<f64>()
        });

        // Mass matrix of the dynamic coordinates and their coupling to the quasi-static rates.
        let ms = mass_matrix(&p.section, 0.0);
        let dof_of = |k: usize| -> (usize, usize) {
            // (section DOF, sine index ≥ 1) of dynamic coordinate k.
            if k < offsets[1] {
                (Y, k + 1)
            } else if k < offsets[2] {
                (X, k - offsets[1] + 1)
            } else {
                (THETA, k - offsets[2] + 1)
            }
        };
        // Quasi-static rates: (ẏ_A, ẏ_B, ċ_P) on y, (ẋ_A, ẋ_B) on x.
        let qs_of = |j: usize| -> (usize, usize) {
            if j < 3 {
                (Y, j)
            } else {
                (X, j - 3)
            }
        };
        let integral = |f: &dyn Fn(f64) -> f64| -> f64 {
            xs.iter().zip(&ws).map(|(&xi, &w)| w * f(xi) * l).sum()
        };
        let mass = DMatrix::from_fn(n, n, |i, j| {
            let ((di, ki), (dj, kj)) = (dof_of(i), dof_of(j));
            ms[(di, dj)] * integral(&|xi| sine(ki, xi).0 * sine(kj, xi).0)
        });
        let qs_coupling = DMatrix::from_fn(n, 5, |i, j| {
            let ((di, ki), (dj, sj)) = (dof_of(i), qs_of(j));
            ms[(di, dj)] * integral(&|xi| sine(ki, xi).0 * end_shape(sj, xi).0)
        });
        let qs_mass = DMatrix::from_fn(5, 5, |i, j| {
            let ((di, si), (dj, sj)) = (qs_of(i), qs_of(j));
            ms[(di, dj)] * integral(&|xi| end_shape(si, xi).0 * end_shape(sj, xi).0)
        });
        let mass_chol = Cholesky::new(mass.clone()).ok_or_else(|| {
            SpanError("mass matrix not positive definite: check m, J, L_e".into())
        })?;

        // Linear stiffness at the reference: cable (Irvine), torsion, gravity on the offset mass.
        let gravity_twist = -p.section.mass
            * p.gravity
            * p.chord_angle.cos()
            * p.section.eccentricity
            * p.section.gamma0.sin();
        let mut stiffness = DMatrix::zeros(n, n);
        for a in 0..n_in {
            for b in 0..n_in {
                stiffness[(a, b)] =
                    t * g1_y[(3 + a, 3 + b)] + stretch_stiffness * g_y[3 + a] * g_y[3 + b];
            }
        }
        for a in 0..n_out {
            for b in 0..n_out {
                stiffness[(offsets[1] + a, offsets[1] + b)] = t * g1_x[(2 + a, 2 + b)];
            }
        }
        let twist_block = DMatrix::from_fn(n_tw, n_tw, |a, b| {
            p.torsional_stiffness * g1_t[(a, b)]
                + gravity_twist * integral(&|xi| sine(a + 1, xi).0 * sine(b + 1, xi).0)
        });
        let twist_stiffness = if p.quasi_static_twist {
            Some(Cholesky::new(twist_block.clone()).ok_or_else(|| {
                SpanError(format!(
                    "the reference configuration is unstable in twist: with the mass centre above \
                     the axis (gamma0 = {:.1} deg) GJ = {} is too small",
                    p.section.gamma0.to_degrees(),
                    p.torsional_stiffness
                ))
            })?)
        } else {
            None
        };
        for a in 0..n_tw_states {
            for b in 0..n_tw_states {
                stiffness[(offsets[2] + a, offsets[2] + b)] = twist_block[(a, b)];
            }
        }

        // Generalised eigenproblem K v = ω² M v via M = L Lᵀ.
        let l_inv = mass_chol
            .l()
            .try_inverse()
            .ok_or_else(|| SpanError("mass matrix is singular".into()))?;
        let sym = &l_inv * &stiffness * l_inv.transpose();
        let sym = (&sym + sym.transpose()) * 0.5;
        let eig = SymmetricEigen::new(sym);
        let mut order: Vec<usize> = (0..n).collect();
        order.sort_by(|&a, &b| eig.eigenvalues[a].total_cmp(&eig.eigenvalues[b]));
        let mut frequencies = Vec::with_capacity(n);
        let mut mode_families = Vec::with_capacity(n);
        let mut mode_shapes = DMatrix::zeros(n, n);
        for (col, &i) in order.iter().enumerate() {
            let w2 = eig.eigenvalues[i];
            if w2 <= 0.0 {
                return Err(SpanError(format!(
                    "the reference configuration is unstable (mode with omega^2 = {w2:.3e}): \
                     with the mass centre above the axis (gamma0 = {:.1} deg) GJ = {} is too small",
                    p.section.gamma0.to_degrees(),
                    p.torsional_stiffness
                )));
            }
            let v = l_inv.transpose() * eig.eigenvectors.column(i);
            // The family holding most of the mode's kinetic energy.
            let mv = &mass * &v;
            let mut share = [0.0; 3];
            for k in 0..n {
                let fam = (0..3).rev().find(|&f| k >= offsets[f]).unwrap_or(0);
                share[fam] += v[k] * mv[k];
            }
            let fam = (0..3)
                .max_by(|&a, &b| share[a].total_cmp(&share[b]))
                .unwrap();
            frequencies.push(w2.sqrt());
            mode_families.push(fam);
            mode_shapes.set_column(col, &v);
        }
        // Modal damping: C = M V diag(2 ζ ω) Vᵀ M, so that mode i has exactly ζ_i.
        let mut modal = DMatrix::zeros(n, n);
        for i in 0..n {
            modal[(i, i)] = 2.0 * p.damping_ratio[mode_families[i]] * frequencies[i];
        }
        let mv = &mass * &mode_shapes;
        let damping = &mv * modal * mv.transpose();

        // Load stations.
        let n_g = if p.gauss_points > 0 {
            p.gauss_points
        } else {
            default_gauss_points(p.modes)
        };
        let (gx, gw) = gauss_legendre(n_g, 0.0, 1.0);
        let gauss_s: Vec<f64> = gx.iter().map(|xi| xi * l).collect();
        let gauss_w: Vec<f64> = gw.iter().map(|w| w * l).collect();
        let wind_factor = gx
            .iter()
            .map(|&xi| {
                let pr = &p.profile;
                if pr.exponent == 0.0 {
                    return Ok(1.0);
                }
                let s = xi * l;
                let z = pr.height_a + s * p.chord_angle.sin()
                    - q / (2.0 * t) * s * (l - s) * p.chord_angle.cos();
                if z <= 0.0 {
                    return Err(SpanError(format!(
                        "z_A = {} is invalid: the cable is below ground at s = {s:.1} m (z = {z:.2} m), \
                         where the wind profile is undefined",
                        pr.height_a
                    )));
                }
                Ok((z / pr.reference_height).powf(pr.exponent))
            })
            .collect::<Result<Vec<_>, _>>()?;
        let station_weights = (2..=MAX_WIND_STATIONS)
            .flat_map(|m| gx.iter().map(move |&xi| station_weight(m, xi)))
            .collect();
        // The shape functions at the stations, one contiguous row per point.
        let station_width = 3 + n_in + 2 + n_out + n_tw;
        let stations: Vec<f64> = gx
            .iter()
            .flat_map(|&xi| {
                let y = (0..3 + n_in).map(move |i| basis_y(xi, i).0);
                let x = (0..2 + n_out).map(move |i| basis_x(xi, i).0);
                y.chain(x).chain((0..n_tw).map(move |i| sine(i + 1, xi).0))
            })
            .collect();
        let shape_rows: Vec<f64> = (0..station_width)
            .flat_map(|i| (0..n_g).map(move |g| (g, i)))
            .map(|(g, i)| stations[g * station_width + i])
            .collect();
        let weighted_rows = shape_rows
            .iter()
            .enumerate()
            .map(|(k, v)| v * gauss_w[k % n_g])
            .collect();
        let mass_inverse = SparseRows::new(&mass_chol.inverse());
        let gravity_coefficient =
            p.section.mass * p.gravity * p.chord_angle.cos() * p.section.eccentricity;

        Ok(Self {
            params,
            tension: t,
            normal_load: q,
            stretch_stiffness,
            lambda2,
            effective_length,
            n,
            twist_stiffness,
            offsets,
            g1_y_rows: SparseRows::new(&g1_y),
            g1_x_rows: SparseRows::new(&g1_x),
            g_y_row: g_y.as_slice().to_vec(),
            g1_t_rows: SparseRows::new(&g1_t),
            mass_rows: SparseRows::new(&mass),
            mass_inverse,
            damping_rows: SparseRows::new(&damping),
            coupling_rows: rows(&qs_coupling),
            qs_mass_rows: rows(&qs_mass),
            gravity_coefficient,
            mass,
            qs_coupling,
            damping,
            stiffness,
            frequencies,
            mode_families,
            mode_shapes,
            gauss_s,
            gauss_w,
            wind_factor,
            station_weights,
            stations,
            station_width,
            shape_rows,
            weighted_rows,
            frame: {
                let (s, c) = p.chord_angle.sin_cos();
                [[c, 0.0, s], [-s, 0.0, c], [0.0, 1.0, 0.0]]
            },
        })
    }

    /// Length of the first-order state (q, p).
    pub fn state_len(&self) -> usize {
        2 * self.n
    }

    /// Chord-frame basis (e_1, e_y, e_x) in global coordinates.
    pub fn chord_frame(&self) -> [[f64; 3]; 3] {
        self.frame
    }

    /// ∂c_P/∂Δu_1: the stretch parabola's coefficient per unit chord-wise relative end
    /// displacement, κ q L²/(2T²) with [Irvine1981]'s quasi-static response to a chord-wise
    /// stretch, h_qs = κ Δu_1, κ = (EA/L_e)/(1 + λ²/12).
    fn stretch_parabola(&self) -> f64 {
        let (l, t, q) = (self.params.length, self.tension, self.normal_load);
        let kappa = self.stretch_stiffness / (1.0 + self.lambda2 / 12.0);
        kappa * q * l * l / (2.0 * t * t)
    }

    /// The quasi-static part for the given end motion.
    pub fn quasi_static(&self, ends: &EndMotion) -> QuasiStatic {
        let [e1, ey, ex] = self.chord_frame();
        let dot = |a: &[f64; 3], b: &[f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
        let parabola = self.stretch_parabola();
        // The end shapes' coefficients of one kind of end vector (displacement, velocity,
        // acceleration): y on e_y, the parabola from the chord-wise stretch, x on e_x.
        let shapes = |[a, b]: [[f64; 3]; 2]| {
            let stretch = dot(&b, &e1) - dot(&a, &e1);
            (
                [dot(&a, &ey), dot(&b, &ey), parabola * stretch],
                [dot(&a, &ex), dot(&b, &ex)],
                stretch,
            )
        };
        let (y, x, chord_stretch) = shapes(ends.displacement);
        let (y_rate, x_rate, _) = shapes(ends.velocity);
        let (y_acceleration, x_acceleration, _) = shapes(ends.acceleration);
        QuasiStatic {
            y,
            x,
            y_rate,
            x_rate,
            y_acceleration,
            x_acceleration,
            chord_stretch,
        }
    }

    /// The shape functions at Gauss point `g`: the y basis (3 end shapes, the in-plane sines), the
    /// x basis (2 end shapes, the out-of-plane sines) and the twist sines.
    fn station(&self, g: usize) -> Station<'_> {
        let [n_in, n_out, _] = self.params.modes;
        let row = &self.stations[g * self.station_width..(g + 1) * self.station_width];
        let (y, rest) = row.split_at(3 + n_in);
        let (x, twist) = rest.split_at(2 + n_out);
        Station { y, x, twist }
    }

    /// The coefficients of the fields over the y and x bases (end shapes first) for the
    /// quasi-static part `qs` and amplitudes `q`.
    fn field_coefficients(&self, qs: &QuasiStatic, q: &[f64]) -> ([f64; NY], [f64; NX]) {
        let [n_in, n_out, _] = self.params.modes;
        let [o_in, o_out, _] = self.offsets;
        let (mut cy, mut cx) = ([0.0; NY], [0.0; NX]);
        cy[..3].copy_from_slice(&qs.y);
        cy[3..3 + n_in].copy_from_slice(&q[o_in..o_in + n_in]);
        cx[..2].copy_from_slice(&qs.x);
        cx[2..2 + n_out].copy_from_slice(&q[o_out..o_out + n_out]);
        (cy, cx)
    }

    /// The span at a state (q, p) and end motion ([`Kinematics`]): rates q̇ = M⁻¹ (p − B v_qs),
    /// the coefficients and their rates, G₁ c and the tension increment
    /// h = (EA/L_e)(∫ Y0' y' + ½ ∫ (x'² + y'²) + Δu_1), held at h ≥ −T: the cable cannot push
    /// ([`slack_tension_increment`]).
    fn kinematics(&self, ends: &EndMotion, state: &[f64]) -> Kinematics {
        let n = self.n;
        let [n_in, n_out, _] = self.params.modes;
        let [o_in, o_out, _] = self.offsets;
        let (ny, nx) = (3 + n_in, 2 + n_out);
        let (q, p) = state.split_at(n);
        let qs = self.quasi_static(ends);
        let v_qs = qs.rates();
        let mut momentum = [0.0; NQ];
        for (i, m) in momentum[..n].iter_mut().enumerate() {
            *m = p[i] - dot(&self.coupling_rows[5 * i..5 * i + 5], &v_qs);
        }
        let mut rates = [0.0; NQ];
        self.mass_inverse.mul(&momentum[..n], &mut rates[..n]);
        let (cy, cx) = self.field_coefficients(&qs, q);
        let (mut vy, mut vx) = ([0.0; NY], [0.0; NX]);
        vy[..3].copy_from_slice(&qs.y_rate);
        vy[3..ny].copy_from_slice(&rates[o_in..o_in + n_in]);
        vx[..2].copy_from_slice(&qs.x_rate);
        vx[2..nx].copy_from_slice(&rates[o_out..o_out + n_out]);
        let (mut gy, mut gx) = ([0.0; NY], [0.0; NX]);
        self.g1_y_rows.mul(&cy[..ny], &mut gy[..ny]);
        self.g1_x_rows.mul(&cx[..nx], &mut gx[..nx]);
        let strain = dot(&self.g_y_row, &cy[..ny])
            + 0.5 * (dot(&cy[..ny], &gy[..ny]) + dot(&cx[..nx], &gx[..nx]))
            + qs.chord_stretch;
        let h_elastic = self.stretch_stiffness * strain;
        Kinematics {
            h_elastic,
            qs,
            cy,
            cx,
            vy,
            vx,
            rates,
            gy,
            gx,
            h: slack_tension_increment(self.tension, h_elastic),
        }
    }

    /// Gravity torque per unit length on the offset mass relative to the reference,
    /// −∂/∂θ of m g cos θ_c L_e (sin(γ0+θ) − θ cos γ0).
    fn gravity_torque(&self, theta: f64) -> f64 {
        let s = &self.params.section;
        -self.gravity_coefficient * ((s.gamma0 + theta).cos() - s.gamma0.cos())
    }

    /// Generalised forces −∂V/∂(amplitude) + loads (without damping) on the in-plane and
    /// out-of-plane amplitudes and on the twist amplitudes, and the loads' work on the end
    /// shapes, at the kinematics `k` with twist amplitudes `twist` and their rates.
    /// `aero` None: no aerodynamic loads (still air); `extra_load` a uniform load per unit length
    /// (F_x, F_y, M_θ) added at every station. No allocation: every vector has its largest size.
    fn generalised_forces(
        &self,
        aero: Loads,
        extra_load: [f64; 3],
        k: &Kinematics,
        twist: &[f64],
        twist_rates: &[f64],
    ) -> GeneralisedForces {
        let [n_in, n_out, n_tw] = self.params.modes;
        let [o_in, o_out, _] = self.offsets;
        let (ny, nx) = (3 + n_in, 2 + n_out);
        let (t, h) = (self.tension, k.h);
        let mut forces = GeneralisedForces::default();
        for i in 0..n_in {
            forces.translation[o_in + i] = -(t + h) * k.gy[3 + i] - h * self.g_y_row[3 + i];
        }
        for i in 0..n_out {
            forces.translation[o_out + i] = -(t + h) * k.gx[2 + i];
        }
        self.g1_t_rows.mul(twist, &mut forces.twist[..n_tw]);
        for f in &mut forces.twist[..n_tw] {
            *f *= -self.params.torsional_stiffness;
        }
        let context = aero.map(|(table, wind, stations)| {
            (
                LoadContext::new(&self.params.section, table, wind),
                wind.speed,
                stations,
            )
        });
        // Without twist modes the moment does no work, and the twist is zero.
        let torque = n_tw > 0;
        let gravity = torque && self.gravity_coefficient != 0.0;
        let n_g = self.gauss_w.len();
        let mut work = [0.0; STATION];
        for start in (0..n_g).step_by(CHUNK) {
            let len = CHUNK.min(n_g - start);
            // The velocities (ẋ, ẏ), the twist and its rate at the chunk's points.
            let [mut vx, mut vy, mut theta, mut omega] = [[0.0; CHUNK]; 4];
            self.field_at(ny, &k.vx[..nx], start, &mut vx[..len]);
            self.field_at(0, &k.vy[..ny], start, &mut vy[..len]);
            if torque {
                self.field_at(ny + nx, twist, start, &mut theta[..len]);
                self.field_at(ny + nx, twist_rates, start, &mut omega[..len]);
            }
            let mut load = [[0.0; CHUNK]; 3];
            for j in 0..len {
                let mut f = extra_load;
                if let Some((context, speed, stations)) = &context {
                    let a = context.load(
                        self.point_speed(*speed, stations, start + j),
                        self.params.reference_rotation + theta[j],
                        [vx[j], vy[j], omega[j]],
                    );
                    for (f, a) in f.iter_mut().zip(a) {
                        *f += a;
                    }
                }
                if gravity {
                    f[THETA] += self.gravity_torque(theta[j]);
                }
                for (l, f) in load.iter_mut().zip(f) {
                    l[j] = f;
                }
            }
            // ∫ ψ F_y over the y basis, ∫ ψ F_x over the x basis, ∫ φ M_θ over the twist sines.
            let rows = [
                (0, ny, Y),
                (ny, nx, X),
                (ny + nx, if torque { n_tw } else { 0 }, THETA),
            ];
            for (first, count, dof) in rows {
                for (i, w) in work[first..first + count].iter_mut().enumerate() {
                    let row = &self.weighted_rows[(first + i) * n_g + start..][..len];
                    *w += dot(row, &load[dof][..len]);
                }
            }
        }
        self.add_work(&work, &mut forces);
        // −∂V/∂c_P as for the in-plane sines: the parabola is a y basis function like them.
        forces.stretch_shape = forces.end_shapes[2] - (t + h) * k.gy[2] - h * self.g_y_row[2];
        forces
    }

    /// The wind speed at Gauss point `g` for the speed U and the station speeds of a
    /// [`SpanAero`]: U times the profile factor without stations, else the stations' linear
    /// interpolation. Linear in (U, stations), so it maps a direction's changes too.
    #[inline]
    fn point_speed(&self, speed: f64, stations: &[f64], g: usize) -> f64 {
        match stations.len() {
            0 => speed * self.wind_factor[g],
            m => {
                let (i, w) = self.station_weights[(m - 2) * self.gauss_w.len() + g];
                stations[i] + w * (stations[i + 1] - stations[i])
            }
        }
    }

    /// Adds Σ_i c_i ψ_i at the Gauss points start.. (as many as `out` holds) to `out`, for the
    /// basis functions from row `first` of the station order (y basis, x basis, twist sines).
    fn field_at(&self, first: usize, coefficients: &[f64], start: usize, out: &mut [f64]) {
        let n_g = self.gauss_w.len();
        for (i, c) in coefficients.iter().enumerate() {
            let row = &self.shape_rows[(first + i) * n_g + start..][..out.len()];
            for (o, r) in out.iter_mut().zip(row) {
                *o += c * r;
            }
        }
    }

    /// Adds the loads' work over the whole basis, `work` (as [`SpanSystem::station`] orders
    /// it: ∫ ψ F_y over the y basis, ∫ ψ F_x over the x basis, ∫ φ M_θ over the twist sines), to
    /// the generalised forces: in-plane modes, out-of-plane modes, twist, end shapes.
    fn add_work(&self, work: &[f64; STATION], forces: &mut GeneralisedForces) {
        let [n_in, n_out, n_tw] = self.params.modes;
        let [o_in, o_out, _] = self.offsets;
        let (ny, nx) = (3 + n_in, 2 + n_out);
        let f = &mut forces.translation;
        for (f, w) in f[o_in..o_in + n_in].iter_mut().zip(&work[3..ny]) {
            *f += w;
        }
        for (f, w) in f[o_out..o_out + n_out]
            .iter_mut()
            .zip(&work[ny + 2..ny + nx])
        {
            *f += w;
        }
        for (f, w) in forces.twist[..n_tw].iter_mut().zip(&work[ny + nx..]) {
            *f += w;
        }
        forces.end_shapes = [work[0], work[1], work[2], work[ny], work[ny + 1]];
    }

    /// Twist amplitudes at the kinematics `k` and amplitudes `q`: the twist coordinates, or, for
    /// a quasi-static twist, the solution of the torque balance GJ-stiffness = aerodynamic +
    /// gravity torque (twist inertia and twist rate neglected), by Newton iterations with the
    /// linear twist stiffness. `None` when the balance has no solution the iteration finds
    /// (aerodynamic torsional divergence).
    fn twist_of(
        &self,
        aero: Loads,
        extra_load: [f64; 3],
        k: &Kinematics,
        q: &[f64],
    ) -> Option<[f64; MAX_MODES]> {
        let n_tw = self.params.modes[TWIST];
        let mut twist = [0.0; MAX_MODES];
        let Some(stiffness) = &self.twist_stiffness else {
            twist[..n_tw].copy_from_slice(&q[self.offsets[TWIST]..self.n]);
            return Some(twist);
        };
        let zero = [0.0; MAX_MODES];
        for _ in 0..100 {
            let residual = self
                .generalised_forces(aero, extra_load, k, &twist[..n_tw], &zero[..n_tw])
                .twist;
            let step = stiffness.solve(&DVector::from_column_slice(&residual[..n_tw]));
            for (t, s) in twist.iter_mut().zip(step.iter()) {
                *t += s;
            }
            let largest = twist.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            if !largest.is_finite() {
                return None;
            }
            if step.amax() <= 1e-13 * (1.0 + largest) {
                return Some(twist);
            }
        }
        None
    }

    /// Twist amplitudes of a state ([`SpanSystem::twist_of`]).
    pub fn twist_amplitudes(
        &self,
        aero: Loads,
        extra_load: [f64; 3],
        ends: &EndMotion,
        state: &[f64],
    ) -> Option<DVector<f64>> {
        let k = self.kinematics(ends, state);
        let twist = self.twist_of(aero, extra_load, &k, &state[..self.n])?;
        Some(DVector::from_column_slice(
            &twist[..self.params.modes[TWIST]],
        ))
    }

    /// The kinematics, twist and generalised forces of a state.
    fn forces_at(
        &self,
        aero: Loads,
        extra_load: [f64; 3],
        ends: &EndMotion,
        state: &[f64],
    ) -> Option<(Kinematics, [f64; MAX_MODES], GeneralisedForces)> {
        if let Some((_, _, stations)) = aero {
            check_wind_stations(stations.len()).ok()?;
        }
        let k = self.kinematics(ends, state);
        let twist = self.twist_of(aero, extra_load, &k, &state[..self.n])?;
        let n_tw = self.params.modes[TWIST];
        let o_tw = self.offsets[TWIST];
        let zero = [0.0; MAX_MODES];
        let twist_rates = if self.twist_stiffness.is_some() {
            &zero[..n_tw]
        } else {
            &k.rates[o_tw..self.n]
        };
        let f = self.generalised_forces(aero, extra_load, &k, &twist[..n_tw], twist_rates);
        Some((k, twist, f))
    }

    /// The momentum rate ṗ = forces − C q̇ over the state coordinates (the twist forces left out
    /// when it is quasi-static).
    fn momentum_rate(&self, forces: &GeneralisedForces, rates: &[f64]) -> [f64; NQ] {
        let n = self.n;
        let translations = self.offsets[TWIST];
        let mut out = [0.0; NQ];
        out[..translations].copy_from_slice(&forces.translation[..translations]);
        out[translations..n].copy_from_slice(&forces.twist[..n - translations]);
        let mut damping = [0.0; NQ];
        self.damping_rows.mul(&rates[..n], &mut damping[..n]);
        for (o, d) in out[..n].iter_mut().zip(&damping) {
            *o -= d;
        }
        out
    }

    /// d/dt (q, p) for the state (q, p) under wind and end motion (the right-hand side).
    pub fn derivative(
        &self,
        table: &AeroTable,
        wind: &Wind,
        ends: &EndMotion,
        state: &[f64],
    ) -> Option<Vec<f64>> {
        self.derivative_with(Some((table, wind, &[])), [0.0; 3], ends, state)
    }

    /// The right-hand side with optional aerodynamics and a uniform extra load.
    pub fn derivative_with(
        &self,
        aero: Loads,
        extra_load: [f64; 3],
        ends: &EndMotion,
        state: &[f64],
    ) -> Option<Vec<f64>> {
        self.derivative_and_work(aero, extra_load, ends, state)
            .map(|(d, _)| d)
    }

    /// The right-hand side and, from the same pass of the loads, what
    /// [`SpanSystem::evaluate_from`] needs for the outputs at this point: a caller that needs
    /// both (the outputs at the end of a step, where the integrator's last stage was; a line
    /// section) evaluates the loads once.
    pub fn derivative_and_work(
        &self,
        aero: Loads,
        extra_load: [f64; 3],
        ends: &EndMotion,
        state: &[f64],
    ) -> Option<(Vec<f64>, EndWork)> {
        let (k, momentum_rate, work) = self.pass(aero, extra_load, ends, state)?;
        let n = self.n;
        let out: Vec<f64> = k.rates[..n]
            .iter()
            .chain(&momentum_rate[..n])
            .copied()
            .collect();
        out.iter().all(|v| v.is_finite()).then_some((out, work))
    }

    /// One pass of the loads: the kinematics, the momentum rate and the end work.
    fn pass(
        &self,
        aero: Loads,
        extra_load: [f64; 3],
        ends: &EndMotion,
        state: &[f64],
    ) -> Option<(Kinematics, [f64; NQ], EndWork)> {
        let (k, twist, forces) = self.forces_at(aero, extra_load, ends, state)?;
        let momentum_rate = self.momentum_rate(&forces, &k.rates);
        let work = EndWork {
            end_shapes: forces.end_shapes,
            stretch_shape: forces.stretch_shape,
            twist,
        };
        Some((k, momentum_rate, work))
    }

    /// The first-order state (q, p) for amplitudes q and rates q̇ at the given end motion.
    pub fn state_from(&self, ends: &EndMotion, q: &[f64], q_rate: &[f64]) -> Vec<f64> {
        let qs = self.quasi_static(ends);
        let v_qs = DVector::from_column_slice(&qs.rates());
        let p = &self.mass * DVector::from_column_slice(q_rate) + &self.qs_coupling * v_qs;
        q.iter().chain(p.iter()).copied().collect()
    }

    /// (x, y, θ) at a fraction ξ of the span, from the static profile, for twist amplitudes
    /// `twist` ([`SpanSystem::twist_amplitudes`]).
    pub fn displacement_at(
        &self,
        ends: &EndMotion,
        state: &[f64],
        twist: &DVector<f64>,
        xi: f64,
    ) -> [f64; 3] {
        let [n_in, n_out, _] = self.params.modes;
        let (cy, cx) = self.field_coefficients(&self.quasi_static(ends), &state[..self.n]);
        let sines = sines(xi);
        let shapes = [end_shape(0, xi).0, end_shape(1, xi).0, end_shape(2, xi).0];
        let y = dot(&cy[..3], &shapes) + dot(&cy[3..3 + n_in], &sines);
        let x = dot(&cx[..2], &shapes) + dot(&cx[2..2 + n_out], &sines);
        [x, y, dot(twist.as_slice(), &sines)]
    }

    /// The static reactions of the reference configuration on the supports, in the chord frame:
    /// [along e_1, along e_y] at end A, then at end B. Along the chord the tension T ∓ ½ m g L
    /// sin θ_c (the chord-wise weight, [Irvine1981] §3.6); normal to it the moment equilibrium of
    /// the whole span about the other end: the normal load q L at mid-chord and the chord-wise
    /// weight acting on the sagged profile, whose lever arm ∫Y0 ds = −(2/3) d L gives
    /// −qL/2 ± (2/3) m g sin θ_c d.
    fn static_reactions(&self) -> [[f64; 2]; 2] {
        let (l, t, q) = (self.params.length, self.tension, self.normal_load);
        let weight_along =
            self.params.section.mass * self.params.gravity * self.params.chord_angle.sin();
        let sag = q * l * l / (8.0 * t);
        let dt = 0.5 * weight_along * l;
        let lever = 2.0 / 3.0 * weight_along * sag;
        [
            [t - dt, -0.5 * q * l + lever],
            [-(t + dt), -0.5 * q * l - lever],
        ]
    }

    /// d/dt ∂T/∂v_qs = Bᵀ q̈ + M_qs v̇_qs, the rate of the momentum conjugate to each end shape,
    /// with the amplitudes' accelerations q̈ = M⁻¹ (ṗ − B v̇_qs) from the momentum rate ṗ and
    /// the end accelerations (`qs`). Linear in (ṗ, v̇_qs).
    fn end_shape_inertia(&self, qs: &QuasiStatic, momentum_rate: &[f64]) -> [f64; 5] {
        let n = self.n;
        let a_qs = qs.accelerations();
        let mut rhs = [0.0; NQ];
        for (i, r) in rhs[..n].iter_mut().enumerate() {
            *r = momentum_rate[i] - dot(&self.coupling_rows[5 * i..5 * i + 5], &a_qs);
        }
        let mut acceleration = [0.0; NQ];
        self.mass_inverse.mul(&rhs[..n], &mut acceleration[..n]);
        std::array::from_fn(|j| {
            (0..n)
                .map(|i| self.coupling_rows[5 * i + j] * acceleration[i])
                .sum::<f64>()
                + dot(&self.qs_mass_rows[5 * j..5 * j + 5], &a_qs)
        })
    }

    /// The forces the span puts on its supports, from the equilibrium of the whole span rather
    /// than the end slope of the truncated series: the Lagrangian reaction conjugate to each end
    /// displacement, F = Q_ψ − ∂V/∂u_end − d/dt ∂T/∂u̇_end, with Q_ψ = ∫ ψ F ds the work of the
    /// distributed loads on the end shape ψ (1 − ξ at A, ξ at B), −∂V/∂u_end = ±N Δu/L the
    /// stretched chord's share (N = T + h) and the inertia of the modes and of the quasi-static
    /// part ([`SpanSystem::end_shape_inertia`]). Along the chord u_B·e_1 − u_A·e_1 = Δu_1 enters
    /// V directly (−∂V/∂Δu_1 = −h) and through the stretch parabola's coefficient
    /// c_P = (∂c_P/∂Δu_1) Δu_1 ([Irvine1981]'s quasi-static shape, [`SpanSystem::quasi_static`]),
    /// so by the chain rule of Lagrange's equations for the prescribed end coordinates the
    /// parabola's generalised force Q_P = ∫ ξ(1−ξ) F_y ds − ∂V/∂c_P − d/dt ∂T/∂ċ_P adds
    /// ±(∂c_P/∂Δu_1) Q_P (+ at B, − at A): without it the end forces' power is not the rate of
    /// E_mech under chord-wise end motion (docs/span.md, "End forces"). Q_P vanishes at the
    /// reference and converges to zero with the modes in any static equilibrium (the residual
    /// of the equilibrium left by the truncated series, projected on ξ(1−ξ)). This is the
    /// mode-acceleration form of the reactions (the static response of the distributed and
    /// inertial loads): the inertia converges with the accelerations, i.e. at the rate of the
    /// displacements, and the static reactions across the chord are exact for any number of
    /// modes. `static_part` adds the reference
    /// configuration's reactions; without it the result is linear in its arguments (the
    /// tangent). [along e_1, along e_y, along e_x] at A and at B.
    fn end_forces_chord_frame(
        &self,
        static_part: Option<[[f64; 2]; 2]>,
        h: f64,
        stretch: [f64; 2],
        end_loads: &[f64; 5],
        stretch_shape: f64,
        inertia: &[f64; 5],
    ) -> [[f64; 3]; 2] {
        let [[t_a, n_a], [t_b, n_b]] = static_part.unwrap_or_default();
        let [dy, dx] = stretch;
        let parabola = self.stretch_parabola() * (stretch_shape - inertia[2]);
        [
            [
                t_a + h - parabola,
                n_a + end_loads[0] + dy - inertia[0],
                end_loads[3] + dx - inertia[3],
            ],
            [
                t_b - h + parabola,
                n_b + end_loads[1] - dy - inertia[1],
                end_loads[4] - dx - inertia[4],
            ],
        ]
    }

    /// Chord-frame components [e_1, e_y, e_x] of both end forces in the global frame (X, Y, Z).
    fn to_global(&self, chord: [[f64; 3]; 2]) -> [[f64; 3]; 2] {
        let frame = self.chord_frame();
        chord.map(|c| std::array::from_fn(|i| (0..3).map(|j| c[j] * frame[j][i]).sum::<f64>()))
    }

    /// The stretched chord's share of the end forces normal to the chord, N (u_B − u_A)/L along
    /// e_y and e_x, for the chord tension N.
    fn chord_stretch_forces(&self, qs: &QuasiStatic, tension: f64) -> [f64; 2] {
        let l = self.params.length;
        [
            tension * (qs.y[1] - qs.y[0]) / l,
            tension * (qs.x[1] - qs.x[0]) / l,
        ]
    }

    /// Tension increment, end forces, energy and twist at a state. `aero` None: still air.
    pub fn evaluate(&self, aero: Loads, ends: &EndMotion, state: &[f64]) -> Option<SpanState> {
        self.evaluate_with(aero, [0.0; 3], ends, state)
    }

    /// [`SpanSystem::evaluate`] with a uniform extra load per unit length (F_x, F_y, M_θ).
    pub fn evaluate_with(
        &self,
        aero: Loads,
        extra_load: [f64; 3],
        ends: &EndMotion,
        state: &[f64],
    ) -> Option<SpanState> {
        let (k, momentum_rate, work) = self.pass(aero, extra_load, ends, state)?;
        Some(self.outputs(&k, &momentum_rate[..self.n], &work))
    }

    /// [`SpanSystem::evaluate_with`] from the right-hand side `derivative` and the `work` that
    /// [`SpanSystem::derivative_and_work`] gave at the same end motion and state, without a
    /// second pass of the loads (equal to it bit for bit). The end accelerations of `ends` may
    /// differ from those of that call: they enter the end forces alone.
    pub fn evaluate_from(
        &self,
        ends: &EndMotion,
        state: &[f64],
        derivative: &[f64],
        work: &EndWork,
    ) -> SpanState {
        let k = self.kinematics(ends, state);
        self.outputs(&k, &derivative[self.n..2 * self.n], work)
    }

    /// The outputs at kinematics `k` with momentum rate ṗ and the loads' end work.
    fn outputs(&self, k: &Kinematics, momentum_rate: &[f64], work: &EndWork) -> SpanState {
        let [n_in, n_out, n_tw] = self.params.modes;
        let (ny, nx, n) = (3 + n_in, 2 + n_out, self.n);
        let (t, h) = (self.tension, k.h);
        let inertia = self.end_shape_inertia(&k.qs, momentum_rate);
        let end_force = self.to_global(self.end_forces_chord_frame(
            Some(self.static_reactions()),
            h,
            self.chord_stretch_forces(&k.qs, t + h),
            &work.end_shapes,
            work.stretch_shape,
            &inertia,
        ));
        // Energy: kinetic with the quasi-static rates, potential V of the module doc.
        let (rates, twist) = (&k.rates[..n], &work.twist[..n_tw]);
        let v_qs = k.qs.rates();
        let mut m_rates = [0.0; NQ];
        self.mass_rows.mul(rates, &mut m_rates[..n]);
        let coupled: f64 = (0..n)
            .map(|i| rates[i] * dot(&self.coupling_rows[5 * i..5 * i + 5], &v_qs))
            .sum();
        let qs_kinetic: f64 = (0..5)
            .map(|j| v_qs[j] * dot(&self.qs_mass_rows[5 * j..5 * j + 5], &v_qs))
            .sum();
        let kinetic = 0.5 * dot(rates, &m_rates[..n]) + coupled + 0.5 * qs_kinetic;
        let s = &self.params.section;
        // Without twist the offset mass does no work (each term is 0 exactly).
        let points = if n_tw > 0 { self.gauss_w.len() } else { 0 };
        let gravity: f64 = (0..points)
            .map(|g| {
                let th = dot(self.station(g).twist, twist);
                self.gauss_w[g]
                    * self.gravity_coefficient
                    * ((s.gamma0 + th).sin() - s.gamma0.sin() - th * s.gamma0.cos())
            })
            .sum();
        let mut g_twist = [0.0; MAX_MODES];
        self.g1_t_rows.mul(twist, &mut g_twist[..n_tw]);
        let potential = 0.5 * t * (dot(&k.cy[..ny], &k.gy[..ny]) + dot(&k.cx[..nx], &k.gx[..nx]))
            + stretching_energy(t, k.h_elastic) / self.stretch_stiffness
            + 0.5 * self.params.torsional_stiffness * dot(twist, &g_twist[..n_tw])
            + gravity;
        SpanState {
            tension_increment: h,
            end_force,
            energy: kinetic + potential,
            twist: DVector::from_column_slice(twist),
        }
    }

    /// Load derivatives at every Gauss point at the kinematics `k` (the translations' rates) with
    /// twist amplitudes `twist` and twist rates `twist_rates`.
    fn load_derivatives(
        &self,
        (table, wind, stations): SpanAero,
        k: &Kinematics,
        twist: &[f64],
        twist_rates: &[f64],
    ) -> Result<Vec<PointLoadDerivatives>, SpanError> {
        let [n_in, n_out, _] = self.params.modes;
        let (ny, nx) = (3 + n_in, 2 + n_out);
        let s = &self.params.section;
        (0..self.gauss_w.len())
            .map(|g| {
                let station = self.station(g);
                let theta = dot(station.twist, twist);
                let velocity = [
                    dot(station.x, &k.vx[..nx]),
                    dot(station.y, &k.vy[..ny]),
                    dot(station.twist, twist_rates),
                ];
                let local = Wind {
                    speed: self.point_speed(wind.speed, stations, g),
                    ..*wind
                };
                let a = aero_derivatives(
                    s,
                    table,
                    &local,
                    self.params.reference_rotation + theta,
                    velocity,
                )
                .map_err(|e| SpanError(format!("at s = {:.2} m: {e}", self.gauss_s[g])))?;
                let mut d = PointLoadDerivatives {
                    d_velocity: a.d_velocity,
                    d_theta: a.d_theta,
                    d_wind: a.d_wind,
                };
                // Without stations U(s) = U · wind factor (with them the rows stay per unit of the
                // local speed, [`SpanSystem::point_wind_direction`]); the gravity torque
                // −K (cos(γ0+θ) − cos γ0) has derivative K sin(γ0+θ).
                if stations.is_empty() {
                    for row in d.d_wind.iter_mut() {
                        row[0] *= self.wind_factor[g];
                    }
                }
                d.d_theta[THETA] += self.gravity_coefficient * (s.gamma0 + theta).sin();
                Ok(d)
            })
            .collect()
    }

    /// The tension increment's derivative at `at` along the direction's kinematics `dk`; G
    /// symmetric, so d(½ cᵀ G c) = cᵀ G dc.
    fn tension_increment_tangent(&self, at: &Kinematics, dk: &Kinematics) -> f64 {
        let [n_in, n_out, _] = self.params.modes;
        let (ny, nx) = (3 + n_in, 2 + n_out);
        self.stretch_stiffness
            * (dot(&self.g_y_row, &dk.cy[..ny])
                + dot(&at.gy[..ny], &dk.cy[..ny])
                + dot(&at.gx[..nx], &dk.cx[..nx])
                + dk.qs.chord_stretch)
    }

    /// The change of the generalised forces ([`SpanSystem::generalised_forces`]) at `at` for the
    /// direction's kinematics `dk` (its tension change `dh`), twist `d_twist`, twist rates
    /// `d_twist_rates` and wind `d_wind` (its station speeds `d_stations`).
    #[allow(clippy::too_many_arguments)]
    fn force_tangent(
        &self,
        at: &Kinematics,
        loads: &[PointLoadDerivatives],
        (d_wind, d_stations): ([f64; 3], &[f64]),
        dk: &Kinematics,
        dh: f64,
        d_twist: &[f64],
        d_twist_rates: &[f64],
    ) -> GeneralisedForces {
        let [n_in, n_out, n_tw] = self.params.modes;
        let [o_in, o_out, _] = self.offsets;
        let (ny, nx) = (3 + n_in, 2 + n_out);
        let (t, h) = (self.tension, at.h);
        let mut d_forces = GeneralisedForces::default();
        for i in 0..n_in {
            d_forces.translation[o_in + i] =
                -dh * at.gy[3 + i] - (t + h) * dk.gy[3 + i] - dh * self.g_y_row[3 + i];
        }
        for i in 0..n_out {
            d_forces.translation[o_out + i] = -dh * at.gx[2 + i] - (t + h) * dk.gx[2 + i];
        }
        self.g1_t_rows.mul(d_twist, &mut d_forces.twist[..n_tw]);
        for f in &mut d_forces.twist[..n_tw] {
            *f *= -self.params.torsional_stiffness;
        }
        let mut work = [0.0; STATION];
        for (g, d) in loads.iter().enumerate() {
            let station = self.station(g);
            let d_theta = dot(station.twist, d_twist);
            let d_velocity = [
                dot(station.x, &dk.vx[..nx]),
                dot(station.y, &dk.vy[..ny]),
                dot(station.twist, d_twist_rates),
            ];
            let d_wind = self.point_wind_direction(d_wind, d_stations, g);
            let d_load: [f64; 3] = std::array::from_fn(|i| {
                (0..3)
                    .map(|j| d.d_velocity[i][j] * d_velocity[j] + d.d_wind[i][j] * d_wind[j])
                    .sum::<f64>()
                    + d.d_theta[i] * d_theta
            });
            station.add_load(self.gauss_w[g], d_load, &mut work);
        }
        self.add_work(&work, &mut d_forces);
        d_forces.stretch_shape =
            d_forces.end_shapes[2] - dh * at.gy[2] - (t + h) * dk.gy[2] - dh * self.g_y_row[2];
        d_forces
    }

    /// A wind direction (dU, dψ, dϕ) with station-speed changes `d_stations` at Gauss point `g`,
    /// as [`SpanSystem::load_derivatives`]' rows take it: unchanged without stations (the rows
    /// carry the profile factor), else with the local speed's change in place of dU.
    fn point_wind_direction(&self, d_wind: [f64; 3], d_stations: &[f64], g: usize) -> [f64; 3] {
        if d_stations.is_empty() {
            d_wind
        } else {
            [self.point_speed(0.0, d_stations, g), d_wind[1], d_wind[2]]
        }
    }

    /// The exact directional derivative of the right-hand side ([`SpanSystem::derivative`]) and
    /// of [`SpanSystem::evaluate`] at (wind, ends, state) along `d`: the chain rule through the
    /// quasi-static part and the rates (linear), the stretching (quadratic and cubic), the twist
    /// and the section's load derivatives ([`aero_derivatives`]) at the Gauss points. A
    /// quasi-static twist c solves the torque balance g(c, z) = 0, so by the implicit function
    /// theorem dc = −(∂g/∂c)⁻¹ (∂g/∂z) dz, with ∂g/∂c from the same exact derivatives.
    pub fn tangent(
        &self,
        aero: SpanAero,
        ends: &EndMotion,
        state: &[f64],
        d: &Direction,
    ) -> Result<SpanTangent, SpanError> {
        let m = aero.2.len();
        check_wind_stations(m)?;
        let d_stations = &d.stations[..m];
        let n = self.n;
        let [n_in, n_out, n_tw] = self.params.modes;
        let (ny, nx) = (3 + n_in, 2 + n_out);
        let o_tw = self.offsets[TWIST];
        let at = self.kinematics(ends, state);
        // The direction's kinematics: linear in (ends, state), its h unused.
        let dk = self.kinematics(&d.ends, d.state);
        let balance_failed = || {
            SpanError("quasi-static twist: no torque balance found (torsional divergence)".into())
        };
        let twist = self
            .twist_of(Some(aero), [0.0; 3], &at, &state[..n])
            .ok_or_else(balance_failed)?;
        let twist = &twist[..n_tw];
        let quasi_static_twist = self.twist_stiffness.is_some();
        let zero = [0.0; MAX_MODES];
        let (twist_rates, d_twist_rates) = if quasi_static_twist {
            (&zero[..n_tw], &zero[..n_tw])
        } else {
            (&at.rates[o_tw..n], &dk.rates[o_tw..n])
        };
        let loads = self.load_derivatives(aero, &at, twist, twist_rates)?;
        // Slack (h held at −T): the tension does not change, the stretching energy's derivative
        // dW/dh_elastic = h/EA·L_e still does.
        let dh_elastic = self.tension_increment_tangent(&at, &dk);
        let dh = if at.h_elastic < -self.tension {
            0.0
        } else {
            dh_elastic
        };
        let tangent = |dk: &Kinematics, dh: f64, dw: ([f64; 3], &[f64]), dc: &[f64]| {
            self.force_tangent(&at, &loads, dw, dk, dh, dc, d_twist_rates)
        };
        let d_twist: Vec<f64> = if quasi_static_twist {
            // ∂g/∂z dz with the twist held, then ∂g/∂c column by column.
            let b = tangent(&dk, dh, (d.wind, d_stations), &zero[..n_tw]).twist;
            let still = Kinematics::default();
            let mut jac = DMatrix::zeros(n_tw, n_tw);
            for c in 0..n_tw {
                let mut e = [0.0; MAX_MODES];
                e[c] = 1.0;
                let column = tangent(&still, 0.0, ([0.0; 3], &[]), &e[..n_tw]).twist;
                jac.set_column(c, &DVector::from_column_slice(&column[..n_tw]));
            }
            let rhs = -DVector::from_column_slice(&b[..n_tw]);
            jac.lu()
                .solve(&rhs)
                .ok_or_else(balance_failed)?
                .as_slice()
                .to_vec()
        } else {
            d.state[o_tw..n].to_vec()
        };
        let df = tangent(&dk, dh, (d.wind, d_stations), &d_twist);
        let d_momenta = self.momentum_rate(&df, &dk.rates);
        let derivative = dk.rates[..n]
            .iter()
            .chain(&d_momenta[..n])
            .copied()
            .collect();

        // The outputs of `evaluate`.
        let (t, h) = (self.tension, at.h);
        let stretch = self.chord_stretch_forces(&at.qs, dh);
        let d_stretch = self.chord_stretch_forces(&dk.qs, t + h);
        let d_inertia = self.end_shape_inertia(&dk.qs, &d_momenta[..n]);
        let end_force = self.to_global(self.end_forces_chord_frame(
            None,
            dh,
            [stretch[0] + d_stretch[0], stretch[1] + d_stretch[1]],
            &df.end_shapes,
            df.stretch_shape,
            &d_inertia,
        ));
        let (rates, d_rates) = (&at.rates[..n], &dk.rates[..n]);
        let (v_qs, dv_qs) = (at.qs.rates(), dk.qs.rates());
        let mut m_d_rates = [0.0; NQ];
        self.mass_rows.mul(d_rates, &mut m_d_rates[..n]);
        let coupling = |i: usize| &self.coupling_rows[5 * i..5 * i + 5];
        let kinetic = dot(rates, &m_d_rates[..n])
            + (0..n)
                .map(|i| d_rates[i] * dot(coupling(i), &v_qs) + rates[i] * dot(coupling(i), &dv_qs))
                .sum::<f64>()
            + (0..5)
                .map(|j| v_qs[j] * dot(&self.qs_mass_rows[5 * j..5 * j + 5], &dv_qs))
                .sum::<f64>();
        let s = &self.params.section;
        // Without twist the offset mass does no work (each term is 0 exactly).
        let points = if n_tw > 0 { self.gauss_w.len() } else { 0 };
        let gravity: f64 = (0..points)
            .map(|g| {
                let station = self.station(g);
                let (th, d_th) = (dot(station.twist, twist), dot(station.twist, &d_twist));
                self.gauss_w[g]
                    * self.gravity_coefficient
                    * ((s.gamma0 + th).cos() - s.gamma0.cos())
                    * d_th
            })
            .sum();
        let mut g_d_twist = [0.0; MAX_MODES];
        self.g1_t_rows.mul(&d_twist, &mut g_d_twist[..n_tw]);
        let potential = t * (dot(&at.cy[..ny], &dk.gy[..ny]) + dot(&at.cx[..nx], &dk.gx[..nx]))
            + h * dh_elastic / self.stretch_stiffness
            + self.params.torsional_stiffness * dot(twist, &g_d_twist[..n_tw])
            + gravity;
        Ok(SpanTangent {
            derivative,
            tension_increment: dh,
            end_force,
            energy: kinetic + potential,
            twist: DVector::from_vec(d_twist),
        })
    }

    /// Whether linear mode `i` is symmetric about mid-span: most of its kinetic energy lies in
    /// the odd sines sin kπξ (k odd: symmetric about ξ = ½; even k antisymmetric).
    pub fn is_symmetric(&self, i: usize) -> bool {
        let v = self.mode_shapes.column(i);
        let mv = &self.mass * v;
        let (mut odd, mut total) = (0.0, 0.0);
        for (k, (a, b)) in v.iter().zip(mv.iter()).enumerate() {
            let family = (0..3).rev().find(|&f| k >= self.offsets[f]).unwrap_or(0);
            let sine = k - self.offsets[family] + 1;
            if sine % 2 == 1 {
                odd += a * b;
            }
            total += a * b;
        }
        odd > 0.5 * total
    }

    /// The closed-form non-dimensional frequency ω̄ = ω L / √(T/m) of each linear mode, in the
    /// order of [`SpanSystem::frequencies`]: in plane the n-th symmetric mode's Irvine root
    /// ([`irvine_symmetric`]) or the n-th antisymmetric mode's 2nπ, each mode paired by its
    /// symmetry ([`SpanSystem::is_symmetric`]) rather than by its place in the list; out of plane
    /// nπ; twist the uncoupled nπ/L √(GJ/J_O), J_O = J + m L_e² (exact for L_e = 0).
    pub fn closed_form_frequencies(&self) -> Vec<f64> {
        let p = &self.params;
        let c = (self.tension / p.section.mass).sqrt();
        let symmetric = irvine_symmetric(self.lambda2, p.modes[IN_PLANE]);
        let mut counts = [0usize; 3];
        let (mut n_sym, mut n_anti) = (0, 0);
        (0..self.frequencies.len())
            .map(|i| {
                let family = self.mode_families[i];
                counts[family] += 1;
                let n = counts[family] as f64;
                match family {
                    IN_PLANE if self.is_symmetric(i) => {
                        n_sym += 1;
                        symmetric[n_sym - 1]
                    }
                    IN_PLANE => {
                        n_anti += 1;
                        2.0 * PI * n_anti as f64
                    }
                    OUT_OF_PLANE => PI * n,
                    _ => {
                        let s = &p.section;
                        let j_o = s.inertia + s.mass * s.eccentricity * s.eccentricity;
                        n * PI * (p.torsional_stiffness / j_o).sqrt() / c
                    }
                }
            })
            .collect()
    }

    /// Linear stiffness K of the dynamic coordinates at the reference (structural only).
    pub fn stiffness(&self) -> &DMatrix<f64> {
        &self.stiffness
    }

    pub fn mass(&self) -> &DMatrix<f64> {
        &self.mass
    }

    pub fn damping(&self) -> &DMatrix<f64> {
        &self.damping
    }

    /// Offset of each family's first coordinate in q.
    pub fn offsets(&self) -> [usize; 3] {
        self.offsets
    }

    /// Static equilibrium amplitudes q under a uniform extra load (no wind, ends at rest), by
    /// Newton's method on the generalised forces with a Jacobian from central differences of
    /// the exact forces (a study helper, not used in time stepping).
    pub fn static_equilibrium(&self, extra_load: [f64; 3]) -> Result<Vec<f64>, SpanError> {
        let ends = EndMotion::default();
        let force = |q: &[f64]| -> Result<DVector<f64>, SpanError> {
            let mut state = q.to_vec();
            state.extend(std::iter::repeat_n(0.0, self.n));
            // At rest the momentum rate is the generalised force.
            self.forces_at(None, extra_load, &ends, &state)
                .map(|(k, _, f)| {
                    DVector::from_column_slice(&self.momentum_rate(&f, &k.rates)[..self.n])
                })
                .ok_or_else(|| SpanError("static equilibrium: no twist balance".into()))
        };
        let mut q = vec![0.0; self.n];
        for _ in 0..50 {
            let f = force(&q)?;
            let mut jac = DMatrix::zeros(self.n, self.n);
            for j in 0..self.n {
                let step = 1e-7 * (1.0 + q[j].abs());
                let (mut qp, mut qm) = (q.clone(), q.clone());
                qp[j] += step;
                qm[j] -= step;
                let col = (force(&qp)? - force(&qm)?) / (2.0 * step);
                jac.set_column(j, &col);
            }
            let dq = jac
                .lu()
                .solve(&(-&f))
                .ok_or_else(|| SpanError("static equilibrium: singular Jacobian".into()))?;
            for (qi, d) in q.iter_mut().zip(dq.iter()) {
                *qi += d;
            }
            if dq.amax() < 1e-13 * (1.0 + q.iter().fold(0.0f64, |a, v| a.max(v.abs()))) {
                return Ok(q);
            }
        }
        Err(SpanError(
            "static equilibrium: Newton did not converge in 50 iterations".into(),
        ))
    }

    /// The first-order state of static amplitudes q (at rest, ends at rest).
    pub fn static_state(&self, q: &[f64]) -> Vec<f64> {
        let mut state = q.to_vec();
        state.extend(std::iter::repeat_n(0.0, self.n));
        state
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn irvine_symmetric_roots_have_the_taut_string_and_inextensible_limits() {
        // λ² → 0: the taut string, ω̄ = π, 3π, 5π; λ² → ∞: tan(ω̄/2) = ω̄/2, ω̄ = 2 × 4.4934….
        let taut = irvine_symmetric(1e-8, 3);
        for (k, w) in taut.iter().enumerate() {
            let e = (2 * k + 1) as f64 * PI;
            assert!((w - e).abs() < 1e-6, "{w} vs {e}");
        }
        let stiff = irvine_symmetric(1e12, 1);
        assert!(
            (stiff[0] - 2.0 * 4.493_409_457_909_064).abs() < 1e-6,
            "{}",
            stiff[0]
        );
        // At the crossover λ² = 4π² the first symmetric root is 2π.
        let cross = irvine_symmetric(4.0 * PI * PI, 1);
        assert!((cross[0] - 2.0 * PI).abs() < 1e-6, "{}", cross[0]);
    }
}
