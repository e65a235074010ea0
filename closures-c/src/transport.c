/* Particle transport coefficients: see ktc/transport.h for formulas and sources.
 * The OpenFOAM twins keep OpenFOAM v1912's operation order so that results
 * agree bit for bit with the built-in sub-models. */
#include <string.h>
#include "ktc/transport.h"
#include "internal.h"
#include "kernels.h"

void ktc_pl_params_default(ktc_pl_params *p)
{
    if (!p)
        return;
    p->d = 129e-6;
    p->rho_s = 2540.0;
    p->e = 0.98;
    p->L_free = 0.0;
    p->free_path_form = KTC_FREE_PATH_DILUTE;
}

static int check_common(double eps, double T, double g0, double d, double e)
{
    int st;
    if ((st = ktc_check_eps01(eps)) || (st = ktc_check_T(T)) || (st = ktc_check_d(d)) ||
        (st = ktc_check_e(e)))
        return st;
    KTC_FINITE(g0);
    KTC_REQUIRE(g0 >= 1.0, KTC_EPARAM);
    return KTC_OK;
}

static int bulk_eval(double eps, double T, double g0, double d, double e, double *lambda)
{
    int st = check_common(eps, T, g0, d, e);
    if (st)
        return st;
    const double sqrtPi = sqrt(KTC_PI);
    const double l = (4.0 / 3.0) * (eps * eps) * d * g0 * (1.0 + e) * sqrt(T) / sqrtPi;
    KTC_RESULT(l);
    ktc_put(lambda, l);
    return KTC_OK;
}

int ktc_bulk_viscosity(double eps, double T, double g0, double d, double e, double *lambda)
{
    return bulk_eval(eps, T, g0, d, e, lambda);
}

int ktc_bulk_viscosity_array(size_t n, const double *eps, const double *T, const double *g0,
                             const ktc_cell_props *pp, double e, double *lambda, size_t *ibad)
{
    KTC_REQUIRE(n == 0 || (eps && T && g0 && pp && pp->d), KTC_EARG);
    for (size_t i = 0; i < n; ++i) {
        int st = bulk_eval(eps[i], T[i], g0[i], ktc_cell_d(pp, i), e, lambda ? lambda + i : NULL);
        if (st)
            return ktc_array_fail(st, i, ibad);
    }
    return KTC_OK;
}

static int pl_eval(const ktc_pl_params *p, double eps, double T, double g0, double inv_t12x,
                   double k12, double t12t, ktc_pl_result *r)
{
    int st;
    KTC_REQUIRE(p != NULL, KTC_EARG);
    if ((st = check_common(eps, T, g0, p->d, p->e)) || (st = ktc_check_pos(p->rho_s)))
        return st;
    KTC_FINITE(inv_t12x);
    KTC_FINITE(k12);
    KTC_FINITE(t12t);
    KTC_REQUIRE(inv_t12x >= 0.0 && k12 >= 0.0 && t12t >= 0.0, KTC_EPARAM);
    KTC_FINITE(p->L_free);
    KTC_REQUIRE(p->L_free >= 0.0, KTC_EPARAM);
    KTC_REQUIRE(p->free_path_form == KTC_FREE_PATH_KINETIC || p->free_path_form == KTC_FREE_PATH_DILUTE, KTC_EPARAM);

    const double e = p->e, d = p->d;
    const double A = 0.4 * (1.0 + e) * (3.0 * e - 1.0);
    const double B = 0.2 * (1.0 + e) * (3.0 - e);
    const double C = 0.6 * (1.0 + e) * (1.0 + e) * (2.0 * e - 1.0);
    const double D = (1.0 + e) * (49.0 - 33.0 * e) / 100.0;
    const double sTpi = sqrt(T / KTC_PI);
    const double eg = eps * g0;
    const double inv_t2c = 24.0 * eg * sTpi / d;
    const double gas_nu = (2.0 / 3.0) * t12t * inv_t12x * k12;
    const double gas_ka = 0.6 * t12t * inv_t12x * k12;
    const double den_nu = 2.0 * inv_t12x + B * inv_t2c;
    const double den_ka = 1.8 * inv_t12x + D * inv_t2c;
    const int bound = p->L_free > 0.0, dilute_only = bound && p->free_path_form == KTC_FREE_PATH_DILUTE;
    double nu_t, kappa_t;
    if (bound && !(eps > 0.0)) {
        /* Hrenya-Sinclair bound: lambda -> infinity, the bounded terms -> 0 */
        nu_t = dilute_only && den_nu > 0.0 ? gas_nu / den_nu : 0.0;
        kappa_t = dilute_only && den_ka > 0.0 ? gas_ka / den_ka : 0.0;
    } else if (den_nu > 0.0) {
        /* the dilute term's weight: 1, or 1/lambda under the published bound */
        const double w = dilute_only ? 1.0 / (1.0 + d / (6.0 * sqrt(2.0) * eps * p->L_free)) : 1.0;
        nu_t = (gas_nu + (w + eg * A) * T) / den_nu;
        kappa_t = (gas_ka + (w + eg * C) * T) / den_ka;
    } else if (eps > 0.0) {
        /* no gas and T = 0 at finite eps: the T -> 0 limit is 0 */
        nu_t = 0.0;
        kappa_t = 0.0;
    } else {
        return KTC_ESINGULAR;
    }
    if (bound && !dilute_only && eps > 0.0) {
        const double hs = 1.0 + d / (6.0 * sqrt(2.0) * eps * p->L_free);
        nu_t /= hs;
        kappa_t /= hs;
    }
    double lambda;
    if ((st = bulk_eval(eps, T, g0, d, e, &lambda)))
        return st;
    r->nu_t = nu_t;
    r->nu_c = 0.8 * eg * (1.0 + e) * (nu_t + d * sTpi);
    r->zeta = p->rho_s * lambda;
    r->kappa_t = kappa_t;
    r->kappa_c = eg * (1.0 + e) * (1.2 * kappa_t + (4.0 / 3.0) * d * sTpi);
    r->inv_t2c = inv_t2c;
    KTC_RESULT(r->nu_t);
    KTC_RESULT(r->nu_c);
    KTC_RESULT(r->zeta);
    KTC_RESULT(r->kappa_t);
    KTC_RESULT(r->kappa_c);
    KTC_RESULT(r->inv_t2c);
    return KTC_OK;
}

