/* Regime diagnostics: see ktc/regime.h for the formulas and domains.
 * Every quotient and product is guarded before it is formed, so that no input
 * raises a floating-point exception (OpenFOAM traps overflow). */
#include <float.h>
#include "ktc/regime.h"
#include "ktc/drag.h"
#include "internal.h"

/* q = num / den for num >= 0 and den > 0, both finite; KTC_ERANGE on overflow */
static int safe_div(double num, double den, double *q)
{
    if (den < 1.0 && num > den * DBL_MAX)
        return KTC_ERANGE;
    *q = num / den;
    return KTC_OK;
}

/* p = a * b for a, b >= 0 finite; KTC_ERANGE on overflow */
static int safe_mul(double a, double b, double *p)
{
    if (a > 1.0 && b > DBL_MAX / a)
        return KTC_ERANGE;
    *p = a * b;
    return KTC_OK;
}

/* s = a + b for a, b >= 0 finite; KTC_ERANGE on overflow */
static int safe_add(double a, double b, double *s)
{
    if (a > DBL_MAX - b)
        return KTC_ERANGE;
    *s = a + b;
    return KTC_OK;
}

static int nonneg(double x)
{
    KTC_FINITE(x);
    KTC_REQUIRE(x >= 0.0, KTC_EPARAM);
    return KTC_OK;
}

int ktc_time_scale(double rate, double t_max, double *t)
{
    int st;
    if ((st = nonneg(rate)))
        return st;
    KTC_FINITE(t_max);
    KTC_REQUIRE(t_max == 0.0 || t_max >= DBL_MIN, KTC_EPARAM);
    double v;
    if (t_max > 0.0) {
        v = rate <= 1.0 / t_max ? t_max : 1.0 / rate;
    } else {
        KTC_REQUIRE(rate > 0.0, KTC_ESINGULAR);
        if ((st = safe_div(1.0, rate, &v)))
            return st;
    }
    ktc_put(t, v);
    return KTC_OK;
}

int ktc_time_scale_array(size_t n, const double *rate, double t_max, double *t, size_t *ibad)
{
    KTC_REQUIRE(n == 0 || rate, KTC_EARG);
    for (size_t i = 0; i < n; ++i) {
        int st = ktc_time_scale(rate[i], t_max, t ? t + i : NULL);
        if (st)
            return ktc_array_fail(st, i, ibad);
    }
    return KTC_OK;
}

int ktc_eddy_time(double shear_rate, double t_max, double *t_eddy)
{
    return ktc_time_scale(shear_rate, t_max, t_eddy);
}

int ktc_eddy_time_array(size_t n, const double *shear_rate, double t_max, double *t_eddy,
                        size_t *ibad)
{
    return ktc_time_scale_array(n, shear_rate, t_max, t_eddy, ibad);
}

int ktc_relaxation_time(double rho_s, double beta_over_eps, double *t12x)
{
    int st;
    if ((st = ktc_check_pos(rho_s)) || (st = nonneg(beta_over_eps)))
        return st;
    KTC_REQUIRE(beta_over_eps > 0.0, KTC_ESINGULAR);
    double v;
    if ((st = safe_div(rho_s, beta_over_eps, &v)))
        return st;
    ktc_put(t12x, v);
    return KTC_OK;
}

int ktc_relaxation_time_array(size_t n, const ktc_cell_props *pp, const double *beta_over_eps,
                              double *t12x, size_t *ibad)
{
    KTC_REQUIRE(n == 0 || (beta_over_eps && pp && pp->rho_s), KTC_EARG);
    for (size_t i = 0; i < n; ++i) {
        int st = ktc_relaxation_time(ktc_cell_rho(pp, i), beta_over_eps[i], t12x ? t12x + i : NULL);
        if (st)
            return ktc_array_fail(st, i, ibad);
    }
    return KTC_OK;
}

int ktc_stokes_number(double t12x, double t_eddy, double *St)
{
    int st;
    if ((st = nonneg(t12x)) || (st = nonneg(t_eddy)))
        return st;
    KTC_REQUIRE(t_eddy > 0.0, KTC_EPARAM);
    double v;
    if ((st = safe_div(t12x, t_eddy, &v)))
        return st;
    ktc_put(St, v);
    return KTC_OK;
}

