/* check_recording.c: CSV recordings: a time_s column or a sample_rate_hz
 * line, separators, CRLF, metadata, channel lookup, clipping counted, and
 * each malformed file a positioned error. */
#include <check.h>
#include <sndfile.h>
#include <unistd.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "recording.h"
#include "suites.h"

static int parse(const char *text, wc_recording_t **r)
{
    return wc_recording_parse("r.csv", text, strlen(text), NULL, WC_REC_SHA256, r);
}

/* n rows "t,a,b" at 100 Hz with a = i, b = (i % 5) */
static char *rows(size_t n, int time, const char *sep)
{
    static char buf[8192];
    size_t len = 0;
    for (size_t i = 0; i < n; i++) {
        if (time)
            len += (size_t) snprintf(buf + len, sizeof buf - len, "%g%s", (double) i / 100, sep);
        len += (size_t) snprintf(buf + len, sizeof buf - len, "%zu%s%zu\r\n", i, sep, i % 5);
    }
    return buf;
}

START_TEST(test_parse)
{
    char text[9000];
    wc_recording_t *r = NULL;
    snprintf(text, sizeof text, "# source: a rig\n# units: m\ntime_s,frame,seat\r\n%s",
             rows(20, 1, ","));
    ck_assert_int_eq(parse(text, &r), WC_OK);
    ck_assert_uint_eq(r->n, 20);
    ck_assert_uint_eq(r->nch, 2);
    ck_assert_double_eq_tol(r->rate_hz, 100, 1e-9);
    ck_assert_str_eq(r->units, "m");
    ck_assert_str_eq(r->source, "a rig");
    ck_assert_uint_eq(wc_recording_channel(r, "seat"), 1);
    ck_assert_uint_eq(wc_recording_channel(r, "time_s"), WC_REC_NONE);
    ck_assert_double_eq(r->x[0 * 20 + 7], 7);
    ck_assert_double_eq(r->x[1 * 20 + 7], 2);
    ck_assert_uint_eq(r->clipped[0], 0);
    ck_assert_uint_eq(strlen(r->sha256), 64);
    wc_recording_free(r);
    snprintf(text, sizeof text, "# sample_rate_hz: 50\nframe;seat\n%s", rows(20, 0, ";"));
    ck_assert_int_eq(parse(text, &r), WC_OK);
    ck_assert_double_eq(r->rate_hz, 50);
    ck_assert_str_eq(r->units, "m/s^2");
    wc_recording_free(r);
    wc_recording_free(NULL);
}
END_TEST

START_TEST(test_clipping)
{
    char text[4000];
    size_t len = (size_t) snprintf(text, sizeof text, "# sample_rate_hz: 10\nx\n");
    for (int i = 0; i < 40; i++) /* 10 samples held at the top; 7 at the bottom: not */
        len += (size_t) snprintf(text + len, sizeof text - len, "%d\n",
                                 i >= 20 && i < 30 ? 9 : i >= 5 && i < 12 ? 1 : i % 7 + 1);
    wc_recording_t *r = NULL;
    ck_assert_int_eq(parse(text, &r), WC_OK);
    ck_assert_uint_eq(r->clipped[0], 10);
    wc_recording_free(r);
}
END_TEST

