/* Internal helpers shared by the closures-c sources (not installed). */
#ifndef KTC_INTERNAL_H
#define KTC_INTERNAL_H

#include <math.h>
#include <stddef.h>
#include "ktc/status.h"
#include "ktc/particle.h"

#define KTC_SQRT_PI 1.7724538509055160273
#define KTC_PI 3.14159265358979323846

/* Return status s from the enclosing function when cond is false. */
#define KTC_REQUIRE(cond, s) \
    do {                     \
        if (!(cond))         \
            return (s);      \
    } while (0)

/* Finite check: NaN and +-inf are rejected with KTC_ENAN. */
#define KTC_FINITE(x) KTC_REQUIRE(isfinite(x), KTC_ENAN)

/* A computed result must be finite, otherwise KTC_ERANGE. */
#define KTC_RESULT(x) KTC_REQUIRE(isfinite(x), KTC_ERANGE)

static inline int ktc_check_e(double e)
{
    KTC_FINITE(e);
    KTC_REQUIRE(e > 0.0 && e <= 1.0, KTC_EREST);
    return KTC_OK;
}

static inline int ktc_check_d(double d)
{
    KTC_FINITE(d);
    KTC_REQUIRE(d > 0.0, KTC_EDIAM);
    return KTC_OK;
}

static inline int ktc_check_pos(double x)
{
    KTC_FINITE(x);
    KTC_REQUIRE(x > 0.0, KTC_EDENS);
    return KTC_OK;
}

static inline int ktc_check_T(double T)
{
    KTC_FINITE(T);
    KTC_REQUIRE(T >= 0.0, KTC_ETEMP);
    return KTC_OK;
}

static inline int ktc_check_eps01(double eps)
{
    KTC_FINITE(eps);
    KTC_REQUIRE(eps >= 0.0 && eps < 1.0, KTC_EEPS);
    return KTC_OK;
}

/* Store v in *p when p is not NULL. */
static inline void ktc_put(double *p, double v)
{
    if (p)
        *p = v;
}

/* The diameter and the density of cell i of an array form (ktc_cell_props). */
static inline double ktc_cell_d(const ktc_cell_props *pp, size_t i)
{
    return pp->d[i * pp->stride];
}

static inline double ktc_cell_rho(const ktc_cell_props *pp, size_t i)
{
    return pp->rho_s[i * pp->stride];
}

/* Report the first failing index of an array call. */
static inline int ktc_array_fail(int st, size_t i, size_t *ibad)
{
    if (ibad)
        *ibad = i;
    return st;
}

#endif
