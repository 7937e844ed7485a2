//! Quasi-steady aerodynamic loads, seed Eqs. (1), (2) and (11)–(13), in this crate's conventions
//! (README.md, "Conventions"):
//!
//! * the normal wind component U sin ϕ blows along e_w = (cos ψ, sin ψ), the axial one is U cos ϕ;
//! * the aerodynamic reference point sits at R_δ from the rotation centre, at angle δ
//!   counter-clockwise from the upstream direction −e_w; its velocity is (ẋ, ẏ) + θ̇ ẑ × r_δ;
//! * β = atan2(U_PR, U_p) is the angle of the in-plane relative air velocity from e_w, and the
//!   angle of attack is α = ψ + β − θ (the ice turns with the section);
//! * drag acts along the in-plane relative wind, lift 90° counter-clockwise from it, the moment
//!   counter-clockwise about the rotation centre.
//!
//! Two formulations of the loads' magnitude ([`LoadFormulation`]): the seed's (Eqs. 11–13,
//! ½ρU_R²D·C with U_R including the axial component), and Macdonald & Larose's, in which the drag
//! acts along the full relative velocity U_R, so that its cable-normal part is ½ρU_R U_NR D·C and
//! vanishes smoothly with the in-plane flow. The seed's loads keep a magnitude ½ρU_A²D·C as
//! U_NR → 0 while their direction ψ + β turns without limit: a discontinuous right-hand side,
//! refused by [`check_wind`] near ϕ = 0 and 180°.

use super::aero_table::{AeroTable, CoeffSample};
use super::params::{LoadFormulation, SectionParams};

impl LoadFormulation {
    /// The speed multiplying U_R in the dynamic pressure: U_R (seed) or U_NR.
    pub fn second_speed(self, flow: &RelativeFlow) -> f64 {
        match self {
            Self::Seed => flow.u_rel,
            Self::MacdonaldLarose => flow.u_normal,
        }
    }
}

/// The seed formulation's documented range: with wind (U > 0) it needs the cable-normal component
/// to be at least this fraction of the axial one at rest, |U sin ϕ| >= 0.1 |U cos ϕ| (ϕ within
/// [5.71°, 174.29°] modulo 180°). Closer to the cable axis the in-plane relative wind, whose
/// direction sets the seed's load direction, is dominated by the section's own motion.
pub const SEED_MIN_NORMAL_TO_AXIAL: f64 = 0.1;

/// Refuses a wind the formulation is ill-posed for (see [`SEED_MIN_NORMAL_TO_AXIAL`]); the error
/// names ϕ, the criterion and the option.
pub fn check_wind(formulation: LoadFormulation, wind: &Wind) -> Result<(), String> {
    let (s, c) = wind.phi.sin_cos();
    let ill_posed = formulation == LoadFormulation::Seed
        && wind.speed > 0.0
        && s.abs() < SEED_MIN_NORMAL_TO_AXIAL * c.abs();
    if ill_posed {
        let limit = SEED_MIN_NORMAL_TO_AXIAL.atan().to_degrees();
        Err(format!(
            "phi = {} ({:.4} deg) is invalid for load_formulation = 0 ([S000] Eqs. 11-12): with \
             U > 0 it needs |sin phi| >= {SEED_MIN_NORMAL_TO_AXIAL} |cos phi| (phi within \
             [{limit:.2}, {:.2}] deg modulo 180), since near the cable axis its load direction \
             jumps; set load_formulation = 1 ([Macdonald2006], [Macdonald2008a]) for such winds",
            wind.phi,
            wind.phi.to_degrees(),
            180.0 - limit
        ))
    } else {
        Ok(())
    }
}

/// The wind seen by the section.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Wind {
    /// Wind speed U [m/s].
    pub speed: f64,
    /// In-plane wind angle ψ, counter-clockwise from +x [rad].
    pub psi: f64,
    /// Cable–wind angle ϕ (90° = wind normal to the cable) [rad].
    pub phi: f64,
}