int ktc_stokes_number_array(size_t n, const double *t12x, const double *t_eddy, double *St,
                            size_t *ibad)
{
    KTC_REQUIRE(n == 0 || (t12x && t_eddy), KTC_EARG);
    for (size_t i = 0; i < n; ++i) {
        int st = ktc_stokes_number(t12x[i], t_eddy[i], St ? St + i : NULL);
        if (st)
            return ktc_array_fail(st, i, ibad);
    }
    return KTC_OK;
}

int ktc_particle_reynolds(double eps, double rho_g, double mu, double d, double slip_speed,
                          double *Re_p)
{
    int st;
    if ((st = ktc_check_eps01(eps)) || (st = ktc_check_pos(rho_g)) || (st = ktc_check_pos(mu)) ||
        (st = ktc_check_d(d)) || (st = nonneg(slip_speed)))
        return st;
    /* ((((1 - eps) rho_g) |u_r|) d) / mu, each step guarded */
    double v;
    if ((st = safe_mul(1.0 - eps, rho_g, &v)) || (st = safe_mul(v, slip_speed, &v)) ||
        (st = safe_mul(v, d, &v)) || (st = safe_div(v, mu, &v)))
        return st;
    ktc_put(Re_p, v);
    return KTC_OK;
}

int ktc_particle_reynolds_array(size_t n, const double *eps, const double *rho_g,
                                const double *mu, const ktc_cell_props *pp,
                                const double *slip_speed, double *Re_p, size_t *ibad)
{
    KTC_REQUIRE(n == 0 || (eps && rho_g && mu && slip_speed && pp && pp->d), KTC_EARG);
    for (size_t i = 0; i < n; ++i) {
        int st = ktc_particle_reynolds(eps[i], rho_g[i], mu[i], ktc_cell_d(pp, i), slip_speed[i],
                                       Re_p ? Re_p + i : NULL);
        if (st)
            return ktc_array_fail(st, i, ibad);
    }
    return KTC_OK;
}

int ktc_collisional_ratio(double nu_c, double nu_t, double *ratio)
{
    int st;
    if ((st = nonneg(nu_c)) || (st = nonneg(nu_t)))
        return st;
    KTC_REQUIRE(nu_t > 0.0, KTC_ESINGULAR);
    double v;
    if ((st = safe_div(nu_c, nu_t, &v)))
        return st;
    ktc_put(ratio, v);
    return KTC_OK;
}

int ktc_collisional_ratio_array(size_t n, const double *nu_c, const double *nu_t, double *ratio,
                                size_t *ibad)
{
    KTC_REQUIRE(n == 0 || (nu_c && nu_t), KTC_EARG);
    for (size_t i = 0; i < n; ++i) {
        int st = ktc_collisional_ratio(nu_c[i], nu_t[i], ratio ? ratio + i : NULL);
        if (st)
            return ktc_array_fail(st, i, ibad);
    }
    return KTC_OK;
}

int ktc_collisional_share(double nu_c, double nu_t, double *share)
{
    int st;
    if ((st = nonneg(nu_c)) || (st = nonneg(nu_t)))
        return st;
    double sum;
    if ((st = safe_add(nu_t, nu_c, &sum)))
        return st;
    KTC_REQUIRE(sum > 0.0, KTC_ESINGULAR);
    ktc_put(share, nu_c / sum);
    return KTC_OK;
}

int ktc_gas_stress_share(double e, double inv_t12x, double inv_t2c, double *share)
{
    int st;
    if ((st = ktc_check_e(e)) || (st = nonneg(inv_t12x)) || (st = nonneg(inv_t2c)))
        return st;
    const double B = 0.2 * (1.0 + e) * (3.0 - e);
    double gas, coll, den;
    if ((st = safe_mul(2.0, inv_t12x, &gas)) || (st = safe_mul(B, inv_t2c, &coll)) ||
        (st = safe_add(gas, coll, &den)))
        return st;
    KTC_REQUIRE(den > 0.0, KTC_ESINGULAR);
    ktc_put(share, gas / den);
    return KTC_OK;
}

int ktc_collision_relaxation_ratio(double t2c, double t12x, double *ratio)
{
    int st;
    if ((st = nonneg(t2c)) || (st = nonneg(t12x)))
        return st;
    KTC_REQUIRE(t12x > 0.0, KTC_EPARAM);
    double v;
    if ((st = safe_div(t2c, t12x, &v)))
        return st;
    ktc_put(ratio, v);
    return KTC_OK;
}

