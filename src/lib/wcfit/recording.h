/* recording.h: measured time series (accelerations on a rig or a road,
 * displacement profiles), from CSV or from sound files (WAV, FLAC, ...:
 * wc_recording_open), in SI units.
 *
 * A CSV recording, as a DAQ writes it: an optional UTF-8 byte-order mark;
 * '#' comment lines, of which "# sample_rate_hz: R", "# units: U" and
 * "# source: ..." carry metadata; optionally a preamble (lines of metadata
 * before the header, found as the lines before the line that precedes the
 * first row of numbers, or skipped by number: opts->skip; a "Sample rate,
 * 1000" or "Sampling frequency: 1 kHz" line in it gives the rate); a
 * header naming the columns, optionally with units ("Seat Z (m/s^2)",
 * "seat [g]") or followed by a row of units; then one row per sample,
 * fields separated by ',' ';' or tab, optionally in double quotes (RFC
 * 4180).  A time column ("time_s", "time", "Time (s)", "t", "time [ms]",
 * ...: uniform, each time within WC_REC_JITTER of the sample interval from
 * t0 + i dt, or within half its last printed digit when the rate is given),
 * the sample_rate_hz line, a preamble's rate or opts->rate_hz gives the
 * rate (all that are given must agree); the other columns are channels.
 * Every channel's values are converted to SI on reading (wc_units_lookup:
 * g, mg, mm/s^2, ft/s^2, in/s^2 to m/s^2; mm, cm, in, ft to m): a
 * channel's units are its header's, else the units line's, else
 * opts->units, else m/s^2; where two of these are given they must agree,
 * and units the reader does not know are refused.
 * Every error is "FILE:LINE:COL: message"; NaN, infinities, a short file
 * and a non-uniform time column are errors; a run of WC_REC_CLIP_RUN
 * samples at a channel's extreme value is counted as clipping (a warning
 * for the caller to give).
 *
 * Threads: a recording is read only after loading; loading uses the file
 * table of file.h (locked). */
#ifndef WC_RECORDING_H
#define WC_RECORDING_H

#include <stddef.h>

#include "error.h"

