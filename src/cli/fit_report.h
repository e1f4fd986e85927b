/* fit_report.h: wcfit fit's report of a result (the lmfit-style table,
 * CSV or JSON, as --format asks), with the warnings every format carries
 * (src/cli: the command line's, not the library's). */
#ifndef WC_FIT_REPORT_H
#define WC_FIT_REPORT_H

#include <stddef.h>
#include <stdio.h>

#include "ci.h"
#include "cli.h"
#include "data.h"
#include "fit.h"

#define WC_FIT_REPORT_MAX_WARNINGS 64

#define WC_FIT_BAND_BEYOND 3.0 /* data above this times the top mode: warned */

typedef struct {
    const wc_cli_t *cli;
    const wc_data_t *data;
    const char *series_name;
    const wc_fit_result_t *res;
    const wc_fit_reach_t *reach; /* peak data, unmatched: screen results */
    size_t nreach;
    int screened;
    const int *defaulted;        /* per parameter: the command's default bounds */
    const wc_ci_t *ci;           /* --ci: per parameter, or NULL */
    size_t nsets;                /* data sets (more than 1: a joint fit) */
    wc_data_t *const *sets;      /* nsets */
    const char *const *set_names; /* nsets: the series each measures */
    size_t nmeasured;            /* independent measured numbers */
    int determined;              /* -1 under-, 0 exactly, 1 over-determined */
    double top_mode_hz;          /* the fitted model's highest undamped natural
                                    frequency, Hz (0: not known) */
    char warning[WC_FIT_REPORT_MAX_WARNINGS][320]; /* what every format reports */
    size_t nwarning;
} wc_fit_report_t;

/* Collects R's warnings (into R->warning) and writes the report of R to fp
 * in R->cli->format.  R's pointers are borrowed. */
void wc_fit_report(FILE *fp, wc_fit_report_t *R);

#endif
