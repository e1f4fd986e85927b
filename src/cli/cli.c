/* cli.c: one getopt_long parser for every command.  Options come in groups
 * (cli.h's WC_OPT_*), each group's options taken by its own function; a
 * command accepts the groups its table entry names (commands.h), so an
 * option means the same everywhere, and --method selects what the entry
 * says it selects. */
#include "cli.h"

#include <errno.h>
#include <getopt.h>
#include <stdlib.h>
#include <string.h>

#include "cli_internal.h"
#include "csv.h"
#include "error.h"


static int take_common(wc_cli_t *, const ctx_t *, int, const char *, const char *);
static int take_range(wc_cli_t *, const ctx_t *, int, const char *, const char *);
static int take_method(wc_cli_t *, const ctx_t *, int, const char *, const char *);
static int take_fit(wc_cli_t *, const ctx_t *, int, const char *, const char *);
static int take_sweep(wc_cli_t *, const ctx_t *, int, const char *, const char *);
static int take_sens(wc_cli_t *, const ctx_t *, int, const char *, const char *);
static int take_design(wc_cli_t *, const ctx_t *, int, const char *, const char *);

/* group 0: every command; the method option: where ctx->method says */
#define ANY 0u
#define METHOD ~0u
static const struct {
    struct option opt;
    unsigned group;
    take_fn take;
} options[] = {
    {{"help", no_argument, NULL, O_HELP}, ANY, take_common},
    {{"set", required_argument, NULL, O_SET}, WC_OPT_SET, take_common},
    {{"drive", required_argument, NULL, O_DRIVE}, WC_OPT_DRIVE, take_common},
    {{"apparent-mass", no_argument, NULL, O_APPARENT}, WC_OPT_FORCE, take_common},
    {{"format", required_argument, NULL, O_FORMAT}, WC_OPT_FORMAT, take_common},
    {{"output", required_argument, NULL, 'o'}, WC_OPT_OUTPUT, take_common},
    {{"damped", no_argument, NULL, O_DAMPED}, WC_OPT_DAMPED, take_common},
    {{"method", required_argument, NULL, O_METHOD}, METHOD, take_method},
    {{"fmin", required_argument, NULL, O_FMIN}, WC_OPT_RANGE, take_range},
    {{"fmax", required_argument, NULL, O_FMAX}, WC_OPT_RANGE, take_range},
    {{"df", required_argument, NULL, O_DF}, WC_OPT_RANGE, take_range},
    {{"points", required_argument, NULL, O_POINTS}, WC_OPT_POINTS, take_range},
    {{"log", no_argument, NULL, O_LOG}, WC_OPT_POINTS, take_range},
    {{"third-octave", no_argument, NULL, O_THIRD}, WC_OPT_POINTS, take_range},
    {{"param", required_argument, NULL, O_PARAM}, WC_OPT_FIT | WC_OPT_DESIGN, take_fit},
    {{"bound", required_argument, NULL, O_BOUND}, WC_OPT_FIT, take_fit},
    {{"observable", required_argument, NULL, O_OBSERVABLE},
     WC_OPT_FIT | WC_OPT_SWEEP | WC_OPT_RIDE | WC_OPT_SENS | WC_OPT_COMPARE | WC_OPT_DESIGN |
         WC_OPT_ESTIMATE,
     take_fit},
    {{"write-model", required_argument, NULL, O_WRITE_MODEL}, WC_OPT_FIT, take_fit},
    {{"no-screen", no_argument, NULL, O_NO_SCREEN}, WC_OPT_FIT, take_fit},
    {{"absolute-sigma", no_argument, NULL, O_ABSOLUTE_SIGMA}, WC_OPT_FIT, take_fit},
    {{"columns", required_argument, NULL, O_COLUMNS}, WC_OPT_FIT, take_fit},
    {{"fit", required_argument, NULL, O_FIT_WHAT}, WC_OPT_FIT, take_fit},
    {{"max-iter", required_argument, NULL, O_MAX_ITER}, WC_OPT_FIT, take_fit},
    {{"threads", required_argument, NULL, O_THREADS}, WC_OPT_SWEEP | WC_OPT_FIT | WC_OPT_SENS,
     take_fit},
    {{"vary", required_argument, NULL, O_VARY}, WC_OPT_SWEEP | WC_OPT_SENS, take_sweep},
    {{"peak", required_argument, NULL, O_PEAK}, WC_OPT_SWEEP | WC_OPT_SENS, take_sweep},
    {{"lhs", required_argument, NULL, O_LHS}, WC_OPT_SWEEP, take_sweep},
    {{"random", required_argument, NULL, O_RANDOM}, WC_OPT_SWEEP, take_sweep},
    {{"sobol", required_argument, NULL, O_SOBOL}, WC_OPT_SWEEP, take_sweep},
    {{"morris", required_argument, NULL, O_MORRIS}, WC_OPT_SWEEP, take_sweep},
    {{"seed", required_argument, NULL, O_SEED},
     WC_OPT_SWEEP | WC_OPT_FIT | WC_OPT_SENS | WC_OPT_DESIGN | WC_OPT_ROAD, take_sweep},
    {{"minimize", required_argument, NULL, O_MINIMIZE}, WC_OPT_DESIGN, take_design},
    {{"constraint", required_argument, NULL, O_CONSTRAINT}, WC_OPT_DESIGN, take_design},
    {{"starts", required_argument, NULL, O_STARTS}, WC_OPT_DESIGN, take_design},
    {{"tradeoff", required_argument, NULL, O_TRADEOFF}, WC_OPT_DESIGN, take_design},
    {{"tradeoff-points", required_argument, NULL, O_TRADEOFF_POINTS}, WC_OPT_DESIGN,
     take_design},
    {{"samples", required_argument, NULL, O_SAMPLES}, WC_OPT_SENS, take_sens},
    {{"select", required_argument, NULL, O_SELECT}, WC_OPT_SELECT, take_sens},
    {{"frf", required_argument, NULL, O_FRF_OUT}, WC_OPT_COMPARE, take_sens},
    {{"quantity", required_argument, NULL, O_QUANTITY}, WC_OPT_SENS, take_sens},
    {{"from", required_argument, NULL, O_FROM}, WC_OPT_SENS, take_sens},
    {{"ci", required_argument, NULL, O_CI}, WC_OPT_FIT, take_fit},
    {{"boot", required_argument, NULL, O_BOOT}, WC_OPT_FIT | WC_OPT_SENS, take_fit},
    {{"band", required_argument, NULL, O_BAND}, WC_OPT_FIT, take_fit},
    {{"chi2-map", required_argument, NULL, O_CHI2_MAP}, WC_OPT_FIT, take_fit},
    {{"map-points", required_argument, NULL, O_MAP_POINTS}, WC_OPT_FIT, take_fit},
    {{"shard", required_argument, NULL, O_SHARD}, WC_OPT_SWEEP | WC_OPT_SENS, take_sweep},
    {{"quiet", no_argument, NULL, O_QUIET}, WC_OPT_PROGRESS, take_sweep},
    {{"progress", no_argument, NULL, O_PROGRESS}, WC_OPT_PROGRESS, take_sweep},
    {{"max-points", required_argument, NULL, O_MAX_POINTS}, WC_OPT_SWEEP, take_sweep},
    {{"resume", no_argument, NULL, O_RESUME}, WC_OPT_SWEEP, take_sweep},
    {{"fresh", no_argument, NULL, O_FRESH}, WC_OPT_SWEEP, take_sweep},
    {{"identity", no_argument, NULL, O_IDENTITY}, WC_OPT_SWEEP, take_sweep},
    {{"freq", required_argument, NULL, O_FREQ}, WC_OPT_RIDE, wc_cli_take_ride},
    {{"road", required_argument, NULL, O_ROAD}, WC_OPT_RIDE | WC_OPT_ROAD, wc_cli_take_ride},
    {{"speed", required_argument, NULL, O_SPEED}, WC_OPT_RIDE | WC_OPT_ROAD | WC_OPT_RESPOND, wc_cli_take_ride},
    {{"psd", required_argument, NULL, O_PSD}, WC_OPT_RIDE | WC_OPT_ESTIMATE, wc_cli_take_ride},
    {{"wheelbase", required_argument, NULL, O_WHEELBASE}, WC_OPT_RIDE, wc_cli_take_ride},
    {{"duration", required_argument, NULL, O_DURATION}, WC_OPT_RIDE | WC_OPT_ROAD, wc_cli_take_ride},
    {{"weighting", required_argument, NULL, O_WEIGHTING}, WC_OPT_RIDE | WC_OPT_EVALUATE,
     wc_cli_take_ride},
    {{"input", required_argument, NULL, O_INPUT}, WC_OPT_RIDE | WC_OPT_RESPOND | WC_OPT_ESTIMATE, wc_cli_take_ride},
    {{"response", required_argument, NULL, O_RESPONSE}, WC_OPT_ESTIMATE, wc_cli_take_estimate},
    {{"segment", required_argument, NULL, O_SEGMENT}, WC_OPT_ESTIMATE, wc_cli_take_estimate},
    {{"resolution", required_argument, NULL, O_RESOLUTION}, WC_OPT_ESTIMATE, wc_cli_take_estimate},
    {{"overlap", required_argument, NULL, O_OVERLAP}, WC_OPT_ESTIMATE, wc_cli_take_estimate},
    {{"window", required_argument, NULL, O_WINDOW}, WC_OPT_ESTIMATE, wc_cli_take_estimate},
    {{"detrend", required_argument, NULL, O_DETREND}, WC_OPT_ESTIMATE, wc_cli_take_estimate},
    {{"estimator", required_argument, NULL, O_ESTIMATOR}, WC_OPT_ESTIMATE, wc_cli_take_estimate},
    {{"min-coherence", required_argument, NULL, O_MIN_COHERENCE}, WC_OPT_ESTIMATE,
     wc_cli_take_estimate},
    {{"channel", required_argument, NULL, O_CHANNEL}, WC_OPT_EVALUATE, wc_cli_take_estimate},
    {{"axis", required_argument, NULL, O_AXIS}, WC_OPT_EVALUATE, wc_cli_take_estimate},
    {{"purpose", required_argument, NULL, O_PURPOSE}, WC_OPT_EVALUATE, wc_cli_take_estimate},
    {{"daily-hours", required_argument, NULL, O_DAILY_HOURS}, WC_OPT_EVALUATE, wc_cli_take_estimate},
    {{"shocks", no_argument, NULL, O_SHOCKS}, WC_OPT_EVALUATE, wc_cli_take_estimate},
    {{"sex", required_argument, NULL, O_SEX}, WC_OPT_EVALUATE, wc_cli_take_estimate},
    {{"start-age", required_argument, NULL, O_START_AGE}, WC_OPT_EVALUATE, wc_cli_take_estimate},
    {{"years", required_argument, NULL, O_YEARS}, WC_OPT_EVALUATE, wc_cli_take_estimate},
    {{"condition-hours", required_argument, NULL, O_CONDITION_HOURS}, WC_OPT_EVALUATE,
     wc_cli_take_estimate},
    {{"days-per-year", required_argument, NULL, O_DAYS_PER_YEAR}, WC_OPT_EVALUATE,
     wc_cli_take_estimate},
    {{"seat", required_argument, NULL, O_SEAT_CH}, WC_OPT_EVALUATE, wc_cli_take_estimate},
    {{"floor", required_argument, NULL, O_FLOOR_CH}, WC_OPT_EVALUATE, wc_cli_take_estimate},
    {{"at", required_argument, NULL, O_AT}, WC_OPT_RESPOND | WC_OPT_ESTIMATE, wc_cli_take_estimate},
    {{"all-bins", no_argument, NULL, O_ALL_BINS}, WC_OPT_ESTIMATE, wc_cli_take_estimate},
    {{"channels", required_argument, NULL, O_CHANNELS},
     WC_OPT_ESTIMATE | WC_OPT_EVALUATE | WC_OPT_RESPOND, wc_cli_take_estimate},
    {{"full-scale", required_argument, NULL, O_FULL_SCALE},
     WC_OPT_ESTIMATE | WC_OPT_EVALUATE | WC_OPT_RESPOND, wc_cli_take_estimate},
    {{"units", required_argument, NULL, O_UNITS},
     WC_OPT_ESTIMATE | WC_OPT_EVALUATE | WC_OPT_RESPOND, wc_cli_take_estimate},
    {{"rate", required_argument, NULL, O_RATE},
     WC_OPT_ESTIMATE | WC_OPT_EVALUATE | WC_OPT_RESPOND, wc_cli_take_estimate},
    {{"skip", required_argument, NULL, O_SKIP},
     WC_OPT_ESTIMATE | WC_OPT_EVALUATE | WC_OPT_RESPOND, wc_cli_take_estimate},
    {{"acceleration", no_argument, NULL, O_ACCELERATION}, WC_OPT_ROAD, wc_cli_take_estimate},
    {{"periodic", no_argument, NULL, O_PERIODIC}, WC_OPT_RESPOND, wc_cli_take_estimate},
    {{"dt", required_argument, NULL, O_DT}, WC_OPT_RIDE | WC_OPT_ROAD, wc_cli_take_ride},
    {{"summary", no_argument, NULL, O_SUMMARY}, WC_OPT_RIDE, wc_cli_take_ride},
    {{"surface", required_argument, NULL, O_SURFACE}, WC_OPT_SURFACE, wc_cli_take_ride},
    {{"start", required_argument, NULL, O_START}, WC_OPT_SURFACE, wc_cli_take_ride},
    {{"events", required_argument, NULL, O_EVENTS}, WC_OPT_SURFACE, wc_cli_take_ride},
};
#define N_OPTIONS (sizeof options / sizeof options[0])

