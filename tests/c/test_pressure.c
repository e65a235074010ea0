/* Tests of ktc/pressure.h. */
#include "ktc_test.h"

struct ctx { ktc_radial_params rp; double T; int wrt_T; double eps; ktc_pressure_model m; };

static double ps_of(double x, void *v)
{
    struct ctx *c = v;
    double P;
    if (c->wrt_T)
        ktc_particle_pressure(&c->rp, c->eps, x, 2540.0, 0.98, &P, NULL, NULL);
    else
        ktc_particle_pressure(&c->rp, x, c->T, 2540.0, 0.98, &P, NULL, NULL);
    return P;
}

static double coeff_of(double eps, void *v)
{
    struct ctx *c = v;
    double g, gp, k;
    ktc_radial_g0(&c->rp, eps, &g, &gp);
    ktc_pressure_coeff(c->m, eps, g, gp, 2540.0, 0.98, &k, NULL);
    return k;
}

int main(void)
{
    ktc_test_suite = "pressure";
    struct ctx c;
    ktc_radial_params_default(&c.rp);
    double P, dPe, dPT;
    check_status("value_status", ktc_particle_pressure(&c.rp, 0.05, 0.01, 2540, 0.98, &P, &dPe, &dPT), KTC_OK);
    check_rel("value_eq4_a", P, 1.5564015366745585728, 1e-14);
    ktc_particle_pressure(&c.rp, 0.3, 0.5, 2540, 0.98, &P, NULL, NULL);
    check_rel("value_eq4_b", P, 1622.4326560247242534, 1e-14);

    const double pts[] = {0.001, 0.05, 0.2, 0.4, 0.6};
    for (int k = 0; k < 5; ++k) {
        char name[64];
        c.eps = pts[k];
        c.T = 0.3;
        ktc_particle_pressure(&c.rp, pts[k], 0.3, 2540, 0.98, &P, &dPe, &dPT);
        c.wrt_T = 0;
        snprintf(name, sizeof name, "dPs_deps_fd_%.3f", pts[k]);
        check_fd(name, ps_of, &c, pts[k], dPe, 1e-6);
        c.wrt_T = 1;
        snprintf(name, sizeof name, "dPs_dT_fd_%.3f", pts[k]);
        check_fd(name, ps_of, &c, 0.3, dPT, 1e-7);
        for (int m = 0; m < 2; ++m) {
            double g, gp, co, dco;
            c.m = (ktc_pressure_model)m;
            ktc_radial_g0(&c.rp, pts[k], &g, &gp);
            ktc_pressure_coeff(c.m, pts[k], g, gp, 2540, 0.98, &co, &dco);
            snprintf(name, sizeof name, "%s_dcoeff_fd_%.3f", ktc_pressure_model_name(c.m), pts[k]);
            check_fd(name, coeff_of, &c, pts[k], dco, 1e-6);
        }
    }
    /* SRO = Lun minus the kinetic part rho eps */
    {
        double g, gp, a, b;
        ktc_radial_g0(&c.rp, 0.2, &g, &gp);
        ktc_pressure_coeff(KTC_PRESSURE_LUN, 0.2, g, gp, 2540, 0.9, &a, NULL);
        ktc_pressure_coeff(KTC_PRESSURE_SYAMLAL_ROGERS_OBRIEN, 0.2, g, gp, 2540, 0.9, &b, NULL);
        check_rel("sro_is_lun_minus_kinetic", a - b, 2540 * 0.2, 1e-12);
    }
    /* array forms */
    double eps[50], T[50], Pa[50], Pb[50], g0[50], g0p[50], ca[50], cb[50];
    for (int i = 0; i < 50; ++i) {
        eps[i] = 0.6 * i / 49.0;
        T[i] = 1e-4 + i * 0.01;
        ktc_radial_g0(&c.rp, eps[i], g0 + i, g0p + i);
    }
    check_status("array_status", ktc_particle_pressure_array(&c.rp, 50, eps, T, KTC_PP_RHO(2540), 0.98, Pa, NULL, NULL, NULL), KTC_OK);
    for (int i = 0; i < 50; ++i)
        ktc_particle_pressure(&c.rp, eps[i], T[i], 2540, 0.98, Pb + i, NULL, NULL);
    check_bits("array_equals_scalar_Ps", Pa, Pb, 50);
    ktc_pressure_coeff_array(KTC_PRESSURE_SYAMLAL_ROGERS_OBRIEN, 50, eps, g0, g0p, KTC_PP_RHO(2540), 0.8, ca, NULL, NULL);
    for (int i = 0; i < 50; ++i)
        ktc_pressure_coeff(KTC_PRESSURE_SYAMLAL_ROGERS_OBRIEN, eps[i], g0[i], g0p[i], 2540, 0.8, cb + i, NULL);
    check_bits("array_equals_scalar_coeff", ca, cb, 50);
    /* every single-output fast path, both models, against the scalar form */
    for (int m = 0; m < 2; ++m) {
        double sa[50], sb[50];
        ktc_pressure_coeff_array((ktc_pressure_model)m, 50, eps, g0, g0p, KTC_PP_RHO(2540), 0.8, sa, NULL, NULL);
        for (int i = 0; i < 50; ++i)
            ktc_pressure_coeff((ktc_pressure_model)m, eps[i], g0[i], g0p[i], 2540, 0.8, sb + i, NULL);
        check_bits("array_coeff_only_equals_scalar", sa, sb, 50);
        ktc_pressure_coeff_array((ktc_pressure_model)m, 50, eps, g0, g0p, KTC_PP_RHO(2540), 0.8, NULL, sa, NULL);
        for (int i = 0; i < 50; ++i)
            ktc_pressure_coeff((ktc_pressure_model)m, eps[i], g0[i], g0p[i], 2540, 0.8, NULL, sb + i);
        check_bits("array_dcoeff_only_equals_scalar", sa, sb, 50);
        size_t ibx = 0;
        double keep = eps[21];
        eps[21] = -0.5;
        check_status("array_fast_path_error", ktc_pressure_coeff_array((ktc_pressure_model)m, 50, eps, g0, g0p, KTC_PP_RHO(2540), 0.8, sa, NULL, &ibx), KTC_EEPS);
        check_true("array_fast_path_error_index", ibx == 21);
        eps[21] = keep;
    }
    /* errors */
    check_status("err_T_negative", ktc_particle_pressure(&c.rp, 0.1, -1e-3, 2540, 0.98, &P, NULL, NULL), KTC_ETEMP);
    check_status("err_e_zero", ktc_particle_pressure(&c.rp, 0.1, 0.1, 2540, 0.0, &P, NULL, NULL), KTC_EREST);
    check_status("err_e_above_1", ktc_particle_pressure(&c.rp, 0.1, 0.1, 2540, 1.01, &P, NULL, NULL), KTC_EREST);
    check_status("err_rho", ktc_particle_pressure(&c.rp, 0.1, 0.1, -1, 0.9, &P, NULL, NULL), KTC_EDENS);
    check_status("err_eps_max", ktc_particle_pressure(&c.rp, 0.645, 0.1, 2540, 0.9, &P, NULL, NULL), KTC_EEPS);
    check_status("err_g0_below_1", ktc_pressure_coeff(KTC_PRESSURE_LUN, 0.1, 0.5, 1.0, 2540, 0.9, &P, NULL), KTC_EPARAM);
    check_status("err_model", ktc_pressure_coeff((ktc_pressure_model)7, 0.1, 1.1, 1.0, 2540, 0.9, &P, NULL), KTC_EMODEL);
    check_status("err_nan_T", ktc_particle_pressure(&c.rp, 0.1, NAN, 2540, 0.9, &P, NULL, NULL), KTC_ENAN);
    size_t ib = 0;
    T[33] = -1;
    check_status("err_array", ktc_particle_pressure_array(&c.rp, 50, eps, T, KTC_PP_RHO(2540), 0.98, Pa, NULL, NULL, &ib), KTC_ETEMP);
    check_true("err_array_index", ib == 33);
    check_status("err_array_null_g0p", ktc_pressure_coeff_array(KTC_PRESSURE_LUN, 5, eps, g0, NULL, KTC_PP_RHO(2540), 0.9, ca, cb, NULL), KTC_EARG);
    ktc_pressure_model pm;
    check_status("name_lookup", ktc_pressure_model_from_name("SyamlalRogersOBrien", &pm), KTC_OK);
    check_status("name_unknown", ktc_pressure_model_from_name("lun", &pm), KTC_EMODEL);
    return ktc_test_done();
}
