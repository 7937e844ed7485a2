//! The FMI 3.0 ABI layer: the C types of the standard's headers ([`sys`]), the C API over the
//! FMI core's instance ([`api`]) and [`export_fmi3!`], which exports it with its `#[no_mangle]`
//! names from an FMU's library. Calls nothing of FMI 2.0.

pub mod api;
pub mod state_table;
pub mod sys;

pub use api::TIME_VR;
/// The FMI core, for the exported functions.
pub use icedsection_fmi as core;

/// Exports the FMI 3.0 C API (Model Exchange and co-simulation) for model type `$model` with
/// `#[no_mangle]` names (next to the FMI 2.0 API in the same library).
#[macro_export]
macro_rules! export_fmi3 {
    ($model:ty) => {
        mod fmi3_exports {
            use super::*;
            use $crate::api;
            use $crate::core::instance::{Interface, MachineState, StateVector};
            use $crate::sys::*;
            type M = $model;
            type Vr = *const fmi3ValueReference;

            #[no_mangle]
            pub extern "C" fn fmi3GetVersion() -> *const ::std::ffi::c_char {
                api::get_version()
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetDebugLogging(
                c: fmi3Instance,
                on: fmi3Boolean,
                n: usize,
                cats: *const fmi3String,
            ) -> fmi3Status {
                unsafe { api::set_debug_logging::<M>(c, on, n, cats) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateModelExchange(
                name: fmi3String,
                token: fmi3String,
                resources: fmi3String,
                _visible: fmi3Boolean,
                logging_on: fmi3Boolean,
                env: fmi3InstanceEnvironment,
                logger: fmi3LogMessageCallback,
            ) -> fmi3Instance {
                let me = Interface::ModelExchange;
                unsafe { api::instantiate::<M>((name, token, resources), logging_on, (env, logger), me, false) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
                name: fmi3String,
                token: fmi3String,
                resources: fmi3String,
                _visible: fmi3Boolean,
                logging_on: fmi3Boolean,
                event_mode_used: fmi3Boolean,
                _early_return_allowed: fmi3Boolean,
                _required: Vr,
                _n_required: usize,
                env: fmi3InstanceEnvironment,
                logger: fmi3LogMessageCallback,
                _intermediate: fmi3IntermediateUpdateCallback,
            ) -> fmi3Instance {
                let cs = Interface::CoSimulation;
                unsafe {
                    api::instantiate::<M>((name, token, resources), logging_on, (env, logger), cs, event_mode_used)
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
                _name: fmi3String,
                _token: fmi3String,
                _resources: fmi3String,
                _visible: fmi3Boolean,
                _logging_on: fmi3Boolean,
                _env: fmi3InstanceEnvironment,
                _logger: fmi3LogMessageCallback,
                _clock_update: fmi3ClockUpdateCallback,
                _lock: fmi3LockPreemptionCallback,
                _unlock: fmi3UnlockPreemptionCallback,
            ) -> fmi3Instance {
                // No <ScheduledExecution> interface.
                ::std::ptr::null_mut()
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeInstance(c: fmi3Instance) {
                unsafe { api::free_instance::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterInitializationMode(
                c: fmi3Instance,
                tol_defined: fmi3Boolean,
                tol: fmi3Float64,
                start: fmi3Float64,
                stop_defined: fmi3Boolean,
                stop: fmi3Float64,
            ) -> fmi3Status {
                let (tol, stop) = (tol_defined.then_some(tol), stop_defined.then_some(stop));
                unsafe { api::enter_initialization_mode::<M>(c, tol, start, stop) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3ExitInitializationMode(c: fmi3Instance) -> fmi3Status {
                unsafe { api::exit_initialization_mode::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterEventMode(c: fmi3Instance) -> fmi3Status {
                unsafe { api::enter_mode::<M>(c, "fmi3EnterEventMode", MachineState::EventMode) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3Terminate(c: fmi3Instance) -> fmi3Status {
                unsafe { api::terminate::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3Reset(c: fmi3Instance) -> fmi3Status {
                unsafe { api::reset::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetFloat64(
                c: fmi3Instance, vr: Vr, n: usize, v: *mut fmi3Float64, nv: usize,
            ) -> fmi3Status {
                unsafe { api::get_float64::<M>(c, vr, n, v, nv) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetFloat64(
                c: fmi3Instance, vr: Vr, n: usize, v: *const fmi3Float64, nv: usize,
            ) -> fmi3Status {
                unsafe { api::set_float64::<M>(c, vr, n, v, nv) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetInt32(
                c: fmi3Instance, vr: Vr, n: usize, v: *mut fmi3Int32, nv: usize,
            ) -> fmi3Status {
                unsafe { api::get_int32::<M>(c, vr, n, v, nv) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetInt32(
                c: fmi3Instance, vr: Vr, n: usize, v: *const fmi3Int32, nv: usize,
            ) -> fmi3Status {
                unsafe { api::set_int32::<M>(c, vr, n, v, nv) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetInt64(
                c: fmi3Instance, vr: Vr, n: usize, v: *mut fmi3Int64, nv: usize,
            ) -> fmi3Status {
                unsafe { api::get_int64::<M>(c, vr, n, v, nv) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetInt64(
                c: fmi3Instance, vr: Vr, n: usize, v: *const fmi3Int64, nv: usize,
            ) -> fmi3Status {
                unsafe { api::set_int64::<M>(c, vr, n, v, nv) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetBoolean(
                c: fmi3Instance, vr: Vr, n: usize, v: *mut fmi3Boolean, nv: usize,
            ) -> fmi3Status {
                unsafe { api::get_boolean::<M>(c, vr, n, v, nv) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetBoolean(
                c: fmi3Instance, vr: Vr, n: usize, v: *const fmi3Boolean, nv: usize,
            ) -> fmi3Status {
                unsafe { api::set_boolean::<M>(c, vr, n, v, nv) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetString(
                c: fmi3Instance, vr: Vr, n: usize, v: *mut fmi3String, nv: usize,
            ) -> fmi3Status {
                unsafe { api::get_string::<M>(c, vr, n, v, nv) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetString(
                c: fmi3Instance, vr: Vr, n: usize, v: *const fmi3String, nv: usize,
            ) -> fmi3Status {
                unsafe { api::set_string::<M>(c, vr, n, v, nv) }
            }
            $crate::fmi3_no_variables!(
                fmi3GetFloat32 *mut fmi3Float32, fmi3SetFloat32 *const fmi3Float32,
                fmi3GetInt8 *mut fmi3Int8, fmi3SetInt8 *const fmi3Int8,
                fmi3GetUInt8 *mut fmi3UInt8, fmi3SetUInt8 *const fmi3UInt8,
                fmi3GetInt16 *mut fmi3Int16, fmi3SetInt16 *const fmi3Int16,
                fmi3GetUInt16 *mut fmi3UInt16, fmi3SetUInt16 *const fmi3UInt16,
                fmi3GetUInt32 *mut fmi3UInt32, fmi3SetUInt32 *const fmi3UInt32,
                fmi3GetUInt64 *mut fmi3UInt64, fmi3SetUInt64 *const fmi3UInt64
            );
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetBinary(
                c: fmi3Instance, vr: Vr, n: usize, _sizes: *mut usize, _v: *mut fmi3Binary, _nv: usize,
            ) -> fmi3Status {
                unsafe { api::no_variables_of_type::<M>(c, "fmi3GetBinary", vr, n) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetBinary(
                c: fmi3Instance, vr: Vr, n: usize, _sizes: *const usize, _v: *const fmi3Binary, _nv: usize,
            ) -> fmi3Status {
                unsafe { api::no_variables_of_type::<M>(c, "fmi3SetBinary", vr, n) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetClock(
                c: fmi3Instance, vr: Vr, n: usize, _v: *mut fmi3Clock,
            ) -> fmi3Status {
                unsafe { api::no_variables_of_type::<M>(c, "fmi3GetClock", vr, n) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetClock(
                c: fmi3Instance, vr: Vr, n: usize, _v: *const fmi3Clock,
            ) -> fmi3Status {
                unsafe { api::no_variables_of_type::<M>(c, "fmi3SetClock", vr, n) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
                c: fmi3Instance, _vr: fmi3ValueReference, _n: *mut usize,
            ) -> fmi3Status {
                unsafe {
                    api::undeclared::<M>(c, "fmi3GetNumberOfVariableDependencies")
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetVariableDependencies(
                c: fmi3Instance, _dependent: fmi3ValueReference, _ei: *mut usize,
                _independents: *mut fmi3ValueReference, _eii: *mut usize,
                _kinds: *mut fmi3DependencyKind, _n: usize,
            ) -> fmi3Status {
                unsafe {
                    api::undeclared::<M>(c, "fmi3GetVariableDependencies")
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetFMUState(c: fmi3Instance, s: *mut fmi3FMUState) -> fmi3Status {
                unsafe { api::get_fmu_state::<M>(c, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetFMUState(c: fmi3Instance, s: fmi3FMUState) -> fmi3Status {
                unsafe { api::set_fmu_state::<M>(c, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeFMUState(c: fmi3Instance, s: *mut fmi3FMUState) -> fmi3Status {
                unsafe { api::free_fmu_state::<M>(c, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
                c: fmi3Instance, s: fmi3FMUState, size: *mut usize,
            ) -> fmi3Status {
                unsafe { api::serialized_fmu_state_size::<M>(c, s, size) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializeFMUState(
                c: fmi3Instance, s: fmi3FMUState, bytes: *mut fmi3Byte, size: usize,
            ) -> fmi3Status {
                unsafe { api::serialize_fmu_state::<M>(c, s, bytes, size) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3DeserializeFMUState(
                c: fmi3Instance, bytes: *const fmi3Byte, size: usize, s: *mut fmi3FMUState,
            ) -> fmi3Status {
                unsafe { api::deserialize_fmu_state::<M>(c, bytes, size, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
                c: fmi3Instance, u: Vr, nu: usize, k: Vr, nk: usize,
                seed: *const fmi3Float64, ns: usize, out: *mut fmi3Float64, no: usize,
            ) -> fmi3Status {
                unsafe { api::derivative::<M>(c, false, (u, nu), (k, nk), (seed, ns), (out, no)) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetAdjointDerivative(
                c: fmi3Instance, u: Vr, nu: usize, k: Vr, nk: usize,
                seed: *const fmi3Float64, ns: usize, out: *mut fmi3Float64, no: usize,
            ) -> fmi3Status {
                unsafe { api::derivative::<M>(c, true, (u, nu), (k, nk), (seed, ns), (out, no)) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterConfigurationMode(c: fmi3Instance) -> fmi3Status {
                unsafe { api::undeclared::<M>(c, "fmi3EnterConfigurationMode") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3ExitConfigurationMode(c: fmi3Instance) -> fmi3Status {
                unsafe { api::undeclared::<M>(c, "fmi3ExitConfigurationMode") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetIntervalDecimal(
                c: fmi3Instance, vr: Vr, n: usize, _i: *mut fmi3Float64, _q: *mut fmi3IntervalQualifier,
            ) -> fmi3Status {
                unsafe { api::no_variables_of_type::<M>(c, "fmi3GetIntervalDecimal", vr, n) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetIntervalFraction(
                c: fmi3Instance, vr: Vr, n: usize, _counters: *mut fmi3UInt64, _r: *mut fmi3UInt64,
                _q: *mut fmi3IntervalQualifier,
            ) -> fmi3Status {
                unsafe { api::no_variables_of_type::<M>(c, "fmi3GetIntervalFraction", vr, n) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetShiftDecimal(
                c: fmi3Instance, vr: Vr, n: usize, _s: *mut fmi3Float64,
            ) -> fmi3Status {
                unsafe { api::no_variables_of_type::<M>(c, "fmi3GetShiftDecimal", vr, n) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetShiftFraction(
                c: fmi3Instance, vr: Vr, n: usize, _counters: *mut fmi3UInt64, _r: *mut fmi3UInt64,
            ) -> fmi3Status {
                unsafe { api::no_variables_of_type::<M>(c, "fmi3GetShiftFraction", vr, n) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetIntervalDecimal(
                c: fmi3Instance, vr: Vr, n: usize, _i: *const fmi3Float64,
            ) -> fmi3Status {
                unsafe { api::no_variables_of_type::<M>(c, "fmi3SetIntervalDecimal", vr, n) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetIntervalFraction(
                c: fmi3Instance, vr: Vr, n: usize, _counters: *const fmi3UInt64, _r: *const fmi3UInt64,
            ) -> fmi3Status {
                unsafe { api::no_variables_of_type::<M>(c, "fmi3SetIntervalFraction", vr, n) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetShiftDecimal(
                c: fmi3Instance, vr: Vr, n: usize, _s: *const fmi3Float64,
            ) -> fmi3Status {
                unsafe { api::no_variables_of_type::<M>(c, "fmi3SetShiftDecimal", vr, n) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetShiftFraction(
                c: fmi3Instance, vr: Vr, n: usize, _counters: *const fmi3UInt64, _r: *const fmi3UInt64,
            ) -> fmi3Status {
                unsafe { api::no_variables_of_type::<M>(c, "fmi3SetShiftFraction", vr, n) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(c: fmi3Instance) -> fmi3Status {
                unsafe { api::undeclared::<M>(c, "fmi3EvaluateDiscreteStates") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
                c: fmi3Instance,
                need_update: *mut fmi3Boolean,
                terminate: *mut fmi3Boolean,
                nominals_changed: *mut fmi3Boolean,
                values_changed: *mut fmi3Boolean,
                next_defined: *mut fmi3Boolean,
                next_time: *mut fmi3Float64,
            ) -> fmi3Status {
                let flags = [need_update, terminate, nominals_changed, values_changed, next_defined];
                unsafe { api::update_discrete_states::<M>(c, flags, next_time) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(c: fmi3Instance) -> fmi3Status {
                let state = MachineState::ContinuousTimeMode;
                unsafe { api::enter_mode::<M>(c, "fmi3EnterContinuousTimeMode", state) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
                c: fmi3Instance, _no_set_prior: fmi3Boolean, enter: *mut fmi3Boolean,
                terminate: *mut fmi3Boolean,
            ) -> fmi3Status {
                unsafe { api::completed_integrator_step::<M>(c, enter, terminate) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetTime(c: fmi3Instance, t: fmi3Float64) -> fmi3Status {
                unsafe { api::set_time::<M>(c, t) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetContinuousStates(
                c: fmi3Instance, x: *const fmi3Float64, n: usize,
            ) -> fmi3Status {
                unsafe { api::set_continuous_states::<M>(c, x, n) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(
                c: fmi3Instance, dx: *mut fmi3Float64, n: usize,
            ) -> fmi3Status {
                unsafe { api::state_vector::<M>(c, StateVector::Derivatives, dx, n) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetEventIndicators(
                c: fmi3Instance, _z: *mut fmi3Float64, n: usize,
            ) -> fmi3Status {
                unsafe { api::get_event_indicators::<M>(c, n) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetContinuousStates(
                c: fmi3Instance, x: *mut fmi3Float64, n: usize,
            ) -> fmi3Status {
                unsafe { api::state_vector::<M>(c, StateVector::States, x, n) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(
                c: fmi3Instance, x: *mut fmi3Float64, n: usize,
            ) -> fmi3Status {
                unsafe { api::state_vector::<M>(c, StateVector::Nominals, x, n) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(c: fmi3Instance, n: *mut usize) -> fmi3Status {
                unsafe { api::number_of::<M>(c, false, n) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(c: fmi3Instance, n: *mut usize) -> fmi3Status {
                unsafe { api::number_of::<M>(c, true, n) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterStepMode(c: fmi3Instance) -> fmi3Status {
                unsafe { api::enter_step_mode::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetOutputDerivatives(
                c: fmi3Instance, vr: Vr, n: usize, orders: *const fmi3Int32,
                v: *mut fmi3Float64, nv: usize,
            ) -> fmi3Status {
                unsafe { api::get_output_derivatives::<M>(c, (vr, n), orders, (v, nv)) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3DoStep(
                c: fmi3Instance, t: fmi3Float64, h: fmi3Float64, _no_set_prior: fmi3Boolean,
                event_handling: *mut fmi3Boolean, terminate: *mut fmi3Boolean,
                early_return: *mut fmi3Boolean, last_successful_time: *mut fmi3Float64,
            ) -> fmi3Status {
                let flags = [event_handling, terminate, early_return];
                unsafe { api::do_step::<M>(c, t, h, flags, last_successful_time) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3ActivateModelPartition(
                c: fmi3Instance, _clock: fmi3ValueReference, _t: fmi3Float64,
            ) -> fmi3Status {
                unsafe { api::undeclared::<M>(c, "fmi3ActivateModelPartition") }
            }
        }
    };
}

/// The get/set pairs of the numeric types the models have no variables of.
#[macro_export]
#[doc(hidden)]
macro_rules! fmi3_no_variables {
    ($($get:ident $gt:ty, $set:ident $st:ty),*) => {$(
        #[no_mangle]
        pub unsafe extern "C" fn $get(c: fmi3Instance, vr: Vr, n: usize, _v: $gt, _nv: usize) -> fmi3Status {
            unsafe { api::no_variables_of_type::<M>(c, stringify!($get), vr, n) }
        }
        #[no_mangle]
        pub unsafe extern "C" fn $set(c: fmi3Instance, vr: Vr, n: usize, _v: $st, _nv: usize) -> fmi3Status {
            unsafe { api::no_variables_of_type::<M>(c, stringify!($set), vr, n) }
        }
    )*};
}