int ktc_pl_transport(const ktc_pl_params *p, double eps, double T, double g0, double inv_t12x,
                     double k12, double t12t, ktc_pl_result *out)
{
    KTC_REQUIRE(out != NULL, KTC_EARG);
    return pl_eval(p, eps, T, g0, inv_t12x, k12, t12t, out);
}

/* p with the diameter and the density of cell i of an array form */
static ktc_pl_params pl_cell_params(const ktc_pl_params *p, const ktc_cell_props *pp, size_t i)
{
    ktc_pl_params q = *p;
    q.d = ktc_cell_d(pp, i);
    q.rho_s = ktc_cell_rho(pp, i);
    return q;
}

int ktc_pl_transport_array(const ktc_pl_params *p, const ktc_cell_props *pp, size_t n,
                           const double *eps, const double *T, const double *g0,
                           const double *inv_t12x, const double *k12, const double *t12t,
                           double *nu_t, double *nu_c, double *zeta, double *kappa_t,
                           double *kappa_c, double *inv_t2c, size_t *ibad)
{
    KTC_REQUIRE(n == 0 || (eps && T && g0 && pp && pp->d && pp->rho_s), KTC_EARG);
    KTC_REQUIRE(n == 0 || p != NULL, KTC_EARG);
    for (size_t i = 0; i < n; ++i) {
        ktc_pl_result r;
        const ktc_pl_params q = pl_cell_params(p, pp, i);
        int st = pl_eval(&q, eps[i], T[i], g0[i], inv_t12x ? inv_t12x[i] : 0.0, k12 ? k12[i] : 0.0,
                         t12t ? t12t[i] : 0.0, &r);
        if (st)
            return ktc_array_fail(st, i, ibad);
        ktc_put(nu_t ? nu_t + i : NULL, r.nu_t);
        ktc_put(nu_c ? nu_c + i : NULL, r.nu_c);
        ktc_put(zeta ? zeta + i : NULL, r.zeta);
        ktc_put(kappa_t ? kappa_t + i : NULL, r.kappa_t);
        ktc_put(kappa_c ? kappa_c + i : NULL, r.kappa_c);
        ktc_put(inv_t2c ? inv_t2c + i : NULL, r.inv_t2c);
    }
    return KTC_OK;
}

/* ---- OpenFOAM v1912 twins ------------------------------------------------ */

/* scalar parameters, checked once per call (array forms: once per array) */
static int foam_params(ktc_foam_transport_model m, double L, double d, double e)
{
    int st;
    if ((st = ktc_check_d(d)) || (st = ktc_check_e(e)))
        return st;
    KTC_REQUIRE((int)m >= 0 && (int)m <= 3, KTC_EMODEL);
    if (m == KTC_FOAM_TRANSPORT_HRENYA_SINCLAIR) {
        KTC_FINITE(L);
        KTC_REQUIRE(L > 0.0, KTC_EPARAM);
    }
    return KTC_OK;
}

