//! What both C ABI layers do alike, with the pointers as FMI 2.0 and FMI 3.0 pass them (an
//! instance is a `void*`, strings are `const char*`, arrays a pointer and a length): run each
//! call on its instance inside `catch_unwind`, borrow C strings and arrays, and keep FMU states
//! behind the master's `void*`. The ABI layers name their functions; nothing here does.

use std::ffi::{c_char, c_void, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};

use crate::instance::{Instance, Snapshot, StateVector, Status};
use crate::model::Continuous;
use crate::variables::VarType;

/// Runs `body` on the instance behind `c`, turning a null instance and a panic into Error (a
/// panic is logged and stops the instance: it may be half-updated).
///
/// # Safety
/// `c` is null or an instance created by this library's instantiate function for model `M`.
pub unsafe fn with_instance<M: Continuous>(
    c: *mut c_void,
    f: &str,
    body: impl FnOnce(&mut Instance<M>) -> Status,
) -> Status {
    if c.is_null() {
        return Status::Error;
    }
    // SAFETY: a non-null instance was created by this library (the caller's contract).
    let inst = unsafe { &mut *(c as *mut Instance<M>) };
    match catch_unwind(AssertUnwindSafe(|| body(&mut *inst))) {
        Ok(s) => s,
        Err(panic) => {
            let what = panic
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| panic.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown panic".into());
            let _ = catch_unwind(AssertUnwindSafe(|| {
                inst.fail(&format!("{f}: internal error ({what}); instance stopped"))
            }));
            Status::Error
        }
    }
}

/// Moves a new instance behind a `void*` for the master (null when `make` panics or refuses).
pub fn instantiate<M: Continuous>(make: impl FnOnce() -> Option<Instance<M>>) -> *mut c_void {
    match catch_unwind(AssertUnwindSafe(make)) {
        Ok(Some(inst)) => Box::into_raw(Box::new(inst)) as *mut c_void,
        _ => std::ptr::null_mut(),
    }
}

/// Frees an instance made by [`instantiate`].
///
/// # Safety
/// `c` is null or an instance of this library for model `M` not yet freed.
pub unsafe fn free_instance<M: Continuous>(c: *mut c_void) {
    if c.is_null() {
        return;
    }
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: created by Box::into_raw in `instantiate`; the master frees it once.
        drop(unsafe { Box::from_raw(c as *mut Instance<M>) });
    }));
}

/// Borrows a C string; `None` for null or non-UTF-8.
///
/// # Safety
/// `s` is null or NUL-terminated.
pub unsafe fn c_str<'a>(s: *const c_char) -> Option<&'a str> {
    if s.is_null() {
        None
    } else {
        // SAFETY: non-null, NUL-terminated by the FMI contract.
        unsafe { CStr::from_ptr(s) }.to_str().ok()
    }
}

