/* check_frf.c: transmissibility against closed forms; modal = direct. */
#include <check.h>
#include <complex.h>
#include <gsl/gsl_complex_math.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "frf.h"
#include "genmodel.h"
#include "modes.h"
#include "suites.h"
#include "testutil.h"

static const double freqs[] = {0.01, 0.5, 1.0, 3.1830988618379, 3.3, 7.5,
                               15, 40, 250};
#define NF (sizeof freqs / sizeof freqs[0])

static gsl_complex gz(double complex z)
{
    return gsl_complex_rect(creal(z), cimag(z));
}

static double phase_deg_c(double complex z)
{
    double d = carg(z) * 180 / M_PI;
    return d <= -180 ? d + 360 : d;
}

/* One mass on a spring and damper to ground:
 * T = (k + i w c) / (k - m w^2 + i w c). */
START_TEST(test_one_mass_closed_form)
{
    const double mass = 2, k = 800, c = 16;
    wc_model_t *m = tu_model("masses: [{name: a, m: 2}]\n"
                             "links: [{name: s, between: [a, ground], k: 800, c: 16}]\n");
    wc_system_t *s = tu_system(m);
    const wc_frf_type *types[] = {wc_frf_direct, wc_frf_modal};
    const double tol[] = {1e-12, 1e-12};
    gsl_vector_complex *Y = gsl_vector_complex_alloc(1);
    for (int t = 0; t < 2; t++) {
        wc_frf_t *f = NULL;
        ck_assert_int_eq(wc_frf_alloc(types[t], s, &f), WC_OK);
        for (size_t i = 0; i < NF; i++) {
            double w = 2 * M_PI * freqs[i];
            double complex T = (k + I * w * c) / (k - mass * w * w + I * w * c);
            ck_assert_int_eq(wc_frf_eval(f, freqs[i], Y), WC_OK);
            gsl_complex y = gsl_vector_complex_get(Y, 0);
            ck_assert_msg(tu_crel(y, gz(T)) < tol[t], "%s at %g Hz: rel %g",
                          types[t]->name, freqs[i], tu_crel(y, gz(T)));
            ck_assert_double_eq_tol(gsl_complex_abs(y), cabs(T),
                                    tol[t] * cabs(T));
            ck_assert_double_eq_tol(wc_phase_deg(y), phase_deg_c(T), 1e-9);
        }
        wc_frf_free(f);
    }
    gsl_vector_complex_free(Y);
    wc_system_free(s);
    wc_model_free(m);
}
END_TEST

/* ground -(k1, c1)- a -(k2, c2)- b, by Cramer's rule:
 * Y1 = z1 (z2 - m2 w^2) / D, Y2 = z1 z2 / D,
 * D = (z1 + z2 - m1 w^2)(z2 - m2 w^2) - z2^2, z = k + i w c. */
START_TEST(test_two_mass_closed_form)
{
    const double m1 = 3, m2 = 1.5, k1 = 2000, c1 = 30, k2 = 500, c2 = 5;
    wc_model_t *m = tu_model("masses: [{name: a, m: 3}, {name: b, m: 1.5}]\n"
                             "links:\n"
                             "  - {name: g, between: [a, ground], k: 2000, c: 30}\n"
                             "  - {name: ab, between: [a, b], k: 500, c: 5}\n"
                             "observables: {ba: {num: b, den: a}}\n");
    wc_system_t *s = tu_system(m);
    const wc_frf_type *types[] = {wc_frf_direct, wc_frf_modal};
    /* modal: Y2 ~ w^-4 at 250 Hz is a sum of terms ~ w^-1 that cancel */
    const double tol[] = {1e-12, 1e-11};
    gsl_vector_complex *Y = gsl_vector_complex_alloc(2);
    for (int t = 0; t < 2; t++) {
        wc_frf_t *f = NULL;
        ck_assert_int_eq(wc_frf_alloc(types[t], s, &f), WC_OK);
        for (size_t i = 0; i < NF; i++) {
            double w = 2 * M_PI * freqs[i];
            double complex z1 = k1 + I * w * c1, z2 = k2 + I * w * c2;
            double complex D =
                (z1 + z2 - m1 * w * w) * (z2 - m2 * w * w) - z2 * z2;
            double complex T1 = z1 * (z2 - m2 * w * w) / D, T2 = z1 * z2 / D;
            ck_assert_int_eq(wc_frf_eval(f, freqs[i], Y), WC_OK);
            gsl_complex y1 = gsl_vector_complex_get(Y, 0);
            gsl_complex y2 = gsl_vector_complex_get(Y, 1);
            ck_assert_msg(tu_crel(y1, gz(T1)) < tol[t], "%s Y1 at %g Hz: %g",
                          types[t]->name, freqs[i], tu_crel(y1, gz(T1)));
            ck_assert_msg(tu_crel(y2, gz(T2)) < tol[t], "%s Y2 at %g Hz: %g",
                          types[t]->name, freqs[i], tu_crel(y2, gz(T2)));
            ck_assert_double_eq_tol(wc_phase_deg(y2), phase_deg_c(T2), 1e-9);
            gsl_complex ba = wc_frf_observable(&m->obs[0], Y);
            ck_assert(tu_crel(ba, gz(z2 / (z2 - m2 * w * w))) < tol[t]);
        }
        wc_frf_free(f);
    }
    gsl_vector_complex_free(Y);
    wc_system_free(s);
    wc_model_free(m);
}
END_TEST

