/* Helpers for the array forms (not installed).
 *
 * Every array form of closures-c runs in up to three passes:
 *   1. a domain check of the inputs: branch-free integer arithmetic on the bit
 *      patterns, so it raises no floating-point exception whatever the input
 *      (NaN, inf, negative) and the compiler vectorises it;
 *   2. if the check passed, a branch-free arithmetic loop over the same
 *      static inline formula as the scalar form (so scalar and array results
 *      are bit-identical), followed by a finiteness check of the results
 *      (integer arithmetic again);
 *   3. only if pass 1 or 2 found something, the checked cell-by-cell loop of
 *      the scalar form, which is authoritative: it returns the status and the
 *      index of the first bad cell, or KTC_OK.
 * The checks of passes 1 and 2 may be conservative (a cell they reject that
 * is in fact valid, such as eps = -0.0, only costs the slow loop); they never
 * accept an invalid cell. */
#ifndef KTC_KERNELS_H
#define KTC_KERNELS_H

#include <stddef.h>
#include <stdint.h>
#include <string.h>

/* bit pattern of a double */
static inline uint64_t ktc_bits(double x)
{
    uint64_t u;
    memcpy(&u, &x, sizeof u);
    return u;
}

/* Nonzero if some x[i] may lie outside [lo, hi); 0 means every x[i] is in it
 * (so none is NaN, and none is inf unless hi is). Requires 0 <= lo < hi <= inf.
 * For non-negative doubles the order of the bit patterns is the order of the
 * values (NaNs with the sign bit clear sort above +inf; everything with the
 * sign bit set sorts above them). With a = bits(x) - bits(lo) and
 * D = bits(hi) - bits(lo) < 2^63, x is in [lo, hi) exactly when a < D, i.e.
 * when a - D has the top bit set and a has it clear. (-0.0 is rejected here:
 * the checked loop accepts it.) */
static inline int ktc_any_outside(const double *restrict x, size_t n, double lo, double hi)
{
    const uint64_t L = ktc_bits(lo), D = ktc_bits(hi) - L;
    uint64_t bad = 0;
    for (size_t i = 0; i < n; ++i) {
        const uint64_t a = ktc_bits(x[i]) - L;
        bad |= ~(a - D) | a;
    }
    return (int)(bad >> 63);
}

/* Nonzero if some x[i] is NaN or +-inf: the exponent field is all ones
 * exactly when adding one to it carries into the sign bit. */
static inline int ktc_any_nonfinite(const double *restrict x, size_t n)
{
    uint64_t bad = 0;
    for (size_t i = 0; i < n; ++i)
        bad |= (ktc_bits(x[i]) & 0x7FF0000000000000u) + 0x0010000000000000u;
    return (int)(bad >> 63);
}

#endif
