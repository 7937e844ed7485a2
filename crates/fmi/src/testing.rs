//! Checks every model's serialized FMU state must pass, for the models' unit tests.

use crate::cosim::CoSim;
use crate::model::Continuous;
use crate::variables::{Causality, VarType};

/// Serializing `a` at time `t` and restoring it into a new model gives the same bytes, and both
/// then continue identically (same state bytes and outputs after a further step of `h`, and
/// after one more once an input has changed).
pub fn assert_round_trip_continues_identically<M: Continuous>(mut a: CoSim<M>, t: f64, h: f64) {
    let bytes = a.serialize();
    let mut b = CoSim::<M>::new(None);
    b.deserialize(&bytes).unwrap();
    assert_eq!(b.serialize(), bytes);
    a.do_step(t, h).unwrap();
    b.do_step(t, h).unwrap();
    assert_eq!(a.serialize(), b.serialize());
    for v in M::table()
        .variables()
        .iter()
        .filter(|v| v.causality == Causality::Output && v.ty == VarType::Real)
    {
        let (x, y) = (a.get_real(v.vr).unwrap(), b.get_real(v.vr).unwrap());
        assert!(
            x == y || (x.is_nan() && y.is_nan()),
            "{}: {x} vs {y}",
            v.name
        );
    }
    // A value set between steps reaches the next step's first stage (the derivative carried
    // from the step before is dropped): against a restored copy, which carries none.
    let input = M::table()
        .variables()
        .iter()
        .find(|v| v.causality == Causality::Input && v.ty == VarType::Real);
    if let Some(input) = input {
        let mut c = CoSim::<M>::new(None);
        c.deserialize(&a.serialize()).unwrap();
        let changed = 0.9 * a.get_real(input.vr).unwrap() + 0.01;
        if a.set_real(input.vr, changed).is_ok() {
            c.set_real(input.vr, changed).unwrap();
            a.do_step(t + h, h).unwrap();
            c.do_step(t + h, h).unwrap();
            assert_eq!(
                a.serialize(),
                c.serialize(),
                "after {} = {changed}",
                input.name
            );
        }
    }
}

/// A truncated state and a wrong version (the first four bytes) are rejected and leave `b`
/// unchanged.
pub fn assert_corrupt_state_is_rejected<M: Continuous>(a: &CoSim<M>, mut b: CoSim<M>) {
    let mut bytes = a.serialize();
    let before = b.serialize();
    assert!(b.deserialize(&bytes[..bytes.len() - 3]).is_err());
    bytes[0] = 99;
    assert!(b.deserialize(&bytes).unwrap_err().0.contains("version 99"));
    assert_eq!(b.serialize(), before);
}
