//! A small FMI 2.0 co-simulation importer: extracts a `.fmu`, loads its shared library with `dlopen`,
//! resolves every common and co-simulation function, and wraps an instance in a Rust type that collects the
//! FMU's log messages. It returns the FMU's raw status codes, so callers (the FMU's own tests and the policy
//! runtime) can check exactly what the FMU answered.

use model_description::ModelDescription;
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::path::{Path, PathBuf};
use std::sync::Mutex;

pub mod archive;

pub type Component = *mut c_void;
pub type FmuState = *mut c_void;
pub type ValueReference = u32;

/// `fmi2Status` values.
pub mod status {
    pub const OK: i32 = 0;
    pub const WARNING: i32 = 1;
    pub const DISCARD: i32 = 2;
    pub const ERROR: i32 = 3;
    pub const FATAL: i32 = 4;
    pub const PENDING: i32 = 5;
}

/// `fmi2StatusKind` values.
pub mod status_kind {
    pub const DO_STEP: i32 = 0;
    pub const PENDING: i32 = 1;
    pub const LAST_SUCCESSFUL_TIME: i32 = 2;
    pub const TERMINATED: i32 = 3;
}

pub const CO_SIMULATION: c_int = 1;

type Logger =
    unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char, ...);

#[repr(C)]
pub struct CallbackFunctions {
    pub logger: Option<Logger>,
    pub allocate_memory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    pub free_memory: Option<unsafe extern "C" fn(*mut c_void)>,
    pub step_finished: Option<unsafe extern "C" fn(*mut c_void, c_int)>,
    pub component_environment: *mut c_void,
}

extern "C" {
    fn fmi_import_set_fallback(
        sink: unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char),
    );
    fn fmi_import_logger(
        env: *mut c_void,
        instance: *const c_char,
        status: c_int,
        category: *const c_char,
        format: *const c_char,
        ...
    );
}

macro_rules! functions {
    ($($name:ident : fn($($arg:ty),*) $(-> $ret:ty)?;)*) => {
        /// Every FMI 2.0 common and co-simulation function, resolved at load time.
        #[allow(non_snake_case)]
        pub struct Functions {
            $(pub $name: unsafe extern "C" fn($($arg),*) $(-> $ret)?,)*
        }

        impl Functions {
            unsafe fn resolve(handle: *mut c_void) -> Result<Functions, String> {
                Ok(Functions {
                    $($name: {
                        let name = concat!(stringify!($name), "\0");
                        let sym = libc::dlsym(handle, name.as_ptr() as *const c_char);
                        if sym.is_null() {
                            return Err(format!("the library does not export {}", stringify!($name)));
                        }
                        std::mem::transmute::<*mut c_void, unsafe extern "C" fn($($arg),*) $(-> $ret)?>(sym)
                    },)*
                })
            }
        }
    };
}

