//! The iced-section model as an FMI model: parameters, inputs, outputs and `doStep` on top of the
//! physics core and the Dormand–Prince solver. No C types here; the glue is in [`crate::fmi2`].

pub mod variables;

use std::path::{Path, PathBuf};
use std::sync::Arc;

use crate::fmi2::bytes::{ByteReader, ByteWriter};
use crate::fmi2::clock::Clock;
use crate::fmi2::continuous::{not_a_known, CoSim, Continuous};
use crate::fmi2::data_file::DataFile;
use crate::fmi2::hold::FirstOrderHold;
use crate::fmi2::model::{check_finite, variable_name, ModelError, ModelInfo};
use crate::physics::dynamics::{evaluate_with_tangent, mechanical_energy_tangent};
use crate::physics::geometry::SectionGeometry;
use crate::physics::{
    check_wind, evaluate_with_support, mechanical_energy_with_support,
    state_derivative_with_support, support_reaction, AeroTable, LoadFormulation, SectionParams,
    State, Support, Tangent, Wind, STATE_LEN,
};
use crate::solver::check_rel_tol;
use variables::{
    vr, DEFAULT_MAX_STEPS, DEFAULT_PHI, DEFAULT_PSI, DEFAULT_REL_TOL, DEFAULT_TABLE_FILE, DEFAULT_U,
};

/// Outputs computed from the current state and inputs.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
struct Outputs {
    load: [f64; 3],
    alpha: f64,
    u_rel: f64,
    reynolds: f64,
    energy: f64,
    reaction: [f64; 3],
    /// R_δ, δ of the reference point in use.
    reference: [f64; 2],
    /// ṡ = (q̇, q̈), the `der(·)` variables.
    derivative: State,
}

/// The section FMU: the continuous-state [`Section`] with the Dormand–Prince co-simulation on it.
pub type SectionModel = CoSim<Section>;

/// The iced section as a continuous-state model (Model Exchange view): states (x, y, θ, ẋ, ẏ, θ̇),
/// inputs the wind and the support motion.
#[derive(Debug, Clone)]
pub struct Section {
    resources: Option<PathBuf>,
    params: SectionParams,
    initial: State,
    wind: Wind,
    /// Support displacement q_s held to first order with its velocity q̇_s over a step.
    support: FirstOrderHold<3>,
    table: CoefficientTable,
    geometry: FileParameter<SectionGeometry>,
    /// With a geometry: the table carrying its leading edge, and the parameters it determines.
    from_geometry: Option<(Arc<AeroTable>, SectionParams)>,
    clock: Clock,
    state: State,
    max_steps: i32,
    outputs: Outputs,
}

/// A file named by a String parameter and what was loaded for it (kept in the FMU state, so a
/// restored state does not depend on the file).
pub(crate) trait ParameterFile: Sized {
    /// The parameter's name.
    const PARAMETER: &'static str;
    /// The file in `resources/` used when the parameter is empty; `None`: empty means no file.
    const DEFAULT_FILE: Option<&'static str>;
    fn parse(text: &str, path: &Path) -> Result<Self, String>;
    /// What was loaded, for the event log.
    fn describe(&self) -> &'static str;
}

impl ParameterFile for AeroTable {
    const PARAMETER: &'static str = "coefficient_table";
    const DEFAULT_FILE: Option<&'static str> = Some(DEFAULT_TABLE_FILE);
    fn parse(text: &str, path: &Path) -> Result<Self, String> {
        AeroTable::parse(text, path).map_err(|e| e.to_string())
    }
    fn describe(&self) -> &'static str {
        match (self.has_reynolds_axis(), self.has_phi_axis()) {
            (false, false) => "coefficient table",
            (true, false) => "coefficient table (with Reynolds-number axis)",
            (false, true) => "coefficient table (with cable-wind-angle axis)",
            (true, true) => "coefficient table (with Reynolds-number and cable-wind-angle axes)",
        }
    }
}

impl ParameterFile for SectionGeometry {
    const PARAMETER: &'static str = "geometry_file";
    const DEFAULT_FILE: Option<&'static str> = None;
    fn parse(text: &str, path: &Path) -> Result<Self, String> {
        SectionGeometry::parse(text, path).map_err(|e| e.to_string())
    }
    fn describe(&self) -> &'static str {
        "section geometry"
    }
}

/// The String parameter naming a [`ParameterFile`] and the file loaded for it. Shared by every
/// model with quasi-steady loads (section, span).
#[derive(Debug, Clone)]
pub(crate) struct FileParameter<T> {
    pub param: String,
    loaded: Option<Arc<DataFile<T>>>,
}

impl<T> Default for FileParameter<T> {
    fn default() -> Self {
        Self {
            param: String::new(),
            loaded: None,
        }
    }
}

/// The `coefficient_table` parameter and its table.
pub(crate) type CoefficientTable = FileParameter<AeroTable>;

