/* data.c: measured transmissibility and input PSD files (see data.h), as
 * two formats of the table reader (table.h). */
#include "data.h"

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "file.h"
#include "grid.h"
#include "recording.h"
#include "table.h"

static const char *const data_keys[] = {"observable", "source", "kind", "set", "warning", NULL};
static const char *const psd_keys[] = {"source", "quantity", "units", "channel", "at", NULL};
static const char *const quantity_key[] = {"quantity", NULL};
static const char *const data_only_keys[] = {"observable", "kind", NULL};
enum { K_OBSERVABLE, K_SOURCE, K_KIND, K_SET, K_WARNING }; /* data_keys */
enum { P_SOURCE, P_QUANTITY, P_UNITS, P_CHANNEL, P_AT };   /* psd_keys */

/* WebPlotDigitizer's export with column headers names them x and y; the
   common spellings of the frequency and the magnitude are accepted too */
static const wc_table_column_t data_cols[] = {
    {"freq_hz", "x|frequency_hz|f_hz|freq|frequency", "frequency", " Hz", WC_TABLE_POSITIVE,
     WC_GRID_FMIN, WC_GRID_FMAX},
    {"transmissibility", "y|T|mag|magnitude", "transmissibility", "", WC_TABLE_NONNEG, 0, 0},
    {"sd", NULL, "sd", "", WC_TABLE_POSITIVE, 0, 0},
    /* as wcfit estimate writes them */
    {"phase_deg", NULL, "phase", " deg", WC_TABLE_FINITE, 0, 0},
    {"phase_sd_deg", NULL, "phase sd", " deg", WC_TABLE_POSITIVE, 0, 0},
    {"coherence", NULL, "coherence", "", WC_TABLE_NONNEG, 0, 1},
};
static const wc_table_column_t psd_cols[] = {
    {"freq_hz", NULL, "frequency", " Hz", WC_TABLE_POSITIVE, WC_GRID_FMIN, WC_GRID_FMAX},
    {"psd", NULL, "psd", "", WC_TABLE_NONNEG, 0, 0},
};

static const wc_table_spec_t data_spec = {
    data_cols, 6, 2, data_keys, quantity_key,
    "for PSD files, not transmissibility data",
    WC_TABLE_DISTINCT, "frequencies", 1, "a data file"};
static const wc_table_spec_t psd_spec = {
    psd_cols, 2, 2, psd_keys, data_only_keys,
    "for transmissibility data, not a PSD",
    WC_TABLE_INCREASING, "PSD frequencies", 2, "a PSD"};

/* Takes t's metadata value k (NULL if absent) over into *dst. */
static void take(wc_table_t *t, size_t k, char **dst)
{
    *dst = t->meta[k];
    t->meta[k] = NULL;
}