/* Modal superposition over the complex modes equals the direct solve to
 * 1e-9 relative for every mass and observable of the 11-DOF model, over
 * the paper's range and far outside it, and after a parameter change. */
START_TEST(test_foam_modal_equals_direct)
{
    wc_model_t *m = tu_foam;
    wc_system_t *s = tu_system(m);
    wc_frf_t *d = NULL, *mo = NULL;
    gsl_vector_complex *Yd = gsl_vector_complex_alloc(s->n);
    gsl_vector_complex *Ym = gsl_vector_complex_alloc(s->n);
    ck_assert_int_eq(wc_frf_alloc(wc_frf_direct, s, &d), WC_OK);
    ck_assert_int_eq(wc_frf_alloc(wc_frf_modal, s, &mo), WC_OK);
    for (int pass = 0; pass < 2; pass++) {
        double worst = 0;
        for (int i = 0; i <= 3000; i++) {
            double f = 0.01 * pow(10.0, 4.0 * i / 3000.0); /* 0.01-100 Hz */
            ck_assert_int_eq(wc_frf_eval(d, f, Yd), WC_OK);
            ck_assert_int_eq(wc_frf_eval(mo, f, Ym), WC_OK);
            for (size_t k = 0; k < s->n; k++) {
                double r = tu_crel(gsl_vector_complex_get(Ym, k),
                                   gsl_vector_complex_get(Yd, k));
                worst = r > worst ? r : worst;
            }
            double r = tu_crel(wc_frf_observable(&m->obs[0], Ym),
                               wc_frf_observable(&m->obs[0], Yd));
            worst = r > worst ? r : worst;
        }
        ck_assert_msg(worst < 1e-9, "pass %d: worst relative difference %g",
                      pass, worst);
        fprintf(stderr, "frf: modal vs direct, pass %d: worst %.3g\n", pass,
                worst);
        /* change the cushion and the occupant, refill, re-initialise */
        ck_assert_int_eq(wc_model_assign(m, "cushion.k=2e4"), WC_OK);
        ck_assert_int_eq(wc_model_assign(m, "cushion.c=5000"), WC_OK);
        ck_assert_int_eq(wc_model_assign(m, "pelvis.m=40"), WC_OK);
        wc_system_fill(s, m);
        ck_assert_int_eq(wc_frf_update(d), WC_OK);
        ck_assert_int_eq(wc_frf_update(mo), WC_OK);
    }
    gsl_vector_complex_free(Yd);
    gsl_vector_complex_free(Ym);
    wc_frf_free(d);
    wc_frf_free(mo);
    wc_system_free(s);
}
END_TEST

/* Components far smaller than the largest (a chain of soft links above its
 * resonances: the far mass moves 1e-15 of the first) keep their digits in
 * the modal method too: every component and the ratio observable against
 * the direct solve to 1e-9 relative, not just the largest. */