/// Relative flow at the reference point (seed Eqs. 1–2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RelativeFlow {
    /// Axial component U_A = U cos ϕ (Eq. 1).
    pub u_axial: f64,
    /// In-plane relative velocity along e_w, U_p.
    pub u_p: f64,
    /// In-plane relative velocity 90° counter-clockwise from e_w, U_PR.
    pub u_pr: f64,
    /// In-plane relative speed U_NR.
    pub u_normal: f64,
    /// Total relative speed U_R.
    pub u_rel: f64,
    /// β = atan2(U_PR, U_p) [rad].
    pub beta: f64,
}

/// The aerodynamic reference point (seed Eq. 2, Fig. 3): R_δ and δ, and, when they come from a
/// section geometry's leading edge (seed §4.2, Fig. 7), the derivatives of (R_δ cos δ, R_δ sin δ)
/// with respect to the geometric angle of attack ψ − θ.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReferencePoint {
    pub r_delta: f64,
    pub delta: f64,
    /// d(R_δ cos δ)/d(ψ − θ), d(R_δ sin δ)/d(ψ − θ): zero for the constant R_δ, δ.
    pub d_cos: f64,
    pub d_sin: f64,
}

impl ReferencePoint {
    /// The constant R_δ, δ of the parameters.
    pub fn fixed(p: &SectionParams) -> Self {
        Self {
            r_delta: p.r_delta,
            delta: p.delta,
            d_cos: 0.0,
            d_sin: 0.0,
        }
    }
}

/// The reference point at the geometric angle of attack ψ − θ: the table's leading edge when it
/// carries one (R_δ, δ explicit functions of ψ − θ, so the relative velocity stays explicit),
/// otherwise the parameters' constant R_δ, δ.
pub fn reference_point(p: &SectionParams, table: &AeroTable, alpha_geo: f64) -> ReferencePoint {
    match table.leading_edge() {
        None => ReferencePoint::fixed(p),
        Some(edge) => {
            let q = edge.at(alpha_geo);
            ReferencePoint {
                r_delta: q.r_delta(),
                delta: q.delta(),
                d_cos: q.da,
                d_sin: q.db,
            }
        }
    }
}

/// Loads and the flow quantities they were computed from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AeroLoads {
    pub flow: RelativeFlow,
    /// The reference point the relative flow was taken at.
    pub reference: ReferencePoint,
    /// Angle of attack α = ψ + β − θ [rad] (not wrapped).
    pub alpha: f64,
    /// Reynolds number Re_R = U_R D / ν.
    pub reynolds: f64,
    pub coeffs: CoeffSample,
    /// Generalised aerodynamic loads (F_x, F_y [N/m], M_θ [N·m/m]).
    pub load: [f64; 3],
}

/// Relative velocity at the parameters' reference point (seed Eqs. 1–2). `velocity` = (ẋ, ẏ, θ̇).
pub fn relative_flow(p: &SectionParams, wind: &Wind, velocity: [f64; 3]) -> RelativeFlow {
    relative_flow_at(&ReferencePoint::fixed(p), wind, velocity)
}

/// Relative velocity at the reference point `rp` (seed Eqs. 1–2).
pub fn relative_flow_at(rp: &ReferencePoint, wind: &Wind, velocity: [f64; 3]) -> RelativeFlow {
    relative_flow_in(
        &WindAngles::new(wind),
        wind.speed,
        rp,
        rp.delta.sin_cos(),
        velocity,
    )
}

/// The sines and cosines of the wind's angles ψ and ϕ, computed once for all the stations of a
/// span.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WindAngles {
    sin_psi: f64,
    cos_psi: f64,
    sin_phi: f64,
    cos_phi: f64,
}

impl WindAngles {
    pub fn new(wind: &Wind) -> Self {
        let (sin_psi, cos_psi) = wind.psi.sin_cos();
        Self {
            sin_psi,
            cos_psi,
            sin_phi: wind.phi.sin(),
            cos_phi: wind.phi.cos(),
        }
    }
}