/* data from the table t (emptied: its arrays are taken over). */
static int from_table(wc_table_t *t, wc_data_format_t fmt, wc_data_t *d)
{
    d->n = t->n;
    d->freq_hz = wc_malloc_n(t->n, 1, sizeof *d->freq_hz);
    d->value = wc_malloc_n(t->n, 1, sizeof *d->value);
    double **opt[4] = {&d->sd, &d->phase_deg, &d->phase_sd_deg, &d->coherence};
    for (size_t j = 2; j < t->ncol; j++)
        if (t->has[j] && !(*opt[j - 2] = wc_malloc_n(t->n, 1, sizeof(double))))
            return wc_error(WC_EFAIL, "out of memory");
    if (!d->freq_hz || !d->value)
        return wc_error(WC_EFAIL, "out of memory");
    for (size_t i = 0; i < t->n; i++) {
        d->freq_hz[i] = wc_table_get(t, i, 0);
        d->value[i] = wc_table_get(t, i, 1);
        for (size_t j = 2; j < t->ncol; j++)
            if (t->has[j])
                (*opt[j - 2])[i] = wc_table_get(t, i, j);
    }
    d->line = t->line;
    t->line = NULL;
    if (fmt == WC_DATA_PSD) {
        const char *q = t->meta[P_QUANTITY], *u = t->meta[P_UNITS];
        take(t, P_SOURCE, &d->source);
        take(t, P_CHANNEL, &d->channel);
        take(t, P_AT, &d->at);
        int uq = -1;
        double scale = 1;
        if (u) { /* "(U)^2/Hz" or "U^2/Hz", U a unit of recording.h's */
            char unit[64];
            size_t n = strlen(u);
            const char *end = n > 5 ? u + n - 5 : NULL;
            wc_rec_quantity_t rq;
            const char *si;
            if (!end || strcmp(end, "^2/Hz") != 0 || n - 5 >= sizeof unit)
                return wc_error_at(WC_EINPUT, &t->meta_pos[P_UNITS], "units '%.64s': expected "
                                   "U^2/Hz, e.g. (m/s^2)^2/Hz, g^2/Hz or m^2/Hz", u);
            memcpy(unit, u, n - 5);
            unit[n - 5] = '\0';
            size_t ul = strlen(unit);
            if (ul >= 2 && unit[0] == '(' && unit[ul - 1] == ')') {
                memmove(unit, unit + 1, ul - 2);
                unit[ul - 2] = '\0';
            }
            if (wc_units_lookup(unit, &rq, &scale, &si)) {
                char msg[400];
                snprintf(msg, sizeof msg, "%s", wc_error_message());
                return wc_error_at(WC_EINPUT, &t->meta_pos[P_UNITS], "%s", msg);
            }
            uq = rq == WC_REC_DISPLACEMENT;
        }
        if (!q && uq < 0) {
            wc_pos_t p = {d->file, 0, 0};
            return wc_error_at(WC_EINPUT, &p,
                               "a PSD file must say what it is: '# quantity: "
                               "acceleration' ((m/s^2)^2/Hz) or '# quantity: "
                               "displacement' (m^2/Hz), or its units ('# units: g^2/Hz')");
        }
        if (q && strcmp(q, "displacement") == 0)
            d->displacement = 1;
        else if (q && strcmp(q, "acceleration") != 0)
            return wc_error_at(WC_EINPUT, &t->meta_pos[P_QUANTITY],
                               "unknown quantity '%.64s' (expected acceleration or "
                               "displacement)", q);
        if (uq >= 0 && q && uq != d->displacement)
            return wc_error_at(WC_EINPUT, &t->meta_pos[P_UNITS], "units '%.64s' are not of "
                               "the quantity %s", u, q);
        if (uq >= 0)
            d->displacement = uq;
        for (size_t i = 0; i < d->n; i++) /* to SI */
            d->value[i] *= scale * scale;
        return WC_OK;
    }
    const char *kind = t->meta[K_KIND];
    if (kind && strcmp(kind, "peak") == 0)
        d->kind = WC_DATA_PEAK;
    else if (kind && strcmp(kind, "curve") != 0)
        return wc_error_at(WC_EINPUT, &t->meta_pos[K_KIND],
                           "unknown kind '%.64s' (expected curve or peak)", kind);
    take(t, K_OBSERVABLE, &d->observable);
    d->observable_pos = t->meta_pos[K_OBSERVABLE];
    d->observable_pos.file = d->file;
    take(t, K_SOURCE, &d->source);
    take(t, K_SET, &d->context);
    take(t, K_WARNING, &d->warning);
    d->context_pos = t->meta_pos[K_SET];
    d->context_pos.file = d->file;
    return WC_OK;
}

int wc_data_parse(const char *name, const char *text, size_t len,
                  wc_data_t **out)
{
    return wc_data_parse_as(name, text, len, WC_DATA_TRANSMISSIBILITY, out);
}

/* The header's names of columns "F,T[,SD,...]" into names[] (pointing into
   buf); messages start with "columns:". */
static int column_names(const char *columns, const wc_table_spec_t *sp, char *buf,
                        size_t size, const char **names)
{
    size_t n = 0;
    if (strlen(columns) >= size)
        return wc_error(WC_EINPUT, "columns: longer than %zu characters", size - 1);
    strcpy(buf, columns);
    for (char *p = buf, *q; p; p = q) {
        if ((q = strchr(p, ',')))
            *q++ = '\0';
        if (n == sp->ncol)
            return wc_error(WC_EINPUT, "columns: at most %zu names (the header's names of "
                            "%s, %s, ...)", sp->ncol, sp->col[0].name, sp->col[1].name);
        if (!*p)
            return wc_error(WC_EINPUT, "columns: an empty name (expected the header's names "
                            "of %s,%s[,...])", sp->col[0].name, sp->col[1].name);
        for (size_t j = 0; j < n; j++)
            if (strcmp(names[j], p) == 0)
                return wc_error(WC_EINPUT, "columns: '%.64s' named twice", p);
        names[n++] = p;
    }
    if (n < sp->nrequired)
        return wc_error(WC_EINPUT, "columns: name the header's %s and %s columns at least "
                        "(F,T[,SD])", sp->col[0].label, sp->col[1].label);
    return WC_OK;
}

