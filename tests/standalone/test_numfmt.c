/* rs_format_g10 (standalone/src/numfmt.c) against snprintf's "%.10g": byte
 * for byte on random doubles of every magnitude (random significands and
 * exponents, including subnormals), on decimal-looking values (n / 10^k,
 * the values a profile holds most), on exact ties of the tenth digit (which
 * take the fallback), on the powers of ten and their neighbours (where the
 * exponent estimate is off by one) and on 0, -0, inf and nan. Prints one
 * PASS or FAIL line and exits non-zero on a mismatch. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "numfmt.h"

static uint64_t rng = 0x9E3779B97F4A7C15ULL;
static uint64_t next(void)
{
    /* xorshift64* */
    rng ^= rng >> 12;
    rng ^= rng << 25;
    rng ^= rng >> 27;
    return rng * 2685821657736338717ULL;
}

static long checked, bad;

static void check(double v)
{
    char a[64], b[64];
    const int na = rs_format_g10(v, a, sizeof a);
    const int nb = snprintf(b, sizeof b, "%.10g", v);
    ++checked;
    if (na != nb || strcmp(a, b)) {
        if (bad < 10)
            fprintf(stderr, "  %a: got '%s' (%d), snprintf '%s' (%d)\n", v, a, na, b, nb);
        ++bad;
    }
}

int main(void)
{
    const double special[] = {0.0, -0.0, INFINITY, -INFINITY, NAN, 1.0, -1.0, 0.5, 1e-300, 5e-324,
                              1.7976931348623157e308, 2.2250738585072014e-308, 9999999999.5, 999999999.95,
                              0.00001, 0.0001, 0.00009999999999, 1e10, 9999999999, 12345678905, 0.1, 0.3};
    for (size_t k = 0; k < sizeof special / sizeof special[0]; ++k)
        check(special[k]);
    /* random bit patterns: every exponent */
    for (int k = 0; k < 400000; ++k) {
        uint64_t u = next();
        double v;
        memcpy(&v, &u, sizeof v);
        check(v);
    }
    /* the magnitudes of a profile (1e-30 .. 1e30), random significands */
    for (int k = 0; k < 400000; ++k) {
        const double m = 1.0 + (double)(next() >> 11) * 0x1p-53;
        check((next() & 1 ? -1 : 1) * ldexp(m, (int)(next() % 200) - 100));
    }
    /* decimal-looking values and ties of the tenth digit */
    for (int k = 0; k < 200000; ++k) {
        const double n = (double)(next() % 100000000000ULL);
        const int e = (int)(next() % 40) - 25;
        check(n * pow(10.0, e));
        check(n / pow(10.0, -e));
        check((n + 0.5) * pow(10.0, e));
    }
    /* powers of ten and their neighbours */
    for (int e = -320; e <= 308; ++e) {
        const double p = pow(10.0, e);
        check(p);
        check(nextafter(p, 0.0));
        check(nextafter(p, INFINITY));
        check(p * (1 - 5e-11));
        check(p * (1 + 5e-11));
        check(-p);
    }
    if (bad) {
        printf("FAIL standalone/numfmt: %ld of %ld numbers differ from snprintf's %%.10g\n", bad, checked);
        return 1;
    }
    printf("PASS standalone/numfmt (%ld numbers equal snprintf's %%.10g)\n", checked);
    return 0;
}
