/*
 * heading_controller: a PD heading controller as an FMI 2.0 co-simulation FMU, the external controller of the
 * example systems (examples/systems). Built by auv_fmu_gym.cosim.examples.build_c_fmu with the FMI headers from FMPy.
 *
 * Sign convention of the vehicle: a positive rudder turns it to port, i.e. reduces psi. Hence
 *     delta_r = clamp(-kp * ssa(psi_d - psi) + kd * r, -pi/6, pi/6).
 *
 * Timing: the controller is sampled. fmi2DoStep(t, h) computes delta_r from the inputs set for t and holds it as the
 * output at t + h; setting an input in step mode does not change delta_r until the next step (no direct
 * feedthrough, ModelStructure dependencies=""), so every master that sets inputs before a step and reads outputs
 * after it sees the same values. In initialization mode delta_r follows the inputs at once, so that a master's
 * initial fixed-point iteration hands the vehicle the command for its initial heading.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"

#define GUID "{5f3b1c2e-8a47-4d19-b6e0-7c2a9d4e1f38}"
/* M_PI is not ISO C. */
#define PI 3.14159265358979323846
#define DELTA_MAX (PI / 6.0)

/* Value references, as in modelDescription.xml. */
enum { VR_PSI = 1, VR_R = 2, VR_DELTA_R = 3, VR_PSI_D = 4, VR_KP = 5, VR_KD = 6 };

#define START_PSI_D 0.5
#define START_KP 1.0
#define START_KD 2.0

typedef enum { ST_INSTANTIATED, ST_INIT, ST_STEP, ST_TERMINATED, ST_ERROR } State;

typedef struct {
    fmi2CallbackLogger logger;
    fmi2ComponentEnvironment env;
    char *name;
    fmi2Boolean logging_on;
    State state;
    double time;
    double stop_time;
    fmi2Boolean stop_time_defined;
    double psi, r, psi_d, kp, kd;
    double delta_r;
} Instance;

static const char *state_name(State s)
{
    switch (s) {
    case ST_INSTANTIATED: return "instantiated";
    case ST_INIT: return "initialization mode";
    case ST_STEP: return "step mode";
    case ST_TERMINATED: return "terminated";
    default: return "error";
    }
}

/* The importer's logger is printf-like, but some importers (ctypes callbacks without a C shim) show the format
 * string as it is: pass the formatted text as the format, every '%' doubled, and no arguments. */
static void log_msg(Instance *c, fmi2Status status, const char *category, const char *fmt, ...)
{
    char buf[512], escaped[1024];
    size_t i, j = 0;
    va_list ap;
    if (!c || !c->logger) return;
    /* Errors are always reported, so that a refused call says why; everything else only with logging on. */
    if (status != fmi2Error && status != fmi2Fatal && !c->logging_on) return;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    for (i = 0; buf[i] && j + 2 < sizeof escaped; i++) {
        if (buf[i] == '%') escaped[j++] = '%';
        escaped[j++] = buf[i];
    }
    escaped[j] = '\0';
    c->logger(c->env, c->name, status, category, escaped);
}

static fmi2Status fail(Instance *c, const char *fmt, const char *detail)
{
    log_msg(c, fmi2Error, "logStatusError", fmt, detail);
    c->state = ST_ERROR;
    return fmi2Error;
}

static fmi2Status illegal(Instance *c, const char *function)
{
    char buf[160];
    snprintf(buf, sizeof buf, "%s: illegal call sequence in state '%s'", function, state_name(c->state));
    return fail(c, "%s", buf);
}

/* Smallest signed angle, in [-pi, pi). */
static double ssa(double a)
{
    double w = fmod(a + PI, 2.0 * PI);
    if (w < 0) w += 2.0 * PI;
    return w - PI;
}

static void update_output(Instance *c)
{
    double d = -c->kp * ssa(c->psi_d - c->psi) + c->kd * c->r;
    c->delta_r = d > DELTA_MAX ? DELTA_MAX : (d < -DELTA_MAX ? -DELTA_MAX : d);
}