/// The relative velocity's components (U_p, U_PR, U_A) at the reference point `rp` (with sin δ,
/// cos δ) for wind speed `speed` and the wind's angles (seed Eqs. 1–2).
#[inline]
fn relative_components(
    angles: &WindAngles,
    speed: f64,
    rp: &ReferencePoint,
    (sin_delta, cos_delta): (f64, f64),
    velocity: [f64; 3],
) -> [f64; 3] {
    let [vx, vy, omega] = velocity;
    let WindAngles {
        sin_psi,
        cos_psi,
        sin_phi,
        cos_phi,
    } = *angles;
    let u_normal_wind = speed * sin_phi;
    // r_δ = −R_δ (cos(ψ+δ), sin(ψ+δ)); θ̇ ẑ × r_δ projected on e_w gives R_δ θ̇ sin δ and on
    // e_⊥ = (−sin ψ, cos ψ) gives −R_δ θ̇ cos δ.
    let u_p = u_normal_wind - vx * cos_psi - vy * sin_psi - rp.r_delta * omega * sin_delta;
    let u_pr = vx * sin_psi - vy * cos_psi + rp.r_delta * omega * cos_delta;
    [u_p, u_pr, speed * cos_phi]
}

/// Relative velocity at the reference point `rp` (with sin δ, cos δ) for wind speed `speed` and
/// the wind's angles (seed Eqs. 1–2).
fn relative_flow_in(
    angles: &WindAngles,
    speed: f64,
    rp: &ReferencePoint,
    (sin_delta, cos_delta): (f64, f64),
    velocity: [f64; 3],
) -> RelativeFlow {
    let [u_p, u_pr, u_axial] =
        relative_components(angles, speed, rp, (sin_delta, cos_delta), velocity);
    let u_normal = u_p.hypot(u_pr);
    RelativeFlow {
        u_axial,
        u_p,
        u_pr,
        u_normal,
        u_rel: u_axial.hypot(u_normal),
        beta: u_pr.atan2(u_p),
    }
}

/// Quasi-steady drag, lift and moment (seed Eqs. 11–13, or Macdonald & Larose's magnitude as
/// `p.load_formulation` says) resolved on the section axes.
pub fn aero_loads(
    p: &SectionParams,
    table: &AeroTable,
    wind: &Wind,
    theta: f64,
    velocity: [f64; 3],
) -> AeroLoads {
    LoadContext::new(p, table, wind).loads(wind.speed, theta, velocity)
}

/// What the loads of many stations in one wind share (a span's Gauss points): the section, the
/// table, the wind's angles' sines and cosines and the parameters' fixed reference point with
/// its sin δ, cos δ. [`LoadContext::loads`] at one station is [`aero_loads`].
#[derive(Debug, Clone, Copy)]
pub struct LoadContext<'a> {
    p: &'a SectionParams,
    table: &'a AeroTable,
    wind: Wind,
    angles: WindAngles,
    fixed: ReferencePoint,
    fixed_angle: (f64, f64),
}

impl<'a> LoadContext<'a> {
    pub fn new(p: &'a SectionParams, table: &'a AeroTable, wind: &Wind) -> Self {
        let fixed = ReferencePoint::fixed(p);
        Self {
            p,
            table,
            wind: *wind,
            angles: WindAngles::new(wind),
            fixed,
            fixed_angle: fixed.delta.sin_cos(),
        }
    }

    /// The loads at a station with wind speed `speed` (the wind's, or the profile's there), twist
    /// `theta` and velocity (ẋ, ẏ, θ̇).
    #[inline]
    pub fn loads(&self, speed: f64, theta: f64, velocity: [f64; 3]) -> AeroLoads {
        let (p, table, wind) = (self.p, self.table, &self.wind);
        let (reference, angle) = match table.leading_edge() {
            None => (self.fixed, self.fixed_angle),
            Some(_) => {
                let r = reference_point(p, table, wind.psi - theta);
                (r, r.delta.sin_cos())
            }
        };
        let flow = relative_flow_in(&self.angles, speed, &reference, angle, velocity);
        let alpha = wind.psi + flow.beta - theta;
        let reynolds = flow.u_rel * p.diameter / p.kinematic_viscosity;
        let c = table.eval(alpha, reynolds, wind.phi);
        let q =
            0.5 * p.air_density * flow.u_rel * p.load_formulation.second_speed(&flow) * p.diameter;
        // In-plane relative wind direction ψ + β: drag along it, lift 90° counter-clockwise.
        let (s, co) = (wind.psi + flow.beta).sin_cos();
        AeroLoads {
            flow,
            reference,
            alpha,
            reynolds,
            coeffs: c,
            load: [
                q * (c.cd * co - c.cl * s),
                q * (c.cd * s + c.cl * co),
                q * p.diameter * c.cm,
            ],
        }
    }

