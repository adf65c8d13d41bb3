/* A small FMI 2.0 co-simulation FMU written independently of this project, for the importer's tests:
 *   - a Van der Pol oscillator (x0, x1; parameter mu), explicit Euler with 1 ms internal steps;
 *   - feedthrough of every variable type (real_in -> real_out, int_in -> int_out, bool_in -> bool_out,
 *     string_in -> string_out), read directly;
 *   - a number read from resources/data.txt at instantiation (resource_value), the location percent-decoded;
 *   - log messages sent with a NULL component environment, as the FMI 2.0 examples and some exporters do.
 * Compiled by crates/fmi-import/tests/foreign.rs with the system C compiler. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef void *fmi2Component;
typedef void *fmi2ComponentEnvironment;
typedef void *fmi2FMUstate;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Integer;
typedef int fmi2Boolean;
typedef char fmi2Char;
typedef const fmi2Char *fmi2String;
typedef char fmi2Byte;
typedef enum { fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Pending } fmi2Status;
typedef enum { fmi2ModelExchange, fmi2CoSimulation } fmi2Type;
typedef enum { fmi2DoStepStatus, fmi2PendingStatus, fmi2LastSuccessfulTime, fmi2Terminated } fmi2StatusKind;
typedef void (*fmi2CallbackLogger)(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...);
typedef struct {
    fmi2CallbackLogger logger;
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(fmi2ComponentEnvironment, fmi2Status);
    fmi2ComponentEnvironment componentEnvironment;
} fmi2CallbackFunctions;

#define EXPORT __attribute__((visibility("default")))
#define GUID "{f0e1d2c3-foreign-test-fmu}"

enum { X0, X1, MU, REAL_IN, REAL_OUT, RESOURCE_VALUE, N_REAL };
enum { INT_IN = 10, INT_OUT = 11, BOOL_IN = 20, BOOL_OUT = 21, STRING_IN = 30, STRING_OUT = 31 };

typedef struct {
    double r[N_REAL];
    int i_in, b_in;
    char s_in[256];
    double time;
    char name[64];
    const fmi2CallbackFunctions *cb;
} Model;

/* Logs with a NULL environment on purpose. */
#define LOG(m, status, category, ...) \
    do { if ((m)->cb && (m)->cb->logger) (m)->cb->logger(NULL, (m)->name, status, category, __VA_ARGS__); } while (0)

static int hex(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

/* file:///a/b%20c/ -> /a/b c/ (RFC 3986 percent-decoding); 0 on a malformed location. */
static int decode_location(const char *uri, char *out, size_t n) {
    const char *p = strncmp(uri, "file://", 7) == 0 ? uri + 7 : NULL;
    if (!p) return 0;
    size_t k = 0;
    while (*p && k + 1 < n) {
        if (*p == '%') {
            int a = hex(p[1]), b = a < 0 ? -1 : hex(p[2]);
            if (a < 0 || b < 0) return 0;
            out[k++] = (char)(a * 16 + b);
            p += 3;
        } else {
            out[k++] = *p++;
        }
    }
    out[k] = 0;
    return 1;
}

EXPORT const char *fmi2GetTypesPlatform(void) { return "default"; }
EXPORT const char *fmi2GetVersion(void) { return "2.0"; }

EXPORT fmi2Component fmi2Instantiate(fmi2String name, fmi2Type type, fmi2String guid, fmi2String location,
                                     const fmi2CallbackFunctions *cb, fmi2Boolean visible, fmi2Boolean logging) {
    (void)visible; (void)logging;
    if (!cb || type != fmi2CoSimulation || !guid || strcmp(guid, GUID) != 0 || !location) return NULL;
    Model *m = calloc(1, sizeof(Model));
    if (!m) return NULL;
    m->cb = cb;
    snprintf(m->name, sizeof m->name, "%s", name ? name : "");
    m->r[X0] = 2.0;
    m->r[MU] = 1.0;
    char path[4096], file[4200];
    if (!decode_location(location, path, sizeof path)) {
        LOG(m, fmi2Error, "logStatusError", "malformed resource location %s", location);
        free(m);
        return NULL;
    }
    snprintf(file, sizeof file, "%s%sdata.txt", path, path[strlen(path) - 1] == '/' ? "" : "/");
    FILE *f = fopen(file, "r");
    if (!f || fscanf(f, "%lf", &m->r[RESOURCE_VALUE]) != 1) {
        LOG(m, fmi2Error, "logStatusError", "cannot read %s", file);
        if (f) fclose(f);
        free(m);
        return NULL;
    }
    fclose(f);
    LOG(m, fmi2OK, "logAll", "read %g from %s", m->r[RESOURCE_VALUE], file);
    return m;
}

EXPORT void fmi2FreeInstance(fmi2Component c) { free(c); }
EXPORT fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean on, size_t n, const fmi2String cat[]) {
    (void)c; (void)on; (void)n; (void)cat; return fmi2OK;
}
EXPORT fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean tol_on, fmi2Real tol, fmi2Real t0,
                                      fmi2Boolean stop_on, fmi2Real stop) {
    (void)tol_on; (void)tol; (void)stop_on; (void)stop;
    ((Model *)c)->time = t0;
    return fmi2OK;
}
EXPORT fmi2Status fmi2EnterInitializationMode(fmi2Component c) { (void)c; return fmi2OK; }
EXPORT fmi2Status fmi2ExitInitializationMode(fmi2Component c) { (void)c; return fmi2OK; }
EXPORT fmi2Status fmi2Terminate(fmi2Component c) { (void)c; return fmi2OK; }
EXPORT fmi2Status fmi2Reset(fmi2Component c) {
    Model *m = c;
    double resource = m->r[RESOURCE_VALUE];
    memset(m->r, 0, sizeof m->r);
    m->r[X0] = 2.0; m->r[MU] = 1.0; m->r[RESOURCE_VALUE] = resource; m->time = 0;
    return fmi2OK;
}

