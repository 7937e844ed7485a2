//! The line section as one FMU model (`LineSection`): n CableSpans, n − 1 suspension strings on
//! elastic tower tops, two dead-end SupportTowers and the wind field, composed from the same
//! physics ([`icedsection_physics::line`]) and integrated as one continuous system: Model
//! Exchange, and co-simulation by [`CoSim`]'s Dormand–Prince step. docs/line-section.md.
//!
//! The parameters live in the component models themselves (a [`Span`] per span, a [`Tower`]
//! and a [`Suspension`] per support, one [`WindField`]): the line's table forwards
//! `span{j}.P`, `support{k}.P` and `wind.P` to their tables ([`variables`]), so that names,
//! units, start values, limits and checks are the components' own.
//!
//! Declared states: 60 per span (CableSpan's layout: amplitudes then momenta of 10 modes per
//! family), then 10 per support (φ_x, φ_y, ω_x, ω_y, x, y, z, vx, vy, vz; a dead end uses the
//! last six). Only those of the spans and supports in use move.

pub mod variables;

use std::f64::consts::TAU;
use std::path::PathBuf;
use std::sync::Arc;

use icedsection_fmi::bytes::{ByteReader, ByteWriter};
use icedsection_fmi::{Clock, CoSim, Continuous, ModelError, Variables};
use icedsection_physics::line::{LineEvaluation, LineParams, LineSystem, Support, MAX_SPANS};
use icedsection_physics::span::{
    EndMotion, Loads, SpanAero, SpanParams, IN_PLANE, OUT_OF_PLANE, TWIST,
};
use icedsection_physics::suspension::SuspensionParams;
use icedsection_physics::tower::TowerParams;
use icedsection_physics::wind::field::{
    parse_values, per_station, FieldParams, FieldSynthesis, MAX_STATIONS,
};
use icedsection_physics::wind::spectrum::Spectrum;
use icedsection_physics::{check_wind, Wind};

use crate::quasi_steady::QuasiSteady;
use crate::span::{Span, DECLARED_STATES as SPAN_STATES};
use crate::suspension::Suspension;
use crate::tower::Tower;
use crate::windfield::WindField;

/// Declared states of each support.
pub const SUPPORT_STATES: usize = 10;
/// Every declared state: the spans' then the supports'.
pub const DECLARED_STATES: usize = MAX_SPANS * SPAN_STATES + (MAX_SPANS + 1) * SUPPORT_STATES;
/// Output stations per span (CableSpan's s_1..s_3).
pub const STATIONS: usize = 3;