/* The options that may be given again and again: lists. */
static int repeatable(int c)
{
    return c == O_SET || c == O_PARAM || c == O_BOUND || c == O_VARY || c == O_AXIS ||
           c == O_CONSTRAINT || c == O_QUANTITY;
}

/* "--NAME" into buf. */
static const char *opt_name(const char *name, char buf[64])
{
    snprintf(buf, 64, "--%.56s", name);
    return buf;
}

int wc_cli_number_arg(const char *opt, const char *arg, double *v)
{
    if (wc_parse_double(arg, v))
        return wc_error(WC_EINPUT, "%s: '%.64s' is not a finite number", opt,
                        arg);
    return WC_OK;
}

/* An integer option's value, at least min (0 or 1). */
int wc_cli_count_arg(const char *opt, const char *arg, long long min, size_t *v)
{
    char *end;
    errno = 0;
    long long x = strtoll(arg, &end, 10);
    if (*arg == '\0' || *end != '\0' || errno || x < min) {
        if (min > 1)
            return wc_error(WC_EINPUT, "%s: '%.64s' is not an integer of at least %lld",
                            opt, arg, min);
        return wc_error(WC_EINPUT, "%s: '%.64s' is not a %s integer", opt, arg,
                        min == 0 ? "non-negative" : "positive");
    }
    *v = (size_t) x;
    return WC_OK;
}

