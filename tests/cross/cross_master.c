/* The closed loop of the CoGiRo FMUs as a C importer on another platform
 * runs it: built for the target (x86_64-w64-mingw32-gcc for Windows,
 * aarch64-linux-gnu-gcc for ARM Linux, the host's cc for linux64), it loads
 * <fmu dir>/binaries/<platform>/<id>.<dll|so> of the unzipped FMUs with
 * LoadLibrary / dlopen, couples them as the project's master does
 * (master/README.md, "Coupling scheme": at each t_k the plant's pose,
 * velocity, winch angles and winch speeds go to the controller, through the
 * sensors FMU if there is one (master/connections/cogiro-sensors.txt), then
 * the controller's torque to the plant, then all step from t_k; t_k = k h,
 * as the Rust master counts time) and writes the trajectory.
 *
 *   cross_master PLANT_DIR CONTROLLER_DIR PLATFORM STEP STOP OUT.csv \
 *       [--sensors SENSORS_DIR] [INSTANCE.NAME=VALUE ...]
 *
 * PLATFORM is the folder under binaries/ (win64, linux64, aarch64-linux).
 * INSTANCE is plant, controller or sensors; NAME a Real, Integer or Boolean
 * parameter, or an array's name for each of its elements (as the masters'
 * presets), set in initialization mode; Booleans as 0/1 or false/true.
 * Value references come from each FMU's modelDescription.xml, by name.
 * OUT.csv: time, plant pose[1..6], plant velocity[1..6], controller
 * torque[1..8], every value printed with 17 significant digits (a double's
 * exact round trip), one row per communication point.
 * Exit status 1 with a message on any error. Self-contained: the few FMI 2.0
 * types are declared here, as in master/tests/fixtures/toy_fmu.c. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef _WIN32
#include <windows.h>
#define LIB_EXT ".dll"
#define PATH_SEP '\\'
#else
#include <dlfcn.h>
#define LIB_EXT ".so"
#define PATH_SEP '/'
#endif

typedef void *fmi2Component;
typedef void *fmi2ComponentEnvironment;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Boolean;
typedef const char *fmi2String;
typedef enum { fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Pending } fmi2Status;
typedef enum { fmi2ModelExchange, fmi2CoSimulation } fmi2Type;
typedef void (*fmi2CallbackLogger)(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String,
                                   fmi2String, ...);
typedef struct {
    fmi2CallbackLogger logger;
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(fmi2ComponentEnvironment, fmi2Status);
    fmi2ComponentEnvironment componentEnvironment;
} fmi2CallbackFunctions;

typedef fmi2Component (*Instantiate)(fmi2String, fmi2Type, fmi2String, fmi2String,
                                     const fmi2CallbackFunctions *, fmi2Boolean, fmi2Boolean);
typedef fmi2Status (*SetupExperiment)(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean,
                                      fmi2Real);
typedef fmi2Status (*NoArgs)(fmi2Component);
typedef fmi2Status (*GetSetReal)(fmi2Component, const fmi2ValueReference *, size_t, fmi2Real *);
typedef int fmi2Integer;
typedef fmi2Status (*SetInteger)(fmi2Component, const fmi2ValueReference *, size_t,
                                 const fmi2Integer *);
typedef fmi2Status (*DoStep)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean);
typedef void (*FreeInstance)(fmi2Component);

#define N_POSE 6
#define N_TORQUE 8
/* The signals the controller reads: pose, velocity, winch_angle, winch_speed. */
#define N_SIGNALS (2 * N_POSE + 2 * N_TORQUE)
#define MAX_PARAMETERS 256

typedef struct {
    const char *name; /* instance name */
    char guid[128];
    Instantiate instantiate;
    SetupExperiment setup_experiment;
    NoArgs enter_initialization, exit_initialization, terminate;
    GetSetReal get_real, set_real;
    SetInteger set_integer, set_boolean;
    DoStep do_step;
    FreeInstance free_instance;
    fmi2Component c;
    char *xml;
    /* Parameters to set in initialization mode (value references by type). */
    int n_parameters;
    fmi2ValueReference parameter_vr[MAX_PARAMETERS];
    char parameter_type[MAX_PARAMETERS]; /* 'R', 'I' or 'B' */
    double parameter_value[MAX_PARAMETERS];
} Fmu;

