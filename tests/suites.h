/* suites.h: one Check suite per module, run by check_main.c. */
#ifndef WC_SUITES_H
#define WC_SUITES_H

#include <check.h>

Suite *model_suite(void);
Suite *assemble_suite(void);
Suite *modes_suite(void);
Suite *frf_suite(void);
Suite *peaks_suite(void);
Suite *grid_suite(void);
Suite *table_suite(void);
Suite *data_suite(void);
Suite *gof_suite(void);
Suite *fit_suite(void);
Suite *ci_suite(void);
Suite *sens_suite(void);
Suite *sweep_suite(void);
Suite *ride_suite(void);
Suite *transient_suite(void);
Suite *contact_suite(void);
Suite *paper_suite(void);
Suite *sha256_suite(void);
Suite *sweepfile_suite(void);
Suite *csv_suite(void);
Suite *design_suite(void);
Suite *recording_suite(void);
Suite *estimate_suite(void);
Suite *spectral_suite(void);
Suite *exposure_suite(void);
Suite *shock_suite(void);
Suite *drive_suite(void);
Suite *respond_suite(void);
Suite *calc_suite(void);
Suite *zeros_suite(void);

#endif