int wc_data_parse_as(const char *name, const char *text, size_t len,
                     wc_data_format_t fmt, wc_data_t **out)
{
    return wc_data_parse_columns(name, text, len, fmt, NULL, out);
}

int wc_data_parse_columns(const char *name, const char *text, size_t len,
                          wc_data_format_t fmt, const char *columns, wc_data_t **out)
{
    wc_table_t t;
    wc_data_t *d = NULL;
    *out = NULL;
    const wc_table_spec_t *sp = fmt == WC_DATA_PSD ? &psd_spec : &data_spec;
    const char *names[WC_TABLE_MAX_COLS] = {NULL};
    char buf[512];
    memset(&t, 0, sizeof t);
    int status = columns ? column_names(columns, sp, buf, sizeof buf, names) : WC_OK;
    if (!status)
        status = wc_table_parse_named(name, text, len, sp, columns ? names : NULL, &t);
    if (!status && !(d = calloc(1, sizeof *d)))
        status = wc_error(WC_EFAIL, "out of memory");
    if (!status) {
        d->file = t.file; /* positions point here */
        t.file = NULL;
        status = from_table(&t, fmt, d);
    }
    wc_table_clear(&t);
    if (status) {
        wc_data_free(d);
        return status;
    }
    *out = d;
    return WC_OK;
}

int wc_data_load(const char *path, wc_data_t **out)
{
    return wc_data_load_as(path, WC_DATA_TRANSMISSIBILITY, out);
}

int wc_data_load_as(const char *path, wc_data_format_t fmt, wc_data_t **out)
{
    return wc_data_load_columns(path, fmt, NULL, out);
}

int wc_data_load_columns(const char *path, wc_data_format_t fmt, const char *columns,
                         wc_data_t **out)
{
    char *buf;
    size_t n;
    int status = wc_file_read(path, WC_TABLE_MAX_BYTES, &buf, &n);
    *out = NULL;
    if (status)
        return status;
    status = wc_data_parse_columns(path, buf, n, fmt, columns, out);
    free(buf);
    return status;
}

int wc_data_new(const char *name, const double *freq_hz, const double *value, const double *sd,
                size_t n, wc_data_t **out)
{
    /* as the text of a file, so that one reader checks every row: %.17g
       reads back as the same double */
    size_t cap = 80 * n + 1, len = 0;
    char *text = n <= WC_DATA_MAX_ROWS ? malloc(cap) : NULL;
    *out = NULL;
    if (n > WC_DATA_MAX_ROWS)
        return wc_error(WC_EINPUT, "%s: more than %d rows", name, WC_DATA_MAX_ROWS);
    if (!text)
        return wc_error(WC_EFAIL, "out of memory");
    for (size_t i = 0; i < n; i++) {
        int w = sd ? snprintf(text + len, cap - len, "%.17g,%.17g,%.17g\n", freq_hz[i], value[i],
                              sd[i])
                   : snprintf(text + len, cap - len, "%.17g,%.17g\n", freq_hz[i], value[i]);
        len += (size_t) w;
    }
    text[len] = '\0';
    int status = wc_data_parse(name, text, len, out);
    free(text);
    return status;
}

void wc_data_free(wc_data_t *data)
{
    if (!data)
        return;
    free(data->freq_hz);
    free(data->value);
    free(data->sd);
    free(data->phase_deg);
    free(data->phase_sd_deg);
    free(data->coherence);
    free(data->line);
    free(data->observable);
    free(data->source);
    free(data->context);
    free(data->channel);
    free(data->at);
    free(data->warning);
    free(data->file);
    free(data);
}
