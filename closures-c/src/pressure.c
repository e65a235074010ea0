/* Granular pressure: see ktc/pressure.h. Operation order follows OpenFOAM v1912. */
#include <string.h>
#include "ktc/pressure.h"
#include "internal.h"
#include "kernels.h"

static int pressure_params(ktc_pressure_model m, double rho, double e)
{
    int st;
    if ((st = ktc_check_pos(rho)) || (st = ktc_check_e(e)))
        return st;
    KTC_REQUIRE((int)m >= 0 && (int)m <= 1, KTC_EMODEL);
    return KTC_OK;
}

/* The formulas, shared by the scalar and the array forms (bit-identical
 * results); operation order as OpenFOAM v1912. */
static inline double lun_c(double eps, double g0, double rho, double e)
{
    return rho * eps * (1.0 + 2.0 * (1.0 + e) * eps * g0);
}

static inline double lun_dc(double eps, double g0, double g0p, double rho, double e)
{
    return rho * (1.0 + eps * (1.0 + e) * (4.0 * g0 + 2.0 * g0p * eps));
}

static inline double sro_c(double eps, double g0, double rho, double e)
{
    return 2.0 * rho * (1.0 + e) * (eps * eps) * g0;
}

static inline double sro_dc(double eps, double g0, double g0p, double rho, double e)
{
    return rho * eps * (1.0 + e) * (4.0 * g0 + 2.0 * g0p * eps);
}

/* per-cell part; the scalar parameters are checked by the caller */
static int pressure_eval(ktc_pressure_model m, double eps, double g0, double g0p, double rho,
                         double e, double *coeff, double *dcoeff)
{
    int st;
    if ((st = ktc_check_eps01(eps)))
        return st;
    KTC_FINITE(g0);
    KTC_REQUIRE(g0 >= 1.0, KTC_EPARAM);
    if (dcoeff) {
        KTC_FINITE(g0p);
        KTC_REQUIRE(g0p >= 0.0, KTC_EPARAM);
    }
    double c, dc = 0.0;
    switch (m) {
    case KTC_PRESSURE_LUN:
        c = lun_c(eps, g0, rho, e);
        if (dcoeff)
            dc = lun_dc(eps, g0, g0p, rho, e);
        break;
    case KTC_PRESSURE_SYAMLAL_ROGERS_OBRIEN:
        c = sro_c(eps, g0, rho, e);
        if (dcoeff)
            dc = sro_dc(eps, g0, g0p, rho, e);
        break;
    default:
        return KTC_EMODEL;
    }
    if (coeff) /* only a requested output can overflow (as in the array fast paths) */
        KTC_RESULT(c);
    KTC_RESULT(dc);
    ktc_put(coeff, c);
    ktc_put(dcoeff, dc);
    return KTC_OK;
}

int ktc_pressure_coeff(ktc_pressure_model m, double eps, double g0, double g0p, double rho_s,
                       double e, double *coeff, double *dcoeff)
{
    int st = pressure_params(m, rho_s, e);
    return st ? st : pressure_eval(m, eps, g0, g0p, rho_s, e, coeff, dcoeff);
}

/* Arithmetic loops of the array form (inputs already in the domain); each
 * also accumulates the finiteness check of its results (kernels.h). Returns
 * nonzero if some result is not finite. This loop and the domain check below
 * have AVX2 clones (KTC_KERNEL): 2.2 us instead of 5.0 us for both passes
 * over 6000 cells (docs/foam-wrapper.md, "Current figures"). */
KTC_KERNEL static int pressure_loops(ktc_pressure_model m, size_t n, const double *eps, const double *g0,
                          const double *g0p, const double *rho_s, size_t s, double e, double *coeff,
                          double *dcoeff)
{
    uint64_t bad = 0;
    if (m == KTC_PRESSURE_LUN) {
        if (coeff)
            for (size_t i = 0; i < n; ++i) {
                const double v = lun_c(eps[i], g0[i], rho_s[i * s], e);
                coeff[i] = v;
                bad |= ktc_nonfinite(v);
            }
        if (dcoeff)
            for (size_t i = 0; i < n; ++i) {
                const double v = lun_dc(eps[i], g0[i], g0p[i], rho_s[i * s], e);
                dcoeff[i] = v;
                bad |= ktc_nonfinite(v);
            }
    } else {
        if (coeff)
            for (size_t i = 0; i < n; ++i) {
                const double v = sro_c(eps[i], g0[i], rho_s[i * s], e);
                coeff[i] = v;
                bad |= ktc_nonfinite(v);
            }
        if (dcoeff)
            for (size_t i = 0; i < n; ++i) {
                const double v = sro_dc(eps[i], g0[i], g0p[i], rho_s[i * s], e);
                dcoeff[i] = v;
                bad |= ktc_nonfinite(v);
            }
    }
    return ktc_flagged(bad);
}

