/* The array forms used by the OpenFOAM shim (radial, granular pressure,
 * OpenFOAM transport twins) against their scalar forms, cell by cell:
 *   - bit-identical results on long arrays of odd length (vectorised loops
 *     and their remainders), with the special points of each formula
 *     (SinclairJackson's freeze points, -0.0, values next to the domain ends);
 *   - with one bad cell (NaN, +-inf, out of the domain) put first, second,
 *     in the middle or last: the status and the index are those of the first
 *     failing cell of the scalar loop, and no floating-point exception is
 *     raised (FE_INVALID, FE_DIVBYZERO, FE_OVERFLOW trapped, as in OpenFOAM). */
#define _GNU_SOURCE
#include "ktc_test.h"
#include <fenv.h>

enum { N = 1003 };

/* one closure: scalar form of cell i into *v, array form over all cells */
typedef struct closure {
    const char *name;
    int (*scalar)(const struct closure *c, size_t i, double *v);
    int (*array)(const struct closure *c, size_t n, double *out, size_t *ibad);
    ktc_radial_params rp;
    int which; /* model or output selector */
    const double *eps, *T, *g0, *g0p;
} closure;

/* radial: which = 0 g0 only, 1 dg0 only */
static int radial_scalar(const closure *c, size_t i, double *v) {
    return ktc_radial_g0(&c->rp, c->eps[i], c->which ? NULL : v, c->which ? v : NULL);
}
static int radial_array(const closure *c, size_t n, double *out, size_t *ibad) {
    return ktc_radial_g0_array(&c->rp, n, c->eps, c->which ? NULL : out, c->which ? out : NULL,
                               ibad);
}
/* pressure: which = 2 model + output (0 coeff, 1 dcoeff) */
static int pressure_scalar(const closure *c, size_t i, double *v) {
    const int d = c->which & 1;
    return ktc_pressure_coeff((ktc_pressure_model)(c->which >> 1), c->eps[i], c->g0[i], c->g0p[i],
                              2540.0, 0.9, d ? NULL : v, d ? v : NULL);
}
static int pressure_array(const closure *c, size_t n, double *out, size_t *ibad) {
    const int d = c->which & 1;
    return ktc_pressure_coeff_array((ktc_pressure_model)(c->which >> 1), n, c->eps, c->g0, c->g0p, KTC_PP_RHO(2540.0), 0.9, d ? NULL : out, d ? out : NULL, ibad);
}
/* foam transport: which = 2 model + (0 nu, 1 kappa) */
static int transport_scalar(const closure *c, size_t i, double *v) {
    const ktc_foam_transport_model m = (ktc_foam_transport_model)(c->which >> 1);
    if (c->which & 1)
        return ktc_foam_conductivity(m, 1e-2, c->eps[i], c->T[i], c->g0[i], 2500.0, 3e-4, 0.8, v);
    return ktc_foam_viscosity(m, 1e-2, c->eps[i], c->T[i], c->g0[i], 3e-4, 0.8, v);
}
static int transport_array(const closure *c, size_t n, double *out, size_t *ibad) {
    const ktc_foam_transport_model m = (ktc_foam_transport_model)(c->which >> 1);
    if (c->which & 1)
        return ktc_foam_conductivity_array(m, 1e-2, n, c->eps, c->T, c->g0, KTC_PP(3e-4, 2500.0), 0.8, out, ibad);
    return ktc_foam_viscosity_array(m, 1e-2, n, c->eps, c->T, c->g0, KTC_PP_D(3e-4), 0.8, out, ibad);
}

static double eps_[N], T_[N], g0_[N], g0p_[N];

/* scalar loop: values, and the status and index of the first failing cell */
static int scalar_loop(const closure *c, size_t n, double *out, size_t *ibad) {
    for (size_t i = 0; i < n; ++i) {
        int st = c->scalar(c, i, out + i);
        if (st) {
            *ibad = i;
            return st;
        }
    }
    return KTC_OK;
}

