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

#include <float.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

/* The kernels (the loops of passes 1 and 2) are compiled twice, for AVX2 and
 * for the x86-64 baseline, and the dynamic loader picks the one the CPU runs
 * (GCC function multiversioning, an ifunc). Both do the same IEEE operations
 * in the same order (AVX2 has no fused multiply-add, and -ffp-contract=off
 * forbids contraction anyway), so their results are the same bits; only the
 * vector width differs. Elsewhere (other compilers, targets, or
 * -DKTC_NO_MULTIVERSION) one baseline version is built. */
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__) && \
    !defined(KTC_NO_MULTIVERSION)
#define KTC_KERNEL __attribute__((target_clones("avx2", "default")))
#else
#define KTC_KERNEL
#endif

/* The loops below are written so that GCC vectorises them at -O2 with
 * -fvect-cost-model=dynamic (closures-c/Makefile): 64-bit integer lanes
 * beside the double lanes, no early exit. */

/* bit pattern of a double */
static inline uint64_t ktc_bits(double x)
{
    uint64_t u;
    memcpy(&u, &x, sizeof u);
    return u;
}

/* Domain check of one value against [lo, hi), 0 <= lo < hi <= inf, in the
 * bit patterns: for non-negative doubles the order of the bit patterns is the
 * order of the values (NaNs with the sign bit clear sort above +inf,
 * everything with the sign bit set sorts above them). With
 * a = bits(x) - bits(lo) and D = bits(hi) - bits(lo) < 2^63, x is in
 * [lo, hi) exactly when a < D, i.e. when a - D has the top bit set and a has
 * it clear: the top bit of the returned word is set when x is outside (or
 * is -0.0, which the checked loop accepts). No floating-point operation, so
 * no exception whatever x is. */
typedef struct ktc_range {
    uint64_t L, D;
} ktc_range;

static inline ktc_range ktc_range_of(double lo, double hi)
{
    const ktc_range r = {ktc_bits(lo), ktc_bits(hi) - ktc_bits(lo)};
    return r;
}

static inline uint64_t ktc_outside(double x, ktc_range r)
{
    const uint64_t a = ktc_bits(x) - r.L;
    return ~(a - r.D) | a;
}

/* Top bit set when v is NaN or +-inf: the exponent field is all ones exactly
 * when adding one to it carries into the sign bit. */
static inline uint64_t ktc_nonfinite(double v)
{
    return (ktc_bits(v) & 0x7FF0000000000000u) + 0x0010000000000000u;
}

/* whether an accumulated word (OR of the above) flags anything */
static inline int ktc_flagged(uint64_t acc)
{
    return (int)(acc >> 63);
}

/* Nonzero if some x[i] may lie outside [lo, hi); 0 means every x[i] is in it. */
static inline int ktc_any_outside(const double *x, size_t n, double lo, double hi)
{
    const ktc_range r = ktc_range_of(lo, hi);
    uint64_t bad = 0;
    for (size_t i = 0; i < n; ++i)
        bad |= ktc_outside(x[i], r);
    return ktc_flagged(bad);
}

/* Nonzero if some x[i] is NaN or +-inf. */
static inline int ktc_any_nonfinite(const double *x, size_t n)
{
    uint64_t bad = 0;
    for (size_t i = 0; i < n; ++i)
        bad |= ktc_nonfinite(x[i]);
    return ktc_flagged(bad);
}

/* Pass 1 for a particle property of the array forms (ktc_cell_props): nonzero
 * when some x[i * s], i < n, is outside (0, inf), the domain of a diameter or
 * a density (stride 0: the one value x[0], when n > 0). */
static inline int ktc_props_bad(size_t n, const double *x, size_t s)
{
    const ktc_range rp = ktc_range_of(DBL_TRUE_MIN, INFINITY);
    uint64_t bad = 0;
    const size_t m = s ? n : (n > 0);
    for (size_t i = 0; i < m; ++i)
        bad |= ktc_outside(x[i * s], rp);
    return ktc_flagged(bad);
}

#endif
