/* Gas turbulence closures: see ktc/turbulence.h. */
#include <float.h>
#include "ktc/turbulence.h"
#include "internal.h"

int ktc_psi(double eps, double *psi, double *dpsi)
{
    KTC_FINITE(eps);
    KTC_REQUIRE(eps >= 0.0 && eps <= 1.0, KTC_EEPS);
    const double c = cbrt(eps);
    ktc_put(psi, (1.0 - c) * (1.0 - c));
    if (dpsi) {
        KTC_REQUIRE(eps > 0.0, KTC_ESINGULAR);
        *dpsi = -2.0 * (1.0 - c) / (3.0 * c * c);
    }
    return KTC_OK;
}

int ktc_psi_array(size_t n, const double *eps, double *psi, size_t *ibad)
{
    KTC_REQUIRE(n == 0 || eps, KTC_EARG);
    for (size_t i = 0; i < n; ++i) {
        int st = ktc_psi(eps[i], psi ? psi + i : NULL, NULL);
        if (st)
            return ktc_array_fail(st, i, ibad);
    }
    return KTC_OK;
}

int ktc_mixing_length_nikuradse(double y, double R, double *l)
{
    KTC_FINITE(y);
    KTC_FINITE(R);
    KTC_REQUIRE(R > 0.0, KTC_EPARAM);
    KTC_REQUIRE(y >= 0.0 && y <= R, KTC_EPARAM);
    const double s = 1.0 - y / R, s2 = s * s;
    ktc_put(l, R * (0.14 - 0.08 * s2 - 0.06 * s2 * s2));
    return KTC_OK;
}

int ktc_van_driest(double yplus, double A_plus, double *f)
{
    KTC_FINITE(yplus);
    KTC_FINITE(A_plus);
    KTC_REQUIRE(yplus >= 0.0 && A_plus > 0.0, KTC_EPARAM);
    ktc_put(f, -expm1(-yplus / A_plus));
    return KTC_OK;
}

int ktc_mixing_length_viscosity(double rho, double l, double dVdy, double *mu_t)
{
    int st;
    if ((st = ktc_check_pos(rho)))
        return st;
    KTC_FINITE(l);
    KTC_FINITE(dVdy);
    KTC_REQUIRE(l >= 0.0, KTC_EPARAM);
    const double v = rho * l * l * fabs(dVdy);
    KTC_RESULT(v);
    ktc_put(mu_t, v);
    return KTC_OK;
}

void ktc_loglaw_params_default(ktc_loglaw_params *p)
{
    if (!p)
        return;
    p->kappa = 0.41;
    p->B = 5.2;
}

static int loglaw_check(const ktc_loglaw_params *p)
{
    KTC_REQUIRE(p != NULL, KTC_EARG);
    KTC_FINITE(p->kappa);
    KTC_FINITE(p->B);
    KTC_REQUIRE(p->kappa > 0.0 && p->kappa < 1.0, KTC_EPARAM);
    return KTC_OK;
}

/* y+ = (1/kappa) ln y+ + B: fixed-point iteration converges (contraction for y+ > 1/kappa). */
int ktc_loglaw_yplus_lam(const ktc_loglaw_params *p, double *yplus_lam)
{
    int st = loglaw_check(p);
    if (st)
        return st;
    double y = 11.0;
    for (int k = 0; k < 200; ++k) {
        const double yn = log(y) / p->kappa + p->B;
        if (fabs(yn - y) < 1e-14 * y) {
            y = yn;
            break;
        }
        y = yn;
    }
    KTC_REQUIRE(isfinite(y) && y > 1.0, KTC_ENOCONV);
    ktc_put(yplus_lam, y);
    return KTC_OK;
}

struct loglaw_ctx {
    const ktc_loglaw_params *p;
    double V, y, nu;
};

static double loglaw_residual(double ut, const struct loglaw_ctx *c)
{
    return c->V / ut - (log(c->y * ut / c->nu) / c->p->kappa + c->p->B);
}

/* Root of the log-law residual in the bracket [lo, hi] by Brent's method
 * (R. P. Brent, Algorithms for Minimization without Derivatives, 1973, ch. 4:
 * bisection safeguarding inverse quadratic or secant interpolation), with the
 * step rules of GSL's gsl_root_fsolver_brent, which this replaced, so the
 * iterates are the same. Stops when the bracket [b, c] satisfies
 * |c - b| < rtol min(|b|, |c|) (GSL's gsl_root_test_interval with epsabs = 0).
 * Requires f(lo) > 0 > f(hi) (checked by the caller). Returns KTC_OK with the
 * best estimate b in *root, or KTC_ENOCONV after maxit iterations or on a
 * non-finite residual. No global state (no GSL error handler). */