static void set_defaults(Instance *c)
{
    c->psi = 0.0;
    c->r = 0.0;
    c->psi_d = START_PSI_D;
    c->kp = START_KP;
    c->kd = START_KD;
    c->time = 0.0;
    c->stop_time = 0.0;
    c->stop_time_defined = fmi2False;
    update_output(c);
}

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char *fmi2GetVersion(void) { return fmi2Version; }

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation, const fmi2CallbackFunctions *functions,
                              fmi2Boolean visible, fmi2Boolean loggingOn)
{
    Instance tmp = {0};
    Instance *c;
    (void)fmuResourceLocation;
    (void)visible;
    tmp.logger = functions ? functions->logger : NULL;
    tmp.env = functions ? functions->componentEnvironment : NULL;
    tmp.name = (char *)(instanceName ? instanceName : "heading_controller");
    tmp.logging_on = fmi2True;
    if (!instanceName || !*instanceName) {
        log_msg(&tmp, fmi2Error, "logStatusError", "fmi2Instantiate: missing instance name");
        return NULL;
    }
    if (fmuType != fmi2CoSimulation) {
        log_msg(&tmp, fmi2Error, "logStatusError", "fmi2Instantiate: only co-simulation is supported");
        return NULL;
    }
    if (!fmuGUID || strcmp(fmuGUID, GUID) != 0) {
        log_msg(&tmp, fmi2Error, "logStatusError", "fmi2Instantiate: GUID %s does not match " GUID,
                fmuGUID ? fmuGUID : "(null)");
        return NULL;
    }
    /* canNotUseMemoryManagementFunctions="true": the callbacks may be absent, so the C library allocates. */
    c = calloc(1, sizeof *c);
    if (!c) return NULL;
    c->name = malloc(strlen(instanceName) + 1);
    if (!c->name) {
        free(c);
        return NULL;
    }
    strcpy(c->name, instanceName);
    c->logger = tmp.logger;
    c->env = tmp.env;
    c->logging_on = loggingOn;
    c->state = ST_INSTANTIATED;
    set_defaults(c);
    return c;
}

void fmi2FreeInstance(fmi2Component comp)
{
    Instance *c = comp;
    if (!c) return;
    free(c->name);
    free(c);
}

fmi2Status fmi2SetDebugLogging(fmi2Component comp, fmi2Boolean loggingOn, size_t nCategories,
                               const fmi2String categories[])
{
    Instance *c = comp;
    static const char *known[] = {"logEvents", "logStatusWarning", "logStatusError", "logAll"};
    size_t i, k;
    if (!c) return fmi2Error;
    for (i = 0; i < nCategories; i++) {
        int found = 0;
        for (k = 0; k < sizeof known / sizeof known[0]; k++)
            if (categories[i] && strcmp(categories[i], known[k]) == 0) found = 1;
        if (!found) return fail(c, "fmi2SetDebugLogging: unknown log category '%s'", categories[i] ? categories[i] : "");
    }
    c->logging_on = loggingOn;
    return fmi2OK;
}

fmi2Status fmi2SetupExperiment(fmi2Component comp, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                               fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime)
{
    Instance *c = comp;
    (void)toleranceDefined;
    (void)tolerance;
    if (!c) return fmi2Error;
    if (c->state != ST_INSTANTIATED) return illegal(c, "fmi2SetupExperiment");
    if (!isfinite(startTime) || (stopTimeDefined && !(stopTime >= startTime)))
        return fail(c, "%s", "fmi2SetupExperiment: the start time must be finite and not after the stop time");
    c->time = startTime;
    c->stop_time_defined = stopTimeDefined;
    c->stop_time = stopTime;
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component comp)
{
    Instance *c = comp;
    if (!c) return fmi2Error;
    if (c->state != ST_INSTANTIATED) return illegal(c, "fmi2EnterInitializationMode");
    c->state = ST_INIT;
    update_output(c);
    return fmi2OK;
}

fmi2Status fmi2ExitInitializationMode(fmi2Component comp)
{
    Instance *c = comp;
    if (!c) return fmi2Error;
    if (c->state != ST_INIT) return illegal(c, "fmi2ExitInitializationMode");
    update_output(c);
    c->state = ST_STEP;
    return fmi2OK;
}

fmi2Status fmi2Terminate(fmi2Component comp)
{
    Instance *c = comp;
    if (!c) return fmi2Error;
    if (c->state != ST_STEP && c->state != ST_INIT && c->state != ST_ERROR) return illegal(c, "fmi2Terminate");
    c->state = ST_TERMINATED;
    return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component comp)
{
    Instance *c = comp;
    if (!c) return fmi2Error;
    set_defaults(c);
    c->state = ST_INSTANTIATED;
    return fmi2OK;
}

/* ---- getters and setters ---- */

static int can_get(State s) { return s != ST_INSTANTIATED; }

