/* recording.c: recordings of measured time series (see recording.h): CSV
 * read here, sound files (WAV, FLAC, ...) through libsndfile. */
#include "recording.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <dlfcn.h>
#include <pthread.h>
#include <sndfile.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "file.h"
#include "model.h"
#include "recording_internal.h"
#include "sha256.h"

void wc_recording_free(wc_recording_t *r)
{
    if (!r)
        return;
    for (size_t c = 0; r->name && c < r->nch; c++)
        free(r->name[c]);
    free(r->name);
    free(r->x);
    free(r->units);
    free(r->source);
    free(r->clipped);
    for (size_t c = 0; r->given_units && c < r->nch; c++)
        free(r->given_units[c]);
    free(r->given_units);
    free(r->quantity);
    free(r->scale);
    free(r->file);
    free(r);
}

size_t wc_recording_channel(const wc_recording_t *r, const char *name)
{
    for (size_t c = 0; c < r->nch; c++)
        if (strcmp(r->name[c], name) == 0)
            return c;
    return WC_REC_NONE;
}

const char *wc_recording_units(const wc_recording_t *r, size_t c)
{
    return r->quantity && r->quantity[c] == WC_REC_DISPLACEMENT ? "m" : "m/s^2";
}

const char *wci_rec_common_units(const wc_recording_t *r)
{
    for (size_t c = 1; c < r->nch; c++)
        if (strcmp(wc_recording_units(r, c), wc_recording_units(r, 0)) != 0)
            return "mixed";
    return wc_recording_units(r, 0);
}

int wc_recording_check_live(const wc_recording_t *r, size_t c)
{
    const double *x = r->x + c * r->n;
    for (size_t i = 1; i < r->n; i++)
        if (x[i] != x[0])
            return WC_OK;
    return wc_error(WC_EINPUT, "%s: channel %s is constant (%.6g %s in all %zu samples): a "
                    "dead or unconnected sensor, whose spectra and weighted values mean "
                    "nothing", r->file, r->name[c], x[0], wc_recording_units(r, c), r->n);
}

const char *wc_recording_channel_list(const wc_recording_t *r, char *buf, size_t size)
{
    size_t k = 0;
    buf[0] = '\0';
    for (size_t c = 0; c < r->nch && k + 8 < size; c++) {
        int w = snprintf(buf + k, size - k, "%s%s", c ? ", " : "", r->name[c]);
        if (w < 0 || (size_t) w >= size - k) {
            snprintf(buf + (size > 4 ? size - 4 : 0), size > 4 ? 4 : size, "...");
            return buf;
        }
        k += (size_t) w;
    }
    return buf;
}

/* A copy of s[0..len) without surrounding blanks (NULL: no memory). */
static char *trimmed(const char *s, size_t len)
{
    while (len && isspace((unsigned char) *s)) {
        s++;
        len--;
    }
    while (len && isspace((unsigned char) s[len - 1]))
        len--;
    char *t = malloc(len + 1);
    if (t) {
        memcpy(t, s, len);
        t[len] = '\0';
    }
    return t;
}

int wci_rec_units_agree(const char *a, const char *b, const wc_pos_t *bpos)
{
    wc_rec_quantity_t qb;
    double sb;
    const char *si;
    if (wc_units_lookup(b, &qb, &sb, &si)) {
        char msg[400];
        snprintf(msg, sizeof msg, "%s", wc_error_message());
        return wc_error_at(WC_EINPUT, bpos, "%s", msg);
    }
    if (a[0] && !wci_units_same(a, b)) /* a is known: it was checked as it came */
        return wc_error_at(WC_EINPUT, bpos, "units '%.32s' disagree with the units given, "
                           "'%.32s'", b, a);
    return WC_OK;
}