/* A length of time or distance or a speed: > 0 (a wheelbase may be 0). */
int wc_cli_positive_arg(const char *opt, const char *arg, int zero_ok, double *v)
{
    int status = wc_cli_number_arg(opt, arg, v);
    if (!status && !(*v > 0) && !(zero_ok && *v == 0))
        status = wc_error(WC_EINPUT, "%s must be > 0, got %s", opt, WC_G(*v));
    return status;
}

static int take_common(wc_cli_t *cli, const ctx_t *ctx, int c, const char *name,
                       const char *arg)
{
    (void) name;
    (void) ctx;
    switch (c) {
    case O_HELP:
        cli->help = 1;
        return WC_OK;
    case O_SET:
        cli->sets[cli->nsets++] = (char *) arg;
        return WC_OK;
    case O_APPARENT:
        cli->apparent_mass = 1;
        return WC_OK;
    case O_DRIVE:
        if (cli->drive)
            return wc_error(WC_EINPUT, "--drive: one driven mass (given twice)");
        cli->drive = arg;
        return WC_OK;
    case O_FORMAT:
        cli->format_given = 1;
        if (wc_format_parse(arg, &cli->format))
            return wc_error(WC_EINPUT, "--format: unknown format '%.64s' (expected "
                            "table, csv or json)", arg);
        return WC_OK;
    case 'o':
        cli->output = arg;
        return WC_OK;
    default: /* O_DAMPED */
        cli->damped = 1;
        return WC_OK;
    }
}

