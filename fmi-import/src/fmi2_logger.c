/* The FMI 2.0 logger is a C variadic callback; Rust cannot define one on stable.
 * This shim formats the message with vsnprintf and forwards the finished string. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

extern void quadfmi_fmi2_log_message(void *env, const char *instance, int status,
                                          const char *category, const char *message);

/* Whether a printf format holds a %n conversion, which would make vsnprintf write through a
 * pointer the FMU may not have passed; such a message is shown as it is, unformatted. */
static int has_n_conversion(const char *format) {
    for (const char *p = format; *p != '\0'; p++) {
        if (*p != '%') continue;
        p++;
        if (*p == '%') continue;
        while (*p != '\0' && strchr("-+ #0'123456789.*hlLqjzt", *p) != NULL) p++;
        if (*p == 'n') return 1;
        if (*p == '\0') break;
    }
    return 0;
}

void quadfmi_fmi2_logger(void *env, const char *instance, int status, const char *category,
                              const char *message, ...) {
    char small[1024];
    va_list args;
    va_list copy;
    int needed;

    if (message == NULL) {
        quadfmi_fmi2_log_message(env, instance, status, category, "");
        return;
    }
    if (has_n_conversion(message)) {
        quadfmi_fmi2_log_message(env, instance, status, category, message);
        return;
    }
    va_start(args, message);
    va_copy(copy, args);
    needed = vsnprintf(small, sizeof small, message, args);
    va_end(args);
    if (needed < 0) {
        va_end(copy);
        quadfmi_fmi2_log_message(env, instance, status, category, message);
        return;
    }
    if ((size_t)needed < sizeof small) {
        va_end(copy);
        quadfmi_fmi2_log_message(env, instance, status, category, small);
        return;
    }
    {
        char *large = malloc((size_t)needed + 1);
        if (large == NULL) {
            va_end(copy);
            quadfmi_fmi2_log_message(env, instance, status, category, small);
            return;
        }
        vsnprintf(large, (size_t)needed + 1, message, copy);
        va_end(copy);
        quadfmi_fmi2_log_message(env, instance, status, category, large);
        free(large);
    }
}

/* Memory callbacks handed to FMI 2.0 FMUs. */
void *quadfmi_fmi2_calloc(size_t count, size_t size) { return calloc(count, size); }
void quadfmi_fmi2_free(void *pointer) { free(pointer); }
