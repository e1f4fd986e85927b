/* check_csv.c: wc_shortest, the number format of every written model,
 * sweep identity and CSV value that must read back exactly. */
#include <check.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "csv.h"
#include "suites.h"

START_TEST(test_shortest_examples)
{
    static const struct {
        double v;
        const char *text;
    } cases[] = {
        {6.94, "6.94"},        {0.005, "0.005"},   {60, "60"},
        {183200, "183200"},    {53640, "53640"},   {10000, "10000"},
        {1e6, "1e+06"},        {3e5, "3e+05"},     {-60, "-60"},
        {1e-4, "0.0001"},      {2.5e-7, "2.5e-07"}, {0, "0"},
        {1234567.5, "1234567.5"}, {1e15, "1e+15"}, {0.1 + 0.2, "0.30000000000000004"},
    };
    char buf[32];
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++)
        ck_assert_str_eq(wc_shortest(buf, cases[i].v), cases[i].text);
}
END_TEST

/* every value reads back exactly, and no decimal with fewer significant
 * digits does (fixed seed) */
START_TEST(test_shortest_round_trip)
{
    char buf[32], shorter[400];
    srand(2026);
    for (int i = 0; i < 20000; i++) {
        double m = (double) rand() / RAND_MAX, e = (double) (rand() % 40 - 20);
        double v = (i % 3 == 0) ? floor(m * pow(10, fabs(e))) : m * pow(10, e);
        wc_shortest(buf, v);
        ck_assert_msg(strtod(buf, NULL) == v, "%.17g printed as %s", v, buf);
        size_t digits = 0; /* significant: from the first nonzero one */
        for (const char *p = buf; *p && *p != 'e'; p++)
            digits += (digits || (*p >= '1' && *p <= '9')) && *p >= '0' && *p <= '9';
        if (!strchr(buf, 'e') && v == floor(v))
            continue; /* plain whole numbers carry trailing zeros */
        if (digits > 1) {
            snprintf(shorter, sizeof shorter, "%.*g", (int) digits - 1, v);
            ck_assert_msg(strtod(shorter, NULL) != v, "%.17g: %s also reads back", v, shorter);
        }
    }
}
END_TEST

/* wc_format_g against snprintf's %.*g, character for character: random bit
 * patterns, values in every decade from 1e-30 to 1e30, whole numbers,
 * binary ties (0.125 at 2 digits), values that round up a digit
 * (9.9999999999996 at 12), at 1, 2, 6, 12, 15 and 17 digits. */
START_TEST(test_format_g)
{
    const int precs[] = {1, 2, 6, 12, 15, 17};
    unsigned long long x = 88172645463325252ULL; /* xorshift64, fixed seed */
    char a[32], b[32];
    size_t n = 0;
    for (int i = 0; i < 60000; i++) {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        double v;
        switch (i % 5) {
        case 0: /* any finite bit pattern */
            memcpy(&v, &x, sizeof v);
            if (!isfinite(v))
                continue;
            break;
        case 1: /* every decade */
            v = ((double) (x >> 11) / 9007199254740992.0) * pow(10, (double) (i % 61) - 30);
            break;
        case 2: /* whole numbers, and halves */
            v = (double) (x % 2000000001ULL) - 1e9 + (i % 3 == 0 ? 0.5 : 0);
            break;
        case 3: /* short decimals: ties in decimal, not in binary */
            v = (double) (x % 100000) / pow(10, (double) (i % 9));
            break;
        default: /* just below a power of ten */
            v = pow(10, (double) (i % 41) - 20) * (1 - (double) (x % 1000) * 1e-16);
        }
        for (size_t k = 0; k < sizeof precs / sizeof *precs; k++) {
            snprintf(b, sizeof b, "%.*g", precs[k], v);
            wc_format_g(a, v, precs[k]);
            ck_assert_msg(strcmp(a, b) == 0, "%.17g at %d digits: %s, snprintf %s", v, precs[k],
                          a, b);
            n++;
        }
    }
    const double fixed[] = {0, -0.0, 0.125, 2.5, 1e6, 1e-5, 1e-4, 123456789012.5, 1e12, 1e15,
                            9.9999999999996, 0.00012345, -4.94386460989, 5e-324, 1.7976931348623157e308};
    for (size_t i = 0; i < sizeof fixed / sizeof *fixed; i++)
        for (size_t k = 0; k < sizeof precs / sizeof *precs; k++) {
            snprintf(b, sizeof b, "%.*g", precs[k], fixed[i]);
            ck_assert_str_eq(wc_format_g(a, fixed[i], precs[k]), b);
        }
    ck_assert_str_eq(wc_format_g(a, NAN, 12), "nan");
    ck_assert_str_eq(wc_format_g(a, -INFINITY, 12), "-inf");
    fprintf(stderr, "csv: wc_format_g equals snprintf in %zu cases\n", n);
}
END_TEST

Suite *csv_suite(void)
{
    Suite *s = suite_create("csv");
    TCase *tc0 = tcase_create("core");
    tcase_add_test(tc0, test_shortest_examples);
    tcase_add_test(tc0, test_shortest_round_trip);
    tcase_add_test(tc0, test_format_g);
    suite_add_tcase(s, tc0);
    return s;
}