functions! {
    fmi2GetTypesPlatform: fn() -> *const c_char;
    fmi2GetVersion: fn() -> *const c_char;
    fmi2SetDebugLogging: fn(Component, c_int, usize, *const *const c_char) -> c_int;
    fmi2Instantiate: fn(*const c_char, c_int, *const c_char, *const c_char, *const CallbackFunctions, c_int, c_int) -> Component;
    fmi2FreeInstance: fn(Component);
    fmi2SetupExperiment: fn(Component, c_int, f64, f64, c_int, f64) -> c_int;
    fmi2EnterInitializationMode: fn(Component) -> c_int;
    fmi2ExitInitializationMode: fn(Component) -> c_int;
    fmi2Terminate: fn(Component) -> c_int;
    fmi2Reset: fn(Component) -> c_int;
    fmi2GetReal: fn(Component, *const u32, usize, *mut f64) -> c_int;
    fmi2GetInteger: fn(Component, *const u32, usize, *mut c_int) -> c_int;
    fmi2GetBoolean: fn(Component, *const u32, usize, *mut c_int) -> c_int;
    fmi2GetString: fn(Component, *const u32, usize, *mut *const c_char) -> c_int;
    fmi2SetReal: fn(Component, *const u32, usize, *const f64) -> c_int;
    fmi2SetInteger: fn(Component, *const u32, usize, *const c_int) -> c_int;
    fmi2SetBoolean: fn(Component, *const u32, usize, *const c_int) -> c_int;
    fmi2SetString: fn(Component, *const u32, usize, *const *const c_char) -> c_int;
    fmi2GetFMUstate: fn(Component, *mut FmuState) -> c_int;
    fmi2SetFMUstate: fn(Component, FmuState) -> c_int;
    fmi2FreeFMUstate: fn(Component, *mut FmuState) -> c_int;
    fmi2SerializedFMUstateSize: fn(Component, FmuState, *mut usize) -> c_int;
    fmi2SerializeFMUstate: fn(Component, FmuState, *mut c_char, usize) -> c_int;
    fmi2DeSerializeFMUstate: fn(Component, *const c_char, usize, *mut FmuState) -> c_int;
    fmi2GetDirectionalDerivative: fn(Component, *const u32, usize, *const u32, usize, *const f64, *mut f64) -> c_int;
    fmi2SetRealInputDerivatives: fn(Component, *const u32, usize, *const c_int, *const f64) -> c_int;
    fmi2GetRealOutputDerivatives: fn(Component, *const u32, usize, *const c_int, *mut f64) -> c_int;
    fmi2DoStep: fn(Component, f64, f64, c_int) -> c_int;
    fmi2CancelStep: fn(Component) -> c_int;
    fmi2GetStatus: fn(Component, c_int, *mut c_int) -> c_int;
    fmi2GetRealStatus: fn(Component, c_int, *mut f64) -> c_int;
    fmi2GetIntegerStatus: fn(Component, c_int, *mut c_int) -> c_int;
    fmi2GetBooleanStatus: fn(Component, c_int, *mut c_int) -> c_int;
    fmi2GetStringStatus: fn(Component, c_int, *mut *const c_char) -> c_int;
}

/// A loaded FMU shared library; unloaded when dropped.
pub struct Library {
    handle: *mut c_void,
    pub functions: Functions,
    /// `file://.../resources/` of the FMU the library sits in (`<fmu>/binaries/linux64/<id>.so`).
    resource_location: CString,
}

// The library handle and function pointers may be used from any thread; instances are not shared.
unsafe impl Send for Library {}
unsafe impl Sync for Library {}

impl Library {
    pub fn load(path: &Path) -> Result<Library, String> {
        let c_path = CString::new(path.as_os_str().as_encoded_bytes())
            .map_err(|_| format!("{}: the path has a NUL byte", path.display()))?;
        // SAFETY: dlopen with a valid C string; the result is checked.
        let handle = unsafe { libc::dlopen(c_path.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL) };
        if handle.is_null() {
            // SAFETY: dlerror returns a thread-local message or NULL.
            let why = unsafe {
                let e = libc::dlerror();
                if e.is_null() {
                    "unknown error".to_string()
                } else {
                    CStr::from_ptr(e).to_string_lossy().into_owned()
                }
            };
            return Err(format!("cannot load {}: {why}", path.display()));
        }
        // SAFETY: a valid handle.
        match unsafe { Functions::resolve(handle) } {
            Ok(functions) => Ok(Library {
                handle,
                functions,
                resource_location: resource_location(path),
            }),
            Err(e) => {
                // SAFETY: the handle came from dlopen and is closed once.
                unsafe { libc::dlclose(handle) };
                Err(format!("{}: {e}", path.display()))
            }
        }
    }
}

