use super::variables::vr;
use super::*;

const G: f64 = 9.81;

/// A model with the given (value reference, value) pairs, initialised.
fn model(values: &[(u32, f64)]) -> SuspensionModel {
    let mut m = SuspensionModel::new(None);
    for &(r, v) in values {
        m.set_real(r, v).unwrap();
    }
    m.exit_initialization().unwrap();
    m
}

fn get(m: &SuspensionModel, r: u32) -> f64 {
    m.get_real(r).unwrap()
}

/// The defaults' string: l = 3 m, m_string = 60 kg, m_tip = 10 kg.
const L: f64 = 3.0;
const WEIGHT: f64 = 70.0 * G;

#[test]
fn still_air_equal_spans_hang_vertical_and_the_crossarm_carries_the_weights() {
    let (h, v) = (25_000.0, 4_000.0);
    let mut m = model(&[
        (vr::F_B_X, -h),
        (vr::F_B_Z, -v / 2.0),
        (vr::F_A_X, h),
        (vr::F_A_Z, -v / 2.0),
    ]);
    let mut t = 0.0;
    for _ in 0..100 {
        m.do_step(t, 0.1).unwrap();
        t += 0.1;
    }
    for r in [
        vr::PHI_X,
        vr::PHI_Y,
        vr::OMEGA_X,
        vr::OMEGA_Y,
        vr::X_B,
        vr::Y_B,
        vr::Z_B,
    ] {
        assert_eq!(get(&m, r), 0.0);
    }
    assert_eq!(get(&m, vr::F_X), 0.0);
    assert_eq!(get(&m, vr::F_Y), 0.0);
    assert_eq!(get(&m, vr::F_Z), -(v + WEIGHT));
    assert_eq!(get(&m, vr::TENSION), v + WEIGHT);
}

#[test]
fn unequal_tensions_swing_the_string_towards_the_higher_one_by_the_closed_form() {
    // Span k+1 pulls harder (H + ΔH towards +X): tan φ = ΔH / (W_s/2 + W_t + V).
    let (h, dh, v) = (25_000.0, 1_500.0, 4_000.0);
    let mut m = model(&[
        (vr::F_B_X, -h),
        (vr::F_B_Z, -v / 2.0),
        (vr::F_A_X, h + dh),
        (vr::F_A_Z, -v / 2.0),
        (vr::DAMPING, 4_000.0),
    ]);
    let phi = (dh / (G * (60.0 / 2.0 + 10.0) + v)).atan();
    let mut t = 0.0;
    for _ in 0..300 {
        m.do_step(t, 0.1).unwrap();
        t += 0.1;
    }
    assert!(
        (get(&m, vr::PHI_X) - phi).abs() < 1e-9 * phi,
        "{}",
        get(&m, vr::PHI_X)
    );
    assert!(phi > 0.2);
    assert_eq!(get(&m, vr::PHI_Y), 0.0);
    // The clamp moved towards span k+1 and up; both ports give it.
    let x = L * phi.sin();
    let z = L * (1.0 - phi.cos());
    for (rx, rz) in [(vr::X_B, vr::Z_B), (vr::X_A, vr::Z_A)] {
        assert!((get(&m, rx) - x).abs() < 1e-8 && (get(&m, rz) - z).abs() < 1e-8);
    }
    // At rest the crossarm carries the net span force and the string's weight.
    assert!((get(&m, vr::F_X) - dh).abs() < 1e-5);
    assert!((get(&m, vr::F_Z) + v + WEIGHT).abs() < 1e-5);
}

#[test]
fn a_small_free_swing_has_the_frequency_of_the_equivalent_pendulum() {
    // ω = √(g / l_eff), l_eff = I / S = (m_s/3 + m_t) l / (m_s/2 + m_t).
    let mut m = model(&[(vr::DAMPING, 0.0), (vr::PHI_Y0, 1e-3)]);
    let l_eff = (20.0 + 10.0) * L / (30.0 + 10.0);
    let w = (G / l_eff).sqrt();
    let h = 0.005;
    let (mut t, mut prev, mut crossings) = (0.0, get(&m, vr::PHI_Y), vec![]);
    while t < 40.0 {
        m.do_step(t, h).unwrap();
        t += h;
        let now = get(&m, vr::PHI_Y);
        if prev < 0.0 && now >= 0.0 {
            crossings.push(t - h + h * prev / (prev - now));
        }
        prev = now;
    }
    let n = crossings.len() - 1;
    let measured = std::f64::consts::TAU * n as f64 / (crossings[n] - crossings[0]);
    // With the pendulum's first amplitude correction ω (1 − θ0²/16), θ0 = 1e-3.
    let corrected = w * (1.0 - 1e-6 / 16.0);
    eprintln!(
        "free swing {measured} vs {w}: {:e}",
        measured / corrected - 1.0
    );
    assert!((measured - corrected).abs() < 1e-8 * w, "{measured} vs {w}");
    assert!(n > 10);
}