static void die(const char *what, const char *detail) {
    fprintf(stderr, "cross_master: %s%s%s\n", what, detail ? ": " : "", detail ? detail : "");
    exit(1);
}

static void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    (void)env;
    if (status == fmi2OK) return;
    va_list args;
    va_start(args, message);
    fprintf(stderr, "[%s %s %d] ", instance ? instance : "?", category ? category : "?", status);
    vfprintf(stderr, message, args);
    fputc('\n', stderr);
    va_end(args);
}

static char *read_file(const char *path) {
    FILE *f = fopen(path, "rb");
    if (!f) die("cannot open", path);
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *text = malloc((size_t)n + 1);
    if (!text || fread(text, 1, (size_t)n, f) != (size_t)n) die("cannot read", path);
    text[n] = 0;
    fclose(f);
    return text;
}

/* The value of attribute `key` in the element starting at `element` (up to
 * its '>'), copied into out; 0 if absent. The model descriptions are written
 * by fmi2-export: attributes in double quotes, no '>' inside values. */
static int attribute(const char *element, const char *key, char *out, size_t size) {
    const char *end = strchr(element, '>');
    size_t key_len = strlen(key);
    for (const char *p = element; p && p < end; p = strchr(p + 1, ' ')) {
        if (strncmp(p + 1, key, key_len) == 0 && strncmp(p + 1 + key_len, "=\"", 2) == 0) {
            const char *value = p + 1 + key_len + 2;
            const char *close = strchr(value, '"');
            size_t n = (size_t)(close - value);
            if (n >= size) n = size - 1;
            memcpy(out, value, n);
            out[n] = 0;
            return 1;
        }
    }
    return 0;
}

/* The element of the ScalarVariable `name` in model description `xml`, NULL if none. */
static const char *find_variable(const char *xml, const char *name) {
    char found[256];
    for (const char *p = strstr(xml, "<ScalarVariable "); p; p = strstr(p + 1, "<ScalarVariable ")) {
        if (attribute(p, "name", found, sizeof found) && strcmp(found, name) == 0) return p;
    }
    return NULL;
}

static fmi2ValueReference reference_of(const char *element, const char *name) {
    char vr[32];
    if (!attribute(element, "valueReference", vr, sizeof vr)) die("no valueReference for", name);
    return (fmi2ValueReference)strtoul(vr, NULL, 10);
}

/* The value reference of the variable `name` in model description `xml`. */
static fmi2ValueReference value_reference(const char *xml, const char *name) {
    const char *element = find_variable(xml, name);
    if (!element) die("no variable named", name);
    return reference_of(element, name);
}

/* vrs[i] = value reference of "<array>[i+1]". */
static void array_references(const char *xml, const char *array, fmi2ValueReference *vrs, int n) {
    char name[64];
    for (int i = 0; i < n; i++) {
        snprintf(name, sizeof name, "%s[%d]", array, i + 1);
        vrs[i] = value_reference(xml, name);
    }
}

static void *symbol(void *library, const char *name) {
#ifdef _WIN32
    void *f = (void *)GetProcAddress((HMODULE)library, name);
#else
    void *f = dlsym(library, name);
#endif
    if (!f) die("missing FMI function", name);
    return f;
}