int wci_rec_meta(const char *name, unsigned long line, const char *s, size_t ll, double *rate,
                wc_pos_t *rate_pos, char *units, size_t size, wc_pos_t *units_pos,
                char **source)
{
    size_t i = 1;
    while (i < ll && isspace((unsigned char) s[i]))
        i++;
    const char *key = s + i, *colon = memchr(key, ':', ll - i);
    if (!colon)
        return WC_OK; /* a plain comment */
    size_t kl = (size_t) (colon - key), vo = (size_t) (colon + 1 - s);
    char *v = trimmed(colon + 1, ll - vo);
    wc_pos_t p = {name, line, (unsigned long) vo + 2};
    int status = WC_OK;
    if (!v)
        return wc_error(WC_EFAIL, "out of memory");
    if (kl == 14 && strncmp(key, "sample_rate_hz", 14) == 0) {
        if (wc_parse_double(v, rate) || !(*rate > 0))
            status = wc_error_at(WC_EINPUT, &p, "sample_rate_hz must be a number > 0, got "
                                 "'%.64s'", v);
        *rate_pos = p;
    } else if (kl == 5 && strncmp(key, "units", 5) == 0) {
        if (!(status = wci_rec_units_agree(units, v, &p))) {
            snprintf(units, size, "%s", v);
            *units_pos = p;
        }
    } else if (kl == 6 && strncmp(key, "source", 6) == 0) {
        free(*source);
        *source = v;
        v = NULL;
    }
    free(v);
    return status;
}

const char *wci_rec_binary_kind(const char *text, size_t len)
{
    if (len >= 10 && memcmp(text, "MATLAB 5.0", 10) == 0)
        return "a MATLAB .mat file: not read (save the channels as CSV, e.g. writetable, or "
               "as a WAV or FLAC file)";
    if (len >= 8 && memcmp(text, "\x89HDF\r\n\x1a\n", 8) == 0)
        return "an HDF5 file (or a MATLAB v7.3 .mat): not read (save the channels as CSV, or "
               "as a WAV or FLAC file)";
    return "binary data (NUL bytes): neither a CSV recording nor a sound file libsndfile "
           "reads (WAV, FLAC, AIFF, Ogg, CAF)";
}

void wci_rec_count_clipping(wc_recording_t *r)
{
    size_t n = r->n;
    for (size_t ch = 0; ch < r->nch; ch++) {
        const double *x = r->x + ch * n;
        double lo = x[0], hi = x[0];
        for (size_t i = 1; i < n; i++) {
            lo = x[i] < lo ? x[i] : lo;
            hi = x[i] > hi ? x[i] : hi;
        }
        if (!(hi > lo))
            continue; /* constant: not clipping, and said by whoever uses it */
        for (size_t i = 0; i < n;) {
            size_t j = i;
            while (j < n && x[j] == x[i])
                j++;
            if (j - i >= WC_REC_CLIP_RUN && (x[i] == lo || x[i] == hi))
                r->clipped[ch] += j - i;
            i = j;
        }
    }
}

/* Every channel of r in units u (NULL: m/s^2), converted to SI: the
   per-channel arrays.  Returns WC_OK, WC_EINPUT (units not known) or
   WC_EFAIL. */
static int all_units(wc_recording_t *r, const char *u)
{
    wc_rec_quantity_t q;
    double sc;
    const char *si;
    int status = wc_units_lookup(u ? u : "m/s^2", &q, &sc, &si);
    if (status)
        return status;
    if (!(r->given_units = calloc(r->nch, sizeof *r->given_units)) ||
        !(r->quantity = calloc(r->nch, sizeof *r->quantity)) ||
        !(r->scale = calloc(r->nch, sizeof *r->scale)) || !(r->units = strdup(si)))
        return wc_error(WC_EFAIL, "out of memory");
    for (size_t c = 0; c < r->nch; c++) {
        if (!(r->given_units[c] = strdup(u ? u : "m/s^2")))
            return wc_error(WC_EFAIL, "out of memory");
        r->quantity[c] = q;
        r->scale[c] = sc;
    }
    if (sc != 1 && r->x)
        for (size_t i = 0; i < r->nch * r->n; i++)
            r->x[i] *= sc;
    return WC_OK;
}

