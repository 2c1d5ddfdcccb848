/* A variadic fmi2CallbackLogger for the tests of fmi2-export: formats the
 * message with vsnprintf and hands the result to the sink function whose
 * pointer is the first field of the componentEnvironment. */
#include <stdarg.h>
#include <stdio.h>

typedef void (*sink_fn)(void *env, const char *instance, int status,
                        const char *category, const char *message);
typedef struct { sink_fn sink; } env_head;

void fmi2_test_logger(void *env, const char *instance, int status,
                      const char *category, const char *format, ...) {
    char buf[8192];
    va_list ap;
    va_start(ap, format);
    vsnprintf(buf, sizeof buf, format, ap);
    va_end(ap);
    if (env) ((env_head *)env)->sink(env, instance, status, category, buf);
}