START_TEST(test_modal_small_components)
{
    wc_model_t *m = tu_model(
        "masses: [{name: a, m: 1}, {name: b, m: 1}, {name: c, m: 1}, "
        "{name: d, m: 1}, {name: e, m: 2}]\n"
        "links:\n"
        "  - {name: ga, between: [a, ground], k: 1e5, c: 10}\n"
        "  - {name: ab, between: [a, b], k: 100, c: 0.1}\n"
        "  - {name: bc, between: [b, c], k: 100, c: 0.1}\n"
        "  - {name: cd, between: [c, d], k: 100, c: 0.1}\n"
        "  - {name: de, between: [d, e], k: 300, c: 0.2}\n"
        "observables: {ea: {num: e, den: a}}\n");
    wc_system_t *s = tu_system(m);
    wc_frf_t *d = NULL, *mo = NULL;
    gsl_vector_complex *Yd = gsl_vector_complex_alloc(s->n);
    gsl_vector_complex *Ym = gsl_vector_complex_alloc(s->n);
    ck_assert_int_eq(wc_frf_alloc(wc_frf_direct, s, &d), WC_OK);
    ck_assert_int_eq(wc_frf_alloc(wc_frf_modal, s, &mo), WC_OK);
    double worst = 0, smallest = 1;
    for (int i = 0; i <= 400; i++) {
        double f = 0.1 * pow(10.0, 3.5 * i / 400.0); /* 0.1-316 Hz */
        ck_assert_int_eq(wc_frf_eval(d, f, Yd), WC_OK);
        ck_assert_int_eq(wc_frf_eval(mo, f, Ym), WC_OK);
        for (size_t k = 0; k < s->n; k++)
            worst = fmax(worst, tu_crel(gsl_vector_complex_get(Ym, k),
                                        gsl_vector_complex_get(Yd, k)));
        gsl_complex rd = wc_frf_observable(&m->obs[0], Yd);
        worst = fmax(worst, tu_crel(wc_frf_observable(&m->obs[0], Ym), rd));
        smallest = fmin(smallest, gsl_complex_abs(rd));
    }
    ck_assert_msg(smallest < 1e-14, "the test needs tiny components (%g)", smallest);
    ck_assert_msg(worst < 1e-9, "worst relative difference %g", worst);
    fprintf(stderr, "frf: modal small components (down to %.2g): worst %.3g\n",
            smallest, worst);
    gsl_vector_complex_free(Yd);
    gsl_vector_complex_free(Ym);
    wc_frf_free(d);
    wc_frf_free(mo);
    wc_system_free(s);
    wc_model_free(m);
}
END_TEST

/* Stiffnesses over 18 decades are badly scaled, not singular: the direct
 * solver's singularity test is made on the equilibrated matrix, and both
 * methods give the closed form of the soft mass on a near-rigid one. */
START_TEST(test_badly_scaled_not_singular)
{
    wc_model_t *m = tu_model(
        "masses: [{name: a, m: 1}, {name: b, m: 1}]\n"
        "links:\n"
        "  - {name: g, between: [a, ground], k: 1e15, c: 1}\n"
        "  - {name: ab, between: [a, b], k: 1e-3, c: 1e-4}\n");
    wc_system_t *s = tu_system(m);
    gsl_vector_complex *Y = gsl_vector_complex_alloc(s->n);
    for (int method = 0; method < 2; method++) {
        wc_frf_t *f = NULL;
        ck_assert_int_eq(wc_frf_alloc(method ? wc_frf_modal : wc_frf_direct, s, &f),
                         WC_OK);
        for (int i = 1; i <= 20; i++) {
            double hz = 0.0005 * i, w = 2 * M_PI * hz;
            ck_assert_int_eq(wc_frf_eval(f, hz, Y), WC_OK);
            /* b over a is a one-mass system on a moving base */
            gsl_complex num = gsl_complex_rect(1e-3, w * 1e-4);
            gsl_complex t = gsl_complex_div(num, gsl_complex_rect(1e-3 - w * w, w * 1e-4));
            gsl_complex r = gsl_complex_div(gsl_vector_complex_get(Y, 1),
                                            gsl_vector_complex_get(Y, 0));
            ck_assert_msg(tu_crel(r, t) < 1e-9, "method %d, %g Hz: %g", method,
                          hz, tu_crel(r, t));
        }
        wc_frf_free(f);
    }
    gsl_vector_complex_free(Y);
    wc_system_free(s);
    wc_model_free(m);
}
END_TEST

/* Z(w) Y = F by Gaussian elimination with partial pivoting in long double:
 * the reference where the two double solvers differ. */
