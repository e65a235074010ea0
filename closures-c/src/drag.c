/* Drag laws: see ktc/drag.h. */
#include <string.h>
#include "ktc/drag.h"
#include "internal.h"

static double cd_re_sn(double Re, double residual_Re)
{
    return Re < 1000.0 ? 24.0 * (1.0 + 0.15 * pow(Re, 0.687)) : 0.44 * fmax(Re, residual_Re);
}

static int wenyu_eval(double eps, double rho_g, double mu, double d, double ur, double *beta,
                      double *beta_over_eps)
{
    int st;
    if ((st = ktc_check_eps01(eps)) || (st = ktc_check_pos(rho_g)) || (st = ktc_check_pos(mu)) ||
        (st = ktc_check_d(d)))
        return st;
    KTC_FINITE(ur);
    KTC_REQUIRE(ur >= 0.0, KTC_EPARAM);
    const double eg = 1.0 - eps;
    const double Re = eg * rho_g * ur * d / mu;
    const double cdre = cd_re_sn(Re, 0.0);
    const double bpe = 0.75 * cdre * mu * pow(eg, -2.65) / (d * d);
    KTC_RESULT(bpe);
    ktc_put(beta, bpe * eps);
    ktc_put(beta_over_eps, bpe);
    return KTC_OK;
}

int ktc_drag_wenyu(double eps, double rho_g, double mu, double d, double ur, double *beta,
                   double *beta_over_eps)
{
    return wenyu_eval(eps, rho_g, mu, d, ur, beta, beta_over_eps);
}

int ktc_drag_wenyu_array(size_t n, const double *eps, double rho_g, double mu,
                         const ktc_cell_props *pp, const double *ur, double *beta,
                         double *beta_over_eps, size_t *ibad)
{
    return ktc_drag_array(KTC_DRAG_WEN_YU, n, eps, rho_g, mu, pp, ur, beta, beta_over_eps, ibad);
}

static int ergun_eval(double eps, double rho_g, double mu, double d, double ur, double *beta,
                      double *beta_over_eps)
{
    const double eg = 1.0 - eps;
    const double bpe = 150.0 * eps * mu / (eg * d * d) + 1.75 * rho_g * ur / d;
    KTC_RESULT(bpe);
    ktc_put(beta, bpe * eps);
    ktc_put(beta_over_eps, bpe);
    return KTC_OK;
}

static int syamlal_obrien_eval(double eps, double rho_g, double mu, double d, double ur, double *beta,
                               double *beta_over_eps)
{
    const double eg = 1.0 - eps;
    const double Re = rho_g * d * ur / mu;
    const double A = pow(eg, 4.14), B = eg <= 0.85 ? 0.8 * pow(eg, 1.28) : pow(eg, 2.65);
    const double a = 0.06 * Re;
    const double Vr = 0.5 * (A - a + sqrt(a * a + 0.12 * Re * (2.0 * B - A) + A * A));
    KTC_REQUIRE(Vr > 0.0, KTC_ERANGE);
    /* C_D Re = (0.63 sqrt(Re) + 4.8 sqrt(V_r))^2: finite at Re = 0 */
    const double sq = 0.63 * sqrt(Re) + 4.8 * sqrt(Vr);
    const double cdre = sq * sq;
    /* beta / eps = (3/4) eps_g rho_g C_D |u_r| / (V_r^2 d) = (3/4) eps_g mu C_D Re / (V_r^2 d^2) */
    const double bpe = 0.75 * eg * mu * cdre / (Vr * Vr * d * d);
    KTC_RESULT(bpe);
    ktc_put(beta, bpe * eps);
    ktc_put(beta_over_eps, bpe);
    return KTC_OK;
}

int ktc_drag(ktc_drag_model m, double eps, double rho_g, double mu, double d, double ur, double *beta,
             double *beta_over_eps)
{
    int st;
    switch (m) {
    case KTC_DRAG_WEN_YU:
        return wenyu_eval(eps, rho_g, mu, d, ur, beta, beta_over_eps);
    case KTC_DRAG_GIDASPOW:
        /* Wen & Yu where eps_g >= 0.8 (its domain checks apply to both branches) */
        if ((st = wenyu_eval(eps, rho_g, mu, d, ur, beta, beta_over_eps)))
            return st;
        return 1.0 - eps >= 0.8 ? KTC_OK : ergun_eval(eps, rho_g, mu, d, ur, beta, beta_over_eps);
    case KTC_DRAG_SYAMLAL_OBRIEN:
        if ((st = ktc_check_eps01(eps)) || (st = ktc_check_pos(rho_g)) || (st = ktc_check_pos(mu)) ||
            (st = ktc_check_d(d)))
            return st;
        KTC_FINITE(ur);
        KTC_REQUIRE(ur >= 0.0, KTC_EPARAM);
        return syamlal_obrien_eval(eps, rho_g, mu, d, ur, beta, beta_over_eps);
    }
    return KTC_EMODEL;
}

