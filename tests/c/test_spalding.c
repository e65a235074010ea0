/* Tests of Spalding's continuous law of the wall (ktc/turbulence.h):
 * ktc_spalding_yplus, ktc_spalding_utau. */
#include "ktc_test.h"

static double utau_of_V(double V, void *ctx)
{
    const double *a = ctx;
    ktc_spalding_params p = {0.41, 9.8};
    double ut = NAN;
    ktc_spalding_utau(&p, V, a[0], a[1], &ut, NULL, NULL);
    return ut;
}

int main(void)
{
    ktc_test_suite = "spalding";
    ktc_spalding_params p, d;
    ktc_spalding_params_default(&d);
    check_true("default_kappa_E_as_openfoam_v1912", d.kappa == 0.41 && d.E == 9.8);
    p = d;

    /* u_tau against the root of y+ = u+ + (e^k - 1 - k - k^2/2 - k^3/6)/E found
     * by 300 bisections at 40 digits (mpmath; kappa 0.41, E 9.8) */
    const double ref[][4] = {
        {1.0, 1e-5, 1.5e-5, 1.2247877520281653855},    /* y+ 0.82: viscous sublayer */
        {3.0, 2e-4, 1.5e-5, 0.48641662896666961679},   /* y+ 6.5: buffer layer */
        {8.5, 5.6e-4, 1.5e-5, 0.68011499945898915465}, /* y+ 25 */
        {10.0, 1e-3, 1.5e-5, 0.69319947587210298799},  /* y+ 46: log layer */
        {0.01, 1e-6, 1e-5, 0.31622776661911349308},    /* y+ 0.03 */
        {50.0, 1e-2, 1e-6, 1.7045611541136819644},     /* y+ 17000 */
    };
    for (size_t i = 0; i < sizeof ref / sizeof ref[0]; ++i) {
        double ut = NAN, yp = NAN, dut = NAN;
        char name[64];
        snprintf(name, sizeof name, "utau_mpmath_%zu", i);
        check_status(name, ktc_spalding_utau(&p, ref[i][0], ref[i][1], ref[i][2], &ut, &yp, &dut), KTC_OK);
        check_rel(name, ut, ref[i][3], 1e-13);
        snprintf(name, sizeof name, "yplus_%zu", i);
        check_rel(name, yp, ut * ref[i][1] / ref[i][2], 1e-15);
        /* du_tau/dV against a central difference */
        double a[2] = {ref[i][1], ref[i][2]};
        snprintf(name, sizeof name, "dutau_dV_fd_%zu", i);
        check_fd(name, utau_of_V, a, ref[i][0], dut, 1e-6);
    }

    /* limits: viscous sublayer u+ = y+, log layer u+ = ln(E y+)/kappa */
    {
        const double y = 1e-6, nu = 1.5e-5, V = 0.01; /* u+ = y+ = 0.032 */
        double ut;
        ktc_spalding_utau(&p, V, y, nu, &ut, NULL, NULL);
        check_rel("viscous_limit_utau_sqrt_V_nu_over_y", ut, sqrt(V * nu / y), 1e-8);
    }
    {
        const double yplus = 1e6, up_log = log(p.E * yplus) / p.kappa;
        double yp;
        ktc_spalding_yplus(&p, up_log, &yp, NULL);
        /* y+ of the log law's u+ differs by the polynomial terms only: 1e-4 relative */
        check_rel("log_limit_yplus", yp, yplus, 1e-3);
        /* the inverse: u_tau of V = u+_log u_tau at y = y+ nu / u_tau, u_tau 1 m/s */
        const double nu = 1.5e-5, y = yplus * nu;
        double ut;
        ktc_spalding_utau(&p, up_log, y, nu, &ut, NULL, NULL);
        check_rel("log_limit_utau", ut, 1.0, 2e-4);
        check_true("log_limit_not_exact", fabs(ut - 1.0) > 1e-7);
    }
    /* the buffer layer: Spalding's u+ lies below both the linear and the log law */
    {
        double yp;
        ktc_spalding_yplus(&p, 10.0, &yp, NULL);
        check_true("buffer_below_linear", yp > 10.0);
        check_true("buffer_below_log", 10.0 < log(p.E * yp) / p.kappa);
    }
    /* y+(u+) against the plain formula where no cancellation matters, and the
     * series branch (k < 2) against long double */
    {
        const double ups[] = {0.1, 1.0, 4.0, 4.8, 5.0, 20.0, 60.0};
        for (size_t i = 0; i < sizeof ups / sizeof ups[0]; ++i) {
            const long double k = 0.41L * ups[i];
            const long double want = ups[i] + (expl(k) - 1 - k - k * k / 2 - k * k * k / 6) / 9.8L;
            double yp, dyp;
            char name[64];
            snprintf(name, sizeof name, "yplus_formula_%zu", i);
            ktc_spalding_yplus(&p, ups[i], &yp, &dyp);
            check_rel(name, yp, (double)want, ups[i] < 1 ? 1e-9 : 1e-14);
            snprintf(name, sizeof name, "dyplus_formula_%zu", i);
            check_rel(name, dyp, (double)(1 + 0.41L * (expl(k) - 1 - k - k * k / 2) / 9.8L), ups[i] < 1 ? 1e-9 : 1e-14);
        }
    }
    /* OpenFOAM's cap k <= 50: beyond u+ = 50/kappa the exponential is frozen
     * (y+ about 5e20 there, so only the slope is visible) */
    {
        double y0, y1, dy0, dy;
        ktc_spalding_yplus(&p, 121.0, &y0, &dy0);
        ktc_spalding_yplus(&p, 130.0, &y1, &dy);
        check_true("cap_slope_one", dy == 1.0 && dy0 > 1e18);
        check_rel("cap_value", y1, 130.0 + (exp(50.0) - 1 - 50 - 1250 - 125000.0 / 6) / 9.8, 1e-12);
        check_true("cap_monotone", y1 >= y0);
    }
    /* edge cases and errors */
    double ut = 1, yp = 1, dut = 1;
    check_status("V0", ktc_spalding_utau(&p, 0.0, 1e-3, 1e-5, &ut, &yp, &dut), KTC_OK);
    check_true("V0_zero", ut == 0.0 && yp == 0.0 && dut == 0.0);
    check_status("err_V", ktc_spalding_utau(&p, -1, 1e-3, 1e-5, &ut, NULL, NULL), KTC_EPARAM);
    check_status("err_V_nan", ktc_spalding_utau(&p, NAN, 1e-3, 1e-5, &ut, NULL, NULL), KTC_ENAN);
    check_status("err_y", ktc_spalding_utau(&p, 1, 0.0, 1e-5, &ut, NULL, NULL), KTC_EDENS);
    check_status("err_null", ktc_spalding_utau(NULL, 1, 1e-3, 1e-5, &ut, NULL, NULL), KTC_EARG);
    ktc_spalding_params b = p;
    b.E = 1.0;
    check_status("err_E", ktc_spalding_utau(&b, 1, 1e-3, 1e-5, &ut, NULL, NULL), KTC_EPARAM);
    b = p;
    b.kappa = 0.0;
    check_status("err_kappa", ktc_spalding_yplus(&b, 1, &yp, NULL), KTC_EPARAM);
    check_status("err_uplus", ktc_spalding_yplus(&p, -1, &yp, NULL), KTC_EPARAM);
    return ktc_test_done();
}
