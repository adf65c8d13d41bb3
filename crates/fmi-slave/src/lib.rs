//! The generic FMI 2.0 co-simulation slave layer shared by this project's FMUs (the vehicle and the agents): the
//! C API with its pointer checks and panic guards ([`api`]), the call-sequence state machine and the value access
//! checked against a variable table ([`instance`], [`table`]), logging by the standard's categories
//! ([`logging`]), saved and serialized states ([`state`]) and the registry of live handles ([`registry`]). A
//! model implements [`instance::Model`] and exports the C API with [`export_fmi2!`], and the FMI 3.0 co-simulation
//! API over the same machinery ([`api3`], [`layout`]: 3.0 arrays over the table's scalars) with [`export_fmi3!`].

pub mod api;
pub mod api3;
pub mod guid;
pub mod instance;
pub mod layout;
pub mod logging;
pub mod registry;
pub mod state;
pub mod table;
pub mod types;

pub use instance::{Model, Refusal, Stepped};
pub use layout::{Dependencies, Layout3, Spec3};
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

/// Exports the 75 `fmi3*` functions that the FMI 3.0 headers (fmi3Functions.h) declare, as the standard asks of
/// every FMU whatever it supports, for the model type `$model`: co-simulation over [`api3`], the rest refused with
/// `fmi3Error` and a log line. One invocation per FMU library, beside [`export_fmi2!`] for the same model: both
/// APIs serve the same instances' machinery (an instance answers only the API that made it).
#[macro_export]
macro_rules! export_fmi3 {
    ($model:ty) => {
        #[doc(hidden)]
        pub type __Fmi3Model = $model;
        #[doc(hidden)]
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub mod __fmi3_exports {
            use super::__Fmi3Model as M;
            use std::ffi::c_char;
            use $crate::types::*;

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetVersion() -> *const c_char {
                $crate::api3::fmi3GetVersion::<M>()
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetDebugLogging(
                c: fmi3Instance,
                logging_on: u8,
                n_categories: usize,
                categories: *const fmi3String,
            ) -> fmi3Status {
                $crate::api3::fmi3SetDebugLogging::<M>(c, logging_on, n_categories, categories)
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateModelExchange(
                name: fmi3String,
                token: fmi3String,
                resources: fmi3String,
                visible: u8,
                logging_on: u8,
                env: fmi3InstanceEnvironment,
                log: fmi3LogMessageCallback,
            ) -> fmi3Instance {
                $crate::api3::fmi3InstantiateModelExchange::<M>(
                    name, token, resources, visible, logging_on, env, log,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
                name: fmi3String,
                token: fmi3String,
                resources: fmi3String,
                visible: u8,
                logging_on: u8,
                event_mode_used: u8,
                early_return_allowed: u8,
                required: *const fmi3ValueReference,
                n_required: usize,
                env: fmi3InstanceEnvironment,
                log: fmi3LogMessageCallback,
                intermediate: fmi3IntermediateUpdateCallback,
            ) -> fmi3Instance {
                $crate::api3::fmi3InstantiateCoSimulation::<M>(
                    name,
                    token,
                    resources,
                    visible,
                    logging_on,
                    event_mode_used,
                    early_return_allowed,
                    required,
                    n_required,
                    env,
                    log,
                    intermediate,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
                name: fmi3String,
                token: fmi3String,
                resources: fmi3String,
                visible: u8,
                logging_on: u8,
                env: fmi3InstanceEnvironment,
                log: fmi3LogMessageCallback,
                clock_update: fmi3ClockUpdateCallback,
                lock: fmi3LockPreemptionCallback,
                unlock: fmi3UnlockPreemptionCallback,
            ) -> fmi3Instance {
                $crate::api3::fmi3InstantiateScheduledExecution::<M>(
                    name,
                    token,
                    resources,
                    visible,
                    logging_on,
                    env,
                    log,
                    clock_update,
                    lock,
                    unlock,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeInstance(c: fmi3Instance) {
                $crate::api3::fmi3FreeInstance::<M>(c)
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterInitializationMode(
                c: fmi3Instance,
                tolerance_defined: u8,
                tolerance: fmi3Float64,
                start_time: fmi3Float64,
                stop_time_defined: u8,
                stop_time: fmi3Float64,
            ) -> fmi3Status {
                $crate::api3::fmi3EnterInitializationMode::<M>(
                    c,
                    tolerance_defined,
                    tolerance,
                    start_time,
                    stop_time_defined,
                    stop_time,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3ExitInitializationMode(c: fmi3Instance) -> fmi3Status {
                $crate::api3::fmi3ExitInitializationMode::<M>(c)
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterEventMode(c: fmi3Instance) -> fmi3Status {
                $crate::api3::unsupported::<M>(
                    c,
                    "fmi3EnterEventMode",
                    $crate::api3::reasons::EVENT_MODE,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3Terminate(c: fmi3Instance) -> fmi3Status {
                $crate::api3::fmi3Terminate::<M>(c)
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3Reset(c: fmi3Instance) -> fmi3Status {
                $crate::api3::fmi3Reset::<M>(c)
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetFloat64(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                values: *mut fmi3Float64,
                n_values: usize,
            ) -> fmi3Status {
                $crate::api3::fmi3GetFloat64::<M>(c, vr, nvr, values, n_values)
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetFloat64(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                values: *const fmi3Float64,
                n_values: usize,
            ) -> fmi3Status {
                $crate::api3::fmi3SetFloat64::<M>(c, vr, nvr, values, n_values)
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetInt32(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                values: *mut fmi3Int32,
                n_values: usize,
            ) -> fmi3Status {
                $crate::api3::fmi3GetInt32::<M>(c, vr, nvr, values, n_values)
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetInt32(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                values: *const fmi3Int32,
                n_values: usize,
            ) -> fmi3Status {
                $crate::api3::fmi3SetInt32::<M>(c, vr, nvr, values, n_values)
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetBoolean(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                values: *mut fmi3Boolean,
                n_values: usize,
            ) -> fmi3Status {
                $crate::api3::fmi3GetBoolean::<M>(c, vr, nvr, values, n_values)
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetBoolean(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                values: *const fmi3Boolean,
                n_values: usize,
            ) -> fmi3Status {
                $crate::api3::fmi3SetBoolean::<M>(c, vr, nvr, values, n_values)
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetString(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                values: *mut fmi3String,
                n_values: usize,
            ) -> fmi3Status {
                $crate::api3::fmi3GetString::<M>(c, vr, nvr, values, n_values)
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetString(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                values: *const fmi3String,
                n_values: usize,
            ) -> fmi3Status {
                $crate::api3::fmi3SetString::<M>(c, vr, nvr, values, n_values)
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetFloat32(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                _values: *mut f32,
                _n_values: usize,
            ) -> fmi3Status {
                $crate::api3::other_type::<M>(
                    c,
                    "fmi3GetFloat32",
                    "Float32",
                    vr,
                    nvr,
                    $crate::instance::allowed::GET,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetFloat32(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                _values: *const f32,
                _n_values: usize,
            ) -> fmi3Status {
                $crate::api3::other_type::<M>(
                    c,
                    "fmi3SetFloat32",
                    "Float32",
                    vr,
                    nvr,
                    $crate::instance::allowed::SET,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetInt8(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                _values: *mut i8,
                _n_values: usize,
            ) -> fmi3Status {
                $crate::api3::other_type::<M>(
                    c,
                    "fmi3GetInt8",
                    "Int8",
                    vr,
                    nvr,
                    $crate::instance::allowed::GET,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetInt8(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                _values: *const i8,
                _n_values: usize,
            ) -> fmi3Status {
                $crate::api3::other_type::<M>(
                    c,
                    "fmi3SetInt8",
                    "Int8",
                    vr,
                    nvr,
                    $crate::instance::allowed::SET,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetUInt8(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                _values: *mut u8,
                _n_values: usize,
            ) -> fmi3Status {
                $crate::api3::other_type::<M>(
                    c,
                    "fmi3GetUInt8",
                    "UInt8",
                    vr,
                    nvr,
                    $crate::instance::allowed::GET,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetUInt8(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                _values: *const u8,
                _n_values: usize,
            ) -> fmi3Status {
                $crate::api3::other_type::<M>(
                    c,
                    "fmi3SetUInt8",
                    "UInt8",
                    vr,
                    nvr,
                    $crate::instance::allowed::SET,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetInt16(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                _values: *mut i16,
                _n_values: usize,
            ) -> fmi3Status {
                $crate::api3::other_type::<M>(
                    c,
                    "fmi3GetInt16",
                    "Int16",
                    vr,
                    nvr,
                    $crate::instance::allowed::GET,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetInt16(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                _values: *const i16,
                _n_values: usize,
            ) -> fmi3Status {
                $crate::api3::other_type::<M>(
                    c,
                    "fmi3SetInt16",
                    "Int16",
                    vr,
                    nvr,
                    $crate::instance::allowed::SET,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetUInt16(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                _values: *mut u16,
                _n_values: usize,
            ) -> fmi3Status {
                $crate::api3::other_type::<M>(
                    c,
                    "fmi3GetUInt16",
                    "UInt16",
                    vr,
                    nvr,
                    $crate::instance::allowed::GET,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetUInt16(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                _values: *const u16,
                _n_values: usize,
            ) -> fmi3Status {
                $crate::api3::other_type::<M>(
                    c,
                    "fmi3SetUInt16",
                    "UInt16",
                    vr,
                    nvr,
                    $crate::instance::allowed::SET,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetUInt32(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                _values: *mut u32,
                _n_values: usize,
            ) -> fmi3Status {
                $crate::api3::other_type::<M>(
                    c,
                    "fmi3GetUInt32",
                    "UInt32",
                    vr,
                    nvr,
                    $crate::instance::allowed::GET,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetUInt32(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                _values: *const u32,
                _n_values: usize,
            ) -> fmi3Status {
                $crate::api3::other_type::<M>(
                    c,
                    "fmi3SetUInt32",
                    "UInt32",
                    vr,
                    nvr,
                    $crate::instance::allowed::SET,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetInt64(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                _values: *mut i64,
                _n_values: usize,
            ) -> fmi3Status {
                $crate::api3::other_type::<M>(
                    c,
                    "fmi3GetInt64",
                    "Int64",
                    vr,
                    nvr,
                    $crate::instance::allowed::GET,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetInt64(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                _values: *const i64,
                _n_values: usize,
            ) -> fmi3Status {
                $crate::api3::other_type::<M>(
                    c,
                    "fmi3SetInt64",
                    "Int64",
                    vr,
                    nvr,
                    $crate::instance::allowed::SET,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetUInt64(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                _values: *mut u64,
                _n_values: usize,
            ) -> fmi3Status {
                $crate::api3::other_type::<M>(
                    c,
                    "fmi3GetUInt64",
                    "UInt64",
                    vr,
                    nvr,
                    $crate::instance::allowed::GET,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetUInt64(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                _values: *const u64,
                _n_values: usize,
            ) -> fmi3Status {
                $crate::api3::other_type::<M>(
                    c,
                    "fmi3SetUInt64",
                    "UInt64",
                    vr,
                    nvr,
                    $crate::instance::allowed::SET,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetBinary(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                _sizes: *mut usize,
                _values: *mut fmi3Binary,
                _n_values: usize,
            ) -> fmi3Status {
                $crate::api3::other_type::<M>(
                    c,
                    "fmi3GetBinary",
                    "Binary",
                    vr,
                    nvr,
                    $crate::instance::allowed::GET,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetBinary(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                _sizes: *const usize,
                _values: *const fmi3Binary,
                _n_values: usize,
            ) -> fmi3Status {
                $crate::api3::other_type::<M>(
                    c,
                    "fmi3SetBinary",
                    "Binary",
                    vr,
                    nvr,
                    $crate::instance::allowed::SET,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetClock(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                _values: *mut fmi3Clock,
            ) -> fmi3Status {
                $crate::api3::other_type::<M>(
                    c,
                    "fmi3GetClock",
                    "Clock",
                    vr,
                    nvr,
                    $crate::instance::allowed::GET,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetClock(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                _values: *const fmi3Clock,
            ) -> fmi3Status {
                $crate::api3::other_type::<M>(
                    c,
                    "fmi3SetClock",
                    "Clock",
                    vr,
                    nvr,
                    $crate::instance::allowed::SET,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
                c: fmi3Instance,
                vr: fmi3ValueReference,
                n: *mut usize,
            ) -> fmi3Status {
                $crate::api3::fmi3GetNumberOfVariableDependencies::<M>(c, vr, n)
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetVariableDependencies(
                c: fmi3Instance,
                dependent: fmi3ValueReference,
                dependent_elements: *mut usize,
                independents: *mut fmi3ValueReference,
                independent_elements: *mut usize,
                kinds: *mut fmi3DependencyKind,
                n: usize,
            ) -> fmi3Status {
                $crate::api3::fmi3GetVariableDependencies::<M>(
                    c,
                    dependent,
                    dependent_elements,
                    independents,
                    independent_elements,
                    kinds,
                    n,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetFMUState(
                c: fmi3Instance,
                state: *mut fmi3FMUState,
            ) -> fmi3Status {
                $crate::api3::fmi3GetFMUState::<M>(c, state)
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetFMUState(
                c: fmi3Instance,
                state: fmi3FMUState,
            ) -> fmi3Status {
                $crate::api3::fmi3SetFMUState::<M>(c, state)
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeFMUState(
                c: fmi3Instance,
                state: *mut fmi3FMUState,
            ) -> fmi3Status {
                $crate::api3::fmi3FreeFMUState::<M>(c, state)
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
                c: fmi3Instance,
                state: fmi3FMUState,
                size: *mut usize,
            ) -> fmi3Status {
                $crate::api3::fmi3SerializedFMUStateSize::<M>(c, state, size)
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializeFMUState(
                c: fmi3Instance,
                state: fmi3FMUState,
                bytes: *mut fmi3Byte,
                size: usize,
            ) -> fmi3Status {
                $crate::api3::fmi3SerializeFMUState::<M>(c, state, bytes, size)
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3DeserializeFMUState(
                c: fmi3Instance,
                bytes: *const fmi3Byte,
                size: usize,
                state: *mut fmi3FMUState,
            ) -> fmi3Status {
                $crate::api3::fmi3DeserializeFMUState::<M>(c, bytes, size, state)
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
                c: fmi3Instance,
                _unknowns: *const fmi3ValueReference,
                _n_unknowns: usize,
                _knowns: *const fmi3ValueReference,
                _n_knowns: usize,
                _seed: *const fmi3Float64,
                _n_seed: usize,
                _sensitivity: *mut fmi3Float64,
                _n_sensitivity: usize,
            ) -> fmi3Status {
                $crate::api3::unsupported::<M>(
                    c,
                    "fmi3GetDirectionalDerivative",
                    $crate::api3::reasons::DERIVATIVES,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetAdjointDerivative(
                c: fmi3Instance,
                _unknowns: *const fmi3ValueReference,
                _n_unknowns: usize,
                _knowns: *const fmi3ValueReference,
                _n_knowns: usize,
                _seed: *const fmi3Float64,
                _n_seed: usize,
                _sensitivity: *mut fmi3Float64,
                _n_sensitivity: usize,
            ) -> fmi3Status {
                $crate::api3::unsupported::<M>(
                    c,
                    "fmi3GetAdjointDerivative",
                    $crate::api3::reasons::DERIVATIVES,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterConfigurationMode(c: fmi3Instance) -> fmi3Status {
                $crate::api3::unsupported::<M>(
                    c,
                    "fmi3EnterConfigurationMode",
                    $crate::api3::reasons::CONFIGURATION,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3ExitConfigurationMode(c: fmi3Instance) -> fmi3Status {
                $crate::api3::unsupported::<M>(
                    c,
                    "fmi3ExitConfigurationMode",
                    $crate::api3::reasons::CONFIGURATION,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetIntervalDecimal(
                c: fmi3Instance,
                _vr: *const fmi3ValueReference,
                _nvr: usize,
                _intervals: *mut fmi3Float64,
                _qualifiers: *mut fmi3IntervalQualifier,
            ) -> fmi3Status {
                $crate::api3::unsupported::<M>(
                    c,
                    "fmi3GetIntervalDecimal",
                    $crate::api3::reasons::CLOCKS,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetIntervalFraction(
                c: fmi3Instance,
                _vr: *const fmi3ValueReference,
                _nvr: usize,
                _counters: *mut u64,
                _resolutions: *mut u64,
                _qualifiers: *mut fmi3IntervalQualifier,
            ) -> fmi3Status {
                $crate::api3::unsupported::<M>(
                    c,
                    "fmi3GetIntervalFraction",
                    $crate::api3::reasons::CLOCKS,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetShiftDecimal(
                c: fmi3Instance,
                _vr: *const fmi3ValueReference,
                _nvr: usize,
                _shifts: *mut fmi3Float64,
            ) -> fmi3Status {
                $crate::api3::unsupported::<M>(
                    c,
                    "fmi3GetShiftDecimal",
                    $crate::api3::reasons::CLOCKS,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetShiftFraction(
                c: fmi3Instance,
                _vr: *const fmi3ValueReference,
                _nvr: usize,
                _counters: *mut u64,
                _resolutions: *mut u64,
            ) -> fmi3Status {
                $crate::api3::unsupported::<M>(
                    c,
                    "fmi3GetShiftFraction",
                    $crate::api3::reasons::CLOCKS,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetIntervalDecimal(
                c: fmi3Instance,
                _vr: *const fmi3ValueReference,
                _nvr: usize,
                _intervals: *const fmi3Float64,
            ) -> fmi3Status {
                $crate::api3::unsupported::<M>(
                    c,
                    "fmi3SetIntervalDecimal",
                    $crate::api3::reasons::CLOCKS,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetIntervalFraction(
                c: fmi3Instance,
                _vr: *const fmi3ValueReference,
                _nvr: usize,
                _counters: *const u64,
                _resolutions: *const u64,
            ) -> fmi3Status {
                $crate::api3::unsupported::<M>(
                    c,
                    "fmi3SetIntervalFraction",
                    $crate::api3::reasons::CLOCKS,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetShiftDecimal(
                c: fmi3Instance,
                _vr: *const fmi3ValueReference,
                _nvr: usize,
                _shifts: *const fmi3Float64,
            ) -> fmi3Status {
                $crate::api3::unsupported::<M>(
                    c,
                    "fmi3SetShiftDecimal",
                    $crate::api3::reasons::CLOCKS,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetShiftFraction(
                c: fmi3Instance,
                _vr: *const fmi3ValueReference,
                _nvr: usize,
                _counters: *const u64,
                _resolutions: *const u64,
            ) -> fmi3Status {
                $crate::api3::unsupported::<M>(
                    c,
                    "fmi3SetShiftFraction",
                    $crate::api3::reasons::CLOCKS,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(c: fmi3Instance) -> fmi3Status {
                $crate::api3::unsupported::<M>(
                    c,
                    "fmi3EvaluateDiscreteStates",
                    $crate::api3::reasons::DISCRETE_STATES,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
                c: fmi3Instance,
                _discrete_states_need_update: *mut fmi3Boolean,
                _terminate_simulation: *mut fmi3Boolean,
                _nominals_changed: *mut fmi3Boolean,
                _values_changed: *mut fmi3Boolean,
                _next_event_time_defined: *mut fmi3Boolean,
                _next_event_time: *mut fmi3Float64,
            ) -> fmi3Status {
                $crate::api3::unsupported::<M>(
                    c,
                    "fmi3UpdateDiscreteStates",
                    $crate::api3::reasons::DISCRETE_STATES,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(c: fmi3Instance) -> fmi3Status {
                $crate::api3::unsupported::<M>(
                    c,
                    "fmi3EnterContinuousTimeMode",
                    $crate::api3::reasons::MODEL_EXCHANGE,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
                c: fmi3Instance,
                _no_set_prior: u8,
                _enter_event_mode: *mut fmi3Boolean,
                _terminate_simulation: *mut fmi3Boolean,
            ) -> fmi3Status {
                $crate::api3::unsupported::<M>(
                    c,
                    "fmi3CompletedIntegratorStep",
                    $crate::api3::reasons::MODEL_EXCHANGE,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetTime(
                c: fmi3Instance,
                _time: fmi3Float64,
            ) -> fmi3Status {
                $crate::api3::unsupported::<M>(
                    c,
                    "fmi3SetTime",
                    $crate::api3::reasons::MODEL_EXCHANGE,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetContinuousStates(
                c: fmi3Instance,
                _states: *const fmi3Float64,
                _n: usize,
            ) -> fmi3Status {
                $crate::api3::unsupported::<M>(
                    c,
                    "fmi3SetContinuousStates",
                    $crate::api3::reasons::MODEL_EXCHANGE,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(
                c: fmi3Instance,
                _values: *mut fmi3Float64,
                _n: usize,
            ) -> fmi3Status {
                $crate::api3::unsupported::<M>(
                    c,
                    "fmi3GetContinuousStateDerivatives",
                    $crate::api3::reasons::MODEL_EXCHANGE,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetEventIndicators(
                c: fmi3Instance,
                _values: *mut fmi3Float64,
                _n: usize,
            ) -> fmi3Status {
                $crate::api3::unsupported::<M>(
                    c,
                    "fmi3GetEventIndicators",
                    $crate::api3::reasons::MODEL_EXCHANGE,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetContinuousStates(
                c: fmi3Instance,
                _values: *mut fmi3Float64,
                _n: usize,
            ) -> fmi3Status {
                $crate::api3::unsupported::<M>(
                    c,
                    "fmi3GetContinuousStates",
                    $crate::api3::reasons::MODEL_EXCHANGE,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(
                c: fmi3Instance,
                _values: *mut fmi3Float64,
                _n: usize,
            ) -> fmi3Status {
                $crate::api3::unsupported::<M>(
                    c,
                    "fmi3GetNominalsOfContinuousStates",
                    $crate::api3::reasons::MODEL_EXCHANGE,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(
                c: fmi3Instance,
                _n: *mut usize,
            ) -> fmi3Status {
                $crate::api3::unsupported::<M>(
                    c,
                    "fmi3GetNumberOfEventIndicators",
                    $crate::api3::reasons::MODEL_EXCHANGE,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(
                c: fmi3Instance,
                _n: *mut usize,
            ) -> fmi3Status {
                $crate::api3::unsupported::<M>(
                    c,
                    "fmi3GetNumberOfContinuousStates",
                    $crate::api3::reasons::MODEL_EXCHANGE,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterStepMode(c: fmi3Instance) -> fmi3Status {
                $crate::api3::unsupported::<M>(
                    c,
                    "fmi3EnterStepMode",
                    $crate::api3::reasons::EVENT_MODE,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetOutputDerivatives(
                c: fmi3Instance,
                _vr: *const fmi3ValueReference,
                _nvr: usize,
                _orders: *const fmi3Int32,
                _values: *mut fmi3Float64,
                _n_values: usize,
            ) -> fmi3Status {
                $crate::api3::fmi3GetOutputDerivatives::<M>(c)
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3DoStep(
                c: fmi3Instance,
                current_communication_point: fmi3Float64,
                communication_step_size: fmi3Float64,
                no_set_fmu_state_prior: u8,
                event_handling_needed: *mut fmi3Boolean,
                terminate_simulation: *mut fmi3Boolean,
                early_return: *mut fmi3Boolean,
                last_successful_time: *mut fmi3Float64,
            ) -> fmi3Status {
                $crate::api3::fmi3DoStep::<M>(
                    c,
                    current_communication_point,
                    communication_step_size,
                    no_set_fmu_state_prior,
                    event_handling_needed,
                    terminate_simulation,
                    early_return,
                    last_successful_time,
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3ActivateModelPartition(
                c: fmi3Instance,
                _clock: fmi3ValueReference,
                _time: fmi3Float64,
            ) -> fmi3Status {
                $crate::api3::unsupported::<M>(
                    c,
                    "fmi3ActivateModelPartition",
                    $crate::api3::reasons::SCHEDULED,
                )
            }
        }
    };
}
