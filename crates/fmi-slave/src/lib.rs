//! The generic FMI 2.0 co-simulation slave layer shared by this project's FMUs (the vehicle and the agents): the
//! C API with its pointer checks and panic guards ([`api`]), the call-sequence state machine and the value access
//! checked against a variable table ([`instance`], [`table`]), logging by the standard's categories
//! ([`logging`]), saved and serialized states ([`state`]) and the registry of live handles ([`registry`]). A
//! model implements [`instance::Model`] and exports the C API with [`export_fmi2!`].

pub mod api;
pub mod guid;
pub mod instance;
pub mod logging;
pub mod registry;
pub mod state;
pub mod table;
pub mod types;

pub use instance::{Model, Refusal, Stepped};
pub use table::{Causality, Store, Table, Values, Variability, Variable};

/// Exports the 34 `fmi2*` functions of the FMI 2.0 co-simulation C API for the model type `$model`: one
/// invocation per FMU library (a cdylib), each function a call into [`api`] for that model.
#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty) => {
        #[doc(hidden)]
        pub type __Fmi2Model = $model;
        #[doc(hidden)]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub mod __fmi2_exports {
            use super::__Fmi2Model as M;
            use std::ffi::c_char;
            use $crate::types::*;

            #[no_mangle]
            pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
                $crate::api::fmi2GetTypesPlatform::<M>()
            }

            #[no_mangle]
            pub extern "C" fn fmi2GetVersion() -> *const c_char {
                $crate::api::fmi2GetVersion::<M>()
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2Instantiate(
                instance_name: fmi2String,
                fmu_type: std::os::raw::c_int,
                fmu_guid: fmi2String,
                _fmu_resource_location: fmi2String,
                functions: *const fmi2CallbackFunctions,
                _visible: fmi2Boolean,
                logging_on: fmi2Boolean,
            ) -> fmi2Component {
                $crate::api::fmi2Instantiate::<M>(
                    instance_name,
                    fmu_type,
                    fmu_guid,
                    _fmu_resource_location,
                    functions,
                    _visible,
                    logging_on,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
                $crate::api::fmi2FreeInstance::<M>(c)
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: fmi2Component,
                logging_on: fmi2Boolean,
                n_categories: usize,
                categories: *const fmi2String,
            ) -> fmi2Status {
                $crate::api::fmi2SetDebugLogging::<M>(c, logging_on, n_categories, categories)
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: fmi2Component,
                _tolerance_defined: fmi2Boolean,
                _tolerance: fmi2Real,
                start_time: fmi2Real,
                stop_time_defined: fmi2Boolean,
                stop_time: fmi2Real,
            ) -> fmi2Status {
                $crate::api::fmi2SetupExperiment::<M>(
                    c,
                    _tolerance_defined,
                    _tolerance,
                    start_time,
                    stop_time_defined,
                    stop_time,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
                $crate::api::fmi2EnterInitializationMode::<M>(c)
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
                $crate::api::fmi2ExitInitializationMode::<M>(c)
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
                $crate::api::fmi2Terminate::<M>(c)
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
                $crate::api::fmi2Reset::<M>(c)
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *mut fmi2String,
            ) -> fmi2Status {
                $crate::api::fmi2GetString::<M>(c, vr, nvr, value)
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *const fmi2String,
            ) -> fmi2Status {
                $crate::api::fmi2SetString::<M>(c, vr, nvr, value)
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetFMUstate(
                c: fmi2Component,
                state: *mut fmi2FMUstate,
            ) -> fmi2Status {
                $crate::api::fmi2GetFMUstate::<M>(c, state)
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetFMUstate(
                c: fmi2Component,
                state: fmi2FMUstate,
            ) -> fmi2Status {
                $crate::api::fmi2SetFMUstate::<M>(c, state)
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeFMUstate(
                c: fmi2Component,
                state: *mut fmi2FMUstate,
            ) -> fmi2Status {
                $crate::api::fmi2FreeFMUstate::<M>(c, state)
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: fmi2Component,
                state: fmi2FMUstate,
                size: *mut usize,
            ) -> fmi2Status {
                $crate::api::fmi2SerializedFMUstateSize::<M>(c, state, size)
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: fmi2Component,
                state: fmi2FMUstate,
                bytes: *mut fmi2Byte,
                size: usize,
            ) -> fmi2Status {
                $crate::api::fmi2SerializeFMUstate::<M>(c, state, bytes, size)
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: fmi2Component,
                bytes: *const fmi2Byte,
                size: usize,
                state: *mut fmi2FMUstate,
            ) -> fmi2Status {
                $crate::api::fmi2DeSerializeFMUstate::<M>(c, bytes, size, state)
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: fmi2Component,
                _unknown: *const fmi2ValueReference,
                _n_unknown: usize,
                _known: *const fmi2ValueReference,
                _n_known: usize,
                _dv_known: *const fmi2Real,
                _dv_unknown: *mut fmi2Real,
            ) -> fmi2Status {
                $crate::api::fmi2GetDirectionalDerivative::<M>(
                    c,
                    _unknown,
                    _n_unknown,
                    _known,
                    _n_known,
                    _dv_known,
                    _dv_unknown,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                _nvr: usize,
                _order: *const fmi2Integer,
                _value: *const fmi2Real,
            ) -> fmi2Status {
                $crate::api::fmi2SetRealInputDerivatives::<M>(c, _vr, _nvr, _order, _value)
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                _nvr: usize,
                _order: *const fmi2Integer,
                _value: *mut fmi2Real,
            ) -> fmi2Status {
                $crate::api::fmi2GetRealOutputDerivatives::<M>(c, _vr, _nvr, _order, _value)
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2DoStep(
                c: fmi2Component,
                current_communication_point: fmi2Real,
                communication_step_size: fmi2Real,
                _no_set_fmu_state_prior: fmi2Boolean,
            ) -> fmi2Status {
                $crate::api::fmi2DoStep::<M>(
                    c,
                    current_communication_point,
                    communication_step_size,
                    _no_set_fmu_state_prior,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
                $crate::api::fmi2CancelStep::<M>(c)
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStatus(
                c: fmi2Component,
                kind: std::os::raw::c_int,
                _value: *mut fmi2Status,
            ) -> fmi2Status {
                $crate::api::fmi2GetStatus::<M>(c, kind, _value)
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealStatus(
                c: fmi2Component,
                kind: std::os::raw::c_int,
                value: *mut fmi2Real,
            ) -> fmi2Status {
                $crate::api::fmi2GetRealStatus::<M>(c, kind, value)
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(
                c: fmi2Component,
                kind: std::os::raw::c_int,
                _value: *mut fmi2Integer,
            ) -> fmi2Status {
                $crate::api::fmi2GetIntegerStatus::<M>(c, kind, _value)
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(
                c: fmi2Component,
                kind: std::os::raw::c_int,
                value: *mut fmi2Boolean,
            ) -> fmi2Status {
                $crate::api::fmi2GetBooleanStatus::<M>(c, kind, value)
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStringStatus(
                c: fmi2Component,
                kind: std::os::raw::c_int,
                _value: *mut fmi2String,
            ) -> fmi2Status {
                $crate::api::fmi2GetStringStatus::<M>(c, kind, _value)
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *mut fmi2Real,
            ) -> fmi2Status {
                $crate::api::fmi2GetReal::<M>(c, vr, nvr, value)
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *const fmi2Real,
            ) -> fmi2Status {
                $crate::api::fmi2SetReal::<M>(c, vr, nvr, value)
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *mut fmi2Integer,
            ) -> fmi2Status {
                $crate::api::fmi2GetInteger::<M>(c, vr, nvr, value)
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *const fmi2Integer,
            ) -> fmi2Status {
                $crate::api::fmi2SetInteger::<M>(c, vr, nvr, value)
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *mut fmi2Boolean,
            ) -> fmi2Status {
                $crate::api::fmi2GetBoolean::<M>(c, vr, nvr, value)
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *const fmi2Boolean,
            ) -> fmi2Status {
                $crate::api::fmi2SetBoolean::<M>(c, vr, nvr, value)
            }
        }
    };
}