#[test]
fn in_motion_the_crossarm_force_balances_the_span_forces_the_weight_and_the_inertia() {
    // A crossarm accelerating steadily, the string swinging in both directions under
    // unequal span forces: R = F − M (a_O + g ẑ) − S ë with ë from the clamp's velocity
    // outputs (l ė = v_clamp − v_O), differentiated by five-point differences.
    let a = [0.5, -0.3, 0.2];
    let f_b = [-20_000.0, 300.0, -2_000.0];
    let f_a = [21_000.0, 500.0, -2_200.0];
    let mut values = vec![(vr::PHI_X0, 0.1), (vr::OMEGA_Y0, 0.4), (vr::DAMPING, 20.0)];
    for i in 0..3u32 {
        values.push((vr::F_B_X + i, f_b[i as usize]));
        values.push((vr::F_A_X + i, f_a[i as usize]));
        values.push((vr::AX + i, a[i as usize]));
    }
    let mut m = model(&values);
    let h = 1e-3;
    let (mass, first) = (70.0, 60.0 * L / 2.0 + 10.0 * L);
    let mut t = 0.0;
    let mut v_o = [0.0; 3];
    let mut rows = vec![];
    for _ in 0..2000 {
        // The crossarm velocity the acceleration gives, as the master would set it.
        for i in 0..3u32 {
            m.set_real(vr::VX + i, v_o[i as usize]).unwrap();
        }
        let e_dot: Vec<f64> = (0..3u32)
            .map(|i| (get(&m, vr::VX_B + i) - v_o[i as usize]) / L)
            .collect();
        let reaction: Vec<f64> = (0..3u32).map(|i| get(&m, vr::F_X + i)).collect();
        rows.push((e_dot, reaction));
        m.do_step(t, h).unwrap();
        t += h;
        for i in 0..3 {
            v_o[i] += a[i] * h;
        }
    }
    let mut worst = 0.0f64;
    for k in 2..rows.len() - 2 {
        for i in 0..3 {
            // Five-point stencil, O(h⁴).
            let e = |j: usize| rows[j].0[i];
            let e_dd = (-e(k + 2) + 8.0 * e(k + 1) - 8.0 * e(k - 1) + e(k - 2)) / (12.0 * h);
            let up = if i == 2 { G } else { 0.0 };
            let expected = f_a[i] + f_b[i] - mass * (a[i] + up) - first * e_dd;
            worst = worst.max((rows[k].1[i] - expected).abs());
        }
    }
    eprintln!("crossarm force balance in motion: {worst:e} N");
    assert!(worst < 1e-4, "off by {worst} N");
    assert!(get(&m, vr::PHI_Y).abs() > 0.05 && get(&m, vr::OMEGA_X).abs() > 0.0);
}

#[test]
fn bad_inputs_and_parameters_are_refused_naming_the_variable_and_the_state_is_kept() {
    let mut m = model(&[(vr::F_A_X, 1_000.0), (vr::F_A_Z, -3_000.0)]);
    m.do_step(0.0, 0.5).unwrap();
    let before = m.serialize();
    for (r, v, prefix) in [
        (vr::F_B_X, f64::NAN, "F_B_X = NaN"),
        (vr::AZ, f64::INFINITY, "az = inf"),
        (vr::DAMPING, -1.0, "c_swing = -1"),
    ] {
        let e = m.set_real(r, v).unwrap_err();
        assert!(e.0.starts_with(prefix), "{e}");
    }
    assert_eq!(m.serialize(), before, "a rejected value changes nothing");
    let mut n = SuspensionModel::new(None);
    for (r, v, prefix) in [
        (vr::LENGTH, 0.0, "l = 0"),
        (vr::PHI_Y0, 1.5, "phi_y0 = 1.5"),
        (vr::STRING_MASS, -3.0, "m_string = -3"),
    ] {
        let e = n.set_real(r, v).unwrap_err();
        assert!(e.0.starts_with(prefix), "{e}");
    }
    // No mass at all is refused at initialisation, naming the mass.
    n.set_real(vr::STRING_MASS, 0.0).unwrap();
    n.set_real(vr::TIP_MASS, 0.0).unwrap();
    let e = n.exit_initialization().unwrap_err();
    assert!(e.0.starts_with("m_string = 0"), "{e}");
}

