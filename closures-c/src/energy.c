/* Granular energy sources and sinks: see ktc/energy.h. */
#include "ktc/energy.h"
#include "ktc/regime.h"
#include "ktc/transport.h"
#include "ktc/turbulence.h"
#include "internal.h"

static int gamma_eval(double eps, double T, double g0, double rho, double d, double e,
                      double residual_alpha, double *gamma)
{
    int st;
    if ((st = ktc_check_eps01(eps)) || (st = ktc_check_T(T)) || (st = ktc_check_pos(rho)) ||
        (st = ktc_check_d(d)) || (st = ktc_check_e(e)))
        return st;
    KTC_FINITE(g0);
    KTC_REQUIRE(g0 >= 1.0, KTC_EPARAM);
    KTC_FINITE(residual_alpha);
    KTC_REQUIRE(residual_alpha >= 0.0, KTC_EPARAM);
    const double sqrtPi = sqrt(KTC_PI);
    const double g = 12.0 * (1.0 - e * e) * fmax(eps * eps, residual_alpha) * rho * g0 *
                     (1.0 / d) * sqrt(T) / sqrtPi;
    KTC_RESULT(g);
    ktc_put(gamma, g);
    return KTC_OK;
}

int ktc_collisional_dissipation(double eps, double T, double g0, double rho_s, double d, double e,
                                double *gamma, double *I)
{
    double g;
    int st = gamma_eval(eps, T, g0, rho_s, d, e, 0.0, &g);
    if (st)
        return st;
    KTC_RESULT(g * T);
    ktc_put(gamma, g);
    ktc_put(I, -g * T);
    return KTC_OK;
}

int ktc_collisional_dissipation_array(size_t n, const double *eps, const double *T,
                                      const double *g0, const ktc_cell_props *pp, double e,
                                      double *gamma, double *I, size_t *ibad)
{
    KTC_REQUIRE(n == 0 || (eps && T && g0 && pp && pp->d && pp->rho_s), KTC_EARG);
    for (size_t i = 0; i < n; ++i) {
        int st = ktc_collisional_dissipation(eps[i], T[i], g0[i], ktc_cell_rho(pp, i),
                                             ktc_cell_d(pp, i), e,
                                             gamma ? gamma + i : NULL, I ? I + i : NULL);
        if (st)
            return ktc_array_fail(st, i, ibad);
    }
    return KTC_OK;
}

int ktc_foam_gamma_coeff(double eps, double T, double g0, double rho, double d, double e,
                         double residual_alpha, double *gamma)
{
    return gamma_eval(eps, T, g0, rho, d, e, residual_alpha, gamma);
}

int ktc_foam_gamma_coeff_array(size_t n, const double *eps, const double *T, const double *g0,
                               const ktc_cell_props *pp, double e, double residual_alpha,
                               double *gamma, size_t *ibad)
{
    KTC_REQUIRE(n == 0 || (eps && T && g0 && pp && pp->d && pp->rho_s), KTC_EARG);
    for (size_t i = 0; i < n; ++i) {
        int st = gamma_eval(eps[i], T[i], g0[i], ktc_cell_rho(pp, i), ktc_cell_d(pp, i), e,
                            residual_alpha,
                            gamma ? gamma + i : NULL);
        if (st)
            return ktc_array_fail(st, i, ibad);
    }
    return KTC_OK;
}

int ktc_drag_dissipation(double beta, double T, double *J1, double *rate)
{
    int st;
    KTC_FINITE(beta);
    KTC_REQUIRE(beta >= 0.0, KTC_EPARAM);
    if ((st = ktc_check_T(T)))
        return st;
    const double j1 = 3.0 * beta;
    KTC_RESULT(j1 * T);
    ktc_put(J1, j1);
    ktc_put(rate, -j1 * T);
    return KTC_OK;
}

static int J2_eval(double beta, double d, double slip2, double eps, double rho, double T,
                   double residual_alpha, double theta_small, double *J2)
{
    int st;
    KTC_FINITE(beta);
    KTC_FINITE(slip2);
    KTC_FINITE(residual_alpha);
    KTC_FINITE(theta_small);
    KTC_REQUIRE(beta >= 0.0 && slip2 >= 0.0 && residual_alpha >= 0.0 && theta_small >= 0.0,
                KTC_EPARAM);
    if ((st = ktc_check_d(d)) || (st = ktc_check_eps01(eps)) || (st = ktc_check_pos(rho)) ||
        (st = ktc_check_T(T)))
        return st;
    const double sqrtPi = sqrt(KTC_PI);
    const double den = fmax(eps, residual_alpha) * rho * sqrtPi * (sqrt(T) + sqrt(theta_small));
    KTC_REQUIRE(den > 0.0, KTC_ESINGULAR);
    const double j = 0.25 * (beta * beta) * d * slip2 / den;
    KTC_RESULT(j);
    ktc_put(J2, j);
    return KTC_OK;
}