START_TEST(test_errors)
{
    static const struct {
        const char *head, *msg;
        int time;
    } bad[] = {
        {"time_s,frame,frame\n", "r.csv:1:14: column 'frame' is named twice", 1},
        {"0,1,2\n", "r.csv:1:1: expected a header naming the columns", 1},
        {"time_s\n", "r.csv:1:1: no channel columns (only the time)", 1},
        {"frame,seat\n", "r.csv:1:1: no time column (time_s, time, t, 'Time (s)', ...) and no '# sample_rate_hz: R' line", 0},
        {"# sample_rate_hz: -3\nframe,seat\n", "r.csv:1:19: sample_rate_hz must be a number > 0", 0},
        {"# sample_rate_hz: 99\ntime_s,frame,seat\n", "r.csv:1:19: the rate 99 Hz disagrees with the time column's 100 Hz", 1},
        {"# units: V\ntime_s,frame,seat\n", "r.csv:1:10: unknown units 'V' (known: acceleration in m/s^2, g,", 1},
        {"time_s,frame (V),seat\n", "r.csv:1:8: channel frame: unknown units 'V'", 1},
        {"# units: g\ntime_s,frame (m/s^2),seat\n", "r.csv:2:8: channel frame is in m/s^2, but the file's units are g", 1},
        {"t,time,frame\n", "r.csv:1:3: columns 't' and 'time' both look like the time", 0},
        {"time (min),frame\n", "r.csv:1:1: time column 'time': unknown units 'min' (s, ms or us)", 0},
    };
    char text[9000];
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        wc_recording_t *r = NULL;
        snprintf(text, sizeof text, "%s%s", bad[i].head, rows(20, bad[i].time, ","));
        ck_assert_msg(parse(text, &r) == WC_EINPUT, "case %zu parsed", i);
        ck_assert_ptr_null(r);
        ck_assert_msg(strstr(wc_error_message(), bad[i].msg), "case %zu: %s", i,
                      wc_error_message());
    }
    wc_recording_t *r = NULL;
    ck_assert_int_eq(parse("# sample_rate_hz: 5\na,b\n1,2\n3\n", &r), WC_EINPUT);
    ck_assert_msg(strstr(wc_error_message(), "r.csv:4:2: 1 fields where the header has 2"), "%s",
                  wc_error_message());
    ck_assert_int_eq(parse("# sample_rate_hz: 5\na,b\n1,2,3\n", &r), WC_EINPUT);
    ck_assert_msg(strstr(wc_error_message(), "r.csv:3:5: more fields than the 2 columns"), "%s",
                  wc_error_message());
    ck_assert_int_eq(parse("# sample_rate_hz: 5\na,b\n1,inf\n", &r), WC_EINPUT);
    ck_assert_msg(strstr(wc_error_message(), "r.csv:3:3: 'inf': a recording's samples must be finite"),
                  "%s", wc_error_message());
    ck_assert_int_eq(parse("# sample_rate_hz: 5\na,b\n1,x\n", &r), WC_EINPUT);
    ck_assert_msg(strstr(wc_error_message(), "r.csv:3:3: 'x' is not a number"), "%s",
                  wc_error_message());
    ck_assert_int_eq(parse("time_s,a\n0,1\n0,2\n", &r), WC_EINPUT);
    ck_assert_int_eq(wc_recording_parse("r.csv", "a\0b", 3, NULL, 0, &r), WC_EINPUT);
    ck_assert_msg(strstr(wc_error_message(), "neither a CSV recording nor a sound file"), "%s",
                  wc_error_message());
    ck_assert_int_eq(wc_recording_parse("r.mat", "MATLAB 5.0 MAT-file\0\0", 21, NULL, 0, &r),
                     WC_EINPUT);
    ck_assert_msg(strstr(wc_error_message(), "r.mat: a MATLAB .mat file: not read"), "%s",
                  wc_error_message());
    /* without the flag no digest is computed */
    const char *ok = "# sample_rate_hz: 5\na\n1\n2\n3\n4\n5\n6\n7\n8\n9\n10\n11\n12\n13\n14\n15\n16\n";
    ck_assert_int_eq(wc_recording_parse("r.csv", ok, strlen(ok), NULL, 0, &r), WC_OK);
    ck_assert_str_eq(r->sha256, "");
    wc_recording_free(r);
}
END_TEST


/* opts'd parse */
static int parse_o(const char *text, const wc_rec_opts_t *o, wc_recording_t **r)
{
    return wc_recording_parse("r.csv", text, strlen(text), o, 0, r);
}

