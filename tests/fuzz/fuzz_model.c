/* fuzz_model.c: libFuzzer harness for the YAML model loader (and what a
 * loaded model feeds: assembly, undamped and (small models) damped modes,
 * one frequency response, the YAML writer; a model with contact, small and
 * not too stiff, also a short drop through wc_transient_contact).  Includes are followed: scripts/fuzz runs it in a
 * folder of small model files (inc/) that include each other, twice and in
 * cycles, so that includes are fuzzed too.  Run by scripts/fuzz. */
#include <gsl/gsl_errno.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "assemble.h"
#include "frf.h"
#include "model.h"
#include "modes.h"
#include "transient.h"

/* sqrt(2 sum k / m) at most over the masses: a run's steps scale with it. */
static double fastest(const wc_model_t *m)
{
    double w2 = 0;
    for (size_t i = 0; i < wc_model_n_masses(m); i++) {
        double k = 0;
        for (size_t j = 0; j < wc_model_n_links(m); j++) {
            const wc_link_t *l = wc_model_link(m, j);
            if (l->a == i || l->b == i)
                k += l->k + l->stop_k;
        }
        double r = 2 * k / wc_model_mass(m, i)->m;
        w2 = r > w2 ? r : w2;
    }
    return w2;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static int init;
    wc_model_t *m = NULL;
    if (!init) {
        gsl_set_error_handler_off();
        init = 1;
    }
    if (wc_model_load_string("fuzz.yaml", (const char *) data, size, &m))
        return 0;
    wc_system_t *s = NULL;
    if (wc_model_n_masses(m) <= 64 && wc_system_alloc(m, &s) == 0) {
        wc_modes_t *md = NULL;
        if (wc_modes_alloc(s->n, &md) == 0) {
            wc_modes_undamped(md, s);
            if (s->n <= 16) /* the damped ones too (with branch nodes: genv) */
                wc_modes_damped(md, s);
        }
        wc_modes_free(md);
        wc_frf_t *f = NULL;
        gsl_vector_complex *Y = gsl_vector_complex_alloc(s->n);
        if (Y && wc_frf_alloc(wc_frf_direct, s, &f) == 0)
            wc_frf_eval(f, 1.5, Y);
        wc_frf_free(f);
        gsl_vector_complex_free(Y);
        if (wc_model_has_contact(m) && wc_model_n_masses(m) <= 6 && fastest(m) < 1e10) {
            wc_input_t in;
            if (wc_input_step(-0.01, &in) == 0) {
                wc_contact_run_t run = {&in, 0.01, NULL, 0, 0, 0, 0.02, 1e-3, WC_GRAVITY};
                wc_transient_contact(m, s, &run, NULL, NULL, NULL);
            }
        }
    }
    wc_system_free(s);
    FILE *null = fopen("/dev/null", "w");
    if (null) {
        wc_model_write(m, null, "fuzz");
        fclose(null);
    }
    wc_model_assign(m, "a.k=1");
    wc_model_free(m);
    return 0;
}
