/* Radial distribution functions: see ktc/radial.h for formulas and sources. */
#include <string.h>
#include "ktc/radial.h"
#include "internal.h"
#include "kernels.h"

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

/* The formulas, shared by the scalar and the array forms (bit-identical
 * results). Operation order as OpenFOAM v1912 writes them; min and max as
 * OpenFOAM's scalar min/max ((a < b) ? a : b), which equal fmin/fmax for the
 * non-NaN inputs they get. */
static inline double ls_g0(double eps, double am)
{
    return pow(1.0 - eps / am, -2.5 * am);
}

static inline double ls_dg0(double eps, double am)
{
    return 2.5 * pow(1.0 - eps / am, -2.5 * am - 1);
}

static inline double cs_g0(double eps)
{
    const double s = 1.0 - eps;
    return 1.0 / s + 3.0 * eps / (2.0 * (s * s)) + (eps * eps) / (2.0 * (s * s * s));
}

static inline double cs_dg0(double eps)
{
    const double s = 1.0 - eps;
    return 2.5 / (s * s) + 4.0 * eps / (s * s * s) + 1.5 * (eps * eps) / ((s * s) * (s * s));
}

static inline double sj_g0(double eps, double amf, double am)
{
    return 1.0 / (1.0 - cbrt((eps < amf ? eps : amf) / am));
}

static inline double sj_dg0(double eps, double amf, double am)
{
    const double lo = eps > 1e-3 ? eps : 1e-3;
    const double x = cbrt((lo < amf ? lo : amf) / am);
    const double t = x - x * x;
    return (1.0 / (3 * am)) / (t * t);
}

static int radial_eval(const ktc_radial_params *p, double eps, double *g0, double *dg0)
{
    KTC_FINITE(eps);
    KTC_REQUIRE(eps >= 0.0, KTC_EEPS);
    const double am = p->eps_max, amf = p->eps_min_friction;
    double g = 0.0, gp = 0.0;
    switch (p->model) {
    /* each output is computed only when it is asked for (array calls for g0
     * alone are the common case in the OpenFOAM shim) */
    case KTC_RADIAL_LUN_SAVAGE:
    case KTC_RADIAL_FOAM_LUN_SAVAGE:
        KTC_REQUIRE(eps < am, KTC_EEPS);
        if (g0)
            g = ls_g0(eps, am);
        if (dg0)
            gp = ls_dg0(eps, am);
        break;
    case KTC_RADIAL_FOAM_CARNAHAN_STARLING:
        KTC_REQUIRE(eps < 1.0, KTC_EEPS);
        if (g0)
            g = cs_g0(eps);
        if (dg0)
            gp = cs_dg0(eps);
        break;
    case KTC_RADIAL_FOAM_SINCLAIR_JACKSON:
        if (g0)
            g = sj_g0(eps, amf, am);
        if (dg0)
            gp = sj_dg0(eps, amf, am);
        break;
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

/* Arithmetic loops of the array form (inputs already in the domain). One
 * loop per output and model, so that each is a plain vectorisable loop; each
 * accumulates the finiteness check of its results (kernels.h). Returns
 * nonzero if some result is not finite. */
#define KTC_LOOP(out, expr)                         \
    for (size_t i = 0; i < n; ++i) {                \
        const double v_ = (expr);                   \
        (out)[i] = v_;                              \
        bad |= ktc_nonfinite(v_);                   \
    }

/* Carnahan-Starling: plain arithmetic, the one radial model whose loops gain
 * from the AVX2 clone (the others call pow or cbrt per cell, and their AVX2
 * clones were measured slower: Allrun-benchmark, docs/foam-wrapper.md) */
KTC_KERNEL static int cs_loops(size_t n, const double *eps, double *g0, double *dg0)
{
    uint64_t bad = 0;
    if (g0)
        KTC_LOOP(g0, cs_g0(eps[i]));
    if (dg0)
        KTC_LOOP(dg0, cs_dg0(eps[i]));
    return ktc_flagged(bad);
}

static int radial_loops(const ktc_radial_params *p, size_t n, const double *eps,
                         double *g0, double *dg0)
{
    const double am = p->eps_max, amf = p->eps_min_friction;
    uint64_t bad = 0;
    switch (p->model) {
    case KTC_RADIAL_LUN_SAVAGE:
    case KTC_RADIAL_FOAM_LUN_SAVAGE:
        if (g0)
            KTC_LOOP(g0, ls_g0(eps[i], am));
        if (dg0)
            KTC_LOOP(dg0, ls_dg0(eps[i], am));
        break;
    case KTC_RADIAL_FOAM_CARNAHAN_STARLING:
        if (cs_loops(n, eps, g0, dg0))
            bad |= (uint64_t)1 << 63;
        break;
    case KTC_RADIAL_FOAM_SINCLAIR_JACKSON: {
        /* above eps_min_friction (g0, g0') and below 1e-3 (g0') the value is
         * frozen: computed once, the same expression, so the same bits */
        if (g0) {
            const double gf = sj_g0(amf, amf, am);
            KTC_LOOP(g0, eps[i] < amf ? sj_g0(eps[i], amf, am) : gf);
        }
        if (dg0) {
            const double gpf = sj_dg0(amf, amf, am), gpl = sj_dg0(1e-3, amf, am);
            KTC_LOOP(dg0, eps[i] >= amf ? gpf : eps[i] <= 1e-3 ? gpl : sj_dg0(eps[i], amf, am));
        }
        break;
    }
    }
    return ktc_flagged(bad);
}

int ktc_radial_g0_array(const ktc_radial_params *p, size_t n, const double *eps,
                        double *g0, double *dg0, size_t *ibad)
{
    int st = ktc_radial_params_check(p);
    if (st)
        return ktc_array_fail(st, 0, ibad);
    KTC_REQUIRE(n == 0 || eps != NULL, KTC_EARG);
    /* pass 1: the domain of eps, one branch-free pass (see kernels.h) */
    const double hi = p->model == KTC_RADIAL_FOAM_CARNAHAN_STARLING ? 1.0
                      : p->model == KTC_RADIAL_FOAM_SINCLAIR_JACKSON ? INFINITY
                                                                      : p->eps_max;
    if (!ktc_any_outside(eps, n, 0.0, hi)) {
        /* pass 2: the formulas, then the results' finiteness */
        if (!radial_loops(p, n, eps, g0, dg0))
            return KTC_OK;
    }
    /* pass 3: the checked loop finds the status and the first bad cell */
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