int ktc_foam_J2(double beta, double d, double slip2, double eps, double rho, double T,
                double residual_alpha, double theta_small, double *J2)
{
    return J2_eval(beta, d, slip2, eps, rho, T, residual_alpha, theta_small, J2);
}

int ktc_foam_J2_array(size_t n, const double *beta, const double *slip2, const double *eps,
                      const double *T, const ktc_cell_props *pp, double residual_alpha,
                      double theta_small, double *J2, size_t *ibad)
{
    KTC_REQUIRE(n == 0 || (beta && slip2 && eps && T && pp && pp->d && pp->rho_s), KTC_EARG);
    for (size_t i = 0; i < n; ++i) {
        int st = J2_eval(beta[i], ktc_cell_d(pp, i), slip2[i], eps[i], ktc_cell_rho(pp, i), T[i],
                         residual_alpha, theta_small, J2 ? J2 + i : NULL);
        if (st)
            return ktc_array_fail(st, i, ibad);
    }
    return KTC_OK;
}

void ktc_gas_source_params_default(ktc_gas_source_params *p)
{
    if (!p)
        return;
    p->c_source = 1.0;
    p->fluctuations = 1;
    p->form = KTC_SOURCE_PAPER;
}

int ktc_gas_source_coeff(const ktc_gas_source_params *p, double eps, double mu_eff,
                         double rho_s, double d, double *a)
{
    int st;
    KTC_REQUIRE(p != NULL, KTC_EARG);
    KTC_FINITE(p->c_source);
    KTC_REQUIRE(p->c_source >= 0.0, KTC_EPARAM);
    KTC_REQUIRE(p->form == KTC_SOURCE_PAPER || p->form == KTC_SOURCE_KOCH, KTC_EMODEL);
    if ((st = ktc_check_eps01(eps)) || (st = ktc_check_pos(mu_eff)) ||
        (st = ktc_check_pos(rho_s)) || (st = ktc_check_d(d)))
        return st;
    const double c = p->form == KTC_SOURCE_KOCH ? p->c_source / (2.0 * KTC_SQRT_PI) : p->c_source;
    const double v = c * 162.0 * eps * mu_eff * mu_eff / (rho_s * d * d * d);
    KTC_RESULT(v);
    ktc_put(a, v);
    return KTC_OK;
}

static int source_eval(const ktc_gas_source_params *p, double eps, double mu_eff, double rho_s,
                       double d, double slip2, double T, double *S, double *dS)
{
    double a;
    int st = ktc_gas_source_coeff(p, eps, mu_eff, rho_s, d, &a);
    if (st)
        return st;
    KTC_FINITE(slip2);
    KTC_REQUIRE(slip2 >= 0.0, KTC_EPARAM);
    KTC_FINITE(T);
    KTC_REQUIRE(T > 0.0, KTC_ETEMP);
    const double f = p->fluctuations ? 8.0 / KTC_PI : 0.0;
    const double sT = sqrt(T);
    const double s = a * (slip2 / sT + f * sT);
    const double ds = a * (-0.5 * slip2 / (T * sT) + 0.5 * f / sT);
    KTC_RESULT(s);
    KTC_RESULT(ds);
    ktc_put(S, s);
    ktc_put(dS, ds);
    return KTC_OK;
}

int ktc_gas_source(const ktc_gas_source_params *p, double eps, double mu_eff, double rho_s,
                   double d, double slip2, double T, double *S, double *dS_dT)
{
    return source_eval(p, eps, mu_eff, rho_s, d, slip2, T, S, dS_dT);
}

int ktc_gas_source_array(const ktc_gas_source_params *p, size_t n, const double *eps,
                         const double *mu_eff, const ktc_cell_props *pp, const double *slip2,
                         const double *T, double *S, double *dS_dT, size_t *ibad)
{
    KTC_REQUIRE(n == 0 || (eps && mu_eff && slip2 && T && pp && pp->d && pp->rho_s), KTC_EARG);
    for (size_t i = 0; i < n; ++i) {
        int st = source_eval(p, eps[i], mu_eff[i], ktc_cell_rho(pp, i), ktc_cell_d(pp, i),
                             slip2[i], T[i], S ? S + i : NULL, dS_dT ? dS_dT + i : NULL);
        if (st)
            return ktc_array_fail(st, i, ibad);
    }
    return KTC_OK;
}