/* per-cell inputs */
static inline int foam_cell(double eps, double T, double g0)
{
    int st;
    if ((st = ktc_check_eps01(eps)) || (st = ktc_check_T(T)))
        return st;
    KTC_FINITE(g0);
    KTC_REQUIRE(g0 >= 1.0, KTC_EPARAM);
    return KTC_OK;
}

/* The formulas, shared by the scalar and the array forms (bit-identical
 * results); operation order as OpenFOAM v1912. */
#define KTC_FOAM_SQRT_PI sqrt(KTC_PI)

static inline double hs_lamda(double d, double a, double L)
{
    return 1.0 + d / (6.0 * sqrt(2.0) * (a + 1.0e-5)) / L;
}

static inline double nu_gidaspow(double a, double T, double g0, double d, double e)
{
    const double sqrtPi = KTC_FOAM_SQRT_PI;
    return d * sqrt(T) *
           ((4.0 / 5.0) * (a * a) * g0 * (1.0 + e) / sqrtPi +
            (1.0 / 15.0) * sqrtPi * g0 * (1.0 + e) * (a * a) + (1.0 / 6.0) * sqrtPi * a +
            (10.0 / 96.0) * sqrtPi / ((1.0 + e) * g0));
}

static inline double nu_syamlal(double a, double T, double g0, double d, double e)
{
    const double sqrtPi = KTC_FOAM_SQRT_PI;
    return d * sqrt(T) *
           ((4.0 / 5.0) * (a * a) * g0 * (1.0 + e) / sqrtPi +
            (1.0 / 15.0) * sqrtPi * g0 * (1.0 + e) * (3.0 * e - 1.0) * (a * a) / (3.0 - e) +
            (1.0 / 6.0) * a * sqrtPi / (3.0 - e));
}

static inline double nu_hrenya_sinclair(double L, double a, double T, double g0, double d,
                                        double e)
{
    const double sqrtPi = KTC_FOAM_SQRT_PI;
    const double lamda = hs_lamda(d, a, L);
    return d * sqrt(T) *
           ((4.0 / 5.0) * (a * a) * g0 * (1.0 + e) / sqrtPi +
            (1.0 / 15.0) * sqrtPi * g0 * (1.0 + e) * (3.0 * e - 1) * (a * a) / (3.0 - e) +
            (1.0 / 6.0) * sqrtPi * a * (0.5 * lamda + 0.25 * (3.0 * e - 1.0)) /
                (0.5 * (3.0 - e) * lamda) +
            (10 / 96.0) * sqrtPi / ((1.0 + e) * 0.5 * (3.0 - e) * g0 * lamda));
}

static inline double kappa_gidaspow(double a, double T, double g0, double rho, double d,
                                    double e)
{
    const double sqrtPi = KTC_FOAM_SQRT_PI;
    return rho * d * sqrt(T) *
           (2.0 * (a * a) * g0 * (1.0 + e) / sqrtPi +
            (9.0 / 8.0) * sqrtPi * g0 * 0.5 * (1.0 + e) * (a * a) + (15.0 / 16.0) * sqrtPi * a +
            (25.0 / 64.0) * sqrtPi / ((1.0 + e) * g0));
}

static inline double kappa_syamlal(double a, double T, double g0, double rho, double d,
                                   double e)
{
    const double sqrtPi = KTC_FOAM_SQRT_PI;
    const double E = (49.0 / 16.0 - 33.0 * e / 16.0);
    return rho * d * sqrt(T) *
           (2.0 * (a * a) * g0 * (1.0 + e) / sqrtPi +
            (9.0 / 8.0) * sqrtPi * g0 * 0.25 * ((1.0 + e) * (1.0 + e)) * (2.0 * e - 1.0) *
                (a * a) / E +
            (15.0 / 32.0) * sqrtPi * a / E);
}

static inline double kappa_hrenya_sinclair(double L, double a, double T, double g0, double rho,
                                           double d, double e)
{
    const double sqrtPi = KTC_FOAM_SQRT_PI;
    const double E = (49.0 / 16.0 - 33.0 * e / 16.0);
    const double lamda = hs_lamda(d, a, L);
    return rho * d * sqrt(T) *
           (2.0 * (a * a) * g0 * (1.0 + e) / sqrtPi +
            (9.0 / 8.0) * sqrtPi * g0 * 0.25 * ((1.0 + e) * (1.0 + e)) * (2.0 * e - 1.0) *
                (a * a) / E +
            (15.0 / 16.0) * sqrtPi * a * (0.5 * (e * e) + 0.25 * e - 0.75 + lamda) /
                (E * lamda) +
            (25.0 / 64.0) * sqrtPi / ((1.0 + e) * E * lamda * g0));
}

