//! The one place that names variables: model configuration from the parameter values, inputs, and the
//! outputs written back. Everything else in the FMI layer is generic over the generated table.

use super::variables::{
    boolean, enums, integer, real, string, BOOLEAN_START, INTEGER_START, REAL_START,
};
use crate::model::actuators::{ActuatorConfig, Commands};
use crate::model::autopilot::{AutopilotSettings, Gains};
use crate::model::avoidance::Avoidance;
use crate::model::colav::ObstacleConfig;
use crate::model::current::{CurrentConfig, CurrentKind};
use crate::model::integrator::Integrator;
use crate::model::lauv::{LauvParams, FIELDS};
use crate::model::obstacles::grammar;
use crate::model::obstacles::levels::Level;
use crate::model::sensors::SensorConfig;
use crate::model::simulator::{
    Config, ConfigError, ExternalSetpoints, Inputs, PathSource, Setpoints, Simulator, Tunables,
};
use crate::model::sonar::Sonar;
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

/// The measured state, in the state's order.
const MEASURED: [usize; 12] = [
    real::MEASURED_X,
    real::MEASURED_Y,
    real::MEASURED_Z,
    real::MEASURED_PHI,
    real::MEASURED_THETA,
    real::MEASURED_PSI,
    real::MEASURED_U_R,
    real::MEASURED_V_R,
    real::MEASURED_W_R,
    real::MEASURED_P,
    real::MEASURED_Q,
    real::MEASURED_R,
];

/// `vehicle.NAME` of `lauv::FIELDS[i]` sits at `VEHICLE + i` of the Real store: the model description lists them
/// in the table's order (`fmi::tests` checks every name).
pub const VEHICLE: usize = real::VEHICLE_M;

/// The sensors' groups in `sensors::GROUPS` order.
const SENSOR_NOISE: [usize; 4] = [
    real::SENSOR_NOISE_POSITION,
    real::SENSOR_NOISE_ATTITUDE,
    real::SENSOR_NOISE_VELOCITY,
    real::SENSOR_NOISE_RATE,
];
const SENSOR_BIAS: [usize; 4] = [
    real::SENSOR_BIAS_POSITION,
    real::SENSOR_BIAS_ATTITUDE,
    real::SENSOR_BIAS_VELOCITY,
    real::SENSOR_BIAS_RATE,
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
const IGNORABLE: [(usize, &str, usize, &str, bool, &str); 8] = [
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
    (
        real::DELTA_R_RESIDUAL,
        "delta_r_residual",
        boolean::AUTOPILOT_RUDDER,
        "autopilot.rudder",
        false,
        "the rudder follows the input delta_r, which has no autopilot command to correct",
    ),
    (
        real::DELTA_S_RESIDUAL,
        "delta_s_residual",
        boolean::AUTOPILOT_ELEVATOR,
        "autopilot.elevator",
        false,
        "the elevator follows the input delta_s, which has no autopilot command to correct",
    ),
];

/// The inputs set away from their start value that the switches make the model ignore, as `(slot, message)`:
/// `slot` numbers the input (0..8) so that a caller can warn once per input.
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
        let seed = seed(v.integer[integer::PATH_SEED]);
        let n_waypoints = usize::try_from(n)
            .map_err(|_| ConfigError(format!("n_waypoints must be at least 2, got {n}")))?;
        match v.integer[integer::PATH_GENERATOR] {
            enums::PATH_GENERATOR_PAPER => PathSource::Random { seed, n_waypoints },
            enums::PATH_GENERATOR_COLAV => PathSource::RandomColav { seed, n_waypoints },
            other => return Err(ConfigError(format!("path_generator: no such item {other}"))),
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
        obstacles: obstacle_config(v)?,
        vehicle: vehicle(v),
        sensors: SensorConfig {
            noise: SENSOR_NOISE.map(|i| v.real[i]),
            bias: SENSOR_BIAS.map(|i| v.real[i]),
            seed: seed(v.integer[integer::SENSOR_SEED]),
        },
        actuators: ActuatorConfig {
            fin_time_constant: v.real[real::FIN_TIME_CONSTANT],
            thrust_time_constant: v.real[real::ACTUATOR_THRUST_TIME_CONSTANT],
            fin_rate_limit: v.real[real::ACTUATOR_FIN_RATE_LIMIT],
            delay: {
                let d = v.integer[integer::ACTUATOR_DELAY];
                usize::try_from(d)
                    .map_err(|_| ConfigError(format!("actuator.delay must be >= 0, got {d}")))?
            },
        },
    })
}

