//! Dormand–Prince 5(4) embedded Runge–Kutta integrator with error control
//! (Dormand & Prince 1980; step-size control as in Hairer, Nørsett & Wanner, Solving ODEs I,
//! §II.4, with the FSAL property). It lands exactly on the requested end time and remembers the
//! last accepted step size, so a co-simulation step continues where the previous one stopped.

use std::fmt;

/// Tableau coefficients (Hairer & Wanner's DOPRI5).
const C: [f64; 7] = [0.0, 0.2, 0.3, 0.8, 8.0 / 9.0, 1.0, 1.0];
const A: [[f64; 6]; 7] = [
    [0.0; 6],
    [0.2, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
        0.0,
    ],
    [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];
/// 5th-order weights (equal to the last row of A: FSAL).
const B: [f64; 7] = [
    35.0 / 384.0,
    0.0,
    500.0 / 1113.0,
    125.0 / 192.0,
    -2187.0 / 6784.0,
    11.0 / 84.0,
    0.0,
];
/// Difference between the 5th- and 4th-order weights (error estimate).
const E: [f64; 7] = [
    71.0 / 57600.0,
    0.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];

/// Why an integration could not reach its end time.
#[derive(Debug, Clone, PartialEq)]
pub enum SolverError {
    /// The right-hand side could not be evaluated (returned `None`) at time t.
    RhsFailed { t: f64 },
    /// The step size fell below the resolution of t.
    StepTooSmall { t: f64, h: f64 },
    /// More than `max_steps` steps were needed.
    TooManySteps { t: f64, max_steps: usize },
    /// The integration ran past its wall-clock deadline ([`Dopri5::deadline`]).
    OverTime { t: f64 },
}

impl fmt::Display for SolverError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SolverError::RhsFailed { t } => {
                write!(f, "right-hand side could not be evaluated at t = {t}")
            }
            SolverError::StepTooSmall { t, h } => {
                write!(
                    f,
                    "step size {h:e} too small at t = {t} (stiff or singular motion)"
                )
            }
            SolverError::TooManySteps { t, max_steps } => {
                write!(
                    f,
                    "more than {max_steps} internal steps, stopped at t = {t}"
                )
            }
            SolverError::OverTime { t } => {
                write!(f, "wall-clock deadline passed, stopped at t = {t}")
            }
        }
    }
}

impl std::error::Error for SolverError {}

/// Counters of one `integrate` call.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Stats {
    pub accepted: usize,
    pub rejected: usize,
    pub rhs_evaluations: usize,
}

/// A state vector the integrator can work on: a fixed-size array (the section, the tower) or a
/// `Vec<f64>` whose length is fixed at initialisation (the span's mode count).
pub trait OdeState: Clone + AsRef<[f64]> + AsMut<[f64]> {}
impl<const N: usize> OdeState for [f64; N] {}
impl OdeState for Vec<f64> {}

/// Integrator settings and the step size carried between calls, for states of type `S`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dopri5<S = [f64; 6]> {
    pub rtol: f64,
    /// Absolute tolerance, per state component (same length as the state).
    pub atol: S,
    /// Step size to try next; `0` means "choose one" (Hairer's initial-step heuristic).
    pub h_next: f64,
    /// Upper bound on the internal step (0 = none).
    pub h_max: f64,
    pub max_steps: usize,
    /// A wall-clock time the integration must not run past (checked before every step; None:
    /// no limit). It bounds the time one call takes whatever the step count and the right-hand
    /// side cost; reaching it is [`SolverError::OverTime`].
    pub deadline: Option<std::time::Instant>,
}

/// `a + h·b`, componentwise, into `out`.
fn axpy(out: &mut [f64], a: &[f64], h: f64, b: &[f64]) {
    for ((o, a), b) in out.iter_mut().zip(a).zip(b) {
        *o = a + h * b;
    }
}

impl<S: OdeState> Dopri5<S> {
    pub fn new(rtol: f64, atol: S) -> Self {
        Self {
            rtol,
            atol,
            h_next: 0.0,
            h_max: 0.0,
            max_steps: 1_000_000,
            deadline: None,
        }
    }

    fn error_norm(&self, y: &[f64], y_new: &[f64], err: &[f64]) -> f64 {
        let atol = self.atol.as_ref();
        let mut sum = 0.0;
        for i in 0..y.len() {
            let sc = atol[i] + self.rtol * y[i].abs().max(y_new[i].abs());
            sum += (err[i] / sc).powi(2);
        }
        (sum / y.len() as f64).sqrt()
    }