/* Loads <dir>/binaries/<platform>/<id><ext> and reads <dir>/modelDescription.xml. */
static char *load(Fmu *fmu, const char *dir, const char *platform, const char *id) {
    char path[4096];
    snprintf(path, sizeof path, "%s%cmodelDescription.xml", dir, PATH_SEP);
    char *xml = read_file(path);
    const char *root = strstr(xml, "<fmiModelDescription ");
    if (!root || !attribute(root, "guid", fmu->guid, sizeof fmu->guid)) die("no guid in", path);
    snprintf(path, sizeof path, "%s%cbinaries%c%s%c%s%s", dir, PATH_SEP, PATH_SEP, platform,
             PATH_SEP, id, LIB_EXT);
#ifdef _WIN32
    void *library = (void *)LoadLibraryA(path);
    if (!library) {
        char code[32];
        snprintf(code, sizeof code, "%s (error %lu)", path, (unsigned long)GetLastError());
        die("LoadLibrary failed", code);
    }
#else
    void *library = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!library) die("dlopen failed", dlerror());
#endif
    fmu->instantiate = (Instantiate)symbol(library, "fmi2Instantiate");
    fmu->setup_experiment = (SetupExperiment)symbol(library, "fmi2SetupExperiment");
    fmu->enter_initialization = (NoArgs)symbol(library, "fmi2EnterInitializationMode");
    fmu->exit_initialization = (NoArgs)symbol(library, "fmi2ExitInitializationMode");
    fmu->terminate = (NoArgs)symbol(library, "fmi2Terminate");
    fmu->get_real = (GetSetReal)symbol(library, "fmi2GetReal");
    fmu->set_real = (GetSetReal)symbol(library, "fmi2SetReal");
    fmu->set_integer = (SetInteger)symbol(library, "fmi2SetInteger");
    fmu->set_boolean = (SetInteger)symbol(library, "fmi2SetBoolean");
    fmu->do_step = (DoStep)symbol(library, "fmi2DoStep");
    fmu->free_instance = (FreeInstance)symbol(library, "fmi2FreeInstance");
    fmu->xml = xml;
    return xml;
}

/* Adds the parameter `name` (or each element of the array `name`) = value. */
static void add_parameter(Fmu *fmu, const char *name, const char *value) {
    char element_name[128];
    for (int i = 0;; i++) {
        const char *element;
        if (i == 0) {
            element = find_variable(fmu->xml, name);
            if (!element) continue;
            snprintf(element_name, sizeof element_name, "%s", name);
        } else {
            snprintf(element_name, sizeof element_name, "%s[%d]", name, i);
            element = find_variable(fmu->xml, element_name);
            if (!element) {
                if (i == 1) die("no parameter named", name);
                break;
            }
        }
        if (fmu->n_parameters == MAX_PARAMETERS) die("too many parameters for", fmu->name);
        int k = fmu->n_parameters++;
        const char *type = strchr(element, '>');
        while (type && (*type == '>' || *type == ' ' || *type == '\n' || *type == '\r')) type++;
        fmu->parameter_vr[k] = reference_of(element, element_name);
        if (type && strncmp(type, "<Real", 5) == 0) {
            fmu->parameter_type[k] = 'R';
        } else if (type && strncmp(type, "<Integer", 8) == 0) {
            fmu->parameter_type[k] = 'I';
        } else if (type && strncmp(type, "<Boolean", 8) == 0) {
            fmu->parameter_type[k] = 'B';
        } else {
            die("not a Real, Integer or Boolean parameter", element_name);
        }
        if (strcmp(value, "true") == 0) {
            fmu->parameter_value[k] = 1.0;
        } else if (strcmp(value, "false") == 0) {
            fmu->parameter_value[k] = 0.0;
        } else {
            char *end;
            fmu->parameter_value[k] = strtod(value, &end);
            if (end == value || *end) die("not a number", value);
        }
        if (i == 0) return;
    }
}

static void check(fmi2Status status, const Fmu *fmu, const char *call, double t) {
    if (status == fmi2OK || status == fmi2Warning) return;
    fprintf(stderr, "cross_master: %s: %s returned status %d at t = %.17g\n", fmu->name, call,
            (int)status, t);
    exit(1);
}

static const fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};