int ktc_drag_dissipation_array(size_t n, const double *beta, const double *T, double *J1,
                               double *rate, size_t *ibad)
{
    KTC_REQUIRE(n == 0 || beta, KTC_EARG);
    KTC_REQUIRE(n == 0 || T || !rate, KTC_EARG);
    for (size_t i = 0; i < n; ++i) {
        double j1, r;
        int st = ktc_drag_dissipation(beta[i], T ? T[i] : 0.0, &j1, &r);
        if (st)
            return ktc_array_fail(st, i, ibad);
        ktc_put(J1 ? J1 + i : NULL, j1);
        ktc_put(rate ? rate + i : NULL, r);
    }
    return KTC_OK;
}

int ktc_gas_source_coeff_array(const ktc_gas_source_params *p, size_t n, const double *eps,
                               const double *mu_eff, const ktc_cell_props *pp, double *a,
                               size_t *ibad)
{
    KTC_REQUIRE(n == 0 || (eps && mu_eff && pp && pp->d && pp->rho_s), KTC_EARG);
    for (size_t i = 0; i < n; ++i) {
        double v;
        int st = ktc_gas_source_coeff(p, eps[i], mu_eff[i], ktc_cell_rho(pp, i),
                                      ktc_cell_d(pp, i), &v);
        if (st)
            return ktc_array_fail(st, i, ibad);
        ktc_put(a ? a + i : NULL, v);
    }
    return KTC_OK;
}

int ktc_gas_source_simonin(double beta, double k, double t_L, double t12x, double *S)
{
    KTC_FINITE(beta);
    KTC_FINITE(k);
    KTC_FINITE(t_L);
    KTC_FINITE(t12x);
    KTC_REQUIRE(beta >= 0.0 && k >= 0.0 && t_L >= 0.0 && t12x > 0.0, KTC_EPARAM);
    const double eta = t_L / t12x;
    const double v = beta * 2.0 * k * eta / (1.0 + eta);
    KTC_RESULT(v);
    ktc_put(S, v);
    return KTC_OK;
}

void ktc_energy_options_default(ktc_energy_options *o)
{
    if (!o)
        return;
    *o = (ktc_energy_options){1, 1, 1, 1, 1, 1, 0};
}

/* a caller-given term: 0 when switched off (not read), else checked finite */
static int given_term(int on, double v, double *out)
{
    if (!on) {
        *out = 0.0;
        return KTC_OK;
    }
    KTC_FINITE(v);
    *out = v;
    return KTC_OK;
}

int ktc_energy_balance_cell(const ktc_energy_options *o, const ktc_particle *p,
                            const ktc_energy_state *s, ktc_energy_balance *b)
{
    KTC_REQUIRE(o && p && s && b, KTC_EARG);
    int st;
    if ((st = ktc_check_T(s->T)))
        return st;
    ktc_energy_balance r = {0};
    ktc_energy_terms *t = &r.terms, *dt = &r.dterms_dT;
    if ((st = given_term(o->shear_production, s->shear_work, &t->production)) ||
        (st = given_term(o->gas_source, s->source, &t->source)) ||
        (st = given_term(o->gas_source, s->dsource_dT, &dt->source)) ||
        (st = given_term(o->conduction, s->conduction, &t->conduction)) ||
        (st = given_term(o->pressure_work, s->pressure_work, &t->pressure_work)))
        return st;
    if (o->clip_production && t->production < 0.0) {
        t->production = 0.0;
        r.production_clipped = 1;
    }
    if (o->collisional_dissipation) {
        double I;
        if (s->gamma > 0.0) {
            /* the caller's ktc_collisional_dissipation at this state: I = -gamma T, as there */
            KTC_FINITE(s->gamma);
            r.gamma = s->gamma;
            I = -s->gamma * s->T;
        } else if ((st = ktc_collisional_dissipation(s->eps, s->T, s->g0, p->rho_s, p->d, p->e,
                                                     &r.gamma, &I))) {
            return st;
        }
        t->diss_coll = I;
        dt->diss_coll = -1.5 * r.gamma;
    }
    if (o->drag_dissipation) {
        if ((st = ktc_drag_dissipation(s->beta, s->T, &r.J1, &t->diss_drag)))
            return st;
        dt->diss_drag = -r.J1;
    }
    /* member order (ktc_energy_terms) */
    r.sum = t->production + t->source + t->conduction + t->pressure_work + t->diss_coll +
            t->diss_drag;
    r.dsum_dT = dt->production + dt->source + dt->conduction + dt->pressure_work + dt->diss_coll +
                dt->diss_drag;
    r.magnitude = fabs(t->production) + fabs(t->source) + fabs(t->conduction) +
                  fabs(t->pressure_work) + fabs(t->diss_coll) + fabs(t->diss_drag);
    KTC_RESULT(r.sum);
    KTC_RESULT(r.dsum_dT);
    KTC_RESULT(r.magnitude);
    *b = r;
    return KTC_OK;
}

