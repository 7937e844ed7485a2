//! Time-integration studies of the cable span on the physics (seed 002's control parameters):
//! steady-state galloping amplitude against wind speed for several ice eccentricities, and
//! against the amplitude of a support motion at 1:1 external resonance with the first in-plane
//! mode. Each case is one integration of [`SpanSystem`] with the Dormand–Prince solver; cases run
//! in parallel (rayon) and are independent of the thread count.

pub mod plot;

use std::io::Write;
use std::path::Path;

use indicatif::ProgressBar;
use rayon::prelude::*;

use icedsection_numerics::Dopri5;
use icedsection_physics::span::{EndMotion, SpanParams, SpanSystem, IN_PLANE};
use icedsection_physics::{AeroTable, Wind};

/// A harmonic motion of one end: displacement amplitude along a global direction, at the first
/// in-plane frequency (1:1 external resonance).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SupportMotion {
    /// 0 = end A, 1 = end B.
    pub end: usize,
    /// Unit direction in the global frame (X, Y, Z).
    pub direction: [f64; 3],
}

#[derive(Debug, Clone, PartialEq)]
pub struct StudyConfig {
    pub params: SpanParams,
    pub wind_psi: f64,
    pub wind_phi: f64,
    /// Simulated time of each case [s] and the sampling interval of the response [s].
    pub duration: f64,
    pub sample: f64,
    /// Fraction of the run, at its end, over which the steady-state amplitude is measured.
    pub window: f64,
    /// Initial amplitude of the first in-plane mode [m] (the seed of galloping).
    pub initial_amplitude: f64,
    pub support: Option<SupportMotion>,
    pub rel_tol: f64,
}

/// One case of a study.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StudyCase {
    pub speed: f64,
    pub eccentricity: f64,
    pub support_amplitude: f64,
}

/// Steady-state response of a case: half the peak-to-peak range over the window of the mid-span
/// in-plane (y), out-of-plane (x) displacement and twist, and the tension increment's range.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CaseResult {
    pub case: StudyCase,
    pub amplitude_y: f64,
    pub amplitude_x: f64,
    pub amplitude_theta: f64,
    pub tension_min: f64,
    pub tension_max: f64,
    /// Frequency of the first in-plane mode [Hz] (the support-motion frequency).
    pub first_in_plane_hz: f64,
}

/// Half peak-to-peak amplitude of the samples.
pub fn half_range(values: &[f64]) -> f64 {
    let (lo, hi) = values
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(*v), hi.max(*v))
        });
    0.5 * (hi - lo)
}

impl StudyConfig {
    /// The span of a case (its eccentricity).
    fn system(&self, case: &StudyCase) -> Result<SpanSystem, String> {
        let mut p = self.params;
        p.section.eccentricity = case.eccentricity;
        SpanSystem::new(p).map_err(|e| e.0)
    }

    pub fn validate(&self) -> Result<(), String> {
        if !(self.duration > 0.0 && self.sample > 0.0 && self.sample < self.duration) {
            return Err(format!(
                "duration = {} s and sample = {} s: need 0 < sample < duration",
                self.duration, self.sample
            ));
        }
        if !(self.window > 0.0 && self.window <= 1.0) {
            return Err(format!(
                "window = {} is invalid: must be in (0, 1]",
                self.window
            ));
        }
        self.params.validate().map_err(|e| e.0)
    }
}

