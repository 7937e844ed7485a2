//! Time and tolerance bookkeeping shared by the models that integrate inside `fmi2DoStep`: the
//! `rel_tol` parameter, the tolerance given to `fmi2SetupExperiment`, start and current time, the
//! initialised flag, and their place in the serialized FMU state.

use super::bytes::{ByteReader, ByteWriter};
use crate::solver::{check_rel_tol, check_tolerance};

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Clock {
    /// The model's `rel_tol` parameter.
    pub rel_tol: f64,
    /// The tolerance from `fmi2SetupExperiment`, when defined (it takes precedence).
    pub tolerance_from_master: Option<f64>,
    pub start_time: f64,
    pub time: f64,
    /// True after `fmi2ExitInitializationMode`.
    pub initialized: bool,
}

impl Clock {
    pub fn new(rel_tol: f64) -> Self {
        Self {
            rel_tol,
            tolerance_from_master: None,
            start_time: 0.0,
            time: 0.0,
            initialized: false,
        }
    }

    /// The relative tolerance in force.
    pub fn rtol(&self) -> f64 {
        self.tolerance_from_master.unwrap_or(self.rel_tol)
    }

    /// `fmi2SetupExperiment`.
    pub fn setup(&mut self, tolerance: Option<f64>, start_time: f64) {
        self.tolerance_from_master = tolerance;
        self.start_time = start_time;
        self.time = start_time;
    }

    /// "initialised at t = … with rtol = … (from …)", for the initialisation event.
    pub fn describe(&self) -> String {
        format!(
            "initialised at t = {} with rtol = {:e}{}",
            self.time,
            self.rtol(),
            if self.tolerance_from_master.is_some() {
                " (from fmi2SetupExperiment)"
            } else {
                " (parameter rel_tol)"
            }
        )
    }

    /// Appends rel_tol, tolerance, start time, time and the initialised flag (in that order) to a
    /// serialized state; the solver's next step is the integrator owner's ([`write_solver_step`]).
    pub fn write(&self, w: &mut ByteWriter) {
        w.f64(self.rel_tol)
            .opt_f64(self.tolerance_from_master)
            .f64(self.start_time)
            .f64(self.time)
            .bool(self.initialized);
    }

    /// Inverse of [`Clock::write`]. Every field passes the rule its setter applies
    /// ([`check_rel_tol`], [`check_tolerance`] as in `fmi2SetupExperiment`, finite times with
    /// time >= start time).
    pub fn read(r: &mut ByteReader) -> Result<Self, String> {
        let bad = |e: String| format!("serialized state: {e}");
        let rel_tol = check_rel_tol(r.f64("rel_tol")?).map_err(bad)?;
        let tolerance_from_master = match r.opt_f64("tolerance")? {
            Some(t) => Some(check_tolerance("tolerance", t).map_err(bad)?),
            None => None,
        };
        let start_time = r.f64("start time")?;
        let time = r.f64("time")?;
        let initialized = r.bool("initialized")?;
        if !(start_time.is_finite() && time.is_finite() && time >= start_time) {
            return Err(bad(format!(
                "time = {time}, start time = {start_time}: must be finite with time >= start time"
            )));
        }
        Ok(Self {
            rel_tol,
            tolerance_from_master,
            start_time,
            time,
            initialized,
        })
    }
}

/// Writes the integrator's next step size (kept so a restored state continues identically).
pub fn write_solver_step(w: &mut ByteWriter, h_next: f64) {
    w.f64(h_next);
}

/// Inverse of [`write_solver_step`]: a finite step >= 0 (0 = not yet chosen).
pub fn read_solver_step(r: &mut ByteReader) -> Result<f64, String> {
    let h_next = r.f64("solver step")?;
    if h_next.is_finite() && h_next >= 0.0 {
        Ok(h_next)
    } else {
        Err(format!(
            "serialized state: solver step = {h_next} is invalid: must be finite and >= 0"
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_and_precedence_of_the_master_tolerance() {
        let mut c = Clock::new(1e-8);
        assert_eq!(c.rtol(), 1e-8);
        c.setup(Some(1e-5), 2.0);
        assert_eq!((c.rtol(), c.time, c.start_time), (1e-5, 2.0, 2.0));
        c.initialized = true;
        let mut w = ByteWriter::default();
        c.write(&mut w);
        write_solver_step(&mut w, 0.25);
        let mut r = ByteReader::new(&w.bytes);
        assert_eq!(Clock::read(&mut r).unwrap(), c);
        assert_eq!(read_solver_step(&mut r).unwrap(), 0.25);
        r.finish().unwrap();
        assert!(Clock::read(&mut ByteReader::new(&w.bytes[..10])).is_err());
    }

    /// Issue 13, defect 3: every field of a decoded clock passes its setter's rule (the old
    /// decoder accepted all of these).
    #[test]
    fn decoded_fields_pass_the_setters_rules() {
        type Corrupt = fn(&mut Clock, &mut f64);
        let cases: [(&str, Corrupt); 9] = [
            ("rel_tol", |c, _| c.rel_tol = -1.0),
            ("rel_tol", |c, _| c.rel_tol = 1e300),
            ("rel_tol", |c, _| c.rel_tol = f64::INFINITY),
            ("tolerance", |c, _| c.tolerance_from_master = Some(f64::NAN)),
            ("tolerance", |c, _| c.tolerance_from_master = Some(1e-300)),
            ("time", |c, _| c.time = f64::NAN),
            ("start time", |c, _| c.start_time = f64::INFINITY),
            ("time", |c, _| c.time = -1.0),
            ("solver step", |_, h| *h = -0.5),
        ];
        for (field, corrupt) in cases {
            let (mut c, mut h) = (Clock::new(1e-8), 0.25);
            corrupt(&mut c, &mut h);
            let mut w = ByteWriter::default();
            c.write(&mut w);
            write_solver_step(&mut w, h);
            let mut r = ByteReader::new(&w.bytes);
            let e = Clock::read(&mut r)
                .and_then(|_| read_solver_step(&mut r))
                .unwrap_err();
            assert!(e.contains(field), "{field}: {e}");
        }
    }
}