/// The spheres, the sonar and the collision check: `obstacles`, `obstacle.*`, `sonar.*`, `collision.*`.
fn obstacle_config(v: &Values) -> Result<ObstacleConfig, ConfigError> {
    let given = grammar::parse(&v.string[string::OBSTACLES])
        .map_err(|e| ConfigError(format!("obstacles: {e}")))?;
    let k = v.integer[integer::OBSTACLE_LEVEL];
    let level = Level::from_index(k)
        .ok_or_else(|| ConfigError(format!("obstacle.level: no such item {k}")))?;
    let period = v.integer[integer::SONAR_PERIOD];
    Ok(ObstacleConfig {
        given,
        level,
        seed: seed(v.integer[integer::OBSTACLE_SEED]),
        sonar: Sonar {
            range: v.real[real::SONAR_RANGE],
            span_horizontal: v.real[real::SONAR_SPAN_HORIZONTAL],
            span_vertical: v.real[real::SONAR_SPAN_VERTICAL],
        },
        period: u64::try_from(period)
            .map_err(|_| ConfigError(format!("sonar.period must be at least 1, got {period}")))?,
        safety_radius: v.real[real::COLLISION_SAFETY_RADIUS],
    })
}

/// The vehicle's parameters, `vehicle.*`.
pub fn vehicle(v: &Values) -> LauvParams {
    let mut p = LauvParams::default();
    for (i, field) in FIELDS.iter().enumerate() {
        (field.set)(&mut p, v.real[VEHICLE + i]);
    }
    p
}

/// The settings that another setting overrides, set away from their start value: `(setting, message)`, warned at
/// `fmi2ExitInitializationMode` (a randomized `start.psi` that `start.align_to_path` replaces would otherwise have
/// no effect and no message).
pub fn overridden(v: &Values) -> Vec<String> {
    let mut found = Vec::new();
    let set_real = |i: usize| v.real[i].to_bits() != REAL_START[i].to_bits();
    let set_integer = |i: usize| v.integer[i] != INTEGER_START[i];
    let set_boolean = |i: usize| v.boolean[i] != BOOLEAN_START[i];
    if v.boolean[boolean::START_ALIGN_TO_PATH] {
        for (i, name, angle) in [
            (real::START_THETA, "start.theta", "elevation"),
            (real::START_PSI, "start.psi", "azimuth"),
        ] {
            if set_real(i) {
                found.push(format!(
                    "{name} = {} has no effect: start.align_to_path (true) replaces it by the first segment's {angle}; \
                     set start.align_to_path = false to use it",
                    v.real[i]
                ));
            }
        }
    }
    if !v.string[string::WAYPOINTS].trim().is_empty() {
        for (i, name) in [
            (integer::PATH_SEED, "path_seed"),
            (integer::N_WAYPOINTS, "n_waypoints"),
            (integer::PATH_GENERATOR, "path_generator"),
        ] {
            if set_integer(i) {
                found.push(format!(
                    "{name} = {} has no effect: waypoints is given, so no random path is drawn; set waypoints = \"\" \
                     for a random path",
                    v.integer[i]
                ));
            }
        }
    }
    if v.integer[integer::OBSTACLE_LEVEL] == Level::None as i32
        && set_integer(integer::OBSTACLE_SEED)
    {
        found.push(format!(
            "obstacle.seed = {} has no effect: obstacle.level is none (no sphere is drawn); set obstacle.level to \
             draw spheres",
            v.integer[integer::OBSTACLE_SEED]
        ));
    }
    let model = v.integer[integer::CURRENT_MODEL];
    let drawn = v.boolean[boolean::CURRENT_RANDOMIZE];
    let current_reals = [
        (real::CURRENT_V_MIN, "current.V_min"),
        (real::CURRENT_V_MAX, "current.V_max"),
        (real::CURRENT_MU, "current.mu"),
        (real::CURRENT_V0, "current.V0"),
        (real::CURRENT_ALPHA, "current.alpha"),
        (real::CURRENT_BETA, "current.beta"),
    ];
    if model == enums::CURRENT_MODEL_INPUT_ONLY {
        let mut set: Vec<String> = current_reals
            .iter()
            .filter(|(i, _)| set_real(*i))
            .map(|(i, name)| format!("{name} = {}", v.real[*i]))
            .collect();
        if set_integer(integer::CURRENT_SEED) {
            set.push(format!(
                "current.seed = {}",
                v.integer[integer::CURRENT_SEED]
            ));
        }
        if set_boolean(boolean::CURRENT_RANDOMIZE) {
            set.push(format!("current.randomize = {drawn}"));
        }
        for s in set {
            found.push(format!(
                "{s} has no effect: current.model is input_only (no built-in current); set current.model to use it"
            ));
        }
    } else if drawn {
        for (i, name) in &current_reals[3..] {
            if set_real(*i) {
                found.push(format!(
                    "{name} = {} has no effect: current.randomize (true) draws it from current.seed; set \
                     current.randomize = false to use it",
                    v.real[*i]
                ));
            }
        }
    }
    let exact = SENSOR_NOISE
        .iter()
        .chain(&SENSOR_BIAS)
        .all(|i| v.real[*i] == 0.0);
    if exact && set_integer(integer::SENSOR_SEED) {
        found.push(format!(
            "sensor.seed = {} has no effect: every sensor.noise.* and sensor.bias.* is 0 (exact sensors)",
            v.integer[integer::SENSOR_SEED]
        ));
    }
    found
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
        avoidance: v.boolean[boolean::AVOIDANCE_ENABLED].then(|| Avoidance {
            distance: r[real::AVOIDANCE_DISTANCE],
            margin: r[real::AVOIDANCE_MARGIN],
            gain: r[real::AVOIDANCE_GAIN],
        }),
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
        residual: [r[real::DELTA_R_RESIDUAL], r[real::DELTA_S_RESIDUAL]],
    }
}