/* Recordings as DAQs write them: a byte-order mark, a preamble, quoted
 * headers, the time column's usual names and units, units in the header or
 * in a row under it, g converted to m/s^2, a trailing separator. */
START_TEST(test_daq)
{
    char text[9000], body[8000];
    size_t len = 0;
    for (int i = 0; i < 20; i++) /* 100 Hz; seat = 1 + i/100 g */
        len += (size_t) snprintf(body + len, sizeof body - len, "%.2f,%d,%.2f\n", i / 100.0,
                                 i % 3, 1 + i / 100.0);
    static const char *const heads[] = {
        "time_s,frame (m/s^2),seat (g)\n",
        "\xEF\xBB\xBF\"Time (s)\",\"frame (m/s2)\",\"seat (g)\"\n",
        "Device: NI 9234\nOperator,someone\n\nTime [s];frame [m/s\xC2\xB2];seat [G]\n",
        "t,frame,seat\ns,m/s^2,g\n",
        "LabVIEW Measurement\nDate\t2026/12/01\tx\ntime,frame,seat\n[s],[m/s^2],[g]\n",
        "Time,frame,seat (g)\n",
    };
    for (size_t k = 0; k < sizeof heads / sizeof heads[0]; k++) {
        const char *b = body;
        char semi[8000];
        if (strchr(heads[k], ';')) { /* the same rows with ';' */
            snprintf(semi, sizeof semi, "%s", body);
            for (char *c = semi; *c; c++)
                *c = *c == ',' ? ';' : *c;
            b = semi;
        }
        snprintf(text, sizeof text, "%s%s", heads[k], b);
        wc_recording_t *r = NULL;
        int st = parse(text, &r);
        ck_assert_msg(st == WC_OK, "head %zu: %s", k, wc_error_message());
        ck_assert_uint_eq(r->nch, 2);
        ck_assert_str_eq(r->name[1], "seat");
        ck_assert_double_eq_tol(r->rate_hz, 100, 1e-9);
        ck_assert_int_eq(r->quantity[1], WC_REC_ACCELERATION);
        ck_assert_double_eq_tol(r->x[1 * 20 + 5], 1.05 * 9.80665, 1e-12);
        ck_assert_double_eq(r->x[0 * 20 + 5], 2);
        ck_assert_str_eq(r->units, "m/s^2");
        if (k == 5)
            ck_assert_str_eq(r->given_units[0], "m/s^2");
        wc_recording_free(r);
    }
    /* a units line, --units and their agreement; displacement in mm */
    wc_recording_t *r = NULL;
    wc_rec_opts_t o = {NULL, 0, 0, "mm", 0, 0, 0};
    snprintf(text, sizeof text, "time_s,frame,seat\n%s", body);
    ck_assert_int_eq(parse_o(text, &o, &r), WC_OK);
    ck_assert_int_eq(r->quantity[0], WC_REC_DISPLACEMENT);
    ck_assert_str_eq(r->units, "m");
    ck_assert_str_eq(wc_recording_units(r, 1), "m");
    ck_assert_double_eq_tol(r->x[20 + 5], 1.05e-3, 1e-15);
    wc_recording_free(r);
    snprintf(text, sizeof text, "# units: g\ntime_s,frame,seat\n%s", body);
    ck_assert_int_eq(parse_o(text, &o, &r), WC_EINPUT);
    ck_assert_msg(strstr(wc_error_message(), "r.csv:1:10: units 'g' disagree with the units "
                         "given, 'mm'"), "%s", wc_error_message());
    o.units = "m/s^2";
    snprintf(text, sizeof text, "# units: m/s2\ntime_s,frame,seat\n%s", body);
    ck_assert_int_eq(parse_o(text, &o, &r), WC_OK);
    wc_recording_free(r);
    snprintf(text, sizeof text, "time_s,frame,seat (g)\n%s", body);
    ck_assert_int_eq(parse_o(text, &o, &r), WC_EINPUT);
    ck_assert_msg(strstr(wc_error_message(), "r.csv:1:14: channel seat is in g, but the units "
                         "given are m/s^2"), "%s", wc_error_message());
    /* no time column: the rate given, or a preamble's */
    wc_rec_opts_t ro = {NULL, 0, 0, NULL, 250, 0, 0};
    snprintf(text, sizeof text, "frame,seat\n%s", rows(20, 0, ","));
    ck_assert_int_eq(parse_o(text, &ro, &r), WC_OK);
    ck_assert_double_eq(r->rate_hz, 250);
    wc_recording_free(r);
    snprintf(text, sizeof text, "Sample rate: 2 kHz\nframe,seat\n%s", rows(20, 0, ","));
    ck_assert_int_eq(parse(text, &r), WC_OK);
    ck_assert_double_eq(r->rate_hz, 2000);
    ck_assert_uint_eq(r->preamble, 1);
    ck_assert_uint_eq(r->header_line, 2);
    wc_recording_free(r);
    snprintf(text, sizeof text, "Units,g\nframe,seat\n%s", rows(20, 0, ","));
    ck_assert_int_eq(parse_o(text, &ro, &r), WC_OK);
    ck_assert_double_eq_tol(r->x[7], 7 * 9.80665, 1e-12);
    wc_recording_free(r);
    /* --skip: the header is where it is said to be */
    wc_rec_opts_t so = {NULL, 0, 0, NULL, 0, 2, 1};
    snprintf(text, sizeof text, "a,b,c\nd,e,f\ntime_s,frame,seat\n%s", rows(20, 1, ","));
    ck_assert_int_eq(parse_o(text, &so, &r), WC_OK);
    ck_assert_str_eq(r->name[0], "frame");
    ck_assert_uint_eq(r->preamble, 2);
    wc_recording_free(r);
    so.skip = 1;
    ck_assert_int_eq(parse_o(text, &so, &r), WC_EINPUT);
    ck_assert_msg(strstr(wc_error_message(), "r.csv:2:1: no time column"), "%s",
                  wc_error_message());
    so.skip = 99;
    ck_assert_int_eq(parse_o(text, &so, &r), WC_EINPUT);
    /* times in ms; times printed too coarsely for the rate */
    len = 0;
    for (int i = 0; i < 40; i++)
        len += (size_t) snprintf(body + len, sizeof body - len, "%.4f,%d\n", i / 2048.0 * 1000,
                                 i % 3);
    snprintf(text, sizeof text, "Time (ms),frame\n%s", body);
    ck_assert_int_eq(parse(text, &r), WC_OK);
    ck_assert_double_eq_tol(r->rate_hz, 2048, 1e-2);
    wc_recording_free(r);
    len = 0;
    for (int i = 0; i < 40; i++)
        len += (size_t) snprintf(body + len, sizeof body - len, "%.3f,%d\n", i / 2048.0, i % 3);
    snprintf(text, sizeof text, "time,frame\n%s", body);
    ck_assert_int_eq(parse(text, &r), WC_EINPUT);
    ck_assert_msg(strstr(wc_error_message(), "the time column is printed with 3 decimals, too "
                         "few for its 205"), "%s", wc_error_message());
    ro.rate_hz = 2048;
    ck_assert_int_eq(parse_o(text, &ro, &r), WC_OK);
    ck_assert_double_eq(r->rate_hz, 2048);
    wc_recording_free(r);
    ro.rate_hz = 1900; /* a rate the column contradicts */
    ck_assert_int_eq(parse_o(text, &ro, &r), WC_EINPUT);
    /* R's write.csv: quoted header and quoted numbers; a separator ending
       every line */
    snprintf(text, sizeof text, "\"time_s\",\"frame\",\"seat\"\n");
    len = strlen(text);
    for (int i = 0; i < 20; i++)
        len += (size_t) snprintf(text + len, sizeof text - len, "\"%.2f\",\"%d\",%d,\n",
                                 i / 100.0, i, i % 4);
    ck_assert_int_eq(parse(text, &r), WC_OK);
    ck_assert_double_eq(r->x[7], 7);
    ck_assert_double_eq(r->x[20 + 7], 3);
    wc_recording_free(r);
    /* units the library knows, from arrays too */
    static const struct {
        const char *u;
        double scale;
        int q;
    } U[] = {{"g", 9.80665, 0}, {"m/s^2", 1, 0}, {"mm/s^2", 1e-3, 0}, {"ft/s^2", 0.3048, 0},
             {"m s^-2", 1, 0}, {"mg", 9.80665e-3, 0}, {"in", 0.0254, 1}, {"mm", 1e-3, 1},
             {"m", 1, 1}, {"\xC2\xB5m", 1e-6, 1}};
    for (size_t k = 0; k < sizeof U / sizeof U[0]; k++) {
        wc_rec_quantity_t q;
        double sc;
        const char *si;
        ck_assert_int_eq(wc_units_lookup(U[k].u, &q, &sc, &si), WC_OK);
        ck_assert_double_eq(sc, U[k].scale);
        ck_assert_int_eq((int) q, U[k].q);
    }
    wc_rec_quantity_t q;
    double sc;
    const char *si;
    ck_assert_int_eq(wc_units_lookup("V", &q, &sc, &si), WC_EINPUT);
    ck_assert_int_eq(wc_units_lookup("m/s", &q, &sc, &si), WC_EINPUT);
    double x[32];
    for (int i = 0; i < 32; i++)
        x[i] = i;
    const char *nm[] = {"a", "b"};
    ck_assert_int_eq(wc_recording_new("arr", 10, "g", 2, nm, 16, x, &r), WC_OK);
    ck_assert_double_eq_tol(r->x[17], 17 * 9.80665, 1e-12);
    ck_assert_int_eq(wc_recording_check_live(r, 0), WC_OK);
    wc_recording_free(r);
    ck_assert_int_eq(wc_recording_new("arr", 10, "furlong", 2, nm, 16, x, &r), WC_EINPUT);
    for (int i = 0; i < 16; i++)
        x[i] = 9.81;
    ck_assert_int_eq(wc_recording_new("arr", 10, NULL, 2, nm, 16, x, &r), WC_OK);
    ck_assert_int_eq(wc_recording_check_live(r, 0), WC_EINPUT);
    ck_assert_msg(strstr(wc_error_message(), "arr: channel a is constant"), "%s",
                  wc_error_message());
    wc_recording_free(r);
}
END_TEST

