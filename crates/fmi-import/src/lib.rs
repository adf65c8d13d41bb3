//! A small FMI 2.0 and 3.0 co-simulation importer: extracts a `.fmu`, loads its shared library with `dlopen`,
//! resolves every common and co-simulation function, and wraps an instance in a Rust type that collects the
//! FMU's log messages. It returns the FMU's raw status codes, so callers (the FMU's own tests and the policy
//! runtime) can check exactly what the FMU answered.
//!
//! One interface for both versions: [`Fmu::open_dir`] reads the archive's `fmiVersion`; a 3.0 FMU's model
//! description is read into the same 2.0 [`ModelDescription`] (its arrays as numbered scalars, see [`fmi3`]), its
//! library sits in `binaries/x86_64-linux/`, and an [`Instance`] maps the calls: `fmi3InstantiateCoSimulation`
//! with the instantiation token and the resources folder as a path, `setup_experiment`'s times handed to
//! `fmi3EnterInitializationMode`, the view's value references onto the 3.0 ones (an array is read whole and its
//! elements picked; setting some elements of an array reads the others first), `fmi3DoStep`'s
//! `terminateSimulation` and `lastSuccessfulTime` answered by [`Instance::get_boolean_status`] and
//! [`Instance::get_real_status`] as 2.0's `fmi2Terminated` and `fmi2LastSuccessfulTime`. The status codes are
//! the same numbers in both versions (3.0 has no `fmi2Pending`).

use model_description::ModelDescription;
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

pub mod archive;
pub mod fmi3;