static void ld_solve(const wc_system_t *s, double w, long double complex *y)
{
    size_t n = s->n;
    long double complex *Z = malloc(n * n * sizeof *Z);
    ck_assert_ptr_nonnull(Z);
    for (size_t i = 0; i < n; i++) {
        for (size_t j = 0; j < n; j++)
            Z[i * n + j] = gsl_matrix_get(s->K, i, j) -
                           (long double) w * w * gsl_matrix_get(s->M, i, j) +
                           I * (long double) w * gsl_matrix_get(s->C, i, j);
        y[i] = gsl_vector_get(s->kg, i) + I * (long double) w * gsl_vector_get(s->cg, i);
    }
    for (size_t c = 0; c < n; c++) {
        size_t p = c;
        for (size_t i = c + 1; i < n; i++)
            if (cabsl(Z[i * n + c]) > cabsl(Z[p * n + c]))
                p = i;
        for (size_t j = 0; j < n; j++) {
            long double complex t = Z[c * n + j];
            Z[c * n + j] = Z[p * n + j];
            Z[p * n + j] = t;
        }
        long double complex t = y[c];
        y[c] = y[p];
        y[p] = t;
        for (size_t i = c + 1; i < n; i++) {
            long double complex f = Z[i * n + c] / Z[c * n + c];
            for (size_t j = c; j < n; j++)
                Z[i * n + j] -= f * Z[c * n + j];
            y[i] -= f * y[c];
        }
    }
    for (size_t c = n; c-- > 0;) {
        long double complex t = y[c];
        for (size_t j = c + 1; j < n; j++)
            t -= Z[c * n + j] * y[j];
        y[c] = t / Z[c * n + c];
    }
    free(Z);
}

/* The sparse L D L^T along the elimination order equals the dense pivoted
 * LU to 1e-9 in every component (floor 1e-13 of the largest; where the
 * matrix is so ill-conditioned that they differ more, the sparse one is
 * within 1e-9 of a long double solve or closer to it) on chains,
 * random trees and trees with loops of 200 masses, at 150 frequencies over
 * the model's range and at each undamped natural frequency; the trees have
 * no fill, the loops some. */
