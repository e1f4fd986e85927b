/* units.c: the units recordings are written in, and their factors to SI
 * (see recording.h's wc_units_lookup): g is the standard acceleration of
 * gravity, 9.80665 m/s^2 exactly (CGPM 1901; ISO 80000-3); the inch and
 * the foot are 0.0254 m and 0.3048 m exactly (the 1959 international
 * yard). */
#include <ctype.h>
#include <string.h>

#include "error.h"
#include "recording.h"
#include "recording_internal.h"

void wci_norm_units(const char *u, char *out, size_t size)
{
    size_t k = 0;
    for (const unsigned char *p = (const unsigned char *) u; *p && k + 3 < size; p++) {
        if (isspace(*p))
            continue;
        if (p[0] == 0xC2 && p[1] == 0xB2) { /* ² */
            out[k++] = '^';
            out[k++] = '2';
            p++;
        } else if ((p[0] == 0xC2 && p[1] == 0xB5) || (p[0] == 0xCE && p[1] == 0xBC)) {
            out[k++] = 'u'; /* µ, μ */
            p++;
        } else if (p[0] == '*' && p[1] == '*') {
            out[k++] = '^';
            p++;
        } else {
            out[k++] = (char) tolower(*p);
        }
    }
    out[k] = '\0';
    char *sec;
    while ((sec = strstr(out, "sec")) != NULL)
        memmove(sec + 1, sec + 3, strlen(sec + 3) + 1);
    size_t n = strlen(out);
    if (n >= 3 && strcmp(out + n - 3, "/s2") == 0 && n + 1 < size)
        strcpy(out + n - 1, "^2");
}

static const struct {
    const char *name;
    wc_rec_quantity_t q;
    double scale;
} units_table[] = {
    {"m/s^2", WC_REC_ACCELERATION, 1},      {"m/s/s", WC_REC_ACCELERATION, 1},
    {"ms^-2", WC_REC_ACCELERATION, 1},      {"m*s^-2", WC_REC_ACCELERATION, 1},
    {"m.s^-2", WC_REC_ACCELERATION, 1},     {"ms-2", WC_REC_ACCELERATION, 1},
    {"m.s-2", WC_REC_ACCELERATION, 1},      {"g", WC_REC_ACCELERATION, 9.80665},
    {"gn", WC_REC_ACCELERATION, 9.80665},   {"mg", WC_REC_ACCELERATION, 9.80665e-3},
    {"mm/s^2", WC_REC_ACCELERATION, 1e-3},  {"cm/s^2", WC_REC_ACCELERATION, 1e-2},
    {"gal", WC_REC_ACCELERATION, 1e-2},     {"ft/s^2", WC_REC_ACCELERATION, 0.3048},
    {"in/s^2", WC_REC_ACCELERATION, 0.0254}, {"m", WC_REC_DISPLACEMENT, 1},
    {"mm", WC_REC_DISPLACEMENT, 1e-3},      {"cm", WC_REC_DISPLACEMENT, 1e-2},
    {"um", WC_REC_DISPLACEMENT, 1e-6},      {"in", WC_REC_DISPLACEMENT, 0.0254},
    {"ft", WC_REC_DISPLACEMENT, 0.3048},
};

int wc_units_lookup(const char *u, wc_rec_quantity_t *q, double *scale, const char **si)
{
    char n[64];
    wci_norm_units(u, n, sizeof n);
    for (size_t i = 0; i < sizeof units_table / sizeof units_table[0]; i++)
        if (strcmp(n, units_table[i].name) == 0) {
            *q = units_table[i].q;
            *scale = units_table[i].scale;
            *si = *q == WC_REC_DISPLACEMENT ? "m" : "m/s^2";
            return WC_OK;
        }
    return wc_error(WC_EINPUT, "unknown units '%.32s' (known: acceleration in m/s^2, g, mg, "
                    "mm/s^2, cm/s^2, ft/s^2, in/s^2; displacement in m, mm, cm, um, in, ft)", u);
}

int wci_units_same(const char *a, const char *b)
{
    wc_rec_quantity_t qa, qb;
    double sa, sb;
    const char *si;
    int ok = wc_units_lookup(a, &qa, &sa, &si) == WC_OK && wc_units_lookup(b, &qb, &sb, &si) == WC_OK;
    wc_error_clear();
    return ok && qa == qb && sa == sb;
}

/* Time units: s, ms, us into the factor to seconds; 0 if not one. */
double wci_time_scale(const char *u)
{
    char n[32];
    wci_norm_units(u, n, sizeof n);
    if (strcmp(n, "s") == 0)
        return 1;
    if (strcmp(n, "ms") == 0)
        return 1e-3;
    if (strcmp(n, "us") == 0)
        return 1e-6;
    return 0;
}