#ifdef __cplusplus
extern "C" {
#endif

#define WC_REC_MAX_CHANNELS 64
#define WC_REC_MIN_SAMPLES 16          /* fewer: "a short file" */
#define WC_REC_MAX_BYTES (1ULL << 33)  /* largest file read (8 GiB) */
#define WC_REC_JITTER 1e-3             /* of the sample interval */
#define WC_REC_CLIP_RUN 8              /* equal extreme samples: clipping */
#define WC_REC_NONE ((size_t) -1)      /* no such channel */

/* What a channel measures. */
typedef enum {
    WC_REC_ACCELERATION = 0, /* m/s^2 */
    WC_REC_DISPLACEMENT = 1  /* m */
} wc_rec_quantity_t;

/* Units u (as a file writes them: "m/s^2", "m/s2", "m/s²", "g", "mm/s^2",
 * "ft/s^2", "mm", "in", ...; case and blanks as written, "G" for g) into
 * their quantity, the factor to SI (*scale) and the SI units' name
 * (*si: "m/s^2" or "m", static).  Returns WC_OK or WC_EINPUT (units not
 * known: the message lists those that are). */
int wc_units_lookup(const char *u, wc_rec_quantity_t *q, double *scale, const char **si);

typedef struct {
    char *file;            /* name as given, owned */
    char sha256[65];       /* of the file's bytes ("" unless WC_REC_SHA256) */
    size_t n;              /* samples per channel */
    size_t nch;            /* channels */
    char **name;           /* nch channel names, owned */
    double *x;             /* nch x n samples, channel-major: x[c * n + i] */
    double rate_hz;        /* samples per second */
    char *units;           /* the channels' SI units, "m/s^2" or "m", when
                              they share them; else "mixed" */
    char *source;          /* "# source:" value, or NULL */
    size_t *clipped;       /* nch: samples in clipped runs (0: none) */
    wc_rec_quantity_t *quantity; /* nch: what each channel measures */
    char **given_units;    /* nch: its units as the file gave them, owned */
    double *scale;         /* nch: the factor that took them to SI (1: SI) */
    size_t preamble;       /* lines of preamble skipped before the header */
    unsigned long header_line; /* 1-based line of the header (0: none) */
} wc_recording_t;

#define WC_REC_SHA256 1 /* flags: compute the file's sha256 (0.4 s per 100 MB) */

/* How a recording is read (every member may be 0 or NULL: the default).
 * Sound files: names[nnames] for its channels (nnames 0: "1", "2", ...),
 * full_scale the value of a full-scale integer sample (0 or 1: fractions of
 * full scale; floating-point samples are read as written, and a full scale
 * for them is refused).  Every recording: units, those of a file that says
 * none (NULL: m/s^2; a file's own must agree).  CSV: rate_hz, the rate of a
 * file with no time column or one printed too coarsely for its rate (0:
 * the file's); skip, the number of lines before the header (0 with
 * have_skip 0: the preamble is found). */
typedef struct {
    const char *const *names;
    size_t nnames;
    double full_scale;
    const char *units;
    double rate_hz;
    size_t skip;
    int have_skip;
} wc_rec_opts_t;

/* Reads the CSV recording path into a new *out; opts may be NULL (names
 * and a full scale are refused: they are for sound files); flags:
 * WC_REC_SHA256 or 0.  Returns WC_OK, WC_EINPUT or WC_EFAIL (no memory);
 * on failure *out is NULL. */
int wc_recording_load(const char *path, const wc_rec_opts_t *opts, unsigned flags,
                      wc_recording_t **out);

/* As wc_recording_load from text[len], called name in messages. */
int wc_recording_parse(const char *name, const char *text, size_t len,
                       const wc_rec_opts_t *opts, unsigned flags, wc_recording_t **out);

/* Reads path, a sound file (WAV, RF64, FLAC, AIFF, Ogg, CAF: whatever
 * libsndfile reads, told by its first bytes) or else a CSV recording
 * (wc_recording_load), into a new *out.  opts may be NULL; a sound file
 * takes no rate_hz or skip.  A sound file's errors are "FILE:
 * message"; NaN or infinite samples, fewer than WC_REC_MIN_SAMPLES frames
 * and more than WC_REC_MAX_CHANNELS channels are errors; clipping is
 * counted as for CSV.  Returns WC_OK, WC_EINPUT or WC_EFAIL; on failure
 * *out is NULL. */
int wc_recording_open(const char *path, const wc_rec_opts_t *opts, unsigned flags,
                      wc_recording_t **out);

/* A recording from arrays: nch channels named names[nch] (distinct), n
 * samples each in x[nch x n] (channel-major: x[c * n + i]; copied, and
 * converted to SI), at rate_hz, in units (NULL: m/s^2; refused when not
 * known), called name (NULL: "<arrays>") in messages; no sha256.  Clipping is counted as for a file.  Returns WC_OK,
 * WC_EINPUT (a bad rate, too few samples or too many channels, a name
 * missing or repeated, a sample not finite) or WC_EFAIL; on failure *out
 * is NULL. */
int wc_recording_new(const char *name, double rate_hz, const char *units, size_t nch,
                     const char *const *names, size_t n, const double *x,
                     wc_recording_t **out);

/* The index of channel name, or WC_REC_NONE. */
size_t wc_recording_channel(const wc_recording_t *r, const char *name);

/* Channel c's SI units: "m/s^2" or "m". */
const char *wc_recording_units(const wc_recording_t *r, size_t c);

/* Refuses (WC_EINPUT, "FILE: channel CH is constant (...)") a channel c
 * whose samples are all equal: a dead sensor or a channel not connected,
 * whose spectra and weighted values mean nothing. */
int wc_recording_check_live(const wc_recording_t *r, size_t c);

/* The names of r's channels, "a, b, c", into buf[size] (cut with "..."). */
const char *wc_recording_channel_list(const wc_recording_t *r, char *buf, size_t size);

/* Frees; NULL is a no-op. */
void wc_recording_free(wc_recording_t *r);

#ifdef __cplusplus
}
#endif

#endif