int ktc_energy_shares(const ktc_energy_terms *t, ktc_energy_terms *share,
                      ktc_energy_terms *gain_share)
{
    int st;
    KTC_REQUIRE(t != NULL, KTC_EARG);
    const double x[6] = {t->production, t->source,    t->conduction,
                         t->pressure_work, t->diss_coll, t->diss_drag};
    double all = 0.0, gain = 0.0;
    for (int k = 0; k < 6; ++k)
        KTC_FINITE(x[k]);
    for (int k = 0; k < 6; ++k) {
        if ((st = safe_add(all, fabs(x[k]), &all)))
            return st;
        if (x[k] > 0.0 && (st = safe_add(gain, x[k], &gain)))
            return st;
    }
    double s[6], g[6];
    for (int k = 0; k < 6; ++k) {
        s[k] = all > 0.0 ? fabs(x[k]) / all : 0.0;
        g[k] = gain > 0.0 && x[k] > 0.0 ? x[k] / gain : 0.0;
    }
    if (share)
        *share = (ktc_energy_terms){s[0], s[1], s[2], s[3], s[4], s[5]};
    if (gain_share)
        *gain_share = (ktc_energy_terms){g[0], g[1], g[2], g[3], g[4], g[5]};
    return KTC_OK;
}

int ktc_energy_shares_array(size_t n, const ktc_energy_terms *t, ktc_energy_terms *share,
                            ktc_energy_terms *gain_share, size_t *ibad)
{
    KTC_REQUIRE(n == 0 || t, KTC_EARG);
    for (size_t i = 0; i < n; ++i) {
        int st = ktc_energy_shares(t + i, share ? share + i : NULL,
                                   gain_share ? gain_share + i : NULL);
        if (st)
            return ktc_array_fail(st, i, ibad);
    }
    return KTC_OK;
}

int ktc_terminal_velocity(ktc_drag_model m, double rho_g, double mu, double d, double rho_s, double g,
                          double *vt)
{
    int st;
    KTC_FINITE(rho_g);
    KTC_FINITE(mu);
    KTC_FINITE(d);
    KTC_FINITE(rho_s);
    KTC_FINITE(g);
    if ((st = ktc_check_d(d)))
        return st;
    KTC_REQUIRE(rho_g > 0.0 && rho_s > rho_g, KTC_EDENS);
    KTC_REQUIRE(mu > 0.0 && g >= 0.0, KTC_EPARAM);
    KTC_REQUIRE(ktc_drag_model_name(m) != NULL, KTC_EMODEL);
    const double w = (rho_s - rho_g) * g; /* net weight per unit particle volume */
    if (w == 0.0) {
        ktc_put(vt, 0.0);
        return KTC_OK;
    }
    /* bracket: the drag per unit volume (beta/eps) v grows at least linearly
     * (Stokes), so doubling reaches the weight */
    double lo = 0.0, hi = 1e-3, f;
    for (int k = 0;; ++k) {
        double bpe;
        if ((st = ktc_drag(m, 0.0, rho_g, mu, d, hi, NULL, &bpe)))
            return st;
        f = bpe * hi - w;
        if (f >= 0.0)
            break;
        lo = hi;
        hi *= 2.0;
        KTC_REQUIRE(k < 200 && isfinite(hi), KTC_ERANGE);
    }
    for (int k = 0; k < 200 && hi - lo > 1e-12 * hi; ++k) {
        const double mid = 0.5 * (lo + hi);
        double bpe;
        if ((st = ktc_drag(m, 0.0, rho_g, mu, d, mid, NULL, &bpe)))
            return st;
        if (bpe * mid < w)
            lo = mid;
        else
            hi = mid;
    }
    ktc_put(vt, 0.5 * (lo + hi));
    return KTC_OK;
}

int ktc_mean_free_path(double eps, double d, double *lambda)
{
    int st;
    KTC_FINITE(eps);
    KTC_FINITE(d);
    if ((st = ktc_check_d(d)) || (st = ktc_check_eps01(eps)))
        return st;
    KTC_REQUIRE(eps > 0.0, KTC_ESINGULAR);
    const double v = d / (6.0 * sqrt(2.0) * eps);
    KTC_RESULT(v);
    ktc_put(lambda, v);
    return KTC_OK;
}