static double at(const double *a, size_t i)
{
    return a ? a[i] : 0.0;
}

int ktc_energy_balance_array(const ktc_energy_options *o, const ktc_particle *p,
                             const ktc_cell_props *pp, size_t n, const ktc_energy_cells *in,
                             const ktc_energy_fields *out, size_t *nclipped, size_t *ibad)
{
    KTC_REQUIRE(o && p && in && out, KTC_EARG);
    KTC_REQUIRE(n == 0 || !o->collisional_dissipation || (pp && pp->d && pp->rho_s), KTC_EARG);
    KTC_REQUIRE(n == 0 || in->T, KTC_EARG);
    KTC_REQUIRE(n == 0 || !o->collisional_dissipation || (in->eps && in->g0), KTC_EARG);
    KTC_REQUIRE(n == 0 || !o->drag_dissipation || in->beta, KTC_EARG);
    size_t nc = 0;
    for (size_t i = 0; i < n; ++i) {
        const ktc_energy_state s = {at(in->eps, i),        at(in->T, i),
                                    at(in->g0, i),         at(in->beta, i),
                                    at(in->shear_work, i), at(in->source, i),
                                    at(in->dsource_dT, i), at(in->conduction, i),
                                    at(in->pressure_work, i), 0.0};
        ktc_particle q = *p;
        if (o->collisional_dissipation) {
            q.d = ktc_cell_d(pp, i);
            q.rho_s = ktc_cell_rho(pp, i);
        }
        ktc_energy_balance b;
        int st = ktc_energy_balance_cell(o, &q, &s, &b);
        if (st)
            return ktc_array_fail(st, i, ibad);
        nc += (size_t)b.production_clipped;
        ktc_put(out->production ? out->production + i : NULL, b.terms.production);
        ktc_put(out->source ? out->source + i : NULL, b.terms.source);
        ktc_put(out->conduction ? out->conduction + i : NULL, b.terms.conduction);
        ktc_put(out->pressure_work ? out->pressure_work + i : NULL, b.terms.pressure_work);
        ktc_put(out->diss_coll ? out->diss_coll + i : NULL, b.terms.diss_coll);
        ktc_put(out->diss_drag ? out->diss_drag + i : NULL, b.terms.diss_drag);
        ktc_put(out->sum ? out->sum + i : NULL, b.sum);
        ktc_put(out->gamma ? out->gamma + i : NULL, b.gamma);
        ktc_put(out->J1 ? out->J1 + i : NULL, b.J1);
    }
    if (nclipped)
        *nclipped = nc;
    return KTC_OK;
}

int ktc_simonin_covariance(double rho_g, double rho_s, double k, double t_L, double eps, double T, double t12x,
                           double slip2, double cos_theta, double *k12, double *t12t)
{
    int st;
    KTC_FINITE(rho_g);
    KTC_FINITE(k);
    KTC_FINITE(t_L);
    KTC_FINITE(t12x);
    KTC_REQUIRE(rho_g > 0.0 && rho_s > 0.0 && k >= 0.0 && t_L >= 0.0 && t12x > 0.0, KTC_EPARAM);
    if ((st = ktc_check_eps01(eps)) || (st = ktc_check_T(T)))
        return st;
    double tt = 0.0, v = 0.0;
    if (k > 0.0) {
        const double X21 = eps * rho_s / ((1.0 - eps) * rho_g);
        if ((st = ktc_simonin_t12t(t_L, slip2, k, cos_theta, &tt)) || (st = ktc_simonin_k12(k, T, tt / t12x, X21, &v)))
            return st;
    }
    ktc_put(k12, v);
    ktc_put(t12t, tt);
    return KTC_OK;
}