/// The FMU's `resources/` folder as a percent-encoded file URI, from the library's place in an extracted FMU (the
/// FMU's own folder if the library is not in one). Made absolute without resolving symbolic links: the resources
/// are the extraction folder's, wherever a link would point.
fn resource_location(library: &Path) -> CString {
    let absolute = std::path::absolute(library).unwrap_or_else(|_| library.to_owned());
    let fmu_dir = absolute
        .parent()
        .and_then(Path::parent)
        .filter(|d| d.file_name().is_some_and(|n| n == "binaries"))
        .and_then(Path::parent)
        .map(Path::to_owned)
        .unwrap_or_else(|| absolute.parent().map(Path::to_owned).unwrap_or_default());
    CString::new(archive::file_uri(&fmu_dir.join("resources/"))).unwrap_or_default()
}

impl Library {
    /// The `fmuResourceLocation` this library's instances receive.
    pub fn resource_location(&self) -> &str {
        self.resource_location.to_str().unwrap_or_default()
    }
}

impl Drop for Library {
    fn drop(&mut self) {
        // SAFETY: the handle came from dlopen; instances borrow the library, so none outlives it.
        unsafe { libc::dlclose(self.handle) };
    }
}

/// An extracted FMU: its model description and the path of its linux64 binary.
pub struct Fmu {
    pub dir: PathBuf,
    pub model_description: ModelDescription,
    pub library_path: PathBuf,
}

impl Fmu {
    /// Unpacks `fmu` into `dir` (new, or an empty folder) and reads its model description. The archive is
    /// checked first and unpacked whole or not at all (see [`archive`]): links, entries outside the folder and
    /// archives past [`archive::MAX_UNPACKED_BYTES`] are refused.
    pub fn extract(fmu: &Path, dir: &Path) -> Result<Fmu, String> {
        Fmu::extract_with_limit(fmu, dir, archive::MAX_UNPACKED_BYTES)
    }

    /// [`Fmu::extract`] with another limit on the unpacked size.
    pub fn extract_with_limit(fmu: &Path, dir: &Path, limit: u64) -> Result<Fmu, String> {
        archive::unpack(fmu, dir, limit)?;
        Fmu::open_dir(dir)
    }

    /// An already extracted FMU.
    pub fn open_dir(dir: &Path) -> Result<Fmu, String> {
        let md = model_description::read(&dir.join("modelDescription.xml"))?;
        let id = md
            .model_identifier()
            .ok_or("the FMU offers no co-simulation")?
            .to_owned();
        Ok(Fmu {
            dir: dir.to_owned(),
            library_path: dir
                .join("binaries")
                .join("linux64")
                .join(format!("{id}.so")),
            model_description: md,
        })
    }

    /// The value reference of the variable called `name`.
    pub fn vr(&self, name: &str) -> Result<ValueReference, String> {
        self.model_description
            .variable(name)
            .map(|v| v.value_reference)
            .ok_or_else(|| format!("the FMU has no variable {name:?}"))
    }
}

/// One log message from the FMU.
#[derive(Clone, Debug, PartialEq)]
pub struct LogRecord {
    pub status: i32,
    pub category: String,
    pub message: String,
}

/// Read by the C shim: `struct fmi_import_env` in csrc/logger.c.
#[repr(C)]
#[allow(dead_code)]
struct Environment {
    sink: unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char),
    user: *mut c_void,
}

unsafe extern "C" fn collect(
    user: *mut c_void,
    _instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    let log = &*(user as *const Mutex<Vec<LogRecord>>);
    let text = |p: *const c_char| {
        if p.is_null() {
            String::new()
        } else {
            CStr::from_ptr(p).to_string_lossy().into_owned()
        }
    };
    if let Ok(mut log) = log.lock() {
        log.push(LogRecord {
            status,
            category: text(category),
            message: text(message),
        });
    }
}

thread_local! {
    /// The log of the instance being instantiated on this thread (NULL outside `Instance::new`): where a message
    /// logged with a NULL component environment goes. A `Cell` of a raw pointer: no destructor.
    static INSTANTIATING: std::cell::Cell<*const Mutex<Vec<LogRecord>>> =
        const { std::cell::Cell::new(std::ptr::null()) };
}