int wc_recording_new(const char *name, double rate_hz, const char *units, size_t nch,
                     const char *const *names, size_t n, const double *x, wc_recording_t **out)
{
    *out = NULL;
    const char *nm = name ? name : "<arrays>";
    if (!(rate_hz > 0) || !isfinite(rate_hz))
        return wc_error(WC_EINPUT, "%s: the sample rate must be a positive number of Hz, got "
                        "%g", nm, rate_hz);
    if (nch < 1 || nch > WC_REC_MAX_CHANNELS)
        return wc_error(WC_EINPUT, "%s: 1 to %d channels, got %zu", nm, WC_REC_MAX_CHANNELS, nch);
    if (n < WC_REC_MIN_SAMPLES)
        return wc_error(WC_EINPUT, "%s: %zu samples: a recording has at least %d", nm, n,
                        WC_REC_MIN_SAMPLES);
    for (size_t c = 0; c < nch; c++) {
        if (!names[c] || !names[c][0])
            return wc_error(WC_EINPUT, "%s: channel %zu has no name", nm, c + 1);
        for (size_t d = 0; d < c; d++)
            if (strcmp(names[c], names[d]) == 0)
                return wc_error(WC_EINPUT, "%s: channel name '%.64s' twice", nm, names[c]);
    }
    for (size_t i = 0; i < nch * n; i++)
        if (!isfinite(x[i]))
            return wc_error(WC_EINPUT, "%s: channel %s, sample %zu is not a finite number", nm,
                            names[i / n], i % n);
    wc_recording_t *r = calloc(1, sizeof *r);
    if (!r)
        return wc_error(WC_EFAIL, "out of memory");
    r->n = n;
    r->nch = nch;
    r->rate_hz = rate_hz;
    r->file = strdup(nm);
    r->name = calloc(nch, sizeof *r->name);
    r->x = wc_malloc_n(nch, n, sizeof *r->x);
    r->clipped = calloc(nch, sizeof *r->clipped);
    int ok = r->file && r->name && r->x && r->clipped;
    for (size_t c = 0; ok && c < nch; c++)
        ok = (r->name[c] = strdup(names[c])) != NULL;
    if (!ok) {
        wc_recording_free(r);
        return wc_error(WC_EFAIL, "out of memory");
    }
    memcpy(r->x, x, nch * n * sizeof *x);
    int status = all_units(r, units);
    if (status) {
        char msg[400];
        snprintf(msg, sizeof msg, "%s", wc_error_message());
        wc_recording_free(r);
        return wc_error(status, "%s: %s", nm, msg);
    }
    wci_rec_count_clipping(r);
    *out = r;
    return WC_OK;
}

int wc_recording_load(const char *path, const wc_rec_opts_t *opts, unsigned flags,
                      wc_recording_t **out)
{
    char *buf = NULL;
    size_t len = 0;
    *out = NULL;
    int status = wc_file_read(path, (size_t) WC_REC_MAX_BYTES, &buf, &len);
    if (!status)
        status = wc_recording_parse(path, buf, len, opts, flags, out);
    free(buf);
    return status;
}

/* Whether the file starts as a sound file libsndfile reads: RIFF/RF64 WAV,
 * FLAC, AIFF (FORM), Ogg, CAF, Sun .snd, W64. */
static int sound_magic(const char *path)
{
    unsigned char b[4] = {0};
    /* O_NONBLOCK: a FIFO must not hang the open (wc_file_read refuses it) */
    int fd = open(path, O_RDONLY | O_NONBLOCK | O_NOCTTY);
    struct stat st;
    if (fd < 0)
        return 0;
    if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        close(fd);
        return 0;
    }
    ssize_t got = read(fd, b, 4);
    close(fd);
    static const char *const magic[] = {"RIFF", "RF64", "fLaC", "FORM", "OggS", "caff",
                                        ".snd", "riff", NULL};
    for (size_t i = 0; got == 4 && magic[i]; i++)
        if (memcmp(b, magic[i], 4) == 0)
            return 1;
    return 0;
}

/* libsndfile's virtual I/O over a file read into memory: the bytes that
 * are hashed are the bytes that are decoded, and the file is read once. */
typedef struct {
    const char *data;
    sf_count_t len, at;
} membuf_t;

static sf_count_t mem_len(void *u)
{
    return ((membuf_t *) u)->len;
}

