/* check_paper.c: params/foam.yaml reproduces the numbers published in
 * Weerapong et al. 2023 (experiments/weerapong2023/, each with where it is
 * stated) with both FRF methods. */
#include <check.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "frf.h"
#include "grid.h"
#include "modes.h"
#include "peaks.h"
#include "suites.h"
#include "testutil.h"

typedef struct {
    const wc_model_t *model;
    const wc_peak_t *pk;
    const char *method;
} peak_ctx_t;

static size_t series_index(const wc_model_t *m, const char *name)
{
    size_t i = wc_series_find(m, name);
    ck_assert_msg(i != WC_NONE, "unknown series '%s'", name);
    return i;
}

/* series,peak,peak_tol,freq_hz,freq_tol,where (peak may be empty) */
static void check_peak_row(char **f, size_t n, void *vctx)
{
    peak_ctx_t *c = vctx;
    ck_assert_uint_ge(n, 5);
    const wc_peak_t *p = &c->pk[series_index(c->model, f[0])];
    if (f[1][0]) {
        double want = atof(f[1]), tol = atof(f[2]);
        ck_assert_msg(fabs(p->peak - want) <= tol,
                      "%s (%s): peak %.4f, paper %s +- %s", f[0], c->method,
                      p->peak, f[1], f[2]);
    }
    double fw = atof(f[3]), ft = atof(f[4]);
    ck_assert_msg(fabs(p->freq_hz - fw) <= ft, "%s (%s): at %.4f Hz, paper %s",
                  f[0], c->method, p->freq_hz, f[3]);
    ck_assert_int_eq(p->edge, 0);
}

static void peaks_for(const wc_frf_type *type, const char *csv,
                      size_t expect_rows)
{
    wc_model_t *m = tu_model_file("params/foam.yaml");
    wc_system_t *s = tu_system(m);
    wc_frf_t *f = NULL;
    wc_grid_t g;
    wc_peak_t pk[12];
    ck_assert_uint_eq(wc_series_count(m), 12);
    ck_assert_int_eq(wc_frf_alloc(type, s, &f), WC_OK);
    ck_assert_int_eq(wc_grid_step(&g, 0.5, 15, 0.01), WC_OK);
    ck_assert_int_eq(wc_peaks_find(f, m, &g, pk), WC_OK);
    peak_ctx_t c = {m, pk, type->name};
    ck_assert_uint_eq(tu_csv_rows(csv, check_peak_row, &c), expect_rows);
    /* the torso has the highest response of all body segments (sec. 4.3) */
    size_t torso = wc_model_find_mass(m, "torso");
    for (size_t i = 0; i < m->n_mass; i++)
        if (i != torso)
            ck_assert_msg(pk[i].peak < pk[torso].peak, "%s peaks above torso",
                          m->mass[i].name);
    wc_grid_clear(&g);
    wc_frf_free(f);
    wc_system_free(s);
    wc_model_free(m);
}

START_TEST(test_paper_peaks)
{
    peaks_for(_i ? wc_frf_modal : wc_frf_direct,
              "experiments/weerapong2023/peaks.csv", 8);
}
END_TEST

START_TEST(test_recomputed_peaks)
{
    peaks_for(_i ? wc_frf_modal : wc_frf_direct,
              "experiments/weerapong2023/recomputed.csv", 9);
}
END_TEST

typedef struct {
    const wc_model_t *model;
    wc_frf_t *frf;
} frf_ctx_t;

/* series,nominal_hz,peak,peak_tol,where: the largest value over the
 * third-octave centres of 0.5-15 Hz is at the nominal centre. */
static void check_third_octave_row(char **f, size_t n, void *vctx)
{
    frf_ctx_t *c = vctx;
    wc_grid_t g;
    gsl_vector_complex *Y = gsl_vector_complex_alloc(c->model->n_mass);
    size_t s = series_index(c->model, f[0]), best = 0;
    double bestv = -1;
    ck_assert_uint_ge(n, 4);
    ck_assert_int_eq(wc_grid_third_octave(&g, 0.5, 15), WC_OK);
    for (size_t k = 0; k < g.n; k++) {
        ck_assert_int_eq(wc_frf_eval(c->frf, g.f[k], Y), WC_OK);
        double v = wc_series_value(c->model, s, Y, NULL);
        if (v > bestv) {
            bestv = v;
            best = k;
        }
    }
    double nominal = atof(f[1]);
    ck_assert_msg(fabs(g.f[best] / nominal - 1) < 0.03,
                  "%s: third-octave maximum at %g Hz, paper %s Hz", f[0],
                  g.f[best], f[1]);
    ck_assert_msg(fabs(bestv - atof(f[2])) <= atof(f[3]),
                  "%s: %.4f at %g Hz, paper %s", f[0], bestv, g.f[best], f[2]);
    wc_grid_clear(&g);
    gsl_vector_complex_free(Y);
}