/// The FMI version of an FMU or a library.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FmiVersion {
    V2,
    V3,
}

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
    ($(#[$doc:meta])* $struct:ident { $($name:ident : fn($($arg:ty),*) $(-> $ret:ty)?;)* }) => {
        $(#[$doc])*
        #[allow(non_snake_case)]
        pub struct $struct {
            $(pub $name: unsafe extern "C" fn($($arg),*) $(-> $ret)?,)*
        }

        impl $struct {
            unsafe fn resolve(handle: *mut c_void) -> Result<$struct, String> {
                Ok($struct {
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
    /// Every FMI 2.0 common and co-simulation function, resolved at load time.
    Functions {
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
}

/// `fmi3LogMessageCallback`.
pub type LogMessage3 = unsafe extern "C" fn(*mut c_void, c_int, *const c_char, *const c_char);

// fmi3Boolean is C's `bool`: passed and read as a byte here, so that an FMU's byte other than 0 or 1 is not a
// Rust `bool`.
functions! {
    /// The FMI 3.0 common and co-simulation functions the importer calls (and a few of the types it does not
    /// pass on, for tests of the FMU's refusals), resolved at load time.
    Functions3 {
    fmi3GetVersion: fn() -> *const c_char;
    fmi3SetDebugLogging: fn(Component, u8, usize, *const *const c_char) -> c_int;
    fmi3InstantiateCoSimulation: fn(*const c_char, *const c_char, *const c_char, u8, u8, u8, u8, *const u32, usize, *mut c_void, Option<LogMessage3>, *const c_void) -> Component;
    fmi3InstantiateModelExchange: fn(*const c_char, *const c_char, *const c_char, u8, u8, *mut c_void, Option<LogMessage3>) -> Component;
    fmi3FreeInstance: fn(Component);
    fmi3EnterInitializationMode: fn(Component, u8, f64, f64, u8, f64) -> c_int;
    fmi3ExitInitializationMode: fn(Component) -> c_int;
    fmi3EnterEventMode: fn(Component) -> c_int;
    fmi3EnterStepMode: fn(Component) -> c_int;
    fmi3EnterConfigurationMode: fn(Component) -> c_int;
    fmi3ExitConfigurationMode: fn(Component) -> c_int;
    fmi3Terminate: fn(Component) -> c_int;
    fmi3Reset: fn(Component) -> c_int;
    fmi3GetFloat64: fn(Component, *const u32, usize, *mut f64, usize) -> c_int;
    fmi3SetFloat64: fn(Component, *const u32, usize, *const f64, usize) -> c_int;
    fmi3GetInt32: fn(Component, *const u32, usize, *mut i32, usize) -> c_int;
    fmi3SetInt32: fn(Component, *const u32, usize, *const i32, usize) -> c_int;
    fmi3GetBoolean: fn(Component, *const u32, usize, *mut u8, usize) -> c_int;
    fmi3SetBoolean: fn(Component, *const u32, usize, *const u8, usize) -> c_int;
    fmi3GetString: fn(Component, *const u32, usize, *mut *const c_char, usize) -> c_int;
    fmi3SetString: fn(Component, *const u32, usize, *const *const c_char, usize) -> c_int;
    fmi3GetFloat32: fn(Component, *const u32, usize, *mut f32, usize) -> c_int;
    fmi3SetFloat32: fn(Component, *const u32, usize, *const f32, usize) -> c_int;
    fmi3GetInt64: fn(Component, *const u32, usize, *mut i64, usize) -> c_int;
    fmi3SetInt64: fn(Component, *const u32, usize, *const i64, usize) -> c_int;
    fmi3GetUInt8: fn(Component, *const u32, usize, *mut u8, usize) -> c_int;
    fmi3GetBinary: fn(Component, *const u32, usize, *mut usize, *mut *const u8, usize) -> c_int;
    fmi3GetClock: fn(Component, *const u32, usize, *mut u8) -> c_int;
    fmi3GetNumberOfVariableDependencies: fn(Component, u32, *mut usize) -> c_int;
    fmi3GetVariableDependencies: fn(Component, u32, *mut usize, *mut u32, *mut usize, *mut c_int, usize) -> c_int;
    fmi3GetFMUState: fn(Component, *mut FmuState) -> c_int;
    fmi3SetFMUState: fn(Component, FmuState) -> c_int;
    fmi3FreeFMUState: fn(Component, *mut FmuState) -> c_int;
    fmi3SerializedFMUStateSize: fn(Component, FmuState, *mut usize) -> c_int;
    fmi3SerializeFMUState: fn(Component, FmuState, *mut u8, usize) -> c_int;
    fmi3DeserializeFMUState: fn(Component, *const u8, usize, *mut FmuState) -> c_int;
    fmi3GetOutputDerivatives: fn(Component, *const u32, usize, *const i32, *mut f64, usize) -> c_int;
    fmi3DoStep: fn(Component, f64, f64, u8, *mut u8, *mut u8, *mut u8, *mut f64) -> c_int;
    }
}

/// The functions of one library, by version.
enum Api {
    Fmi2(Box<Functions>),
    Fmi3(Box<Functions3>, Arc<fmi3::Layout>),
}

/// A loaded FMU shared library; unloaded when dropped.
pub struct Library {
    handle: *mut c_void,
    api: Api,
    /// `file://.../resources/` of the FMU the library sits in (`<fmu>/binaries/linux64/<id>.so`).
    resource_location: CString,
    /// The same folder as a path with a trailing `/`, FMI 3.0's `resourcePath`.
    resource_path: CString,
}

// The library handle and function pointers may be used from any thread; instances are not shared.
unsafe impl Send for Library {}
unsafe impl Sync for Library {}

/// `dlopen` of `path`, with the reason if it fails.
fn open_library(path: &Path) -> Result<*mut c_void, String> {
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
    Ok(handle)
}

impl Library {
    /// Loads the library at `path`. A library in an extracted FMI 3.0 FMU (`<fmu>/binaries/x86_64-linux/`, with
    /// a 3.0 `<fmu>/modelDescription.xml`) is loaded as 3.0 ([`Library::load_fmi3`] with that description);
    /// any other as FMI 2.0.
    pub fn load(path: &Path) -> Result<Library, String> {
        let dir = fmu_dir(path);
        let platform = path.parent().and_then(Path::file_name);
        if platform.is_some_and(|p| p == PLATFORM3) {
            if let Some(dir) = dir {
                let md = dir.join("modelDescription.xml");
                let version = std::fs::read_to_string(&md)
                    .ok()
                    .and_then(|xml| fmi3::fmi_version(&xml).ok());
                if version.is_some_and(|v| v.starts_with("3.")) {
                    return Library::load_fmi3(path, &fmi3::read(&md)?);
                }
            }
        }
        let handle = open_library(path)?;
        // SAFETY: a valid handle.
        match unsafe { Functions::resolve(handle) } {
            Ok(functions) => Ok(Library {
                handle,
                api: Api::Fmi2(Box::new(functions)),
                resource_location: resource_location(path),
                resource_path: resource_path(path),
            }),
            Err(e) => {
                // SAFETY: the handle came from dlopen and is closed once.
                unsafe { libc::dlclose(handle) };
                Err(format!("{}: {e}", path.display()))
            }
        }
    }

    /// Loads the library at `path` as an FMI 3.0 library of the FMU that `description` describes (its value
    /// references are mapped as [`fmi3::Layout`] says).
    pub fn load_fmi3(path: &Path, description: &fmi3::Description) -> Result<Library, String> {
        let handle = open_library(path)?;
        // SAFETY: a valid handle.
        match unsafe { Functions3::resolve(handle) } {
            Ok(functions) => Ok(Library {
                handle,
                api: Api::Fmi3(Box::new(functions), Arc::new(description.layout.clone())),
                resource_location: resource_location(path),
                resource_path: resource_path(path),
            }),
            Err(e) => {
                // SAFETY: the handle came from dlopen and is closed once.
                unsafe { libc::dlclose(handle) };
                Err(format!("{}: {e}", path.display()))
            }
        }
    }

    /// The library of an extracted FMU, in the FMU's version.
    pub fn open(fmu: &Fmu) -> Result<Library, String> {
        match &fmu.fmi3 {
            Some(d) => Library::load_fmi3(&fmu.library_path, d),
            None => Library::load(&fmu.library_path),
        }
    }

    pub fn version(&self) -> FmiVersion {
        match self.api {
            Api::Fmi2(_) => FmiVersion::V2,
            Api::Fmi3(..) => FmiVersion::V3,
        }
    }

    /// The FMI 2.0 functions. Panics for an FMI 3.0 library.
    pub fn fmi2(&self) -> &Functions {
        match &self.api {
            Api::Fmi2(f) => f,
            Api::Fmi3(..) => panic!("an FMI 3.0 library has no FMI 2.0 functions in this importer"),
        }
    }

    /// The FMI 3.0 functions. Panics for an FMI 2.0 library.
    pub fn fmi3(&self) -> &Functions3 {
        match &self.api {
            Api::Fmi3(f, _) => f,
            Api::Fmi2(_) => panic!("an FMI 2.0 library has no FMI 3.0 functions in this importer"),
        }
    }

    /// The value references' map of an FMI 3.0 library (None for 2.0).
    pub fn layout(&self) -> Option<&fmi3::Layout> {
        match &self.api {
            Api::Fmi3(_, l) => Some(l),
            Api::Fmi2(_) => None,
        }
    }
}

/// The platform folder of FMI 2.0 and 3.0 binaries on this platform.
pub const PLATFORM2: &str = "linux64";
pub const PLATFORM3: &str = "x86_64-linux";

/// The folder of the extracted FMU the library sits in (`<fmu>/binaries/<platform>/<id>.so`), made absolute
/// without resolving symbolic links; None if the library is not in one.
fn fmu_dir(library: &Path) -> Option<PathBuf> {
    let absolute = std::path::absolute(library).unwrap_or_else(|_| library.to_owned());
    absolute
        .parent()
        .and_then(Path::parent)
        .filter(|d| d.file_name().is_some_and(|n| n == "binaries"))
        .and_then(Path::parent)
        .map(Path::to_owned)
}

/// The FMU's `resources/` folder, from the library's place in an extracted FMU (the library's own folder if it
/// is not in one). Made absolute without resolving symbolic links: the resources are the extraction folder's,
/// wherever a link would point.
fn resources_dir(library: &Path) -> PathBuf {
    let absolute = std::path::absolute(library).unwrap_or_else(|_| library.to_owned());
    fmu_dir(library)
        .unwrap_or_else(|| absolute.parent().map(Path::to_owned).unwrap_or_default())
        .join("resources/")
}

/// The resources folder as a percent-encoded file URI (FMI 2.0's `fmuResourceLocation`).
fn resource_location(library: &Path) -> CString {
    CString::new(archive::file_uri(&resources_dir(library))).unwrap_or_default()
}

/// The resources folder as an absolute path with a trailing separator (FMI 3.0's `resourcePath`).
fn resource_path(library: &Path) -> CString {
    let mut bytes = resources_dir(library).into_os_string().into_encoded_bytes();
    if bytes.last() != Some(&b'/') {
        bytes.push(b'/');
    }
    CString::new(bytes).unwrap_or_default()
}

impl Library {
    /// The `fmuResourceLocation` this library's FMI 2.0 instances receive.
    pub fn resource_location(&self) -> &str {
        self.resource_location.to_str().unwrap_or_default()
    }

    /// The `resourcePath` this library's FMI 3.0 instances receive.
    pub fn resource_path(&self) -> &str {
        self.resource_path.to_str().unwrap_or_default()
    }
}

impl Drop for Library {
    fn drop(&mut self) {
        // SAFETY: the handle came from dlopen; instances borrow the library, so none outlives it.
        unsafe { libc::dlclose(self.handle) };
    }
}

/// An extracted FMU: its model description and the path of its binary for this platform.
pub struct Fmu {
    pub dir: PathBuf,
    /// The 2.0 model description, or a 3.0 FMU's view of its own in the same form (see [`fmi3`]).
    pub model_description: ModelDescription,
    pub library_path: PathBuf,
    /// A 3.0 FMU's model description as read (None for 2.0).
    pub fmi3: Option<fmi3::Description>,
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

    /// An already extracted FMU: FMI 2.0 (`binaries/linux64/`) or 3.0 (`binaries/x86_64-linux/`), as its model
    /// description's `fmiVersion` says.
    pub fn open_dir(dir: &Path) -> Result<Fmu, String> {
        let path = dir.join("modelDescription.xml");
        let xml = std::fs::read_to_string(&path)
            .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        // A description whose version cannot be read is left to the 2.0 reader, which says what is wrong.
        let version = fmi3::fmi_version(&xml).unwrap_or_default();
        let (md, fmi3, platform) = if version.starts_with("3.") {
            let d = fmi3::parse(&xml).map_err(|e| format!("{}: {e}", path.display()))?;
            (d.view.clone(), Some(d), PLATFORM3)
        } else if version.starts_with("1.") {
            return Err(format!(
                "{}: fmiVersion {version:?}: this importer reads FMI 2.0 and 3.0",
                path.display()
            ));
        } else {
            (model_description::read(&path)?, None, PLATFORM2)
        };
        let id = md
            .model_identifier()
            .ok_or("the FMU offers no co-simulation")?
            .to_owned();
        // The identifier names the library file: a C identifier, never a path.
        if id.is_empty() || !id.chars().all(|c| c.is_ascii_alphanumeric() || c == '_') {
            return Err(format!(
                "{}: refused: the model identifier {id:?} is not a C identifier",
                path.display()
            ));
        }
        Ok(Fmu {
            dir: dir.to_owned(),
            library_path: dir.join("binaries").join(platform).join(format!("{id}.so")),
            model_description: md,
            fmi3,
        })
    }

    pub fn version(&self) -> FmiVersion {
        if self.fmi3.is_some() {
            FmiVersion::V3
        } else {
            FmiVersion::V2
        }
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

/// `fmi3LogMessageCallback`: the instance environment is the instance's log.
unsafe extern "C" fn collect3(
    env: *mut c_void,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    if env.is_null() {
        fallback(env, std::ptr::null(), status, category, message);
    } else {
        collect(env, std::ptr::null(), status, category, message);
    }
}

/// What an FMI 3.0 instance keeps for the 2.0-shaped calls: the experiment's times (given to
/// `fmi3EnterInitializationMode`) and the last `fmi3DoStep`'s outputs.
struct State3 {
    layout: Arc<fmi3::Layout>,
    start: f64,
    stop: Option<f64>,
    terminated: bool,
    last_successful_time: f64,
}

/// Where the values of one call go in an FMI 3.0 call: the 3.0 value references (each array once, whole), the
/// position of each requested value among their values, and their number.
struct Plan {
    vrs: Vec<u32>,
    positions: Vec<usize>,
    total: usize,
    /// The arrays in the call: their slot and where their values start.
    arrays: Vec<(fmi3::Slot, usize)>,
}

fn plan(layout: &fmi3::Layout, vrs: &[u32]) -> Plan {
    let mut p = Plan {
        vrs: Vec::with_capacity(vrs.len()),
        positions: Vec::with_capacity(vrs.len()),
        total: 0,
        arrays: Vec::new(),
    };
    for &vr in vrs {
        let slot = layout.slot(vr);
        if slot.len == 1 {
            p.vrs.push(slot.vr);
            p.positions.push(p.total);
            p.total += 1;
            continue;
        }
        let start = match p.arrays.iter().find(|(s, _)| s.vr == slot.vr) {
            Some((_, start)) => *start,
            None => {
                let start = p.total;
                p.vrs.push(slot.vr);
                p.arrays.push((slot, start));
                p.total += slot.len;
                start
            }
        };
        p.positions.push(start + slot.offset);
    }
    p
}

type Get3<T> = unsafe extern "C" fn(Component, *const u32, usize, *mut T, usize) -> c_int;
type Set3<T> = unsafe extern "C" fn(Component, *const u32, usize, *const T, usize) -> c_int;

/// A live instance; freed when dropped.
pub struct Instance<'a> {
    pub lib: &'a Library,
    pub component: Component,
    // Boxed so that the pointers handed to the FMU stay put (FMI 2.0 only).
    _callbacks: Option<Box<CallbackFunctions>>,
    _environment: Option<Box<Environment>>,
    log: Box<Mutex<Vec<LogRecord>>>,
    v3: Option<State3>,
}

// An FMI instance may move between threads as long as its calls do not overlap, which `&mut self` ensures.
unsafe impl Send for Instance<'_> {}

impl<'a> Instance<'a> {
    /// Instantiates a co-simulation instance: `fmi2Instantiate` with `guid`, or for an FMI 3.0 library
    /// `fmi3InstantiateCoSimulation` with `guid` as the instantiation token (no event mode, no early return).
    pub fn new(
        lib: &'a Library,
        name: &str,
        guid: &str,
        logging_on: bool,
    ) -> Result<Instance<'a>, String> {
        let log: Box<Mutex<Vec<LogRecord>>> = Box::default();
        let name_c = CString::new(name).map_err(|_| "the instance name has a NUL byte")?;
        let guid_c = CString::new(guid).map_err(|_| "the GUID has a NUL byte")?;
        let (component, callbacks, environment, v3, function) = match &lib.api {
            Api::Fmi2(f) => {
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
                // SAFETY: valid C strings and callbacks that outlive the instance; the fallback sink is a plain
                // function.
                let component = unsafe {
                    fmi_import_set_fallback(fallback);
                    INSTANTIATING.with(|c| c.set(&*log));
                    let _clear = ClearOnDrop;
                    (f.fmi2Instantiate)(
                        name_c.as_ptr(),
                        CO_SIMULATION,
                        guid_c.as_ptr(),
                        lib.resource_location.as_ptr(),
                        &*callbacks,
                        0,
                        logging_on as c_int,
                    )
                };
                (
                    component,
                    Some(callbacks),
                    Some(environment),
                    None,
                    "fmi2Instantiate",
                )
            }
            Api::Fmi3(f, layout) => {
                // SAFETY: valid C strings; the instance environment is the boxed log, which outlives the
                // instance; no intermediate variables, no intermediate update callback.
                let component = unsafe {
                    (f.fmi3InstantiateCoSimulation)(
                        name_c.as_ptr(),
                        guid_c.as_ptr(),
                        lib.resource_path.as_ptr(),
                        0,
                        logging_on as u8,
                        0,
                        0,
                        std::ptr::null(),
                        0,
                        &*log as *const Mutex<Vec<LogRecord>> as *mut c_void,
                        Some(collect3),
                        std::ptr::null(),
                    )
                };
                let state = State3 {
                    layout: Arc::clone(layout),
                    start: 0.0,
                    stop: None,
                    terminated: false,
                    last_successful_time: 0.0,
                };
                (
                    component,
                    None,
                    None,
                    Some(state),
                    "fmi3InstantiateCoSimulation",
                )
            }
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
            return Err(format!("{function} failed: {why}"));
        }
        Ok(Instance {
            lib,
            component,
            _callbacks: callbacks,
            _environment: environment,
            log,
            v3,
        })
    }

    fn f(&self) -> &Functions {
        self.lib.fmi2()
    }

    fn f3(&self) -> &Functions3 {
        self.lib.fmi3()
    }

    pub fn version(&self) -> FmiVersion {
        self.lib.version()
    }

    /// The messages logged so far, removed from the instance's log.
    pub fn take_log(&self) -> Vec<LogRecord> {
        self.log
            .lock()
            .map(|mut l| std::mem::take(&mut *l))
            .unwrap_or_default()
    }

    /// `fmi2SetupExperiment`; for FMI 3.0 the times are kept for `fmi3EnterInitializationMode` (OK).
    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> i32 {
        if let Some(s) = self.v3.as_mut() {
            s.start = start;
            s.stop = stop;
            return status::OK;
        }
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
        if let Some(s) = &self.v3 {
            let (start, stop) = (s.start, s.stop);
            return unsafe {
                (self.f3().fmi3EnterInitializationMode)(
                    self.component,
                    0,
                    0.0,
                    start,
                    stop.is_some() as u8,
                    stop.unwrap_or(0.0),
                )
            };
        }
        unsafe { (self.f().fmi2EnterInitializationMode)(self.component) }
    }

    pub fn exit_initialization_mode(&mut self) -> i32 {
        if self.v3.is_some() {
            return unsafe { (self.f3().fmi3ExitInitializationMode)(self.component) };
        }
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

    /// One communication step (`noSetFMUStatePriorToCurrentPoint` true). For FMI 3.0, `fmi3DoStep`'s status;
    /// its `terminateSimulation` and `lastSuccessfulTime` are kept for [`Instance::get_boolean_status`] and
    /// [`Instance::get_real_status`].
    pub fn do_step(&mut self, t: f64, h: f64) -> i32 {
        if self.v3.is_some() {
            let (mut event, mut terminate, mut early, mut last) = (0u8, 0u8, 0u8, t);
            let code = unsafe {
                (self.f3().fmi3DoStep)(
                    self.component,
                    t,
                    h,
                    1,
                    &mut event,
                    &mut terminate,
                    &mut early,
                    &mut last,
                )
            };
            if let Some(s) = self.v3.as_mut() {
                s.terminated = terminate != 0;
                s.last_successful_time = last;
            }
            return code;
        }
        unsafe { (self.f().fmi2DoStep)(self.component, t, h, 1) }
    }

    pub fn terminate(&mut self) -> i32 {
        if self.v3.is_some() {
            return unsafe { (self.f3().fmi3Terminate)(self.component) };
        }
        unsafe { (self.f().fmi2Terminate)(self.component) }
    }

    pub fn reset(&mut self) -> i32 {
        if let Some(s) = self.v3.as_mut() {
            s.start = 0.0;
            s.stop = None;
            s.terminated = false;
            s.last_successful_time = 0.0;
            return unsafe { (self.f3().fmi3Reset)(self.component) };
        }
        unsafe { (self.f().fmi2Reset)(self.component) }
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> i32 {
        let owned: Vec<CString> = categories
            .iter()
            .map(|c| CString::new(*c).unwrap_or_default())
            .collect();
        let ptrs: Vec<*const c_char> = owned.iter().map(|c| c.as_ptr()).collect();
        if self.v3.is_some() {
            return unsafe {
                (self.f3().fmi3SetDebugLogging)(self.component, on as u8, ptrs.len(), ptrs.as_ptr())
            };
        }
        unsafe {
            (self.f().fmi2SetDebugLogging)(self.component, on as c_int, ptrs.len(), ptrs.as_ptr())
        }
    }

    /// Whether an FMI 3.0 call over `vrs` must be planned (an array element among them).
    fn planned(&self, vrs: &[u32]) -> Option<Arc<fmi3::Layout>> {
        let s = self.v3.as_ref()?;
        (s.layout.has_arrays && vrs.iter().any(|v| s.layout.is_element(*v)))
            .then(|| Arc::clone(&s.layout))
    }

    /// An FMI 3.0 getter over the view's value references `vrs`.
    fn get3<T: Copy + Default>(&mut self, get: Get3<T>, vrs: &[u32], out: &mut [T]) -> i32 {
        assert_eq!(vrs.len(), out.len());
        let Some(layout) = self.planned(vrs) else {
            return unsafe {
                get(
                    self.component,
                    vrs.as_ptr(),
                    vrs.len(),
                    out.as_mut_ptr(),
                    out.len(),
                )
            };
        };
        let p = plan(&layout, vrs);
        let mut values = vec![T::default(); p.total];
        let code = unsafe {
            get(
                self.component,
                p.vrs.as_ptr(),
                p.vrs.len(),
                values.as_mut_ptr(),
                p.total,
            )
        };
        for (o, &at) in out.iter_mut().zip(&p.positions) {
            *o = values[at];
        }
        code
    }

    /// An FMI 3.0 setter over the view's value references `vrs`: an array is set whole, its elements not in
    /// `vrs` read first (with `read`, the getter of the same type) if it is a parameter or an input; an array that
    /// is never set (an output, ...) is not read, and the FMU refuses the call as it refuses any set of it.
    fn set3<T: Clone + Default>(
        &mut self,
        set: Set3<T>,
        read: impl FnOnce(&mut Self, &[u32]) -> (i32, Vec<T>),
        vrs: &[u32],
        values: &[T],
    ) -> i32 {
        assert_eq!(vrs.len(), values.len());
        let Some(layout) = self.planned(vrs) else {
            return unsafe {
                set(
                    self.component,
                    vrs.as_ptr(),
                    vrs.len(),
                    values.as_ptr(),
                    values.len(),
                )
            };
        };
        let p = plan(&layout, vrs);
        let mut covered = vec![false; p.total];
        for &at in &p.positions {
            covered[at] = true;
        }
        let missing: Vec<u32> = p
            .arrays
            .iter()
            .filter(|(slot, _)| slot.settable)
            .flat_map(|(slot, start)| {
                let covered = &covered;
                (0..slot.len)
                    .filter(move |k| !covered[start + k])
                    .map(move |k| slot.first + k as u32)
            })
            .collect();
        let mut code = status::OK;
        let (vrs, values): (Vec<u32>, Vec<T>) = if missing.is_empty() {
            (vrs.to_vec(), values.to_vec())
        } else {
            let (c, others) = read(self, &missing);
            if c > status::WARNING {
                return c;
            }
            code = c;
            (
                vrs.iter().chain(&missing).copied().collect(),
                values.iter().cloned().chain(others).collect(),
            )
        };
        let p = plan(&layout, &vrs);
        let mut full = vec![T::default(); p.total];
        for (v, &at) in values.into_iter().zip(&p.positions) {
            full[at] = v;
        }
        code.max(unsafe {
            set(
                self.component,
                p.vrs.as_ptr(),
                p.vrs.len(),
                full.as_ptr(),
                p.total,
            )
        })
    }

    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> i32 {
        assert_eq!(vrs.len(), out.len());
        if self.v3.is_some() {
            return self.get3(self.f3().fmi3GetFloat64, vrs, out);
        }
        unsafe { (self.f().fmi2GetReal)(self.component, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) }
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> i32 {
        assert_eq!(vrs.len(), values.len());
        if self.v3.is_some() {
            let read = |i: &mut Self, v: &[u32]| {
                let mut out = vec![0.0; v.len()];
                (i.get_real(v, &mut out), out)
            };
            return self.set3(self.f3().fmi3SetFloat64, read, vrs, values);
        }
        unsafe { (self.f().fmi2SetReal)(self.component, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }

    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> i32 {
        assert_eq!(vrs.len(), out.len());
        if self.v3.is_some() {
            return self.get3(self.f3().fmi3GetInt32, vrs, out);
        }
        unsafe {
            (self.f().fmi2GetInteger)(self.component, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
        }
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> i32 {
        assert_eq!(vrs.len(), values.len());
        if self.v3.is_some() {
            let read = |i: &mut Self, v: &[u32]| {
                let mut out = vec![0; v.len()];
                (i.get_integer(v, &mut out), out)
            };
            return self.set3(self.f3().fmi3SetInt32, read, vrs, values);
        }
        unsafe {
            (self.f().fmi2SetInteger)(self.component, vrs.as_ptr(), vrs.len(), values.as_ptr())
        }
    }

    /// An FMI 3.0 boolean getter into bytes.
    fn get_bool3(&mut self, vrs: &[u32]) -> (i32, Vec<u8>) {
        let mut raw = vec![0u8; vrs.len()];
        let code = self.get3(self.f3().fmi3GetBoolean, vrs, &mut raw);
        (code, raw)
    }

    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [bool]) -> i32 {
        if self.v3.is_some() {
            let (s, raw) = self.get_bool3(vrs);
            for (o, r) in out.iter_mut().zip(raw) {
                *o = r != 0;
            }
            return s;
        }
        let mut raw = vec![0 as c_int; vrs.len()];
        let s = unsafe {
            (self.f().fmi2GetBoolean)(self.component, vrs.as_ptr(), vrs.len(), raw.as_mut_ptr())
        };
        for (o, r) in out.iter_mut().zip(raw) {
            *o = r != 0;
        }
        s
    }

    /// fmi2GetBoolean into the FMI's own `fmi2Boolean` (C int) buffer, without a copy (an FMI 3.0 instance
    /// converts from its one-byte booleans).
    pub fn get_boolean_raw(&mut self, vrs: &[u32], out: &mut [c_int]) -> i32 {
        assert_eq!(vrs.len(), out.len());
        if self.v3.is_some() {
            let (s, raw) = self.get_bool3(vrs);
            for (o, r) in out.iter_mut().zip(raw) {
                *o = c_int::from(r != 0);
            }
            return s;
        }
        unsafe {
            (self.f().fmi2GetBoolean)(self.component, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
        }
    }

    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> i32 {
        if self.v3.is_some() {
            let raw: Vec<u8> = values.iter().map(|b| u8::from(*b)).collect();
            let read = |i: &mut Self, v: &[u32]| i.get_bool3(v);
            return self.set3(self.f3().fmi3SetBoolean, read, vrs, &raw);
        }
        let raw: Vec<c_int> = values.iter().map(|b| *b as c_int).collect();
        unsafe { (self.f().fmi2SetBoolean)(self.component, vrs.as_ptr(), vrs.len(), raw.as_ptr()) }
    }

    pub fn get_string(&mut self, vrs: &[u32]) -> (i32, Vec<String>) {
        let mut raw = vec![std::ptr::null::<c_char>(); vrs.len()];
        let s = if self.v3.is_some() {
            self.get3(self.f3().fmi3GetString, vrs, &mut raw)
        } else {
            unsafe {
                (self.f().fmi2GetString)(self.component, vrs.as_ptr(), vrs.len(), raw.as_mut_ptr())
            }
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
        let mut owned: Vec<CString> = values
            .iter()
            .map(|v| CString::new(*v).unwrap_or_default())
            .collect();
        if self.v3.is_some() {
            // The elements of an array not given are read (as owned strings) before the pointers are taken.
            let mut vrs = vrs.to_vec();
            if let Some(layout) = self.planned(&vrs) {
                let p = plan(&layout, &vrs);
                let mut covered = vec![false; p.total];
                for &at in &p.positions {
                    covered[at] = true;
                }
                let missing: Vec<u32> = p
                    .arrays
                    .iter()
                    .filter(|(slot, _)| slot.settable)
                    .flat_map(|(slot, start)| {
                        let covered = &covered;
                        (0..slot.len)
                            .filter(move |k| !covered[start + k])
                            .map(move |k| slot.first + k as u32)
                    })
                    .collect();
                if !missing.is_empty() {
                    let (c, others) = self.get_string(&missing);
                    if c > status::WARNING {
                        return c;
                    }
                    vrs.extend(&missing);
                    owned.extend(
                        others
                            .iter()
                            .map(|v| CString::new(v.as_str()).unwrap_or_default()),
                    );
                }
            }
            let ptrs: Vec<*const c_char> = owned.iter().map(|c| c.as_ptr()).collect();
            let read = |_: &mut Self, v: &[u32]| (status::ERROR, vec![std::ptr::null(); v.len()]);
            return self.set3(self.f3().fmi3SetString, read, &vrs, &ptrs);
        }
        let ptrs: Vec<*const c_char> = owned.iter().map(|c| c.as_ptr()).collect();
        unsafe { (self.f().fmi2SetString)(self.component, vrs.as_ptr(), vrs.len(), ptrs.as_ptr()) }
    }

    pub fn get_fmu_state(&mut self, state: &mut FmuState) -> i32 {
        if self.v3.is_some() {
            return unsafe { (self.f3().fmi3GetFMUState)(self.component, state) };
        }
        unsafe { (self.f().fmi2GetFMUstate)(self.component, state) }
    }

    /// # Safety
    /// `state` must be NULL or a state this FMU handed out and has not freed.
    pub unsafe fn set_fmu_state(&mut self, state: FmuState) -> i32 {
        if self.v3.is_some() {
            return unsafe { (self.f3().fmi3SetFMUState)(self.component, state) };
        }
        unsafe { (self.f().fmi2SetFMUstate)(self.component, state) }
    }

    pub fn free_fmu_state(&mut self, state: &mut FmuState) -> i32 {
        if self.v3.is_some() {
            return unsafe { (self.f3().fmi3FreeFMUState)(self.component, state) };
        }
        unsafe { (self.f().fmi2FreeFMUstate)(self.component, state) }
    }

    /// Serializes a saved state: the status and the bytes.
    /// # Safety
    /// `state` must be NULL or a state this FMU handed out and has not freed.
    pub unsafe fn serialize_fmu_state(&mut self, state: FmuState) -> (i32, Vec<u8>) {
        let mut size = 0usize;
        let v3 = self.v3.is_some();
        let s = if v3 {
            unsafe { (self.f3().fmi3SerializedFMUStateSize)(self.component, state, &mut size) }
        } else {
            unsafe { (self.f().fmi2SerializedFMUstateSize)(self.component, state, &mut size) }
        };
        if s != status::OK {
            return (s, Vec::new());
        }
        let mut bytes = vec![0u8; size];
        let s = if v3 {
            unsafe {
                (self.f3().fmi3SerializeFMUState)(self.component, state, bytes.as_mut_ptr(), size)
            }
        } else {
            unsafe {
                (self.f().fmi2SerializeFMUstate)(
                    self.component,
                    state,
                    bytes.as_mut_ptr() as *mut c_char,
                    size,
                )
            }
        };
        (s, bytes)
    }

    pub fn deserialize_fmu_state(&mut self, bytes: &[u8], state: &mut FmuState) -> i32 {
        if self.v3.is_some() {
            return unsafe {
                (self.f3().fmi3DeserializeFMUState)(
                    self.component,
                    bytes.as_ptr(),
                    bytes.len(),
                    state,
                )
            };
        }
        unsafe {
            (self.f().fmi2DeSerializeFMUstate)(
                self.component,
                bytes.as_ptr() as *const c_char,
                bytes.len(),
                state,
            )
        }
    }

    /// `fmi2GetBooleanStatus`; an FMI 3.0 instance answers `fmi2Terminated` with the last `fmi3DoStep`'s
    /// `terminateSimulation` (OK) and any other kind with fmi2Discard.
    pub fn get_boolean_status(&mut self, kind: i32) -> (i32, bool) {
        if let Some(s) = &self.v3 {
            return match kind {
                status_kind::TERMINATED => (status::OK, s.terminated),
                _ => (status::DISCARD, false),
            };
        }
        let mut v: c_int = 0;
        let s = unsafe { (self.f().fmi2GetBooleanStatus)(self.component, kind, &mut v) };
        (s, v != 0)
    }

    /// `fmi2GetRealStatus`; an FMI 3.0 instance answers `fmi2LastSuccessfulTime` with the last `fmi3DoStep`'s
    /// `lastSuccessfulTime` (OK) and any other kind with fmi2Discard.
    pub fn get_real_status(&mut self, kind: i32) -> (i32, f64) {
        if let Some(s) = &self.v3 {
            return match kind {
                status_kind::LAST_SUCCESSFUL_TIME => (status::OK, s.last_successful_time),
                _ => (status::DISCARD, 0.0),
            };
        }
        let mut v = 0.0;
        let s = unsafe { (self.f().fmi2GetRealStatus)(self.component, kind, &mut v) };
        (s, v)
    }
}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        // SAFETY: the component came from this library's instantiation and is freed once.
        match &self.lib.api {
            Api::Fmi2(f) => unsafe { (f.fmi2FreeInstance)(self.component) },
            Api::Fmi3(f, _) => unsafe { (f.fmi3FreeInstance)(self.component) },
        }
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