/// Writes every output and calculated parameter of `sim` into `v`.
pub fn write_outputs(sim: &Simulator, v: &mut Values) {
    let o = sim.outputs();
    let r = &mut v.real;
    for (i, idx) in STATE.iter().enumerate() {
        r[*idx] = o.state[i];
    }
    for (i, idx) in MEASURED.iter().enumerate() {
        r[*idx] = o.measured[i];
    }
    r[real::RUDDER] = o.rudder;
    r[real::ELEVATOR] = o.elevator;
    r[real::THRUST] = o.thrust;
    r[real::DELTA_R_AUTOPILOT] = o.autopilot.rudder;
    r[real::DELTA_S_AUTOPILOT] = o.autopilot.elevator;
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
    let c = sim.colav_state();
    r[real::CHI_LOS] = c.chi_los;
    r[real::UPSILON_LOS] = c.upsilon_los;
    for (idx, x) in real::OBS_COLAV.iter().zip(&c.obs_colav) {
        r[*idx] = *x;
    }
    r[real::COLLISION_CLEARANCE] = c.collisions.clearance;
    r[real::COLLISION_CLEARANCE_MIN] = c.collisions.clearance_min;
    v.integer[integer::COLLISION_COUNT] = i32::try_from(c.collisions.count).unwrap_or(i32::MAX);
    v.boolean[boolean::COLLISION_OCCURRED] = c.collisions.occurred;
    // Without obstacles the readings stay 0, as `write_constants` wrote them for this model: not rewritten (and
    // re-pooled) at every step.
    if !sim.spheres().is_empty() {
        write_sonar(sim, r);
    }
}

/// The held readings and their pooled blocks of `obs_colav`.
fn write_sonar(sim: &Simulator, r: &mut [f64]) {
    let readings = sim.sonar();
    for (idx, x) in real::SONAR_CLOSENESS.iter().zip(readings) {
        r[*idx] = *x;
    }
    let pooled = crate::model::observation::pool(readings);
    for (idx, x) in real::OBS_COLAV[crate::model::observation::COLAV_STATE..]
        .iter()
        .zip(&pooled)
    {
        r[*idx] = *x;
    }
}

/// The calculated parameters that do not change in a run, written once per run rather than per step: the
/// `path` string (formatted from the whole path), the spheres in use and the vehicle's derived terms; and the
/// sonar's readings, which without obstacles stay as written here.
pub fn write_constants(sim: &Simulator, v: &mut Values) {
    v.string[string::PATH] = sim.path().format();
    v.string[string::OBSTACLES_IN_USE] = grammar::format(sim.spheres());
    let p = &sim.config().vehicle;
    let r = &mut v.real;
    // once per model, whatever an earlier model of this instance left (initialization mode rebuilds it)
    write_sonar(sim, r);
    r[real::VEHICLE_WEIGHT] = p.weight();
    r[real::VEHICLE_BUOYANCY] = p.buoyancy();
    let arrays: [(&[usize], &[f64]); 5] = [
        (&real::VEHICLE_INERTIA, &p.inertia()),
        (&real::VEHICLE_ADDED_MASS, &p.added_mass()),
        (&real::VEHICLE_BODY_LIFT, &p.body_lift()),
        (&real::VEHICLE_FIN_LIFT, &p.fin_lift()),
        (&real::VEHICLE_FIN_CONTROL, &p.fin_control()),
    ];
    for (indices, values) in arrays {
        for (i, x) in indices.iter().zip(values) {
            r[*i] = *x;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::Level;

    /// `obstacle.level`'s items are the model description's (which the policy runtime reads to expand a suite's
    /// `obstacle_level`): the FMU's levels read as the same integers under the same names, and no other.
    #[test]
    fn the_levels_are_the_model_descriptions_items() {
        let md = model_description::read(std::path::Path::new(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/modelDescription/modelDescription.xml"
        )))
        .unwrap();
        let items = md
            .variable("obstacle.level")
            .unwrap()
            .choices()
            .unwrap()
            .unwrap();
        assert!(!items.is_empty());
        for item in &items {
            let level = Level::from_index(item.value);
            assert_eq!(level.map(Level::name), Some(item.name.as_str()), "{item:?}");
            assert_eq!(level.map(|l| l as i32), Some(item.value));
        }
        let highest = items.iter().map(|c| c.value).max().unwrap();
        assert_eq!(Level::from_index(highest + 1), None);
        assert_eq!(Level::from_index(-1), None);
    }
}