static int take_range(wc_cli_t *cli, const ctx_t *ctx, int c, const char *name,
                      const char *arg)
{
    (void) ctx;
    switch (c) {
    case O_FMIN:
        cli->have_fmin = 1;
        return wc_cli_number_arg(name, arg, &cli->fmin);
    case O_FMAX:
        cli->have_fmax = 1;
        return wc_cli_number_arg(name, arg, &cli->fmax);
    case O_DF:
        cli->have_df = 1;
        return wc_cli_number_arg(name, arg, &cli->df);
    case O_POINTS:
        cli->have_points = 1;
        return wc_cli_count_arg(name, arg, 1, &cli->points);
    case O_LOG:
        cli->logspace = 1;
        return WC_OK;
    default: /* O_THIRD */
        cli->third_octave = 1;
        return WC_OK;
    }
}

static int take_method(wc_cli_t *cli, const ctx_t *ctx, int c, const char *name,
                       const char *arg)
{
    (void) c;
    (void) name;
    switch (ctx->method) {
    case WC_CLI_METHOD_SWEEP:
        if (strcmp(arg, "direct") == 0 || strcmp(arg, "fast") == 0) {
            cli->sweep_direct = strcmp(arg, "direct") == 0;
            return WC_OK;
        }
        return wc_error(WC_EINPUT, "--method: unknown method '%.64s' (expected fast or "
                        "direct)", arg);
    case WC_CLI_METHOD_FIT:
        if ((cli->fit_method = wc_fit_method_lookup(arg)))
            return WC_OK;
        return wc_error(WC_EINPUT, "--method: unknown method '%.64s' (expected lm, "
                        "lmaccel or dogleg)", arg);
    case WC_CLI_METHOD_DESIGN:
        if ((cli->design_method = wc_design_method_lookup(arg)))
            return WC_OK;
        return wc_error(WC_EINPUT, "--method: unknown method '%.64s' (expected sqp or "
                        "simplex)", arg);
    case WC_CLI_METHOD_SENS:
        if ((cli->sens = wc_sens_method_lookup(arg)))
            return WC_OK;
        return wc_error(WC_EINPUT, "--method: unknown method '%.64s' (expected sobol or "
                        "morris)", arg);
    default: /* WC_CLI_METHOD_FRF */
        if ((cli->method = wc_frf_lookup(arg)))
            return WC_OK;
        return wc_error(WC_EINPUT, "--method: unknown method '%.64s' (expected direct "
                        "or modal)", arg);
    }
}