/* freq_hz,value,tol,where: every mass within tol of value. */
static void check_low_frequency_row(char **f, size_t n, void *vctx)
{
    frf_ctx_t *c = vctx;
    gsl_vector_complex *Y = gsl_vector_complex_alloc(c->model->n_mass);
    ck_assert_uint_ge(n, 3);
    ck_assert_int_eq(wc_frf_eval(c->frf, atof(f[0]), Y), WC_OK);
    for (size_t i = 0; i < c->model->n_mass; i++) {
        double v = wc_series_value(c->model, i, Y, NULL);
        ck_assert_msg(fabs(v - atof(f[1])) <= atof(f[2]),
                      "%s at %s Hz: %.5f, expected %s +- %s",
                      c->model->mass[i].name, f[0], v, f[1], f[2]);
    }
    gsl_vector_complex_free(Y);
}

START_TEST(test_third_octave_and_low_frequency)
{
    wc_model_t *m = tu_foam;
    wc_system_t *s = tu_system(m);
    frf_ctx_t c = {m, NULL};
    ck_assert_int_eq(wc_frf_alloc(_i ? wc_frf_modal : wc_frf_direct, s, &c.frf),
                     WC_OK);
    ck_assert_uint_eq(tu_csv_rows("experiments/weerapong2023/third_octave.csv",
                                  check_third_octave_row, &c),
                      1);
    ck_assert_uint_eq(tu_csv_rows("experiments/weerapong2023/low_frequency.csv",
                                  check_low_frequency_row, &c),
                      2);
    wc_frf_free(c.frf);
    wc_system_free(s);
}
END_TEST

typedef struct {
    const wc_model_t *model;
    const wc_modes_t *modes;
    double P[11][11]; /* paper entries, [mass][mode] */
    size_t rows;
} shape_ctx_t;

static void read_shape_row(char **f, size_t n, void *vctx)
{
    shape_ctx_t *c = vctx;
    ck_assert_uint_eq(n, 12);
    ck_assert_uint_lt(c->rows, 11);
    ck_assert_str_eq(f[0], c->model->mass[c->rows].name);
    for (size_t j = 0; j < 11; j++)
        c->P[c->rows][j] = atof(f[j + 1]);
    c->rows++;
}

/* Eq. (18): columns 1-5 and 9-11 match the mass-normalised mode shapes as
 * printed (10^-4 units; values above 0.1 shown with 3 significant digits);
 * see experiments/weerapong2023/README.md for columns 6-8. */
START_TEST(test_mode_shapes_eq18)
{
    wc_model_t *m = tu_foam;
    wc_system_t *s = tu_system(m);
    wc_modes_t *w = NULL;
    shape_ctx_t c;
    memset(&c, 0, sizeof c);
    c.model = m;
    ck_assert_int_eq(wc_modes_alloc(s->n, &w), WC_OK);
    ck_assert_int_eq(wc_modes_undamped(w, s), WC_OK);
    c.modes = w;
    tu_csv_rows("experiments/weerapong2023/mode_shapes_eq18.csv",
                read_shape_row, &c);
    ck_assert_uint_eq(c.rows, 11);
    const int cols[] = {0, 1, 2, 3, 4, 8, 9, 10};
    for (size_t q = 0; q < sizeof cols / sizeof cols[0]; q++) {
        int j = cols[q];
        double dot = 0;
        for (size_t i = 0; i < 11; i++)
            dot += c.P[i][j] * gsl_matrix_get(w->U, i, j);
        double sign = dot < 0 ? -1 : 1; /* mode-shape sign is arbitrary */
        for (size_t i = 0; i < 11; i++) {
            double v = sign * round(gsl_matrix_get(w->U, i, j) * 1e4);
            double printed = fabs(v) >= 1000 ? v / 10 : v;
            ck_assert_msg(fabs(c.P[i][j] - printed) <= 1.0,
                          "mode %d, %s: paper %g, wcfit %g (x1e-4)", j + 1,
                          m->mass[i].name, c.P[i][j], v);
        }
    }
    wc_modes_free(w);
    wc_system_free(s);
}
END_TEST

Suite *paper_suite(void)
{
    Suite *s = suite_create("paper");
    TCase *tc0 = tcase_create("weerapong2023");
    tcase_add_checked_fixture(tc0, tu_foam_setup, tu_foam_teardown);
    tcase_add_loop_test(tc0, test_paper_peaks, 0, 2);
    tcase_add_loop_test(tc0, test_recomputed_peaks, 0, 2);
    tcase_add_loop_test(tc0, test_third_octave_and_low_frequency, 0, 2);
    tcase_add_test(tc0, test_mode_shapes_eq18);
    suite_add_tcase(s, tc0);
    return s;
}