    /// The load (F_x, F_y, M_θ) of [`LoadContext::loads`] alone, equal to it to rounding and
    /// cheaper (a span evaluates it at every Gauss point of every right-hand side): the direction
    /// ψ + β of the in-plane relative wind as (cos ψ U_p − sin ψ U_PR, sin ψ U_p + cos ψ U_PR)/U_NR
    /// instead of the sine and cosine of the angle, plain square roots for U_NR and U_R and the
    /// table's values alone ([`AeroTable::coefficients`]).
    /// A table with a leading edge, and U_NR = 0 (where only the angle convention
    /// atan2(0, 0) = 0 gives a direction), take [`LoadContext::loads`].
    #[inline]
    pub fn load(&self, speed: f64, theta: f64, velocity: [f64; 3]) -> [f64; 3] {
        let (p, wind) = (self.p, &self.wind);
        if self.table.leading_edge().is_some() {
            return self.loads(speed, theta, velocity).load;
        }
        let [u_p, u_pr, u_axial] =
            relative_components(&self.angles, speed, &self.fixed, self.fixed_angle, velocity);
        let u_normal2 = u_p * u_p + u_pr * u_pr;
        if u_normal2 == 0.0 {
            return self.loads(speed, theta, velocity).load;
        }
        let u_rel = (u_axial * u_axial + u_normal2).sqrt();
        let alpha = wind.psi + u_pr.atan2(u_p) - theta;
        let [cd, cl, cm] =
            self.table
                .coefficients(alpha, u_rel * p.diameter / p.kinematic_viscosity, wind.phi);
        // q / U_NR, with q = ½ ρ U_R (U_R or U_NR) D.
        let half_rho_d = 0.5 * p.air_density * p.diameter;
        let (q, scale) = match p.load_formulation {
            LoadFormulation::Seed => {
                let u_normal = u_normal2.sqrt();
                let q = half_rho_d * u_rel * u_rel;
                (q, q / u_normal)
            }
            LoadFormulation::MacdonaldLarose => {
                (half_rho_d * u_rel * u_normal2.sqrt(), half_rho_d * u_rel)
            }
        };
        let WindAngles {
            sin_psi, cos_psi, ..
        } = self.angles;
        // q times the unit vector along ψ + β and the one 90° counter-clockwise from it.
        let (co, s) = (
            scale * (cos_psi * u_p - sin_psi * u_pr),
            scale * (sin_psi * u_p + cos_psi * u_pr),
        );
        [cd * co - cl * s, cd * s + cl * co, q * p.diameter * cm]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::FRAC_PI_2;
    use std::path::Path;

    fn linear_table(cd: f64, cl0: f64, dcl: f64) -> AeroTable {
        // C_L = cl0 + dcl·sin α (slope dcl at α = 0), C_D constant, C_M = 0.1 sin α.
        let mut s = String::from("alpha_deg,CD,CL,CM\n");
        for i in 0..360 {
            let a = (i as f64).to_radians();
            s.push_str(&format!(
                "{i},{cd},{},{}\n",
                cl0 + dcl * a.sin(),
                0.1 * a.sin()
            ));
        }
        AeroTable::parse(&s, Path::new("linear.csv")).unwrap()
    }

    #[test]
    fn still_section_in_normal_wind_feels_pure_drag_along_the_wind() {
        let p = SectionParams::default();
        let t = linear_table(1.2, 0.0, -2.0);
        for psi_deg in [0.0, 30.0, 135.0, -60.0] {
            let psi = f64::to_radians(psi_deg);
            let w = Wind {
                speed: 10.0,
                psi,
                phi: FRAC_PI_2,
            };
            // θ = ψ keeps the angle of attack at 0, where C_L = 0.
            let l = aero_loads(&p, &t, &w, psi, [0.0; 3]);
            let q = 0.5 * p.air_density * 100.0 * p.diameter;
            assert!((l.alpha).abs() < 1e-12);
            assert!((l.load[0] - q * 1.2 * psi.cos()).abs() < 1e-9);
            assert!((l.load[1] - q * 1.2 * psi.sin()).abs() < 1e-9);
        }
    }

    #[test]
    fn station_load_equals_the_full_loads_to_rounding() {
        // LoadContext::load (the span's) against LoadContext::loads (= aero_loads), both
        // formulations, winds off the normal, moving and twisting sections.
        let t = linear_table(1.1, 0.2, -2.5);
        for formulation in [LoadFormulation::Seed, LoadFormulation::MacdonaldLarose] {
            let p = SectionParams {
                load_formulation: formulation,
                r_delta: 0.01,
                delta: 0.4,
                ..SectionParams::default()
            };
            for (psi, phi) in [(0.0, FRAC_PI_2), (0.7, 1.2), (-2.0, 2.0)] {
                let w = Wind {
                    speed: 12.0,
                    psi,
                    phi,
                };
                let context = LoadContext::new(&p, &t, &w);
                for k in 0..200 {
                    let x = k as f64 * 0.37;
                    let v = [3.0 * x.sin(), -4.0 * (1.3 * x).cos(), 2.0 * (0.7 * x).sin()];
                    let (speed, theta) = (12.0 * (1.0 + 0.2 * x.cos()), 0.5 * (0.9 * x).sin());
                    let full = context.loads(speed, theta, v);
                    let scale = 0.5 * p.air_density * full.flow.u_rel.powi(2) * p.diameter;
                    for (a, b) in context.load(speed, theta, v).iter().zip(full.load) {
                        assert!((a - b).abs() <= 1e-13 * scale, "{a} vs {b}");
                    }
                }
            }
        }
    }

    #[test]
    fn den_hartog_and_davenport_damping_by_finite_difference() {
        // ψ = 0, ϕ = 90°: −∂F_y/∂ẏ = ½ρUD(C_D + C_L'), −∂F_x/∂ẋ = ρUDC_D.
        let p = SectionParams::default();
        let (cd, dcl) = (1.1, -3.0);
        let t = linear_table(cd, 0.0, dcl);
        let w = Wind {
            speed: 12.0,
            psi: 0.0,
            phi: FRAC_PI_2,
        };
        let h = 1e-6;
        let f = |v: [f64; 3]| aero_loads(&p, &t, &w, 0.0, v).load;
        let cyy = -(f([0.0, h, 0.0])[1] - f([0.0, -h, 0.0])[1]) / (2.0 * h);
        let cxx = -(f([h, 0.0, 0.0])[0] - f([-h, 0.0, 0.0])[0]) / (2.0 * h);
        let rho_u_d = p.air_density * w.speed * p.diameter;
        assert!((cyy - 0.5 * rho_u_d * (cd + dcl)).abs() < 1e-6 * rho_u_d);
        assert!((cxx - rho_u_d * cd).abs() < 1e-6 * rho_u_d);
    }

    #[test]
    fn reference_point_rotation_changes_the_relative_flow_as_a_rigid_body() {
        // Upstream leading edge (δ = 0) of a section rotating counter-clockwise moves towards −y
        // in a wind along +x, so the air comes at it from below: U_PR = +R_δ θ̇.
        let p = SectionParams {
            r_delta: 0.02,
            delta: 0.0,
            ..Default::default()
        };
        let w = Wind {
            speed: 5.0,
            psi: 0.0,
            phi: FRAC_PI_2,
        };
        let f = relative_flow(&p, &w, [0.0, 0.0, 3.0]);
        assert!((f.u_pr - 0.06).abs() < 1e-15 && (f.u_p - 5.0).abs() < 1e-15);
        // Same as a translation of the point: vy = −R_δ θ̇.
        let g = relative_flow(&p, &w, [0.0, -0.06, 0.0]);
        assert!((f.u_pr - g.u_pr).abs() < 1e-15);
        // δ = 90°: the point is at −R_δ(cos 90°, sin 90°) = (0, −R_δ), moving along +x (downwind).
        let p90 = SectionParams {
            delta: FRAC_PI_2,
            ..p
        };
        let f = relative_flow(&p90, &w, [0.0, 0.0, 3.0]);
        assert!((f.u_p - (5.0 - 0.06)).abs() < 1e-12 && f.u_pr.abs() < 1e-12);
    }

    #[test]
    fn axial_component_and_reynolds_number() {
        let p = SectionParams::default();
        let t = linear_table(1.0, 0.0, 0.0);
        let w = Wind {
            speed: 10.0,
            psi: 0.0,
            phi: 60f64.to_radians(),
        };
        let l = aero_loads(&p, &t, &w, 0.0, [0.0; 3]);
        assert!((l.flow.u_axial - 5.0).abs() < 1e-12);
        assert!((l.flow.u_normal - 10.0 * 60f64.to_radians().sin()).abs() < 1e-12);
        assert!((l.flow.u_rel - 10.0).abs() < 1e-12);
        assert!((l.reynolds - 10.0 * p.diameter / p.kinematic_viscosity).abs() < 1e-6);
    }

    fn ml() -> SectionParams {
        SectionParams {
            load_formulation: LoadFormulation::MacdonaldLarose,
            r_delta: 0.02,
            delta: 0.4,
            ..Default::default()
        }
    }

    fn wind(speed: f64, psi: f64, phi: f64) -> Wind {
        Wind { speed, psi, phi }
    }

    /// Issue 13: the seed formulation is the old code's, bit for bit (its expression inline).
    #[test]
    fn seed_loads_are_unchanged_bit_for_bit() {
        let p = SectionParams::default();
        let t = linear_table(1.1, 0.2, -2.5);
        for (w, th, v) in [
            (wind(10.0, 0.3, 1.2), 0.1, [0.1, -0.2, 0.5]),
            (wind(25.0, -2.0, 0.4), -0.3, [0.0; 3]),
            (wind(3.0, 1.0, FRAC_PI_2), 0.0, [1.0, 1.0, -3.0]),
        ] {
            let l = aero_loads(&p, &t, &w, th, v);
            let f = relative_flow(&p, &w, v);
            let c = t.eval(
                w.psi + f.beta - th,
                f.u_rel * p.diameter / p.kinematic_viscosity,
                w.phi,
            );
            let q = 0.5 * p.air_density * f.u_rel * f.u_rel * p.diameter;
            let (s, co) = (w.psi + f.beta).sin_cos();
            let old = [
                q * (c.cd * co - c.cl * s),
                q * (c.cd * s + c.cl * co),
                q * p.diameter * c.cm,
            ];
            assert_eq!(l.load, old);
        }
    }

    /// Macdonald & Larose: the drag is ½ρD|U_R|C_D·U_R with the full 3D relative velocity; its
    /// in-plane part, computed here from the 3D vector, is the section's drag (C_L = C_M = 0).
    #[test]
    fn macdonald_larose_drag_is_along_the_full_relative_velocity() {
        let p = ml();
        let t = linear_table(1.3, 0.0, 0.0);
        for (w, v) in [
            (wind(12.0, 0.7, 0.5), [0.2, -0.4, 1.0]),
            (wind(8.0, -1.9, 2.6), [0.0; 3]),
        ] {
            let f = relative_flow(&p, &w, v);
            // Global in-plane components of the relative velocity (U_p along e_w, U_PR 90° on).
            let (sp, cp) = w.psi.sin_cos();
            let u3 = [
                f.u_p * cp - f.u_pr * sp,
                f.u_p * sp + f.u_pr * cp,
                f.u_axial,
            ];
            let speed = (u3[0] * u3[0] + u3[1] * u3[1] + u3[2] * u3[2]).sqrt();
            let drag = u3.map(|u| 0.5 * p.air_density * p.diameter * speed * 1.3 * u);
            let l = aero_loads(&p, &t, &w, 0.2, v);
            for (i, d) in drag.iter().take(2).enumerate() {
                assert!((l.load[i] - d).abs() < 1e-12 * speed * speed, "{i}");
            }
        }
    }

    #[test]
    fn macdonald_larose_equals_the_seed_for_wind_normal_to_the_cable() {
        let t = linear_table(1.1, 0.2, -2.5);
        let seed = SectionParams {
            load_formulation: LoadFormulation::Seed,
            ..ml()
        };
        let w = wind(14.0, 0.4, FRAC_PI_2);
        for v in [[0.0; 3], [0.5, -1.0, 2.0]] {
            let (a, b) = (
                aero_loads(&ml(), &t, &w, 0.1, v),
                aero_loads(&seed, &t, &w, 0.1, v),
            );
            for i in 0..3 {
                assert!((a.load[i] - b.load[i]).abs() < 1e-13 * b.load[i].abs().max(1.0));
            }
        }
    }

    /// Issue 13, defect 2: with the wind along the cable the Macdonald & Larose loads vanish
    /// continuously (bounded by ½ρD U_R U_NR max|C| D), where the seed's keep ½ρU²D·C_D with a
    /// direction that jumps.
    #[test]
    fn macdonald_larose_loads_vanish_smoothly_as_the_wind_turns_along_the_cable() {
        let p = ml();
        let t = linear_table(1.1, 0.4, -2.5);
        let bound =
            |l: &AeroLoads| 0.5 * p.air_density * p.diameter * l.flow.u_rel * l.flow.u_normal * 3.0;
        for phi in [0.0, 1e-6, 1e-3, std::f64::consts::PI] {
            let l = aero_loads(&p, &t, &wind(10.0, 0.0, phi), 0.0, [0.0; 3]);
            let norm = l.load[0].hypot(l.load[1]);
            assert!(
                norm <= bound(&l) && l.load[2].abs() <= bound(&l) * p.diameter,
                "{phi}"
            );
        }
        let at_rest = aero_loads(&p, &t, &wind(10.0, 0.0, 0.0), 0.0, [0.0; 3]);
        assert_eq!(at_rest.load, [0.0; 3]);
        // Continuity in the section's velocity through U_NR = 0 (the seed's jumps by 2 F).
        let (e, u) = (1e-9, wind(10.0, 0.0, 0.0));
        let plus = aero_loads(&p, &t, &u, 0.0, [e, 0.0, 0.0]).load;
        let minus = aero_loads(&p, &t, &u, 0.0, [-e, 0.0, 0.0]).load;
        assert!((plus[0] - minus[0]).abs() < 1e-8);
        let seed = SectionParams::default();
        let sp = aero_loads(&seed, &t, &u, 0.0, [e, 0.0, 0.0]).load;
        let sm = aero_loads(&seed, &t, &u, 0.0, [-e, 0.0, 0.0]).load;
        assert!(
            (sp[0] - sm[0]).abs() > 0.1,
            "the seed's loads jump: {sp:?} {sm:?}"
        );
    }

    /// Issue 13, defect 2: the seed formulation refuses winds near the cable axis, naming ϕ, the
    /// criterion and the option; Macdonald & Larose accept every ϕ.
    #[test]
    fn seed_formulation_refuses_the_ill_posed_phi_range() {
        for phi in [0.0, 1e-6, 3f64.to_radians(), std::f64::consts::PI, -0.05] {
            let e = check_wind(LoadFormulation::Seed, &wind(10.0, 0.0, phi)).unwrap_err();
            assert!(
                e.starts_with("phi = ") && e.contains("|sin phi| >= 0.1 |cos phi|"),
                "{e}"
            );
            assert!(e.contains("load_formulation = 1"), "{e}");
            check_wind(LoadFormulation::MacdonaldLarose, &wind(10.0, 0.0, phi)).unwrap();
        }
        for phi in [
            6f64.to_radians(),
            FRAC_PI_2,
            -FRAC_PI_2,
            174f64.to_radians(),
        ] {
            check_wind(LoadFormulation::Seed, &wind(10.0, 0.0, phi)).unwrap();
        }
        check_wind(LoadFormulation::Seed, &wind(0.0, 0.0, 0.0)).unwrap();
        assert_eq!(
            LoadFormulation::from_code(1),
            Some(LoadFormulation::MacdonaldLarose)
        );
        assert_eq!(LoadFormulation::from_code(2), None);
    }
}
