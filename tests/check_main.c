/* check_main.c: the one runner for every module's Check suite. */
#include <gsl/gsl_errno.h>
#include <stdlib.h>

#include "suites.h"

int main(void)
{
    int failed;
    gsl_set_error_handler_off();
    SRunner *sr = srunner_create(model_suite());
    srunner_add_suite(sr, assemble_suite());
    srunner_add_suite(sr, modes_suite());
    srunner_add_suite(sr, frf_suite());
    srunner_add_suite(sr, peaks_suite());
    srunner_add_suite(sr, grid_suite());
    srunner_add_suite(sr, table_suite());
    srunner_add_suite(sr, data_suite());
    srunner_add_suite(sr, gof_suite());
    srunner_add_suite(sr, fit_suite());
    srunner_add_suite(sr, ci_suite());
    srunner_add_suite(sr, sens_suite());
    srunner_add_suite(sr, sweep_suite());
    srunner_add_suite(sr, ride_suite());
    srunner_add_suite(sr, transient_suite());
    srunner_add_suite(sr, contact_suite());
    srunner_add_suite(sr, paper_suite());
    srunner_add_suite(sr, sha256_suite());
    srunner_add_suite(sr, sweepfile_suite());
    srunner_add_suite(sr, csv_suite());
    srunner_add_suite(sr, design_suite());
    srunner_add_suite(sr, recording_suite());
    srunner_add_suite(sr, estimate_suite());
    srunner_add_suite(sr, spectral_suite());
    srunner_add_suite(sr, exposure_suite());
    srunner_add_suite(sr, shock_suite());
    srunner_add_suite(sr, drive_suite());
    srunner_add_suite(sr, respond_suite());
    srunner_add_suite(sr, calc_suite());
    srunner_add_suite(sr, zeros_suite());
    srunner_run_all(sr, CK_NORMAL);
    failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