impl<T: ParameterFile> FileParameter<T> {
    /// (Re)loads the file if the parameter changed since the last load (an empty parameter
    /// without a default file unloads it); returns the event message of a load.
    pub fn ensure(&mut self, resources: Option<&Path>) -> Result<Option<String>, ModelError> {
        if matches!(&self.loaded, Some(t) if t.requested == self.param) {
            return Ok(None);
        }
        let default = match T::DEFAULT_FILE {
            Some(f) => f,
            None if self.param.is_empty() => {
                self.loaded = None;
                return Ok(None);
            }
            None => "",
        };
        let loaded = DataFile::load(T::PARAMETER, &self.param, resources, default, T::parse)?;
        let msg = format!(
            "{} loaded from '{}'",
            loaded.data.describe(),
            loaded.path.display()
        );
        self.loaded = Some(Arc::new(loaded));
        Ok(Some(msg))
    }

    /// The loaded content, if any.
    pub fn get(&self) -> Option<&T> {
        self.loaded.as_ref().map(|t| &t.data)
    }

    pub fn data(&self) -> Result<&T, ModelError> {
        self.get()
            .ok_or_else(|| ModelError(format!("{} not loaded", T::PARAMETER)))
    }

    pub fn is_loaded(&self) -> bool {
        self.loaded.is_some()
    }

    pub fn write(&self, w: &mut ByteWriter) {
        w.str(&self.param);
        w.bool(self.loaded.is_some());
        if let Some(t) = &self.loaded {
            t.write(w);
        }
    }

    pub fn read(r: &mut ByteReader) -> Result<Self, String> {
        let param = r.str(T::PARAMETER)?;
        let loaded = if r.bool("file present")? {
            Some(Arc::new(DataFile::read(r, T::parse)?))
        } else {
            None
        };
        Ok(Self { param, loaded })
    }
}