/// Borrows a C array, accepting (null, 0).
///
/// # Safety
/// `p` is null or points to `n` valid elements.
pub unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: the FMI contract gives n valid elements.
        Some(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

/// Borrows a writable C array, accepting (null, 0).
///
/// # Safety
/// `p` is null or points to `n` writable elements.
pub unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: the FMI contract gives n writable elements.
        Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

/// A getter's arguments: the value references and the master's array of as many values, passed
/// to `get`; a null array is an error naming `f`.
///
/// # Safety
/// `vr` and `out` are null or point to `n` elements.
pub unsafe fn read_into<M: Continuous, T>(
    inst: &mut Instance<M>,
    f: &str,
    (vr, n, out): (*const u32, usize, *mut T),
    get: impl FnOnce(&mut Instance<M>, &[u32], &mut [T]) -> Status,
) -> Status {
    match unsafe { (slice(vr, n), slice_mut(out, n)) } {
        (Some(vrs), Some(out)) => get(inst, vrs, out),
        _ => inst.fail(&format!("{f}: the value references or the values are NULL")),
    }
}

/// A setter's arguments: the value references and the master's values, passed to `set`.
///
/// # Safety
/// `vr` and `values` are null or point to `n` elements.
pub unsafe fn write_from<M: Continuous, T>(
    inst: &mut Instance<M>,
    f: &str,
    (vr, n, values): (*const u32, usize, *const T),
    set: impl FnOnce(&mut Instance<M>, &[u32], &[T]) -> Status,
) -> Status {
    match unsafe { (slice(vr, n), slice(values, n)) } {
        (Some(vrs), Some(values)) => set(inst, vrs, values),
        _ => inst.fail(&format!("{f}: the value references or the values are NULL")),
    }
}

/// The String getter: pointers into strings the instance keeps until its next call.
pub fn get_strings<M: Continuous>(
    inst: &mut Instance<M>,
    f: &str,
    vrs: &[u32],
    out: &mut [*const c_char],
) -> Status {
    match inst.get_string(f, vrs) {
        Ok(strings) => {
            for (o, s) in out.iter_mut().zip(strings) {
                *o = s.as_ptr();
            }
            Status::Ok
        }
        Err(s) => s,
    }
}

/// The String setter: the master's C strings copied; a null or non-UTF-8 one is an error naming
/// its value reference.
///
/// # Safety
/// Every pointer in `values` is null or NUL-terminated.
pub unsafe fn set_strings<M: Continuous>(
    inst: &mut Instance<M>,
    f: &str,
    vrs: &[u32],
    values: &[*const c_char],
) -> Status {
    let strings: Result<Vec<String>, u32> = vrs
        .iter()
        .zip(values)
        .map(|(&r, &p)| unsafe { c_str(p) }.map(str::to_owned).ok_or(r))
        .collect();
    match strings {
        Ok(strings) => inst.set(f, VarType::String, vrs, &strings, |m, r, v| {
            m.set_string(r, &v)
        }),
        Err(r) => inst.fail(&format!(
            "{f}: value for value reference {r} is NULL or not UTF-8"
        )),
    }
}

/// The debug-logging call: the category names from the master's array.
///
/// # Safety
/// `categories` is null or points to `n` C strings.
pub unsafe fn set_debug_logging<M: Continuous>(
    inst: &mut Instance<M>,
    f: &str,
    logging_on: bool,
    (categories, n): (*const *const c_char, usize),
) -> Status {
    let Some(cats) = (unsafe { slice(categories, n) }) else {
        return inst.fail(&format!("{f}: categories is NULL"));
    };
    let names: Vec<String> = cats
        .iter()
        .map(|&p| unsafe { c_str(p) }.unwrap_or("").to_owned())
        .collect();
    inst.set_debug_logging(f, logging_on, &names)
}

/// Sets the continuous states from the master's array.
///
/// # Safety
/// `x` is null or points to `n` values.
pub unsafe fn set_continuous_states<M: Continuous>(
    inst: &mut Instance<M>,
    f: &str,
    (x, n): (*const f64, usize),
) -> Status {
    match unsafe { slice(x, n) } {
        Some(x) => inst.set_continuous_states(f, x),
        None => inst.fail(&format!("{f}: x is NULL")),
    }
}

/// The states, their derivatives or their nominals into the master's array.
///
/// # Safety
/// `out` is null or points to `n` writable values.
pub unsafe fn state_vector<M: Continuous>(
    inst: &mut Instance<M>,
    f: &str,
    what: StateVector,
    (out, n): (*mut f64, usize),
) -> Status {
    match unsafe { slice_mut(out, n) } {
        Some(out) => inst.get_state_vector(f, what, out),
        None => inst.fail(&format!("{f}: the array is NULL")),
    }
}

/// An accepted integrator step: no event, no termination (in the interface's Boolean type).
///
/// # Safety
/// Both pointers are null or writable.
pub unsafe fn completed_integrator_step<M: Continuous, B: From<bool>>(
    inst: &mut Instance<M>,
    f: &str,
    enter_event_mode: *mut B,
    terminate: *mut B,
) -> Status {
    if let Err(s) = inst.check(f) {
        return s;
    }
    if enter_event_mode.is_null() || terminate.is_null() {
        return inst.refuse(&format!("{f}: an output argument is NULL"));
    }
    let status = inst.completed_integrator_step(f);
    if status == Status::Ok {
        // SAFETY: both checked non-null.
        unsafe {
            *enter_event_mode = B::from(false);
            *terminate = B::from(false);
        }
    }
    status
}

/// A function for a capability the FMU does not declare (its table's undeclared list): Error
/// with the reason, the instance unchanged; a function of the other interface says so.
pub fn undeclared<M: Continuous>(inst: &mut Instance<M>, f: &str) -> Status {
    let table = inst.table();
    match (table.row(f), table.undeclared(f)) {
        (Some(_), Some(why)) => inst.refuse(&format!("{f}: {why}")),
        (Some(_), None) => inst.refuse(&format!("{f}: not supported")),
        (None, _) => inst.check(f).err().unwrap_or(Status::Error),
    }
}

/// `fmi2SetRealInputDerivatives`: `n` value references, orders and values.
///
/// # Safety
/// `vr`, `orders` and `values` are null or point to `n` elements.
pub unsafe fn set_input_derivatives<M: Continuous>(
    inst: &mut Instance<M>,
    f: &str,
    (vr, n): (*const u32, usize),
    orders: *const i32,
    values: *const f64,
) -> Status {
    match unsafe { (slice(vr, n), slice(orders, n), slice(values, n)) } {
        (Some(vrs), Some(orders), Some(values)) => {
            inst.set_input_derivatives(f, vrs, orders, values)
        }
        _ => inst.fail(&format!(
            "{f}: the value references, orders or values are NULL"
        )),
    }
}

/// `fmi2GetRealOutputDerivatives` and `fmi3GetOutputDerivatives`: `n` value references and
/// orders, `n_values` values (FMI 3.0 passes it; every output is a scalar, so it must be `n`).
///
/// # Safety
/// `vr` and `orders` are null or point to `n` elements, `out` to `n_values`.
pub unsafe fn output_derivatives<M: Continuous>(
    inst: &mut Instance<M>,
    f: &str,
    (vr, n): (*const u32, usize),
    orders: *const i32,
    (out, n_values): (*mut f64, usize),
) -> Status {
    if n_values != n {
        return inst.fail(&format!(
            "{f}: nValues = {n_values} for {n} scalar outputs (must be equal)"
        ));
    }
    match unsafe { (slice(vr, n), slice(orders, n), slice_mut(out, n)) } {
        (Some(vrs), Some(orders), Some(out)) => inst.output_derivatives(f, vrs, orders, out),
        _ => inst.fail(&format!(
            "{f}: the value references, orders or values are NULL"
        )),
    }
}

/// Get FMU state: a snapshot in a new state object, or in the master's previous one.
///
/// # Safety
/// `state` is null or points to null or to a state object of this library for model `M`.
pub unsafe fn get_fmu_state<M: Continuous>(
    inst: &mut Instance<M>,
    f: &str,
    state: *mut *mut c_void,
) -> Status {
    if let Err(s) = inst.check(f) {
        return s;
    }
    if state.is_null() {
        return inst.fail(&format!("{f}: FMUstate is NULL"));
    }
    let snap = inst.snapshot();
    // SAFETY: checked non-null; the object, when there is one, is ours.
    unsafe {
        if (*state).is_null() {
            *state = Box::into_raw(Box::new(snap)) as *mut c_void;
        } else {
            // Re-use the master's previous state object (FMI 2.0 §2.1.8, FMI 3.0 §2.2.8).
            *(*state as *mut Snapshot<M>) = snap;
        }
    }
    inst.log(Status::Ok, "logEvents", &format!("{f}: state stored"));
    Status::Ok
}

/// # Safety
/// `state` is null or a state object of this library for model `M`.
pub unsafe fn set_fmu_state<M: Continuous>(
    inst: &mut Instance<M>,
    f: &str,
    state: *mut c_void,
) -> Status {
    if let Err(s) = inst.check(f) {
        return s;
    }
    if state.is_null() {
        return inst.fail(&format!("{f}: FMUstate is NULL"));
    }
    // SAFETY: checked non-null, ours.
    let snap = unsafe { &*(state as *const Snapshot<M>) };
    inst.restore(snap);
    inst.log(Status::Ok, "logEvents", &format!("{f}: state restored"));
    Status::Ok
}

/// # Safety
/// `state` is null or points to null or to a state object of this library for model `M`.
pub unsafe fn free_fmu_state<M: Continuous>(
    inst: &mut Instance<M>,
    f: &str,
    state: *mut *mut c_void,
) -> Status {
    if let Err(s) = inst.check(f) {
        return s;
    }
    // SAFETY: the master's pointer to its state object, freed once.
    unsafe {
        if !state.is_null() && !(*state).is_null() {
            drop(Box::from_raw(*state as *mut Snapshot<M>));
            *state = std::ptr::null_mut();
        }
    }
    Status::Ok
}

/// # Safety
/// `state` is null or a state object of this library; `size` is null or writable.
pub unsafe fn serialized_size<M: Continuous>(
    inst: &mut Instance<M>,
    f: &str,
    state: *mut c_void,
    size: *mut usize,
) -> Status {
    if let Err(s) = inst.check(f) {
        return s;
    }
    if state.is_null() || size.is_null() {
        return inst.fail(&format!("{f}: FMUstate or size is NULL"));
    }
    // SAFETY: checked non-null, ours and the master's.
    unsafe { *size = Instance::<M>::serialize(&*(state as *const Snapshot<M>)).len() };
    Status::Ok
}

/// # Safety
/// `state` is null or a state object of this library; `out` is null or has `size` bytes.
pub unsafe fn serialize<M: Continuous>(
    inst: &mut Instance<M>,
    f: &str,
    state: *mut c_void,
    out: *mut u8,
    size: usize,
) -> Status {
    if let Err(s) = inst.check(f) {
        return s;
    }
    if state.is_null() || out.is_null() {
        return inst.fail(&format!("{f}: FMUstate or serializedState is NULL"));
    }
    // SAFETY: checked non-null, ours.
    let bytes = Instance::<M>::serialize(unsafe { &*(state as *const Snapshot<M>) });
    if size < bytes.len() {
        return inst.fail(&format!(
            "{f}: buffer of {size} bytes, {} needed",
            bytes.len()
        ));
    }
    // SAFETY: the master's buffer holds at least bytes.len() bytes.
    unsafe { std::ptr::copy_nonoverlapping(bytes.as_ptr(), out, bytes.len()) };
    Status::Ok
}

/// A bad byte string is the caller's input: it is reported and the instance stays usable.
///
/// # Safety
/// `bytes` is null or has `size` bytes; `state` is null or points to null or to a state object
/// of this library for model `M`.
pub unsafe fn deserialize<M: Continuous>(
    inst: &mut Instance<M>,
    f: &str,
    bytes: *const u8,
    size: usize,
    state: *mut *mut c_void,
) -> Status {
    if let Err(s) = inst.check(f) {
        return s;
    }
    let (Some(data), false) = (unsafe { slice(bytes, size) }, state.is_null()) else {
        return inst.fail(&format!("{f}: serializedState or FMUstate is NULL"));
    };
    match inst.deserialize(data) {
        // SAFETY: checked non-null; the object, when there is one, is ours.
        Ok(snap) => unsafe {
            if (*state).is_null() {
                *state = Box::into_raw(Box::new(snap)) as *mut c_void;
            } else {
                *(*state as *mut Snapshot<M>) = snap;
            }
            Status::Ok
        },
        Err(e) => inst.refuse(&format!("{f}: {e}")),
    }
}
