/* cli_take.c: the options of recordings (estimate, evaluate, respond) and
 * of ride inputs, taken into wc_cli_t (cli.c's groups; cli_internal.h). */
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "cli_internal.h"
#include "csv.h"
#include "error.h"
#include "recording.h"

int wc_cli_take_estimate(wc_cli_t *cli, const ctx_t *ctx, int c, const char *name,
                         const char *arg)
{
    (void) ctx;
    int status = WC_OK;
    switch (c) {
    case O_RESPONSE:
        cli->response = arg;
        break;
    case O_SEGMENT:
        status = wc_cli_positive_arg(name, arg, 0, &cli->segment);
        break;
    case O_RESOLUTION:
        status = wc_cli_positive_arg(name, arg, 0, &cli->resolution);
        break;
    case O_OVERLAP:
        status = wc_cli_number_arg(name, arg, &cli->overlap);
        if (!status && !(cli->overlap >= 0 && cli->overlap < 1))
            status = wc_error(WC_EINPUT, "%s must be within [0, 1), got %s", name,
                              WC_G(cli->overlap));
        cli->have_overlap = 1;
        break;
    case O_WINDOW:
        cli->window = arg;
        break;
    case O_DETREND:
        cli->detrend = arg;
        break;
    case O_ESTIMATOR:
        cli->estimator = arg;
        break;
    case O_CHANNEL:
        cli->channel = arg;
        break;
    case O_AXIS: {
        char **a = realloc(cli->axes, (cli->naxes + 1) * sizeof *a);
        if (!a)
            return wc_error(WC_EFAIL, "out of memory");
        cli->axes = a;
        cli->axes[cli->naxes++] = (char *) arg;
        break;
    }
    case O_PURPOSE:
        if (strcmp(arg, "health") != 0 && strcmp(arg, "comfort") != 0)
            return wc_error(WC_EINPUT, "%s: unknown purpose '%.64s' (expected health or "
                            "comfort)", name, arg);
        cli->purpose = arg;
        break;
    case O_SHOCKS:
        cli->shocks = 1;
        break;
    case O_SEX:
        if (strcmp(arg, "male") && strcmp(arg, "female"))
            status = wc_error(WC_EINPUT, "%s: expected male or female, got '%.32s'", name, arg);
        cli->sex = arg;
        break;
    case O_START_AGE:
        status = wc_cli_positive_arg(name, arg, 0, &cli->start_age);
        if (!status && cli->start_age > 100)
            status = wc_error(WC_EINPUT, "%s: %s years is beyond Annex C's ages", name,
                              WC_G(cli->start_age));
        break;
    case O_YEARS:
        status = wc_cli_count_arg(name, arg, 1, &cli->years);
        if (!status && cli->years > 80)
            status = wc_error(WC_EINPUT, "%s: at most 80 years, got %zu", name, cli->years);
        break;
    case O_DAYS_PER_YEAR:
        status = wc_cli_positive_arg(name, arg, 0, &cli->days_per_year);
        if (!status && cli->days_per_year > 366)
            status = wc_error(WC_EINPUT, "%s: a year has 366 days at most, got %s", name,
                              WC_G(cli->days_per_year));
        break;
    case O_CONDITION_HOURS:
        cli->condition_hours = arg;
        break;
    case O_DAILY_HOURS:
        status = wc_cli_positive_arg(name, arg, 0, &cli->daily_hours);
        if (!status && cli->daily_hours > 24)
            status = wc_error(WC_EINPUT, "%s: a day has 24 hours, got %s", name,
                              WC_G(cli->daily_hours));
        break;
    case O_SEAT_CH:
        cli->seat_ch = arg;
        break;
    case O_FLOOR_CH:
        cli->floor_ch = arg;
        break;
    case O_AT:
        cli->at = arg;
        break;
    case O_ACCELERATION:
        cli->acceleration = 1;
        break;
    case O_PERIODIC:
        cli->periodic = 1;
        break;
    case O_ALL_BINS:
        cli->all_bins = 1;
        break;
    case O_CHANNELS:
        cli->channels = arg;
        break;
    case O_FULL_SCALE:
        status = wc_cli_positive_arg(name, arg, 0, &cli->full_scale);
        break;
    case O_UNITS: {
        wc_rec_quantity_t q;
        double sc;
        const char *si;
        if ((status = wc_units_lookup(arg, &q, &sc, &si)))
            status = wc_error_prefix(status, name);
        cli->units = arg;
        break;
    }
    case O_RATE:
        status = wc_cli_positive_arg(name, arg, 0, &cli->rate);
        if (!status && cli->rate > 1e9)
            status = wc_error(WC_EINPUT, "%s: %s Hz is beyond 1e9 Hz", name, WC_G(cli->rate));
        break;
    case O_SKIP:
        status = wc_cli_count_arg(name, arg, 0, &cli->skip);
        cli->have_skip = 1;
        break;
    default: /* O_MIN_COHERENCE */
        status = wc_cli_number_arg(name, arg, &cli->min_coherence);
        if (!status && !(cli->min_coherence >= 0 && cli->min_coherence < 1))
            status = wc_error(WC_EINPUT, "%s must be within [0, 1), got %s", name,
                              WC_G(cli->min_coherence));
    }
    return status;
}

int wc_cli_take_ride(wc_cli_t *cli, const ctx_t *ctx, int c, const char *name,
                     const char *arg)
{
    (void) ctx;
    switch (c) {
    case O_FREQ:
        cli->freq_list = arg;
        return WC_OK;
    case O_ROAD:
        cli->road = arg[0];
        if (strlen(arg) != 1 || !strchr("ABCDEFGHabcdefgh", arg[0]))
            return wc_error(WC_EINPUT, "--road: expected an ISO 8608 class A to H, got "
                            "'%.64s'", arg);
        return WC_OK;
    case O_SPEED:
        return wc_cli_positive_arg(name, arg, 0, &cli->speed);
    case O_WHEELBASE:
        return wc_cli_positive_arg(name, arg, 1, &cli->wheelbase);
    case O_DURATION:
        return wc_cli_positive_arg(name, arg, 0, &cli->duration);
    case O_DT:
        return wc_cli_positive_arg(name, arg, 0, &cli->dt);
    case O_PSD:
        cli->psd = arg;
        return WC_OK;
    case O_WEIGHTING:
        cli->weighting = arg;
        return WC_OK;
    case O_INPUT:
        cli->input = arg;
        return WC_OK;
    case O_SURFACE:
        cli->surface = arg;
        return WC_OK;
    case O_START:
        cli->have_start = 1;
        return wc_cli_number_arg(name, arg, &cli->start);
    case O_EVENTS:
        cli->events = arg;
        return WC_OK;
    default: /* O_SUMMARY */
        cli->summary = 1;
        return WC_OK;
    }
}