static inline double foam_nu(ktc_foam_transport_model m, double L, double a, double T,
                             double g0, double d, double e)
{
    switch (m) {
    case KTC_FOAM_TRANSPORT_GIDASPOW:
        return nu_gidaspow(a, T, g0, d, e);
    case KTC_FOAM_TRANSPORT_SYAMLAL:
        return nu_syamlal(a, T, g0, d, e);
    case KTC_FOAM_TRANSPORT_HRENYA_SINCLAIR:
        return nu_hrenya_sinclair(L, a, T, g0, d, e);
    default: /* KTC_FOAM_TRANSPORT_NONE */
        return 0.0;
    }
}

static inline double foam_kappa(ktc_foam_transport_model m, double L, double a, double T,
                                double g0, double rho, double d, double e)
{
    switch (m) {
    case KTC_FOAM_TRANSPORT_GIDASPOW:
        return kappa_gidaspow(a, T, g0, rho, d, e);
    case KTC_FOAM_TRANSPORT_SYAMLAL:
        return kappa_syamlal(a, T, g0, rho, d, e);
    case KTC_FOAM_TRANSPORT_HRENYA_SINCLAIR:
        return kappa_hrenya_sinclair(L, a, T, g0, rho, d, e);
    default: /* KTC_FOAM_TRANSPORT_NONE */
        return 0.0;
    }
}

/* the model is checked by foam_params before either is called */
static int foam_nu_eval(ktc_foam_transport_model m, double L, double a, double T, double g0,
                        double d, double e, double *nu)
{
    int st = foam_cell(a, T, g0);
    if (st)
        return st;
    const double v = foam_nu(m, L, a, T, g0, d, e);
    KTC_RESULT(v);
    ktc_put(nu, v);
    return KTC_OK;
}

static int foam_kappa_eval(ktc_foam_transport_model m, double L, double a, double T, double g0,
                           double rho, double d, double e, double *kappa)
{
    int st = foam_cell(a, T, g0);
    if (st)
        return st;
    const double v = foam_kappa(m, L, a, T, g0, rho, d, e);
    KTC_RESULT(v);
    ktc_put(kappa, v);
    return KTC_OK;
}

/* pass 1 of the array forms (kernels.h): every cell in the domain of foam_cell */
static int foam_cells_ok(size_t n, const double *eps, const double *T, const double *g0)
{
    const ktc_range re = ktc_range_of(0.0, 1.0), rT = ktc_range_of(0.0, INFINITY),
                    rg = ktc_range_of(1.0, INFINITY);
    uint64_t bad = 0;
    for (size_t i = 0; i < n; ++i)
        bad |= ktc_outside(eps[i], re) | ktc_outside(T[i], rT) | ktc_outside(g0[i], rg);
    return !ktc_flagged(bad);
}

/* the arithmetic loops with the finiteness check of the results (kernels.h) */
#define KTC_LOOP(out, expr)                         \
    for (size_t i = 0; i < n; ++i) {                \
        const double v_ = (expr);                   \
        (out)[i] = v_;                              \
        bad |= ktc_nonfinite(v_);                   \
    }

int ktc_foam_viscosity(ktc_foam_transport_model m, double L, double eps, double T, double g0,
                       double d, double e, double *nu)
{
    int st = foam_params(m, L, d, e);
    return st ? st : foam_nu_eval(m, L, eps, T, g0, d, e, nu);
}

/* pass 2 of ktc_foam_viscosity_array with the diameter D of cell i: one loop
 * per model (the switch outside the loop) */
#define KTC_FOAM_NU_LOOPS(D)                                                  \
    switch (m) {                                                              \
    case KTC_FOAM_TRANSPORT_GIDASPOW:                                         \
        KTC_LOOP(nu, nu_gidaspow(eps[i], T[i], g0[i], (D), e));               \
        break;                                                                \
    case KTC_FOAM_TRANSPORT_SYAMLAL:                                          \
        KTC_LOOP(nu, nu_syamlal(eps[i], T[i], g0[i], (D), e));                \
        break;                                                                \
    case KTC_FOAM_TRANSPORT_HRENYA_SINCLAIR:                                  \
        KTC_LOOP(nu, nu_hrenya_sinclair(L, eps[i], T[i], g0[i], (D), e));     \
        break;                                                                \
    default:                                                                  \
        KTC_LOOP(nu, 0.0);                                                    \
    }