#[test]
fn serialize_round_trip_continues_identically() {
    let mut m = model(&[(vr::F_A_X, 2_000.0), (vr::F_B_Y, 700.0), (vr::PHI_Y0, 0.2)]);
    m.do_step(0.0, 0.3).unwrap();
    let bytes = m.serialize();
    let mut n = SuspensionModel::new(None);
    n.deserialize(&bytes).unwrap();
    assert_eq!(n.serialize(), bytes);
    m.do_step(0.3, 0.2).unwrap();
    n.do_step(0.3, 0.2).unwrap();
    for r in [vr::PHI_X, vr::PHI_Y, vr::F_X, vr::TENSION, vr::Y_A] {
        assert_eq!(get(&m, r), get(&n, r));
    }
    let mut v0 = bytes.clone();
    v0[0..4].copy_from_slice(&0u32.to_le_bytes());
    assert!(n.deserialize(&v0).unwrap_err().0.contains("version"));
}

#[test]
fn a_step_that_would_swing_past_the_coordinate_limit_is_discarded_and_the_state_kept() {
    // ½ I ω² = 3375 J against g S (1 − cos 1.4) = 980 J: the swing would pass 1.4 rad.
    let mut m = model(&[(vr::OMEGA_Y0, 5.0), (vr::DAMPING, 0.0)]);
    let before = m.serialize();
    assert!(m.do_step(0.0, 1.0).is_err());
    assert_eq!(m.serialize(), before);
    assert_eq!(get(&m, vr::OMEGA_Y), 5.0);
    // A short step below the limit is fine.
    m.do_step(0.0, 0.05).unwrap();
    assert!(get(&m, vr::PHI_Y) > 0.2);
}

/// A model on the elastic crossarm (tower top M_c = 500 kg, f = 2, 2.5, 3 Hz) with the given
/// (value reference, value) pairs, initialised.
fn on_tower(values: &[(u32, f64)]) -> SuspensionModel {
    let mut m = SuspensionModel::new(None);
    m.set_integer(vr::CROSSARM, Crossarm::Elastic as i32)
        .unwrap();
    for (r, v) in [
        (vr::TOWER_F_X, 2.0),
        (vr::TOWER_F_Y, 2.5),
        (vr::TOWER_F_Z, 3.0),
    ] {
        m.set_real(r, v).unwrap();
    }
    for &(r, v) in values {
        m.set_real(r, v).unwrap();
    }
    m.exit_initialization().unwrap();
    m
}

const TOWER_MASS: f64 = 500.0;

/// The tower top's spring constant M_c (2π f)² along a direction of frequency f [N/m].
fn stiffness(f: f64) -> f64 {
    TOWER_MASS * (std::f64::consts::TAU * f).powi(2)
}

#[test]
fn on_the_elastic_crossarm_the_tower_top_deflects_by_its_spring_under_the_string_reaction() {
    // At rest the string's reaction R = (ΔH, 0, −(V + W)) loads the tower-top springs:
    // u = R / k per direction (the static deflection of a single-DOF oscillator, [Thomsen2003] ch. 1), and the
    // string hangs at the rigid-rod swing tan φ = ΔH / (W_s/2 + W_t + V).
    let (h, dh, v) = (25_000.0, 1_500.0, 4_000.0);
    let mut m = on_tower(&[
        (vr::F_B_X, -h),
        (vr::F_B_Z, -v / 2.0),
        (vr::F_A_X, h + dh),
        (vr::F_A_Z, -v / 2.0),
        (vr::DAMPING, 4_000.0),
        (vr::TOWER_ZETA_X, 0.3),
        (vr::TOWER_ZETA_Y, 0.3),
        (vr::TOWER_ZETA_Z, 0.3),
    ]);
    let mut t = 0.0;
    for _ in 0..600 {
        m.do_step(t, 0.1).unwrap();
        t += 0.1;
    }
    let x = dh / stiffness(2.0);
    let z = -(v + WEIGHT) / stiffness(3.0);
    assert!(
        (get(&m, vr::TOP_X) - x).abs() < 1e-9 * x,
        "{} vs {x}",
        get(&m, vr::TOP_X)
    );
    assert!(
        (get(&m, vr::TOP_Z) - z).abs() < 1e-9 * z.abs(),
        "{} vs {z}",
        get(&m, vr::TOP_Z)
    );
    assert!(get(&m, vr::TOP_Y).abs() < 1e-15);
    assert!(x > 1e-3 && z < -1e-3, "deflections worth testing: {x} {z}");
    let phi = (dh / (G * (60.0 / 2.0 + 10.0) + v)).atan();
    assert!((get(&m, vr::PHI_X) - phi).abs() < 1e-9 * phi);
    // The clamp is the tower top plus the string's tip offset; the crossarm carries R.
    let clamp_x = x + L * phi.sin();
    let clamp_z = z + L * (1.0 - phi.cos());
    assert!((get(&m, vr::X_A) - clamp_x).abs() < 1e-8 && (get(&m, vr::Z_B) - clamp_z).abs() < 1e-8);
    assert!((get(&m, vr::F_X) - dh).abs() < 1e-5);
    assert!((get(&m, vr::F_Z) + v + WEIGHT).abs() < 1e-5);
    // The crossarm inputs are not used on the elastic crossarm.
    m.set_real(vr::X, 0.5).unwrap();
    m.set_real(vr::AZ, 3.0).unwrap();
    assert!((get(&m, vr::X_A) - clamp_x).abs() < 1e-8);
}