/// The sink of messages logged with a NULL component environment: the log of the instance being instantiated
/// on this thread, else standard error (with the instance name the FMU gave).
unsafe extern "C" fn fallback(
    _user: *mut c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    let log = INSTANTIATING.with(|c| c.get());
    if !log.is_null() {
        collect(log as *mut c_void, instance, status, category, message);
        return;
    }
    let text = |p: *const c_char| {
        if p.is_null() {
            String::new()
        } else {
            CStr::from_ptr(p).to_string_lossy().into_owned()
        }
    };
    eprintln!(
        "{} [{}, status {status}]: {}",
        text(instance),
        text(category),
        text(message)
    );
}

/// Clears `INSTANTIATING` when `Instance::new` leaves, by any path.
struct ClearOnDrop;

impl Drop for ClearOnDrop {
    fn drop(&mut self) {
        INSTANTIATING.with(|c| c.set(std::ptr::null()));
    }
}

/// A live instance; freed when dropped.
pub struct Instance<'a> {
    pub lib: &'a Library,
    pub component: Component,
    // Boxed so that the pointers handed to the FMU stay put.
    _callbacks: Box<CallbackFunctions>,
    _environment: Box<Environment>,
    log: Box<Mutex<Vec<LogRecord>>>,
}

// An FMI instance may move between threads as long as its calls do not overlap, which `&mut self` ensures.
unsafe impl Send for Instance<'_> {}

