/* Out-of-domain input must not raise a floating-point exception: OpenFOAM runs
 * with FE_INVALID, FE_DIVBYZERO and FE_OVERFLOW trapped (FOAM_SIGFPE), so a
 * closure that computed pow() of a negative base before checking its domain
 * would crash the solver instead of returning its status. This test traps
 * those exceptions and feeds every radial model and pressure array bad cells. */
#define _GNU_SOURCE
#include <fenv.h>
#include "ktc_test.h"

int main(void)
{
    ktc_test_suite = "fpe";
    feenableexcept(FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW);
    enum { N = 8 };
    double eps[N] = {0.1, 0.2, 0.3, 0.7, -0.1, NAN, INFINITY, 0.64};
    double g0[N], out[N], g0v[N], g0p[N];
    for (int i = 0; i < N; ++i) {
        g0v[i] = i == 5 ? NAN : 1.5;
        g0p[i] = i == 6 ? -1.0 : 2.0;
    }
    ktc_radial_params p;
    ktc_radial_params_default(&p);
    const ktc_radial_model models[] = {KTC_RADIAL_LUN_SAVAGE, KTC_RADIAL_FOAM_CARNAHAN_STARLING,
                                       KTC_RADIAL_FOAM_LUN_SAVAGE, KTC_RADIAL_FOAM_SINCLAIR_JACKSON};
    for (int m = 0; m < 4; ++m) {
        p.model = models[m];
        size_t ib = 99;
        int st = ktc_radial_g0_array(&p, N, eps, g0, NULL, &ib);
        char name[80];
        snprintf(name, sizeof name, "%s_g0_bad_cell_status", ktc_radial_model_name(p.model));
        check_true(name, st != KTC_OK && ib == (size_t)(3 + (p.model == KTC_RADIAL_FOAM_CARNAHAN_STARLING ||
                                                     p.model == KTC_RADIAL_FOAM_SINCLAIR_JACKSON)));
        st = ktc_radial_g0_array(&p, N, eps, NULL, g0, &ib);
        snprintf(name, sizeof name, "%s_dg0_bad_cell_status", ktc_radial_model_name(p.model));
        check_true(name, st != KTC_OK);
    }
    for (int m = 0; m < 2; ++m) {
        size_t ib = 99;
        int st1 = ktc_pressure_coeff_array((ktc_pressure_model)m, N, eps, g0v, g0p, KTC_PP_RHO(2540), 0.9, out, NULL, &ib);
        int st2 = ktc_pressure_coeff_array((ktc_pressure_model)m, N, eps, g0v, g0p, KTC_PP_RHO(2540), 0.9, NULL, out, &ib);
        check_true(m ? "sro_bad_cells_status" : "lun_bad_cells_status", st1 == KTC_EEPS && st2 == KTC_EEPS && ib == 4);
    }
    /* reaching this line means no trap fired */
    check_true("no_floating_point_exception", 1);
    return ktc_test_done();
}