int ktc_simonin_kl_array(const ktc_kl_params *kp, double cos_theta, double R, size_t n, const double *rho_g,
                         const ktc_cell_props *pp, const double *y, const double *k, const double *eps,
                         const double *T, const double *beta, const double *slip2, double *k12, double *t12t,
                         size_t *ibad)
{
    KTC_REQUIRE(kp != NULL, KTC_EARG);
    KTC_REQUIRE(n == 0 || (rho_g && pp && pp->rho_s && y && k && eps && T && beta && slip2), KTC_EARG);
    for (size_t i = 0; i < n; ++i) {
        int st;
        const double rs = ktc_cell_rho(pp, i);
        double t12x, l, tL, v = 0.0, tt = 0.0;
        if (!(beta[i] > 0.0) || !(eps[i] > 0.0) || !(k[i] > 0.0)) {
            if (!(beta[i] >= 0.0) || !(eps[i] >= 0.0) || !(k[i] >= 0.0))
                return ktc_array_fail(KTC_EPARAM, i, ibad);
        } else if ((st = ktc_mixing_length_nikuradse(fmin(y[i], R), R, &l))) {
            return ktc_array_fail(st, i, ibad);
        } else if (l > 0.0 && ((st = ktc_kl_lagrangian_time(kp, l, k[i], &tL)) ||
                               (st = ktc_relaxation_time(rs, beta[i] / eps[i], &t12x)) ||
                               (st = ktc_simonin_covariance(rho_g[i], rs, k[i], tL, eps[i], T[i], t12x, slip2[i],
                                                            cos_theta, &v, &tt)))) {
            return ktc_array_fail(st, i, ibad);
        }
        ktc_put(k12 ? k12 + i : NULL, v);
        ktc_put(t12t ? t12t + i : NULL, tt);
    }
    return KTC_OK;
}

int ktc_simonin_covariance_algebraic(double C_mu, double rho_g, double rho_s, double l, double mu_t, double eps,
                                     double T, double t12x, double slip2, double cos_theta, double *k, double *k12,
                                     double *t12t)
{
    int st;
    KTC_FINITE(mu_t);
    KTC_FINITE(t12x);
    KTC_REQUIRE(rho_s > 0.0 && mu_t >= 0.0 && t12x > 0.0, KTC_EPARAM);
    if ((st = ktc_check_eps01(eps)) || (st = ktc_check_T(T)))
        return st;
    ktc_kl_params kp;
    ktc_kl_params_default(&kp);
    kp.C_mu = C_mu;
    double kk, tL = 0.0, tt = 0.0, v = 0.0;
    if ((st = ktc_kl_k_from_viscosity(&kp, rho_g, l, mu_t, &kk)))
        return st;
    if (kk > 0.0 && ((st = ktc_kl_lagrangian_time(&kp, l, kk, &tL)) ||
                     (st = ktc_simonin_covariance(rho_g, rho_s, kk, tL, eps, T, t12x, slip2, cos_theta, &v, &tt))))
        return st;
    ktc_put(k, kk);
    ktc_put(k12, v);
    ktc_put(t12t, tt);
    return KTC_OK;
}

int ktc_simonin_source_algebraic_array(double C_mu, double cos_theta, double R, size_t n, const double *rho_g,
                                       const ktc_cell_props *pp, const double *y, const double *mu_t,
                                       const double *eps, const double *T, const double *beta, const double *slip2,
                                       double *S, size_t *ibad)
{
    KTC_REQUIRE(n == 0 || (rho_g && pp && pp->rho_s && y && mu_t && eps && T && beta && slip2 && S), KTC_EARG);
    for (size_t i = 0; i < n; ++i) {
        int st;
        const double rs = ktc_cell_rho(pp, i);
        double t12x, l, k12 = 0.0;
        if (!(beta[i] > 0.0) || !(eps[i] > 0.0)) {
            if (!(beta[i] >= 0.0) || !(eps[i] >= 0.0))
                return ktc_array_fail(KTC_EPARAM, i, ibad);
            S[i] = 0.0;
            continue;
        }
        if ((st = ktc_mixing_length_nikuradse(fmin(y[i], R), R, &l)) ||
            (st = ktc_relaxation_time(rs, beta[i] / eps[i], &t12x)) ||
            (st = ktc_simonin_covariance_algebraic(C_mu, rho_g[i], rs, l, mu_t[i], eps[i], T[i], t12x, slip2[i],
                                                   cos_theta, NULL, &k12, NULL)))
            return ktc_array_fail(st, i, ibad);
        S[i] = beta[i] * k12;
    }
    return KTC_OK;
}
