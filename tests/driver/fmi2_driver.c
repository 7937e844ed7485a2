/* A minimal FMI 2.0 master, co-simulation and Model Exchange, built for each platform the FMUs
 * carry (zig cc for x86_64-linux-gnu.2.17, x86_64-windows-gnu, aarch64-linux-gnu.2.17) and run
 * natively, under wine and under qemu-aarch64 by tests/python/test_platforms.py, which compares
 * the CSVs with each other and with fmpy's.
 *
 *   fmi2_driver <library> <guid> <resourceURI> <stopTime> <step> <outVRs>
 *               [--model-exchange <nx>] [<vr>=<value> ...]
 *
 * Loads <library> (dlopen / LoadLibrary), instantiates it with a logger, sets the real parameters
 * <vr>=<value> (before fmi2EnterInitializationMode, as fmpy does), runs the experiment from 0 to
 * <stopTime> and writes time and the real outputs <outVRs> (comma-separated value references)
 * every <step> as CSV with %.17g to stdout. Co-simulation: fixed communication steps <step>.
 * Model Exchange (<nx> continuous states): the event iteration after initialisation, then
 * explicit Euler with step <step> in the call order of fmpy's Euler solver (the states and
 * derivatives at t, x + h dx set, then the time t + h). Exits non-zero on any status other than
 * fmi2OK or fmi2Warning. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2/fmi2Functions.h"

#ifdef _WIN32
#include <windows.h>
typedef HMODULE lib_t;
static lib_t lib_open(const char *path) { return LoadLibraryA(path); }
static void *lib_sym(lib_t lib, const char *name) { return (void *)GetProcAddress(lib, name); }
#else
#include <dlfcn.h>
typedef void *lib_t;
static lib_t lib_open(const char *path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }
static void *lib_sym(lib_t lib, const char *name) { return dlsym(lib, name); }
#endif

#define MAX_VARS 1024  /* LineSection declares 430 continuous states */

static void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    (void)env;
    va_list ap;
    va_start(ap, message);
    fprintf(stderr, "[%s] %s (status %d): ", category ? category : "", instance ? instance : "",
            (int)status);
    vfprintf(stderr, message, ap);
    fputc('\n', stderr);
    va_end(ap);
}

static void fail(const char *what) {
    fprintf(stderr, "fmi2_driver: %s\n", what);
    exit(1);
}

static void *need(lib_t lib, const char *name) {
    void *f = lib_sym(lib, name);
    if (!f) {
        fprintf(stderr, "fmi2_driver: the library does not export %s\n", name);
        exit(1);
    }
    return f;
}

static void check(fmi2Status s, const char *call) {
    if (s != fmi2OK && s != fmi2Warning) {
        fprintf(stderr, "fmi2_driver: %s returned status %d\n", call, (int)s);
        exit(1);
    }
}

static fmi2GetRealTYPE *get_real_of;

static void print_row(double t, const fmi2Real *values, size_t n) {
    printf("%.17g", t);
    for (size_t i = 0; i < n; i++)
        printf(",%.17g", values[i]);
    printf("\n");
}

/* Model Exchange: the initial event iteration, then explicit Euler with steps h to n h, the
 * outputs after every step. */
static void run_model_exchange(lib_t lib, fmi2Component c, size_t nx,
                               const fmi2ValueReference *out, size_t nout, double h, long n) {
    fmi2NewDiscreteStatesTYPE *new_discrete_states =
        (fmi2NewDiscreteStatesTYPE *)need(lib, "fmi2NewDiscreteStates");
    fmi2EnterContinuousTimeModeTYPE *continuous_time_mode =
        (fmi2EnterContinuousTimeModeTYPE *)need(lib, "fmi2EnterContinuousTimeMode");
    fmi2GetContinuousStatesTYPE *get_x =
        (fmi2GetContinuousStatesTYPE *)need(lib, "fmi2GetContinuousStates");
    fmi2SetContinuousStatesTYPE *set_x =
        (fmi2SetContinuousStatesTYPE *)need(lib, "fmi2SetContinuousStates");
    fmi2GetDerivativesTYPE *get_dx = (fmi2GetDerivativesTYPE *)need(lib, "fmi2GetDerivatives");
    fmi2SetTimeTYPE *set_time = (fmi2SetTimeTYPE *)need(lib, "fmi2SetTime");
    fmi2EventInfo info;
    do {
        check(new_discrete_states(c, &info), "fmi2NewDiscreteStates");
        if (info.terminateSimulation)
            fail("the FMU asked to terminate in its initial event iteration");
    } while (info.newDiscreteStatesNeeded);
    check(continuous_time_mode(c), "fmi2EnterContinuousTimeMode");
    fmi2Real x[MAX_VARS], dx[MAX_VARS], values[MAX_VARS];
    if (nx > MAX_VARS)
        fail("too many continuous states");
    for (long k = 0;; k++) {
        double t = k * h;
        check(get_real_of(c, out, nout, values), "fmi2GetReal");
        print_row(t, values, nout);
        if (k == n)
            break;
        double next = (k + 1) * h;
        check(get_x(c, x, nx), "fmi2GetContinuousStates");
        check(get_dx(c, dx, nx), "fmi2GetDerivatives");
        for (size_t i = 0; i < nx; i++)
            x[i] += (next - t) * dx[i];
        check(set_x(c, x, nx), "fmi2SetContinuousStates");
        check(set_time(c, next), "fmi2SetTime");
    }
}