static sf_count_t mem_seek(sf_count_t off, int whence, void *u)
{
    membuf_t *m = u;
    sf_count_t to = whence == SEEK_SET ? off : whence == SEEK_CUR ? m->at + off : m->len + off;
    if (to < 0 || to > m->len)
        return -1;
    return m->at = to;
}

static sf_count_t mem_read(void *ptr, sf_count_t count, void *u)
{
    membuf_t *m = u;
    sf_count_t k = count < m->len - m->at ? count : m->len - m->at;
    memcpy(ptr, m->data + m->at, (size_t) k);
    m->at += k;
    return k;
}

static sf_count_t mem_write(const void *ptr, sf_count_t count, void *u)
{
    (void) ptr;
    (void) count;
    (void) u;
    return 0;
}

static sf_count_t mem_tell(void *u)
{
    return ((membuf_t *) u)->at;
}

/* libsndfile, loaded when the first sound file is read (dlopen): a
 * program that reads no sound file does not load it and its eight codec
 * libraries, which took half of wcfit's start-up (2.5 of 5 ms). */
static struct {
    SNDFILE *(*open_virtual)(SF_VIRTUAL_IO *, int, SF_INFO *, void *);
    int (*command)(SNDFILE *, int, void *, int);
    sf_count_t (*readf_double)(SNDFILE *, double *, sf_count_t);
    int (*close)(SNDFILE *);
    const char *(*strerror)(SNDFILE *);
    char error[200]; /* why it could not be loaded; empty when loaded */
} sfl;
static pthread_once_t sfl_once = PTHREAD_ONCE_INIT;
#ifndef WC_SNDFILE_SONAME /* configure's, from the library pkg-config found */
#define WC_SNDFILE_SONAME "libsndfile.so.1"
#endif

static void sfl_load(void)
{
    void *h = dlopen(WC_SNDFILE_SONAME, RTLD_NOW | RTLD_LOCAL);
    if (h) {
        *(void **) &sfl.open_virtual = dlsym(h, "sf_open_virtual");
        *(void **) &sfl.command = dlsym(h, "sf_command");
        *(void **) &sfl.readf_double = dlsym(h, "sf_readf_double");
        *(void **) &sfl.close = dlsym(h, "sf_close");
        *(void **) &sfl.strerror = dlsym(h, "sf_strerror");
    }
    if (!h || !sfl.open_virtual || !sfl.command || !sfl.readf_double || !sfl.close ||
        !sfl.strerror) {
        const char *why = dlerror();
        snprintf(sfl.error, sizeof sfl.error, "%s", why ? why : WC_SNDFILE_SONAME);
        sfl.open_virtual = NULL;
    }
}