static void start(Fmu *fmu, const char *dir, double stop) {
    char uri[4200];
    /* A file URI of the FMU's resources folder (these FMUs read none). */
    snprintf(uri, sizeof uri, "file:///%s/resources", dir[0] == '/' ? dir + 1 : dir);
    for (char *p = uri; *p; p++)
        if (*p == '\\') *p = '/';
    fmu->c = fmu->instantiate(fmu->name, fmi2CoSimulation, fmu->guid, uri, &callbacks, 0, 0);
    if (!fmu->c) die("fmi2Instantiate returned NULL for", fmu->name);
    check(fmu->setup_experiment(fmu->c, 0, 0.0, 0.0, 1, stop), fmu, "fmi2SetupExperiment", 0.0);
    check(fmu->enter_initialization(fmu->c), fmu, "fmi2EnterInitializationMode", 0.0);
    for (int k = 0; k < fmu->n_parameters; k++) {
        const fmi2ValueReference *vr = &fmu->parameter_vr[k];
        fmi2Real real = fmu->parameter_value[k];
        fmi2Integer integer = (fmi2Integer)real;
        fmi2Status status = fmu->parameter_type[k] == 'R' ? fmu->set_real(fmu->c, vr, 1, &real)
                            : fmu->parameter_type[k] == 'I' ? fmu->set_integer(fmu->c, vr, 1, &integer)
                                                            : fmu->set_boolean(fmu->c, vr, 1, &integer);
        check(status, fmu, "fmi2SetReal/Integer/Boolean (parameter)", 0.0);
    }
    check(fmu->exit_initialization(fmu->c), fmu, "fmi2ExitInitializationMode", 0.0);
}

/* vrs = the value references of the signals the controller reads, on an FMU
 * whose variables are named `prefix` + pose, velocity, winch_angle, winch_speed. */
static void signal_references(const char *xml, const char *prefix, fmi2ValueReference *vrs) {
    static const char *names[4] = {"pose", "velocity", "winch_angle", "winch_speed"};
    static const int sizes[4] = {N_POSE, N_POSE, N_TORQUE, N_TORQUE};
    char name[64];
    for (int s = 0, at = 0; s < 4; at += sizes[s], s++) {
        snprintf(name, sizeof name, "%s%s", prefix, names[s]);
        array_references(xml, name, vrs + at, sizes[s]);
    }
}