int ktc_drag_array(ktc_drag_model m, size_t n, const double *eps, double rho_g, double mu,
                   const ktc_cell_props *pp, const double *ur, double *beta,
                   double *beta_over_eps, size_t *ibad)
{
    KTC_REQUIRE(n == 0 || (eps && ur && pp && pp->d), KTC_EARG);
    for (size_t i = 0; i < n; ++i) {
        int st = ktc_drag(m, eps[i], rho_g, mu, ktc_cell_d(pp, i), ur[i], beta ? beta + i : NULL,
                          beta_over_eps ? beta_over_eps + i : NULL);
        if (st)
            return ktc_array_fail(st, i, ibad);
    }
    return KTC_OK;
}

const char *ktc_drag_model_name(ktc_drag_model m)
{
    switch (m) {
    case KTC_DRAG_WEN_YU:
        return "wenYu";
    case KTC_DRAG_GIDASPOW:
        return "gidaspow";
    case KTC_DRAG_SYAMLAL_OBRIEN:
        return "syamlalOBrien";
    }
    return NULL;
}

int ktc_filtered_drag_factor(double eps, double delta_star, double y_star, int wall, double *F)
{
    int st;
    if ((st = ktc_check_eps01(eps)))
        return st;
    KTC_FINITE(delta_star);
    KTC_FINITE(y_star);
    KTC_REQUIRE(delta_star >= 0.0 && y_star >= 0.0, KTC_EPARAM);
    double h;
    if (eps < 0.0012)
        h = 2.7 * pow(eps, 0.234);
    else if (eps < 0.014)
        h = -0.019 / pow(eps, 0.455) + 0.963;
    else if (eps < 0.25)
        h = 0.868 * exp(-0.38 * eps) - 0.176 * exp(-119.2 * eps);
    else if (eps < 0.455)
        h = -4.59e-5 * exp(19.75 * eps) + 0.852 * exp(-0.268 * eps);
    else if (eps <= 0.59)
        h = (eps - 0.59) * (-1501.0 * eps * eps * eps + 2203.0 * eps * eps - 1054.0 * eps + 162.0);
    else
        h = 0.0;
    const double G = eps < 0.18 ? pow(eps, 0.24) * (1.48 + exp(-18.0 * eps)) : 1.0;
    const double d16 = pow(delta_star, 1.6), f = d16 / (d16 + 0.4);
    const double Fw = wall ? 1.0 / (1.0 + 6.0 * exp(-0.295 * y_star)) : 1.0;
    const double v = (1.0 - f * h * G) * Fw;
    KTC_RESULT(v);
    ktc_put(F, v);
    return KTC_OK;
}

int ktc_stokes_settling_velocity(double g, double d, double rho_s, double rho_g, double mu, double *v)
{
    int st;
    KTC_FINITE(g);
    KTC_FINITE(rho_s);
    KTC_FINITE(rho_g);
    if ((st = ktc_check_d(d)) || (st = ktc_check_pos(mu)))
        return st;
    KTC_REQUIRE(g >= 0.0 && rho_s >= rho_g, KTC_EPARAM);
    const double x = g * d * d * (rho_s - rho_g) / (18.0 * mu);
    KTC_RESULT(x);
    ktc_put(v, x);
    return KTC_OK;
}

int ktc_slip_speed(double dU, double T, int fluctuations, double *ur)
{
    int st;
    KTC_FINITE(dU);
    if ((st = ktc_check_T(T)))
        return st;
    const double v = sqrt(dU * dU + (fluctuations ? 8.0 * T / KTC_PI : 0.0));
    KTC_RESULT(v);
    ktc_put(ur, v);
    return KTC_OK;
}

void ktc_foam_drag_params_default(ktc_foam_drag_params *p)
{
    if (!p)
        return;
    p->model = KTC_FOAM_DRAG_GIDASPOW_ERGUN_WEN_YU;
    p->residual_Re = 1e-3;
    p->residual_alpha_d = 1e-6;
    p->residual_alpha_c = 1e-6;
}

static double cdre_wenyu(const ktc_foam_drag_params *p, double ad, double ac, double Re)
{
    const double a2 = fmax(1.0 - ad, p->residual_alpha_c);
    const double Res = a2 * Re;
    const double CdsRes = cd_re_sn(Res, p->residual_Re);
    return CdsRes * pow(a2, -3.65) * fmax(ac, p->residual_alpha_c);
}

static double cdre_ergun(const ktc_foam_drag_params *p, double ac, double Re)
{
    return (4.0 / 3.0) * (150 * fmax(1.0 - ac, p->residual_alpha_c) /
                              fmax(ac, p->residual_alpha_c) +
                          1.75 * Re);
}