/// A Real value of component `m`'s variable `name` (a declared name: a missing one is a bug the
/// table tests find).
fn real<M: Variables>(m: &M, name: &str) -> f64 {
    let t = M::table();
    let vr = t
        .by_name(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .vr;
    t.get_real(m, vr).unwrap_or(f64::NAN)
}

fn tower_params(t: &Tower) -> TowerParams {
    TowerParams {
        mass: real(t, "M"),
        frequency: [real(t, "f_x"), real(t, "f_y"), real(t, "f_z")],
        damping_ratio: [real(t, "zeta_x"), real(t, "zeta_y"), real(t, "zeta_z")],
        span_length: 1.0,
    }
}

fn string_params(s: &Suspension) -> SuspensionParams {
    SuspensionParams {
        length: real(s, "l"),
        string_mass: real(s, "m_string"),
        tip_mass: real(s, "m_tip"),
        damping: real(s, "c_swing"),
        gravity: real(s, "g"),
    }
}

/// What initialisation derives from the parameters.
#[derive(Debug, Clone)]
struct Prepared {
    system: LineSystem,
    field: FieldSynthesis,
    /// Field stations per span: 1 (at its chord midpoint) or 3 (at A, midpoint, B; shared at
    /// the supports), [`station_positions`].
    stations_per_span: usize,
    /// Each field station's mean wind speed; each span's angles ψ and ϕ.
    means: Vec<f64>,
    psi: Vec<f64>,
    phi: Vec<f64>,
    /// Each span's output stations (fractions of the chord).
    stations: Vec<[f64; STATIONS]>,
    /// Declared index of each physics state, in the physics' order.
    active: Vec<usize>,
}

/// Outputs at the current time and state.
#[derive(Debug, Clone, Default)]
struct Outputs {
    evaluation: Option<LineEvaluation>,
    /// (out_of_plane, in_plane, twist) of each span's stations.
    stations: Vec<[[f64; 3]; STATIONS]>,
    winds: Vec<Wind>,
}

/// Each span's wind at one instant: the wind (its speed the field's at the span's midpoint
/// station) and, with three stations per span, the speeds at A, the midpoint and B.
#[derive(Debug, Clone, Default)]
struct SpanWinds {
    winds: Vec<Wind>,
    speeds: Vec<[f64; 3]>,
    stations_per_span: usize,
}

impl SpanWinds {
    /// Span j's aerodynamics with coefficient table `table` ([`SpanAero`]): the speed uniform
    /// over the span (one station), or linear between its three stations.
    fn aero<'a>(&'a self, table: &'a icedsection_physics::AeroTable, j: usize) -> SpanAero<'a> {
        let m = if self.stations_per_span == 3 { 3 } else { 0 };
        (table, &self.winds[j], &self.speeds[j][..m])
    }

    fn loads<'a>(&'a self, tables: &[&'a icedsection_physics::AeroTable]) -> Vec<Loads<'a>> {
        (0..self.winds.len())
            .map(|j| Some(self.aero(tables[j], j)))
            .collect()
    }
}

#[derive(Debug, Clone)]
pub struct Line {
    resources: Option<PathBuf>,
    n_spans: usize,
    start_at_rest: bool,
    spans: Vec<Span>,
    towers: Vec<Tower>,
    strings: Vec<Suspension>,
    wind: WindField,
    /// `wind.stations_per_span`: 1 or 3 ([`Prepared::stations_per_span`]).
    stations_per_span: usize,
    prepared: Option<Arc<Prepared>>,
    clock: Clock,
    /// The physics state (spans' (q, p), then supports').
    state: Vec<f64>,
    outputs: Outputs,
    last_evaluation: std::cell::RefCell<LastEvaluation>,
}

/// The last right-hand side's time, state, winds and evaluation. A step's outputs (at
/// `set_point`, then `update_outputs`) are at its last stage's point (Dormand–Prince's
/// first-same-as-last, the same time and state to the bit), so they take that evaluation instead
/// of two more. The model has no inputs: time and state are all its knowns.
#[derive(Debug, Clone, Default)]
struct LastEvaluation {
    prepared: Option<Arc<Prepared>>,
    time: f64,
    state: Vec<f64>,
    found: Option<(SpanWinds, LineEvaluation)>,
}

impl LastEvaluation {
    fn at(
        &self,
        prepared: &Arc<Prepared>,
        time: f64,
        state: &[f64],
    ) -> Option<&(SpanWinds, LineEvaluation)> {
        let hit = self
            .prepared
            .as_ref()
            .is_some_and(|p| Arc::ptr_eq(p, prepared))
            && self.time.to_bits() == time.to_bits()
            && self.state.len() == state.len()
            && self
                .state
                .iter()
                .zip(state)
                .all(|(a, b)| a.to_bits() == b.to_bits());
        if hit {
            self.found.as_ref()
        } else {
            None
        }
    }
}

/// The line section as an FMU model.
pub type LineModel = CoSim<Line>;

/// A direction of the knowns: the declared states (the model has no inputs).
#[derive(Debug, Clone)]
pub struct LineDirection {
    state: Vec<f64>,
}

/// The derivative of every unknown along a direction: each span's outputs and each support's
/// (in the table's order), the declared states and derivatives, the total energy.
#[derive(Debug, Clone)]
pub struct LineTangent {
    span: Vec<[f64; variables::SPAN_OUTPUTS]>,
    support: Vec<[f64; variables::SUPPORT_OUTPUTS]>,
    states: Vec<f64>,
    derivatives: Vec<f64>,
    energy: f64,
}

/// The field stations' positions along the line and their heights on the chords: with one
/// station per span, station j at the chord midpoint of span j; with three, stations 2j, 2j + 1,
/// 2j + 2 at end A, the midpoint and end B of span j (2n + 1 stations, shared at the supports).
pub fn station_positions(spans: &[SpanParams], per_span: usize) -> (Vec<f64>, Vec<f64>) {
    let fractions: &[f64] = if per_span == 3 { &[0.0, 0.5] } else { &[0.5] };
    let mut s0 = 0.0;
    let mut positions = Vec::with_capacity(spans.len() * per_span + 1);
    let mut heights = Vec::with_capacity(positions.capacity());
    for p in spans {
        let (sin, cos) = p.chord_angle.sin_cos();
        for xi in fractions {
            positions.push(s0 + xi * p.length * cos);
            heights.push(p.profile.height_a + xi * p.length * sin);
        }
        s0 += p.length * cos;
    }
    if let (3, Some(p)) = (per_span, spans.last()) {
        positions.push(s0);
        heights.push(p.profile.height_a + p.length * p.chord_angle.sin());
    }
    (positions, heights)
}

/// The field station at span j's chord midpoint ([`station_positions`]).
pub fn midpoint_station(per_span: usize, j: usize) -> usize {
    if per_span == 3 {
        2 * j + 1
    } else {
        j
    }
}

impl Line {
    fn span_params(&self, j: usize) -> SpanParams {
        let mut p = *self.spans[j].params();
        // The wind is the field's at the span's station, uniform over the span.
        p.profile.exponent = 0.0;
        p
    }

    fn line_params(&self) -> Result<LineParams, ModelError> {
        let n = self.n_spans;
        let spans = (0..n).map(|j| self.span_params(j)).collect();
        let supports = (0..=n)
            .map(|k| {
                let t = tower_params(&self.towers[k]);
                if k == 0 || k == n {
                    Support::DeadEnd(t)
                } else {
                    Support::Suspension(string_params(&self.strings[k]), t)
                }
            })
            .collect();
        Ok(LineParams { spans, supports })
    }

    fn field_params(&self, spans: &[SpanParams]) -> Result<(FieldParams, Vec<f64>), ModelError> {
        let w = &self.wind;
        let (positions, heights) = station_positions(spans, self.stations_per_span);
        let n = positions.len();
        let t = WindField::table();
        let int = |name: &str| t.get_integer(w, t.by_name(name).expect("declared").vr);
        let text = t.get_string(w, t.by_name("psi_offsets").expect("declared").vr)?;
        let values =
            parse_values(&text).map_err(|e| format!("wind.psi_offsets = '{text}': {e}"))?;
        let offsets = if values.is_empty() {
            vec![0.0; n]
        } else {
            per_station("wind.psi_offsets", &text, &values, n)?
        };
        let psi_mean = real(w, "psi_mean");
        let p = FieldParams {
            positions,
            heights,
            reference_height: real(w, "z_ref"),
            profile_exponent: real(w, "alpha_profile"),
            u_mean: real(w, "U_mean"),
            intensity: real(w, "turbulence_intensity"),
            length_scale: real(w, "length_scale"),
            spectrum: Spectrum::ALL[int("spectrum")? as usize],
            seed: int("seed")? as u32 as u64,
            f_max: real(w, "f_max"),
            period: real(w, "period"),
            decay: real(w, "coherence_decay"),
        };
        // ψ is span-wide: the field's at the span's midpoint station.
        let psi = (0..spans.len())
            .map(|j| psi_mean + offsets[midpoint_station(self.stations_per_span, j)].to_radians())
            .collect();
        Ok((p, psi))
    }

    /// Validates, loads the tables and builds the equations and the field.
    fn prepare(&mut self) -> Result<Arc<Prepared>, ModelError> {
        let n = self.n_spans;
        let mut events = Vec::new();
        for j in 0..n {
            let resources = self.resources.clone();
            let span = &mut self.spans[j];
            if let Some(e) = span.table_mut().ensure(resources.as_deref())? {
                events.push(e);
            }
        }
        let params = self.line_params()?;
        let system = LineSystem::new(&params).map_err(|e| ModelError(e.0))?;
        let (fp, psi) = self.field_params(&params.spans)?;
        fp.validate()
            .map_err(|e| ModelError(format!("wind: {e}")))?;
        let field = FieldSynthesis::new(&fp).map_err(|e| ModelError(format!("wind: {e}")))?;
        let means: Vec<f64> = (0..fp.positions.len()).map(|k| fp.mean_speed(k)).collect();
        let mid = |j| midpoint_station(self.stations_per_span, j);
        let phi: Vec<f64> = (0..n).map(|j| real(&self.spans[j], "phi")).collect();
        for j in 0..n {
            let wind = Wind {
                speed: means[mid(j)],
                psi: psi[j],
                phi: phi[j],
            };
            check_wind(self.spans[j].section().load_formulation, &wind)
                .map_err(|e| ModelError(format!("span{}.{e}", j + 1)))?;
        }
        let stations = (0..n)
            .map(|j| std::array::from_fn(|k| real(&self.spans[j], &format!("s_{}", k + 1))))
            .collect();
        let mut active = Vec::with_capacity(system.state_len());
        for j in 0..n {
            active.extend(
                self.spans[j]
                    .active_states()
                    .into_iter()
                    .map(|i| j * SPAN_STATES + i),
            );
        }
        for k in 0..=n {
            let base = MAX_SPANS * SPAN_STATES + k * SUPPORT_STATES;
            let first = if k == 0 || k == n { 4 } else { 0 };
            active.extend(base + first..base + SUPPORT_STATES);
        }
        debug_assert_eq!(active.len(), system.state_len());
        let prepared = Arc::new(Prepared {
            system,
            field,
            stations_per_span: self.stations_per_span,
            means,
            psi,
            phi,
            stations,
            active,
        });
        self.prepared = Some(prepared.clone());
        Ok(prepared)
    }

    /// Each span's wind at time t.
    fn winds(p: &Prepared, t: f64) -> SpanWinds {
        let mut u = [0.0; MAX_STATIONS];
        p.field.eval_into(t, &mut u);
        let speed = |k: usize| (p.means[k] + u[k]).max(0.0);
        let n = p.psi.len();
        let winds = (0..n)
            .map(|j| Wind {
                speed: speed(midpoint_station(p.stations_per_span, j)),
                psi: p.psi[j],
                phi: p.phi[j],
            })
            .collect();
        let speeds = (0..n)
            .map(|j| match p.stations_per_span {
                3 => [speed(2 * j), speed(2 * j + 1), speed(2 * j + 2)],
                _ => [0.0; 3],
            })
            .collect();
        SpanWinds {
            winds,
            speeds,
            stations_per_span: p.stations_per_span,
        }
    }

    /// The initial state: the still-air static equilibrium (or the reference configuration),
    /// plus the components' initial values.
    fn initial_state(&self, p: &Prepared) -> Result<Vec<f64>, ModelError> {
        let sys = &p.system;
        let n = sys.n_spans();
        let mut x = if self.start_at_rest {
            let tables = self.tables()?;
            let winds: Vec<Wind> = (0..n)
                .map(|j| Wind {
                    speed: 0.0,
                    psi: p.psi[j],
                    phi: p.phi[j],
                })
                .collect();
            let loads: Vec<Loads> = (0..n)
                .map(|j| Some((tables[j], &winds[j], &[][..])))
                .collect();
            sys.static_equilibrium(&loads)
                .map_err(|e| ModelError(format!("start_at_rest: {e}")))?
        } else {
            vec![0.0; sys.state_len()]
        };
        for j in 0..n {
            let o = sys.span_offset(j);
            let offsets = sys.spans[j].offsets();
            for (family, name) in [
                (IN_PLANE, "q_in1_0"),
                (OUT_OF_PLANE, "q_out1_0"),
                (TWIST, "q_tw1_0"),
            ] {
                let v = real(&self.spans[j], name);
                let present = sys.spans[j].params.modes[family] > 0
                    && !(family == TWIST && sys.spans[j].params.quasi_static_twist);
                if present {
                    x[o + offsets[family]] += v;
                }
            }
        }
        let tower_names = ["x0", "y0", "z0", "vx0", "vy0", "vz0"];
        let string_names = ["phi_x0", "phi_y0", "omega_x0", "omega_y0"];
        for k in 0..=n {
            let o = sys.support_offset(k);
            let dead_end = k == 0 || k == n;
            let tower_at = if dead_end { o } else { o + 4 };
            for (i, name) in tower_names.iter().enumerate() {
                x[tower_at + i] += real(&self.towers[k], name);
            }
            if !dead_end {
                for (i, name) in string_names.iter().enumerate() {
                    x[o + i] += real(&self.strings[k], name);
                }
            }
        }
        Ok(x)
    }

    fn tables(&self) -> Result<Vec<&icedsection_physics::AeroTable>, ModelError> {
        (0..self.n_spans)
            .map(|j| self.spans[j].table().data())
            .collect()
    }

    /// d/dt of the physics state at time t.
    fn physics_derivative(&self, t: f64, x: &[f64]) -> Option<Vec<f64>> {
        let p = self.prepared.as_ref()?;
        let tables = self.tables().ok()?;
        let winds = Self::winds(p, t);
        let ev = p.system.evaluate(&winds.loads(&tables), x)?;
        let d = ev.derivative.clone();
        let mut last = self.last_evaluation.borrow_mut();
        (last.prepared, last.time) = (Some(p.clone()), t);
        last.state.clear();
        last.state.extend_from_slice(x);
        last.found = Some((winds, ev));
        Some(d)
    }

    fn compute_outputs(&mut self) -> Result<(), ModelError> {
        let p = self.prepared.clone().ok_or("line equations not built")?;
        let tables = self.tables()?;
        let last = self
            .last_evaluation
            .borrow()
            .at(&p, self.clock.time, &self.state)
            .cloned();
        let (winds, ev) = match last {
            Some(found) => found,
            None => {
                let winds = Self::winds(&p, self.clock.time);
                let ev = p
                    .system
                    .evaluate(&winds.loads(&tables), &self.state)
                    .ok_or("the line section cannot be evaluated at this state (slack or swing beyond 1.4 rad, or no twist balance)")?;
                (winds, ev)
            }
        };
        let stations = (0..self.n_spans)
            .map(|j| {
                let ends = EndMotion {
                    displacement: [ev.points[j][0], ev.points[j + 1][0]],
                    velocity: [ev.points[j][1], ev.points[j + 1][1]],
                    acceleration: [ev.points[j][2], ev.points[j + 1][2]],
                };
                let state = p.system.span_state(&self.state, j);
                std::array::from_fn(|k| {
                    p.system.spans[j].displacement_at(&ends, state, &ev.twists[j], p.stations[j][k])
                })
            })
            .collect();
        self.outputs = Outputs {
            evaluation: Some(ev),
            stations,
            winds: winds.winds,
        };
        Ok(())
    }

    /// The declared states from the physics state.
    fn scatter(&self, x: &[f64]) -> Vec<f64> {
        let mut out = vec![0.0; DECLARED_STATES];
        if let Some(p) = &self.prepared {
            if p.active.len() == x.len() {
                for (&i, v) in p.active.iter().zip(x) {
                    out[i] = *v;
                }
            }
        }
        out
    }

    fn gather(&self, x: &[f64]) -> Option<Vec<f64>> {
        let p = self.prepared.as_ref()?;
        Some(p.active.iter().map(|&i| x[i]).collect())
    }

    /// Declared state i.
    fn declared_state(&self, i: usize) -> f64 {
        match &self.prepared {
            Some(p) if p.active.len() == self.state.len() => p
                .active
                .iter()
                .position(|&a| a == i)
                .map_or(0.0, |pos| self.state[pos]),
            _ => 0.0,
        }
    }

    /// Derivative of declared state i (0 for the states not in use).
    fn declared_derivative(&self, i: usize) -> f64 {
        let (Some(p), Some(ev)) = (&self.prepared, &self.outputs.evaluation) else {
            return 0.0;
        };
        p.active
            .iter()
            .position(|&a| a == i)
            .map_or(0.0, |pos| ev.derivative[pos])
    }

    /// Absolute tolerances over the physics state: 1e-3 rtol × (D for the spans' translation
    /// amplitudes, 1 rad for twist, 1 mm and 1 mrad for the supports), times the modal mass
    /// and the highest frequency for the momenta, times the frequencies for the rates.
    fn atol(&self, p: &Prepared) -> Vec<f64> {
        let a = 1e-3 * self.clock.rtol();
        let sys = &p.system;
        let mut out = Vec::with_capacity(sys.state_len());
        for s in &sys.spans {
            let d = s.params.section.diameter;
            let w_max = s.frequencies.iter().fold(0.0f64, |m, w| m.max(*w));
            let twist0 = s.offsets()[TWIST];
            let q: Vec<f64> = (0..s.n)
                .map(|k| if k < twist0 { a * d } else { a })
                .collect();
            out.extend(q.iter().copied());
            out.extend((0..s.n).map(|k| q[k] * s.mass()[(k, k)] * w_max));
        }
        for support in &sys.supports {
            let t = support.tower();
            let w = TAU * t.frequency.iter().fold(0.0f64, |m, f| m.max(*f));
            if let Support::Suspension(sp, _) = support {
                let ws = sp.swing_frequency(0.0).max(1.0);
                out.extend([a * 1e-3, a * 1e-3, a * 1e-3 * ws, a * 1e-3 * ws]);
            }
            out.extend([a * 1e-3; 3]);
            out.extend([a * 1e-3 * w; 3]);
        }
        out
    }

    /// Output helpers for the table.
    fn evaluation(&self) -> Option<&LineEvaluation> {
        self.outputs.evaluation.as_ref()
    }

    fn span_output(&self, j: usize, what: SpanOutput) -> f64 {
        if j >= self.n_spans {
            return 0.0;
        }
        let Some(ev) = self.evaluation() else {
            return 0.0;
        };
        match what {
            SpanOutput::Station(k, c) => self.outputs.stations[j][k][c],
            SpanOutput::TensionIncrement => ev.tension_increments[j],
            SpanOutput::Tension => {
                self.prepared
                    .as_ref()
                    .map_or(0.0, |p| p.system.spans[j].tension)
                    + ev.tension_increments[j]
            }
            SpanOutput::Energy => ev.span_energies[j],
            SpanOutput::Force(e, i) => ev.end_forces[j][e][i],
        }
    }

    fn support_output(&self, k: usize, what: SupportOutput) -> f64 {
        if k > self.n_spans {
            return 0.0;
        }
        let Some(ev) = self.evaluation() else {
            return 0.0;
        };
        match what {
            SupportOutput::Force(i) => ev.tower_forces[k][i],
            SupportOutput::StringTension => ev.string_tensions[k],
        }
    }

    fn wind_output(&self, j: usize, c: usize) -> f64 {
        self.outputs
            .winds
            .get(j)
            .map_or(0.0, |w| if c == 0 { w.speed } else { w.psi })
    }

    fn total_energy(&self) -> f64 {
        self.evaluation().map_or(0.0, |e| e.energy)
    }
}

/// A span output: station k's component c (out-of-plane, in-plane, twist), h, T_total, E_mech,
/// end e's force component i.
#[derive(Debug, Clone, Copy)]
pub enum SpanOutput {
    Station(usize, usize),
    TensionIncrement,
    Tension,
    Energy,
    Force(usize, usize),
}

#[derive(Debug, Clone, Copy)]
pub enum SupportOutput {
    Force(usize),
    StringTension,
}

impl Continuous for Line {
    fn new(resources: Option<PathBuf>) -> Self {
        let span = {
            let mut s = Span::new(resources.clone());
            <Span as Variables>::table().apply_starts(&mut s);
            s
        };
        let tower = {
            let mut t = Tower::new(None);
            Tower::table().apply_starts(&mut t);
            t
        };
        let string = {
            let mut s = Suspension::new(None);
            Suspension::table().apply_starts(&mut s);
            s
        };
        let mut wind = WindField::new(None);
        WindField::table().apply_starts(&mut wind);
        Self {
            resources,
            n_spans: 1,
            start_at_rest: true,
            spans: vec![span; MAX_SPANS],
            towers: vec![tower; MAX_SPANS + 1],
            strings: vec![string; MAX_SPANS + 1],
            wind,
            stations_per_span: 1,
            prepared: None,
            clock: Clock::default(),
            state: Vec::new(),
            outputs: Outputs::default(),
            last_evaluation: Default::default(),
        }
    }

    fn clock(&self) -> &Clock {
        &self.clock
    }

    fn clock_mut(&mut self) -> &mut Clock {
        &mut self.clock
    }

    fn update_outputs(&mut self) -> Result<(), ModelError> {
        if !self.clock.initialized {
            let p = self.prepare()?;
            self.state = self.initial_state(&p)?;
        }
        self.compute_outputs()
    }

    fn exit_initialization(&mut self) -> Result<Vec<String>, ModelError> {
        let p = self.prepare()?;
        self.state = self.initial_state(&p)?;
        self.clock.time = self.clock.start_time;
        self.clock.initialized = true;
        self.compute_outputs()?;
        let lowest = p
            .system
            .spans
            .iter()
            .flat_map(|s| s.frequencies.iter())
            .fold(f64::INFINITY, |m, w| m.min(*w));
        Ok(vec![format!(
            "{}: {} spans, {} states, lowest span frequency {:.4} Hz, mean wind at the stations {:?} m/s",
            self.clock.describe(),
            self.n_spans,
            p.system.state_len(),
            lowest / TAU,
            p.means
        )])
    }

    fn states(&self) -> Vec<f64> {
        self.scatter(&self.state)
    }

    fn nominals(&self) -> Vec<f64> {
        let mut x = vec![1.0; DECLARED_STATES];
        if let Some(p) = &self.prepared {
            let a = 1e-3 * self.clock.rtol();
            for (&i, atol) in p.active.iter().zip(self.atol(p)) {
                x[i] = atol / a;
            }
        }
        x
    }

    fn active_states(&self) -> Vec<usize> {
        self.prepared
            .as_ref()
            .map_or_else(Vec::new, |p| p.active.clone())
    }

    fn absolute_tolerances(&self) -> Vec<f64> {
        self.prepared
            .as_ref()
            .map_or_else(Vec::new, |p| self.atol(p))
    }

    fn derivatives_at(&self, t: f64, x: &[f64]) -> Option<Vec<f64>> {
        let xa = self.gather(x)?;
        let d = self.physics_derivative(t, &xa)?;
        Some(self.scatter(&d))
    }

    fn active_derivatives_at(&self, t: f64, xa: &[f64]) -> Option<Vec<f64>> {
        self.physics_derivative(t, xa)
    }

    fn set_point(&mut self, t: f64, x: &[f64], _advance_inputs: bool) {
        self.clock.time = t;
        if let Some(xa) = self.gather(x) {
            self.state = xa;
        }
        // Model Exchange reads the outputs at the point it set.
        let _ = self.compute_outputs();
    }

    fn direction(&self) -> LineDirection {
        LineDirection {
            state: vec![0.0; DECLARED_STATES],
        }
    }

    /// Exact: [`LineSystem::tangent`] (the parts' exact derivatives through the algebraic
    /// loop); the stations are linear in the end motion, the amplitudes and the twist.
    fn tangent(&self, d: &LineDirection) -> Result<LineTangent, ModelError> {
        let p = self
            .prepared
            .as_ref()
            .ok_or("directional derivatives need the line's equations (initialise first)")?;
        let sys = &p.system;
        let n = self.n_spans;
        let tables = self.tables()?;
        let winds = Self::winds(p, self.clock.time);
        let aero: Vec<_> = (0..n).map(|j| winds.aero(tables[j], j)).collect();
        let dx = self.gather(&d.state).ok_or("no equations")?;
        let t = sys
            .tangent(&aero, &self.state, &dx)
            .map_err(|e| ModelError(format!("directional derivative: {}", e.0)))?;
        let span = (0..MAX_SPANS)
            .map(|j| {
                let mut out = [0.0; variables::SPAN_OUTPUTS];
                if j < n {
                    let ends = EndMotion {
                        displacement: [t.points[j][0], t.points[j + 1][0]],
                        velocity: [t.points[j][1], t.points[j + 1][1]],
                        acceleration: [t.points[j][2], t.points[j + 1][2]],
                    };
                    let ds = sys.span_state(&dx, j);
                    for k in 0..STATIONS {
                        let v =
                            sys.spans[j].displacement_at(&ends, ds, &t.twists[j], p.stations[j][k]);
                        out[3 * k..3 * k + 3].copy_from_slice(&v);
                    }
                    let o = 3 * STATIONS;
                    out[o] = t.tension_increments[j];
                    out[o + 1] = t.tension_increments[j];
                    out[o + 2] = t.span_energies[j];
                    for e in 0..2 {
                        out[o + 3 + 3 * e..o + 6 + 3 * e].copy_from_slice(&t.end_forces[j][e]);
                    }
                }
                out
            })
            .collect();
        let support = (0..=MAX_SPANS)
            .map(|k| {
                let mut out = [0.0; variables::SUPPORT_OUTPUTS];
                if k <= n {
                    out[..3].copy_from_slice(&t.tower_forces[k]);
                    out[3] = t.string_tensions[k];
                }
                out
            })
            .collect();
        Ok(LineTangent {
            span,
            support,
            states: self.scatter(&dx),
            derivatives: self.scatter(&t.derivative),
            energy: t.energy,
        })
    }

    /// 1: the first layout.
    // Its wind field is a function of time: no output derivatives along (ẋ, u̇) alone.
    const EXPLICIT_TIME: bool = true;
    const STATE_VERSION: u32 = 1;

    fn save(&self, w: &mut ByteWriter) {
        for j in 0..MAX_SPANS {
            self.spans[j].table().write(w);
        }
        w.u32(self.state.len() as u32);
        for v in &self.state {
            w.f64(*v);
        }
    }

    fn restore(&mut self, r: &mut ByteReader) -> Result<(), ModelError> {
        for j in 0..MAX_SPANS {
            self.spans[j].table_mut().read(r)?;
        }
        let len = r.u32("state length")? as usize;
        let state: Vec<f64> = (0..len).map(|_| r.f64("state")).collect::<Result<_, _>>()?;
        if !self.clock.initialized {
            return Ok(());
        }
        if !state.iter().all(|v| v.is_finite()) {
            return Err("serialized state contains non-finite values".into());
        }
        let p = self.prepare()?;
        if state.len() != p.system.state_len() {
            return Err(format!(
                "serialized state has {} values, the line's parameters need {}",
                state.len(),
                p.system.state_len()
            )
            .into());
        }
        self.state = state;
        self.compute_outputs()
    }
}

#[cfg(test)]
mod tests;