START_TEST(test_sparse_equals_dense)
{
    static const wc_gen_kind_t kinds[] = {WC_GEN_CHAIN, WC_GEN_TREE, WC_GEN_LOOPS};
    for (size_t kk = 0; kk < 3; kk++) {
        char *yaml = NULL;
        ck_assert_int_eq(wc_gen_model(kinds[kk], 200, 7 + kk, 0.01, &yaml), WC_OK);
        wc_model_t *m = tu_model(yaml);
        free(yaml);
        wc_system_t *s = tu_system(m);
        ck_assert_ptr_nonnull(s->elim);
        if (kinds[kk] != WC_GEN_LOOPS) /* a tree: no fill */
            ck_assert_uint_eq(s->elim->colptr[s->n], s->n - 1);
        wc_impedance_t *sp = NULL, *de = NULL;
        wc_modes_t *md = NULL;
        ck_assert_int_eq(wc_impedance_alloc(s->n, &sp), WC_OK);
        ck_assert_int_eq(wc_impedance_alloc(s->n, &de), WC_OK);
        ck_assert_int_eq(wc_modes_alloc(s->n, &md), WC_OK);
        ck_assert_int_eq(wc_modes_undamped(md, s), WC_OK);
        de->dense_only = 1;
        gsl_vector_complex *a = gsl_vector_complex_alloc(s->n);
        gsl_vector_complex *b = gsl_vector_complex_alloc(s->n);
        size_t nsparse = 0, nref = 0;
        double ftop = 1.5 * gsl_vector_get(md->freq_hz, s->n - 1);
        for (size_t i = 0; i < 150 + s->n; i++) {
            double hz = i < 150 ? ftop * (i + 0.5) / 150
                                : gsl_vector_get(md->freq_hz, i - 150);
            ck_assert_int_eq(wc_impedance_factor(sp, s, 2 * M_PI * hz), WC_OK);
            ck_assert_int_eq(wc_impedance_factor(de, s, 2 * M_PI * hz), WC_OK);
            ck_assert_ptr_null(de->sparse);
            nsparse += sp->sparse != NULL;
            ck_assert_int_eq(wc_impedance_solve(sp, sp->F, a), WC_OK);
            ck_assert_int_eq(wc_impedance_solve(de, de->F, b), WC_OK);
            double big = 0, worst = 0;
            for (size_t j = 0; j < s->n; j++)
                big = fmax(big, gsl_complex_abs(gsl_vector_complex_get(b, j)));
            for (size_t j = 0; j < s->n; j++) {
                gsl_complex x = gsl_vector_complex_get(a, j), y = gsl_vector_complex_get(b, j);
                worst = fmax(worst, gsl_complex_abs(gsl_complex_sub(x, y)) /
                                        fmax(gsl_complex_abs(y), 1e-13 * big));
            }
            if (worst >= 1e-9) {
                /* so ill-conditioned here that two backward-stable solvers
                   differ: the sparse one must be backward stable, its
                   componentwise backward error max_i |F - Z Y|_i /
                   (|Z| |Y| + |F|)_i (Oettli & Prager, 1964; residual in
                   long double) below 1e-14, and no farther from a long
                   double solve than a few times the dense one */
                long double complex *r = malloc(s->n * sizeof *r);
                ck_assert_ptr_nonnull(r);
                double w = 2 * M_PI * hz, bw = 0, es = 0, ed = 0;
                for (size_t q = 0; q < s->n; q++) {
                    long double complex acc = gsl_vector_get(s->kg, q) +
                                              I * (long double) w * gsl_vector_get(s->cg, q);
                    long double sz = cabsl(acc);
                    for (size_t j = 0; j < s->n; j++) {
                        long double complex z = gsl_matrix_get(s->K, q, j) -
                                                (long double) w * w * gsl_matrix_get(s->M, q, j) +
                                                I * (long double) w * gsl_matrix_get(s->C, q, j);
                        gsl_complex x = gsl_vector_complex_get(a, j);
                        long double complex xj = GSL_REAL(x) + I * (long double) GSL_IMAG(x);
                        acc -= z * xj;
                        sz += cabsl(z) * cabsl(xj);
                    }
                    bw = fmax(bw, (double) (cabsl(acc) / sz));
                }
                ld_solve(s, w, r);
                for (size_t j = 0; j < s->n; j++) {
                    double complex rj = (double complex) r[j];
                    gsl_complex x = gsl_vector_complex_get(a, j), y = gsl_vector_complex_get(b, j);
                    double den = fmax(cabs(rj), 1e-13 * big);
                    es = fmax(es, cabs(GSL_REAL(x) + I * GSL_IMAG(x) - rj) / den);
                    ed = fmax(ed, cabs(GSL_REAL(y) + I * GSL_IMAG(y) - rj) / den);
                }
                free(r);
                nref++;
                ck_assert_msg(bw < 1e-14 && (es < 1e-9 || es <= 4 * ed),
                              "kind %zu, %g Hz: backward error %g; sparse %g, dense %g off "
                              "the long double solution", kk, hz, bw, es, ed);
            }
        }
        ck_assert_msg(nsparse > 300, "kind %zu: only %zu sparse", kk, nsparse);
        ck_assert_msg(nref < 10, "kind %zu: %zu frequencies differ by 1e-9", kk, nref);
        gsl_vector_complex_free(a);
        gsl_vector_complex_free(b);
        wc_modes_free(md);
        wc_impedance_free(sp);
        wc_impedance_free(de);
        wc_system_free(s);
        wc_model_free(m);
    }
}
END_TEST

/* Far below every resonance the whole model follows the ground. */
START_TEST(test_static_limit)
{
    wc_model_t *m = tu_foam;
    wc_system_t *s = tu_system(m);
    wc_frf_t *d = NULL;
    gsl_vector_complex *Y = gsl_vector_complex_alloc(s->n);
    ck_assert_int_eq(wc_frf_alloc(wc_frf_direct, s, &d), WC_OK);
    ck_assert_int_eq(wc_frf_eval(d, 1e-6, Y), WC_OK);
    for (size_t k = 0; k < s->n; k++)
        ck_assert(tu_crel(gsl_vector_complex_get(Y, k), GSL_COMPLEX_ONE) < 1e-9);
    ck_assert_int_eq(wc_frf_eval(d, 0, Y), WC_EINPUT);
    ck_assert_int_eq(wc_frf_eval(d, -1, Y), WC_EINPUT);
    gsl_vector_complex_free(Y);
    wc_frf_free(d);
    wc_system_free(s);
}
END_TEST

/* Critical damping: a defective double eigenvalue; the modal method must
 * refuse rather than return garbage, the direct method still works. */
START_TEST(test_defective_modal_refuses)
{
    wc_model_t *m = tu_model_file("tests/models/critical.yaml");
    wc_system_t *s = tu_system(m);
    wc_frf_t *f = NULL;
    ck_assert_int_eq(wc_frf_alloc(wc_frf_modal, s, &f), WC_EFAIL);
    ck_assert_ptr_null(f);
    ck_assert_int_eq(wc_frf_alloc(wc_frf_direct, s, &f), WC_OK);
    wc_frf_free(f);
    wc_system_free(s);
    wc_model_free(m);
}
END_TEST

