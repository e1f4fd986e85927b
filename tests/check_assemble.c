/* check_assemble.c: M, C, K and ground forcing from a model; the apparent
 * mass at the input. */
#include <check.h>
#include <gsl/gsl_complex_math.h>
#include <math.h>

#include "assemble.h"
#include "drive.h"
#include "frf.h"
#include "series.h"
#include "error.h"
#include "suites.h"
#include "testutil.h"

START_TEST(test_two_mass_chain)
{
    wc_model_t *m = tu_model("masses: [{name: a, m: 2}, {name: b, m: 3}]\n"
                             "links:\n"
                             "  - {name: g, between: [a, ground], k: 100, c: 4}\n"
                             "  - {name: ab, between: [b, a], k: 30, c: 5}\n");
    wc_system_t *s = tu_system(m);
    const double K[2][2] = {{130, -30}, {-30, 30}};
    const double C[2][2] = {{9, -5}, {-5, 5}};
    for (int i = 0; i < 2; i++)
        for (int j = 0; j < 2; j++) {
            ck_assert_double_eq(gsl_matrix_get(s->K, i, j), K[i][j]);
            ck_assert_double_eq(gsl_matrix_get(s->C, i, j), C[i][j]);
            ck_assert_double_eq(gsl_matrix_get(s->M, i, j),
                                i == j ? (i ? 3 : 2) : 0);
        }
    ck_assert_double_eq(gsl_vector_get(s->kg, 0), 100);
    ck_assert_double_eq(gsl_vector_get(s->kg, 1), 0);
    ck_assert_double_eq(gsl_vector_get(s->cg, 0), 4);
    wc_system_free(s);
    wc_model_free(m);
}
END_TEST

/* A rigid translation stretches only the links to ground: K 1 = kg and
 * C 1 = cg; K and C are symmetric. */
START_TEST(test_foam_invariants)
{
    wc_model_t *m = tu_foam;
    wc_system_t *s = tu_system(m);
    double total = 0;
    for (size_t i = 0; i < s->n; i++) {
        double krow = 0, crow = 0;
        for (size_t j = 0; j < s->n; j++) {
            krow += gsl_matrix_get(s->K, i, j);
            crow += gsl_matrix_get(s->C, i, j);
            ck_assert_double_eq(gsl_matrix_get(s->K, i, j),
                                gsl_matrix_get(s->K, j, i));
            ck_assert_double_eq(gsl_matrix_get(s->C, i, j),
                                gsl_matrix_get(s->C, j, i));
            if (i != j)
                ck_assert_double_eq(gsl_matrix_get(s->M, i, j), 0);
        }
        ck_assert_double_eq_tol(krow, gsl_vector_get(s->kg, i), 1e-9);
        ck_assert_double_eq_tol(crow, gsl_vector_get(s->cg, i), 1e-9);
        total += gsl_matrix_get(s->M, i, i);
    }
    ck_assert_double_eq_tol(total, 100.43, 1e-12);
    size_t ft = wc_model_find_mass(m, "front_tire");
    size_t rt = wc_model_find_mass(m, "rear_tire");
    ck_assert_double_eq(gsl_vector_get(s->kg, ft), 60000);
    ck_assert_double_eq(gsl_vector_get(s->kg, rt), 6000);
    ck_assert_double_eq(gsl_vector_get(s->cg, ft), 500);
    /* refill after a change, without reallocating */
    ck_assert_int_eq(wc_model_assign(m, "cushion.k=1000"), WC_OK);
    wc_system_fill(s, m);
    size_t seat = wc_model_find_mass(m, "seat");
    size_t frame = wc_model_find_mass(m, "frame");
    ck_assert_double_eq(gsl_matrix_get(s->K, seat, frame), -1000);
    ck_assert_double_eq(gsl_matrix_get(s->K, seat, seat), 25500 + 1000);
    wc_system_free(s);
}
END_TEST

/* The lifecycle contract: _free(NULL) is a no-op that leaves the last
 * message as it was; a system built from a model has its elimination
 * order: the 11-mass model's 11 links between masses close one loop of six
 * (back, torso, thorax, diaphragm, abdomen, pelvis), whose elimination
 * fills 6 - 3 = 3 entries. */
START_TEST(test_free_null)
{
    wc_error(WC_EINPUT, "kept");
    wc_system_free(NULL);
    wc_elim_free(NULL);
    ck_assert_str_eq(wc_error_message(), "kept");
    wc_model_t *m = tu_foam;
    wc_system_t *s = tu_system(m);
    ck_assert_ptr_nonnull(s->elim);
    ck_assert_uint_eq(s->elim->colptr[s->n], 11 + 3);
    wc_system_free(s);
}
END_TEST

