/* cli_internal.h: what cli.c and cli_take.c share: the options' codes,
 * what a group's function sees, and the argument readers. */
#ifndef WC_CLI_INTERNAL_H
#define WC_CLI_INTERNAL_H

#include "cli.h"

enum {
    O_SET = 256,
    O_FORMAT,
    O_FMIN,
    O_FMAX,
    O_DF,
    O_POINTS,
    O_LOG,
    O_THIRD,
    O_METHOD,
    O_DAMPED,
    O_PARAM,
    O_BOUND,
    O_OBSERVABLE,
    O_WRITE_MODEL,
    O_NO_SCREEN,
    O_ABSOLUTE_SIGMA,
    O_COLUMNS,
    O_FIT_WHAT,
    O_MAX_ITER,
    O_VARY,
    O_LHS,
    O_RANDOM,
    O_SEED,
    O_THREADS,
    O_SHARD,
    O_QUIET,
    O_MAX_POINTS,
    O_RESUME,
    O_FRESH,
    O_IDENTITY,
    O_FREQ,
    O_ROAD,
    O_SPEED,
    O_PSD,
    O_WHEELBASE,
    O_DURATION,
    O_WEIGHTING,
    O_INPUT,
    O_DT,
    O_SUMMARY,
    O_SURFACE,
    O_START,
    O_EVENTS,
    O_RESPONSE,
    O_SEGMENT,
    O_RESOLUTION,
    O_OVERLAP,
    O_WINDOW,
    O_DETREND,
    O_ESTIMATOR,
    O_MIN_COHERENCE,
    O_CHANNEL,
    O_AXIS,
    O_PURPOSE,
    O_DAILY_HOURS,
    O_SHOCKS,
    O_SEX,
    O_START_AGE,
    O_YEARS,
    O_DAYS_PER_YEAR,
    O_CONDITION_HOURS,
    O_SEAT_CH,
    O_FLOOR_CH,
    O_AT,
    O_DRIVE,
    O_APPARENT,
    O_PROGRESS,
    O_CHANNELS,
    O_FULL_SCALE,
    O_UNITS,
    O_RATE,
    O_SKIP,
    O_ALL_BINS,
    O_ACCELERATION,
    O_PERIODIC,
    O_PEAK,
    O_CI,
    O_BOOT,
    O_BAND,
    O_CHI2_MAP,
    O_SOBOL,
    O_MORRIS,
    O_SAMPLES,
    O_SELECT,
    O_FRF_OUT,
    O_QUANTITY,
    O_FROM,
    O_MAP_POINTS,
    O_MINIMIZE,
    O_CONSTRAINT,
    O_STARTS,
    O_TRADEOFF,
    O_TRADEOFF_POINTS,
    O_HELP
};

/* What a group's function sees besides the option. */
typedef struct {
    unsigned accept;
    wc_cli_method_t method;
} ctx_t;

/* Takes option c (as typed: name) with its argument (NULL for a flag)
 * into cli.  Returns WC_OK or WC_EINPUT. */
typedef int (*take_fn)(wc_cli_t *cli, const ctx_t *ctx, int c, const char *name,
                       const char *arg);

int wc_cli_take_estimate(wc_cli_t *, const ctx_t *, int, const char *, const char *);
int wc_cli_take_ride(wc_cli_t *, const ctx_t *, int, const char *, const char *);

/* An option's value as a finite number; as a count of at least min; as a
   length, time or speed > 0 (zero_ok: >= 0). Return WC_OK or WC_EINPUT. */
int wc_cli_number_arg(const char *opt, const char *arg, double *v);
int wc_cli_count_arg(const char *opt, const char *arg, long long min, size_t *v);
int wc_cli_positive_arg(const char *opt, const char *arg, int zero_ok, double *v);

#endif
