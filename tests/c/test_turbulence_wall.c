/* Tests of ktc/turbulence.h and ktc/wall.h. */
#include "ktc_test.h"
#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

/* Reference for ktc_loglaw_utau's own Brent root finder: GSL's Brent fsolver
 * with the bracket and stopping test the library used before it dropped GSL's
 * (global) error handler. Returns the root or NAN. */
struct ref_ctx {
    double kappa, B, V, y, nu;
};
static double ref_residual(double ut, void *v)
{
    const struct ref_ctx *c = v;
    return c->V / ut - (log(c->y * ut / c->nu) / c->kappa + c->B);
}
static double ref_utau_gsl(double kappa, double B, double V, double y, double nu)
{
    struct ref_ctx c = {kappa, B, V, y, nu};
    gsl_function F = {ref_residual, &c};
    const double ut_lin = sqrt(V * nu / y);
    double lo = ut_lin, hi = 2.0 * ut_lin;
    int grow = 0;
    while (ref_residual(hi, &c) >= 0.0 && grow++ < 200)
        hi *= 2.0;
    gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
    int gst = gsl_root_fsolver_set(s, &F, lo, hi), it = 0;
    do {
        if (gst)
            break;
        gst = gsl_root_fsolver_iterate(s);
        lo = gsl_root_fsolver_x_lower(s);
        hi = gsl_root_fsolver_x_upper(s);
        if (gsl_root_test_interval(lo, hi, 0.0, 1e-14) == GSL_SUCCESS)
            break;
    } while (++it < 200);
    const double ut = gsl_root_fsolver_root(s);
    gsl_root_fsolver_free(s);
    return (gst || it >= 200) ? NAN : ut;
}

/* ktc_loglaw_utau against the GSL reference, bit for bit, on a log grid of
 * V (0.05 to 50 m/s), y (1e-6 to 1e-2 m) and nu (1e-6 to 1e-4 m2/s), log-law
 * branch only, and for two sets of log-law constants. */
static void check_utau_against_gsl(void)
{
    size_t n = 0, nbad = 0;
    double worst = 0.0;
    const double consts[2][2] = {{0.41, 5.2}, {0.4, 5.5}};
    for (int k = 0; k < 2; ++k) {
        ktc_loglaw_params lp = {consts[k][0], consts[k][1]};
        double ylam;
        ktc_loglaw_yplus_lam(&lp, &ylam);
        for (int iv = 0; iv <= 24; ++iv)
            for (int iy = 0; iy <= 16; ++iy)
                for (int in = 0; in <= 8; ++in) {
                    const double V = 0.05 * pow(10.0, iv / 8.0), y = 1e-6 * pow(10.0, iy / 4.0),
                                 nu = 1e-6 * pow(10.0, in / 4.0);
                    if (sqrt(V * nu / y) * y / nu <= ylam)
                        continue; /* linear branch: no root finding */
                    double ut;
                    const int st = ktc_loglaw_utau(&lp, V, y, nu, &ut, NULL, NULL);
                    const double want = ref_utau_gsl(lp.kappa, lp.B, V, y, nu);
                    ++n;
                    if (st != KTC_OK || memcmp(&ut, &want, sizeof ut) != 0) {
                        ++nbad;
                        const double rel = fabs(ut - want) / fabs(want);
                        if (!(rel <= worst))
                            worst = rel;
                    }
                }
    }
    char detail[160];
    snprintf(detail, sizeof detail, "%zu points, %zu differ, worst relative difference %.1e", n, nbad, worst);
    ktc_test_result(n > 1000 && nbad == 0, "loglaw_utau_bitwise_gsl_brent", detail);
}

static double psi_of(double e, void *v)
{
    (void)v;
    double p;
    ktc_psi(e, &p, NULL);
    return p;
}

static double ut_of(double V, void *v)
{
    const double *a = v;
    ktc_loglaw_params lp;
    ktc_loglaw_params_default(&lp);
    double u;
    ktc_loglaw_utau(&lp, V, a[0], a[1], &u, NULL, NULL);
    return u;
}