/* The reader's numbers are strtod's, digit for digit: its fast path (up to
 * 19 digits, |exponent| <= 22) and strtod elsewhere. */
START_TEST(test_numbers)
{
    static const char *const v[] = {
        "0.1", "-0.000123", "3.14159265358979", "1e22", "1e23", "9007199254740993",
        "123456789012345678901", "1.7976931348623157e308", "4.9e-324", "2.2250738585072014e-308",
        "-0", "+5.", ".5", "0.30000000000000004", "1E-5", "7e+03", "12345678901234567.89",
        "0.000000000000000000000000001", "99999999999999999999e-20", "1e-22", "1e-23"};
    size_t nv = sizeof v / sizeof v[0];
    char text[4000];
    size_t len = (size_t) snprintf(text, sizeof text, "# sample_rate_hz: 1\nx\n");
    for (size_t i = 0; i < 16; i++)
        for (size_t j = 0; j < nv && i == 0; j++)
            len += (size_t) snprintf(text + len, sizeof text - len, "%s\n", v[j]);
    wc_recording_t *r = NULL;
    ck_assert_int_eq(parse(text, &r), WC_OK);
    ck_assert_uint_eq(r->n, nv);
    for (size_t j = 0; j < nv; j++) {
        double want = strtod(v[j], NULL);
        ck_assert_msg(memcmp(&r->x[j], &want, sizeof want) == 0, "%s: %.17g, strtod %.17g", v[j],
                      r->x[j], want);
    }
    wc_recording_free(r);
}
END_TEST