impl<'a> Instance<'a> {
    pub fn new(
        lib: &'a Library,
        name: &str,
        guid: &str,
        logging_on: bool,
    ) -> Result<Instance<'a>, String> {
        let log: Box<Mutex<Vec<LogRecord>>> = Box::default();
        let mut environment = Box::new(Environment {
            sink: collect,
            user: &*log as *const Mutex<Vec<LogRecord>> as *mut c_void,
        });
        let callbacks = Box::new(CallbackFunctions {
            logger: Some(fmi_import_logger),
            allocate_memory: Some(libc::calloc),
            free_memory: Some(libc::free),
            step_finished: None,
            component_environment: &mut *environment as *mut Environment as *mut c_void,
        });
        let name_c = CString::new(name).map_err(|_| "the instance name has a NUL byte")?;
        let guid_c = CString::new(guid).map_err(|_| "the GUID has a NUL byte")?;
        // SAFETY: valid C strings and callbacks that outlive the instance; the fallback sink is a plain function.
        let component = unsafe {
            fmi_import_set_fallback(fallback);
            INSTANTIATING.with(|c| c.set(&*log));
            let _clear = ClearOnDrop;
            (lib.functions.fmi2Instantiate)(
                name_c.as_ptr(),
                CO_SIMULATION,
                guid_c.as_ptr(),
                lib.resource_location.as_ptr(),
                &*callbacks,
                0,
                logging_on as c_int,
            )
        };
        if component.is_null() {
            let why = log
                .lock()
                .map(|l| {
                    l.iter()
                        .map(|r| r.message.clone())
                        .collect::<Vec<_>>()
                        .join("; ")
                })
                .unwrap_or_default();
            return Err(format!("fmi2Instantiate failed: {why}"));
        }
        Ok(Instance {
            lib,
            component,
            _callbacks: callbacks,
            _environment: environment,
            log,
        })
    }

    fn f(&self) -> &Functions {
        &self.lib.functions
    }

    /// The messages logged so far, removed from the instance's log.
    pub fn take_log(&self) -> Vec<LogRecord> {
        self.log
            .lock()
            .map(|mut l| std::mem::take(&mut *l))
            .unwrap_or_default()
    }

    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> i32 {
        unsafe {
            (self.f().fmi2SetupExperiment)(
                self.component,
                0,
                0.0,
                start,
                stop.is_some() as c_int,
                stop.unwrap_or(0.0),
            )
        }
    }

    pub fn enter_initialization_mode(&mut self) -> i32 {
        unsafe { (self.f().fmi2EnterInitializationMode)(self.component) }
    }

    pub fn exit_initialization_mode(&mut self) -> i32 {
        unsafe { (self.f().fmi2ExitInitializationMode)(self.component) }
    }

    /// Setup, enter and exit initialization in one go, with `set` run while in initialization mode.
    pub fn initialize(
        &mut self,
        start: f64,
        stop: Option<f64>,
        set: impl FnOnce(&mut Self) -> i32,
    ) -> i32 {
        let codes = [
            self.setup_experiment(start, stop),
            self.enter_initialization_mode(),
            set(self),
            self.exit_initialization_mode(),
        ];
        codes.into_iter().max().unwrap_or(status::OK)
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> i32 {
        unsafe { (self.f().fmi2DoStep)(self.component, t, h, 1) }
    }

    pub fn terminate(&mut self) -> i32 {
        unsafe { (self.f().fmi2Terminate)(self.component) }
    }

    pub fn reset(&mut self) -> i32 {
        unsafe { (self.f().fmi2Reset)(self.component) }
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> i32 {
        let owned: Vec<CString> = categories
            .iter()
            .map(|c| CString::new(*c).unwrap_or_default())
            .collect();
        let ptrs: Vec<*const c_char> = owned.iter().map(|c| c.as_ptr()).collect();
        unsafe {
            (self.f().fmi2SetDebugLogging)(self.component, on as c_int, ptrs.len(), ptrs.as_ptr())
        }
    }

    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> i32 {
        assert_eq!(vrs.len(), out.len());
        unsafe { (self.f().fmi2GetReal)(self.component, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) }
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> i32 {
        assert_eq!(vrs.len(), values.len());
        unsafe { (self.f().fmi2SetReal)(self.component, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }

    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> i32 {
        assert_eq!(vrs.len(), out.len());
        unsafe {
            (self.f().fmi2GetInteger)(self.component, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
        }
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> i32 {
        assert_eq!(vrs.len(), values.len());
        unsafe {
            (self.f().fmi2SetInteger)(self.component, vrs.as_ptr(), vrs.len(), values.as_ptr())
        }
    }

    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [bool]) -> i32 {
        let mut raw = vec![0 as c_int; vrs.len()];
        let s = unsafe {
            (self.f().fmi2GetBoolean)(self.component, vrs.as_ptr(), vrs.len(), raw.as_mut_ptr())
        };
        for (o, r) in out.iter_mut().zip(raw) {
            *o = r != 0;
        }
        s
    }

    /// fmi2GetBoolean into the FMI's own `fmi2Boolean` (C int) buffer, without a copy.
    pub fn get_boolean_raw(&mut self, vrs: &[u32], out: &mut [c_int]) -> i32 {
        assert_eq!(vrs.len(), out.len());
        unsafe {
            (self.f().fmi2GetBoolean)(self.component, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
        }
    }

    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> i32 {
        let raw: Vec<c_int> = values.iter().map(|b| *b as c_int).collect();
        unsafe { (self.f().fmi2SetBoolean)(self.component, vrs.as_ptr(), vrs.len(), raw.as_ptr()) }
    }

    pub fn get_string(&mut self, vrs: &[u32]) -> (i32, Vec<String>) {
        let mut raw = vec![std::ptr::null::<c_char>(); vrs.len()];
        let s = unsafe {
            (self.f().fmi2GetString)(self.component, vrs.as_ptr(), vrs.len(), raw.as_mut_ptr())
        };
        let strings = raw
            .iter()
            .map(|p| {
                if p.is_null() {
                    String::new()
                } else {
                    unsafe { CStr::from_ptr(*p) }.to_string_lossy().into_owned()
                }
            })
            .collect();
        (s, strings)
    }

    pub fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> i32 {
        let owned: Vec<CString> = values
            .iter()
            .map(|v| CString::new(*v).unwrap_or_default())
            .collect();
        let ptrs: Vec<*const c_char> = owned.iter().map(|c| c.as_ptr()).collect();
        unsafe { (self.f().fmi2SetString)(self.component, vrs.as_ptr(), vrs.len(), ptrs.as_ptr()) }
    }

    pub fn get_fmu_state(&mut self, state: &mut FmuState) -> i32 {
        unsafe { (self.f().fmi2GetFMUstate)(self.component, state) }
    }

    /// # Safety
    /// `state` must be NULL or a state this FMU handed out and has not freed.
    pub unsafe fn set_fmu_state(&mut self, state: FmuState) -> i32 {
        unsafe { (self.f().fmi2SetFMUstate)(self.component, state) }
    }

    pub fn free_fmu_state(&mut self, state: &mut FmuState) -> i32 {
        unsafe { (self.f().fmi2FreeFMUstate)(self.component, state) }
    }

    /// Serializes a saved state: the status and the bytes.
    /// # Safety
    /// `state` must be NULL or a state this FMU handed out and has not freed.
    pub unsafe fn serialize_fmu_state(&mut self, state: FmuState) -> (i32, Vec<u8>) {
        let mut size = 0usize;
        let s = unsafe { (self.f().fmi2SerializedFMUstateSize)(self.component, state, &mut size) };
        if s != status::OK {
            return (s, Vec::new());
        }
        let mut bytes = vec![0u8; size];
        let s = unsafe {
            (self.f().fmi2SerializeFMUstate)(
                self.component,
                state,
                bytes.as_mut_ptr() as *mut c_char,
                size,
            )
        };
        (s, bytes)
    }

    pub fn deserialize_fmu_state(&mut self, bytes: &[u8], state: &mut FmuState) -> i32 {
        unsafe {
            (self.f().fmi2DeSerializeFMUstate)(
                self.component,
                bytes.as_ptr() as *const c_char,
                bytes.len(),
                state,
            )
        }
    }

    pub fn get_boolean_status(&mut self, kind: i32) -> (i32, bool) {
        let mut v: c_int = 0;
        let s = unsafe { (self.f().fmi2GetBooleanStatus)(self.component, kind, &mut v) };
        (s, v != 0)
    }

    pub fn get_real_status(&mut self, kind: i32) -> (i32, f64) {
        let mut v = 0.0;
        let s = unsafe { (self.f().fmi2GetRealStatus)(self.component, kind, &mut v) };
        (s, v)
    }
}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        // SAFETY: the component came from fmi2Instantiate of this library and is freed once.
        unsafe { (self.lib.functions.fmi2FreeInstance)(self.component) };
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_with_a_null_environment_reach_the_instance_being_instantiated() {
        let log: Mutex<Vec<LogRecord>> = Mutex::default();
        // SAFETY: the shim formats with the given arguments; the fallback sink reads C strings only.
        unsafe {
            fmi_import_set_fallback(fallback);
            INSTANTIATING.with(|c| c.set(&log));
            fmi_import_logger(
                std::ptr::null_mut(),
                c"vdp".as_ptr(),
                2,
                c"logStatusDiscard".as_ptr(),
                c"kind %d of %s".as_ptr(),
                7 as c_int,
                c"fmi2GetStatus".as_ptr(),
            );
            INSTANTIATING.with(|c| c.set(std::ptr::null()));
            // Outside an instantiation it goes to stderr, not to the log.
            fmi_import_logger(
                std::ptr::null_mut(),
                c"vdp".as_ptr(),
                0,
                c"logAll".as_ptr(),
                c"later".as_ptr(),
            );
        }
        let records = log.into_inner().unwrap();
        assert_eq!(records.len(), 1);
        assert_eq!(records[0].status, 2);
        assert_eq!(records[0].category, "logStatusDiscard");
        assert_eq!(records[0].message, "kind 7 of fmi2GetStatus");
    }
}