KTC_KERNEL int ktc_foam_viscosity_array(ktc_foam_transport_model m, double L, size_t n,
                                        const double *eps, const double *T, const double *g0,
                                        const ktc_cell_props *pp, double e, double *nu,
                                        size_t *ibad)
{
    KTC_REQUIRE(n == 0 || (eps && T && g0 && pp && pp->d), KTC_EARG);
    /* pass 1: domain (the model, L and e once, d per cell); pass 2: the
     * loops and the results' finiteness; pass 3: the checked loop, the
     * scalar form per cell */
    if (nu && foam_params(m, L, 1.0, e) == KTC_OK && !ktc_props_bad(n, pp->d, pp->stride) &&
        foam_cells_ok(n, eps, T, g0)) {
        uint64_t bad = 0;
        const size_t s = pp->stride;
        if (s == 0) {
            const double d0 = pp->d[0];
            KTC_FOAM_NU_LOOPS(d0);
        } else {
            const double *d = pp->d;
            KTC_FOAM_NU_LOOPS(d[i * s]);
        }
        if (!ktc_flagged(bad))
            return KTC_OK;
    }
    for (size_t i = 0; i < n; ++i) {
        int st = ktc_foam_viscosity(m, L, eps[i], T[i], g0[i], ktc_cell_d(pp, i), e,
                                    nu ? nu + i : NULL);
        if (st)
            return ktc_array_fail(st, i, ibad);
    }
    return KTC_OK;
}

int ktc_foam_conductivity(ktc_foam_transport_model m, double L, double eps, double T, double g0,
                          double rho, double d, double e, double *kappa)
{
    int st = foam_params(m, L, d, e);
    if (!st)
        st = ktc_check_pos(rho);
    return st ? st : foam_kappa_eval(m, L, eps, T, g0, rho, d, e, kappa);
}

/* pass 2 of ktc_foam_conductivity_array with the density R and the diameter
 * D of cell i */
#define KTC_FOAM_KAPPA_LOOPS(R, D)                                                 \
    switch (m) {                                                                   \
    case KTC_FOAM_TRANSPORT_GIDASPOW:                                              \
        KTC_LOOP(kappa, kappa_gidaspow(eps[i], T[i], g0[i], (R), (D), e));         \
        break;                                                                     \
    case KTC_FOAM_TRANSPORT_SYAMLAL:                                               \
        KTC_LOOP(kappa, kappa_syamlal(eps[i], T[i], g0[i], (R), (D), e));          \
        break;                                                                     \
    case KTC_FOAM_TRANSPORT_HRENYA_SINCLAIR:                                       \
        KTC_LOOP(kappa, kappa_hrenya_sinclair(L, eps[i], T[i], g0[i], (R), (D), e)); \
        break;                                                                     \
    default:                                                                       \
        KTC_LOOP(kappa, 0.0);                                                      \
    }

KTC_KERNEL int ktc_foam_conductivity_array(ktc_foam_transport_model m, double L, size_t n,
                                           const double *eps, const double *T, const double *g0,
                                           const ktc_cell_props *pp, double e, double *kappa,
                                           size_t *ibad)
{
    KTC_REQUIRE(n == 0 || (eps && T && g0 && pp && pp->d && pp->rho_s), KTC_EARG);
    if (kappa && foam_params(m, L, 1.0, e) == KTC_OK && !ktc_props_bad(n, pp->d, pp->stride) &&
        !ktc_props_bad(n, pp->rho_s, pp->stride) && foam_cells_ok(n, eps, T, g0)) {
        uint64_t bad = 0;
        const size_t s = pp->stride;
        if (s == 0) {
            const double rho0 = pp->rho_s[0], d0 = pp->d[0];
            KTC_FOAM_KAPPA_LOOPS(rho0, d0);
        } else {
            const double *rho = pp->rho_s, *d = pp->d;
            KTC_FOAM_KAPPA_LOOPS(rho[i * s], d[i * s]);
        }
        if (!ktc_flagged(bad))
            return KTC_OK;
    }
    for (size_t i = 0; i < n; ++i) {
        int st = ktc_foam_conductivity(m, L, eps[i], T[i], g0[i], ktc_cell_rho(pp, i),
                                       ktc_cell_d(pp, i), e, kappa ? kappa + i : NULL);
        if (st)
            return ktc_array_fail(st, i, ibad);
    }
    return KTC_OK;
}

static const char *const foam_tr_names[] = {"none", "Gidaspow", "Syamlal", "HrenyaSinclair"};

