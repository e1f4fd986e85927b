/* cli.c: one getopt_long parser for every command; each command states the
 * option groups it accepts, so an option means the same everywhere. */
#include "cli.h"

#include <errno.h>
#include <getopt.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"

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
    O_PEAK,
    O_HELP
};

static const struct {
    struct option opt;
    unsigned group;
} options[] = {
    {{"set", required_argument, NULL, O_SET}, WC_OPT_SET},
    {{"format", required_argument, NULL, O_FORMAT}, WC_OPT_FORMAT},
    {{"output", required_argument, NULL, 'o'}, WC_OPT_OUTPUT},
    {{"fmin", required_argument, NULL, O_FMIN}, WC_OPT_RANGE},
    {{"fmax", required_argument, NULL, O_FMAX}, WC_OPT_RANGE},
    {{"df", required_argument, NULL, O_DF}, WC_OPT_RANGE},
    {{"points", required_argument, NULL, O_POINTS}, WC_OPT_POINTS},
    {{"log", no_argument, NULL, O_LOG}, WC_OPT_POINTS},
    {{"third-octave", no_argument, NULL, O_THIRD}, WC_OPT_POINTS},
    {{"method", required_argument, NULL, O_METHOD}, WC_OPT_METHOD},
    {{"damped", no_argument, NULL, O_DAMPED}, WC_OPT_DAMPED},
    {{"param", required_argument, NULL, O_PARAM}, WC_OPT_FIT},
    {{"bound", required_argument, NULL, O_BOUND}, WC_OPT_FIT},
    {{"observable", required_argument, NULL, O_OBSERVABLE},
     WC_OPT_FIT | WC_OPT_SWEEP | WC_OPT_RIDE},
    {{"write-model", required_argument, NULL, O_WRITE_MODEL}, WC_OPT_FIT},
    {{"no-screen", no_argument, NULL, O_NO_SCREEN}, WC_OPT_FIT},
    {{"max-iter", required_argument, NULL, O_MAX_ITER}, WC_OPT_FIT},
    {{"vary", required_argument, NULL, O_VARY}, WC_OPT_SWEEP},
    {{"peak", required_argument, NULL, O_PEAK}, WC_OPT_SWEEP},
    {{"lhs", required_argument, NULL, O_LHS}, WC_OPT_SWEEP},
    {{"random", required_argument, NULL, O_RANDOM}, WC_OPT_SWEEP},
    {{"seed", required_argument, NULL, O_SEED}, WC_OPT_SWEEP},
    {{"threads", required_argument, NULL, O_THREADS}, WC_OPT_SWEEP | WC_OPT_FIT},
    {{"shard", required_argument, NULL, O_SHARD}, WC_OPT_SWEEP},
    {{"quiet", no_argument, NULL, O_QUIET}, WC_OPT_SWEEP},
    {{"max-points", required_argument, NULL, O_MAX_POINTS}, WC_OPT_SWEEP},
    {{"resume", no_argument, NULL, O_RESUME}, WC_OPT_SWEEP},
    {{"fresh", no_argument, NULL, O_FRESH}, WC_OPT_SWEEP},
    {{"identity", no_argument, NULL, O_IDENTITY}, WC_OPT_SWEEP},
    {{"freq", required_argument, NULL, O_FREQ}, WC_OPT_RIDE},
    {{"road", required_argument, NULL, O_ROAD}, WC_OPT_RIDE},
    {{"speed", required_argument, NULL, O_SPEED}, WC_OPT_RIDE},
    {{"psd", required_argument, NULL, O_PSD}, WC_OPT_RIDE},
    {{"wheelbase", required_argument, NULL, O_WHEELBASE}, WC_OPT_RIDE},
    {{"duration", required_argument, NULL, O_DURATION}, WC_OPT_RIDE},
    {{"weighting", required_argument, NULL, O_WEIGHTING}, WC_OPT_RIDE},
    {{"input", required_argument, NULL, O_INPUT}, WC_OPT_RIDE},
    {{"dt", required_argument, NULL, O_DT}, WC_OPT_RIDE},
    {{"summary", no_argument, NULL, O_SUMMARY}, WC_OPT_RIDE},
    {{"help", no_argument, NULL, O_HELP}, 0},
};
#define N_OPTIONS (sizeof options / sizeof options[0])