int main(int argc, char **argv) {
    if (argc < 7)
        fail("usage: fmi2_driver <library> <guid> <resourceURI> <stopTime> <step> <outVRs> "
             "[--model-exchange <nx>] [<vr>=<value> ...]");
    const char *library = argv[1], *guid = argv[2], *resources = argv[3];
    double stop = atof(argv[4]), step = atof(argv[5]);
    if (!(step > 0.0) || !(stop > 0.0))
        fail("stopTime and step must be positive");

    fmi2ValueReference out[MAX_VARS];
    size_t nout = 0;
    for (char *tok = strtok(argv[6], ","); tok; tok = strtok(NULL, ",")) {
        if (nout == MAX_VARS)
            fail("too many output value references");
        out[nout++] = (fmi2ValueReference)strtoul(tok, NULL, 10);
    }

    int first_parameter = 7;
    int model_exchange = 0;
    size_t nx = 0;
    if (argc > 8 && strcmp(argv[7], "--model-exchange") == 0) {
        model_exchange = 1;
        nx = (size_t)strtoul(argv[8], NULL, 10);
        first_parameter = 9;
    }

    lib_t lib = lib_open(library);
    if (!lib) {
        fprintf(stderr, "fmi2_driver: cannot load %s\n", library);
        return 1;
    }
    fmi2InstantiateTYPE *instantiate = (fmi2InstantiateTYPE *)need(lib, "fmi2Instantiate");
    fmi2SetupExperimentTYPE *setup = (fmi2SetupExperimentTYPE *)need(lib, "fmi2SetupExperiment");
    fmi2EnterInitializationModeTYPE *enter =
        (fmi2EnterInitializationModeTYPE *)need(lib, "fmi2EnterInitializationMode");
    fmi2ExitInitializationModeTYPE *exit_init =
        (fmi2ExitInitializationModeTYPE *)need(lib, "fmi2ExitInitializationMode");
    fmi2SetRealTYPE *set_real = (fmi2SetRealTYPE *)need(lib, "fmi2SetReal");
    fmi2GetRealTYPE *get_real = (fmi2GetRealTYPE *)need(lib, "fmi2GetReal");
    fmi2DoStepTYPE *do_step = (fmi2DoStepTYPE *)need(lib, "fmi2DoStep");
    get_real_of = get_real;
    fmi2TerminateTYPE *terminate = (fmi2TerminateTYPE *)need(lib, "fmi2Terminate");
    fmi2FreeInstanceTYPE *free_instance = (fmi2FreeInstanceTYPE *)need(lib, "fmi2FreeInstance");
    fmi2GetVersionTYPE *get_version = (fmi2GetVersionTYPE *)need(lib, "fmi2GetVersion");
    if (strcmp(get_version(), fmi2Version) != 0)
        fail("fmi2GetVersion is not 2.0");

    fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};
    fmi2Component c = instantiate("driver", model_exchange ? fmi2ModelExchange : fmi2CoSimulation,
                                  guid, resources, &callbacks, fmi2False, fmi2False);
    if (!c)
        fail("fmi2Instantiate failed");
    check(setup(c, fmi2False, 0.0, 0.0, fmi2True, stop), "fmi2SetupExperiment");
    for (int i = first_parameter; i < argc; i++) {
        char *eq = strchr(argv[i], '=');
        if (!eq)
            fail("parameters are <vr>=<value>");
        fmi2ValueReference vr = (fmi2ValueReference)strtoul(argv[i], NULL, 10);
        fmi2Real value = strtod(eq + 1, NULL);
        check(set_real(c, &vr, 1, &value), "fmi2SetReal");
    }
    check(enter(c), "fmi2EnterInitializationMode");
    check(exit_init(c), "fmi2ExitInitializationMode");

    fmi2Real values[MAX_VARS];
    long n = (long)(stop / step + 0.5);
    if (model_exchange)
        run_model_exchange(lib, c, nx, out, nout, step, n);
    else
        for (long k = 0;; k++) {
            double t = k * step;
            check(get_real(c, out, nout, values), "fmi2GetReal");
            print_row(t, values, nout);
            if (k == n)
                break;
            check(do_step(c, t, step, fmi2True), "fmi2DoStep");
        }
    check(terminate(c), "fmi2Terminate");
    free_instance(c);
    return 0;
}