static void check_closure(const closure *c) {
    static double a[N], s[N];
    char name[160];
    /* every length up to 19 (vector remainders), then the whole array */
    int ok = 1;
    size_t lengths[22];
    for (size_t k = 0; k < 20; ++k)
        lengths[k] = k;
    lengths[20] = N - 1;
    lengths[21] = N;
    for (size_t k = 0; k < 22; ++k) {
        const size_t n = lengths[k];
        size_t ia = 77, is = 77;
        int sa = c->array(c, n, a, &ia), ss = scalar_loop(c, n, s, &is);
        ok &= sa == KTC_OK && ss == KTC_OK && memcmp(a, s, n * sizeof(double)) == 0;
    }
    snprintf(name, sizeof name, "%s_array_bitwise_equals_scalar", c->name);
    check_true(name, ok);

    /* one bad cell at a time */
    const double bad_eps[] = {NAN, -NAN, INFINITY, -INFINITY, -1e-300, 1.0, c->rp.eps_max};
    const double bad_T[] = {NAN, INFINITY, -INFINITY, -1e-300};
    const double bad_g0[] = {NAN, INFINITY, 0.999999, -1.0};
    const double bad_g0p[] = {NAN, INFINITY, -1e-300};
    const size_t where[] = {0, 1, N / 2, N - 1};
    ok = 1;
    double *fields[4] = {(double *)c->eps, (double *)c->T, (double *)c->g0, (double *)c->g0p};
    const double *bads[4] = {bad_eps, bad_T, bad_g0, bad_g0p};
    const size_t nbad[4] = {sizeof bad_eps / sizeof *bad_eps, sizeof bad_T / sizeof *bad_T,
                            sizeof bad_g0 / sizeof *bad_g0, sizeof bad_g0p / sizeof *bad_g0p};
    for (size_t w = 0; w < sizeof where / sizeof *where; ++w) {
        const size_t i = where[w];
        for (int field = 0; field < 4; ++field) {
            double *x = fields[field];
            const double *bv = bads[field];
            for (size_t b = 0; b < nbad[field]; ++b) {
                const double keep = x[i];
                x[i] = bv[b];
                size_t ia = 77, is = 88;
                int sa = c->array(c, N, a, &ia), ss = scalar_loop(c, N, s, &is);
                x[i] = keep;
                const int same =
                    sa == ss && (ss == KTC_OK ? memcmp(a, s, sizeof a) == 0 : ia == is);
                if (!same)
                    printf("# %s: bad value %g in field %d at %zu: array %d at %zu, scalar %d at "
                           "%zu\n",
                           c->name, bv[b], field, i, sa, ia, ss, is);
                ok &= same;
            }
        }
    }
    snprintf(name, sizeof name, "%s_array_first_bad_cell_as_scalar", c->name);
    check_true(name, ok);
}

int main(void) {
    ktc_test_suite = "kernels";
    feenableexcept(FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW);
    ktc_radial_params rp;
    ktc_radial_params_default(&rp);
    rp.eps_max = 0.62;
    rp.eps_min_friction = 0.5;
    /* a sweep of eps over [0, 0.6] with the special points, T over decades,
     * g0 >= 1, g0' >= 0 */
    for (size_t i = 0; i < N; ++i) {
        eps_[i] = 0.6 * (double)((i * 7919) % N) / (N - 1);
        T_[i] = pow(10.0, -8.0 + 9.0 * (double)((i * 104729) % N) / N);
        g0_[i] = 1.0 + 10.0 * (double)((i * 31) % N) / N;
        g0p_[i] = 5.0 * (double)((i * 17) % N) / N;
    }
    const double special[] = {0.0,
                              0.0,
                              1e-3,
                              nextafter(1e-3, 0.0),
                              nextafter(1e-3, 1.0),
                              0.5,
                              nextafter(0.5, 0.0),
                              nextafter(0.5, 1.0),
                              5e-324,
                              1e-300};
    for (size_t k = 0; k < sizeof special / sizeof *special; ++k)
        eps_[3 + 5 * k] = special[k];
    T_[4] = 0.0;
    g0_[5] = 1.0;
    /* variant 0: no -0.0 (the branch-free path throughout); variant 1: -0.0
     * in eps and T (valid, but the bit-pattern check sends it to the
     * checked loop) */
    for (int variant = 0; variant < 2; ++variant) {
        eps_[8] = variant ? -0.0 : 0.0;
        T_[9] = variant ? -0.0 : 0.0;

        const ktc_radial_model rm[] = {KTC_RADIAL_LUN_SAVAGE, KTC_RADIAL_FOAM_CARNAHAN_STARLING,
                                       KTC_RADIAL_FOAM_LUN_SAVAGE,
                                       KTC_RADIAL_FOAM_SINCLAIR_JACKSON};
        for (int m = 0; m < 4; ++m)
            for (int w = 0; w < 2; ++w) {
                char nm[80];
                snprintf(nm, sizeof nm, "radial_%s_%s%s", ktc_radial_model_name(rm[m]),
                         w ? "dg0" : "g0", variant ? "_negzero" : "");
                closure c = {nm, radial_scalar, radial_array, rp, w, eps_, T_, g0_, g0p_};
                c.rp.model = rm[m];
                check_closure(&c);
            }
        for (int w = 0; w < 4; ++w) {
            char nm[80];
            snprintf(nm, sizeof nm, "pressure_%s_%s%s",
                     ktc_pressure_model_name((ktc_pressure_model)(w >> 1)),
                     (w & 1) ? "dcoeff" : "coeff", variant ? "_negzero" : "");
            closure c = {nm, pressure_scalar, pressure_array, rp, w, eps_, T_, g0_, g0p_};
            check_closure(&c);
        }
        for (int w = 0; w < 8; ++w) {
            char nm[80];
            snprintf(nm, sizeof nm, "foam_%s_%s%s",
                     ktc_foam_transport_model_name((ktc_foam_transport_model)(w >> 1)),
                     (w & 1) ? "kappa" : "nu", variant ? "_negzero" : "");
            closure c = {nm, transport_scalar, transport_array, rp, w, eps_, T_, g0_, g0p_};
            check_closure(&c);
        }
    }
    check_true("no_floating_point_exception", 1);
    return ktc_test_done();
}