START_TEST(test_lookup_and_phase)
{
    ck_assert_ptr_eq(wc_frf_lookup("direct"), wc_frf_direct);
    ck_assert_ptr_eq(wc_frf_lookup("modal"), wc_frf_modal);
    ck_assert_ptr_null(wc_frf_lookup("Direct"));
    ck_assert_str_eq(wc_frf_types[0]->name, "direct");
    ck_assert_ptr_null(wc_frf_types[2]);
    /* phase is in (-180, 180]: -180 maps to +180 */
    ck_assert_double_eq(wc_phase_deg(gsl_complex_rect(-1, -0.0)), 180);
    ck_assert_double_eq(wc_phase_deg(gsl_complex_rect(-1, 0.0)), 180);
    ck_assert_double_eq_tol(wc_phase_deg(gsl_complex_rect(0, -1)), -90, 1e-12);
    wc_frf_free(NULL);
}
END_TEST


/* Each link model on one mass to ground against its closed form,
 * T = kappa / (kappa - m w^2), kappa the link's complex stiffness:
 * kelvin k + i w c; zener k + k1 i w c1 / (k1 + i w c1); maxwell the
 * branch alone; fractional k + c (i w)^alpha; magnitude and phase to
 * 1e-12. */
START_TEST(test_link_models_closed_form)
{
    static const struct {
        const char *link;
        double k, c, k1, c1, alpha;
    } cases[] = {
        {"model: kelvin, k: 800, c: 16", 800, 16, 0, 0, 1},
        {"model: zener, k: 800, k1: 1500, c1: 40", 800, 0, 1500, 40, 1},
        {"model: maxwell, k1: 1500, c1: 40", 0, 0, 1500, 40, 1},
        {"model: fractional, k: 800, c: 60, alpha: 0.5", 800, 0, 0, 0, 0.5},
        {"model: fractional, k: 800, c: 9, alpha: 0.9", 800, 0, 0, 0, 0.9},
    };
    const double mass = 2;
    for (size_t t = 0; t < sizeof cases / sizeof cases[0]; t++) {
        char yaml[400];
        /* the maxwell link alone has no force at rest: a soft spring
           beside it keeps the mass on the ground (in kappa too) */
        double ks = t == 2 ? 50 : 0;
        snprintf(yaml, sizeof yaml,
                 "masses: [{name: a, m: 2}]\n"
                 "links: [{name: s, between: [a, ground], %s}%s]\n",
                 cases[t].link, t == 2 ? ", {name: soft, between: [a, ground], k: 50}" : "");
        wc_model_t *m = tu_model(yaml);
        wc_system_t *sys = tu_system(m);
        ck_assert_uint_eq(sys->n, t == 1 || t == 2 ? 2 : 1);
        ck_assert_uint_eq(sys->npot, t >= 3);
        ck_assert_uint_eq(sys->nm, 1);
        gsl_vector_complex *Y = gsl_vector_complex_alloc(sys->n);
        wc_frf_t *f = NULL;
        ck_assert_int_eq(wc_frf_alloc(wc_frf_direct, sys, &f), WC_OK);
        for (size_t i = 0; i < NF; i++) {
            double w = 2 * M_PI * freqs[i];
            double complex kap = cases[t].k + ks + I * w * cases[t].c;
            if (t >= 3) /* the springpot: c (i w)^alpha on the principal branch */
                kap += (t == 3 ? 60 : 9) * cpow(I * w, cases[t].alpha);
            if (cases[t].k1 > 0)
                kap += cases[t].k1 * I * w * cases[t].c1 / (cases[t].k1 + I * w * cases[t].c1);
            double complex T = kap / (kap - mass * w * w);
            ck_assert_int_eq(wc_frf_eval(f, freqs[i], Y), WC_OK);
            gsl_complex y = gsl_vector_complex_get(Y, 0);
            ck_assert_msg(tu_crel(y, gz(T)) < 1e-12, "case %zu at %g Hz: rel %g", t,
                          freqs[i], tu_crel(y, gz(T)));
            ck_assert_double_eq_tol(wc_phase_deg(y), phase_deg_c(T), 1e-10);
        }
        wc_frf_free(f);
        /* the modal method refuses internal states, with a reason */
        if (t > 0) {
            ck_assert_int_eq(wc_frf_alloc(wc_frf_modal, sys, &f), WC_EINPUT);
            ck_assert_ptr_nonnull(strstr(wc_error_message(), "use the direct method"));
            wc_error_clear();
        }
        gsl_vector_complex_free(Y);
        wc_system_free(sys);
        wc_model_free(m);
    }
}
END_TEST