static int foam_drag_eval(const ktc_foam_drag_params *p, double ad, double ac, double magUr,
                          double d, double rho_c, double nu_c, double *K)
{
    int st;
    KTC_FINITE(ad);
    KTC_FINITE(ac);
    KTC_FINITE(magUr);
    KTC_REQUIRE(ad >= 0.0 && ad <= 1.0 && ac >= 0.0 && ac <= 1.0, KTC_EEPS);
    KTC_REQUIRE(magUr >= 0.0, KTC_EPARAM);
    if ((st = ktc_check_d(d)) || (st = ktc_check_pos(rho_c)) || (st = ktc_check_pos(nu_c)))
        return st;
    const double Re = magUr * d / nu_c;
    double cdre;
    switch (p->model) {
    case KTC_FOAM_DRAG_SCHILLER_NAUMANN:
        cdre = cd_re_sn(Re, p->residual_Re);
        break;
    case KTC_FOAM_DRAG_WEN_YU:
        cdre = cdre_wenyu(p, ad, ac, Re);
        break;
    case KTC_FOAM_DRAG_ERGUN:
        cdre = cdre_ergun(p, ac, Re);
        break;
    case KTC_FOAM_DRAG_GIDASPOW_ERGUN_WEN_YU:
        cdre = (ac - 0.8 >= 0.0) ? cdre_wenyu(p, ad, ac, Re) : cdre_ergun(p, ac, Re);
        break;
    case KTC_FOAM_DRAG_GIDASPOW_SCHILLER_NAUMANN: {
        const double a2 = fmax(1.0 - ad, p->residual_alpha_c);
        const double Res = a2 * Re;
        const double CdsRe = Res < 1000.0 ? 24.0 * (1.0 + 0.15 * pow(Res, 0.687)) / a2
                                          : 0.44 * fmax(Res, p->residual_Re);
        cdre = CdsRe * pow(a2, -2.65) * fmax(ac, p->residual_alpha_c);
        break;
    }
    default:
        return KTC_EMODEL;
    }
    const double Ki = 0.75 * cdre * rho_c * nu_c / (d * d);
    const double k = fmax(ad, p->residual_alpha_d) * Ki;
    KTC_RESULT(k);
    ktc_put(K, k);
    return KTC_OK;
}

static int foam_drag_params_check(const ktc_foam_drag_params *p)
{
    KTC_REQUIRE(p != NULL, KTC_EARG);
    KTC_FINITE(p->residual_Re);
    KTC_FINITE(p->residual_alpha_d);
    KTC_FINITE(p->residual_alpha_c);
    KTC_REQUIRE(p->residual_Re >= 0.0 && p->residual_alpha_d >= 0.0 && p->residual_alpha_c >= 0.0,
                KTC_EPARAM);
    KTC_REQUIRE((int)p->model >= 0 && (int)p->model <= 4, KTC_EMODEL);
    return KTC_OK;
}

int ktc_foam_drag_K(const ktc_foam_drag_params *p, double alpha_d, double alpha_c, double magUr,
                    double d, double rho_c, double nu_c, double *K)
{
    int st = foam_drag_params_check(p);
    if (st)
        return st;
    return foam_drag_eval(p, alpha_d, alpha_c, magUr, d, rho_c, nu_c, K);
}

int ktc_foam_drag_K_array(const ktc_foam_drag_params *p, size_t n, const double *alpha_d,
                          const double *alpha_c, const double *magUr, const ktc_cell_props *pp,
                          const double *rho_c, const double *nu_c, double *K, size_t *ibad)
{
    int st = foam_drag_params_check(p);
    if (st)
        return ktc_array_fail(st, 0, ibad);
    KTC_REQUIRE(n == 0 || (alpha_d && alpha_c && magUr && rho_c && nu_c && pp && pp->d), KTC_EARG);
    for (size_t i = 0; i < n; ++i) {
        st = foam_drag_eval(p, alpha_d[i], alpha_c[i], magUr[i], ktc_cell_d(pp, i), rho_c[i], nu_c[i],
                            K ? K + i : NULL);
        if (st)
            return ktc_array_fail(st, i, ibad);
    }
    return KTC_OK;
}

static const char *const drag_names[] = {"SchillerNaumann", "WenYu", "Ergun",
                                         "GidaspowErgunWenYu", "GidaspowSchillerNaumann"};

const char *ktc_foam_drag_model_name(ktc_foam_drag_model m)
{
    if ((int)m < 0 || (int)m > 4)
        return "unknown";
    return drag_names[m];
}

int ktc_foam_drag_model_from_name(const char *name, ktc_foam_drag_model *m)
{
    KTC_REQUIRE(name && m, KTC_EARG);
    for (int i = 0; i < 5; ++i)
        if (strcmp(name, drag_names[i]) == 0) {
            *m = (ktc_foam_drag_model)i;
            return KTC_OK;
        }
    return KTC_EMODEL;
}
