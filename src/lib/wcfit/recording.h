/* recording.h: measured time series (accelerations on a rig or a road), from
 * CSV or from sound files (WAV, FLAC, ...: wc_recording_open).
 *
 * A CSV recording: '#' comment lines, of which "# sample_rate_hz: R",
 * "# units: U" (default m/s^2) and "# source: ..." carry metadata; a header
 * naming the columns; then one row per sample, fields separated by ',' ';'
 * or tab.  Either a time_s column (uniform: each time within
 * WC_REC_JITTER of the sample interval from t0 + i dt) or the
 * sample_rate_hz line gives the rate; the other columns are channels.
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

typedef struct {
    char *file;            /* name as given, owned */
    char sha256[65];       /* of the file's bytes ("" unless WC_REC_SHA256) */
    size_t n;              /* samples per channel */
    size_t nch;            /* channels */
    char **name;           /* nch channel names, owned */
    double *x;             /* nch x n samples, channel-major: x[c * n + i] */
    double rate_hz;        /* samples per second */
    char *units;           /* "m/s^2" unless the file says */
    char *source;          /* "# source:" value, or NULL */
    size_t *clipped;       /* nch: samples in clipped runs (0: none) */
} wc_recording_t;

#define WC_REC_SHA256 1 /* flags: compute the file's sha256 (0.4 s per 100 MB) */

/* Reads the CSV recording path into a new *out; flags: WC_REC_SHA256 or 0.
 * Returns WC_OK, WC_EINPUT or WC_EFAIL (no memory); on failure *out is
 * NULL. */
int wc_recording_load(const char *path, unsigned flags, wc_recording_t **out);

/* As wc_recording_load from text[len], called name in messages. */
int wc_recording_parse(const char *name, const char *text, size_t len, unsigned flags,
                       wc_recording_t **out);

/* How a sound file is read (wc_recording_open): names[nnames] for its
 * channels (nnames 0: "1", "2", ...), full_scale the value of a full-scale
 * integer sample (0 or 1: fractions of full scale; floating-point samples
 * are read as written, and a full scale for them is refused), units (NULL:
 * "m/s^2"). */
typedef struct {
    const char *const *names;
    size_t nnames;
    double full_scale;
    const char *units;
} wc_sound_opts_t;

/* Reads path, a sound file (WAV, RF64, FLAC, AIFF, Ogg, CAF: whatever
 * libsndfile reads, told by its first bytes) or else a CSV recording
 * (wc_recording_load; opts then may not name channels or a full scale),
 * into a new *out.  opts may be NULL.  A sound file's errors are "FILE:
 * message"; NaN or infinite samples, fewer than WC_REC_MIN_SAMPLES frames
 * and more than WC_REC_MAX_CHANNELS channels are errors; clipping is
 * counted as for CSV.  Returns WC_OK, WC_EINPUT or WC_EFAIL; on failure
 * *out is NULL. */
int wc_recording_open(const char *path, const wc_sound_opts_t *opts, unsigned flags,
                      wc_recording_t **out);

/* A recording from arrays: nch channels named names[nch] (distinct), n
 * samples each in x[nch x n] (channel-major: x[c * n + i]; copied), at
 * rate_hz, in units (NULL: m/s^2), called name (NULL: "<arrays>") in
 * messages; no sha256.  Clipping is counted as for a file.  Returns WC_OK,
 * WC_EINPUT (a bad rate, too few samples or too many channels, a name
 * missing or repeated, a sample not finite) or WC_EFAIL; on failure *out
 * is NULL. */
int wc_recording_new(const char *name, double rate_hz, const char *units, size_t nch,
                     const char *const *names, size_t n, const double *x,
                     wc_recording_t **out);

/* The index of channel name, or WC_REC_NONE. */
size_t wc_recording_channel(const wc_recording_t *r, const char *name);

/* Frees; NULL is a no-op. */
void wc_recording_free(wc_recording_t *r);

#ifdef __cplusplus
}
#endif

#endif