/* The apparent mass sum m_i Y_i (the masses' inertia) against the force
 * the links to the ground pass, -sum z_l (1 - Y_a) / w^2 (Newton's third
 * law, computed from the links' own impedances), to 1e-10 of it from 1 to
 * 40 Hz: the paper's model, its zener variant (internal branch links), the
 * occupant on a driven seat; its closed form for one mass on a kelvin link,
 * m z / (z - m w^2); and the total mass at 1e-3 Hz. */
START_TEST(test_apparent_mass)
{
    const char *files[] = {"params/foam.yaml", "params/foam_zener.yaml", "params/foam.yaml"};
    for (int c = 0; c < 4; c++) {
        wc_model_t *m = c < 3 ? tu_model_file(files[c])
                              : tu_model("masses: [{name: a, m: 3}]\n"
                                         "links: [{name: g, between: [a, ground], k: 1000, c: 5}]\n");
        if (c == 2) { /* the seat driven */
            wc_model_t *d = NULL;
            ck_assert_int_eq(wc_model_drive(m, wc_model_find_mass(m, "seat"), &d), WC_OK);
            wc_model_free(m);
            m = d;
        }
        wc_system_t *sys = tu_system(m);
        wc_frf_t *f = NULL;
        gsl_vector_complex *Y = gsl_vector_complex_alloc(sys->n);
        ck_assert_int_eq(wc_frf_alloc(wc_frf_direct, sys, &f), WC_OK);
        double total = 0;
        for (size_t i = 0; i < m->n_mass; i++)
            total += m->mass[i].m;
        ck_assert_int_eq(wc_frf_eval(f, 1e-3, Y), WC_OK);
        gsl_complex am = wc_series_complex(m, WC_SERIES_APPARENT_MASS, Y);
        ck_assert_msg(fabs(GSL_REAL(am) - total) <= 1e-6 * total, "case %d: %.15g kg at 1e-3 Hz, "
                      "total %.15g", c, GSL_REAL(am), total);
        for (double hz = 1; hz <= 40; hz *= 1.37) {
            double w = 2 * M_PI * hz;
            ck_assert_int_eq(wc_frf_eval(f, hz, Y), WC_OK);
            am = wc_series_complex(m, WC_SERIES_APPARENT_MASS, Y);
            gsl_complex force = GSL_COMPLEX_ZERO;
            for (size_t l = 0; l < m->n_link_all; l++) {
                const wc_link_t *L = &m->link[l];
                if (L->b != WC_GROUND)
                    continue;
                gsl_complex z = wc_link_z(L, w); /* a branch: its internal links' */
                force = gsl_complex_add(
                    force, gsl_complex_mul(z, gsl_complex_sub(GSL_COMPLEX_ONE,
                                                              gsl_vector_complex_get(Y, L->a))));
            }
            gsl_complex want = gsl_complex_div_real(force, -w * w);
            ck_assert_msg(gsl_complex_abs(gsl_complex_sub(am, want)) <= 1e-10 * gsl_complex_abs(want),
                          "case %d, %g Hz: %.15g%+.15gi kg, from the links %.15g%+.15gi", c, hz,
                          GSL_REAL(am), GSL_IMAG(am), GSL_REAL(want), GSL_IMAG(want));
            if (c == 3) {
                gsl_complex z = gsl_complex_rect(1000, w * 5);
                gsl_complex cf = gsl_complex_div(gsl_complex_mul_real(z, 3),
                                                 gsl_complex_sub_real(z, 3 * w * w));
                ck_assert(gsl_complex_abs(gsl_complex_sub(am, cf)) <= 1e-12 * gsl_complex_abs(cf));
            }
        }
        gsl_vector_complex_free(Y);
        wc_frf_free(f);
        wc_system_free(sys);
        wc_model_free(m);
    }
}
END_TEST

Suite *assemble_suite(void)
{
    Suite *s = suite_create("assemble");
    TCase *tc0 = tcase_create("core");
    tcase_add_checked_fixture(tc0, tu_foam_setup, tu_foam_teardown);
    tcase_add_test(tc0, test_two_mass_chain);
    tcase_add_test(tc0, test_foam_invariants);
    tcase_add_test(tc0, test_apparent_mass);
    suite_add_tcase(s, tc0);
    TCase *tc1 = tcase_create("limits");
    tcase_add_checked_fixture(tc1, tu_foam_setup, tu_foam_teardown);
    tcase_add_test(tc1, test_free_null);
    suite_add_tcase(s, tc1);
    return s;
}