static int load_sound(const char *path, const wc_rec_opts_t *o, unsigned flags,
                      wc_recording_t **out)
{
    pthread_once(&sfl_once, sfl_load);
    if (!sfl.open_virtual)
        return wc_error(WC_EFAIL, "%s: reading sound files needs libsndfile, which could not "
                        "be loaded (%s)", path, sfl.error);
    SF_INFO info;
    memset(&info, 0, sizeof info);
    wc_pos_t p = {path, 0, 0};
    char *bytes = NULL;
    size_t blen = 0;
    int rs = wc_file_read(path, (size_t) WC_REC_MAX_BYTES, &bytes, &blen);
    if (rs)
        return rs;
    SF_VIRTUAL_IO vio = {mem_len, mem_seek, mem_read, mem_write, mem_tell};
    membuf_t mb = {bytes, (sf_count_t) blen, 0};
    SNDFILE *sf = sfl.open_virtual(&vio, SFM_READ, &info, &mb);
    if (!sf) {
        free(bytes);
        return wc_error_at(WC_EINPUT, &p, "not a sound file libsndfile reads: %s",
                           sfl.strerror(NULL));
    }
    wc_recording_t *r = calloc(1, sizeof *r);
    double *buf = NULL;
    int status = WC_OK, sub = info.format & SF_FORMAT_SUBMASK;
    int floating = sub == SF_FORMAT_FLOAT || sub == SF_FORMAT_DOUBLE;
    size_t nch = (size_t) info.channels, n = info.frames > 0 ? (size_t) info.frames : 0;
    double scale = o && o->full_scale > 0 ? o->full_scale : 1;
    if (!r)
        goto nomem;
    if (floating && scale != 1) {
        status = wc_error_at(WC_EINPUT, &p, "a full scale is for integer samples; this file's "
                             "are floating point, read as written");
        goto fail;
    }
    if (o && (o->rate_hz > 0 || o->have_skip)) {
        status = wc_error_at(WC_EINPUT, &p, "a sound file says its rate and has no lines: a "
                             "rate and lines to skip are for CSV recordings");
        goto fail;
    }
    if (nch < 1 || nch > WC_REC_MAX_CHANNELS) {
        status = wc_error_at(WC_EINPUT, &p, "%zu channels (at most %d)", nch,
                             WC_REC_MAX_CHANNELS);
        goto fail;
    }
    if (n < WC_REC_MIN_SAMPLES) {
        status = wc_error_at(WC_EINPUT, &p, "%zu samples: a recording needs at least %d", n,
                             WC_REC_MIN_SAMPLES);
        goto fail;
    }
    if (o && o->nnames && o->nnames != nch) {
        status = wc_error_at(WC_EINPUT, &p, "%zu channel names for %zu channels", o->nnames,
                             nch);
        goto fail;
    }
    if (!(r->file = strdup(path)) || !(r->name = calloc(nch, sizeof *r->name)) ||
        !(r->clipped = calloc(nch, sizeof *r->clipped)))
        goto nomem;
    r->nch = nch;
    for (size_t c = 0; c < nch; c++) {
        char num[24];
        snprintf(num, sizeof num, "%zu", c + 1);
        if (!(r->name[c] = strdup(o && o->nnames ? o->names[c] : num)))
            goto nomem;
        for (size_t d = 0; d < c; d++)
            if (strcmp(r->name[c], r->name[d]) == 0) {
                status = wc_error_at(WC_EINPUT, &p, "channel name '%.64s' twice", r->name[c]);
                goto fail;
            }
    }
    if (!(buf = wc_malloc_n(n, nch, sizeof *buf)) || !(r->x = wc_malloc_n(n, nch, sizeof *r->x)))
        goto nomem;
    sfl.command(sf, SFC_SET_NORM_DOUBLE, NULL, floating ? SF_FALSE : SF_TRUE);
    if (sfl.readf_double(sf, buf, (sf_count_t) n) != (sf_count_t) n) {
        status = wc_error_at(WC_EINPUT, &p, "cannot read its %zu frames: %s", n, sfl.strerror(sf));
        goto fail;
    }
    for (size_t i = 0; i < n; i++)
        for (size_t c = 0; c < nch; c++) {
            double v = buf[i * nch + c] * scale;
            if (!isfinite(v)) {
                status = wc_error_at(WC_EINPUT, &p, "sample %zu of channel %s is not finite "
                                     "(a dropout?)", i + 1, r->name[c]);
                goto fail;
            }
            r->x[c * n + i] = v;
        }
    r->n = n;
    r->rate_hz = info.samplerate;
    if (!(r->rate_hz > 0)) {
        status = wc_error_at(WC_EINPUT, &p, "no sample rate");
        goto fail;
    }
    if ((status = all_units(r, o ? o->units : NULL))) {
        char msg[400];
        snprintf(msg, sizeof msg, "%s", wc_error_message());
        status = wc_error_at(status, &p, "%s", msg);
        goto fail;
    }
    if (flags & WC_REC_SHA256)
        wc_sha256_buffer(bytes, blen, r->sha256);
    wci_rec_count_clipping(r);
    free(buf);
    sfl.close(sf);
    free(bytes);
    *out = r;
    return WC_OK;
nomem:
    status = wc_error(WC_EFAIL, "out of memory");
fail:
    free(buf);
    sfl.close(sf);
    free(bytes);
    wc_recording_free(r);
    return status;
}

int wc_recording_open(const char *path, const wc_rec_opts_t *opts, unsigned flags,
                      wc_recording_t **out)
{
    *out = NULL;
    if (sound_magic(path))
        return load_sound(path, opts, flags, out);
    return wc_recording_load(path, opts, flags, out);
}
