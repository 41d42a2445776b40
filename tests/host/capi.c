/* The C API from C: 10 s of the default model at 1/60 s frames, every frame compared with the C++
 * library's own run (host_api's reference file) to 1e-12 relative; error codes and messages.
 * Usage: capi_c MODELS_DIR REFERENCE.csv */
#include <rotorsim/rotorsim_c.h>

#include <math.h>
#include <stdlib.h>
#include <stdio.h>
#include <string.h>

static int failures = 0;
static void check(int ok, const char* what) {
    printf("%s: %s\n", ok ? "PASS" : "FAIL", what);
    if (!ok) ++failures;
}

int main(int argc, char** argv) {
    char path[4096];
    if (argc != 3) {
        fprintf(stderr, "usage: capi_c MODELS_DIR REFERENCE.csv\n");
        return 2;
    }
    FILE* ref = fopen(argv[2], "r");
    if (!ref) {
        fprintf(stderr, "cannot read %s\n", argv[2]);
        return 2;
    }
    char line[4096];
    if (!fgets(line, sizeof line, ref)) return 2; /* header */

    rotorsim_sim* sim = NULL;
    snprintf(path, sizeof path, "%s/no_such.xml", argv[1]);
    check(rotorsim_create(path, &sim) != ROTORSIM_OK && sim == NULL && strstr(rotorsim_last_error(), "no_such.xml") != NULL,
          "a missing model file: an error status and a message naming it");
    snprintf(path, sizeof path, "%s/uh60a.xml", argv[1]);
    check(rotorsim_create(path, &sim) == ROTORSIM_OK, "rotorsim_create(uh60a.xml)");
    if (!sim) return 1;
    double v = 0;
    check(rotorsim_get_property(sim, "no/such_property", &v) == ROTORSIM_USAGE_ERROR && strlen(rotorsim_last_error()) > 0,
          "an unknown property: ROTORSIM_USAGE_ERROR and a message");
    check(rotorsim_set_property(sim, "fcs/collective", 7.0) == ROTORSIM_USAGE_ERROR, "a value outside its range: ROTORSIM_USAGE_ERROR");

    double worst = 0;
    int frames = 0, status = 0;
    for (int k = 1; k <= 600; ++k) {
        double r[14];
        rotorsim_rigid_body_state s;
        status |= rotorsim_advance(sim, 1.0 / 60);
        status |= rotorsim_get_rigid_body_state(sim, &s);
        status |= rotorsim_get_property(sim, "rotor/main/omega_rad_s", &v);
        if (!fgets(line, sizeof line, ref)) break;
        char* p = line;
        for (int i = 0; i < 14; ++i) {
            r[i] = strtod(p, &p);
            if (*p == ',') ++p;
        }
        const double got[13] = {s.p_GC_G[0], s.p_GC_G[1], s.p_GC_G[2], s.euler[0], s.euler[1], s.euler[2], s.v_GC_B[0],
                                s.v_GC_B[1], s.v_GC_B[2], s.w_GB_B[0], s.w_GB_B[1], s.w_GB_B[2], v};
        for (int i = 0; i < 13; ++i) {
            const double e = fabs(got[i] - r[i + 1]) / fmax(fabs(r[i + 1]), 1e-3);
            if (e > worst) worst = e;
        }
        ++frames;
    }
    fclose(ref);
    char msg[256];
    snprintf(msg, sizeof msg, "600 frames of 1/60 s, every status ROTORSIM_OK (%d frames, t = %.6f s)", frames, rotorsim_get_time(sim));
    check(status == 0 && frames == 600, msg);
    snprintf(msg, sizeof msg, "the C run equals the C++ library's run to 1e-12 relative (worst %.3g)", worst);
    check(worst <= 1e-12, msg);
    rotorsim_destroy(sim);
    printf("capi_c: %d failure(s)\n", failures);
    return failures == 0 ? 0 : 1;
}