const char *ktc_foam_transport_model_name(ktc_foam_transport_model m)
{
    if ((int)m < 0 || (int)m > 3)
        return "unknown";
    return foam_tr_names[m];
}

int ktc_foam_transport_model_from_name(const char *name, ktc_foam_transport_model *m)
{
    KTC_REQUIRE(name && m, KTC_EARG);
    for (int i = 0; i < 4; ++i)
        if (strcmp(name, foam_tr_names[i]) == 0) {
            *m = (ktc_foam_transport_model)i;
            return KTC_OK;
        }
    return KTC_EMODEL;
}

/* ---- Peirano-Leckner coefficients of the phase, t12_x from the drag ------ */

void ktc_pl_foam_options_default(ktc_pl_foam_options *o)
{
    if (!o)
        return;
    o->gas_in_stresses = 1;
    o->collisional = 1;
    o->eps_floor = 0.0;
}

int ktc_pl_foam_array(const ktc_pl_params *p, const ktc_cell_props *pp, size_t n,
                      const double *eps, const double *T, const double *g0, const double *beta,
                      double eps_floor, double *nu, double *kappa, double *inv_t12x_out,
                      size_t *ibad)
{
    const ktc_pl_foam_options o = {1, 1, eps_floor};
    const ktc_pl_foam_fields out = {nu, kappa, inv_t12x_out, NULL, NULL, NULL};
    return ktc_pl_foam_opts_array(p, pp, &o, n, eps, T, g0, beta, &out, ibad);
}

int ktc_pl_foam_opts_array(const ktc_pl_params *p, const ktc_cell_props *pp,
                           const ktc_pl_foam_options *o, size_t n, const double *eps,
                           const double *T, const double *g0, const double *beta,
                           const ktc_pl_foam_fields *out, size_t *ibad)
{
    return ktc_pl_foam_cov_array(p, pp, o, n, eps, T, g0, beta, NULL, NULL, out, ibad);
}

int ktc_pl_foam_cov_array(const ktc_pl_params *p, const ktc_cell_props *pp,
                          const ktc_pl_foam_options *o, size_t n, const double *eps,
                          const double *T, const double *g0, const double *beta,
                          const double *k12, const double *t12t,
                          const ktc_pl_foam_fields *out, size_t *ibad)
{
    KTC_REQUIRE(p != NULL && o != NULL && out != NULL, KTC_EARG);
    KTC_REQUIRE((k12 == NULL) == (t12t == NULL), KTC_EARG);
    const double eps_floor = o->eps_floor;
    KTC_REQUIRE(n == 0 || (eps && T && g0 && pp && pp->d && pp->rho_s), KTC_EARG);
    if (!isfinite(eps_floor))
        return ktc_array_fail(KTC_ENAN, 0, ibad);
    if (!(eps_floor >= 0.0))
        return ktc_array_fail(KTC_EPARAM, 0, ibad);
    for (size_t i = 0; i < n; ++i) {
        const ktc_pl_params q = pl_cell_params(p, pp, i);
        double inv_t12x = 0.0;
        if (beta) {
            if (!isfinite(beta[i]))
                return ktc_array_fail(KTC_ENAN, i, ibad);
            if (beta[i] < 0.0)
                return ktc_array_fail(KTC_EPARAM, i, ibad);
            const double ef = eps[i] > eps_floor ? eps[i] : eps_floor;
            if (beta[i] > 0.0) {
                if (!(ef > 0.0))
                    return ktc_array_fail(KTC_ESINGULAR, i, ibad);
                inv_t12x = beta[i] / (ef * q.rho_s);
                if (!isfinite(inv_t12x)) { /* bad rho_s, or an overflowing rate */
                    const int sr = ktc_check_pos(q.rho_s);
                    return ktc_array_fail(sr ? sr : KTC_ERANGE, i, ibad);
                }
            }
        }
        ktc_pl_result r;
        const int cov = k12 != NULL && o->gas_in_stresses;
        int st = pl_eval(&q, eps[i], T[i], g0[i], o->gas_in_stresses ? inv_t12x : 0.0, cov ? k12[i] : 0.0,
                         cov ? t12t[i] : 0.0, &r);
        if (st)
            return ktc_array_fail(st, i, ibad);
        const double nu_c = o->collisional ? r.nu_c : 0.0;
        const double k = ktc_pl_conductivity(eps[i], q.rho_s,
                                             o->collisional ? r.kappa_t + r.kappa_c : r.kappa_t);
        if (!isfinite(k))
            return ktc_array_fail(KTC_ERANGE, i, ibad);
        ktc_put(out->nu ? out->nu + i : NULL,
                o->collisional ? eps[i] * (r.nu_t + r.nu_c) : eps[i] * r.nu_t);
        ktc_put(out->kappa ? out->kappa + i : NULL, k);
        ktc_put(out->inv_t12x ? out->inv_t12x + i : NULL, inv_t12x);
        ktc_put(out->nu_t ? out->nu_t + i : NULL, r.nu_t);
        ktc_put(out->nu_c ? out->nu_c + i : NULL, nu_c);
        ktc_put(out->inv_t2c ? out->inv_t2c + i : NULL, r.inv_t2c);
    }
    return KTC_OK;
}

