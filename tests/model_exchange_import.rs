//! Loads the packaged SupportTower.fmu through the rust-fmi importer's FMI 2.0 Model Exchange
//! interface, as a third-party ME master would, and integrates it with its own classical RK4
//! against the closed-form free decay. Build the FMU first (`make fmu`); the path can be
//! overridden with SUPPORTTOWER_FMU.

use std::f64::consts::TAU;

mod common;

use fmi::fmi2::instance::{Common, ModelExchange};
use fmi::EventFlags;

const X: u32 = 10;
const DER_VX: u32 = 22;
const X0: u32 = 110;

#[test]
fn rust_fmi_model_exchange_integrates_the_free_decay() {
    let imp = common::fmu::import("SUPPORTTOWER_FMU", "SupportTower.fmu");
    let mut inst = imp
        .instantiate_me("tower", false, true)
        .expect("instantiate_me");
    Common::setup_experiment(&mut inst, None, 0.0, None).unwrap();
    inst.set_real(&[X0], &[0.01]).unwrap();
    Common::enter_initialization_mode(&mut inst).unwrap();
    Common::exit_initialization_mode(&mut inst).unwrap();
    let mut flags = EventFlags::default();
    inst.new_discrete_states(&mut flags).unwrap();
    assert!(!flags.discrete_states_need_update && !flags.terminate_simulation);
    inst.enter_continuous_time_mode().unwrap();

    let mut x = [0.0; 6];
    inst.get_continuous_states(&mut x).unwrap();
    assert_eq!(x, [0.01, 0.0, 0.0, 0.0, 0.0, 0.0]);
    let f = |inst: &mut fmi::fmi2::instance::InstanceME, t: f64, x: &[f64; 6]| {
        inst.set_time(t).unwrap();
        inst.set_continuous_states(x).unwrap();
        let mut dx = [0.0; 6];
        inst.get_derivatives(&mut dx).unwrap();
        dx
    };
    let (h, steps) = (1e-3, 2000);
    let mut t = 0.0;
    for _ in 0..steps {
        let axpy = |a: &[f64; 6], k: &[f64; 6], s: f64| std::array::from_fn(|i| a[i] + s * k[i]);
        let k1 = f(&mut inst, t, &x);
        let k2 = f(&mut inst, t + h / 2.0, &axpy(&x, &k1, h / 2.0));
        let k3 = f(&mut inst, t + h / 2.0, &axpy(&x, &k2, h / 2.0));
        let k4 = f(&mut inst, t + h, &axpy(&x, &k3, h));
        x = std::array::from_fn(|i| x[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]));
        t += h;
        let (mut enter, mut stop) = (true, true);
        inst.completed_integrator_step(true, &mut enter, &mut stop)
            .unwrap();
        assert!(!enter && !stop);
    }
    inst.set_continuous_states(&x).unwrap();
    // Free decay x(t) = x0 e^{−ζωt}(cos ω_d t + ζ/√(1−ζ²) sin ω_d t), f = 2 Hz, ζ = 0.02.
    let (w, z): (f64, f64) = (TAU * 2.0, 0.02);
    let wd = w * (1.0 - z * z).sqrt();
    let exact =
        0.01 * (-z * w * t).exp() * ((wd * t).cos() + z / (1.0 - z * z).sqrt() * (wd * t).sin());
    let mut out = [0.0];
    inst.get_real(&[X], &mut out).unwrap();
    assert!((out[0] - exact).abs() < 1e-9, "{} vs {exact}", out[0]);
    // One Jacobian entry through the importer: ∂der(vx)/∂x = −ω².
    let mut d = [0.0];
    inst.get_directional_derivative(&[DER_VX], &[X], &[1.0], &mut d)
        .unwrap();
    assert!((d[0] + w * w).abs() < 1e-12 * w * w, "{d:?}");
    Common::terminate(&mut inst).unwrap();
}
