/* check_sweepfile.c: the sweep file format: a complete shard parses (with
 * CRLF too), a cut one parses as incomplete, malformed ones (a header that
 * is not the identity's among them) are positioned errors, and
 * identities compare line by line. */
#include <check.h>
#include <stdio.h>
#include <string.h>

#include "error.h"
#include "suites.h"
#include "sweepfile.h"

#define ID "# wcfit sweep\n# version: 0.1.0\n# model: sha256:00\n# axes: k=0:1:5\n# series:\n# points: 5\n"

static int parse(const char *text, wc_sweepfile_t *f)
{
    return wc_sweepfile_parse("s.csv", text, strlen(text), f);
}

START_TEST(test_complete_and_cut)
{
    wc_sweepfile_t f;
    const char *ok = ID "# shard: 1/2 (2 points)\npoint,k,f1_hz\n1,2,3.5\n3,4,5e-3\n";
    ck_assert_int_eq(parse(ok, &f), WC_OK);
    ck_assert(f.complete);
    ck_assert_uint_eq(f.nrows, 2);
    ck_assert_uint_eq(f.points, 5);
    ck_assert_str_eq(f.identity, ID);
    ck_assert_str_eq(f.rows[1], "3,4,5e-3");
    wc_sweepfile_clear(&f);
    /* CRLF line ends read as LF ones */
    const char *crlf = "# wcfit sweep\r\n# version: 0.1.0\r\n# model: sha256:00\r\n"
                       "# axes: k=0:1:5\r\n# series:\r\n# points: 5\r\n"
                       "# shard: 1/2 (2 points)\r\npoint,k,f1_hz\r\n1,2,3.5\r\n3,4,5e-3\r\n";
    ck_assert_int_eq(parse(crlf, &f), WC_OK);
    ck_assert(f.complete);
    ck_assert_str_eq(f.identity, ID);
    ck_assert_str_eq(f.rows[1], "3,4,5e-3");
    wc_sweepfile_clear(&f);
    /* cut mid-row, and at a row boundary */
    const char *cut = ID "# shard: 1/2 (2 points)\npoint,k,f1_hz\n1,2,3.5\n3,4,5";
    ck_assert_int_eq(parse(cut, &f), WC_OK);
    ck_assert(!f.complete);
    ck_assert_str_eq(f.why, "line 10 is cut short");
    wc_sweepfile_clear(&f);
    const char *rows = ID "# shard: 1/2 (2 points)\npoint,k,f1_hz\n1,2,3.5\n";
    ck_assert_int_eq(parse(rows, &f), WC_OK);
    ck_assert(!f.complete);
    ck_assert_str_eq(f.why, "1 of its 2 rows");
    wc_sweepfile_clear(&f);
    /* a shard with no points is complete */
    const char *none = "# wcfit sweep\n# axes: k=0:1\n# series:\n# points: 3\n# shard: 5/10 (0 points)\npoint,k,f1_hz\n";
    ck_assert_int_eq(parse(none, &f), WC_OK);
    ck_assert(f.complete);
    wc_sweepfile_clear(&f);
    ck_assert_uint_eq(wc_sweepfile_count(5, 1, 2), 2);
    ck_assert_uint_eq(wc_sweepfile_count(3, 5, 10), 0);
    ck_assert_uint_eq(wc_sweepfile_count(187, 0, 4), 47);
}
END_TEST

START_TEST(test_malformed)
{
    static const struct {
        const char *text, *msg;
    } bad[] = {
        {"point,k\n0,1\n", "s.csv:1: not a wcfit sweep file"},
        {ID "point,k\n", "s.csv:7: expected '# shard: I/N (M points)' before"},
        {ID "# shard: 2/2 (1 points)\npoint,k\n", "s.csv:7: bad shard line"},
        {ID "# shard: 0/2 (2 points)\npoint,k\n", "shard point count does not match"},
        {"# wcfit sweep\n# shard: 0/1 (0 points)\npoint,k\n", "no '# points:' line"},
        {ID "# shard: 0/2 (3 points)\nk,point\n", "s.csv:8: expected the header"},
        {ID "# shard: 0/2 (3 points)\npoint,f1_hz,k\n", "s.csv:8: the header does not match the '# axes:' and '# series:' lines (expected 'point,k,f1_hz')"},
        {"# wcfit sweep\n# points: 1\n# shard: 0/1 (1 points)\npoint,k\n", "s.csv:4: the header does not match"},
        {ID "# shard: 0/2 (3 points)\npoint,k,f1_hz\n0,1,1\n4,1,1\n", "s.csv:10: point 4 where point 2 belongs"},
        {ID "# shard: 0/2 (3 points)\npoint,k,f1_hz\n0,1,2,3\n", "s.csv:9: 4 fields where the header has 3"},
        {ID "# shard: 0/2 (3 points)\npoint,k,f1_hz\n0,1\n", "s.csv:9: 2 fields where the header has 3"},
        {ID "# shard: 0/2 (3 points)\npoint,k,f1_hz\n0,nan,1\n", "field 2 'nan' is not a finite number"},
        {ID "# shard: 0/2 (3 points)\npoint,k,f1_hz\n0,,1\n", "field 2 is empty"},
        {ID "# shard: 0/2 (3 points)\npoint,k,f1_hz\nx,1,1\n", "expected a point index"},
        {ID "# shard: 0/1 (5 points)\npoint,k,f1_hz\n0,1,1\n1,1,1\n2,1,1\n3,1,1\n4,1,1\n5,1,1\n",
         "more rows than the shard's points"},
        {ID "# shard: 0/1 (5 points)", "s.csv:7: no header line"},
        /* found by fuzz_sweep: a last identity line without its newline */
        {"# wcfit sweep\n# version: unknown\n# mode", "s.csv:3: no '# shard:' line"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        wc_sweepfile_t f;
        ck_assert_int_eq(parse(bad[i].text, &f), WC_EINPUT);
        ck_assert_msg(strstr(wc_error_message(), bad[i].msg), "case %zu: %s", i,
                      wc_error_message());
    }
}
END_TEST

START_TEST(test_same)
{
    ck_assert_int_eq(wc_sweepfile_same("a", "# x: 1\n# y: 2\n", "b", "# x: 1\n# y: 2\n"),
                     WC_OK);
    ck_assert_int_eq(wc_sweepfile_same("a", "# x: 1\n# y: 2\n", "b", "# x: 1\n# y: 3\n"),
                     WC_EINPUT);
    ck_assert_str_eq(wc_error_message(),
                     "b is another sweep than a: '# y: 3' differs from '# y: 2'");
    ck_assert_int_eq(wc_sweepfile_same("a", "# x: 1\n", "b", "# x: 1\n# y: 3\n"),
                     WC_EINPUT);
    ck_assert_int_eq(wc_sweepfile_same("a", "# x: 1\n# y: 3\n", "b", "# x: 1\n"),
                     WC_EINPUT);
}
END_TEST

Suite *sweepfile_suite(void)
{
    Suite *s = suite_create("sweepfile");
    TCase *tc0 = tcase_create("core");
    tcase_add_test(tc0, test_complete_and_cut);
    tcase_add_test(tc0, test_same);
    suite_add_tcase(s, tc0);
    TCase *tc1 = tcase_create("errors");
    tcase_add_test(tc1, test_malformed);
    suite_add_tcase(s, tc1);
    return s;
}