int main(int argc, char **argv) {
    if (argc < 7) {
        fprintf(stderr, "usage: cross_master PLANT_DIR CONTROLLER_DIR PLATFORM STEP STOP OUT.csv "
                        "[--sensors SENSORS_DIR] [INSTANCE.NAME=VALUE ...]\n");
        return 1;
    }
    const char *platform = argv[3];
    double h = strtod(argv[4], NULL), stop = strtod(argv[5], NULL);
    if (!(h > 0) || !(stop >= h)) die("STEP must be > 0 and STOP >= STEP", NULL);
    Fmu plant = {.name = "plant"}, controller = {.name = "controller"}, sensors = {.name = "sensors"};
    load(&plant, argv[1], platform, "cogiro_plant");
    load(&controller, argv[2], platform, "cogiro_controller");
    int arg = 7, with_sensors = 0;
    const char *sensors_dir = NULL;
    if (argc > arg + 1 && strcmp(argv[arg], "--sensors") == 0) {
        sensors_dir = argv[arg + 1];
        load(&sensors, sensors_dir, platform, "cogiro_sensors");
        with_sensors = 1;
        arg += 2;
    }
    for (; arg < argc; arg++) {
        char setting[256];
        snprintf(setting, sizeof setting, "%s", argv[arg]);
        char *dot = strchr(setting, '.'), *equals = strchr(setting, '=');
        if (!dot || !equals || equals < dot) die("not INSTANCE.NAME=VALUE", argv[arg]);
        *dot = 0;
        *equals = 0;
        Fmu *target = strcmp(setting, "plant") == 0        ? &plant
                      : strcmp(setting, "controller") == 0 ? &controller
                      : strcmp(setting, "sensors") == 0 && with_sensors ? &sensors
                                                                         : NULL;
        if (!target) die("no such instance", setting);
        add_parameter(target, dot + 1, equals + 1);
    }

    fmi2ValueReference plant_signals[N_SIGNALS], controller_signals[N_SIGNALS], plant_torque[N_TORQUE];
    fmi2ValueReference sensors_in[N_SIGNALS], sensors_out[N_SIGNALS], controller_torque[N_TORQUE];
    signal_references(plant.xml, "", plant_signals);
    signal_references(controller.xml, "", controller_signals);
    array_references(plant.xml, "torque", plant_torque, N_TORQUE);
    array_references(controller.xml, "torque", controller_torque, N_TORQUE);
    if (with_sensors) {
        signal_references(sensors.xml, "", sensors_in);
        signal_references(sensors.xml, "measured_", sensors_out);
    }

    FILE *out = fopen(argv[6], "wb"); /* "\n" on every platform */
    if (!out) die("cannot write", argv[6]);
    fprintf(out, "time");
    for (int i = 1; i <= N_POSE; i++) fprintf(out, ",plant.pose[%d]", i);
    for (int i = 1; i <= N_POSE; i++) fprintf(out, ",plant.velocity[%d]", i);
    for (int i = 1; i <= N_TORQUE; i++) fprintf(out, ",controller.torque[%d]", i);
    fputc('\n', out);

    start(&plant, argv[1], stop);
    if (with_sensors) start(&sensors, sensors_dir, stop);
    start(&controller, argv[2], stop);
    fmi2Real state[N_SIGNALS], measured[N_SIGNALS], torque[N_TORQUE];
    /* Time as the Rust master keeps it (master/README.md): t_k = k h, and
     * each step goes from t_k to t_{k+1}, of size t_{k+1} - t_k (which
     * differs from h in the last bits at some k). */
    long steps = (long)(stop / h + 0.5);
    for (long k = 0;; k++) {
        double t = (double)k * h, t_next = (double)(k + 1) * h;
        /* Gauss-Seidel exchange at t_k: the plant has no feedthrough, the
         * sensors' measurements and the controller's torque depend on what
         * they have just been given. */
        check(plant.get_real(plant.c, plant_signals, N_SIGNALS, state), &plant, "fmi2GetReal", t);
        if (with_sensors) {
            check(sensors.set_real(sensors.c, sensors_in, N_SIGNALS, state), &sensors,
                  "fmi2SetReal", t);
            check(sensors.get_real(sensors.c, sensors_out, N_SIGNALS, measured), &sensors,
                  "fmi2GetReal", t);
        } else {
            memcpy(measured, state, sizeof state);
        }
        check(controller.set_real(controller.c, controller_signals, N_SIGNALS, measured),
              &controller, "fmi2SetReal", t);
        check(controller.get_real(controller.c, controller_torque, N_TORQUE, torque), &controller,
              "fmi2GetReal", t);
        check(plant.set_real(plant.c, plant_torque, N_TORQUE, torque), &plant, "fmi2SetReal", t);
        fprintf(out, "%.17g", t);
        for (int i = 0; i < 2 * N_POSE; i++) fprintf(out, ",%.17g", state[i]);
        for (int i = 0; i < N_TORQUE; i++) fprintf(out, ",%.17g", torque[i]);
        fputc('\n', out);
        if (k == steps) break;
        check(plant.do_step(plant.c, t, t_next - t, 1), &plant, "fmi2DoStep", t);
        if (with_sensors)
            check(sensors.do_step(sensors.c, t, t_next - t, 1), &sensors, "fmi2DoStep", t);
        check(controller.do_step(controller.c, t, t_next - t, 1), &controller, "fmi2DoStep", t);
    }
    if (fclose(out) != 0) die("cannot finish", argv[6]);
    Fmu *all[3] = {&plant, &controller, &sensors};
    for (int i = 0; i < 2 + with_sensors; i++) {
        check(all[i]->terminate(all[i]->c), all[i], "fmi2Terminate", stop);
        all[i]->free_instance(all[i]->c);
        free(all[i]->xml);
    }
    return 0;
}
