//! The one place that names variables: model configuration from the parameter values, inputs, and the
//! outputs written back. Everything else in the FMI layer is generic over the generated table.

use super::variables::{boolean, enums, integer, real, string, REAL_START};
use crate::model::actuators::{ActuatorConfig, Commands};
use crate::model::autopilot::{AutopilotSettings, Gains};
use crate::model::current::{CurrentConfig, CurrentKind};
use crate::model::integrator::Integrator;
use crate::model::lauv::LauvParams;
use crate::model::sensors::SensorConfig;
use crate::model::simulator::{
    Config, ConfigError, ExternalSetpoints, Inputs, PathSource, Setpoints, Simulator, Tunables,
};
use fmi_slave::Values;
use nalgebra::Vector3;

const START: [usize; 12] = [
    real::START_X,
    real::START_Y,
    real::START_Z,
    real::START_PHI,
    real::START_THETA,
    real::START_PSI,
    real::START_U_R,
    real::START_V_R,
    real::START_W_R,
    real::START_P,
    real::START_Q,
    real::START_R,
];

const STATE: [usize; 12] = [
    real::X,
    real::Y,
    real::Z,
    real::PHI,
    real::THETA,
    real::PSI,
    real::U_R,
    real::V_R,
    real::W_R,
    real::P,
    real::Q,
    real::R,
];

/// The inputs that a switch can make the model ignore: `(input, its name, switch, its name, the switch value that
/// ignores the input, what then drives that loop)`.
const IGNORABLE: [(usize, &str, usize, &str, bool, &str); 6] = [
    (
        real::N,
        "n",
        boolean::AUTOPILOT_SURGE,
        "autopilot.surge",
        true,
        "the surge autopilot drives the thrust",
    ),
    (
        real::DELTA_R,
        "delta_r",
        boolean::AUTOPILOT_RUDDER,
        "autopilot.rudder",
        true,
        "the course autopilot drives the rudder",
    ),
    (
        real::DELTA_S,
        "delta_s",
        boolean::AUTOPILOT_ELEVATOR,
        "autopilot.elevator",
        true,
        "the elevation autopilot drives the elevator",
    ),
    (
        real::U_D_CMD,
        "u_d_cmd",
        boolean::SETPOINT_SURGE_EXTERNAL,
        "setpoint.surge_external",
        false,
        "the surge setpoint is the parameter u_d",
    ),
    (
        real::CHI_D_CMD,
        "chi_d_cmd",
        boolean::SETPOINT_COURSE_EXTERNAL,
        "setpoint.course_external",
        false,
        "the course setpoint is the line-of-sight course",
    ),
    (
        real::UPSILON_D_CMD,
        "upsilon_d_cmd",
        boolean::SETPOINT_ELEVATION_EXTERNAL,
        "setpoint.elevation_external",
        false,
        "the elevation setpoint is the line-of-sight elevation",
    ),
];

/// The inputs set away from their start value that the switches make the model ignore, as `(slot, message)`:
/// `slot` numbers the input (0..6) so that a caller can warn once per input.
pub fn ignored_inputs(v: &Values) -> impl Iterator<Item = (usize, String)> + '_ {
    IGNORABLE.iter().enumerate().filter_map(|(slot, &(input, name, switch, switch_name, ignoring, instead))| {
        let value = v.real[input];
        (v.boolean[switch] == ignoring && value != REAL_START[input]).then(|| {
            (
                slot,
                format!(
                    "input {name} = {value} is ignored: {instead} while {switch_name} is {ignoring}; set {switch_name} = {} to use the input",
                    !ignoring
                ),
            )
        })
    })
}

/// Integers seed the generators bit for bit, so a negative seed is as good as any other.
fn seed(v: i32) -> u64 {
    u64::from(v as u32)
}

pub fn config(v: &Values) -> Result<Config, ConfigError> {
    let integrator = match v.integer[integer::INTEGRATOR] {
        enums::INTEGRATOR_RK4 => Integrator::Rk4,
        enums::INTEGRATOR_EULER => Integrator::Euler,
        other => return Err(ConfigError(format!("integrator: no such item {other}"))),
    };
    let kind = match v.integer[integer::CURRENT_MODEL] {
        enums::CURRENT_MODEL_INPUT_ONLY => CurrentKind::InputOnly,
        enums::CURRENT_MODEL_GAUSS_MARKOV => CurrentKind::GaussMarkov,
        enums::CURRENT_MODEL_CONSTANT => CurrentKind::Constant,
        other => return Err(ConfigError(format!("current.model: no such item {other}"))),
    };
    let waypoints = &v.string[string::WAYPOINTS];
    let path = if waypoints.trim().is_empty() {
        let n = v.integer[integer::N_WAYPOINTS];
        PathSource::Random {
            seed: seed(v.integer[integer::PATH_SEED]),
            n_waypoints: usize::try_from(n)
                .map_err(|_| ConfigError(format!("n_waypoints must be at least 2, got {n}")))?,
        }
    } else {
        PathSource::Waypoints(waypoints.clone())
    };
    Ok(Config {
        integrator,
        internal_step: v.real[real::INTERNAL_STEP],
        path,
        start: START.map(|i| v.real[i]),
        align_to_path: v.boolean[boolean::START_ALIGN_TO_PATH],
        current: CurrentConfig {
            kind,
            seed: seed(v.integer[integer::CURRENT_SEED]),
            v_min: v.real[real::CURRENT_V_MIN],
            v_max: v.real[real::CURRENT_V_MAX],
            mu: v.real[real::CURRENT_MU],
            v0: v.real[real::CURRENT_V0],
            alpha: v.real[real::CURRENT_ALPHA],
            beta: v.real[real::CURRENT_BETA],
            randomize: v.boolean[boolean::CURRENT_RANDOMIZE],
        },
        stop_at_path_end: v.boolean[boolean::STOP_AT_PATH_END],
        tunables: tunables(v),
        vehicle: LauvParams::default(),
        sensors: SensorConfig::default(),
        actuators: ActuatorConfig {
            fin_time_constant: v.real[real::FIN_TIME_CONSTANT],
            ..ActuatorConfig::default()
        },
    })
}