/* A zener link whose damper c1 grows without bound is a kelvin spring
 * k + k1: the transmissibility of the foam model approaches that of the
 * cushion k + k1 (c = 0) as c1 -> infinity, as 1 / c1. */
START_TEST(test_zener_stiff_damper_is_kelvin)
{
#define TAIL "links:\n  - {name: cushion, between: [seat, frame], %s}\n" \
             "observables:\n  seat_transmissibility: {num: seat, den: frame}\n"
    char yz[600], yk[600], inc[300], zl[100];
    char occ[200];
    snprintf(occ, sizeof occ, "%s", tu_path("params/occupant/patil.yaml"));
    snprintf(inc, sizeof inc, "include: [%s, %s]\n", occ, tu_path("params/wheelchair/manual.yaml"));
    snprintf(yk, sizeof yk, "%s", inc);
    snprintf(yk + strlen(yk), sizeof yk - strlen(yk), TAIL, "k: 183200, c: 0");
    wc_model_t *mk = tu_model(yk);
    wc_system_t *sk = tu_system(mk);
    wc_frf_t *fk = NULL;
    ck_assert_int_eq(wc_frf_alloc(wc_frf_direct, sk, &fk), WC_OK);
    gsl_vector_complex *Yk = gsl_vector_complex_alloc(sk->n);
    double prev = 0;
    for (int e = 6; e <= 9; e++) {
        snprintf(zl, sizeof zl, "model: zener, k: 123200, k1: 60000, c1: 1e%d", e);
        snprintf(yz, sizeof yz, "%s", inc);
        snprintf(yz + strlen(yz), sizeof yz - strlen(yz), TAIL, zl);
        wc_model_t *mz = tu_model(yz);
        wc_system_t *sz = tu_system(mz);
        wc_frf_t *fz = NULL;
        ck_assert_int_eq(wc_frf_alloc(wc_frf_direct, sz, &fz), WC_OK);
        gsl_vector_complex *Yz = gsl_vector_complex_alloc(sz->n);
        double worst = 0;
        for (size_t i = 1; i + 2 < NF; i++) {
            ck_assert_int_eq(wc_frf_eval(fz, freqs[i], Yz), WC_OK);
            ck_assert_int_eq(wc_frf_eval(fk, freqs[i], Yk), WC_OK);
            for (size_t j = 0; j < sk->n; j++)
                worst = fmax(worst, tu_crel(gsl_vector_complex_get(Yz, j),
                                            gsl_vector_complex_get(Yk, j)));
        }
        /* the difference is O(k1 / (w c1)): 10 times smaller per step
           (beyond c1 = 1e9 the node's pivot, w c1, is so far above k1
           that rounding, eps w c1 / k1, takes over) */
        fprintf(stderr, "frf: zener with c1 = 1e%d against kelvin k + k1: %.2g\n", e, worst);
        if (e == 9)
            ck_assert_msg(worst < 1e-6, "c1 = 1e%d: %g", e, worst);
        if (e > 6)
            ck_assert_msg(worst < 0.15 * prev && worst > 0.05 * prev, "c1 = 1e%d: %g after %g",
                          e, worst, prev);
        prev = worst;
        gsl_vector_complex_free(Yz);
        wc_frf_free(fz);
        wc_system_free(sz);
        wc_model_free(mz);
    }
    gsl_vector_complex_free(Yk);
    wc_frf_free(fk);
    wc_system_free(sk);
    wc_model_free(mk);
#undef TAIL
}
END_TEST

/* A fractional link of order 1 is a kelvin link; the springpot's terms
 * are the same in the sparse and the dense factorisation (the foam model
 * with a fractional cushion, at every test frequency, to 1e-12). */