#[test]
fn without_damping_string_and_tower_top_conserve_their_energy() {
    let f_b = [-20_000.0, 300.0, -2_000.0];
    let f_a = [20_500.0, 500.0, -2_200.0];
    let mut values = vec![
        (vr::PHI_X0, 0.1),
        (vr::OMEGA_Y0, 0.4),
        (vr::DAMPING, 0.0),
        (vr::TOWER_X0, 0.01),
        (vr::TOWER_VZ0, -0.02),
        (vr::REL_TOL, 1e-11),
    ];
    for r in [vr::TOWER_ZETA_X, vr::TOWER_ZETA_Y, vr::TOWER_ZETA_Z] {
        values.push((r, 0.0));
    }
    for i in 0..3u32 {
        values.push((vr::F_B_X + i, f_b[i as usize]));
        values.push((vr::F_A_X + i, f_a[i as usize]));
    }
    let mut m = on_tower(&values);
    let e0 = get(&m, vr::ENERGY);
    // The energy that sloshes between string and tower: the string's and the top's kinetic
    // energy at the start and the top's spring energy.
    let inertia = 60.0 * L * L / 3.0 + 10.0 * L * L;
    let scale = 0.5 * inertia * 0.4f64.powi(2)
        + 0.5 * stiffness(2.0) * 0.01f64.powi(2)
        + 0.5 * (TOWER_MASS + 70.0) * 0.02f64.powi(2);
    let (mut t, mut drift, mut moved) = (0.0, 0.0f64, 0.0f64);
    for _ in 0..200 {
        m.do_step(t, 0.1).unwrap();
        t += 0.1;
        drift = drift.max((get(&m, vr::ENERGY) - e0).abs());
        moved = moved.max((get(&m, vr::TOP_X) - 0.01).abs());
    }
    eprintln!(
        "energy drift on the elastic crossarm over 20 s: {:e} of the energy exchanged",
        drift / scale
    );
    assert!(drift < 1e-6 * scale, "{drift} J of {scale} J");
    assert!(moved > 1e-3, "the tower top moved: {moved}");
}

#[test]
fn on_a_prescribed_crossarm_the_tower_top_rests_and_the_energy_is_the_strings() {
    let mut m = model(&[(vr::PHI_X0, 0.2), (vr::DAMPING, 0.0), (vr::TOWER_X0, 0.3)]);
    let e0 = get(&m, vr::ENERGY);
    // ½ I ω² + g S e_z − l F·e at rest at φ_x = 0.2 with no span force: −g S cos 0.2.
    let first = 60.0 * L / 2.0 + 10.0 * L;
    assert!((e0 + G * first * 0.2f64.cos()).abs() < 1e-9 * e0.abs());
    let mut t = 0.0;
    for _ in 0..50 {
        m.do_step(t, 0.1).unwrap();
        t += 0.1;
    }
    assert_eq!(get(&m, vr::TOP_X), 0.3);
    assert_eq!(get(&m, vr::TOP_VX), 0.0);
    assert!(get(&m, vr::PHI_X) != 0.2);
    assert!((get(&m, vr::ENERGY) - e0).abs() < 1e-6 * e0.abs());
}