/* Sound files, written here with libsndfile: a 3-channel float WAV read
 * as written, named by --channels' names, at its rate; 24-bit FLAC and
 * 16-bit WAV read as fractions of full scale times full_scale, to the
 * format's own rounding; a saturated 16-bit run counted as clipping; NaN in
 * a float file, too few frames, a wrong number of names, a full scale for
 * floats, names for a CSV file: refused. */
static void write_sound(const char *path, int format, int nch, size_t n, double rate,
                        const double *x)
{
    SF_INFO info = {0};
    info.samplerate = (int) rate;
    info.channels = nch;
    info.format = format;
    SNDFILE *sf = sf_open(path, SFM_WRITE, &info);
    ck_assert_msg(sf != NULL, "%s: %s", path, sf_strerror(NULL));
    sf_command(sf, SFC_SET_CLIPPING, NULL, SF_TRUE);
    ck_assert_int_eq(sf_writef_double(sf, x, (sf_count_t) n), (sf_count_t) n);
    sf_close(sf);
}

START_TEST(test_sound)
{
    char dir[] = "/tmp/wcfit-sound-XXXXXX", path[256];
    ck_assert_ptr_nonnull(mkdtemp(dir));
    const size_t n = 400;
    double *x = malloc(3 * n * sizeof *x);
    for (size_t i = 0; i < n; i++)
        for (int c = 0; c < 3; c++)
            x[3 * i + (size_t) c] = 0.5 * sin(0.01 * (double) (i * (size_t) (c + 1))) + 0.1 * c;
    const char *names[] = {"frame", "seat", "back"};
    wc_rec_opts_t o = {names, 3, 0, NULL, 0, 0, 0};
    wc_recording_t *r = NULL;
    /* float WAV: as written */
    snprintf(path, sizeof path, "%s/f.wav", dir);
    write_sound(path, SF_FORMAT_WAV | SF_FORMAT_FLOAT, 3, n, 2000, x);
    ck_assert_int_eq(wc_recording_open(path, &o, WC_REC_SHA256, &r), WC_OK);
    ck_assert_uint_eq(r->n, n);
    ck_assert_uint_eq(r->nch, 3);
    ck_assert_double_eq(r->rate_hz, 2000);
    ck_assert_str_eq(r->name[1], "seat");
    ck_assert_str_eq(r->units, "m/s^2");
    ck_assert_uint_eq(strlen(r->sha256), 64);
    for (size_t i = 0; i < n; i++)
        for (size_t c = 0; c < 3; c++)
            ck_assert_double_eq(r->x[c * n + i], (double) (float) x[3 * i + c]);
    wc_recording_free(r);
    /* integer formats: fractions of full scale times full_scale */
    const struct {
        const char *name;
        int format;
        double q;
    } f[] = {{"i.flac", SF_FORMAT_FLAC | SF_FORMAT_PCM_24, 1.0 / 8388608},
             {"i.wav", SF_FORMAT_WAV | SF_FORMAT_PCM_16, 1.0 / 32768}};
    for (int k = 0; k < 2; k++) {
        snprintf(path, sizeof path, "%s/%s", dir, f[k].name);
        write_sound(path, f[k].format, 3, n, 500, x);
        o.full_scale = 9.81;
        ck_assert_int_eq(wc_recording_open(path, &o, 0, &r), WC_OK);
        ck_assert_double_eq(r->rate_hz, 500);
        for (size_t i = 0; i < n; i++)
            for (size_t c = 0; c < 3; c++)
                ck_assert_msg(fabs(r->x[c * n + i] - 9.81 * x[3 * i + c]) <= 9.81 * f[k].q,
                              "%s sample %zu", f[k].name, i);
        ck_assert_uint_eq(r->clipped[0], 0);
        wc_recording_free(r);
        /* a full scale for a float file is refused */
    }
    /* saturation: a run at full scale */
    for (size_t i = 100; i < 120; i++)
        x[3 * i] = 1.5;
    snprintf(path, sizeof path, "%s/clip.wav", dir);
    write_sound(path, SF_FORMAT_WAV | SF_FORMAT_PCM_16, 3, n, 500, x);
    ck_assert_int_eq(wc_recording_open(path, NULL, 0, &r), WC_OK);
    ck_assert_uint_ge(r->clipped[0], 20);
    ck_assert_str_eq(r->name[2], "3");
    wc_recording_free(r);
    /* refusals */
    snprintf(path, sizeof path, "%s/f.wav", dir);
    o.full_scale = 2;
    ck_assert_int_eq(wc_recording_open(path, &o, 0, &r), WC_EINPUT);
    ck_assert_ptr_nonnull(strstr(wc_error_message(), "floating point"));
    o.full_scale = 0;
    o.nnames = 2;
    ck_assert_int_eq(wc_recording_open(path, &o, 0, &r), WC_EINPUT);
    ck_assert_ptr_nonnull(strstr(wc_error_message(), "2 channel names for 3 channels"));
    o.nnames = 3;
    x[3 * 7 + 1] = NAN;
    snprintf(path, sizeof path, "%s/nan.wav", dir);
    write_sound(path, SF_FORMAT_WAV | SF_FORMAT_FLOAT, 3, n, 500, x);
    ck_assert_int_eq(wc_recording_open(path, &o, 0, &r), WC_EINPUT);
    ck_assert_ptr_nonnull(strstr(wc_error_message(), "sample 8 of channel seat is not finite"));
    snprintf(path, sizeof path, "%s/short.wav", dir);
    write_sound(path, SF_FORMAT_WAV | SF_FORMAT_FLOAT, 3, 10, 500, x + 3 * 200);
    ck_assert_int_eq(wc_recording_open(path, &o, 0, &r), WC_EINPUT);
    ck_assert_ptr_nonnull(strstr(wc_error_message(), "10 samples"));
    snprintf(path, sizeof path, "%s/r.csv", dir);
    FILE *fp = fopen(path, "w");
    fprintf(fp, "# sample_rate_hz: 100\na\n");
    for (int i = 0; i < 20; i++)
        fprintf(fp, "%d\n", i);
    fclose(fp);
    ck_assert_int_eq(wc_recording_open(path, &o, 0, &r), WC_EINPUT);
    ck_assert_ptr_nonnull(strstr(wc_error_message(), "not a sound file"));
    ck_assert_int_eq(wc_recording_open(path, NULL, 0, &r), WC_OK);
    ck_assert_uint_eq(r->n, 20);
    wc_recording_free(r);
    free(x);
    const char *files[] = {"f.wav", "i.flac", "i.wav", "clip.wav", "nan.wav", "short.wav", "r.csv"};
    for (size_t i = 0; i < sizeof files / sizeof files[0]; i++) {
        snprintf(path, sizeof path, "%s/%s", dir, files[i]);
        remove(path);
    }
    rmdir(dir);
}
END_TEST

Suite *recording_suite(void)
{
    Suite *s = suite_create("recording");
    TCase *tc0 = tcase_create("core");
    tcase_add_test(tc0, test_parse);
    tcase_add_test(tc0, test_clipping);
    tcase_add_test(tc0, test_errors);
    tcase_add_test(tc0, test_daq);
    tcase_add_test(tc0, test_numbers);
    tcase_add_test(tc0, test_sound);
    suite_add_tcase(s, tc0);
    return s;
}
