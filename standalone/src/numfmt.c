/* printf's "%.10g" without printf's cost, for the rows of profiles.csv.
 *
 * glibc formats a double exactly (multiple-precision arithmetic), a sizeable
 * part of a riser1d run (docs/solver-choices.md). Here the ten significant digits come from one
 * multiplication in long double (64-bit significand, exact powers of ten up
 * to 10^27): the scaled value y = |v| 10^(9 - X) in [1e9, 1e10) carries an
 * error below 1e10 * 2^-63 ~ 1.1e-9 (one rounding of the product or
 * quotient), so its rounding to an integer is the exact one unless y lies
 * within 1e-6 of a half; those values, the ones whose power of ten is not
 * exact in long double, and non-finite ones go to snprintf itself. The
 * layout is C11's %g (7.21.6.1): style e if X < -4 or X >= 10, else style f,
 * trailing zeros and a trailing point removed; the exponent has at least
 * two digits. The result is byte for byte snprintf's (tested on random
 * doubles of every range: tests/standalone/test_numfmt.c). */
#include "numfmt.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

/* 10^k, exact in long double for 0 <= k <= 27 (5^27 < 2^64) */
static long double pow10_exact(int k)
{
    long double p = 1.0L;
    for (int i = 0; i < k; ++i)
        p *= 10.0L;
    return p;
}

static int fallback(double v, char *out, size_t len)
{
    const int n = snprintf(out, len, "%.10g", v);
    return n < 0 ? 0 : (size_t)n < len ? n : (int)len - 1;
}

int rs_format_g10(double v, char *out, size_t len)
{
    if (len < RS_G10_MAX || !isfinite(v) || LDBL_MANT_DIG < 64 || v == 0.0)
        return fallback(v, out, len);
    const double a = fabs(v);
    /* X: the decimal exponent after rounding to 10 digits, first estimated */
    int X = (int)floor(log10(a));
    unsigned long long D = 0;
    for (int pass = 0; pass < 3; ++pass) {
        const int k = 9 - X;
        if (k > 27 || k < -27)
            return fallback(v, out, len);
        const long double y = k >= 0 ? (long double)a * pow10_exact(k) : (long double)a / pow10_exact(-k);
        if (y < 1e9L) {
            X -= 1;
            continue;
        }
        if (y >= 1e10L) {
            X += 1;
            continue;
        }
        const long double fl = floorl(y), fr = y - fl;
        if (fabsl(fr - 0.5L) < 1e-6L)
            return fallback(v, out, len);
        D = (unsigned long long)fl + (fr > 0.5L ? 1u : 0u);
        if (D == 10000000000ULL) {
            D = 1000000000ULL;
            X += 1;
        }
        break;
    }
    if (D == 0)
        return fallback(v, out, len);
    char dig[10];
    for (int i = 9; i >= 0; --i) {
        dig[i] = (char)('0' + (int)(D % 10u));
        D /= 10u;
    }
    int nd = 10; /* significant digits after removing trailing zeros */
    while (nd > 1 && dig[nd - 1] == '0')
        --nd;
    char *p = out;
    if (v < 0)
        *p++ = '-';
    if (X < -4 || X >= 10) {
        *p++ = dig[0];
        if (nd > 1) {
            *p++ = '.';
            memcpy(p, dig + 1, (size_t)(nd - 1));
            p += nd - 1;
        }
        *p++ = 'e';
        *p++ = X < 0 ? '-' : '+';
        const int ax = X < 0 ? -X : X;
        if (ax >= 100)
            *p++ = (char)('0' + ax / 100);
        *p++ = (char)('0' + ax / 10 % 10);
        *p++ = (char)('0' + ax % 10);
    } else if (X >= 0) {
        memcpy(p, dig, (size_t)X + 1);
        p += X + 1;
        if (nd > X + 1) {
            *p++ = '.';
            memcpy(p, dig + X + 1, (size_t)(nd - X - 1));
            p += nd - X - 1;
        }
    } else {
        *p++ = '0';
        *p++ = '.';
        for (int i = 0; i < -X - 1; ++i)
            *p++ = '0';
        memcpy(p, dig, (size_t)nd);
        p += nd;
    }
    *p = 0;
    return (int)(p - out);
}