START_TEST(test_fractional_kelvin_and_sparse)
{
    wc_model_t *mf = tu_model_file("params/foam_fractional.yaml");
    wc_system_t *sf = tu_system(mf), *sk = tu_system(tu_foam);
    ck_assert_ptr_nonnull(sf->elim); /* the sparse path is there to test */
    wc_impedance_t *sp = NULL, *de = NULL;
    ck_assert_int_eq(wc_impedance_alloc(sf->n, &sp), WC_OK);
    ck_assert_int_eq(wc_impedance_alloc(sf->n, &de), WC_OK);
    de->dense_only = 1;
    gsl_vector_complex *y1 = gsl_vector_complex_alloc(sf->n), *y2 = gsl_vector_complex_alloc(sf->n);
    double worst = 0;
    for (size_t i = 0; i < NF; i++) {
        double w = 2 * M_PI * freqs[i];
        ck_assert_int_eq(wc_impedance_factor(sp, sf, w), WC_OK);
        ck_assert_int_eq(wc_impedance_factor(de, sf, w), WC_OK);
        ck_assert_ptr_nonnull(sp->sparse);
        ck_assert_int_eq(wc_impedance_solve(sp, sp->F, y1), WC_OK);
        ck_assert_int_eq(wc_impedance_solve(de, de->F, y2), WC_OK);
        for (size_t j = 0; j < sf->n; j++)
            worst = fmax(worst, tu_crel(gsl_vector_complex_get(y1, j), gsl_vector_complex_get(y2, j)));
    }
    ck_assert_msg(worst < 1e-12, "sparse vs dense with a springpot: %g", worst);
    /* alpha = 1, c = the paper's 1689: the foam model itself */
    ck_assert_int_eq(wc_model_assign(mf, "cushion.alpha=1"), WC_OK);
    ck_assert_int_eq(wc_model_assign(mf, "cushion.c=1689"), WC_OK);
    wc_system_fill(sf, mf);
    worst = 0;
    for (size_t i = 0; i < NF; i++) {
        double w = 2 * M_PI * freqs[i];
        ck_assert_int_eq(wc_impedance_factor(sp, sf, w), WC_OK);
        ck_assert_int_eq(wc_impedance_factor(de, sk, w), WC_OK);
        ck_assert_int_eq(wc_impedance_solve(sp, sp->F, y1), WC_OK);
        ck_assert_int_eq(wc_impedance_solve(de, de->F, y2), WC_OK);
        for (size_t j = 0; j < sf->n; j++)
            worst = fmax(worst, tu_crel(gsl_vector_complex_get(y1, j), gsl_vector_complex_get(y2, j)));
    }
    ck_assert_msg(worst < 1e-12, "alpha = 1 against kelvin: %g", worst);
    gsl_vector_complex_free(y1);
    gsl_vector_complex_free(y2);
    wc_impedance_free(sp);
    wc_impedance_free(de);
    wc_system_free(sf);
    wc_system_free(sk);
    wc_model_free(mf);
}
END_TEST

Suite *frf_suite(void)
{
    Suite *s = suite_create("frf");
    TCase *tc0 = tcase_create("core");
    tcase_add_checked_fixture(tc0, tu_foam_setup, tu_foam_teardown);
    tcase_add_test(tc0, test_one_mass_closed_form);
    tcase_add_test(tc0, test_two_mass_closed_form);
    tcase_add_test(tc0, test_foam_modal_equals_direct);
    tcase_add_test(tc0, test_lookup_and_phase);
    tcase_add_test(tc0, test_link_models_closed_form);
    tcase_add_test(tc0, test_zener_stiff_damper_is_kelvin);
    tcase_add_test(tc0, test_fractional_kelvin_and_sparse);
    suite_add_tcase(s, tc0);
    TCase *tc1 = tcase_create("limits");
    tcase_add_checked_fixture(tc1, tu_foam_setup, tu_foam_teardown);
    tcase_add_test(tc1, test_static_limit);
    tcase_add_test(tc1, test_modal_small_components);
    tcase_add_test(tc1, test_badly_scaled_not_singular);
    suite_add_tcase(s, tc1);
    TCase *tc2 = tcase_create("errors");
    tcase_add_checked_fixture(tc2, tu_foam_setup, tu_foam_teardown);
    tcase_add_test(tc2, test_defective_modal_refuses);
    suite_add_tcase(s, tc2);
    TCase *tc3 = tcase_create("200 masses");
    tcase_set_timeout(tc3, 120);
    tcase_add_checked_fixture(tc3, tu_foam_setup, tu_foam_teardown);
    tcase_add_test(tc3, test_sparse_equals_dense);
    suite_add_tcase(s, tc3);
    return s;
}
