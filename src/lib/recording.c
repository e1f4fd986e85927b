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

#include "file.h"
#include "model.h"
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

static int is_sep(char ch)
{
    return ch == ',' || ch == ';' || ch == '\t';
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

/* s (NUL-terminated) as a double, as strtod gives it (*end past what was
   read): decimal numbers of up to 19 digits whose value is m 10^e with m <
   2^53 and |e| <= 22 by Clinger's fast path (m and 10^|e| are exact
   doubles, so one product or quotient is correctly rounded: W. D. Clinger,
   "How to read floating point numbers accurately", PLDI 1990); the rest by
   strtod. */
static double read_double(const char *s, char **end)
{
    static const double p10[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                   1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                   1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
    const char *p = s;
    int neg = 0, nd = 0, frac = 0, any = 0;
    unsigned long long m = 0;
    if (*p == '-' || *p == '+')
        neg = *p++ == '-';
    for (; *p >= '0' && *p <= '9'; p++, any = 1)
        if (m || *p != '0') {
            if (++nd > 19)
                goto slow;
            m = m * 10 + (unsigned) (*p - '0');
        }
    if (*p == '.')
        for (p++; *p >= '0' && *p <= '9'; p++, any = 1) {
            frac++;
            if (m || *p != '0') {
                if (++nd > 19)
                    goto slow;
                m = m * 10 + (unsigned) (*p - '0');
            }
        }
    if (!any)
        goto slow;
    int e = 0;
    if (*p == 'e' || *p == 'E') {
        const char *q = p + 1;
        int eneg = 0, ed = 0;
        if (*q == '-' || *q == '+')
            eneg = *q++ == '-';
        for (; *q >= '0' && *q <= '9'; q++)
            if (++ed > 4)
                goto slow;
            else
                e = e * 10 + (*q - '0');
        if (!ed)
            goto slow;
        e = eneg ? -e : e;
        p = q;
    }
    e -= frac;
    if (m > (1ULL << 53) || e > 22 || e < -22)
        goto slow;
    double v = e >= 0 ? (double) m * p10[e] : (double) m / p10[-e];
    *end = (char *) p;
    return neg ? -v : v;
slow:
    return strtod(s, end);
}

typedef struct {
    const char *name;
    const char *text;
    size_t len, pos;
    unsigned long line;
} cursor_t;

/* The next line (without its '\n' and a '\r' before it) into *s, *ll;
   0 at the end. */
static int next_line(cursor_t *c, const char **s, size_t *ll)
{
    if (c->pos >= c->len)
        return 0;
    const char *p = c->text + c->pos, *nl = memchr(p, '\n', c->len - c->pos);
    size_t n = nl ? (size_t) (nl - p) : c->len - c->pos;
    c->pos += n + 1;
    c->line++;
    if (n && p[n - 1] == '\r')
        n--;
    *s = p;
    *ll = n;
    return 1;
}

static int blank(const char *s, size_t ll)
{
    for (size_t i = 0; i < ll; i++)
        if (!isspace((unsigned char) s[i]))
            return 0;
    return 1;
}

/* "# key: value" into the recording's metadata. */
static int meta(const cursor_t *c, const char *s, size_t ll, wc_recording_t *r, double *rate,
                wc_pos_t *rate_pos)
{
    size_t i = 1;
    while (i < ll && isspace((unsigned char) s[i]))
        i++;
    const char *key = s + i, *colon = memchr(key, ':', ll - i);
    if (!colon)
        return WC_OK; /* a plain comment */
    size_t kl = (size_t) (colon - key), vo = (size_t) (colon + 1 - s);
    char *v = trimmed(colon + 1, ll - vo);
    wc_pos_t p = {c->name, c->line, (unsigned long) vo + 2};
    int status = WC_OK;
    if (!v)
        return wc_error(WC_EFAIL, "out of memory");
    if (kl == 14 && strncmp(key, "sample_rate_hz", 14) == 0) {
        if (wc_parse_double(v, rate) || !(*rate > 0))
            status = wc_error_at(WC_EINPUT, &p, "sample_rate_hz must be a number > 0, got "
                                 "'%.64s'", v);
        *rate_pos = p;
    } else if (kl == 5 && strncmp(key, "units", 5) == 0) {
        free(r->units);
        r->units = v;
        v = NULL;
    } else if (kl == 6 && strncmp(key, "source", 6) == 0) {
        free(r->source);
        r->source = v;
        v = NULL;
    }
    free(v);
    return status;
}

/* Clipping: runs of equal samples at a channel's extreme, into r->clipped. */
static void count_clipping(wc_recording_t *r)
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

int wc_recording_parse(const char *name, const char *text, size_t len, unsigned flags,
                       wc_recording_t **out)
{
    wc_recording_t *r = calloc(1, sizeof *r);
    cursor_t c = {name, text, len, 0, 0};
    const char *s;
    size_t ll, ncol = 0, tcol = (size_t) -1;
    double rate = 0;
    wc_pos_t rate_pos = {name, 0, 0};
    double *t = NULL;
    unsigned long *tline = NULL;
    int status = WC_OK;
    *out = NULL;
    if (!r || !(r->file = strdup(name)) || !(r->units = strdup("m/s^2")))
        goto nomem;
    if (flags & WC_REC_SHA256)
        wc_sha256_buffer(text, len, r->sha256);
    if (memchr(text, '\0', len)) {
        wc_pos_t p = {name, 0, 0};
        status = wc_error_at(WC_EINPUT, &p, "binary data (NUL byte): not a CSV recording "
                             "(WAV and FLAC are not read yet)");
        goto fail;
    }
    /* comments, then the header */
    int have_header = 0;
    while (!have_header && next_line(&c, &s, &ll)) {
        if (blank(s, ll))
            continue;
        if (s[0] == '#') {
            if ((status = meta(&c, s, ll, r, &rate, &rate_pos)))
                goto fail;
            continue;
        }
        /* the header: names, one per column */
        char *names[WC_REC_MAX_CHANNELS + 1];
        size_t nn = 0, start = 0;
        for (size_t i = 0; i <= ll; i++) {
            if (i < ll && !is_sep(s[i]))
                continue;
            wc_pos_t p = {name, c.line, (unsigned long) start + 1};
            if (nn == WC_REC_MAX_CHANNELS + 1) {
                status = wc_error_at(WC_EINPUT, &p, "more than %d channels",
                                     WC_REC_MAX_CHANNELS);
                break;
            }
            char *nm = trimmed(s + start, i - start);
            if (!nm) {
                status = wc_error(WC_EFAIL, "out of memory");
                break;
            }
            names[nn++] = nm;
            if (!nm[0] || isdigit((unsigned char) nm[0]) || nm[0] == '-' || nm[0] == '.' ||
                nm[0] == '+') {
                status = wc_error_at(WC_EINPUT, &p, "expected a header naming the columns "
                                     "(time_s and the channels), got '%.32s'", nm);
                break;
            }
            for (size_t k = 0; k + 1 < nn; k++)
                if (strcmp(names[k], nm) == 0) {
                    status = wc_error_at(WC_EINPUT, &p, "column '%.64s' is named twice", nm);
                    break;
                }
            if (status)
                break;
            start = i + 1;
        }
        if (!status) {
            ncol = nn;
            for (size_t k = 0; k < nn; k++)
                if (strcmp(names[k], "time_s") == 0)
                    tcol = k;
            r->nch = nn - (tcol != (size_t) -1);
            if (r->nch == 0) {
                wc_pos_t p = {name, c.line, 1};
                status = wc_error_at(WC_EINPUT, &p, "no channel columns (only time_s)");
            } else if (!(r->name = calloc(r->nch, sizeof *r->name))) {
                status = wc_error(WC_EFAIL, "out of memory");
            }
        }
        for (size_t k = 0, ch = 0; k < nn; k++) {
            if (!status && k != tcol)
                r->name[ch++] = names[k];
            else
                free(names[k]);
        }
        if (status)
            goto fail;
        have_header = 1;
    }
    if (!have_header) {
        wc_pos_t p = {name, 0, 0};
        status = wc_error_at(WC_EINPUT, &p, "no header line (time_s and the channels)");
        goto fail;
    }
    if (tcol == (size_t) -1 && !(rate > 0)) {
        wc_pos_t p = {name, 0, 0};
        status = wc_error_at(WC_EINPUT, &p, "no time_s column and no '# sample_rate_hz:' "
                             "line: the sample rate is unknown");
        goto fail;
    }
    /* the rows: at most as many as lines left */
    size_t cap = 1;
    for (size_t i = c.pos; i < len; i++)
        cap += text[i] == '\n';
    r->x = wc_malloc_n(r->nch, cap, sizeof *r->x);
    r->clipped = calloc(r->nch, sizeof *r->clipped);
    if (tcol != (size_t) -1) {
        t = wc_malloc_n(cap, 1, sizeof *t);
        tline = wc_malloc_n(cap, 1, sizeof *tline);
    }
    if (!r->x || !r->clipped || (tcol != (size_t) -1 && (!t || !tline)))
        goto nomem;
    size_t n = 0;
    while (next_line(&c, &s, &ll)) {
        if (blank(s, ll) || s[0] == '#')
            continue;
        size_t k = 0, i = 0;
        for (;;) {
            const char *f = s + i;
            char buf[64], *end;
            size_t fl = 0;
            while (i + fl < ll && !is_sep(s[i + fl]))
                fl++;
            wc_pos_t p = {name, c.line, (unsigned long) i + 1};
            if (k == ncol) {
                status = wc_error_at(WC_EINPUT, &p, "more fields than the %zu columns of the "
                                     "header", ncol);
                goto fail;
            }
            size_t a = 0, b = fl;
            while (a < b && isspace((unsigned char) f[a]))
                a++;
            while (b > a && isspace((unsigned char) f[b - 1]))
                b--;
            if (b - a == 0 || b - a >= sizeof buf) {
                status = wc_error_at(WC_EINPUT, &p, b == a ? "field %zu is empty"
                                                           : "field %zu is too long", k + 1);
                goto fail;
            }
            memcpy(buf, f + a, b - a);
            buf[b - a] = '\0';
            errno = 0;
            double v = read_double(buf, &end);
            if (end == buf || *end) {
                status = wc_error_at(WC_EINPUT, &p, "'%.32s' is not a number", buf);
                goto fail;
            }
            if (!isfinite(v)) {
                status = wc_error_at(WC_EINPUT, &p, "'%.32s': a recording's samples must be "
                                     "finite (a dropout?)", buf);
                goto fail;
            }
            if (k == tcol) {
                t[n] = v;
                tline[n] = c.line;
            } else {
                size_t ch = k - (tcol != (size_t) -1 && k > tcol);
                r->x[ch * cap + n] = v;
            }
            k++;
            i += fl;
            if (i >= ll)
                break;
            i++; /* the separator */
        }
        if (k < ncol) {
            wc_pos_t p = {name, c.line, (unsigned long) ll + 1};
            status = wc_error_at(WC_EINPUT, &p, "%zu fields where the header has %zu", k, ncol);
            goto fail;
        }
        n++;
    }
    if (n < WC_REC_MIN_SAMPLES) {
        wc_pos_t p = {name, 0, 0};
        status = wc_error_at(WC_EINPUT, &p, "%zu samples: a recording needs at least %d", n,
                             WC_REC_MIN_SAMPLES);
        goto fail;
    }
    /* channel-major with stride n */
    for (size_t ch = 1; ch < r->nch; ch++)
        memmove(r->x + ch * n, r->x + ch * cap, n * sizeof *r->x);
    r->n = n;
    if (t) { /* uniform times */
        double dt = (t[n - 1] - t[0]) / (double) (n - 1);
        if (!(dt > 0)) {
            wc_pos_t p = {name, tline[n - 1], 1};
            status = wc_error_at(WC_EINPUT, &p, "time_s must increase");
            goto fail;
        }
        for (size_t i = 0; i < n; i++) {
            double e = t[i] - (t[0] + (double) i * dt);
            if (!(fabs(e) <= WC_REC_JITTER * dt)) {
                wc_pos_t p = {name, tline[i], (unsigned long) 1};
                status = wc_error_at(WC_EINPUT, &p, "time %.10g s is %.3g s off the uniform "
                                     "grid of %.10g Hz (tolerance %g of the interval): "
                                     "resample the recording first", t[i], e, 1 / dt,
                                     WC_REC_JITTER);
                goto fail;
            }
        }
        if (rate > 0 && !(fabs(rate * dt - 1) <= WC_REC_JITTER)) {
            status = wc_error_at(WC_EINPUT, &rate_pos, "sample_rate_hz %.10g disagrees with "
                                 "the time_s column's %.10g Hz", rate, 1 / dt);
            goto fail;
        }
        rate = rate > 0 ? rate : 1 / dt;
    }
    r->rate_hz = rate;
    count_clipping(r);
    free(t);
    free(tline);
    *out = r;
    return WC_OK;
nomem:
    status = wc_error(WC_EFAIL, "out of memory");
fail:
    free(t);
    free(tline);
    wc_recording_free(r);
    return status;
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
    r->units = strdup(units ? units : "m/s^2");
    r->name = calloc(nch, sizeof *r->name);
    r->x = wc_malloc_n(nch, n, sizeof *r->x);
    r->clipped = calloc(nch, sizeof *r->clipped);
    int ok = r->file && r->units && r->name && r->x && r->clipped;
    for (size_t c = 0; ok && c < nch; c++)
        ok = (r->name[c] = strdup(names[c])) != NULL;
    if (!ok) {
        wc_recording_free(r);
        return wc_error(WC_EFAIL, "out of memory");
    }
    memcpy(r->x, x, nch * n * sizeof *x);
    count_clipping(r);
    *out = r;
    return WC_OK;
}

int wc_recording_load(const char *path, unsigned flags, wc_recording_t **out)
{
    char *buf = NULL;
    size_t len = 0;
    *out = NULL;
    int status = wc_file_read(path, (size_t) WC_REC_MAX_BYTES, &buf, &len);
    if (!status)
        status = wc_recording_parse(path, buf, len, flags, out);
    free(buf);
    return status;
}

/* Whether the file starts as a sound file libsndfile reads: RIFF/RF64 WAV,
 * FLAC, AIFF (FORM), Ogg, CAF, Sun .snd, W64. */
static int sound_magic(const char *path)
{
    unsigned char b[4] = {0};
    FILE *fp = fopen(path, "rb");
    if (!fp)
        return 0;
    size_t got = fread(b, 1, 4, fp);
    fclose(fp);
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

static int load_sound(const char *path, const wc_sound_opts_t *o, unsigned flags,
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
        !(r->clipped = calloc(nch, sizeof *r->clipped)) ||
        !(r->units = strdup(o && o->units ? o->units : "m/s^2")))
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
    if (flags & WC_REC_SHA256)
        wc_sha256_buffer(bytes, blen, r->sha256);
    count_clipping(r);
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

int wc_recording_open(const char *path, const wc_sound_opts_t *opts, unsigned flags,
                      wc_recording_t **out)
{
    *out = NULL;
    if (sound_magic(path))
        return load_sound(path, opts, flags, out);
    if (opts && (opts->nnames || (opts->full_scale > 0 && opts->full_scale != 1))) {
        wc_pos_t p = {path, 0, 0};
        return wc_error_at(WC_EINPUT, &p, "not a sound file: channel names and a full scale "
                           "are for sound files (a CSV recording names its channels in its "
                           "header and holds its values)");
    }
    return wc_recording_load(path, flags, out);
}