/* pass 1: the domain of every input cell, in one pass */
KTC_KERNEL static int pressure_inputs_bad(size_t n, const double *eps, const double *g0, const double *g0p)
{
    const ktc_range re = ktc_range_of(0.0, 1.0), rg = ktc_range_of(1.0, INFINITY),
                    rp = ktc_range_of(0.0, INFINITY);
    uint64_t bad = 0;
    if (g0p)
        for (size_t i = 0; i < n; ++i)
            bad |= ktc_outside(eps[i], re) | ktc_outside(g0[i], rg) | ktc_outside(g0p[i], rp);
    else
        for (size_t i = 0; i < n; ++i)
            bad |= ktc_outside(eps[i], re) | ktc_outside(g0[i], rg);
    return ktc_flagged(bad);
}

int ktc_pressure_coeff_array(ktc_pressure_model m, size_t n, const double *eps, const double *g0,
                             const double *g0p, const ktc_cell_props *pp, double e, double *coeff,
                             double *dcoeff, size_t *ibad)
{
    KTC_REQUIRE(n == 0 || (eps && g0 && (g0p || !dcoeff) && pp && pp->rho_s), KTC_EARG);
    /* pass 1: the domain, branch-free (kernels.h); pass 2: the formulas and the
     * results' finiteness; pass 3, only if either found something: the
     * checked loop (the scalar form per cell), which finds the status and
     * the first bad index */
    if (n > 0 && pressure_params(m, 1.0, e) == KTC_OK && !ktc_props_bad(n, pp->rho_s, pp->stride) &&
        !pressure_inputs_bad(n, eps, g0, dcoeff ? g0p : NULL) &&
        !pressure_loops(m, n, eps, g0, g0p, pp->rho_s, pp->stride, e, coeff, dcoeff))
        return KTC_OK;
    for (size_t i = 0; i < n; ++i) {
        int st = ktc_pressure_coeff(m, eps[i], g0[i], g0p ? g0p[i] : 0.0, ktc_cell_rho(pp, i), e,
                                    coeff ? coeff + i : NULL, dcoeff ? dcoeff + i : NULL);
        if (st)
            return ktc_array_fail(st, i, ibad);
    }
    return KTC_OK;
}

static int particle_pressure_eval(const ktc_radial_params *rp, double eps, double T, double rho,
                                  double e, double *Ps, double *dPs_deps, double *dPs_dT)
{
    int st;
    double g0, g0p, c, dc;
    if ((st = ktc_check_T(T)))
        return st;
    if ((st = ktc_radial_g0(rp, eps, &g0, &g0p)))
        return st;
    if ((st = pressure_params(KTC_PRESSURE_LUN, rho, e)) ||
        (st = pressure_eval(KTC_PRESSURE_LUN, eps, g0, g0p, rho, e, &c, &dc)))
        return st;
    KTC_RESULT(c * T);
    KTC_RESULT(dc * T);
    ktc_put(Ps, c * T);
    ktc_put(dPs_deps, dc * T);
    ktc_put(dPs_dT, c);
    return KTC_OK;
}

int ktc_particle_pressure(const ktc_radial_params *rp, double eps, double T, double rho_s, double e,
                          double *Ps, double *dPs_deps, double *dPs_dT)
{
    return particle_pressure_eval(rp, eps, T, rho_s, e, Ps, dPs_deps, dPs_dT);
}

int ktc_particle_pressure_array(const ktc_radial_params *rp, size_t n, const double *eps,
                                const double *T, const ktc_cell_props *pp, double e, double *Ps,
                                double *dPs_deps, double *dPs_dT, size_t *ibad)
{
    KTC_REQUIRE(n == 0 || (eps && T && pp && pp->rho_s), KTC_EARG);
    for (size_t i = 0; i < n; ++i) {
        int st = particle_pressure_eval(rp, eps[i], T[i], ktc_cell_rho(pp, i), e,
                                        Ps ? Ps + i : NULL,
                                        dPs_deps ? dPs_deps + i : NULL,
                                        dPs_dT ? dPs_dT + i : NULL);
        if (st)
            return ktc_array_fail(st, i, ibad);
    }
    return KTC_OK;
}

const char *ktc_pressure_model_name(ktc_pressure_model m)
{
    switch (m) {
    case KTC_PRESSURE_LUN:
        return "Lun";
    case KTC_PRESSURE_SYAMLAL_ROGERS_OBRIEN:
        return "SyamlalRogersOBrien";
    }
    return "unknown";
}

int ktc_pressure_model_from_name(const char *name, ktc_pressure_model *m)
{
    KTC_REQUIRE(name && m, KTC_EARG);
    if (strcmp(name, "Lun") == 0)
        *m = KTC_PRESSURE_LUN;
    else if (strcmp(name, "SyamlalRogersOBrien") == 0)
        *m = KTC_PRESSURE_SYAMLAL_ROGERS_OBRIEN;
    else
        return KTC_EMODEL;
    return KTC_OK;
}