pub fn tunables(v: &Values) -> Tunables {
    let r = &v.real;
    Tunables {
        lookahead: r[real::LOOKAHEAD],
        autopilot: AutopilotSettings {
            surge: v.boolean[boolean::AUTOPILOT_SURGE],
            rudder: v.boolean[boolean::AUTOPILOT_RUDDER],
            elevator: v.boolean[boolean::AUTOPILOT_ELEVATOR],
            surge_gains: Gains {
                kp: r[real::AUTOPILOT_SURGE_KP],
                ki: r[real::AUTOPILOT_SURGE_KI],
                kd: 0.0,
            },
            rudder_gains: Gains {
                kp: r[real::AUTOPILOT_RUDDER_KP],
                ki: r[real::AUTOPILOT_RUDDER_KI],
                kd: r[real::AUTOPILOT_RUDDER_KD],
            },
            elevator_gains: Gains {
                kp: r[real::AUTOPILOT_ELEVATOR_KP],
                ki: r[real::AUTOPILOT_ELEVATOR_KI],
                kd: r[real::AUTOPILOT_ELEVATOR_KD],
            },
            u_d: r[real::U_D],
        },
        external: ExternalSetpoints {
            surge: v.boolean[boolean::SETPOINT_SURGE_EXTERNAL],
            course: v.boolean[boolean::SETPOINT_COURSE_EXTERNAL],
            elevation: v.boolean[boolean::SETPOINT_ELEVATION_EXTERNAL],
        },
    }
}

pub fn inputs(v: &Values) -> Inputs {
    let r = &v.real;
    Inputs {
        commands: Commands {
            n: r[real::N],
            rudder: r[real::DELTA_R],
            elevator: r[real::DELTA_S],
        },
        current: Vector3::new(
            r[real::CURRENT_NORTH],
            r[real::CURRENT_EAST],
            r[real::CURRENT_DOWN],
        ),
        setpoints: Setpoints {
            u_d: r[real::U_D_CMD],
            chi_d: r[real::CHI_D_CMD],
            upsilon_d: r[real::UPSILON_D_CMD],
        },
        residual: [0.0, 0.0],
    }
}

/// Writes every output and calculated parameter of `sim` into `v`.
pub fn write_outputs(sim: &Simulator, v: &mut Values) {
    let o = sim.outputs();
    let r = &mut v.real;
    for (i, idx) in STATE.iter().enumerate() {
        r[*idx] = o.state[i];
    }
    r[real::RUDDER] = o.rudder;
    r[real::ELEVATOR] = o.elevator;
    r[real::N_CMD] = o.applied.n;
    r[real::DELTA_R_CMD] = o.applied.rudder;
    r[real::DELTA_S_CMD] = o.applied.elevator;
    r[real::CURRENT_TOTAL_NORTH] = o.current_total[0];
    r[real::CURRENT_TOTAL_EAST] = o.current_total[1];
    r[real::CURRENT_TOTAL_DOWN] = o.current_total[2];
    let g = o.guidance;
    r[real::S] = g.s;
    r[real::E] = g.e;
    r[real::H] = g.h;
    r[real::CHI] = g.chi;
    r[real::UPSILON] = g.upsilon;
    r[real::CHI_D] = g.chi_d;
    r[real::UPSILON_D] = g.upsilon_d;
    for (i, idx) in real::OBS_E2E.iter().enumerate() {
        r[*idx] = o.observations.e2e[i];
    }
    for (i, idx) in real::OBS_CT.iter().enumerate() {
        r[*idx] = o.observations.ct[i];
    }
    for (i, idx) in real::OBS_VT.iter().enumerate() {
        r[*idx] = o.observations.vt[i];
    }
    r[real::PATH_LENGTH] = sim.path().length();
    v.integer[integer::SEGMENT] = g.segment as i32 + 1;
    v.boolean[boolean::PATH_COMPLETE] = o.path_complete;
}

/// The `path` calculated parameter (formatted once per run, not per step).
pub fn write_path(sim: &Simulator, v: &mut Values) {
    v.string[string::PATH] = sim.path().format();
}
