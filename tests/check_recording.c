/* check_recording.c: CSV recordings: a time_s column or a sample_rate_hz
 * line, separators, CRLF, metadata, channel lookup, clipping counted, and
 * each malformed file a positioned error. */
#include <check.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "recording.h"
#include "suites.h"

static int parse(const char *text, wc_recording_t **r)
{
    return wc_recording_parse("r.csv", text, strlen(text), WC_REC_SHA256, r);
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
        {"time_s\n", "r.csv:1:1: no channel columns (only time_s)", 1},
        {"frame,seat\n", "r.csv: no time_s column and no '# sample_rate_hz:' line", 0},
        {"# sample_rate_hz: -3\nframe,seat\n", "r.csv:1:19: sample_rate_hz must be a number > 0", 0},
        {"# sample_rate_hz: 99\ntime_s,frame,seat\n", "r.csv:1:19: sample_rate_hz 99 disagrees", 1},
    };
    char text[9000];
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        wc_recording_t *r = NULL;
        snprintf(text, sizeof text, "%s%s", bad[i].head, rows(20, bad[i].time, ","));
        ck_assert_int_eq(parse(text, &r), WC_EINPUT);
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
    ck_assert_int_eq(parse("a\0b", &r), WC_EINPUT);
    /* without the flag no digest is computed */
    const char *ok = "# sample_rate_hz: 5\na\n1\n2\n3\n4\n5\n6\n7\n8\n9\n10\n11\n12\n13\n14\n15\n16\n";
    ck_assert_int_eq(wc_recording_parse("r.csv", ok, strlen(ok), 0, &r), WC_OK);
    ck_assert_str_eq(r->sha256, "");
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

Suite *recording_suite(void)
{
    Suite *s = suite_create("recording");
    TCase *tc0 = tcase_create("core");
    tcase_add_test(tc0, test_parse);
    tcase_add_test(tc0, test_clipping);
    tcase_add_test(tc0, test_errors);
    tcase_add_test(tc0, test_numbers);
    suite_add_tcase(s, tc0);
    return s;
}
