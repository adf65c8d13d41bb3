//! Log categories and the importer's logger callback.

use super::types::{
    fmi2CallbackLogger, fmi2ComponentEnvironment, fmi2Status, fmi3LogMessageCallback,
};
use std::ffi::CString;

/// The log categories of every FMU built on this crate: the standard's names, which each model description
/// declares in this order (its tests check it).
pub const LOG_CATEGORIES: [&str; 6] = [
    "logEvents",
    "logStatusWarning",
    "logStatusDiscard",
    "logStatusError",
    "logStatusFatal",
    "logAll",
];

/// Positions in [`LOG_CATEGORIES`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Category {
    Events = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
    All = 5,
}

impl Category {
    pub fn name(self) -> &'static str {
        LOG_CATEGORIES[self as usize]
    }

    pub fn for_status(status: fmi2Status) -> Category {
        match status {
            fmi2Status::Warning => Category::Warning,
            fmi2Status::Discard => Category::Discard,
            fmi2Status::Error => Category::Error,
            fmi2Status::Fatal => Category::Fatal,
            fmi2Status::OK | fmi2Status::Pending => Category::Events,
        }
    }
}

/// The importer's callback: FMI 2.0's (variadic, with the instance name) or FMI 3.0's (the message as it is).
#[derive(Clone, Copy)]
enum Sink {
    Fmi2(fmi2CallbackLogger),
    Fmi3(fmi3LogMessageCallback),
}

/// Where messages go, and which categories are on.
pub struct Logger {
    callback: Sink,
    environment: fmi2ComponentEnvironment,
    instance_name: CString,
    enabled: [bool; 6],
}

impl Logger {
    /// With `logging_on` every category is on; without it only warnings and errors are reported, so that a
    /// refused call always says why and a call that returns fmi2Warning has logged its reason (as the standard
    /// expects), unless the importer turns that off too.
    pub fn new(
        callback: fmi2CallbackLogger,
        environment: fmi2ComponentEnvironment,
        instance_name: &str,
        logging_on: bool,
    ) -> Logger {
        Logger::with_sink(Sink::Fmi2(callback), environment, instance_name, logging_on)
    }

    /// The same for an FMI 3.0 instance, whose callback takes the message as it is.
    pub fn new_fmi3(
        callback: fmi3LogMessageCallback,
        environment: fmi2ComponentEnvironment,
        instance_name: &str,
        logging_on: bool,
    ) -> Logger {
        Logger::with_sink(Sink::Fmi3(callback), environment, instance_name, logging_on)
    }

    fn with_sink(
        callback: Sink,
        environment: fmi2ComponentEnvironment,
        instance_name: &str,
        logging_on: bool,
    ) -> Logger {
        let mut logger = Logger {
            callback,
            environment,
            instance_name: CString::new(instance_name.replace('\0', "")).unwrap_or_default(),
            enabled: [false; 6],
        };
        logger.set_all(logging_on);
        if !logging_on {
            logger.enabled[Category::Warning as usize] = true;
            logger.enabled[Category::Error as usize] = true;
            logger.enabled[Category::Fatal as usize] = true;
        }
        logger
    }

    pub fn set_all(&mut self, on: bool) {
        self.enabled = [on; 6];
    }

    /// Turns the named category on or off; false for an unknown name.
    pub fn set(&mut self, name: &str, on: bool) -> bool {
        match LOG_CATEGORIES.iter().position(|c| *c == name) {
            Some(i) => {
                self.enabled[i] = on;
                true
            }
            None => false,
        }
    }

    pub fn is_enabled(&self, category: Category) -> bool {
        self.enabled[category as usize] || self.enabled[Category::All as usize]
    }

    pub fn log(&self, status: fmi2Status, category: Category, message: &str) {
        if !self.is_enabled(category) {
            return;
        }
        let callback = match self.callback {
            Sink::Fmi2(Some(callback)) => callback,
            Sink::Fmi3(Some(callback)) => {
                let text = CString::new(message.replace('\0', "")).unwrap_or_default();
                let category = CString::new(category.name()).unwrap_or_default();
                // fmi3Status has fmi2Status's values without Pending, which FMI 3.0 calls never report.
                let status = status.min(fmi2Status::Fatal);
                // SAFETY: as for FMI 2.0 below; the 3.0 callback is not variadic and takes the message as text.
                unsafe {
                    callback(
                        self.environment,
                        status as std::os::raw::c_int,
                        category.as_ptr(),
                        text.as_ptr(),
                    )
                };
                return;
            }
            Sink::Fmi2(None) | Sink::Fmi3(None) => return,
        };
        // The message is the format string: double every '%' so that printf-style loggers print it verbatim.
        let text = CString::new(message.replace('\0', "").replace('%', "%%")).unwrap_or_default();
        let category = CString::new(category.name()).unwrap_or_default();
        // SAFETY: the importer promised a valid logger for the instance's lifetime; every string is a
        // NUL-terminated CString that outlives the call, and the format has no conversion left.
        unsafe {
            callback(
                self.environment,
                self.instance_name.as_ptr(),
                status,
                category.as_ptr(),
                text.as_ptr(),
            )
        };
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn categories_are_the_standards_in_order() {
        let names: Vec<&str> = [
            Category::Events,
            Category::Warning,
            Category::Discard,
            Category::Error,
            Category::Fatal,
            Category::All,
        ]
        .iter()
        .map(|c| c.name())
        .collect();
        assert_eq!(
            names,
            [
                "logEvents",
                "logStatusWarning",
                "logStatusDiscard",
                "logStatusError",
                "logStatusFatal",
                "logAll"
            ]
        );
    }

    #[test]
    fn warnings_and_errors_are_on_by_default_and_can_be_turned_off() {
        let mut l = Logger::new(None, std::ptr::null_mut(), "x", false);
        assert!(l.is_enabled(Category::Error) && l.is_enabled(Category::Warning));
        assert!(!l.is_enabled(Category::Events) && !l.is_enabled(Category::Discard));
        l.set_all(false);
        assert!(!l.is_enabled(Category::Error));
        assert!(l.set("logAll", true));
        assert!(l.is_enabled(Category::Events));
        assert!(!l.set("logNothing", true));
    }
}
