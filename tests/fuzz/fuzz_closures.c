/* libFuzzer target for the closure API (closures-c).
 *
 * The input is read as a sequence of records; each record picks one of the
 * public evaluation functions (table in tests/c/ktc_calls.h), a model selector
 * (unknown selectors included) and every argument, then checks the contract
 * of ktc/status.h on the scalar and the array form: a documented status,
 * KTC_OK only with finite outputs and finite arguments, KTC_ENAN only for a
 * non-finite argument, and the array form equal to the scalar form (status,
 * first failing index, bits). A violation aborts (a crash for libFuzzer).
 *
 * Record layout: byte 0 function, byte 1 model, then per argument one tag
 * byte t:
 *   t % 4 == 0  the next 8 bytes are the double (raw bits)
 *   t % 4 == 1  a special value: special[(t / 4) % NSPECIAL]
 *   t % 4 == 2  the nominal value times 2^(s / 4), s the next byte as int8
 *   t % 4 == 3  the nominal value
 * Missing bytes give the nominal value. */
#include <float.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "ktc_calls.h"

static const double special[] = {
    NAN, INFINITY, -INFINITY, 0.0, -0.0, DBL_TRUE_MIN, -DBL_TRUE_MIN, DBL_MIN, 1e-300,
    1e-150, 1e-30, 1e-10, 1e-5, 0.5, 0.9999999999999999, 1.0, 1.0000000000000002, -1.0,
    1e5, 1e30, 1e150, 1e300, DBL_MAX, -DBL_MAX, 0.645, 0.64499999999999991, 0.8, 1000.0,
    11.1, 2.0, 3.0, 1e-3,
};
#define NSPECIAL (sizeof special / sizeof special[0])

typedef struct reader {
    const uint8_t *p;
    size_t n;
} reader;

static int rd_byte(reader *r, uint8_t *b)
{
    if (!r->n)
        return 0;
    *b = *r->p++;
    r->n--;
    return 1;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    reader r = {data, size};
    uint8_t fb, mb;
    int records = 0;
    while (records++ < 64 && rd_byte(&r, &fb) && rd_byte(&r, &mb)) {
        const kc_case *c = &kc_cases[fb % KC_NCASES];
        int model;
        if (c->nmodels > 1 && !c->flag)
            model = (int)(mb % (uint8_t)(c->nmodels + 2)) - 1; /* -1 .. nmodels */
        else
            model = mb % c->nmodels;
        double a[KC_MAXARG];
        memcpy(a, c->nom, sizeof a);
        for (int k = 0; k < c->nargs; ++k) {
            uint8_t t, s;
            if (!rd_byte(&r, &t))
                break;
            switch (t % 4) {
            case 0:
                if (r.n >= 8) {
                    memcpy(&a[k], r.p, 8);
                    r.p += 8;
                    r.n -= 8;
                }
                break;
            case 1:
                a[k] = special[(t / 4) % NSPECIAL];
                break;
            case 2:
                if (rd_byte(&r, &s))
                    a[k] = ldexp(c->nom[k], (int8_t)s / 4);
                break;
            default:
                break;
            }
        }
        char msg[1024];
        if (kc_check(c, a, model, 0, msg, sizeof msg)) {
            fprintf(stderr, "contract violated: %s\n", msg);
            abort();
        }
    }
    return 0;
}
