/* Radial distribution functions: see ktc/radial.h for formulas and sources. */
#include <string.h>
#include "ktc/radial.h"
#include "internal.h"

void ktc_radial_params_default(ktc_radial_params *p)
{
    if (!p)
        return;
    p->model = KTC_RADIAL_LUN_SAVAGE;
    p->eps_max = 0.645;
    p->eps_min_friction = 0.5;
}

int ktc_radial_params_check(const ktc_radial_params *p)
{
    KTC_REQUIRE(p != NULL, KTC_EARG);
    KTC_FINITE(p->eps_max);
    KTC_REQUIRE(p->eps_max > 0.0 && p->eps_max < 1.0, KTC_EPARAM);
    switch (p->model) {
    case KTC_RADIAL_FOAM_SINCLAIR_JACKSON:
        KTC_FINITE(p->eps_min_friction);
        KTC_REQUIRE(p->eps_min_friction > 0.0 && p->eps_min_friction < p->eps_max,
                    KTC_EPARAM);
        return KTC_OK;
    case KTC_RADIAL_LUN_SAVAGE:
    case KTC_RADIAL_FOAM_CARNAHAN_STARLING:
    case KTC_RADIAL_FOAM_LUN_SAVAGE:
        return KTC_OK;
    }
    return KTC_EMODEL;
}

static int radial_eval(const ktc_radial_params *p, double eps, double *g0, double *dg0)
{
    KTC_FINITE(eps);
    KTC_REQUIRE(eps >= 0.0, KTC_EEPS);
    const double am = p->eps_max;
    double g = 0.0, gp = 0.0;
    switch (p->model) {
    /* each output is computed only when it is asked for (array calls for g0
     * alone are the common case in the OpenFOAM shim) */
    case KTC_RADIAL_LUN_SAVAGE:
    case KTC_RADIAL_FOAM_LUN_SAVAGE: {
        KTC_REQUIRE(eps < am, KTC_EEPS);
        const double base = 1.0 - eps / am;
        if (g0)
            g = pow(base, -2.5 * am);
        if (dg0)
            gp = 2.5 * pow(base, -2.5 * am - 1);
        break;
    }
    case KTC_RADIAL_FOAM_CARNAHAN_STARLING: {
        KTC_REQUIRE(eps < 1.0, KTC_EEPS);
        const double s = 1.0 - eps;
        if (g0)
            g = 1.0 / s + 3.0 * eps / (2.0 * (s * s)) + (eps * eps) / (2.0 * (s * s * s));
        if (dg0)
            gp = 2.5 / (s * s) + 4.0 * eps / (s * s * s) + 1.5 * (eps * eps) / ((s * s) * (s * s));
        break;
    }
    case KTC_RADIAL_FOAM_SINCLAIR_JACKSON: {
        const double amf = p->eps_min_friction;
        if (g0)
            g = 1.0 / (1.0 - cbrt(fmin(eps, amf) / am));
        if (dg0) {
            const double x = cbrt(fmin(fmax(eps, 1e-3), amf) / am);
            const double t = x - x * x;
            gp = (1.0 / (3 * am)) / (t * t);
        }
        break;
    }
    default:
        return KTC_EMODEL;
    }
    KTC_RESULT(g);
    KTC_RESULT(gp);
    ktc_put(g0, g);
    ktc_put(dg0, gp);
    return KTC_OK;
}

int ktc_radial_g0(const ktc_radial_params *p, double eps, double *g0, double *dg0)
{
    int st = ktc_radial_params_check(p);
    if (st)
        return st;
    return radial_eval(p, eps, g0, dg0);
}

int ktc_radial_g0_array(const ktc_radial_params *p, size_t n, const double *eps,
                        double *g0, double *dg0, size_t *ibad)
{
    int st = ktc_radial_params_check(p);
    if (st)
        return ktc_array_fail(st, 0, ibad);
    KTC_REQUIRE(n == 0 || eps != NULL, KTC_EARG);
    /* fast path for one output (the OpenFOAM shim's calls): the same
     * expressions as radial_eval without per-cell branches; any invalid input
     * or non-finite result falls back to the checked loop, which reports the
     * status and the first bad index */
    if ((g0 == NULL) != (dg0 == NULL)) {
        /* Invalid cells are evaluated at a safe stand-in value and flagged, and
         * all comparisons are the quiet ones: no floating-point exception is
         * raised (OpenFOAM traps FE_INVALID). */
        const double am = p->eps_max, amf = p->eps_min_friction;
        double *out = g0 ? g0 : dg0;
        int ok = 1;
        switch (p->model) {
        case KTC_RADIAL_LUN_SAVAGE:
        case KTC_RADIAL_FOAM_LUN_SAVAGE:
            for (size_t i = 0; i < n; ++i) {
                const int valid = isgreaterequal(eps[i], 0.0) && isless(eps[i], am);
                const double base = valid ? 1.0 - eps[i] / am : 1.0;
                const double v = g0 ? pow(base, -2.5 * am) : 2.5 * pow(base, -2.5 * am - 1);
                out[i] = v;
                ok &= valid & isless(v, INFINITY);
            }
            break;
        case KTC_RADIAL_FOAM_CARNAHAN_STARLING:
            for (size_t i = 0; i < n; ++i) {
                const int valid = isgreaterequal(eps[i], 0.0) && isless(eps[i], 1.0);
                const double a = valid ? eps[i] : 0.0, sm = 1.0 - a;
                const double v = g0 ? 1.0 / sm + 3.0 * a / (2.0 * (sm * sm)) + (a * a) / (2.0 * (sm * sm * sm))
                                    : 2.5 / (sm * sm) + 4.0 * a / (sm * sm * sm) +
                                          1.5 * (a * a) / ((sm * sm) * (sm * sm));
                out[i] = v;
                ok &= valid & isless(v, INFINITY);
            }
            break;
        case KTC_RADIAL_FOAM_SINCLAIR_JACKSON:
            for (size_t i = 0; i < n; ++i) {
                const int valid = isgreaterequal(eps[i], 0.0) && isless(eps[i], INFINITY);
                const double a = valid ? eps[i] : 0.0;
                double v;
                if (g0) {
                    v = 1.0 / (1.0 - cbrt(fmin(a, amf) / am));
                } else {
                    const double x = cbrt(fmin(fmax(a, 1e-3), amf) / am);
                    const double t = x - x * x;
                    v = (1.0 / (3 * am)) / (t * t);
                }
                out[i] = v;
                ok &= valid & isless(v, INFINITY);
            }
            break;
        default:
            ok = 0;
        }
        if (ok)
            return KTC_OK;
    }
    for (size_t i = 0; i < n; ++i) {
        st = radial_eval(p, eps[i], g0 ? g0 + i : NULL, dg0 ? dg0 + i : NULL);
        if (st)
            return ktc_array_fail(st, i, ibad);
    }
    return KTC_OK;
}

static const char *const radial_names[] = {"LunSavage", "CarnahanStarling", "foamLunSavage",
                                           "SinclairJackson"};

const char *ktc_radial_model_name(ktc_radial_model m)
{
    if ((int)m < 0 || (int)m > 3)
        return "unknown";
    return radial_names[m];
}

int ktc_radial_model_from_name(const char *name, ktc_radial_model *m)
{
    KTC_REQUIRE(name && m, KTC_EARG);
    for (int i = 0; i < 4; ++i)
        if (strcmp(name, radial_names[i]) == 0) {
            *m = (ktc_radial_model)i;
            return KTC_OK;
        }
    return KTC_EMODEL;
}