    /// Hairer's starting step (Solving ODEs I, II.4), bounded by the span.
    fn initial_step<F>(&self, f: &mut F, t: f64, y: &S, f0: &S, span: f64) -> f64
    where
        F: FnMut(f64, &S) -> Option<S>,
    {
        let (atol, yv) = (self.atol.as_ref(), y.as_ref());
        let n = yv.len();
        let norm = |v: &[f64]| {
            ((0..n)
                .map(|i| (v[i] / (atol[i] + self.rtol * yv[i].abs())).powi(2))
                .sum::<f64>()
                / n as f64)
                .sqrt()
        };
        let d0 = norm(yv);
        let d1 = norm(f0.as_ref());
        let mut h0 = if d0 < 1e-5 || d1 < 1e-5 {
            1e-6
        } else {
            0.01 * d0 / d1
        };
        h0 = h0.min(span);
        let mut y1 = y.clone();
        axpy(y1.as_mut(), yv, h0, f0.as_ref());
        let h1 = match f(t + h0, &y1) {
            Some(f1) => {
                let diff: Vec<f64> = f1
                    .as_ref()
                    .iter()
                    .zip(f0.as_ref())
                    .map(|(a, b)| a - b)
                    .collect();
                let d2 = norm(&diff) / h0;
                let dmax = d1.max(d2);
                if dmax <= 1e-15 {
                    (h0 * 1e-3).max(1e-6)
                } else {
                    (0.01 / dmax).powf(0.2)
                }
            }
            None => h0 * 0.1,
        };
        (100.0 * h0).min(h1).min(span)
    }

    /// Integrates y' = f(t, y) from t0 to t1 (> t0), returning y(t1). `f` returns `None` where the
    /// right-hand side is undefined; the step is then retried smaller.
    pub fn integrate<F>(&mut self, f: F, t0: f64, y0: S, t1: f64) -> Result<(S, Stats), SolverError>
    where
        F: FnMut(f64, &S) -> Option<S>,
    {
        if t1 <= t0 {
            return Ok((y0, Stats::default()));
        }
        self.integrate_from(f, t0, y0, None, t1)
            .map(|(y, _, stats)| (y, stats))
    }

    /// [`Dopri5::integrate`] with the derivative at (t0, y0) given when it is known, and the
    /// derivative at (t1, y(t1)) returned: the last stage of the last step (first-same-as-last,
    /// evaluated there exactly), so that a caller integrating on from t1 with the same
    /// right-hand side, state and inputs saves one evaluation per call. Only the caller knows
    /// that nothing changed in between.
    pub fn integrate_from<F>(
        &mut self,
        mut f: F,
        t0: f64,
        y0: S,
        first: Option<S>,
        t1: f64,
    ) -> Result<(S, S, Stats), SolverError>
    where
        F: FnMut(f64, &S) -> Option<S>,
    {
        let mut stats = Stats::default();
        let mut t = t0;
        let mut y = y0;
        let n = y.as_ref().len();
        let k0 = match first {
            Some(k) if k.as_ref().len() == n => k,
            _ => {
                stats.rhs_evaluations += 1;
                f(t, &y).ok_or(SolverError::RhsFailed { t })?
            }
        };
        if t1 <= t0 {
            return Ok((y, k0, stats));
        }
        let mut k: [S; 7] = std::array::from_fn(|_| k0.clone());
        let mut h = if self.h_next > 0.0 {
            self.h_next
        } else {
            let h = self.initial_step(&mut f, t, &y, &k[0], t1 - t0);
            stats.rhs_evaluations += 1;
            h
        };
        if self.h_max > 0.0 {
            h = h.min(self.h_max);
        }
        let mut last_rejected = false;
        let mut y_new = y.clone();
        let mut err = y.clone();
        loop {
            if stats.accepted + stats.rejected >= self.max_steps {
                return Err(SolverError::TooManySteps {
                    t,
                    max_steps: self.max_steps,
                });
            }
            if self
                .deadline
                .is_some_and(|d| std::time::Instant::now() >= d)
            {
                return Err(SolverError::OverTime { t });
            }
            // Land exactly on t1: stretch a step that would leave a sliver, cut one that overshoots.
            let remaining = t1 - t;
            let landing = h >= remaining * (1.0 - 1e-12);
            let h_try = if landing { remaining } else { h };
            if h_try <= 4.0 * f64::EPSILON * t.abs().max(1.0) {
                return Err(SolverError::StepTooSmall { t, h: h_try });
            }

            let mut ok = true;
            for s in 1..7 {
                let ys = y_new.as_mut();
                ys.copy_from_slice(y.as_ref());
                for (j, kj) in k.iter().enumerate().take(s) {
                    let a = A[s][j];
                    if a != 0.0 {
                        for (yi, ki) in ys.iter_mut().zip(kj.as_ref()) {
                            *yi += h_try * a * ki;
                        }
                    }
                }
                stats.rhs_evaluations += 1;
                // The stages at the step's end (c = 1) of a landing step are at t1 exactly: the
                // last one is the derivative returned for t1.
                let t_stage = if landing && C[s] == 1.0 {
                    t1
                } else {
                    t + C[s] * h_try
                };
                match f(t_stage, &y_new) {
                    Some(ks) if ks.as_ref().iter().all(|v| v.is_finite()) => k[s] = ks,
                    _ => {
                        ok = false;
                        break;
                    }
                }
                // After s == 6, y_new holds the 5th-order solution (A[6] == B: FSAL).
            }
            if !ok {
                stats.rejected += 1;
                h = h_try * 0.25;
                last_rejected = true;
                continue;
            }
            for i in 0..n {
                err.as_mut()[i] = h_try * (0..7).map(|s| E[s] * k[s].as_ref()[i]).sum::<f64>();
            }
            debug_assert!(B.iter().zip(&A[6]).all(|(b, a)| b == a));
            let en = self.error_norm(y.as_ref(), y_new.as_ref(), err.as_ref());
            if en <= 1.0 {
                stats.accepted += 1;
                t = if landing { t1 } else { t + h_try };
                std::mem::swap(&mut y, &mut y_new);
                k.swap(0, 6);
                let mut factor = if en == 0.0 { 5.0 } else { 0.9 * en.powf(-0.2) };
                factor = factor.clamp(0.2, 5.0);
                if last_rejected {
                    factor = factor.min(1.0);
                }
                last_rejected = false;
                // A step cut short to land must not shrink the next one.
                let h_new = if landing {
                    h.max(h_try * factor)
                } else {
                    h_try * factor
                };
                h = if self.h_max > 0.0 {
                    h_new.min(self.h_max)
                } else {
                    h_new
                };
                if landing {
                    self.h_next = h;
                    let [last, ..] = k;
                    return Ok((y, last, stats));
                }
            } else {
                stats.rejected += 1;
                last_rejected = true;
                h = h_try * (0.9 * en.powf(-0.2)).max(0.2);
            }
        }
    }
}

