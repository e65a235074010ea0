/* One-equation k-l gas turbulence: see ktc/turbulence.h for the formulas and
 * their sources. */
#include "ktc/turbulence.h"
#include "internal.h"

void ktc_kl_params_default(ktc_kl_params *p)
{
    if (!p)
        return;
    p->C_mu = 0.09;
    p->sigma_k = 1.0;
    p->A_mu = 70.0;
    p->A_eps = 5.08;
}

static int kl_check(const ktc_kl_params *p)
{
    KTC_REQUIRE(p != NULL, KTC_EARG);
    KTC_FINITE(p->C_mu);
    KTC_FINITE(p->sigma_k);
    KTC_FINITE(p->A_mu);
    KTC_FINITE(p->A_eps);
    KTC_REQUIRE(p->C_mu > 0.0 && p->C_mu < 1.0 && p->sigma_k > 0.0, KTC_EPARAM);
    KTC_REQUIRE(p->A_mu >= 0.0 && p->A_eps >= 0.0, KTC_EPARAM);
    return KTC_OK;
}

/* Wolfshtein damping 1 - exp(-Re_y/A) and its derivative in k (A = 0: 1, 0) */
static inline void damping(double A, double y, double k, double nu, double *f, double *df_dk)
{
    if (A <= 0.0) {
        *f = 1.0;
        *df_dk = 0.0;
        return;
    }
    const double sk = sqrt(k), rey = y * sk / nu, ex = exp(-rey / A);
    *f = 1.0 - ex;
    /* dRe_y/dk = y / (2 nu sqrt k) */
    *df_dk = sk > 0.0 ? ex / A * y / (2.0 * nu * sk) : 0.0;
}

static int kl_inputs(const ktc_kl_params *p, double rho, double nu, double l, double y, double k)
{
    int st;
    if ((st = kl_check(p)) || (st = ktc_check_pos(rho)) || (st = ktc_check_pos(nu)))
        return st;
    KTC_FINITE(l);
    KTC_FINITE(y);
    KTC_FINITE(k);
    KTC_REQUIRE(l >= 0.0 && y >= 0.0 && k >= 0.0, KTC_EPARAM);
    return KTC_OK;
}

int ktc_kl_viscosity(const ktc_kl_params *p, double rho, double nu, double l, double y, double k,
                     double *mu_t, double *dmu_dk)
{
    int st = kl_inputs(p, rho, nu, l, y, k);
    if (st)
        return st;
    double f, df;
    damping(p->A_mu, y, k, nu, &f, &df);
    const double c = rho * pow(p->C_mu, 0.25) * l, sk = sqrt(k);
    const double m = c * sk * f;
    /* d(sqrt(k) f)/dk = f / (2 sqrt k) + sqrt(k) df/dk; at k = 0 with damping
     * f ~ sqrt(k), so the product is ~ k and the derivative is finite */
    double dm = 0.0;
    if (sk > 0.0)
        dm = c * (f / (2.0 * sk) + sk * df);
    else if (p->A_mu > 0.0)
        dm = c * y / (p->A_mu * nu);
    KTC_RESULT(m);
    KTC_RESULT(dm);
    ktc_put(mu_t, m);
    ktc_put(dmu_dk, dm);
    return KTC_OK;
}

int ktc_kl_dissipation(const ktc_kl_params *p, double rho, double nu, double l, double y, double k,
                       double *D, double *dD_dk)
{
    int st = kl_inputs(p, rho, nu, l, y, k);
    if (st)
        return st;
    KTC_REQUIRE(l > 0.0 && y > 0.0, KTC_EPARAM);
    double f, df;
    damping(p->A_eps, y, k, nu, &f, &df);
    const double c = rho * pow(p->C_mu, 0.75) / l, sk = sqrt(k);
    double v, dv;
    if (p->A_eps > 0.0 && sk > 0.0) {
        v = c * k * sk / f;
        dv = c * (1.5 * sk / f - k * sk * df / (f * f));
    } else if (p->A_eps > 0.0) {
        /* k -> 0: f ~ y sqrt(k) / (nu A), so D ~ c k nu A / y */
        v = 0.0;
        dv = c * nu * p->A_eps / y;
    } else {
        v = c * k * sk;
        dv = 1.5 * c * sk;
    }
    KTC_RESULT(v);
    KTC_RESULT(dv);
    ktc_put(D, v);
    ktc_put(dD_dk, dv);
    return KTC_OK;
}

int ktc_kl_particle_sink(const ktc_kl_params *p, double beta, double inv_t12x, double l, double k,
                         double *Pi)
{
    int st;
    if ((st = kl_check(p)))
        return st;
    KTC_FINITE(beta);
    KTC_FINITE(inv_t12x);
    KTC_FINITE(l);
    KTC_FINITE(k);
    KTC_REQUIRE(beta >= 0.0 && inv_t12x >= 0.0 && l >= 0.0 && k >= 0.0, KTC_EPARAM);
    double v = 0.0;
    if (k > 0.0) {
        const double eta = 1.5 * pow(p->C_mu, 0.25) * l / sqrt(k) * inv_t12x; /* t_L / t12_x */
        v = 2.0 * beta * k / (1.0 + eta);
    }
    KTC_RESULT(v);
    ktc_put(Pi, v);
    return KTC_OK;
}

int ktc_kl_wall_k(const ktc_kl_params *p, double u_tau, double *k)
{
    int st;
    if ((st = kl_check(p)))
        return st;
    KTC_FINITE(u_tau);
    KTC_REQUIRE(u_tau >= 0.0, KTC_EPARAM);
    const double v = u_tau * u_tau / sqrt(p->C_mu);
    KTC_RESULT(v);
    ktc_put(k, v);
    return KTC_OK;
}

int ktc_kl_lagrangian_time(const ktc_kl_params *p, double l, double k, double *t_L)
{
    int st;
    if ((st = kl_check(p)))
        return st;
    KTC_FINITE(l);
    KTC_FINITE(k);
    KTC_REQUIRE(l > 0.0 && k > 0.0, KTC_EPARAM);
    const double v = 1.5 * pow(p->C_mu, 0.25) * l / sqrt(k);
    KTC_RESULT(v);
    ktc_put(t_L, v);
    return KTC_OK;
}

int ktc_kl_k_from_viscosity(const ktc_kl_params *p, double rho, double l, double mu_t, double *k)
{
    int st;
    if ((st = kl_check(p)) || (st = ktc_check_pos(rho)))
        return st;
    KTC_FINITE(l);
    KTC_FINITE(mu_t);
    KTC_REQUIRE(l > 0.0 && mu_t >= 0.0, KTC_EPARAM);
    const double q = mu_t / (rho * pow(p->C_mu, 0.25) * l);
    KTC_RESULT(q * q);
    ktc_put(k, q * q);
    return KTC_OK;
}