/// Wraps an angle to [−π, π).
fn wrap_angle(a: f64) -> f64 {
    (a + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI
}

/// The Integer parameter `load_formulation` (0 = seed, 1 = Macdonald & Larose).
pub(crate) fn parse_load_formulation(v: i32) -> Result<LoadFormulation, ModelError> {
    LoadFormulation::from_code(v).ok_or_else(|| {
        format!("load_formulation = {v} is invalid: must be 0 (seed) or 1 (Macdonald & Larose)")
            .into()
    })
}

/// Sets wind input `i` (0 = U, 1 = psi, 2 = phi) to `v` by the setters' rules: U finite and >= 0,
/// the angles finite, and once initialised a wind the load formulation accepts (before, that is
/// checked at initialisation, so that the order of the setters does not matter). Shared by every
/// model with quasi-steady loads (section, span).
pub(crate) fn set_wind_input(
    wind: &mut Wind,
    i: usize,
    v: f64,
    formulation: LoadFormulation,
    initialized: bool,
) -> Result<(), ModelError> {
    let mut new = *wind;
    match i {
        0 if !(v.is_finite() && v >= 0.0) => {
            return Err(format!(
                "U = {v} is invalid: wind speed must be finite and >= 0 (set psi for the direction)"
            )
            .into())
        }
        0 => new.speed = v,
        1 => new.psi = check_finite("psi", v)?,
        _ => new.phi = check_finite("phi", v)?,
    }
    if initialized {
        check_wind(formulation, &new)?;
    }
    *wind = new;
    Ok(())
}

impl Section {
    fn var_name(vr: u32) -> &'static str {
        variable_name(variables::VARIABLES, vr)
    }

    /// Parameters and the wind for the load formulation.
    fn validate(&self) -> Result<(), ModelError> {
        self.params
            .validate()
            .map_err(|e| ModelError(e.to_string()))?;
        Ok(check_wind(self.params.load_formulation, &self.wind)?)
    }

    /// Loads the table and the geometry if their parameters changed since the last load, and
    /// applies the geometry; returns the load events.
    fn ensure_files(&mut self) -> Result<Vec<String>, ModelError> {
        let res = self.resources.as_deref();
        let mut events: Vec<String> = self.table.ensure(res)?.into_iter().collect();
        events.extend(self.geometry.ensure(res)?);
        self.apply_geometry()?;
        Ok(events)
    }

    /// m, J, L_e, γ0, D from the geometry (a parameter set away from its start value that
    /// differs is a conflict naming both) and the table with its leading edge.
    fn apply_geometry(&mut self) -> Result<(), ModelError> {
        self.from_geometry = match self.geometry.get() {
            None => None,
            Some(g) => {
                let start = SectionParams::default();
                let p = &self.params;
                let explicit: Vec<(&str, f64)> = [
                    ("m", p.mass, start.mass),
                    ("J", p.inertia, start.inertia),
                    ("L_e", p.eccentricity, start.eccentricity),
                    ("gamma0", p.gamma0, start.gamma0),
                    ("D", p.diameter, start.diameter),
                    ("R_delta", p.r_delta, start.r_delta),
                    ("delta", p.delta, start.delta),
                ]
                .into_iter()
                .filter(|(_, v, s)| v != s)
                .map(|(n, v, _)| (n, v))
                .collect();
                let params = g.apply(p, &explicit).map_err(ModelError)?;
                let table = self.table.data()?.clone();
                let edge = Arc::new(g.leading_edge.clone());
                Some((Arc::new(table.with_leading_edge(edge)), params))
            }
        };
        Ok(())
    }

    /// The parameters the physics runs with (from the geometry when there is one).
    fn physical_params(&self) -> &SectionParams {
        self.from_geometry.as_ref().map_or(&self.params, |(_, p)| p)
    }

    /// The parameters and table the physics runs with.
    fn effective(&self) -> Result<(&SectionParams, &AeroTable), ModelError> {
        match &self.from_geometry {
            Some((t, p)) => Ok((p, t)),
            None => Ok((&self.params, self.table.data()?)),
        }
    }

    /// Support motion `dt` after the current time.
    fn support_after(&self, dt: f64) -> Support {
        Support {
            displacement: self.support.at(dt),
            velocity: self.support.rate,
        }
    }

    fn compute_outputs(&mut self) -> Result<(), ModelError> {
        let (params, table) = self.effective()?;
        let support = self.support_after(0.0);
        let e = evaluate_with_support(params, table, &self.wind, &support, &self.state)
            .ok_or_else(|| {
                ModelError("mass matrix is not positive definite: check m, J and L_e".into())
            })?;
        self.outputs = Outputs {
            load: e.aero.load,
            alpha: wrap_angle(e.aero.alpha),
            u_rel: e.aero.flow.u_rel,
            reynolds: e.aero.reynolds,
            energy: mechanical_energy_with_support(params, &self.state, &support),
            reaction: support_reaction(params, &self.state, &support),
            reference: [e.aero.reference.r_delta, e.aero.reference.delta],
            derivative: e.state_derivative(params, &self.state),
        };
        Ok(())
    }

    /// Setting a start value before initialisation also sets the current state.
    fn set_initial(&mut self, i: usize, v: f64) {
        self.initial[i] = v;
        if !self.clock.initialized {
            self.state[i] = v;
        }
    }

    pub(crate) fn serialize_params(w: &mut ByteWriter, p: &SectionParams) {
        w.f64(p.mass)
            .f64(p.inertia)
            .f64(p.diameter)
            .f64(p.air_density)
            .f64(p.kinematic_viscosity)
            .f64(p.eccentricity)
            .f64(p.gamma0)
            .f64(p.r_delta)
            .f64(p.delta);
        for i in 0..3 {
            w.f64(p.frequency[i])
                .f64(p.damping_ratio[i])
                .bool(p.locked[i]);
        }
        w.u32(p.load_formulation.code() as u32);
    }

    pub(crate) fn deserialize_params(r: &mut ByteReader) -> Result<SectionParams, String> {
        let mut p = SectionParams {
            mass: r.f64("m")?,
            inertia: r.f64("J")?,
            diameter: r.f64("D")?,
            air_density: r.f64("rho")?,
            kinematic_viscosity: r.f64("nu")?,
            eccentricity: r.f64("L_e")?,
            gamma0: r.f64("gamma0")?,
            r_delta: r.f64("R_delta")?,
            delta: r.f64("delta")?,
            ..SectionParams::default()
        };
        for i in 0..3 {
            p.frequency[i] = r.f64("frequency")?;
            p.damping_ratio[i] = r.f64("damping ratio")?;
            p.locked[i] = r.bool("lock")?;
        }
        let code = r.u32("load_formulation")?;
        p.load_formulation = i32::try_from(code)
            .map_err(|_| ModelError(format!("load_formulation = {code} is invalid")))
            .and_then(parse_load_formulation)
            .map_err(|e| format!("serialized state: {e}"))?;
        p.validate().map_err(|e| format!("serialized state: {e}"))?;
        Ok(p)
    }

    /// Model-state format version (bump on any layout change).
    const STATE_VERSION: u32 = 5;
}