static int loglaw_brent(const struct loglaw_ctx *ctx, double lo, double hi, double rtol, int maxit,
                        double *root)
{
    double a = lo, b = hi, c = hi;
    double fa = loglaw_residual(lo, ctx), fb = loglaw_residual(hi, ctx), fc = fb;
    double d = hi - lo, e = hi - lo;
    if (!isfinite(fa) || !isfinite(fb))
        return KTC_ENOCONV;
    for (int it = 0; it < maxit; ++it) {
        int ac_equal = 0;
        if ((fb < 0 && fc < 0) || (fb > 0 && fc > 0)) {
            ac_equal = 1;
            c = a;
            fc = fa;
            d = b - a;
            e = b - a;
        }
        if (fabs(fc) < fabs(fb)) {
            ac_equal = 1;
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        const double tol = 0.5 * DBL_EPSILON * fabs(b), m = 0.5 * (c - b);
        if (fb == 0 || fabs(m) <= tol) {
            *root = b;
            return KTC_OK;
        }
        if (fabs(e) < tol || fabs(fa) <= fabs(fb)) {
            d = m; /* bisection */
            e = m;
        } else {
            const double s = fb / fa;
            double p, q;
            if (ac_equal) { /* secant */
                p = 2 * m * s;
                q = 1 - s;
            } else { /* inverse quadratic interpolation */
                const double qa = fa / fc, r = fb / fc;
                p = s * (2 * m * qa * (qa - r) - (b - a) * (r - 1));
                q = (qa - 1) * (r - 1) * (s - 1);
            }
            if (p > 0)
                q = -q;
            else
                p = -p;
            const double lim1 = 3 * m * q - fabs(tol * q), lim2 = fabs(e * q);
            if (2 * p < (lim1 < lim2 ? lim1 : lim2)) {
                e = d;
                d = p / q;
            } else {
                d = m; /* interpolation rejected: bisection */
                e = m;
            }
        }
        a = b;
        fa = fb;
        if (fabs(d) > tol)
            b += d;
        else
            b += (m > 0 ? +tol : -tol);
        fb = loglaw_residual(b, ctx);
        if (!isfinite(fb))
            return KTC_ENOCONV;
        /* the bracket after this step: b and c, or b and a on a sign change */
        const double cn = ((fb < 0 && fc < 0) || (fb > 0 && fc > 0)) ? a : c;
        const double xl = b < cn ? b : cn, xu = b < cn ? cn : b;
        const double min_abs = (xl > 0 && xu > 0) || (xl < 0 && xu < 0) ? fmin(fabs(xl), fabs(xu)) : 0.0;
        if (fabs(xu - xl) < rtol * min_abs) {
            *root = b;
            return KTC_OK;
        }
    }
    return KTC_ENOCONV;
}

int ktc_loglaw_utau(const ktc_loglaw_params *p, double V, double y, double nu, double *utau,
                    double *yplus, double *dutau_dV)
{
    int st = loglaw_check(p);
    double ylam;
    if (st || (st = ktc_loglaw_yplus_lam(p, &ylam)))
        return st;
    KTC_FINITE(V);
    KTC_REQUIRE(V >= 0.0, KTC_EPARAM);
    if ((st = ktc_check_pos(y)) || (st = ktc_check_pos(nu)))
        return st;
    double ut, dut;
    /* linear law: V = ut^2 y / nu */
    const double ut_lin = sqrt(V * nu / y);
    if (V == 0.0) {
        ut = 0.0;
        dut = 0.0; /* derivative of sqrt at 0 is unbounded; report 0 (documented) */
    } else if (ut_lin * y / nu <= ylam) {
        ut = ut_lin;
        dut = 0.5 * ut / V;
    } else {
        const struct loglaw_ctx ctx = {p, V, y, nu};
        /* The residual decreases with ut. At the laminar estimate ut_lin it is
         * > 0 (u+ of the log law is below y+ there); grow hi until it is < 0. */
        double lo = ut_lin, hi = 2.0 * ut_lin;
        int grow = 0;
        while (loglaw_residual(hi, &ctx) >= 0.0 && grow++ < 200)
            hi *= 2.0;
        if (!(loglaw_residual(lo, &ctx) > 0.0 && loglaw_residual(hi, &ctx) < 0.0))
            return KTC_ENOCONV;
        if ((st = loglaw_brent(&ctx, lo, hi, 1e-14, 200, &ut)))
            return st;
        /* implicit derivative of V/ut - ln(y ut/nu)/kappa - B = 0 */
        dut = (1.0 / ut) / (V / (ut * ut) + 1.0 / (p->kappa * ut));
    }
    KTC_RESULT(ut);
    KTC_RESULT(ut * y / nu);
    KTC_RESULT(dut);
    ktc_put(utau, ut);
    ktc_put(yplus, ut * y / nu);
    ktc_put(dutau_dV, dut);
    return KTC_OK;
}

/* ---- Spalding's continuous law of the wall -------------------------------- */

void ktc_spalding_params_default(ktc_spalding_params *p)
{
    if (!p)
        return;
    p->kappa = 0.41;
    p->E = 9.8;
}

static int spalding_check(const ktc_spalding_params *p)
{
    KTC_REQUIRE(p != NULL, KTC_EARG);
    KTC_FINITE(p->kappa);
    KTC_FINITE(p->E);
    KTC_REQUIRE(p->kappa > 0.0 && p->kappa < 1.0 && p->E > 1.0, KTC_EPARAM);
    return KTC_OK;
}

/* e^k - 1 - k - k^2/2 - k^3/6 (>= 0) and its derivative e^k - 1 - k - k^2/2;
 * the Taylor series below k = 2 (no cancellation) */
static void spalding_tail(double k, double *f, double *df)
{
    if (k < 2.0) {
        double t = k * k * k / 6.0, sf = 0.0, sd = t; /* t = k^n/n!, n = 3 */
        for (int n = 4; n < 60; ++n) {
            t *= k / n;
            sf += t;
            sd += t;
            if (t < 1e-17 * sd)
                break;
        }
        *f = sf;
        *df = sd;
    } else {
        const double e = exp(k);
        *f = e - 1.0 - k - 0.5 * k * k - k * k * k / 6.0;
        *df = e - 1.0 - k - 0.5 * k * k;
    }
}

/* y+(u+) and dy+/du+ with OpenFOAM's cap k <= 50 */
static void spalding_eval(const ktc_spalding_params *p, double up, double *yp, double *dyp)
{
    const double k = p->kappa * up;
    double f, df;
    if (k < 50.0) {
        spalding_tail(k, &f, &df);
        df *= p->kappa;
    } else {
        spalding_tail(50.0, &f, &df);
        df = 0.0;
    }
    *yp = up + f / p->E;
    *dyp = 1.0 + df / p->E;
}

int ktc_spalding_yplus(const ktc_spalding_params *p, double uplus, double *yplus, double *dyplus_duplus)
{
    int st = spalding_check(p);
    if (st)
        return st;
    KTC_FINITE(uplus);
    KTC_REQUIRE(uplus >= 0.0, KTC_EPARAM);
    double yp, dyp;
    spalding_eval(p, uplus, &yp, &dyp);
    KTC_RESULT(yp);
    ktc_put(yplus, yp);
    ktc_put(dyplus_duplus, dyp);
    return KTC_OK;
}

int ktc_spalding_utau(const ktc_spalding_params *p, double V, double y, double nu, double *utau,
                      double *yplus, double *dutau_dV)
{
    int st = spalding_check(p);
    if (st)
        return st;
    KTC_FINITE(V);
    KTC_REQUIRE(V >= 0.0, KTC_EPARAM);
    if ((st = ktc_check_pos(y)) || (st = ktc_check_pos(nu)))
        return st;
    if (V == 0.0) {
        ktc_put(utau, 0.0);
        ktc_put(yplus, 0.0);
        ktc_put(dutau_dV, 0.0);
        return KTC_OK;
    }
    /* h(u+) = u+ y+(u+) - Re, Re = V y / nu: increasing, h(0) < 0 <= h(sqrt(Re)) (y+ >= u+) */
    const double Re = V * y / nu;
    KTC_RESULT(Re);
    double lo = 0.0, hi = sqrt(Re), up = hi, yp = 0.0, dyp = 1.0;
    int it = 0, done = 0;
    for (; it < 200 && !done; ++it) {
        spalding_eval(p, up, &yp, &dyp);
        const double h = up * yp - Re, dh = yp + up * dyp;
        if (h == 0.0)
            break;
        if (h > 0.0)
            hi = up;
        else
            lo = up;
        double un = up - h / dh;
        if (!(un > lo && un < hi))
            un = 0.5 * (lo + hi); /* Newton left the bracket: bisect */
        done = fabs(un - up) <= 1e-15 * un || hi - lo <= 1e-15 * hi;
        up = un;
    }
    if (!done && it >= 200)
        return KTC_ENOCONV;
    spalding_eval(p, up, &yp, &dyp);
    const double ut = V / up;
    /* u_tau = V/u+(Re): du_tau/dV = y+'/(y+ + u+ y+') at the root */
    const double dut = dyp / (yp + up * dyp);
    KTC_RESULT(ut);
    KTC_RESULT(dut);
    ktc_put(utau, ut);
    ktc_put(yplus, ut * y / nu);
    ktc_put(dutau_dV, dut);
    return KTC_OK;
}

/* ---- Zero-equation eddy viscosities: per cell, Reichardt, the floor ------- */

/* a wall distance of a per-cell form: finite, >= 0, clipped to the radius R */
static int wall_distance(double y, double R, double *yc)
{
    KTC_FINITE(y);
    KTC_REQUIRE(y >= 0.0, KTC_EPARAM);
    *yc = y < R ? y : R;
    return KTC_OK;
}

int ktc_mixing_length_psi_array(size_t n, const double *y, double R, const double *rho,
                                const double *strain, const double *eps_s, double *mu_t,
                                double *l_out, double *psi_out, size_t *ibad)
{
    KTC_REQUIRE(n == 0 || (y && rho && strain), KTC_EARG);
    for (size_t i = 0; i < n; ++i) {
        double yc;
        const int sy = wall_distance(y[i], R, &yc);
        if (sy)
            return ktc_array_fail(sy, i, ibad);
        double l, psi = 1.0, m;
        int st = ktc_mixing_length_nikuradse(yc, R, &l);
        if (!st && eps_s)
            st = ktc_psi(eps_s[i], &psi, NULL);
        if (!st)
            st = ktc_mixing_length_viscosity(rho[i], l, strain[i], &m);
        if (st)
            return ktc_array_fail(st, i, ibad);
        ktc_put(mu_t ? mu_t + i : NULL, psi * m);
        ktc_put(l_out ? l_out + i : NULL, l);
        ktc_put(psi_out ? psi_out + i : NULL, psi);
    }
    return KTC_OK;
}

int ktc_eddy_viscosity_reichardt(double rho, double kappa, double u_tau, double R, double y,
                                 double *mu_t)
{
    int st;
    if ((st = ktc_check_pos(rho)))
        return st;
    KTC_FINITE(kappa);
    KTC_FINITE(u_tau);
    KTC_FINITE(R);
    KTC_FINITE(y);
    KTC_REQUIRE(kappa > 0.0 && kappa < 1.0 && u_tau >= 0.0 && R > 0.0, KTC_EPARAM);
    KTC_REQUIRE(y >= 0.0 && y <= R, KTC_EPARAM);
    const double xi = 1.0 - y / R, x2 = xi * xi;
    const double v = rho * kappa * u_tau * R * (1.0 - x2) * (1.0 + 2.0 * x2) / 6.0;
    KTC_RESULT(v);
    ktc_put(mu_t, v);
    return KTC_OK;
}

/* the per-cell composition of both array forms; A_plus <= 0: no damping */
static int gas_eddy_viscosity(ktc_eddy_model model, size_t n, const double *y, double R, double kappa,
                              double A_plus, const double *rho, const double *nu, const double *strain,
                              const double *u_tau, const double *eps_s, double *mu_t, size_t *ibad)
{
    KTC_REQUIRE(model == KTC_EDDY_MIXING_LENGTH || model == KTC_EDDY_MIXING_LENGTH_FLOOR ||
                    model == KTC_EDDY_REICHARDT,
                KTC_EARG);
    KTC_REQUIRE(n == 0 || (y && rho && strain && mu_t), KTC_EARG);
    KTC_REQUIRE(n == 0 || model == KTC_EDDY_MIXING_LENGTH || u_tau, KTC_EARG);
    KTC_FINITE(R);
    KTC_FINITE(kappa);
    KTC_REQUIRE(R > 0.0 && kappa > 0.0 && kappa < 1.0, KTC_EPARAM);
    for (size_t i = 0; i < n; ++i) {
        double yc;
        const int sy = wall_distance(y[i], R, &yc);
        if (sy)
            return ktc_array_fail(sy, i, ibad);
        double m = 0.0, psi = 1.0;
        /* (the array forms' domain: u_tau >= 0, where the point form takes its magnitude) */
        int st = model != KTC_EDDY_MIXING_LENGTH && u_tau[i] < 0.0 ? KTC_EPARAM : 0;
        if (!st)
            st = ktc_gas_eddy_viscosity_point(model, yc, R, kappa, A_plus, rho[i], A_plus > 0.0 ? nu[i] : 1.0,
                                              strain[i], model == KTC_EDDY_MIXING_LENGTH && A_plus <= 0.0 ? 0.0
                                                                                                          : u_tau[i],
                                              &m);
        if (!st && eps_s)
            st = ktc_psi(eps_s[i], &psi, NULL);
        if (st)
            return ktc_array_fail(st, i, ibad);
        mu_t[i] = psi * m;
    }
    return KTC_OK;
}

int ktc_gas_eddy_viscosity_point(ktc_eddy_model model, double y, double R, double kappa, double A_plus, double rho,
                                 double nu, double strain, double u_tau, double *mu_t)
{
    KTC_REQUIRE(model == KTC_EDDY_MIXING_LENGTH || model == KTC_EDDY_MIXING_LENGTH_FLOOR ||
                    model == KTC_EDDY_REICHARDT,
                KTC_EMODEL);
    KTC_FINITE(u_tau);
    double m = 0.0, f = 1.0;
    int st = 0;
    if (A_plus > 0.0) {
        st = ktc_check_pos(nu);
        if (!st)
            st = ktc_van_driest(y * fabs(u_tau) / nu, A_plus, &f);
    }
    if (!st && model != KTC_EDDY_REICHARDT) {
        double l;
        st = ktc_mixing_length_nikuradse(y, R, &l);
        if (!st)
            st = ktc_mixing_length_viscosity(rho, l * f, strain, &m);
    }
    if (!st && model != KTC_EDDY_MIXING_LENGTH) {
        double mR;
        st = ktc_eddy_viscosity_reichardt(rho, kappa, fabs(u_tau), R, y, &mR);
        /* (mu_R f^2 as (mu_R f) f in the floor and mu_R (f f) alone: the
         * operations of the composition as first written, kept for bit parity) */
        if (!st && A_plus > 0.0)
            mR = model == KTC_EDDY_REICHARDT ? mR * (f * f) : mR * f * f;
        if (!st)
            st = model == KTC_EDDY_REICHARDT ? (m = mR, 0) : ktc_eddy_viscosity_floor(m, mR, &m);
    }
    if (st)
        return st;
    ktc_put(mu_t, m);
    return KTC_OK;
}

int ktc_gas_eddy_viscosity_array(ktc_eddy_model model, size_t n, const double *y, double R,
                                 double kappa, const double *rho, const double *strain,
                                 const double *u_tau, const double *eps_s, double *mu_t,
                                 size_t *ibad)
{
    return gas_eddy_viscosity(model, n, y, R, kappa, 0.0, rho, NULL, strain, u_tau, eps_s, mu_t, ibad);
}

int ktc_gas_eddy_viscosity_vd_array(ktc_eddy_model model, size_t n, const double *y, double R,
                                    double kappa, double A_plus, const double *rho, const double *nu,
                                    const double *strain, const double *u_tau, const double *eps_s,
                                    double *mu_t, size_t *ibad)
{
    KTC_FINITE(A_plus);
    KTC_REQUIRE(A_plus > 0.0, KTC_EPARAM);
    KTC_REQUIRE(n == 0 || (nu && u_tau), KTC_EARG);
    return gas_eddy_viscosity(model, n, y, R, kappa, A_plus, rho, nu, strain, u_tau, eps_s, mu_t, ibad);
}

int ktc_eddy_viscosity_floor(double mu_ml, double mu_R, double *mu_t)
{
    KTC_FINITE(mu_ml);
    KTC_FINITE(mu_R);
    KTC_REQUIRE(mu_ml >= 0.0 && mu_R >= 0.0, KTC_EPARAM);
    /* smooth maximum: exact away from the crossing, 5 % above max there
     * (a kink would stall Newton's method where the two cross) */
    const double dm = mu_ml - mu_R, w = 0.05 * (mu_ml + mu_R);
    const double v = 0.5 * (mu_ml + mu_R + sqrt(dm * dm + w * w));
    KTC_RESULT(v);
    ktc_put(mu_t, v);
    return KTC_OK;
}