/// Runs one case.
pub fn run_case(
    cfg: &StudyConfig,
    table: &AeroTable,
    case: StudyCase,
) -> Result<CaseResult, String> {
    let system = cfg.system(&case)?;
    let w1 = system
        .frequencies
        .iter()
        .zip(&system.mode_families)
        .find(|(_, &f)| f == IN_PLANE)
        .map(|(w, _)| *w)
        .ok_or("the study needs at least one in-plane mode (n_in >= 1)")?;
    let wind = Wind {
        speed: case.speed,
        psi: cfg.wind_psi,
        phi: cfg.wind_phi,
    };
    let ends = |t: f64| {
        let mut e = EndMotion::default();
        if let Some(s) = cfg.support {
            let (sin, cos) = (w1 * t).sin_cos();
            for i in 0..3 {
                e.displacement[s.end][i] = case.support_amplitude * sin * s.direction[i];
                e.velocity[s.end][i] = case.support_amplitude * w1 * cos * s.direction[i];
            }
        }
        e
    };
    let mut q0 = vec![0.0; system.n];
    q0[system.offsets()[IN_PLANE]] = cfg.initial_amplitude;
    let mut state = system.state_from(&ends(0.0), &q0, &vec![0.0; system.n]);
    let d = cfg.params.section.diameter;
    let atol: Vec<f64> = (0..state.len()).map(|_| 1e-6 * d).collect();
    let mut solver = Dopri5::new(cfg.rel_tol, atol);
    let steps = (cfg.duration / cfg.sample).round() as usize;
    let first_sample = ((1.0 - cfg.window) * steps as f64).floor() as usize;
    let (mut ys, mut xs, mut ths, mut hs) = (vec![], vec![], vec![], vec![]);
    for k in 0..steps {
        let (t0, t1) = (k as f64 * cfg.sample, (k + 1) as f64 * cfg.sample);
        state = solver
            .integrate(
                |t, y: &Vec<f64>| system.derivative(table, &wind, &ends(t), y),
                t0,
                state,
                t1,
            )
            .map_err(|e| format!("U = {} m/s, L_e = {} m: {e}", case.speed, case.eccentricity))?
            .0;
        if k + 1 >= first_sample {
            let e = ends(t1);
            let st = system
                .evaluate(Some((table, &wind, &[])), &e, &state)
                .ok_or_else(|| format!("U = {} m/s: no quasi-static twist balance", case.speed))?;
            let [x, y, th] = system.displacement_at(&e, &state, &st.twist, 0.5);
            xs.push(x);
            ys.push(y);
            ths.push(th);
            hs.push(st.tension_increment);
        }
    }
    Ok(CaseResult {
        case,
        amplitude_y: half_range(&ys),
        amplitude_x: half_range(&xs),
        amplitude_theta: half_range(&ths),
        tension_min: hs.iter().copied().fold(f64::INFINITY, f64::min),
        tension_max: hs.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        first_in_plane_hz: w1 / std::f64::consts::TAU,
    })
}

/// Runs every case in parallel; results in the order of `cases`.
pub fn run_study(
    cfg: &StudyConfig,
    table: &AeroTable,
    cases: &[StudyCase],
    progress: Option<&ProgressBar>,
) -> Result<Vec<CaseResult>, String> {
    cfg.validate()?;
    cases
        .par_iter()
        .map(|c| {
            let r = run_case(cfg, table, *c);
            if let Some(p) = progress {
                p.inc(1);
            }
            r
        })
        .collect()
}

pub fn write_csv(path: &Path, results: &[CaseResult]) -> std::io::Result<()> {
    let mut f = std::io::BufWriter::new(std::fs::File::create(path)?);
    writeln!(
        f,
        "U_m_s,L_e_m,support_amplitude_m,amplitude_y_m,amplitude_x_m,amplitude_theta_rad,h_min_N,h_max_N,f_in1_Hz"
    )?;
    for r in results {
        writeln!(
            f,
            "{},{},{},{:.9e},{:.9e},{:.9e},{:.6e},{:.6e},{:.6}",
            r.case.speed,
            r.case.eccentricity,
            r.case.support_amplitude,
            r.amplitude_y,
            r.amplitude_x,
            r.amplitude_theta,
            r.tension_min,
            r.tension_max,
            r.first_in_plane_hz
        )?;
    }
    f.flush()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn half_range_of_a_sampled_sinusoid_is_its_amplitude() {
        let v: Vec<f64> = (0..1000)
            .map(|k| 0.3 + 2.5 * (k as f64 * 0.0631).sin())
            .collect();
        assert!((half_range(&v) - 2.5).abs() < 1e-3);
    }

    #[test]
    fn bad_study_settings_are_reported() {
        let cfg = StudyConfig {
            params: SpanParams::default(),
            wind_psi: 0.0,
            wind_phi: std::f64::consts::FRAC_PI_2,
            duration: 10.0,
            sample: 20.0,
            window: 0.25,
            initial_amplitude: 0.01,
            support: None,
            rel_tol: 1e-6,
        };
        assert!(cfg.validate().unwrap_err().contains("sample"));
        let cfg = StudyConfig {
            sample: 0.1,
            window: 1.5,
            ..cfg
        };
        assert!(cfg.validate().unwrap_err().contains("window = 1.5"));
    }
}