int ktc_simonin_t12t(double t_L, double ur2, double k, double cos_theta, double *t12t)
{
    KTC_FINITE(t_L);
    KTC_FINITE(ur2);
    KTC_FINITE(k);
    KTC_FINITE(cos_theta);
    KTC_REQUIRE(t_L >= 0.0 && ur2 >= 0.0 && k >= 0.0 && fabs(cos_theta) <= 1.0, KTC_EPARAM);
    if (k == 0.0) {
        ktc_put(t12t, 0.0);
        return KTC_OK;
    }
    const double cb = 1.8 - 1.35 * cos_theta * cos_theta;
    const double v = t_L / sqrt(1.0 + cb * 1.5 * ur2 / k);
    KTC_RESULT(v);
    ktc_put(t12t, v);
    return KTC_OK;
}

int ktc_simonin_k12(double k, double T, double eta_r, double X21, double *k12)
{
    KTC_FINITE(k);
    KTC_FINITE(T);
    KTC_FINITE(eta_r);
    KTC_FINITE(X21);
    KTC_REQUIRE(k >= 0.0 && T >= 0.0 && eta_r >= 0.0 && X21 >= 0.0, KTC_EPARAM);
    double v = eta_r / (1.0 + eta_r * (1.0 + X21)) * (2.0 * k + 3.0 * X21 * T);
    const double cap = sqrt(6.0 * k * T);
    if (v > cap)
        v = cap;
    KTC_RESULT(v);
    ktc_put(k12, v);
    return KTC_OK;
}

int ktc_ahmadi_transport(double eps, double T, double g0, double d, double rho_s, double e, double eps_max,
                         double tau_1, double t12x, double *mu_s, double *kappa_s, double *pcoeff)
{
    int st;
    KTC_FINITE(eps);
    KTC_FINITE(g0);
    KTC_FINITE(eps_max);
    KTC_FINITE(tau_1);
    KTC_FINITE(t12x);
    if ((st = ktc_check_T(T)) || (st = ktc_check_d(d)) || (st = ktc_check_pos(rho_s)) || (st = ktc_check_e(e)))
        return st;
    KTC_REQUIRE(eps > 0.0 && eps < 1.0, KTC_EEPS);
    KTC_REQUIRE(g0 > 0.0 && eps_max > 0.0 && eps_max < 1.0 && tau_1 >= 0.0 && t12x > 0.0, KTC_EPARAM);
    const double sT = sqrt(T);
    const double a = eps < eps_max ? 1.0 - eps / eps_max : 0.0;
    const double fA = 1.0 / (1.0 + tau_1 / t12x * a * a * a);
    const double mu = fA * 0.1045 * (1.0 / g0 + 3.2 * eps + 12.1824 * g0 * eps * eps) * d * rho_s * sT;
    const double ka = 0.1306 * rho_s * d * (1.0 + e * e) * (1.0 / g0 + 4.8 * eps + 12.1184 * eps * eps * g0) * sT;
    KTC_RESULT(mu);
    KTC_RESULT(ka);
    ktc_put(mu_s, mu);
    ktc_put(kappa_s, ka);
    return pcoeff ? ktc_ahmadi_pressure_coeff(eps, g0, rho_s, e, pcoeff) : KTC_OK;
}

int ktc_ahmadi_pressure_coeff(double eps, double g0, double rho_s, double e, double *pcoeff)
{
    int st;
    KTC_FINITE(eps);
    KTC_FINITE(g0);
    if ((st = ktc_check_pos(rho_s)) || (st = ktc_check_e(e)))
        return st;
    KTC_REQUIRE(eps > 0.0 && eps < 1.0, KTC_EEPS);
    KTC_REQUIRE(g0 > 0.0, KTC_EPARAM);
    const double pc = eps * rho_s * ((1.0 + 4.0 * eps * g0) + 0.5 * (1.0 - e * e));
    KTC_RESULT(pc);
    ktc_put(pcoeff, pc);
    return KTC_OK;
}