int main(void)
{
    ktc_test_suite = "turbulence_wall";
    double x, dx;
    ktc_psi(0.001, &x, NULL);
    check_rel("psi_a", x, 0.81, 1e-14);
    ktc_psi(0.1, &x, &dx);
    check_rel("psi_b", x, 0.28712570228063259369, 1e-14);
    check_fd("psi_derivative_fd", psi_of, NULL, 0.1, dx, 1e-7);
    ktc_psi(0.0, &x, NULL);
    check_true("psi_single_phase", x == 1.0);
    check_status("psi_derivative_at_0", ktc_psi(0.0, &x, &dx), KTC_ESINGULAR);
    check_status("psi_err", ktc_psi(1.1, &x, NULL), KTC_EEPS);

    ktc_mixing_length_nikuradse(0.1 * 0.027, 0.027, &x);
    check_rel("nikuradse_a", x, 0.000967518, 1e-12);
    ktc_mixing_length_nikuradse(0.027, 0.027, &x);
    check_rel("nikuradse_axis", x, 0.14 * 0.027, 1e-14);
    ktc_mixing_length_nikuradse(0.0, 0.027, &x);
    check_true("nikuradse_wall_zero", fabs(x) < 1e-18);
    /* near the wall l ~ kappa y with kappa = 0.4 */
    ktc_mixing_length_nikuradse(1e-6, 1.0, &x);
    check_rel("nikuradse_near_wall_slope", x / 1e-6, 0.4, 1e-5);
    check_status("nikuradse_err", ktc_mixing_length_nikuradse(0.03, 0.027, &x), KTC_EPARAM);
    ktc_van_driest(26.0, 26.0, &x);
    check_rel("van_driest", x, 1 - exp(-1.0), 1e-15);
    check_status("van_driest_err", ktc_van_driest(-1, 26, &x), KTC_EPARAM);
    ktc_mixing_length_viscosity(1.2, 0.002, -300.0, &x);
    check_rel("mixing_length_mut", x, 1.2 * 4e-6 * 300, 1e-15);

    /* Reichardt: axis value kappa u_tau R / 6, log-law slope at the wall */
    ktc_eddy_viscosity_reichardt(1.2, 0.41, 0.5, 0.027, 0.027, &x);
    check_rel("reichardt_axis", x, 1.2 * 0.41 * 0.5 * 0.027 / 6.0, 1e-14);
    ktc_eddy_viscosity_reichardt(1.2, 0.41, 0.5, 0.027, 1e-7, &x);
    check_rel("reichardt_near_wall_loglaw", x, 1.2 * 0.41 * 0.5 * 1e-7, 1e-5);
    ktc_eddy_viscosity_reichardt(1.2, 0.41, 0.5, 0.027, 0.0, &x);
    check_true("reichardt_wall_zero", x == 0.0);
    check_status("reichardt_err_y", ktc_eddy_viscosity_reichardt(1.2, 0.41, 0.5, 0.027, 0.03, &x), KTC_EPARAM);
    check_status("reichardt_err_rho", ktc_eddy_viscosity_reichardt(0, 0.41, 0.5, 0.027, 0.01, &x), KTC_EDENS);
    ktc_loglaw_params lp;
    ktc_loglaw_params_default(&lp);
    double ylam;
    ktc_loglaw_yplus_lam(&lp, &ylam);
    check_rel("loglaw_yplus_lam_fixed_point", ylam, log(ylam) / 0.41 + 5.2, 1e-13);
    double ut, yp, dut;
    check_status("loglaw_status", ktc_loglaw_utau(&lp, 10.0, 1e-3, 1.5e-5, &ut, &yp, &dut), KTC_OK);
    check_rel("loglaw_utau", ut, 0.68815461927262208668, 1e-12);
    double a[2] = {1e-3, 1.5e-5};
    check_fd("loglaw_dutau_dV_fd", ut_of, a, 10.0, dut, 1e-6);
    ktc_loglaw_utau(&lp, 0.05, 1e-4, 1.5e-5, &ut, &yp, &dut);
    check_rel("loglaw_linear_branch", ut, sqrt(0.05 * 1.5e-5 / 1e-4), 1e-14);
    check_fd("loglaw_linear_dutau_fd", ut_of, (double[]){1e-4, 1.5e-5}, 0.05, dut, 1e-6);
    check_status("loglaw_err_y", ktc_loglaw_utau(&lp, 1, 0, 1e-5, &ut, NULL, NULL), KTC_EDENS);
    check_status("loglaw_err_V", ktc_loglaw_utau(&lp, -1, 1e-3, 1e-5, &ut, NULL, NULL), KTC_EPARAM);
    ktc_loglaw_params bl = lp;
    bl.kappa = 0;
    check_status("loglaw_err_kappa", ktc_loglaw_utau(&bl, 1, 1e-3, 1e-5, &ut, NULL, NULL), KTC_EPARAM);
    check_utau_against_gsl();

    ktc_jj_params jp;
    ktc_jj_params_default(&jp);
    ktc_radial_params rp;
    ktc_radial_params_default(&rp);
    double g, cs, qg, qd;
    ktc_radial_g0(&rp, 0.1, &g, NULL);
    check_status("jj_status", ktc_jj_wall(&jp, 0.1, g, 2540, 0.05, 2.0, &cs, &qg, &qd), KTC_OK);
    check_rel("jj_cs", cs, 31.435124770825140497, 1e-13);
    check_rel("jj_qgen", qg, 125.74049908330056199, 1e-13);
    check_rel("jj_qdiss", qd, 1.4931684266141941736, 1e-13);
    jp.e_w = 1.0;
    ktc_jj_wall(&jp, 0.1, g, 2540, 0.05, 2.0, NULL, NULL, &qd);
    check_true("jj_elastic_wall_no_dissipation", qd == 0.0);
    jp.phi = 0.0;
    ktc_jj_wall(&jp, 0.1, g, 2540, 0.05, 2.0, &cs, NULL, NULL);
    check_true("jj_specular_wall_no_shear", cs == 0.0);
    jp.phi = 1.5;
    check_status("jj_err_phi", ktc_jj_wall(&jp, 0.1, g, 2540, 0.05, 2.0, &cs, NULL, NULL), KTC_EPARAM);
    ktc_jj_params_default(&jp);
    check_status("jj_err_eps", ktc_jj_wall(&jp, 0.645, g, 2540, 0.05, 2.0, &cs, NULL, NULL), KTC_EEPS);
    check_status("jj_err_T", ktc_jj_wall(&jp, 0.1, g, 2540, -0.05, 2.0, &cs, NULL, NULL), KTC_ETEMP);
    check_status("jj_err_null", ktc_jj_wall(NULL, 0.1, g, 2540, 0.05, 2.0, &cs, NULL, NULL), KTC_EARG);
    return ktc_test_done();
}