fmi2Status fmi2GetReal(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[])
{
    Instance *c = comp;
    size_t i;
    char buf[96];
    if (!c) return fmi2Error;
    if (!can_get(c->state)) return illegal(c, "fmi2GetReal");
    for (i = 0; i < nvr; i++) {
        switch (vr[i]) {
        case VR_PSI: value[i] = c->psi; break;
        case VR_R: value[i] = c->r; break;
        case VR_DELTA_R: value[i] = c->delta_r; break;
        case VR_PSI_D: value[i] = c->psi_d; break;
        case VR_KP: value[i] = c->kp; break;
        case VR_KD: value[i] = c->kd; break;
        default:
            snprintf(buf, sizeof buf, "fmi2GetReal: no Real variable has value reference %u", (unsigned)vr[i]);
            return fail(c, "%s", buf);
        }
    }
    return fmi2OK;
}

fmi2Status fmi2SetReal(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, const fmi2Real value[])
{
    Instance *c = comp;
    size_t i;
    char buf[128];
    if (!c) return fmi2Error;
    if (c->state != ST_INSTANTIATED && c->state != ST_INIT && c->state != ST_STEP) return illegal(c, "fmi2SetReal");
    /* Check everything first, so that a refused call changes nothing. */
    for (i = 0; i < nvr; i++) {
        if (vr[i] == VR_DELTA_R) {
            return fail(c, "%s", "fmi2SetReal: delta_r is an output and cannot be set");
        } else if (vr[i] != VR_PSI && vr[i] != VR_R && vr[i] != VR_PSI_D && vr[i] != VR_KP && vr[i] != VR_KD) {
            snprintf(buf, sizeof buf, "fmi2SetReal: no Real variable has value reference %u", (unsigned)vr[i]);
            return fail(c, "%s", buf);
        }
        if (!isfinite(value[i])) {
            snprintf(buf, sizeof buf, "fmi2SetReal: value reference %u: %g is not a finite number", (unsigned)vr[i],
                     value[i]);
            return fail(c, "%s", buf);
        }
    }
    for (i = 0; i < nvr; i++) {
        switch (vr[i]) {
        case VR_PSI: c->psi = value[i]; break;
        case VR_R: c->r = value[i]; break;
        case VR_PSI_D: c->psi_d = value[i]; break;
        case VR_KP: c->kp = value[i]; break;
        case VR_KD: c->kd = value[i]; break;
        default: break;
        }
    }
    if (c->state != ST_STEP) update_output(c);
    return fmi2OK;
}

static fmi2Status no_such_type(Instance *c, const char *function, size_t nvr, const fmi2ValueReference vr[],
                               int setter)
{
    char buf[128];
    if (!c) return fmi2Error;
    if (setter ? (c->state != ST_INSTANTIATED && c->state != ST_INIT && c->state != ST_STEP) : !can_get(c->state))
        return illegal(c, function);
    if (nvr == 0) return fmi2OK;
    snprintf(buf, sizeof buf, "%s: the FMU has no variable of this type (value reference %u)", function,
             (unsigned)vr[0]);
    return fail(c, "%s", buf);
}

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Integer value[])
{
    (void)value;
    return no_such_type(c, "fmi2GetInteger", nvr, vr, 0);
}
fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Boolean value[])
{
    (void)value;
    return no_such_type(c, "fmi2GetBoolean", nvr, vr, 0);
}
fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2String value[])
{
    (void)value;
    return no_such_type(c, "fmi2GetString", nvr, vr, 0);
}
fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Integer value[])
{
    (void)value;
    return no_such_type(c, "fmi2SetInteger", nvr, vr, 1);
}
fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Boolean value[])
{
    (void)value;
    return no_such_type(c, "fmi2SetBoolean", nvr, vr, 1);
}
fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2String value[])
{
    (void)value;
    return no_such_type(c, "fmi2SetString", nvr, vr, 1);
}

/* ---- what the model description says it cannot do ---- */

