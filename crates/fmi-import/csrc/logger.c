/* The FMI 2.0 logger is variadic; stable Rust cannot define a variadic function, so this shim formats the
 * message with vsnprintf and hands the finished text to a Rust callback. A message sent with a NULL component
 * environment (the FMI 2.0 examples and some exporters do this) goes to the process-wide fallback sink that Rust
 * installs, instead of being dropped. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

typedef void (*fmi_import_sink)(void *user, const char *instance, int status, const char *category,
                                const char *message);

struct fmi_import_env {
    fmi_import_sink sink;
    void *user;
};

static fmi_import_sink fallback_sink = NULL;

void fmi_import_set_fallback(fmi_import_sink sink) { fallback_sink = sink; }

void fmi_import_logger(void *env, const char *instance, int status, const char *category, const char *format,
                       ...) {
    struct fmi_import_env *e = (struct fmi_import_env *)env;
    struct fmi_import_env fallback = {fallback_sink, NULL};
    if (e == NULL) e = &fallback;
    if (e->sink == NULL || format == NULL) return;
    va_list ap;
    va_start(ap, format);
    va_list again;
    va_copy(again, ap);
    int n = vsnprintf(NULL, 0, format, ap);
    va_end(ap);
    if (n < 0) {
        va_end(again);
        e->sink(e->user, instance, status, category, format);
        return;
    }
    char *buf = (char *)malloc((size_t)n + 1);
    if (buf == NULL) {
        va_end(again);
        return;
    }
    vsnprintf(buf, (size_t)n + 1, format, again);
    va_end(again);
    e->sink(e->user, instance, status, category, buf);
    free(buf);
}
