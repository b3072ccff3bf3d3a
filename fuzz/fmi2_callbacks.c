/* FMI 2.0 callbacks for the fmi_calls target: the logger checks its strings by reading them. */
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

volatile size_t fuzz_fmi2_logged;

void fuzz_fmi2_logger(void *env, const char *instance, int status, const char *category, const char *message, ...) {
    (void)env;
    (void)status;
    fuzz_fmi2_logged += (instance ? strlen(instance) : 0) + (category ? strlen(category) : 0) + (message ? strlen(message) : 0);
}

void *fuzz_fmi2_calloc(size_t count, size_t size) { return calloc(count, size); }

void fuzz_fmi2_free(void *pointer) { free(pointer); }
