/* A minimal FMI 2.0 co-simulation master, built for each platform the FMUs carry (zig cc for
 * x86_64-linux-gnu.2.17, x86_64-windows-gnu, aarch64-linux-gnu.2.17) and run natively, under
 * wine and under qemu-aarch64 by tests/python/test_platforms.py, which compares the CSVs.
 *
 *   fmi2_driver <library> <guid> <resourceURI> <stopTime> <step> <outVRs> [<vr>=<value> ...]
 *
 * Loads <library> (dlopen / LoadLibrary), instantiates it with a logger, sets the real parameters
 * <vr>=<value> (before fmi2EnterInitializationMode, as fmpy does), runs the experiment from 0 to <stopTime> with fixed communication steps <step>,
 * and writes time and the real outputs <outVRs> (comma-separated value references) as CSV with
 * %.17g to stdout. Exits non-zero on any status other than fmi2OK or fmi2Warning. */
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

#define MAX_VARS 64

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

int main(int argc, char **argv) {
    if (argc < 7)
        fail("usage: fmi2_driver <library> <guid> <resourceURI> <stopTime> <step> <outVRs> "
             "[<vr>=<value> ...]");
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
    fmi2TerminateTYPE *terminate = (fmi2TerminateTYPE *)need(lib, "fmi2Terminate");
    fmi2FreeInstanceTYPE *free_instance = (fmi2FreeInstanceTYPE *)need(lib, "fmi2FreeInstance");
    fmi2GetVersionTYPE *get_version = (fmi2GetVersionTYPE *)need(lib, "fmi2GetVersion");
    if (strcmp(get_version(), fmi2Version) != 0)
        fail("fmi2GetVersion is not 2.0");

    fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};
    fmi2Component c =
        instantiate("driver", fmi2CoSimulation, guid, resources, &callbacks, fmi2False, fmi2False);
    if (!c)
        fail("fmi2Instantiate failed");
    check(setup(c, fmi2False, 0.0, 0.0, fmi2True, stop), "fmi2SetupExperiment");
    for (int i = 7; i < argc; i++) {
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
    for (long k = 0;; k++) {
        double t = k * step;
        check(get_real(c, out, nout, values), "fmi2GetReal");
        printf("%.17g", t);
        for (size_t i = 0; i < nout; i++)
            printf(",%.17g", values[i]);
        printf("\n");
        if (k == n)
            break;
        check(do_step(c, t, step, fmi2True), "fmi2DoStep");
    }
    check(terminate(c), "fmi2Terminate");
    free_instance(c);
    return 0;
}
