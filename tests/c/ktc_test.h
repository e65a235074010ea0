/* Minimal test harness for closures-c: every check prints one line,
 * "PASS <suite>/<name>" or "FAIL <suite>/<name>: <detail>", and
 * ktc_test_done() returns non-zero if anything failed. */
#ifndef KTC_TEST_H
#define KTC_TEST_H

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "ktc/ktc.h"

#ifndef KTC_PP
/* Cell properties (ktc_cell_props) of one diameter d and density rho for
 * every cell (stride 0); _D and _RHO leave the member the call does not read NULL. */
#define KTC_PP(d, rho) (&(const ktc_cell_props){(const double[]){(d)}, (const double[]){(rho)}, 0})
#define KTC_PP_D(d) (&(const ktc_cell_props){(const double[]){(d)}, NULL, 0})
#define KTC_PP_RHO(rho) (&(const ktc_cell_props){NULL, (const double[]){(rho)}, 0})
#endif

static const char *ktc_test_suite = "?";
static int ktc_test_npass, ktc_test_nfail;

static inline void ktc_test_result(int ok, const char *name, const char *detail)
{
    const char *pre = getenv("KTC_TEST_PREFIX"); /* e.g. "asan:" for the sanitizer build */
    if (!pre)
        pre = "";
    if (ok) {
        ktc_test_npass++;
        printf("PASS %s%s/%s\n", pre, ktc_test_suite, name);
    } else {
        ktc_test_nfail++;
        printf("FAIL %s%s/%s: %s\n", pre, ktc_test_suite, name, detail);
    }
}

static inline void check_true(const char *name, int cond)
{
    ktc_test_result(cond, name, "condition false");
}

/* |got - want| <= rtol |want| (want != 0) or <= rtol (want == 0) */
static inline void check_rel(const char *name, double got, double want, double rtol)
{
    char buf[256];
    double err = want != 0.0 ? fabs(got - want) / fabs(want) : fabs(got);
    int ok = isfinite(got) && err <= rtol;
    snprintf(buf, sizeof buf, "got %.17g want %.17g rel.err %.3g > %.3g", got, want, err, rtol);
    ktc_test_result(ok, name, buf);
}

static inline void check_status(const char *name, int got, int want)
{
    char buf[256];
    snprintf(buf, sizeof buf, "status %s (%s), want %s", ktc_status_name(got), ktc_strerror(got),
             ktc_status_name(want));
    ktc_test_result(got == want, name, buf);
}

static inline void check_bits(const char *name, const double *a, const double *b, size_t n)
{
    ktc_test_result(memcmp(a, b, n * sizeof(double)) == 0, name, "array and scalar forms differ");
}

/* Central finite difference of f at x with step h*max(|x|,scale); compares to dfdx. */
static inline void check_fd(const char *name, double (*f)(double, void *), void *ctx, double x,
                     double dfdx, double rtol)
{
    double h = 1e-6 * fmax(fabs(x), 1e-3);
    double fd = (f(x + h, ctx) - f(x - h, ctx)) / (2.0 * h);
    check_rel(name, dfdx, fd, rtol);
}

static inline int ktc_test_done(void)
{
    printf("# %s: %d passed, %d failed\n", ktc_test_suite, ktc_test_npass, ktc_test_nfail);
    return ktc_test_nfail ? 1 : 0;
}

#endif
