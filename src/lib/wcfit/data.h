/* data.h: measured transmissibility files.
 *
 * CSV rows "freq_hz,transmissibility[,sd[,phase_deg[,phase_sd_deg[,coherence]]]]"
 * (the last three as wcfit estimate writes them; ',' ';' or tab between fields),
 * an optional header naming those columns (then in any order, the optional
 * ones may be left out: sd, phase_deg, ... NULL when absent), and '#'
 * comment lines.  Comment
 * lines of the form "# key: value" carry metadata: observable (the model
 * observable the data measures), source (free text), kind ("curve", the
 * default, or "peak": one row giving a published resonance frequency and
 * peak magnitude), set ("PATH=VALUE, ...": the model values the measurement
 * was made with, e.g. its occupant's body mass; "wcfit fit" applies them).  WebPlotDigitizer's plain two-column export (no header)
 * is accepted as is.
 *
 * Threads: loading reads only its file; loaded data are only read
 * after: threads may share them. */
#ifndef WC_DATA_H
#define WC_DATA_H

#include <stddef.h>

#include "error.h"
#include "table.h"

#ifdef __cplusplus
extern "C" {
#endif

#define WC_DATA_MAX_LINE WC_TABLE_MAX_LINE   /* longest line, characters */
#define WC_DATA_MAX_ROWS WC_TABLE_MAX_ROWS   /* most data rows */
#define WC_DATA_MAX_BYTES WC_TABLE_MAX_BYTES /* largest file read */

typedef enum { WC_DATA_CURVE, WC_DATA_PEAK } wc_data_kind_t;

/* What a file holds: measured transmissibility (freq_hz,transmissibility
 * [,sd]; metadata observable, source, kind) or an input PSD (freq_hz,psd;
 * metadata source and the required quantity: acceleration, (m/s^2)^2/Hz,
 * or displacement, m^2/Hz; frequencies increasing, at least two).
 * Metadata of the other format is an error. */
typedef enum { WC_DATA_TRANSMISSIBILITY, WC_DATA_PSD } wc_data_format_t;

typedef struct {
    size_t n;               /* number of rows */
    double *freq_hz;        /* frequencies, Hz (> 0, distinct) */
    double *value;          /* measured |transmissibility| (>= 0) */
    double *sd;             /* standard deviations (> 0), NULL if no column */
    double *phase_deg;      /* measured phase, deg, or NULL (as wcfit
                               estimate writes it; fits use magnitudes) */
    double *phase_sd_deg;   /* its standard deviation, deg (> 0), or NULL */
    double *coherence;      /* ordinary coherence (0..1), or NULL */
    unsigned long *line;    /* 1-based line of each row */
    wc_data_kind_t kind;
    char *observable;       /* "# observable:" value, or NULL */
    wc_pos_t observable_pos; /* where it was given */
    char *context;          /* "# set: PATH=VALUE, ..." value: the model values
                               the measurement was made with, or NULL */
    wc_pos_t context_pos;   /* where it was given */
    char *source;           /* "# source:" value, or NULL */
    int displacement;       /* PSD: 1 for '# quantity: displacement' (or its
                               units: m^2/Hz, ...; the values are in SI) */
    char *channel;          /* PSD: "# channel:", the recording's channel it was
                               measured on, or NULL (the ground's, as a road's) */
    char *at;               /* PSD: "# at:", the model mass it stands for, or NULL */
    char *warning;          /* "# warning:" (e.g. an estimate's), or NULL */
    char *file;             /* file name, owned; positions point here */
} wc_data_t;

/* Reads path. Returns WC_OK, WC_EINPUT ("FILE:LINE:COL: message") or
 * WC_EFAIL (no memory); on failure *out is NULL. */
int wc_data_load(const char *path, wc_data_t **out);

/* As wc_data_load, from memory (name is used in messages). */
int wc_data_parse(const char *name, const char *text, size_t len,
                  wc_data_t **out);

/* As wc_data_load and wc_data_parse for a file of format fmt. */
int wc_data_load_as(const char *path, wc_data_format_t fmt, wc_data_t **out);
int wc_data_parse_as(const char *name, const char *text, size_t len,
                     wc_data_format_t fmt, wc_data_t **out);

/* As wc_data_load_as and wc_data_parse_as with the columns named:
 * columns "F,T[,SD[,PHASE[,PHASE_SD[,COHERENCE]]]]" (PSD files: "F,PSD")
 * are the header's names of the format's columns in its order (exact
 * names); the file must have a header, and its other columns are not
 * read.  columns NULL: as wc_data_load_as.  A message about columns
 * itself starts with "columns:". */
int wc_data_load_columns(const char *path, wc_data_format_t fmt, const char *columns,
                         wc_data_t **out);
int wc_data_parse_columns(const char *name, const char *text, size_t len,
                          wc_data_format_t fmt, const char *columns, wc_data_t **out);

/* Curve data from arrays: n rows of freq_hz (Hz), value (|T|) and, if sd
 * is not NULL, sd, checked as a file's rows are (they are read as the
 * file "name", row i at line i + 1: "NAME:LINE:COL: message").  Returns
 * WC_OK, WC_EINPUT or WC_EFAIL (no memory); on failure *out is NULL. */
int wc_data_new(const char *name, const double *freq_hz, const double *value, const double *sd,
                size_t n, wc_data_t **out);

/* Frees; NULL is a no-op. */
void wc_data_free(wc_data_t *data);

#ifdef __cplusplus
}
#endif

#endif
