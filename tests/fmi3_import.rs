//! Loads the packaged FMI 3.0 archives with the rust-fmi importer's FMI 3.0 support (`fmi` crate:
//! `Fmi3Import`, `instantiate_cs` / `instantiate_me`), as a third-party FMI 3.0 master would:
//! IcedSection's co-simulation steps to the same values as the FMI 2.0 archive, SupportTower's
//! Model Exchange gives the closed-form derivatives. Build the FMUs first (`make fmu`).

use std::path::PathBuf;

mod common;

use common::fmu::get;
use fmi::fmi2::instance::{CoSimulation as _, Common as _};
use fmi::fmi3::import::Fmi3Import;
use fmi::fmi3::{CoSimulation, Common, Fmi3Model, GetSet, ModelExchange};

fn fmi3_archive(name: &str) -> Fmi3Import {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("out")
        .join(format!("{name}-fmi3.fmu"));
    assert!(
        path.exists(),
        "{} not found: build it with `make fmu`",
        path.display()
    );
    fmi::import::from_path::<Fmi3Import>(&path).expect("import FMI 3.0 FMU")
}

// IcedSection value references (checked by name in tests/fmu_import.rs).
const U: u32 = 0;
const PSI: u32 = 1;
const Y: u32 = 11;
const THETA: u32 = 12;
const Y0: u32 = 131;

#[test]
fn co_simulation_steps_like_the_fmi2_archive() {
    let imp = fmi3_archive("IcedSection");
    let mut inst = imp
        .instantiate_cs("section", false, true, false, false, &[])
        .expect("instantiate_cs");
    inst.set_float64(&[U, PSI, Y0], &[15.0, 0.733, 0.01])
        .unwrap();
    Common::enter_initialization_mode(&mut inst, None, 0.0, None).unwrap();
    Common::exit_initialization_mode(&mut inst).unwrap();
    let (mut event, mut stop, mut early, mut last) = (true, true, true, f64::NAN);
    let mut t = 0.0;
    for _ in 0..200 {
        inst.do_step(t, 0.01, true, &mut event, &mut stop, &mut early, &mut last)
            .unwrap();
        t += 0.01;
        assert!(!event && !stop && !early && last == t);
    }
    let mut fmi3_values = [0.0; 2];
    inst.get_float64(&[Y, THETA], &mut fmi3_values).unwrap();

    // The FMI 2.0 archive, same library, same steps.
    let imp2 = common::fmu::import("ICEDSECTION_FMU", "IcedSection.fmu");
    let mut cs = imp2.instantiate_cs("section2", false, true).unwrap();
    cs.set_real(&[U, PSI, Y0], &[15.0, 0.733, 0.01]).unwrap();
    cs.setup_experiment(None, 0.0, None).unwrap();
    cs.enter_initialization_mode().unwrap();
    cs.exit_initialization_mode().unwrap();
    let mut t = 0.0;
    for _ in 0..200 {
        cs.do_step(t, 0.01, true).unwrap();
        t += 0.01;
    }
    assert_eq!(get(&mut cs, &[Y, THETA]), fmi3_values.to_vec());
    assert!(fmi3_values[0].abs() > 1e-3);
}

#[test]
fn model_exchange_derivatives_are_the_closed_form() {
    let imp = fmi3_archive("SupportTower");
    let mut inst = imp
        .instantiate_me("tower", false, true)
        .expect("instantiate_me");
    inst.set_float64(&[110], &[0.01]).unwrap(); // x0
    Common::enter_initialization_mode(&mut inst, None, 0.0, None).unwrap();
    Common::exit_initialization_mode(&mut inst).unwrap();
    let mut flags = fmi::EventFlags::default();
    Common::update_discrete_states(&mut inst, &mut flags).unwrap();
    assert!(!flags.discrete_states_need_update && !flags.terminate_simulation);
    inst.enter_continuous_time_mode().unwrap();
    let mut dx = [0.0; 6];
    inst.get_continuous_state_derivatives(&mut dx).unwrap();
    let w = std::f64::consts::TAU * 2.0;
    assert_eq!(dx[0], 0.0);
    assert!((dx[2] + w * w * 0.01).abs() < 1e-15, "{dx:?}");
    inst.set_continuous_states(&[0.0, 0.02, 0.0, 0.0, 0.0, 0.0])
        .unwrap();
    inst.get_continuous_state_derivatives(&mut dx).unwrap();
    assert!((dx[3] + w * w * 0.02).abs() < 1e-15, "{dx:?}");
}
