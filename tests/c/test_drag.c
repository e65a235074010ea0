/* Tests of ktc/drag.h. */
#include "ktc_test.h"

int main(void)
{
    ktc_test_suite = "drag";
    double b, bpe;
    check_status("wenyu_status", ktc_drag_wenyu(0.01, 1.2, 1.8e-5, 129e-6, 0.8, &b, &bpe), KTC_OK);
    check_rel("wenyu_a", b, 312.01440645067607222, 1e-13);
    check_rel("wenyu_beta_over_eps", bpe * 0.01, b, 1e-15);
    ktc_drag_wenyu(0.3, 1.2, 1.8e-5, 129e-6, 5.0, &b, NULL);
    check_rel("wenyu_b", b, 38410.569663053400817, 1e-13);
    ktc_drag_wenyu(0.001, 1.2, 1.8e-5, 2e-3, 100.0, &b, NULL);
    check_rel("wenyu_newton_regime", b, 19.832713340478056873, 1e-13);
    /* Stokes limit at zero slip: beta = 18 mu eps eps_g^-2.65 / d^2 */
    ktc_drag_wenyu(0.05, 1.2, 1.8e-5, 1e-4, 0.0, &b, NULL);
    check_rel("wenyu_stokes_limit", b, 18 * 1.8e-5 * 0.05 * pow(0.95, -2.65) / 1e-8, 1e-14);
    double ur;
    ktc_slip_speed(0.6, 0.5, 1, &ur);
    check_rel("slip_speed_fluct", ur, sqrt(0.36 + 4.0 / M_PI), 1e-15);
    ktc_slip_speed(-0.6, 0.5, 0, &ur);
    check_rel("slip_speed_plain", ur, 0.6, 1e-15);

    /* OpenFOAM twins, independent restatement of K */
    ktc_foam_drag_params p;
    ktc_foam_drag_params_default(&p);
    const double ad = 0.3, ac = 0.7, Ur = 0.5, d = 2.75e-4, rc = 1.16, nu = 1.55e-5;
    const double Re = Ur * d / nu;
    double K, want;
    p.model = KTC_FOAM_DRAG_SCHILLER_NAUMANN;
    ktc_foam_drag_K(&p, ad, ac, Ur, d, rc, nu, &K);
    want = ad * 0.75 * 24 * (1 + 0.15 * pow(Re, 0.687)) * rc * nu / (d * d);
    check_rel("foam_schillernaumann", K, want, 1e-14);
    p.model = KTC_FOAM_DRAG_WEN_YU;
    ktc_foam_drag_K(&p, ad, ac, Ur, d, rc, nu, &K);
    double Res = ac * Re;
    want = ad * 0.75 * 24 * (1 + 0.15 * pow(Res, 0.687)) * pow(ac, -3.65) * ac * rc * nu / (d * d);
    check_rel("foam_wenyu", K, want, 1e-14);
    /* OpenFOAM WenYu equals the paper's Wen-Yu beta at consistent inputs */
    double bwy;
    ktc_drag_wenyu(ad, rc, nu * rc, d, Ur, &bwy, NULL);
    check_rel("foam_wenyu_equals_paper_wenyu", K, bwy, 1e-13);
    p.model = KTC_FOAM_DRAG_ERGUN;
    ktc_foam_drag_K(&p, ad, ac, Ur, d, rc, nu, &K);
    want = ad * 0.75 * (4.0 / 3.0) * (150 * (1 - ac) / ac + 1.75 * Re) * rc * nu / (d * d);
    check_rel("foam_ergun", K, want, 1e-14);
    p.model = KTC_FOAM_DRAG_GIDASPOW_ERGUN_WEN_YU;
    double K1, K2;
    ktc_foam_drag_K(&p, ad, ac, Ur, d, rc, nu, &K1);
    check_rel("foam_gidaspow_dense_is_ergun", K1, K, 1e-15);
    ktc_foam_drag_K(&p, 0.1, 0.9, Ur, d, rc, nu, &K2);
    p.model = KTC_FOAM_DRAG_WEN_YU;
    ktc_foam_drag_K(&p, 0.1, 0.9, Ur, d, rc, nu, &K);
    check_rel("foam_gidaspow_dilute_is_wenyu", K2, K, 1e-15);
    p.model = KTC_FOAM_DRAG_GIDASPOW_SCHILLER_NAUMANN;
    ktc_foam_drag_K(&p, 0.1, 0.9, Ur, d, rc, nu, &K);
    Res = 0.9 * Re;
    want = 0.1 * 0.75 * 24 * (1 + 0.15 * pow(Res, 0.687)) / 0.9 * pow(0.9, -2.65) * 0.9 * rc * nu / (d * d);
    check_rel("foam_gidaspowschillernaumann", K, want, 1e-14);
    /* residual limiting: alpha_d = 0 uses residualAlpha */
    p.model = KTC_FOAM_DRAG_SCHILLER_NAUMANN;
    ktc_foam_drag_K(&p, 0.0, 1.0, Ur, d, rc, nu, &K);
    check_rel("foam_residual_alpha", K, 1e-6 * 0.75 * 24 * (1 + 0.15 * pow(Re, 0.687)) * rc * nu / (d * d), 1e-14);
    /* high Re branch */
    ktc_foam_drag_K(&p, 0.1, 0.9, 100.0, 2e-3, rc, nu, &K);
    check_rel("foam_sn_newton", K, 0.1 * 0.75 * 0.44 * (100 * 2e-3 / nu) * rc * nu / 4e-6, 1e-14);

    /* arrays */
    enum { N = 25 };
    double a_d[N], a_c[N], mU[N], rho[N], nuc[N], A[N], B[N], eps[N];
    for (int i = 0; i < N; ++i) {
        a_d[i] = 0.6 * i / N;
        a_c[i] = 1 - a_d[i];
        eps[i] = a_d[i];
        mU[i] = 0.1 * i;
        rho[i] = 1.2;
        nuc[i] = 1.5e-5;
    }
    for (int m = 0; m < 5; ++m) {
        p.model = (ktc_foam_drag_model)m;
        ktc_foam_drag_K_array(&p, N, a_d, a_c, mU, KTC_PP_D(d), rho, nuc, A, NULL);
        for (int i = 0; i < N; ++i)
            ktc_foam_drag_K(&p, a_d[i], a_c[i], mU[i], d, rho[i], nuc[i], B + i);
        check_bits("foam_drag_array_equals_scalar", A, B, N);
    }
    ktc_drag_wenyu_array(N, eps, 1.2, 1.8e-5, KTC_PP_D(d), mU, A, NULL, NULL);
    for (int i = 0; i < N; ++i)
        ktc_drag_wenyu(eps[i], 1.2, 1.8e-5, d, mU[i], B + i, NULL);
    check_bits("wenyu_array_equals_scalar", A, B, N);
    /* errors */
    check_status("err_wenyu_eps", ktc_drag_wenyu(1.0, 1.2, 1.8e-5, d, 1, &b, NULL), KTC_EEPS);
    check_status("err_wenyu_ur", ktc_drag_wenyu(0.1, 1.2, 1.8e-5, d, -1, &b, NULL), KTC_EPARAM);
    check_status("err_wenyu_mu", ktc_drag_wenyu(0.1, 1.2, 0, d, 1, &b, NULL), KTC_EDENS);
    check_status("err_wenyu_d", ktc_drag_wenyu(0.1, 1.2, 1.8e-5, -d, 1, &b, NULL), KTC_EDIAM);
    check_status("err_slip_T", ktc_slip_speed(1, -1, 1, &ur), KTC_ETEMP);
    check_status("err_foam_alpha", ktc_foam_drag_K(&p, 1.2, 0.1, 1, d, 1.2, 1e-5, &K), KTC_EEPS);
    check_status("err_foam_nan", ktc_foam_drag_K(&p, 0.1, 0.9, NAN, d, 1.2, 1e-5, &K), KTC_ENAN);
    ktc_foam_drag_params bp = p;
    bp.residual_Re = -1;
    check_status("err_foam_residual", ktc_foam_drag_K(&bp, 0.1, 0.9, 1, d, 1.2, 1e-5, &K), KTC_EPARAM);
    bp = p;
    bp.model = (ktc_foam_drag_model)11;
    check_status("err_foam_model", ktc_foam_drag_K(&bp, 0.1, 0.9, 1, d, 1.2, 1e-5, &K), KTC_EMODEL);
    size_t ib = 0;
    nuc[3] = 0;
    check_status("err_array", ktc_foam_drag_K_array(&p, N, a_d, a_c, mU, KTC_PP_D(d), rho, nuc, A, &ib), KTC_EDENS);
    check_true("err_array_index", ib == 3);
    ktc_foam_drag_model dm;
    check_status("name_lookup", ktc_foam_drag_model_from_name("GidaspowErgunWenYu", &dm), KTC_OK);
    check_status("name_unknown", ktc_foam_drag_model_from_name("x", &dm), KTC_EMODEL);
    /* ktc_drag: Gidaspow (Ergun below a gas fraction of 0.8, Wen & Yu above) and
     * Syamlal-O'Brien against their formulas evaluated independently (double
     * precision, the formulas as drag.h writes them) */
    ktc_drag(KTC_DRAG_GIDASPOW, 0.3, 1.2, 1.8e-05, 0.000129, 0.8, &b, NULL);
    check_rel("gidaspow_0", b, 24767.673645986251, 1e-12);
    ktc_drag(KTC_DRAG_SYAMLAL_OBRIEN, 0.3, 1.2, 1.8e-05, 0.000129, 0.8, &b, NULL);
    check_rel("syamlal_obrien_0", b, 25601.268746029291, 1e-12);
    ktc_drag(KTC_DRAG_GIDASPOW, 0.05, 1.2, 1.8e-05, 0.000129, 0.8, &b, NULL);
    check_rel("gidaspow_1", b, 1722.7845455549741, 1e-12);
    ktc_drag(KTC_DRAG_SYAMLAL_OBRIEN, 0.05, 1.2, 1.8e-05, 0.000129, 0.8, &b, NULL);
    check_rel("syamlal_obrien_1", b, 2030.8029037708363, 1e-12);
    ktc_drag(KTC_DRAG_GIDASPOW, 0.1, 1.2, 1.8e-05, 0.0003, 2, &b, NULL);
    check_rel("gidaspow_2", b, 1313.1516704920541, 1e-12);
    ktc_drag(KTC_DRAG_SYAMLAL_OBRIEN, 0.1, 1.2, 1.8e-05, 0.0003, 2, &b, NULL);
    check_rel("syamlal_obrien_2", b, 1653.7091112313055, 1e-12);
    ktc_drag(KTC_DRAG_GIDASPOW, 0.4, 1.2, 1.8e-05, 0.001, 5, &b, NULL);
    check_rel("gidaspow_3", b, 4920, 1e-12);
    ktc_drag(KTC_DRAG_SYAMLAL_OBRIEN, 0.4, 1.2, 1.8e-05, 0.001, 5, &b, NULL);
    check_rel("syamlal_obrien_3", b, 4093.1361659719009, 1e-12);
    ktc_drag(KTC_DRAG_WEN_YU, 0.3, 1.2, 1.8e-5, 129e-6, 5.0, &b, NULL);
    check_rel("drag_wenyu_is_ktc_drag_wenyu", b, 38410.569663053400817, 1e-13);
    {
        double b1, b2;
        ktc_drag(KTC_DRAG_GIDASPOW, 0.1999, 1.2, 1.8e-5, 129e-6, 0.8, &b1, NULL);
        ktc_drag_wenyu(0.1999, 1.2, 1.8e-5, 129e-6, 0.8, &b2, NULL);
        check_true("gidaspow_dilute_branch_bitwise_wenyu", b1 == b2);
        /* Syamlal-O'Brien at zero slip: finite, Dalla Valle's Stokes-like limit
         * (3/4) eps eps_g mu 4.8^2 / (V_r d^2) with V_r = A = eps_g^4.14 */
        ktc_drag(KTC_DRAG_SYAMLAL_OBRIEN, 0.1, 1.2, 1.8e-5, 129e-6, 0.0, &b1, NULL);
        check_rel("syamlal_obrien_zero_slip", b1, 0.75 * 0.1 * 0.9 * 1.8e-5 * 4.8 * 4.8 / (pow(0.9, 4.14) * 129e-6 * 129e-6), 1e-13);
        double A[3], B[3];
        const double ea[3] = {0.01, 0.25, 0.5}, ua[3] = {0.5, 1.0, 3.0};
        ktc_drag_array(KTC_DRAG_SYAMLAL_OBRIEN, 3, ea, 1.2, 1.8e-5, KTC_PP_D(129e-6), ua, A, NULL, NULL);
        for (int i = 0; i < 3; ++i)
            ktc_drag(KTC_DRAG_SYAMLAL_OBRIEN, ea[i], 1.2, 1.8e-5, 129e-6, ua[i], B + i, NULL);
        check_bits("drag_array_equals_scalar", A, B, 3);
        check_status("drag_unknown_model", ktc_drag((ktc_drag_model)9, 0.1, 1.2, 1.8e-5, 129e-6, 1, &b1, NULL), KTC_EMODEL);
        check_status("drag_so_bad_eps", ktc_drag(KTC_DRAG_SYAMLAL_OBRIEN, 1.0, 1.2, 1.8e-5, 129e-6, 1, &b1, NULL), KTC_EEPS);
        check_true("drag_names", !strcmp(ktc_drag_model_name(KTC_DRAG_GIDASPOW), "gidaspow") &&
                                     ktc_drag_model_name((ktc_drag_model)9) == NULL);
    }
    /* Igci-Sundaresan filtered drag factor against its formulas evaluated
     * independently; its piecewise h is continuous at the breaks to 2.5e-3 */
    {
        double F = -1, a, b;
    ktc_filtered_drag_factor(0.001, 0.3, 0, 0, &F);
    check_rel("filtered_drag_0", F, 0.93283581168051777, 1e-13);
    ktc_filtered_drag_factor(0.01, 0.3, 0, 0, &F);
    check_rel("filtered_drag_1", F, 0.83450965079189376, 1e-13);
    ktc_filtered_drag_factor(0.05, 2, 0, 0, &F);
    check_rel("filtered_drag_2", F, 0.30875082877292681, 1e-13);
    ktc_filtered_drag_factor(0.3, 5, 0, 0, &F);
    check_rel("filtered_drag_3", F, 0.25372905420620306, 1e-13);
    ktc_filtered_drag_factor(0.5, 5, 0, 0, &F);
    check_rel("filtered_drag_4", F, 0.83623794062933121, 1e-13);
    ktc_filtered_drag_factor(0.05, 0.3, 0, 1, &F);
    check_rel("filtered_drag_5", F, 0.11301557178120954, 1e-13);
    ktc_filtered_drag_factor(0.05, 0.3, 10, 1, &F);
    check_rel("filtered_drag_6", F, 0.60204412701331977, 1e-13);
        const double br[4] = {0.0012, 0.014, 0.25, 0.455};
        int cont = 1;
        for (int i = 0; i < 4; ++i) {
            ktc_filtered_drag_factor(br[i] * (1 - 1e-9), 1e3, 0, 0, &a);
            ktc_filtered_drag_factor(br[i] * (1 + 1e-9), 1e3, 0, 0, &b);
            cont = cont && fabs(a - b) < 2.5e-3; /* the published fit jumps by up to 1.9e-3 */
        }
        check_true("filtered_drag_continuous_at_breaks", cont);
        ktc_filtered_drag_factor(0.05, 0.0, 0, 0, &F);
        check_rel("filtered_drag_no_filter_is_micro", F, 1.0, 0);
        ktc_filtered_drag_factor(0.05, 0.0, 0.0, 1, &F);
        check_rel("filtered_drag_wall_factor_at_wall", F, 1.0 / 7.0, 1e-15);
        check_status("filtered_drag_bad_eps", ktc_filtered_drag_factor(1.0, 1, 0, 0, &F), KTC_EEPS);
        check_status("filtered_drag_bad_delta", ktc_filtered_drag_factor(0.1, -1, 0, 0, &F), KTC_EPARAM);
        double v = -1;
        ktc_stokes_settling_velocity(9.81, 129e-6, 2540, 1.2, 1.8e-5, &v);
        check_rel("stokes_settling_velocity", v, 9.81 * 129e-6 * 129e-6 * 2538.8 / (18 * 1.8e-5), 1e-14);
    }
    return ktc_test_done();
}
