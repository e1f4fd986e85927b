/* check_sha256.c: SHA-256 against the FIPS 180-4 example vectors (NIST
 * "Examples with intermediate values", SHA256.pdf) and one million 'a's. */
#include <check.h>
#include <string.h>

#include "sha256.h"
#include "suites.h"

static void digest(const char *text, size_t len, size_t chunk, char hex[65])
{
    wc_sha256_t s;
    wc_sha256_init(&s);
    for (size_t i = 0; i < len; i += chunk)
        wc_sha256_update(&s, text + i, len - i < chunk ? len - i : chunk);
    wc_sha256_hex(&s, hex);
}

START_TEST(test_vectors)
{
    static const struct {
        const char *text, *hex;
    } v[] = {
        {"", "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855"},
        {"abc", "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"},
        {"abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq",
         "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1"},
        {"abcdefghbcdefghicdefghijdefghijkefghijklfghijklmghijklmnhijklmnoijklmnopjklmnopqklmnopqrlmnopqrsmnopqrstnopqrstu",
         "cf5b16a778af8380036ce59e7b0492370b249b11e8f07a51afac45037afee9d1"},
    };
    char hex[65];
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++)
        for (size_t chunk = 1; chunk <= 129; chunk += 64) { /* any split */
            digest(v[i].text, strlen(v[i].text), chunk, hex);
            ck_assert_str_eq(hex, v[i].hex);
        }
}
END_TEST

START_TEST(test_million_a)
{
    static char a[1000000];
    char hex[65];
    memset(a, 'a', sizeof a);
    digest(a, sizeof a, 4096, hex);
    ck_assert_str_eq(hex, "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}
END_TEST

Suite *sha256_suite(void)
{
    Suite *s = suite_create("sha256");
    TCase *tc0 = tcase_create("core");
    tcase_add_test(tc0, test_vectors);
    suite_add_tcase(s, tc0);
    TCase *tc1 = tcase_create("limits");
    tcase_add_test(tc1, test_million_a);
    suite_add_tcase(s, tc1);
    return s;
}