/// The range of relative tolerances the integrator accepts.
pub const REL_TOL_RANGE: std::ops::RangeInclusive<f64> = 1e-14..=0.1;

/// The one rule for a relative tolerance, whoever gives it (the parameter `rel_tol`, the master's
/// `fmi2SetupExperiment` tolerance, a serialized state): `v` when in [`REL_TOL_RANGE`], else an
/// error naming `name`.
pub fn check_tolerance(name: &str, v: f64) -> Result<f64, String> {
    if REL_TOL_RANGE.contains(&v) {
        Ok(v)
    } else {
        Err(format!(
            "{name} = {v} is invalid: must be in [{:e}, {}]",
            REL_TOL_RANGE.start(),
            REL_TOL_RANGE.end()
        ))
    }
}

/// Relative tolerances the FMUs accept for their integrator (parameter `rel_tol`).
pub fn check_rel_tol(v: f64) -> Result<f64, String> {
    check_tolerance("rel_tol", v)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn oscillator(w: f64) -> impl FnMut(f64, &[f64; 6]) -> Option<[f64; 6]> {
        move |_t, y| {
            Some([
                y[3],
                y[4],
                y[5],
                -w * w * y[0],
                -w * w * y[1],
                -w * w * y[2],
            ])
        }
    }

    /// A deadline bounds the call whatever the step budget: one already passed stops it before
    /// its first step, with the time reached.
    #[test]
    fn a_passed_deadline_stops_the_integration() {
        let w = 2.0 * std::f64::consts::PI;
        let mut s = Dopri5::new(1e-10, [1e-12; 6]);
        s.max_steps = usize::MAX;
        s.deadline = Some(std::time::Instant::now());
        let y0 = [1.0, 0.0, 0.5, 0.0, w, 0.0];
        let e = s.integrate(oscillator(w), 0.0, y0, 1e6).unwrap_err();
        assert_eq!(e, SolverError::OverTime { t: 0.0 });
        s.deadline = None;
        assert!(s.integrate(oscillator(w), 0.0, y0, 0.5).is_ok());
    }

    #[test]
    fn harmonic_oscillator_matches_closed_form_to_tolerance() {
        let w = 2.0 * std::f64::consts::PI;
        let mut s = Dopri5::new(1e-10, [1e-12; 6]);
        let y0 = [1.0, 0.0, 0.5, 0.0, w, 0.0];
        let (y, stats) = s.integrate(oscillator(w), 0.0, y0, 10.25).unwrap();
        let t = 10.25_f64;
        assert!((y[0] - (w * t).cos()).abs() < 1e-7, "{}", y[0]);
        assert!((y[1] - (w * t).sin()).abs() < 1e-7);
        assert!((y[3] + w * (w * t).sin()).abs() < 1e-6);
        assert!(stats.accepted > 10 && s.h_next > 0.0);
    }

    #[test]
    fn fifth_order_convergence_with_fixed_steps() {
        // Huge tolerance + h_max forces fixed steps: the error must fall ~2^5 per halving.
        let w = 1.0;
        let run = |n: usize| {
            let mut s = Dopri5::new(1e3, [1e3; 6]);
            s.h_max = 1.0 / n as f64;
            s.h_next = 1.0 / n as f64;
            let (y, _) = s
                .integrate(oscillator(w), 0.0, [1.0, 0.0, 0.0, 0.0, 0.0, 0.0], 1.0)
                .unwrap();
            (y[0] - 1f64.cos()).abs()
        };
        let (e1, e2) = (run(8), run(16));
        let order = (e1 / e2).log2();
        assert!((order - 5.0).abs() < 0.6, "observed order {order}");
    }

    #[test]
    fn lands_exactly_and_split_intervals_agree_within_tolerance() {
        let w = 3.0;
        let y0 = [0.2, -0.1, 0.0, 0.0, 1.0, 0.3];
        let mut a = Dopri5::new(1e-9, [1e-12; 6]);
        let (ya, _) = a.integrate(oscillator(w), 0.0, y0, 1.0).unwrap();
        let mut b = Dopri5::new(1e-9, [1e-12; 6]);
        let mut y = y0;
        let mut t: f64 = 0.0;
        for h in [0.013, 0.3, 0.000_7, 0.2863, 0.4] {
            let t1 = (t + h).min(1.0);
            y = b.integrate(oscillator(w), t, y, t1).unwrap().0;
            t = t1;
        }
        assert_eq!(t, 1.0);
        for i in 0..6 {
            assert!((ya[i] - y[i]).abs() < 1e-7, "component {i}");
        }
    }

    #[test]
    fn the_carried_last_derivative_is_the_next_first_stage_bit_for_bit() {
        // A forced oscillator (time in the right-hand side) from t0 = 0.004 to 0.01 in
        // substeps (h_max), where t + (t1 − t) need not round to t1: the returned derivative is
        // f(t1, y1) exactly, and integrating on with it gives the same bits as without, with one
        // evaluation fewer.
        let f = |t: f64, y: &[f64; 6]| {
            Some([
                y[3],
                y[4],
                y[5],
                -9.0 * y[0] + (7.0 * t).sin(),
                -4.0 * y[1],
                -y[2] + t,
            ])
        };
        let y0 = [0.2, -0.1, 0.05, 0.0, 1.0, 0.3];
        let solver = || {
            let mut s = Dopri5::new(1e-9, [1e-12; 6]);
            s.h_max = 0.0013;
            s
        };
        let (t0, t1, t2) = (0.004, 0.01, 0.017);
        let mut a = solver();
        let (y1, last, _) = a.integrate_from(f, t0, y0, None, t1).unwrap();
        assert_eq!(last, f(t1, &y1).unwrap());
        let mut b = a;
        let (ya, sa) = a.integrate(f, t1, y1, t2).unwrap();
        let (yb, _, sb) = b.integrate_from(f, t1, y1, Some(last), t2).unwrap();
        assert_eq!(ya, yb);
        assert_eq!(sb.rhs_evaluations + 1, sa.rhs_evaluations);
    }

    #[test]
    fn vec_state_gives_bit_identical_results_to_the_array_state() {
        let w = 2.5;
        let y0 = [0.3, -0.2, 0.1, 0.0, 0.7, -0.4];
        let mut a = Dopri5::new(1e-9, [1e-12; 6]);
        let (ya, sa) = a.integrate(oscillator(w), 0.0, y0, 2.0).unwrap();
        let mut b = Dopri5::new(1e-9, vec![1e-12; 6]);
        let mut rhs = oscillator(w);
        let (yb, sb) = b
            .integrate(
                |t, y: &Vec<f64>| rhs(t, y.as_slice().try_into().unwrap()).map(Vec::from),
                0.0,
                y0.to_vec(),
                2.0,
            )
            .unwrap();
        assert_eq!(ya.to_vec(), yb);
        assert_eq!((sa, a.h_next), (sb, b.h_next));
    }

    #[test]
    fn undefined_rhs_is_reported_not_panicked() {
        let mut s = Dopri5::new(1e-6, [1e-9; 6]);
        let r = s.integrate(
            |t, y| if t < 0.5 { Some(*y) } else { None },
            0.0,
            [1.0; 6],
            1.0,
        );
        assert!(matches!(r, Err(SolverError::StepTooSmall { .. })), "{r:?}");
        let r = s.integrate(|_, _| None, 0.0, [1.0; 6], 1.0);
        assert_eq!(r, Err(SolverError::RhsFailed { t: 0.0 }));
    }
}