static fmi2Status unsupported(fmi2Component comp, const char *function, const char *why)
{
    Instance *c = comp;
    if (!c) return fmi2Error;
    log_msg(c, fmi2Error, "logStatusError", "%s is not supported: %s", function, why);
    return fmi2Error;
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *s)
{
    (void)s;
    return unsupported(c, "fmi2GetFMUstate", "canGetAndSetFMUstate=\"false\"");
}
fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate s)
{
    (void)s;
    return unsupported(c, "fmi2SetFMUstate", "canGetAndSetFMUstate=\"false\"");
}
fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *s)
{
    (void)s;
    return unsupported(c, "fmi2FreeFMUstate", "canGetAndSetFMUstate=\"false\"");
}
fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate s, size_t *size)
{
    (void)s;
    (void)size;
    return unsupported(c, "fmi2SerializedFMUstateSize", "canSerializeFMUstate=\"false\"");
}
fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate s, fmi2Byte data[], size_t size)
{
    (void)s;
    (void)data;
    (void)size;
    return unsupported(c, "fmi2SerializeFMUstate", "canSerializeFMUstate=\"false\"");
}
fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte data[], size_t size, fmi2FMUstate *s)
{
    (void)data;
    (void)size;
    (void)s;
    return unsupported(c, "fmi2DeSerializeFMUstate", "canSerializeFMUstate=\"false\"");
}
fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference u[], size_t nu,
                                        const fmi2ValueReference z[], size_t nz, const fmi2Real dv[], fmi2Real dz[])
{
    (void)u;
    (void)nu;
    (void)z;
    (void)nz;
    (void)dv;
    (void)dz;
    return unsupported(c, "fmi2GetDirectionalDerivative", "providesDirectionalDerivative=\"false\"");
}
fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                       const fmi2Integer order[], const fmi2Real value[])
{
    (void)vr;
    (void)nvr;
    (void)order;
    (void)value;
    return unsupported(c, "fmi2SetRealInputDerivatives", "canInterpolateInputs=\"false\"");
}
fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                        const fmi2Integer order[], fmi2Real value[])
{
    (void)vr;
    (void)nvr;
    (void)order;
    (void)value;
    return unsupported(c, "fmi2GetRealOutputDerivatives", "maxOutputDerivativeOrder=\"0\"");
}
fmi2Status fmi2CancelStep(fmi2Component c)
{
    return unsupported(c, "fmi2CancelStep", "canRunAsynchronuously=\"false\", a step never runs in the background");
}

/* ---- stepping ---- */

fmi2Status fmi2DoStep(fmi2Component comp, fmi2Real t, fmi2Real h, fmi2Boolean noSetFMUStatePriorToCurrentPoint)
{
    Instance *c = comp;
    char buf[192];
    (void)noSetFMUStatePriorToCurrentPoint;
    if (!c) return fmi2Error;
    if (c->state != ST_STEP) return illegal(c, "fmi2DoStep");
    if (!(h > 0) || !isfinite(h)) {
        snprintf(buf, sizeof buf, "fmi2DoStep: the step size %g is not positive", h);
        return fail(c, "%s", buf);
    }
    /* Masters count time differently (libcosim in integer nanoseconds, others by adding doubles): allow rounding. */
    if (fabs(t - c->time) > 1e-9 * fmax(1.0, fabs(t))) {
        snprintf(buf, sizeof buf, "fmi2DoStep: the step starts at %.17g, the last communication point is %.17g", t,
                 c->time);
        return fail(c, "%s", buf);
    }
    if (c->stop_time_defined && t + h > c->stop_time + 1e-9 * fmax(1.0, fabs(c->stop_time))) {
        snprintf(buf, sizeof buf, "fmi2DoStep: the step ends at %.17g, after the stop time %.17g", t + h,
                 c->stop_time);
        return fail(c, "%s", buf);
    }
    update_output(c);
    c->time = t + h;
    return fmi2OK;
}

static fmi2Status no_status(fmi2Component comp, const char *function, int kind)
{
    Instance *c = comp;
    if (!c) return fmi2Error;
    log_msg(c, fmi2Discard, "logStatusWarning", "%s: status kind %d is not provided (steps run synchronously)",
            function, kind);
    return fmi2Discard;
}

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status *value)
{
    (void)value;
    return no_status(c, "fmi2GetStatus", (int)s);
}
fmi2Status fmi2GetRealStatus(fmi2Component comp, const fmi2StatusKind s, fmi2Real *value)
{
    Instance *c = comp;
    if (c && s == fmi2LastSuccessfulTime && value) {
        *value = c->time;
        return fmi2OK;
    }
    return no_status(comp, "fmi2GetRealStatus", (int)s);
}
fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer *value)
{
    (void)value;
    return no_status(c, "fmi2GetIntegerStatus", (int)s);
}
fmi2Status fmi2GetBooleanStatus(fmi2Component comp, const fmi2StatusKind s, fmi2Boolean *value)
{
    Instance *c = comp;
    if (c && s == fmi2Terminated && value) {
        *value = fmi2False;
        return fmi2OK;
    }
    return no_status(comp, "fmi2GetBooleanStatus", (int)s);
}
fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String *value)
{
    (void)value;
    return no_status(c, "fmi2GetStringStatus", (int)s);
}
