/* The k-epsilon model of the gas with wall functions: see ktc/turbulence.h. */
#include "ktc/turbulence.h"
#include "internal.h"

void ktc_ke_params_default(ktc_ke_params *p)
{
    if (!p)
        return;
    *p = (ktc_ke_params){0.09, 1.0, 1.3, 1.44, 1.92, 1.2, 0.42, 9.81};
}

static int ke_check(const ktc_ke_params *p)
{
    KTC_REQUIRE(p != NULL, KTC_EARG);
    KTC_FINITE(p->C_mu);
    KTC_FINITE(p->kappa);
    KTC_FINITE(p->E);
    KTC_REQUIRE(p->C_mu > 0.0 && p->kappa > 0.0 && p->E > 1.0, KTC_EPARAM);
    return KTC_OK;
}

int ktc_ke_viscosity(const ktc_ke_params *p, double rho, double k, double epsilon, double *mu_t)
{
    int st;
    if ((st = ke_check(p)) || (st = ktc_check_pos(rho)))
        return st;
    KTC_FINITE(k);
    KTC_FINITE(epsilon);
    KTC_REQUIRE(k >= 0.0 && epsilon > 0.0, KTC_EPARAM);
    const double v = rho * p->C_mu * k * k / epsilon;
    KTC_RESULT(v);
    ktc_put(mu_t, v);
    return KTC_OK;
}

int ktc_ke_lagrangian_time(const ktc_ke_params *p, double k, double epsilon, double *t_L)
{
    int st;
    if ((st = ke_check(p)))
        return st;
    KTC_FINITE(k);
    KTC_FINITE(epsilon);
    KTC_REQUIRE(k >= 0.0 && epsilon > 0.0, KTC_EPARAM);
    const double v = 1.5 * p->C_mu * k / epsilon;
    KTC_RESULT(v);
    ktc_put(t_L, v);
    return KTC_OK;
}

int ktc_ke_wall(const ktc_ke_params *p, double rho, double nu, double y_P, double V_P, double k_P,
                double *tau_w, double *P_w, double *D_w, double *eps_P, double *yplus)
{
    int st;
    if ((st = ke_check(p)) || (st = ktc_check_pos(rho)) || (st = ktc_check_pos(nu)))
        return st;
    KTC_FINITE(y_P);
    KTC_FINITE(V_P);
    KTC_FINITE(k_P);
    KTC_REQUIRE(y_P > 0.0 && k_P > 0.0, KTC_EPARAM);
    const double cm4 = pow(p->C_mu, 0.25), sk = sqrt(k_P);
    const double yp = cm4 * sk * y_P / nu, lg = log(p->E * yp);
    ktc_put(yplus, yp);
    KTC_REQUIRE(lg > 0.0, KTC_ERANGE);
    const double tw = rho * cm4 * sk * p->kappa * V_P / lg;
    const double Pw = rho * cm4 * cm4 * k_P * fabs(V_P) / (y_P * lg);
    const double ep = cm4 * cm4 * cm4 * k_P * sk / (p->kappa * y_P);
    KTC_RESULT(tw);
    KTC_RESULT(Pw);
    KTC_RESULT(ep);
    ktc_put(tau_w, tw);
    ktc_put(P_w, Pw);
    ktc_put(D_w, rho * ep);
    ktc_put(eps_P, ep);
    return KTC_OK;
}