impl Continuous for Section {
    fn info() -> &'static ModelInfo {
        &variables::INFO
    }

    fn new(resources: Option<PathBuf>) -> Self {
        let params = SectionParams::default();
        Self {
            resources,
            params,
            initial: [0.0; 6],
            wind: Wind {
                speed: DEFAULT_U,
                psi: DEFAULT_PSI,
                phi: DEFAULT_PHI,
            },
            support: FirstOrderHold::default(),
            table: CoefficientTable::default(),
            geometry: FileParameter::default(),
            from_geometry: None,
            clock: Clock::new(DEFAULT_REL_TOL),
            state: [0.0; 6],
            max_steps: DEFAULT_MAX_STEPS,
            outputs: Outputs::default(),
        }
    }

    fn get_real(&self, r: u32) -> Result<f64, ModelError> {
        let p = self.physical_params();
        let o = &self.outputs;
        Ok(match r {
            vr::U => self.wind.speed,
            vr::PSI => self.wind.psi,
            vr::PHI => self.wind.phi,
            vr::X_S..=vr::THETA_S => self.support.value[(r - vr::X_S) as usize],
            vr::VX_S..=vr::OMEGA_S => self.support.rate[(r - vr::VX_S) as usize],
            vr::X..=vr::OMEGA => self.state[(r - vr::X) as usize],
            vr::DER_X..=vr::DER_OMEGA => o.derivative[(r - vr::DER_X) as usize],
            vr::FX | vr::FY | vr::MZ => o.load[(r - vr::FX) as usize],
            vr::ALPHA => o.alpha,
            vr::U_REL => o.u_rel,
            vr::RE => o.reynolds,
            vr::ENERGY => o.energy,
            vr::R_X..=vr::R_THETA => o.reaction[(r - vr::R_X) as usize],
            vr::R_DELTA_NOW | vr::DELTA_NOW => o.reference[(r - vr::R_DELTA_NOW) as usize],
            vr::MASS => p.mass,
            vr::INERTIA => p.inertia,
            vr::DIAMETER => p.diameter,
            vr::RHO => p.air_density,
            vr::NU => p.kinematic_viscosity,
            vr::L_E => p.eccentricity,
            vr::GAMMA0 => p.gamma0,
            vr::R_DELTA => p.r_delta,
            vr::DELTA => p.delta,
            vr::F_X | vr::F_Y | vr::F_THETA => p.frequency[(r - vr::F_X) as usize],
            vr::ZETA_X | vr::ZETA_Y | vr::ZETA_THETA => p.damping_ratio[(r - vr::ZETA_X) as usize],
            vr::X0..=vr::OMEGA0 => self.initial[(r - vr::X0) as usize],
            vr::REL_TOL => self.clock.rel_tol,
            _ => {
                return Err(ModelError(format!(
                    "no Real variable with value reference {r}"
                )))
            }
        })
    }

    fn set_real(&mut self, r: u32, v: f64) -> Result<(), ModelError> {
        let name = Self::var_name(r);
        match r {
            vr::U..=vr::PHI => set_wind_input(
                &mut self.wind,
                (r - vr::U) as usize,
                v,
                self.params.load_formulation,
                self.clock.initialized,
            )?,
            vr::X_S..=vr::OMEGA_S => {
                let v = check_finite(name, v)?;
                match r {
                    vr::X_S..=vr::THETA_S => self.support.set_value((r - vr::X_S) as usize, v),
                    _ => self.support.set_rate((r - vr::VX_S) as usize, v),
                }
            }
            vr::X0..=vr::OMEGA0 => self.set_initial((r - vr::X0) as usize, check_finite(name, v)?),
            vr::REL_TOL => self.clock.rel_tol = check_rel_tol(v)?,
            _ => {
                let mut p = self.params;
                let slot = match r {
                    vr::MASS => &mut p.mass,
                    vr::INERTIA => &mut p.inertia,
                    vr::DIAMETER => &mut p.diameter,
                    vr::RHO => &mut p.air_density,
                    vr::NU => &mut p.kinematic_viscosity,
                    vr::L_E => &mut p.eccentricity,
                    vr::GAMMA0 => &mut p.gamma0,
                    vr::R_DELTA => &mut p.r_delta,
                    vr::DELTA => &mut p.delta,
                    vr::F_X | vr::F_Y | vr::F_THETA => &mut p.frequency[(r - vr::F_X) as usize],
                    vr::ZETA_X | vr::ZETA_Y | vr::ZETA_THETA => {
                        &mut p.damping_ratio[(r - vr::ZETA_X) as usize]
                    }
                    _ => return Err(format!("Real variable {r} ({name}) cannot be set").into()),
                };
                *slot = v;
                p.validate().map_err(|e| ModelError(e.to_string()))?;
                self.params = p;
            }
        }
        Ok(())
    }

    fn get_integer(&self, r: u32) -> Result<i32, ModelError> {
        match r {
            vr::MAX_STEPS => Ok(self.max_steps),
            vr::LOAD_FORMULATION => Ok(self.params.load_formulation.code()),
            _ => Err(format!("no Integer variable with value reference {r}").into()),
        }
    }

    fn set_integer(&mut self, r: u32, v: i32) -> Result<(), ModelError> {
        match r {
            vr::MAX_STEPS if v >= 1 => {
                self.max_steps = v;
                Ok(())
            }
            vr::MAX_STEPS => Err(format!("max_steps = {v} is invalid: must be >= 1").into()),
            vr::LOAD_FORMULATION => {
                self.params.load_formulation = parse_load_formulation(v)?;
                Ok(())
            }
            _ => Err(format!("no Integer variable with value reference {r}").into()),
        }
    }

    fn get_boolean(&self, r: u32) -> Result<bool, ModelError> {
        match r {
            vr::LOCK_X..=vr::LOCK_THETA => Ok(self.params.locked[(r - vr::LOCK_X) as usize]),
            _ => Err(format!("no Boolean variable with value reference {r}").into()),
        }
    }

    fn set_boolean(&mut self, r: u32, v: bool) -> Result<(), ModelError> {
        match r {
            vr::LOCK_X..=vr::LOCK_THETA => {
                self.params.locked[(r - vr::LOCK_X) as usize] = v;
                Ok(())
            }
            _ => Err(format!("no Boolean variable with value reference {r}").into()),
        }
    }

    fn get_string(&self, r: u32) -> Result<String, ModelError> {
        match r {
            vr::TABLE => Ok(self.table.param.clone()),
            vr::GEOMETRY => Ok(self.geometry.param.clone()),
            _ => Err(format!("no String variable with value reference {r}").into()),
        }
    }

    fn set_string(&mut self, r: u32, v: &str) -> Result<(), ModelError> {
        match r {
            vr::TABLE => {
                self.table.param = v.to_owned();
                Ok(())
            }
            vr::GEOMETRY => {
                self.geometry.param = v.to_owned();
                Ok(())
            }
            _ => Err(format!("no String variable with value reference {r}").into()),
        }
    }

    fn setup_experiment(&mut self, tolerance: Option<f64>, start_time: f64) {
        self.clock.setup(tolerance, start_time);
    }

    fn update_outputs(&mut self) -> Result<(), ModelError> {
        if !self.clock.initialized {
            self.validate()?;
            self.ensure_files()?;
        }
        self.compute_outputs()
    }

    fn exit_initialization(&mut self) -> Result<Vec<String>, ModelError> {
        self.validate()?;
        let mut events = self.ensure_files()?;
        self.state = self.initial;
        for (i, name) in ["vx0", "vy0", "omega0"].iter().enumerate() {
            if self.params.locked[i] && self.state[3 + i] != 0.0 {
                events.push(format!(
                    "{name} = {} ignored: that DOF is locked",
                    self.state[3 + i]
                ));
                self.state[3 + i] = 0.0;
            }
        }
        self.clock.time = self.clock.start_time;
        self.clock.initialized = true;
        self.compute_outputs()?;
        events.push(self.clock.describe());
        Ok(events)
    }

    fn time(&self) -> f64 {
        self.clock.time
    }

    fn states(&self) -> Vec<f64> {
        self.state.to_vec()
    }

    /// D for displacements, 1 rad for the rotation, and those per the highest natural angular
    /// frequency for the velocities (the tolerance scale of state version 4).
    fn nominals(&self) -> Vec<f64> {
        let p = self.physical_params();
        let w = p.omega().into_iter().fold(0.0, f64::max);
        let d = p.diameter;
        vec![d, d, 1.0, d * w, d * w, w]
    }

    /// 10⁻³ · rtol · nominal, rounded as before the Model Exchange view (bit for bit).
    fn absolute_tolerances(&self) -> Vec<f64> {
        let a = 1e-3 * self.clock.rtol();
        let p = self.physical_params();
        let w = p.omega().into_iter().fold(0.0, f64::max);
        let d = p.diameter;
        vec![a * d, a * d, a, a * d * w, a * d * w, a * w]
    }

    fn rtol(&self) -> f64 {
        self.clock.rtol()
    }

    fn max_steps(&self) -> usize {
        self.max_steps as usize
    }

    /// Over a communication step the support moves with its first-order hold, the wind is held.
    fn derivatives_at(&self, t: f64, x: &[f64]) -> Option<Vec<f64>> {
        let (p, table) = self.effective().ok()?;
        let state: State = x.try_into().ok()?;
        let support = self.support_after(t - self.clock.time);
        state_derivative_with_support(p, table, &self.wind, &support, &state).map(|d| d.to_vec())
    }

    fn set_point(&mut self, t: f64, x: &[f64], advance_inputs: bool) {
        if advance_inputs {
            self.support.advance(t - self.clock.time);
        }
        self.clock.time = t;
        self.state.copy_from_slice(x);
    }

    /// Knowns: the six states, the wind (U, psi, phi) and the support motion; unknowns: every
    /// output and der(·), from the exact tangent of the equations ([`evaluate_with_tangent`]).
    fn directional_derivative(&self, seeds: &[(u32, f64)]) -> Result<Vec<(u32, f64)>, ModelError> {
        let mut d = Tangent::default();
        for &(known, seed) in seeds {
            let slot = match known {
                vr::X..=vr::OMEGA => &mut d.state[(known - vr::X) as usize],
                vr::U..=vr::PHI => &mut d.wind[(known - vr::U) as usize],
                vr::X_S..=vr::THETA_S => &mut d.support.displacement[(known - vr::X_S) as usize],
                vr::VX_S..=vr::OMEGA_S => &mut d.support.velocity[(known - vr::VX_S) as usize],
                _ => return Err(not_a_known(&variables::INFO, known)),
            };
            *slot += seed;
        }
        let (p, table) = self.effective()?;
        let support = self.support_after(0.0);
        let (_, t) = evaluate_with_tangent(p, table, &self.wind, &support, &self.state, &d)?;
        let reaction = support_reaction(p, &d.state, &d.support);
        let d_alpha = d.wind[1] + t.beta - d.state[2];
        let per_state =
            |first: u32, v: State| (0..STATE_LEN).map(move |i| (first + i as u32, v[i]));
        Ok(per_state(vr::X, d.state)
            .chain(per_state(vr::DER_X, t.state_derivative))
            .chain((0..3).map(|i| (vr::FX + i as u32, t.load[i])))
            .chain([
                (vr::ALPHA, d_alpha),
                (vr::U_REL, t.u_rel),
                (vr::RE, t.u_rel * p.diameter / p.kinematic_viscosity),
                (
                    vr::ENERGY,
                    mechanical_energy_tangent(p, &self.state, &support, &d),
                ),
            ])
            .chain((0..3).map(|i| (vr::R_X + i as u32, reaction[i])))
            .chain([
                (vr::R_DELTA_NOW, t.reference[0]),
                (vr::DELTA_NOW, t.reference[1]),
            ])
            .collect())
    }

    fn serialize(&self) -> Vec<u8> {
        let mut w = ByteWriter::default();
        w.u32(Self::STATE_VERSION);
        Self::serialize_params(&mut w, &self.params);
        for v in self.initial {
            w.f64(v);
        }
        w.f64(self.wind.speed).f64(self.wind.psi).f64(self.wind.phi);
        self.support.write(&mut w);
        self.table.write(&mut w);
        self.geometry.write(&mut w);
        w.u32(self.max_steps as u32);
        for v in self.state {
            w.f64(v);
        }
        self.clock.write(&mut w);
        w.bytes
    }

    fn deserialize(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        let mut r = ByteReader::new(bytes);
        r.expect_version("model state version", Self::STATE_VERSION)?;
        let mut m = self.clone();
        m.params = Self::deserialize_params(&mut r)?;
        for v in m.initial.iter_mut() {
            *v = r.f64("initial state")?;
        }
        m.wind = Wind {
            speed: r.f64("U")?,
            psi: r.f64("psi")?,
            phi: r.f64("phi")?,
        };
        m.support = FirstOrderHold::read(&mut r, "support motion")?;
        m.table = CoefficientTable::read(&mut r)?;
        m.geometry = FileParameter::read(&mut r)?;
        m.max_steps = i32::try_from(r.u32("max_steps")?).map_err(|_| "max_steps out of range")?;
        for v in m.state.iter_mut() {
            *v = r.f64("state")?;
        }
        m.clock = Clock::read(&mut r)?;
        r.finish()?;
        if m.clock.initialized && !m.table.is_loaded() {
            return Err("serialized state of an initialised model has no coefficient table".into());
        }
        if m.state.iter().chain(&m.initial).any(|v| !v.is_finite()) {
            return Err("serialized state contains non-finite values".into());
        }
        if m.table.is_loaded() {
            m.apply_geometry()?;
        } else {
            m.from_geometry = None;
        }
        // Before initialisation the parameters may still be ones initialisation refuses: the
        // state is restored as it was taken (its outputs are recomputed when next read).
        if m.table.is_loaded() {
            if let Err(e) = m.compute_outputs() {
                if m.clock.initialized {
                    return Err(e);
                }
            }
        }
        *self = m;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi2::model::Model;
    use crate::fmi2::state_tests::{
        assert_corrupt_state_is_rejected, assert_round_trip_continues_identically,
    };
    use crate::physics::Wind;

    fn resources() -> PathBuf {
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("fmu/resources")
    }

    fn initialised() -> SectionModel {
        let mut m = SectionModel::new(Some(resources()));
        m.set_real(vr::Y0, 0.01).unwrap();
        m.set_real(vr::PSI, 0.6).unwrap();
        m.exit_initialization().unwrap();
        m
    }

    #[test]
    fn serialize_round_trip_restores_everything_and_continues_identically() {
        let mut a = initialised();
        a.do_step(0.0, 0.37).unwrap();
        assert_round_trip_continues_identically(a, 0.37, 1.0);
    }

    #[test]
    fn corrupt_state_is_rejected_and_model_unchanged() {
        let mut b = initialised();
        b.set_real(vr::U, 3.0).unwrap();
        assert_corrupt_state_is_rejected(&initialised(), b, 8);
    }

    #[test]
    fn invalid_values_are_rejected_with_the_variable_name() {
        let mut m = SectionModel::new(Some(resources()));
        let e = m.set_real(vr::MASS, -1.0).unwrap_err();
        assert!(e.0.starts_with("m = -1"), "{e}");
        assert_eq!(m.get_real(vr::MASS).unwrap(), 1.8);
        let e = m.set_real(vr::U, f64::NAN).unwrap_err();
        assert!(e.0.starts_with("U = NaN"), "{e}");
        let e = m.set_real(vr::ZETA_Y, f64::INFINITY).unwrap_err();
        assert!(e.0.contains("zeta_y"), "{e}");
        assert!(m.set_real(9999, 1.0).is_err());
    }

    fn with_geometry(file: &str) -> SectionModel {
        let mut m = SectionModel::new(Some(resources()));
        m.set_string(vr::GEOMETRY, file).unwrap();
        m.set_real(vr::PSI, 0.6).unwrap();
        m.set_real(vr::U, 12.0).unwrap();
        m.set_real(vr::OMEGA0, 2.0).unwrap();
        m
    }

    #[test]
    fn geometry_file_gives_the_mass_properties_and_the_leading_edge() {
        let mut m = with_geometry("crescent_illustrative.toml");
        m.exit_initialization().unwrap();
        let g =
            SectionGeometry::from_file(&resources().join("crescent_illustrative.toml")).unwrap();
        assert_eq!(m.get_real(vr::MASS).unwrap(), g.mass);
        assert_eq!(m.get_real(vr::INERTIA).unwrap(), g.inertia);
        assert_eq!(m.get_real(vr::L_E).unwrap(), g.eccentricity);
        assert_eq!(m.get_real(vr::GAMMA0).unwrap(), g.gamma0);
        assert_eq!(
            m.get_string(vr::GEOMETRY).unwrap(),
            "crescent_illustrative.toml"
        );
        // The loads are those at the leading edge R_δ(ψ − θ), δ(ψ − θ), not at the constant R_δ.
        let table = AeroTable::from_file(&resources().join(DEFAULT_TABLE_FILE)).unwrap();
        let edged = table
            .clone()
            .with_leading_edge(Arc::new(g.leading_edge.clone()));
        let p = g.apply(&SectionParams::default(), &[]).unwrap();
        let w = Wind {
            speed: 12.0,
            psi: 0.6,
            phi: DEFAULT_PHI,
        };
        let at_edge = crate::physics::aero_loads(&p, &edged, &w, 0.0, [0.0, 0.0, 2.0]);
        let fixed = crate::physics::aero_loads(&p, &table, &w, 0.0, [0.0, 0.0, 2.0]);
        assert_eq!(m.get_real(vr::FY).unwrap(), at_edge.load[1]);
        let edge = g.leading_edge.at(0.6);
        assert_eq!(m.get_real(vr::R_DELTA_NOW).unwrap(), edge.r_delta());
        assert_eq!(m.get_real(vr::DELTA_NOW).unwrap(), edge.delta());
        assert_ne!(at_edge.load[1], fixed.load[1]);
        m.do_step(0.0, 0.1).unwrap();
        assert!(m.get_real(vr::THETA).unwrap().is_finite());
        // The state carries the geometry: a round trip continues identically.
        assert_round_trip_continues_identically(m, 0.1, 0.5);
    }

    #[test]
    fn explicit_values_that_conflict_with_the_geometry_name_both() {
        let mut m = with_geometry("crescent_illustrative.toml");
        m.set_real(vr::MASS, 2.5).unwrap();
        let e = m.exit_initialization().unwrap_err();
        assert!(
            e.0.starts_with("m = 2.5 conflicts with geometry_file"),
            "{e}"
        );
        assert!(
            e.0.contains("crescent_illustrative.toml") && e.0.contains("from it"),
            "{e}"
        );
        let mut m = with_geometry("crescent_illustrative.toml");
        m.set_real(vr::R_DELTA, 0.03).unwrap();
        let e = m.exit_initialization().unwrap_err();
        assert!(
            e.0.contains("R_delta = 0.03 conflicts") && e.0.contains("leading edge"),
            "{e}"
        );
        // A parameter left at its start value is not explicit.
        let mut m = with_geometry("crescent_illustrative.toml");
        m.set_real(vr::MASS, SectionParams::default().mass).unwrap();
        assert!(m.exit_initialization().is_ok());
    }

    #[test]
    fn bad_geometry_files_name_the_parameter_file_and_field() {
        let dir = std::env::temp_dir().join(format!("icedsection-geom-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        for (name, text, field) in [
            ("neg.toml", "[conductor]\ndiameter = 0.03\nmass_per_length = 1\n[ice]\nshape = \"ring\"\ndensity = -1\nthickness = 0.01\n", "ice.density = -1"),
            ("shape.toml", "[conductor]\ndiameter = 0.03\nmass_per_length = 1\n[ice]\nshape = \"star\"\ndensity = 900\n", "unknown variant `star`"),
        ] {
            let path = dir.join(name);
            std::fs::write(&path, text).unwrap();
            let mut m = with_geometry(&format!("file://{}", path.display()));
            let e = m.exit_initialization().unwrap_err();
            assert!(e.0.contains(&path.display().to_string()) && e.0.contains(field), "{e}");
        }
        let mut m = with_geometry("/nonexistent/section.toml");
        let e = m.exit_initialization().unwrap_err();
        assert!(
            e.0.contains("geometry_file") || e.0.contains("/nonexistent/section.toml"),
            "{e}"
        );
    }

    #[test]
    fn a_phi_axis_is_interpolated_at_the_instantaneous_phi_input() {
        let dir = std::env::temp_dir().join(format!("icedsection-phi-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("phi.csv");
        let mut text = String::from("phi_deg,alpha_deg,CD,CL,CM\n");
        for (phi, cd) in [(30.0, 0.6), (90.0, 1.2)] {
            for i in 0..8 {
                text.push_str(&format!("{phi},{},{cd},0,0\n", 45 * i));
            }
        }
        std::fs::write(&path, text).unwrap();
        let table = AeroTable::from_file(&path).unwrap();
        let mut m = SectionModel::new(Some(resources()));
        m.set_string(vr::TABLE, &path.display().to_string())
            .unwrap();
        m.exit_initialization().unwrap();
        let p = SectionParams::default();
        for phi_deg in [90.0, 60.0, 30.0] {
            let phi = f64::to_radians(phi_deg);
            m.set_real(vr::PHI, phi).unwrap();
            m.do_step(m.time(), 1e-3).unwrap();
            let s = m.inner().state;
            let w = Wind {
                speed: DEFAULT_U,
                psi: DEFAULT_PSI,
                phi,
            };
            let l = crate::physics::aero_loads(&p, &table, &w, s[2], [s[3], s[4], s[5]]);
            assert_eq!(m.get_real(vr::FX).unwrap(), l.load[0], "phi {phi_deg}");
            // C_D = 0.6 + 0.6 (ϕ − 30°)/60° between the blocks.
            let expected = 0.6 + 0.6 * (phi_deg - 30.0) / 60.0;
            assert!((l.coeffs.cd - expected).abs() < 1e-12);
        }
    }

    #[test]
    fn missing_or_malformed_table_names_the_file() {
        let mut m = SectionModel::new(Some(resources()));
        m.set_string(vr::TABLE, "/nonexistent/coeffs.csv").unwrap();
        let e = m.exit_initialization().unwrap_err();
        assert!(e.0.contains("/nonexistent/coeffs.csv"), "{e}");
        let dir = std::env::temp_dir().join(format!("icedsection-test-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let bad = dir.join("bad.csv");
        std::fs::write(&bad, "alpha_deg,CD,CL,CM\n0,1,0,0\n90,1,oops,0\n").unwrap();
        m.set_string(vr::TABLE, &format!("file://{}", bad.display()))
            .unwrap();
        let e = m.exit_initialization().unwrap_err();
        assert!(e.0.contains(&format!("{}:3:", bad.display())), "{e}");
    }

    /// Issue 13, defect 2: ϕ = 0, 1e-6 and π with the seed formulation are refused at
    /// initialisation (naming ϕ, the criterion, the option) and while stepping; with the
    /// Macdonald & Larose option they run, and at rest with the wind along the cable the loads
    /// vanish (the old code: F_x = 2.02 N/m, then fmi2Discard after 1e5 internal steps).
    #[test]
    fn wind_along_the_cable_is_refused_by_the_seed_and_runs_with_macdonald_larose() {
        for phi in [0.0, 1e-6, std::f64::consts::PI] {
            let mut m = SectionModel::new(Some(resources()));
            m.set_real(vr::PHI, phi).unwrap();
            let e = m.exit_initialization().unwrap_err();
            assert!(
                e.0.starts_with("phi = ") && e.0.contains("load_formulation = 1"),
                "{e}"
            );
            m.set_integer(vr::LOAD_FORMULATION, 1).unwrap();
            m.exit_initialization().unwrap();
            for i in 0..3 {
                assert!(m.get_real(vr::FX + i).unwrap().abs() < 1e-3, "phi {phi}");
            }
            let mut t = 0.0;
            for _ in 0..100 {
                m.do_step(t, 0.01).unwrap();
                t += 0.01;
            }
            assert!(m.get_real(vr::FX).unwrap().abs() < 1e-3);
        }
        let mut m = initialised();
        let e = m.set_real(vr::PHI, 0.0).unwrap_err();
        assert!(e.0.contains("|sin phi| >= 0.1 |cos phi|"), "{e}");
        assert_eq!(m.get_real(vr::PHI).unwrap(), DEFAULT_PHI);
        assert!(m.set_integer(vr::LOAD_FORMULATION, 2).is_err());
    }

    /// With the wind normal to the cable both formulations give the same motion.
    #[test]
    fn formulations_agree_for_wind_normal_to_the_cable() {
        let mut a = initialised();
        let mut b = SectionModel::new(Some(resources()));
        b.set_real(vr::Y0, 0.01).unwrap();
        b.set_real(vr::PSI, 0.6).unwrap();
        b.set_integer(vr::LOAD_FORMULATION, 1).unwrap();
        b.exit_initialization().unwrap();
        a.do_step(0.0, 0.5).unwrap();
        b.do_step(0.0, 0.5).unwrap();
        for r in vr::X..=vr::MZ {
            let (x, y) = (a.get_real(r).unwrap(), b.get_real(r).unwrap());
            assert!(
                (x - y).abs() <= 1e-9 * x.abs().max(1e-6),
                "vr {r}: {x} vs {y}"
            );
        }
    }
}