EXPORT fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Real v[]) {
    Model *m = c;
    for (size_t k = 0; k < n; k++) {
        if (vr[k] >= N_REAL) return fmi2Error;
        v[k] = vr[k] == REAL_OUT ? m->r[REAL_IN] : m->r[vr[k]];
    }
    return fmi2OK;
}
EXPORT fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Integer v[]) {
    Model *m = c;
    for (size_t k = 0; k < n; k++) {
        if (vr[k] != INT_IN && vr[k] != INT_OUT) return fmi2Error;
        v[k] = m->i_in;
    }
    return fmi2OK;
}
EXPORT fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Boolean v[]) {
    Model *m = c;
    for (size_t k = 0; k < n; k++) {
        if (vr[k] != BOOL_IN && vr[k] != BOOL_OUT) return fmi2Error;
        v[k] = m->b_in;
    }
    return fmi2OK;
}
EXPORT fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2String v[]) {
    Model *m = c;
    for (size_t k = 0; k < n; k++) {
        if (vr[k] != STRING_IN && vr[k] != STRING_OUT) return fmi2Error;
        v[k] = m->s_in;
    }
    return fmi2OK;
}
EXPORT fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Real v[]) {
    Model *m = c;
    for (size_t k = 0; k < n; k++) {
        if (vr[k] != MU && vr[k] != REAL_IN && vr[k] != X0 && vr[k] != X1) return fmi2Error;
        m->r[vr[k]] = v[k];
    }
    return fmi2OK;
}
EXPORT fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Integer v[]) {
    for (size_t k = 0; k < n; k++) {
        if (vr[k] != INT_IN) return fmi2Error;
        ((Model *)c)->i_in = v[k];
    }
    return fmi2OK;
}
EXPORT fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Boolean v[]) {
    for (size_t k = 0; k < n; k++) {
        if (vr[k] != BOOL_IN) return fmi2Error;
        ((Model *)c)->b_in = v[k];
    }
    return fmi2OK;
}
EXPORT fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2String v[]) {
    for (size_t k = 0; k < n; k++) {
        if (vr[k] != STRING_IN || !v[k]) return fmi2Error;
        snprintf(((Model *)c)->s_in, sizeof ((Model *)c)->s_in, "%s", v[k]);
    }
    return fmi2OK;
}

EXPORT fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean no_prior) {
    (void)no_prior;
    Model *m = c;
    int n = (int)llround(h / 1e-3);
    for (int k = 0; k < n; k++) {
        double x0 = m->r[X0], x1 = m->r[X1];
        m->r[X0] = x0 + 1e-3 * x1;
        m->r[X1] = x1 + 1e-3 * (m->r[MU] * (1.0 - x0 * x0) * x1 - x0);
    }
    m->time = t + h;
    LOG(m, fmi2OK, "logAll", "stepped to %g", m->time);
    return fmi2OK;
}

EXPORT fmi2Status fmi2CancelStep(fmi2Component c) { (void)c; return fmi2Error; }
EXPORT fmi2Status fmi2GetStatus(fmi2Component c, fmi2StatusKind s, fmi2Status *v) { (void)c; (void)s; (void)v; return fmi2Discard; }
EXPORT fmi2Status fmi2GetRealStatus(fmi2Component c, fmi2StatusKind s, fmi2Real *v) {
    if (s != fmi2LastSuccessfulTime) return fmi2Discard;
    *v = ((Model *)c)->time;
    return fmi2OK;
}
EXPORT fmi2Status fmi2GetIntegerStatus(fmi2Component c, fmi2StatusKind s, fmi2Integer *v) { (void)c; (void)s; (void)v; return fmi2Discard; }
EXPORT fmi2Status fmi2GetBooleanStatus(fmi2Component c, fmi2StatusKind s, fmi2Boolean *v) {
    (void)c;
    if (s != fmi2Terminated) return fmi2Discard;
    *v = 0;
    return fmi2OK;
}
EXPORT fmi2Status fmi2GetStringStatus(fmi2Component c, fmi2StatusKind s, fmi2String *v) { (void)c; (void)s; (void)v; return fmi2Discard; }

/* Not offered (the model description says so); they answer fmi2Error. */
EXPORT fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *s) { (void)c; (void)s; return fmi2Error; }
EXPORT fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate s) { (void)c; (void)s; return fmi2Error; }
EXPORT fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *s) { (void)c; (void)s; return fmi2Error; }
EXPORT fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate s, size_t *n) { (void)c; (void)s; (void)n; return fmi2Error; }
EXPORT fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate s, fmi2Byte b[], size_t n) { (void)c; (void)s; (void)b; (void)n; return fmi2Error; }
EXPORT fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte b[], size_t n, fmi2FMUstate *s) { (void)c; (void)b; (void)n; (void)s; return fmi2Error; }
EXPORT fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference u[], size_t nu,
                                               const fmi2ValueReference z[], size_t nz, const fmi2Real dz[],
                                               fmi2Real du[]) {
    (void)c; (void)u; (void)nu; (void)z; (void)nz; (void)dz; (void)du; return fmi2Error;
}
EXPORT fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                              const fmi2Integer o[], const fmi2Real v[]) {
    (void)c; (void)vr; (void)n; (void)o; (void)v; return fmi2Error;
}
EXPORT fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                               const fmi2Integer o[], fmi2Real v[]) {
    (void)c; (void)vr; (void)n; (void)o; (void)v; return fmi2Error;
}
