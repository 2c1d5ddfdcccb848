/* The closed loop of the two CoGiRo FMUs as a C importer on another platform
 * runs it: built for the target (x86_64-w64-mingw32-gcc for Windows,
 * aarch64-linux-gnu-gcc for ARM Linux, the host's cc for linux64), it loads
 * <fmu dir>/binaries/<platform>/<id>.<dll|so> of the unzipped FMUs with
 * LoadLibrary / dlopen, couples them as the project's master does
 * (master/README.md, "Coupling scheme": at each t_k the plant's pose and
 * velocity go to the controller, then the controller's torque to the plant,
 * then both step from t_k; t_k = k h, as the Rust master counts time) and
 * writes the trajectory.
 *
 *   cross_master PLANT_DIR CONTROLLER_DIR PLATFORM STEP STOP OUT.csv
 *
 * PLATFORM is the folder under binaries/ (win64, linux64, aarch64-linux).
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
typedef fmi2Status (*DoStep)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean);
typedef void (*FreeInstance)(fmi2Component);

#define N_POSE 6
#define N_TORQUE 8

typedef struct {
    const char *name; /* instance name */
    char guid[128];
    Instantiate instantiate;
    SetupExperiment setup_experiment;
    NoArgs enter_initialization, exit_initialization, terminate;
    GetSetReal get_real, set_real;
    DoStep do_step;
    FreeInstance free_instance;
    fmi2Component c;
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

/* The value reference of the Real variable `name` in model description `xml`. */
static fmi2ValueReference value_reference(const char *xml, const char *name) {
    char found[256], vr[32];
    for (const char *p = strstr(xml, "<ScalarVariable "); p; p = strstr(p + 1, "<ScalarVariable ")) {
        if (attribute(p, "name", found, sizeof found) && strcmp(found, name) == 0) {
            if (!attribute(p, "valueReference", vr, sizeof vr)) die("no valueReference for", name);
            return (fmi2ValueReference)strtoul(vr, NULL, 10);
        }
    }
    die("no variable named", name);
    return 0;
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
    fmu->do_step = (DoStep)symbol(library, "fmi2DoStep");
    fmu->free_instance = (FreeInstance)symbol(library, "fmi2FreeInstance");
    return xml;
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
    check(fmu->exit_initialization(fmu->c), fmu, "fmi2ExitInitializationMode", 0.0);
}

int main(int argc, char **argv) {
    if (argc != 7) {
        fprintf(stderr, "usage: cross_master PLANT_DIR CONTROLLER_DIR PLATFORM STEP STOP OUT.csv\n");
        return 1;
    }
    const char *platform = argv[3];
    double h = strtod(argv[4], NULL), stop = strtod(argv[5], NULL);
    if (!(h > 0) || !(stop >= h)) die("STEP must be > 0 and STOP >= STEP", NULL);
    Fmu plant = {.name = "plant"}, controller = {.name = "controller"};
    char *plant_xml = load(&plant, argv[1], platform, "cogiro_plant");
    char *controller_xml = load(&controller, argv[2], platform, "cogiro_controller");

    fmi2ValueReference plant_pose[2 * N_POSE], plant_torque[N_TORQUE];
    fmi2ValueReference controller_pose[2 * N_POSE], controller_torque[N_TORQUE];
    array_references(plant_xml, "pose", plant_pose, N_POSE);
    array_references(plant_xml, "velocity", plant_pose + N_POSE, N_POSE);
    array_references(plant_xml, "torque", plant_torque, N_TORQUE);
    array_references(controller_xml, "pose", controller_pose, N_POSE);
    array_references(controller_xml, "velocity", controller_pose + N_POSE, N_POSE);
    array_references(controller_xml, "torque", controller_torque, N_TORQUE);

    FILE *out = fopen(argv[6], "wb"); /* "\n" on every platform */
    if (!out) die("cannot write", argv[6]);
    fprintf(out, "time");
    for (int i = 1; i <= N_POSE; i++) fprintf(out, ",plant.pose[%d]", i);
    for (int i = 1; i <= N_POSE; i++) fprintf(out, ",plant.velocity[%d]", i);
    for (int i = 1; i <= N_TORQUE; i++) fprintf(out, ",controller.torque[%d]", i);
    fputc('\n', out);

    start(&plant, argv[1], stop);
    start(&controller, argv[2], stop);
    fmi2Real state[2 * N_POSE], torque[N_TORQUE];
    /* Time as the Rust master keeps it (master/README.md): t_k = k h, and
     * each step goes from t_k to t_{k+1}, of size t_{k+1} - t_k (which
     * differs from h in the last bits at some k). */
    long steps = (long)(stop / h + 0.5);
    for (long k = 0;; k++) {
        double t = (double)k * h, t_next = (double)(k + 1) * h;
        /* Gauss-Seidel exchange at t_k: the plant has no feedthrough, the
         * controller's torque depends on the pose it has just been given. */
        check(plant.get_real(plant.c, plant_pose, 2 * N_POSE, state), &plant, "fmi2GetReal", t);
        check(controller.set_real(controller.c, controller_pose, 2 * N_POSE, state), &controller,
              "fmi2SetReal", t);
        check(controller.get_real(controller.c, controller_torque, N_TORQUE, torque), &controller,
              "fmi2GetReal", t);
        check(plant.set_real(plant.c, plant_torque, N_TORQUE, torque), &plant, "fmi2SetReal", t);
        fprintf(out, "%.17g", t);
        for (int i = 0; i < 2 * N_POSE; i++) fprintf(out, ",%.17g", state[i]);
        for (int i = 0; i < N_TORQUE; i++) fprintf(out, ",%.17g", torque[i]);
        fputc('\n', out);
        if (k == steps) break;
        check(plant.do_step(plant.c, t, t_next - t, 1), &plant, "fmi2DoStep", t);
        check(controller.do_step(controller.c, t, t_next - t, 1), &controller, "fmi2DoStep", t);
    }
    if (fclose(out) != 0) die("cannot finish", argv[6]);
    Fmu *both[2] = {&plant, &controller};
    for (int i = 0; i < 2; i++) {
        check(both[i]->terminate(both[i]->c), both[i], "fmi2Terminate", stop);
        both[i]->free_instance(both[i]->c);
    }
    free(plant_xml);
    free(controller_xml);
    return 0;
}