static int number_arg(const char *opt, const char *arg, double *v)
{
    if (wc_parse_double(arg, v))
        return wc_error(WC_EINPUT, "%s: '%.64s' is not a finite number", opt,
                        arg);
    return WC_OK;
}

int wc_cli_parse(wc_cli_t *cli, int argc, char **argv, unsigned accept,
                 wc_format_t default_format)
{
    struct option longopts[N_OPTIONS + 1];
    size_t nl = 0;
    int c, status = WC_OK;
    memset(cli, 0, sizeof *cli);
    cli->format = default_format;
    cli->fmin = 0.5;
    cli->fmax = 15.0;
    cli->method = wc_frf_direct;
    cli->fit_method = &wc_fit_methods[0];
    cli->seed = 1;
    cli->shard_n = 1;
    for (size_t i = 0; i < N_OPTIONS; i++)
        if (options[i].group == 0 || (options[i].group & accept))
            longopts[nl++] = options[i].opt;
    memset(&longopts[nl], 0, sizeof longopts[nl]);
    cli->sets = calloc((size_t) argc + 1, sizeof *cli->sets);
    cli->pos = calloc((size_t) argc + 1, sizeof *cli->pos);
    cli->params = calloc((size_t) argc + 1, sizeof *cli->params);
    cli->bounds = calloc((size_t) argc + 1, sizeof *cli->bounds);
    cli->vary = calloc((size_t) argc + 1, sizeof *cli->vary);
    if (!cli->sets || !cli->pos || !cli->params || !cli->bounds || !cli->vary)
        return wc_error(WC_EFAIL, "out of memory");
    opterr = 0;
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
        switch (c) {
        case O_SET:
            cli->sets[cli->nsets++] = optarg;
            break;
        case O_FORMAT:
            if (wc_format_parse(optarg, &cli->format) ||
                (cli->format == WC_FORMAT_JSON && !(accept & WC_OPT_FIT)))
                status = wc_error(WC_EINPUT,
                                  "--format: unknown format '%.64s' (expected "
                                  "csv or table%s)",
                                  optarg, accept & WC_OPT_FIT ? " or json" : "");
            cli->format_given = 1;
            break;
        case 'o':
            cli->output = optarg;
            break;
        case O_FMIN:
            status = number_arg("--fmin", optarg, &cli->fmin);
            cli->have_fmin = 1;
            break;
        case O_FMAX:
            status = number_arg("--fmax", optarg, &cli->fmax);
            cli->have_fmax = 1;
            break;
        case O_DF:
            status = number_arg("--df", optarg, &cli->df);
            cli->have_df = 1;
            break;
        case O_POINTS:
        case O_MAX_ITER:
        case O_LHS:
        case O_RANDOM:
        case O_THREADS:
        case O_MAX_POINTS:
        case O_SEED: {
            char *end;
            errno = 0;
            long long v = strtoll(optarg, &end, 10);
            if (*optarg == '\0' || *end != '\0' || errno ||
                v < (c == O_SEED ? 0 : 1))
                status = wc_error(WC_EINPUT,
                                  "--%s: '%.64s' is not a %s integer",
                                  li >= 0 ? longopts[li].name : "?", optarg,
                                  c == O_SEED ? "non-negative" : "positive");
            else if (c == O_POINTS) {
                cli->points = (size_t) v;
                cli->have_points = 1;
            } else if (c == O_MAX_ITER) {
                cli->max_iter = (size_t) v;
            } else if (c == O_LHS) {
                cli->lhs = (size_t) v;
            } else if (c == O_RANDOM) {
                cli->random = (size_t) v;
            } else if (c == O_THREADS) {
                cli->threads = (size_t) v;
            } else if (c == O_MAX_POINTS) {
                cli->max_points = (size_t) v;
            } else {
                cli->seed = (unsigned long) v;
            }
            break;
        }
        case O_VARY:
            cli->vary[cli->nvary++] = optarg;
            break;
        case O_SHARD: {
            char *end = NULL, *slash;
            errno = 0;
            unsigned long i = strtoul(optarg, &slash, 10), nn = 0;
            if (slash != optarg && *slash == '/')
                nn = strtoul(slash + 1, &end, 10);
            if (slash == optarg || *slash != '/' || *end != '\0' || errno ||
                nn < 1 || i >= nn || optarg[0] == '-')
                status = wc_error(WC_EINPUT,
                                  "--shard: expected I/N with 0 <= I < N, got "
                                  "'%.64s'",
                                  optarg);
            cli->shard_i = i;
            cli->shard_n = nn;
            break;
        }
        case O_QUIET:
            cli->quiet = 1;
            break;
        case O_RESUME:
            cli->resume = 1;
            break;
        case O_FRESH:
            cli->fresh = 1;
            break;
        case O_IDENTITY:
            cli->identity = 1;
            break;
        case O_FREQ:
            cli->freq_list = optarg;
            break;
        case O_ROAD:
            if (strlen(optarg) != 1 || !strchr("ABCDEFGHabcdefgh", optarg[0]))
                status = wc_error(WC_EINPUT,
                                  "--road: expected an ISO 8608 class A to H, "
                                  "got '%.64s'",
                                  optarg);
            cli->road = optarg[0];
            break;
        case O_SPEED:
        case O_WHEELBASE:
        case O_DURATION:
        case O_DT: {
            double v;
            const char *nm = c == O_SPEED       ? "--speed"
                             : c == O_WHEELBASE ? "--wheelbase"
                             : c == O_DURATION  ? "--duration"
                                                : "--dt";
            if ((status = number_arg(nm, optarg, &v)))
                break;
            if (!(v > 0) && !(c == O_WHEELBASE && v == 0)) {
                status = wc_error(WC_EINPUT, "%s must be > 0, got %g", nm, v);
                break;
            }
            if (c == O_SPEED)
                cli->speed = v;
            else if (c == O_WHEELBASE)
                cli->wheelbase = v;
            else if (c == O_DURATION)
                cli->duration = v;
            else
                cli->dt = v;
            break;
        }
        case O_PSD:
            cli->psd = optarg;
            break;
        case O_WEIGHTING:
            cli->weighting = optarg;
            break;
        case O_INPUT:
            cli->input = optarg;
            break;
        case O_SUMMARY:
            cli->summary = 1;
            break;
        case O_PEAK:
            if (strcmp(optarg, "grid") == 0)
                cli->peak_grid = 1;
            else if (strcmp(optarg, "refined") == 0)
                cli->peak_grid = 0;
            else
                status = wc_error(WC_EINPUT,
                                  "--peak: unknown peak '%.64s' (expected "
                                  "refined or grid)",
                                  optarg);
            break;
        case O_LOG:
            cli->logspace = 1;
            break;
        case O_THIRD:
            cli->third_octave = 1;
            break;
        case O_METHOD:
            if (accept & WC_OPT_SWEEP) {
                if (strcmp(optarg, "direct") == 0)
                    cli->sweep_direct = 1;
                else if (strcmp(optarg, "fast") != 0)
                    status = wc_error(WC_EINPUT,
                                      "--method: unknown method '%.64s' "
                                      "(expected fast or direct)",
                                      optarg);
            } else if (accept & WC_OPT_FIT) {
                cli->fit_method = wc_fit_method_lookup(optarg);
                if (!cli->fit_method)
                    status = wc_error(WC_EINPUT,
                                      "--method: unknown method '%.64s' "
                                      "(expected lm, lmaccel or dogleg)",
                                      optarg);
            } else {
                cli->method = wc_frf_lookup(optarg);
                if (!cli->method)
                    status = wc_error(WC_EINPUT,
                                      "--method: unknown method '%.64s' "
                                      "(expected direct or modal)",
                                      optarg);
            }
            break;
        case O_PARAM:
            cli->params[cli->nparams++] = optarg;
            break;
        case O_BOUND:
            cli->bounds[cli->nbounds++] = optarg;
            break;
        case O_OBSERVABLE:
            cli->observable = optarg;
            break;
        case O_WRITE_MODEL:
            cli->write_model = optarg;
            break;
        case O_NO_SCREEN:
            cli->no_screen = 1;
            break;
        case O_DAMPED:
            cli->damped = 1;
            break;
        case O_HELP:
            cli->help = 1;
            break;
        case ':':
            status = wc_error(WC_EINPUT, "option '%s' needs a value", opt);
            break;
        default:
            if (optopt && optopt < 256)
                status = wc_error(WC_EINPUT, "unknown option '-%c'", optopt);
            else
                status = wc_error(WC_EINPUT, "unknown option '%s'", opt);
            break;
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
    if (cli->lhs && cli->random)
        return wc_error(WC_EINPUT, "--lhs and --random cannot both be given");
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
    cli->sets = cli->pos = cli->params = cli->bounds = cli->vary = NULL;
}

int wc_cli_model(const wc_cli_t *cli, wc_model_t **out)
{
    int status;
    *out = NULL;
    if (cli->npos < 1)
        return wc_error(WC_EINPUT, "missing MODEL file");
    if ((status = wc_model_load(cli->pos[0], out)))
        return status;
    if ((status = wc_model_assign_all(*out, cli->sets, cli->nsets))) {
        wc_model_free(*out);
        *out = NULL;
        /* "--set PATH=VALUE: ...": the engine's message starts with the
           assignment */
        char msg[1024];
        snprintf(msg, sizeof msg, "%s", wc_error_message());
        return wc_error(status, "--set %s", msg);
    }
    return WC_OK;
}

/* The options that define the frequency range as given ("--fmin 5
 * --fmax 1"), for the library's messages, which name the quantities. */
int wc_cli_range_prefix(const wc_cli_t *cli, int status)
{
    char buf[160];
    size_t n = 0;
    buf[0] = '\0';
    if (cli->have_fmin)
        n += (size_t) snprintf(buf + n, sizeof buf - n, "%s--fmin %g", n ? " " : "", cli->fmin);
    if (cli->have_fmax && n < sizeof buf)
        n += (size_t) snprintf(buf + n, sizeof buf - n, "%s--fmax %g", n ? " " : "", cli->fmax);
    if (cli->have_df && n < sizeof buf)
        n += (size_t) snprintf(buf + n, sizeof buf - n, "%s--df %g", n ? " " : "", cli->df);
    if (cli->have_points && n < sizeof buf)
        n += (size_t) snprintf(buf + n, sizeof buf - n, "%s--points %zu", n ? " " : "",
                               cli->points);
    return n ? wc_error_prefix(status, buf) : status;
}

int wc_cli_grid(const wc_cli_t *cli, wc_grid_t *grid, double default_df)
{
    int status;
    if (cli->third_octave)
        status = wc_grid_third_octave(grid, cli->fmin, cli->fmax);
    else if (cli->have_points)
        status = wc_grid_points(grid, cli->fmin, cli->fmax, cli->points, cli->logspace);
    else
        status = wc_grid_step(grid, cli->fmin, cli->fmax,
                              cli->have_df ? cli->df : default_df);
    return status == WC_EINPUT ? wc_cli_range_prefix(cli, status) : status;
}
