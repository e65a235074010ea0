/* Johnson-Jackson wall coefficients: see ktc/wall.h. */
#include "ktc/wall.h"
#include "internal.h"

void ktc_jj_params_default(ktc_jj_params *p)
{
    if (!p)
        return;
    p->phi = 0.3;
    p->e_w = 0.9;
    p->eps_max = 0.645;
}

int ktc_jj_wall(const ktc_jj_params *p, double eps, double g0, double rho_s, double T,
                double v_slip, double *c_s, double *q_gen, double *q_diss)
{
    int st;
    KTC_REQUIRE(p != NULL, KTC_EARG);
    KTC_FINITE(p->phi);
    KTC_FINITE(p->e_w);
    KTC_FINITE(p->eps_max);
    KTC_REQUIRE(p->phi >= 0.0 && p->phi <= 1.0, KTC_EPARAM);
    KTC_REQUIRE(p->eps_max > 0.0 && p->eps_max < 1.0, KTC_EPARAM);
    if ((st = ktc_check_e(p->e_w)) || (st = ktc_check_pos(rho_s)) || (st = ktc_check_T(T)))
        return st;
    KTC_FINITE(eps);
    KTC_REQUIRE(eps >= 0.0 && eps < p->eps_max, KTC_EEPS);
    KTC_FINITE(g0);
    KTC_REQUIRE(g0 >= 1.0, KTC_EPARAM);
    KTC_FINITE(v_slip);
    const double sqrt3 = sqrt(3.0);
    const double base = rho_s * eps * g0 * sqrt(T);
    const double cs = KTC_PI * sqrt3 / (6.0 * p->eps_max) * p->phi * base;
    const double qd = KTC_PI * sqrt3 / (4.0 * p->eps_max) * (1.0 - p->e_w * p->e_w) * base * T;
    KTC_RESULT(cs * v_slip * v_slip);
    KTC_RESULT(qd);
    ktc_put(c_s, cs);
    ktc_put(q_gen, cs * v_slip * v_slip);
    ktc_put(q_diss, qd);
    return KTC_OK;
}

/* Jenkins-Louge flat frictional wall, sliding limit: see ktc/wall.h. */
void ktc_jl_params_default(ktc_jl_params *p)
{
    if (!p)
        return;
    p->mu_w = 0.092;
    p->e_w = 0.9;
}

int ktc_jl_wall(const ktc_jl_params *p, double Ps, double T, double *tau_w, double *q_gen,
                double *q_diss)
{
    int st;
    KTC_REQUIRE(p != NULL, KTC_EARG);
    KTC_FINITE(p->mu_w);
    KTC_REQUIRE(p->mu_w >= 0.0 && p->mu_w <= 1.0, KTC_EPARAM);
    if ((st = ktc_check_e(p->e_w)) || (st = ktc_check_T(T)))
        return st;
    KTC_FINITE(Ps);
    KTC_REQUIRE(Ps >= 0.0, KTC_EPARAM);
    const double s3T = sqrt(3.0 * T);
    const double tau = p->mu_w * Ps;
    const double qg = (21.0 / 16.0) * p->mu_w * p->mu_w * (1.0 + p->e_w) * Ps * s3T;
    const double qd = 0.375 * (1.0 - p->e_w) * Ps * s3T;
    KTC_RESULT(tau);
    KTC_RESULT(qg);
    KTC_RESULT(qd);
    ktc_put(tau_w, tau);
    ktc_put(q_gen, qg);
    ktc_put(q_diss, qd);
    return KTC_OK;
}

int ktc_jl_wall_shear(const ktc_jl_params *p, double Ps, double T, double u, double u_small,
                      double *tau, double *dtau_du)
{
    int st;
    double tau_s;
    KTC_FINITE(u);
    KTC_FINITE(u_small);
    KTC_REQUIRE(u_small >= 0.0, KTC_EPARAM);
    if ((st = ktc_jl_wall(p, Ps, T, &tau_s, NULL, NULL)))
        return st;
    const double u0 = sqrt(3.0 * T) + u_small;
    KTC_REQUIRE(u0 > 0.0, KTC_EPARAM);
    const double r = sqrt(u * u + u0 * u0);
    const double t = tau_s * u / r;
    const double dt = tau_s * u0 * u0 / (r * r * r);
    KTC_RESULT(t);
    KTC_RESULT(dt);
    ktc_put(tau, t);
    ktc_put(dtau_du, dt);
    return KTC_OK;
}