static int take_design(wc_cli_t *cli, const ctx_t *ctx, int c, const char *name,
                       const char *arg)
{
    (void) ctx;
    switch (c) {
    case O_MINIMIZE:
        if (cli->minimize)
            return wc_error(WC_EINPUT, "--minimize is given twice (a weighted sum is one "
                            "objective: W*Q+W*Q)");
        cli->minimize = arg;
        return WC_OK;
    case O_CONSTRAINT:
        cli->constraints[cli->nconstraints++] = (char *) arg;
        return WC_OK;
    case O_STARTS:
        return wc_cli_count_arg(name, arg, 1, &cli->starts);
    case O_TRADEOFF:
        if (cli->tradeoff)
            return wc_error(WC_EINPUT, "--tradeoff is given twice (one trade-off curve a "
                            "run: the first, %.100s, would not be written)", cli->tradeoff);
        cli->tradeoff = arg;
        return WC_OK;
    case O_TRADEOFF_POINTS:
        return wc_cli_count_arg(name, arg, 2, &cli->tradeoff_points);
    }
    return wc_error(WC_EINPUT, "%s: not a design option", name);
}

static int take_fit(wc_cli_t *cli, const ctx_t *ctx, int c, const char *name,
                    const char *arg)
{
    (void) ctx;
    switch (c) {
    case O_PARAM:
        cli->params[cli->nparams++] = (char *) arg;
        return WC_OK;
    case O_BOUND:
        cli->bounds[cli->nbounds++] = (char *) arg;
        return WC_OK;
    case O_OBSERVABLE:
        cli->observable = arg;
        return WC_OK;
    case O_WRITE_MODEL:
        cli->write_model = arg;
        return WC_OK;
    case O_NO_SCREEN:
        cli->no_screen = 1;
        return WC_OK;
    case O_ABSOLUTE_SIGMA:
        cli->absolute_sigma = 1;
        return WC_OK;
    case O_COLUMNS:
        cli->columns = arg;
        return WC_OK;
    case O_FIT_WHAT:
        if (!(cli->fit_what = wc_fit_what_lookup(arg)))
            return wc_error(WC_EINPUT, "%s: expected magnitude, phase or both, got '%.64s'",
                            name, arg);
        return WC_OK;
    case O_MAX_ITER:
        return wc_cli_count_arg(name, arg, 1, &cli->max_iter);
    case O_CI:
        if ((cli->ci = wc_ci_method_lookup(arg)))
            return WC_OK;
        return wc_error(WC_EINPUT, "--ci: unknown method '%.64s' (expected covariance, "
                        "profile or bootstrap)", arg);
    case O_BOOT:
        cli->boot_given = 1;
        return wc_cli_count_arg(name, arg, 1, &cli->boot);
    case O_BAND:
        cli->band = arg;
        return WC_OK;
    case O_CHI2_MAP:
        cli->chi2_map = arg;
        return WC_OK;
    case O_MAP_POINTS:
        cli->map_points_given = 1;
        if (wc_cli_count_arg(name, arg, 2, &cli->map_points) || cli->map_points > 1000)
            return wc_error(WC_EINPUT, "--map-points: '%.64s' is not an integer from 2 to "
                            "1000", arg);
        return WC_OK;
    default: /* O_THREADS */
        return wc_cli_count_arg(name, arg, 1, &cli->threads);
    }
}

