/* bench.c: FRF throughput benchmark (run by scripts/bench, not by make
 * check).  Evaluates the 11-DOF model's response at frequency points spread
 * over 0.5-15 Hz with each method and prints points per second. */
#include <gsl/gsl_errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "assemble.h"
#include "error.h"
#include "frf.h"
#include "model.h"

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double) ts.tv_sec + 1e-9 * (double) ts.tv_nsec;
}

int main(int argc, char **argv)
{
    const char *path = argc > 1 ? argv[1] : "params/foam.yaml";
    double min_seconds = argc > 2 ? atof(argv[2]) : 1.0;
    wc_model_t *model = NULL;
    wc_system_t *sys = NULL;
    int status;
    gsl_set_error_handler_off();
    if ((status = wc_model_load(path, &model)) ||
        (status = wc_system_alloc(model, &sys))) {
        fprintf(stderr, "wcfit-bench: %s\n", wc_error_message());
        return status;
    }
    gsl_vector_complex *Y = gsl_vector_complex_alloc(sys->n);
    printf("# FRF throughput, %s (%zu DOF), 0.5-15 Hz, single thread\n", path,
           sys->n);
    printf("%-8s %14s %14s %12s\n", "method", "points_per_s", "us_per_point",
           "init_us");
    for (size_t t = 0; wc_frf_types[t]; t++) {
        wc_frf_t *frf = NULL;
        double t0 = now();
        int reps = 0;
        for (; reps < 100 || now() - t0 < 0.05; reps++) { /* setup cost */
            wc_frf_free(frf);
            frf = NULL;
            if ((status = wc_frf_alloc(wc_frf_types[t], sys, &frf)))
                break;
        }
        double init_us = (now() - t0) / reps * 1e6;
        long points = 0;
        double sink = 0;
        t0 = now();
        while (!status && now() - t0 < min_seconds)
            for (int k = 0; k < 10000 && !status; k++, points++) {
                status = wc_frf_eval(frf, 0.5 + 14.5 * (k / 9999.0), Y);
                sink += GSL_REAL(gsl_vector_complex_get(Y, 0));
            }
        double dt = now() - t0;
        if (status) {
            fprintf(stderr, "wcfit-bench: %s\n", wc_error_message());
            break;
        }
        printf("%-8s %14.0f %14.3f %12.1f\n", wc_frf_types[t]->name,
               points / dt, dt / points * 1e6, init_us);
        if (sink == 12345.678)
            printf("#\n"); /* keep the loop from being optimised away */
        wc_frf_free(frf);
    }
    gsl_vector_complex_free(Y);
    wc_system_free(sys);
    wc_model_free(model);
    return status;
}