int ktc_ahmadi_source(double beta, double k, double tau_1, double t12x, double *S)
{
    KTC_FINITE(beta);
    KTC_FINITE(k);
    KTC_FINITE(tau_1);
    KTC_FINITE(t12x);
    KTC_REQUIRE(beta >= 0.0 && k >= 0.0 && tau_1 >= 0.0 && t12x > 0.0, KTC_EPARAM);
    const double v = tau_1 > 0.0 ? 2.0 * beta * k / (1.0 + t12x / tau_1) : 0.0;
    KTC_RESULT(v);
    ktc_put(S, v);
    return KTC_OK;
}

int ktc_ahmadi_cmu(double C_mu, double eps, double eps_max, double tau_1, double t12x, double *cmu)
{
    KTC_FINITE(C_mu);
    KTC_FINITE(eps);
    KTC_FINITE(eps_max);
    KTC_FINITE(tau_1);
    KTC_FINITE(t12x);
    KTC_REQUIRE(C_mu > 0.0 && eps >= 0.0 && eps_max > 0.0 && tau_1 > 0.0 && t12x >= 0.0, KTC_EPARAM);
    const double r = eps / eps_max;
    const double v = C_mu / (1.0 + t12x / tau_1 * r * r * r);
    KTC_RESULT(v);
    ktc_put(cmu, v);
    return KTC_OK;
}

int ktc_lun1984_transport(double eps, double T, double g0, double d, double rho_s, double e, double alpha,
                          double beta, double *mu_s, double *kappa_s, double *mu_b)
{
    int st;
    KTC_FINITE(eps);
    KTC_FINITE(g0);
    KTC_FINITE(alpha);
    KTC_FINITE(beta);
    if ((st = ktc_check_T(T)) || (st = ktc_check_d(d)) || (st = ktc_check_pos(rho_s)) || (st = ktc_check_e(e)))
        return st;
    KTC_REQUIRE(eps > 0.0 && eps < 1.0, KTC_EEPS);
    KTC_REQUIRE(g0 > 0.0 && alpha >= 0.0 && beta >= 0.0, KTC_EPARAM);
    const double eta = 0.5 * (1.0 + e), eg = eps * g0, sT = sqrt(KTC_PI * T);
    const double mu = 5.0 / 96.0 * d * rho_s * sT;
    const double mub = 256.0 / (5.0 * KTC_PI) * mu * eps * eg;
    const double K = 75.0 * rho_s * d * sT / (48.0 * eta * (41.0 - 33.0 * eta));
    double mus_ = 0.0, kap = 0.0;
    if (T > 0.0) {
        const double den = rho_s * rho_s * eps * eg * T;
        const double mustar = mu / (1.0 + 2.0 * beta * mu / den);
        const double Kstar = K / (1.0 + 1.2 * beta * K / den);
        mus_ = (2.0 + alpha) / 3.0 *
               (mustar / (eta * (2.0 - eta) * g0) * (1.0 + 1.6 * eta * eg) * (1.0 + 1.6 * eta * (3.0 * eta - 2.0) * eg) +
                0.6 * eta * mub);
        kap = Kstar / g0 *
              ((1.0 + 2.4 * eta * eg) * (1.0 + 2.4 * eta * eta * (4.0 * eta - 3.0) * eg) +
               64.0 / (25.0 * KTC_PI) * (41.0 - 33.0 * eta) * (eta * eg) * (eta * eg));
    }
    KTC_RESULT(mus_);
    KTC_RESULT(kap);
    KTC_RESULT(mub);
    ktc_put(mu_s, mus_);
    ktc_put(kappa_s, kap);
    ktc_put(mu_b, mub);
    return KTC_OK;
}

int ktc_koch_sangani_source(double eps, double g0, double mu_g, double d, double rho_s, double slip2, double T,
                            double *S)
{
    int st;
    KTC_FINITE(eps);
    KTC_FINITE(g0);
    KTC_FINITE(mu_g);
    KTC_FINITE(slip2);
    KTC_FINITE(T);
    if ((st = ktc_check_d(d)) || (st = ktc_check_pos(rho_s)))
        return st;
    KTC_REQUIRE(eps >= 0.0 && eps < 1.0, KTC_EEPS);
    KTC_REQUIRE(g0 > 0.0 && mu_g >= 0.0 && slip2 >= 0.0, KTC_EPARAM);
    KTC_REQUIRE(T > 0.0, KTC_ETEMP);
    const double v = 81.0 * eps * mu_g * mu_g * slip2 / (g0 * d * d * d * rho_s * sqrt(KTC_PI * T));
    KTC_RESULT(v);
    ktc_put(S, v);
    return KTC_OK;
}