static int take_sweep(wc_cli_t *cli, const ctx_t *ctx, int c, const char *name,
                      const char *arg)
{
    (void) ctx;
    switch (c) {
    case O_VARY:
        cli->vary[cli->nvary++] = (char *) arg;
        return WC_OK;
    case O_PEAK:
        if (strcmp(arg, "grid") == 0 || strcmp(arg, "refined") == 0) {
            cli->peak_grid = strcmp(arg, "grid") == 0;
            cli->peak_given = 1;
            return WC_OK;
        }
        return wc_error(WC_EINPUT, "--peak: unknown peak '%.64s' (expected refined or "
                        "grid)", arg);
    case O_LHS:
        return wc_cli_count_arg(name, arg, 1, &cli->lhs);
    case O_RANDOM:
        return wc_cli_count_arg(name, arg, 1, &cli->random);
    case O_SOBOL:
        return wc_cli_count_arg(name, arg, 1, &cli->sobol);
    case O_MORRIS:
        return wc_cli_count_arg(name, arg, 1, &cli->morris);
    case O_MAX_POINTS:
        return wc_cli_count_arg(name, arg, 1, &cli->max_points);
    case O_SEED: {
        size_t v;
        int status = wc_cli_count_arg(name, arg, 1, &v);
        if (!status && v > WC_SEED_MAX)
            status = WC_EINPUT;
        if (status)
            return wc_error(WC_EINPUT, "%s: '%.64s' is not an integer from 1 to %lu (the "
                            "generator takes 32 bits, and 0 is its default seed 4357)", name,
                            arg, WC_SEED_MAX);
        cli->seed = (unsigned long) v;
        cli->seed_given = 1;
        return status;
    }
    case O_SHARD: {
        char *end = NULL, *slash;
        errno = 0;
        unsigned long i = strtoul(arg, &slash, 10), nn = 0;
        if (slash != arg && *slash == '/')
            nn = strtoul(slash + 1, &end, 10);
        if (slash == arg || *slash != '/' || *end != '\0' || errno || nn < 1 || i >= nn ||
            arg[0] == '-')
            return wc_error(WC_EINPUT, "--shard: expected I/N with 0 <= I < N, got "
                            "'%.64s'", arg);
        cli->shard_i = i;
        cli->shard_n = nn;
        return WC_OK;
    }
    case O_QUIET:
        cli->quiet = 1;
        return WC_OK;
    case O_PROGRESS:
        cli->progress = 1;
        return WC_OK;
    case O_RESUME:
        cli->resume = 1;
        return WC_OK;
    case O_FRESH:
        cli->fresh = 1;
        return WC_OK;
    default: /* O_IDENTITY */
        cli->identity = 1;
        return WC_OK;
    }
}

static int take_sens(wc_cli_t *cli, const ctx_t *ctx, int c, const char *name,
                     const char *arg)
{
    (void) ctx;
    switch (c) {
    case O_SAMPLES:
        return wc_cli_count_arg(name, arg, 1, &cli->samples);
    case O_QUANTITY:
        cli->quantity[cli->nquantity++] = (char *) arg;
        return WC_OK;
    case O_SELECT:
        cli->select = arg;
        return WC_OK;
    case O_FRF_OUT:
        cli->frf_out = arg;
        return WC_OK;
    default: /* O_FROM */
        cli->from = arg;
        return WC_OK;
    }
}

int wc_cli_parse(wc_cli_t *cli, int argc, char **argv, unsigned accept,
                 wc_cli_method_t method, wc_format_t default_format)
{
    struct option longopts[N_OPTIONS + 1];
    take_fn takes[N_OPTIONS];
    const ctx_t ctx = {accept, method};
    size_t nl = 0;
    int c, status = WC_OK;
    memset(cli, 0, sizeof *cli);
    cli->accept = accept;
    cli->format = default_format;
    cli->fmin = 0.5;
    cli->fmax = 15.0;
    cli->method = wc_frf_direct;
    cli->fit_method = &wc_fit_methods[0];
    cli->seed = 1;
    cli->shard_n = 1;
    cli->boot = 1000;
    cli->map_points = 41;
    for (size_t i = 0; i < N_OPTIONS; i++)
        if (options[i].group == METHOD ? method != WC_CLI_METHOD_NONE
                                       : options[i].group == ANY || (options[i].group & accept)) {
            takes[nl] = options[i].take;
            longopts[nl++] = options[i].opt;
        }
    memset(&longopts[nl], 0, sizeof longopts[nl]);
    cli->sets = calloc((size_t) argc + 1, sizeof *cli->sets);
    cli->pos = calloc((size_t) argc + 1, sizeof *cli->pos);
    cli->params = calloc((size_t) argc + 1, sizeof *cli->params);
    cli->bounds = calloc((size_t) argc + 1, sizeof *cli->bounds);
    cli->vary = calloc((size_t) argc + 1, sizeof *cli->vary);
    cli->quantity = calloc((size_t) argc + 1, sizeof *cli->quantity);
    cli->constraints = calloc((size_t) argc + 1, sizeof *cli->constraints);
    if (!cli->sets || !cli->pos || !cli->params || !cli->bounds || !cli->vary || !cli->quantity ||
        !cli->constraints)
        return wc_error(WC_EFAIL, "out of memory");
    opterr = 0;
    const char *first[N_OPTIONS + 1] = {NULL}; /* each option's value, once given */
    char nbuf[64];
    optind = 0; /* glibc: full re-initialisation */
    const char *shortopts = (accept & WC_OPT_OUTPUT) ? "+:o:" : "+:";
    /* '+' stops at the first positional; we loop to allow options after. */
    while (!status) {
        int li = -1;
        c = getopt_long(argc, argv, shortopts, longopts, &li);
        if (c == -1) {
            if (optind >= argc)
                break;
            cli->pos[cli->npos++] = argv[optind++];
            continue;
        }
        const char *opt = argv[optind - 1];
        /* one rule for every option that takes one value: given twice is
           refused (the last would silently win); the lists repeat */
        if ((c == 'o' || (li >= 0 && longopts[li].has_arg == required_argument &&
                          !repeatable(c))) && c != ':' && c != '?') {
            size_t k = c == 'o' ? nl : (size_t) li;
            if (first[k]) {
                status = wc_error(WC_EINPUT, "%s is given twice ('%.64s', then '%.64s'): it "
                                  "takes one value", c == 'o' ? "-o" : opt_name(longopts[li].name,
                                                                                 nbuf),
                                  first[k], optarg);
                break;
            }
            first[k] = optarg;
        }
        if (c == 'o') {
            status = take_common(cli, &ctx, c, "-o", optarg);
        } else if (c == ':') {
            status = wc_error(WC_EINPUT, "option '%s' needs a value", opt);
        } else if (c == '?' || li < 0) {
            if (optopt && optopt < 256)
                status = wc_error(WC_EINPUT, "unknown option '-%c'", optopt);
            else {
                const char *names[N_OPTIONS];
                char full[N_OPTIONS][48], hint[200], word[64];
                snprintf(word, sizeof word, "%.60s", opt);
                char *eq = strchr(word, '=');
                if (eq)
                    *eq = '\0';
                for (size_t i = 0; i < nl; i++) {
                    snprintf(full[i], sizeof full[i], "--%s", longopts[i].name);
                    names[i] = full[i];
                }
                wc_did_you_mean(word, names, nl, hint, sizeof hint);
                status = wc_error(WC_EINPUT, "unknown option '%s'%s", opt, hint);
            }
        } else {
            char name[48];
            snprintf(name, sizeof name, "--%s", longopts[li].name);
            status = takes[li](cli, &ctx, c, name, optarg);
        }
    }
    if (status)
        return status;
    if (cli->have_df && cli->have_points)
        return wc_error(WC_EINPUT, "--df and --points cannot both be given");
    if (cli->third_octave && (cli->have_df || cli->have_points))
        return wc_error(WC_EINPUT,
                        "--third-octave cannot be combined with --df or "
                        "--points");
    if (cli->logspace && !cli->have_points)
        return wc_error(WC_EINPUT, "--log needs --points");
    if (!!cli->lhs + !!cli->random + !!cli->sobol + !!cli->morris > 1)
        return wc_error(WC_EINPUT, "give one design at most: --lhs, --random, --sobol or "
                        "--morris");
    if (cli->map_points_given && !cli->chi2_map)
        return wc_error(WC_EINPUT, "--map-points needs --chi2-map");
    if (cli->boot_given && (accept & WC_OPT_FIT) && !(cli->ci && cli->ci->kind == WC_CI_BOOTSTRAP))
        return wc_error(WC_EINPUT, "--boot needs --ci bootstrap");
    if (cli->wheelbase > 0 && !(cli->speed > 0))
        return wc_error(WC_EINPUT, "--wheelbase needs --speed V (m/s)");
    return WC_OK;
}

void wc_cli_free(wc_cli_t *cli)
{
    free(cli->sets);
    free(cli->pos);
    free(cli->params);
    free(cli->bounds);
    free(cli->vary);
    free(cli->quantity);
    free(cli->constraints);
    free(cli->axes);
    cli->sets = cli->pos = cli->params = cli->bounds = cli->vary = cli->quantity = NULL;
    cli->constraints = cli->axes = NULL;
}
