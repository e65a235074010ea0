/* Tests of ktc/transport.h: Peirano-Leckner (A1)-(A7), limits, OpenFOAM twins. */
#include "ktc_test.h"

int main(void)
{
    ktc_test_suite = "transport";
    ktc_pl_params p;
    ktc_pl_params_default(&p);
    ktc_radial_params rp;
    ktc_radial_params_default(&rp);
    ktc_pl_result r;
    double g;

    /* values: mpmath references (reference_values.py) */
    const double ref[3][6] = {
        {0.000022743604768821667435, 2.7081092305792424644e-6, 0.00013896289678531671918,
         0.000057236820021771617512, 8.8387849551287295948e-6, 597.7547446775265943},
        {0.000023174561378782191131, 0.000097278943862068948006, 0.085184715658601468887,
         0.000070935566969748231988, 0.00025047085410820284351, 61070.939482021689842},
        {0.00020330993732178127232, 7.543562266264918808e-6, 0.000064948768479857985084,
         0.00048101383655596390014, 0.000025327269364622293344, 698.44964767421842254}};
    const double in[3][5] = {{0.05, 0.01, 0, 0, 0}, {0.3, 0.5, 0, 0, 0}, {0.02, 0.1, 6.5, 0.3, 0.01}};
    const char *names[6] = {"nu_t", "nu_c", "zeta", "kappa_t", "kappa_c", "inv_t2c"};
    for (int k = 0; k < 3; ++k) {
        ktc_radial_g0(&rp, in[k][0], &g, NULL);
        check_status("pl_status", ktc_pl_transport(&p, in[k][0], in[k][1], g, in[k][2], in[k][3], in[k][4], &r), KTC_OK);
        const double got[6] = {r.nu_t, r.nu_c, r.zeta, r.kappa_t, r.kappa_c, r.inv_t2c};
        for (int j = 0; j < 6; ++j) {
            char name[64];
            snprintf(name, sizeof name, "pl_%s_case%d", names[j], k);
            check_rel(name, got[j], ref[k][j], 1e-13);
        }
    }

    /* Jenkins-Richman / Lun et al. (1984) limit: k12 = 0, t12_x -> infinity.
     * Lun's kinetic parts with eta = (1+e)/2, nu = eps:
     *   nu_k = 5 d sqrt(pi T) / (96 eta (2-eta) g0 eps) (1 + 8/5 eta (3 eta - 2) eps g0)
     *   kappa_k (as PL's kappa_t) = 25 d sqrt(pi T)/(24 eta (41 - 33 eta) g0 eps)
     *                               (1 + 12/5 eta^2 (4 eta - 3) eps g0)
     * (at e = 1, eps -> 0 these are the Chapman-Enskog dilute values
     *  mu_dil = 5/96 sqrt(pi) rho d sqrt(T) and kappa_dil = 75/384 sqrt(pi) rho d sqrt(T),
     *  with nu_t = mu_dil/(eps rho g0) and kappa_t = (2/3) kappa_dil/(eps rho g0)) */
    const double es[] = {1.0, 0.98, 0.9, 0.7};
    for (int k = 0; k < 4; ++k) {
        ktc_pl_params q = p;
        q.e = es[k];
        const double eps = 0.15, T = 0.2, eta = 0.5 * (1 + q.e);
        ktc_radial_g0(&rp, eps, &g, NULL);
        ktc_pl_transport(&q, eps, T, g, 0.0, 0.0, 0.0, &r);
        double nuk = 5 * q.d * sqrt(M_PI * T) / (96 * eta * (2 - eta) * g * eps) *
                     (1 + 1.6 * eta * (3 * eta - 2) * eps * g);
        double kk = 25 * q.d * sqrt(M_PI * T) / (24 * eta * (41 - 33 * eta) * g * eps) *
                    (1 + 2.4 * eta * eta * (4 * eta - 3) * eps * g);
        char name[64];
        snprintf(name, sizeof name, "jr_limit_nu_t_e%.2f", q.e);
        check_rel(name, r.nu_t, nuk, 1e-13);
        snprintf(name, sizeof name, "jr_limit_kappa_t_e%.2f", q.e);
        check_rel(name, r.kappa_t, kk, 1e-13);
        /* and the approach to it: 1/t12x -> 0 converges to the limit */
        ktc_pl_result r2;
        ktc_pl_transport(&q, eps, T, g, 1e-9, 0.0, 0.0, &r2);
        snprintf(name, sizeof name, "jr_approach_e%.2f", q.e);
        check_rel(name, r2.nu_t, r.nu_t, 1e-9);
    }
    /* Chapman-Enskog dilute elastic values */
    {
        ktc_pl_params q = p;
        q.e = 1.0;
        ktc_pl_transport(&q, 1e-9, 0.3, 1.0, 0.0, 0.0, 0.0, &r);
        check_rel("chapman_enskog_dilute_viscosity", r.nu_t * 1e-9,
                  5.0 / 96.0 * sqrt(M_PI) * q.d * sqrt(0.3), 1e-7);
        check_rel("chapman_enskog_dilute_conductivity", 1.5 * r.kappa_t * 1e-9,
                  75.0 / 384.0 * sqrt(M_PI) * q.d * sqrt(0.3), 1e-7);
    }
    /* dilute limit with gas: nu_t -> T t12_x / 2, kappa_t -> 5 T t12x / 9 */
    ktc_pl_transport(&p, 0.0, 0.3, 1.0, 4.0, 0.0, 0.0, &r);
    check_rel("dilute_gas_nu_t", r.nu_t, 0.3 / 4.0 / 2.0, 1e-15);
    check_rel("dilute_gas_kappa_t", r.kappa_t, 0.3 / (1.8 * 4.0), 1e-15);
    check_true("dilute_collisional_zero", r.nu_c == 0.0 && r.kappa_c == 0.0 && r.zeta == 0.0);
    /* T = 0: all zero (documented limit) */
    ktc_radial_g0(&rp, 0.2, &g, NULL);
    check_status("T0_status", ktc_pl_transport(&p, 0.2, 0.0, g, 0.0, 0.0, 0.0, &r), KTC_OK);
    check_true("T0_zero", r.nu_t == 0 && r.nu_c == 0 && r.kappa_t == 0 && r.kappa_c == 0);
    check_status("dilute_no_gas_singular", ktc_pl_transport(&p, 0.0, 0.3, 1.0, 0.0, 0.0, 0.0, &r), KTC_ESINGULAR);

    /* array form bit-identical */
    enum { N = 40 };
    double eps[N], T[N], g0[N], it[N], k12[N], tt[N], a[6][N], b[6][N];
    for (int i = 0; i < N; ++i) {
        eps[i] = 0.001 + 0.6 * i / N;
        T[i] = 1e-5 + 0.05 * i;
        it[i] = 0.5 * i;
        k12[i] = 0.01 * i;
        tt[i] = 1e-3;
        ktc_radial_g0(&rp, eps[i], g0 + i, NULL);
    }
    check_status("array_status", ktc_pl_transport_array(&p, KTC_PP(p.d, p.rho_s), N, eps, T, g0, it, k12, tt, a[0], a[1], a[2], a[3], a[4], a[5], NULL), KTC_OK);
    for (int i = 0; i < N; ++i) {
        ktc_pl_transport(&p, eps[i], T[i], g0[i], it[i], k12[i], tt[i], &r);
        b[0][i] = r.nu_t; b[1][i] = r.nu_c; b[2][i] = r.zeta;
        b[3][i] = r.kappa_t; b[4][i] = r.kappa_c; b[5][i] = r.inv_t2c;
    }
    check_bits("array_equals_scalar_pl", &a[0][0], &b[0][0], 6 * N);

    /* OpenFOAM twins: independent re-statement of v1912 formulas at one point */
    {
        const double al = 0.25, Th = 0.04, d = 3e-4, e = 0.8, rho = 2500, sp = sqrt(M_PI);
        double g0s, nu, ka;
        ktc_radial_params sj = rp;
        sj.model = KTC_RADIAL_FOAM_SINCLAIR_JACKSON;
        ktc_radial_g0(&sj, al, &g0s, NULL);
        ktc_foam_viscosity(KTC_FOAM_TRANSPORT_GIDASPOW, 0, al, Th, g0s, d, e, &nu);
        double want = d * sqrt(Th) * (0.8 * al * al * g0s * (1 + e) / sp + sp / 15 * g0s * (1 + e) * al * al + sp / 6 * al + 10 * sp / (96 * (1 + e) * g0s));
        check_rel("foam_gidaspow_nu", nu, want, 1e-14);
        ktc_foam_conductivity(KTC_FOAM_TRANSPORT_GIDASPOW, 0, al, Th, g0s, rho, d, e, &ka);
        want = rho * d * sqrt(Th) * (2 * al * al * g0s * (1 + e) / sp + 9.0 / 16 * sp * g0s * (1 + e) * al * al + 15.0 / 16 * sp * al + 25.0 / 64 * sp / ((1 + e) * g0s));
        check_rel("foam_gidaspow_kappa", ka, want, 1e-14);
        ktc_foam_viscosity(KTC_FOAM_TRANSPORT_SYAMLAL, 0, al, Th, g0s, d, e, &nu);
        want = d * sqrt(Th) * (0.8 * al * al * g0s * (1 + e) / sp + sp / 15 * g0s * (1 + e) * (3 * e - 1) * al * al / (3 - e) + al * sp / (6 * (3 - e)));
        check_rel("foam_syamlal_nu", nu, want, 1e-14);
        ktc_foam_conductivity(KTC_FOAM_TRANSPORT_SYAMLAL, 0, al, Th, g0s, rho, d, e, &ka);
        double E = (49 - 33 * e) / 16;
        want = rho * d * sqrt(Th) * (2 * al * al * g0s * (1 + e) / sp + 9.0 / 32 * sp * g0s * (1 + e) * (1 + e) * (2 * e - 1) * al * al / E + 15.0 / 32 * sp * al / E);
        check_rel("foam_syamlal_kappa", ka, want, 1e-14);
        const double L = 0.0005, lam = 1 + d / (6 * sqrt(2.0) * (al + 1e-5)) / L;
        ktc_foam_viscosity(KTC_FOAM_TRANSPORT_HRENYA_SINCLAIR, L, al, Th, g0s, d, e, &nu);
        want = d * sqrt(Th) * (0.8 * al * al * g0s * (1 + e) / sp + sp / 15 * g0s * (1 + e) * (3 * e - 1) * al * al / (3 - e) + sp / 6 * al * (lam / 2 + (3 * e - 1) / 4) / ((3 - e) * lam / 2) + 10 * sp / 96 / ((1 + e) * (3 - e) / 2 * g0s * lam));
        check_rel("foam_hrenyasinclair_nu", nu, want, 1e-14);
        ktc_foam_conductivity(KTC_FOAM_TRANSPORT_HRENYA_SINCLAIR, L, al, Th, g0s, rho, d, e, &ka);
        want = rho * d * sqrt(Th) * (2 * al * al * g0s * (1 + e) / sp + 9.0 / 32 * sp * g0s * (1 + e) * (1 + e) * (2 * e - 1) * al * al / E + 15.0 / 16 * sp * al * (e * e / 2 + e / 4 - 0.75 + lam) / (E * lam) + 25.0 / 64 * sp / ((1 + e) * E * lam * g0s));
        check_rel("foam_hrenyasinclair_kappa", ka, want, 1e-14);
        ktc_foam_viscosity(KTC_FOAM_TRANSPORT_NONE, 0, al, Th, g0s, d, e, &nu);
        check_true("foam_none_zero", nu == 0.0);
        double lb;
        ktc_bulk_viscosity(al, Th, g0s, d, e, &lb);
        check_rel("bulk_viscosity", lb, 4.0 / 3 * al * al * d * g0s * (1 + e) * sqrt(Th / M_PI), 1e-14);
        /* paper's zeta (A1) is rho_s times the bulk viscosity */
        ktc_pl_params q = {d, rho, e, 0.0, KTC_FREE_PATH_DILUTE};
        ktc_pl_transport(&q, al, Th, g0s, 0, 0, 0, &r);
        check_rel("pl_zeta_is_rho_lambda", r.zeta, rho * lb, 1e-15);
    }
    for (int m = 0; m < 4; ++m) {
        double A[N], B[N];
        ktc_foam_viscosity_array((ktc_foam_transport_model)m, 1e-3, N, eps, T, g0, KTC_PP_D(2e-4), 0.9, A, NULL);
        for (int i = 0; i < N; ++i)
            ktc_foam_viscosity((ktc_foam_transport_model)m, 1e-3, eps[i], T[i], g0[i], 2e-4, 0.9, B + i);
        check_bits("foam_nu_array_equals_scalar", A, B, N);
        ktc_foam_conductivity_array((ktc_foam_transport_model)m, 1e-3, N, eps, T, g0, KTC_PP(2e-4, 2500), 0.9, A, NULL);
        for (int i = 0; i < N; ++i)
            ktc_foam_conductivity((ktc_foam_transport_model)m, 1e-3, eps[i], T[i], g0[i], 2500, 2e-4, 0.9, B + i);
        check_bits("foam_kappa_array_equals_scalar", A, B, N);
    }
    /* errors */
    check_status("err_T", ktc_pl_transport(&p, 0.1, -1, 1.2, 0, 0, 0, &r), KTC_ETEMP);
    check_status("err_eps", ktc_pl_transport(&p, -0.1, 1, 1.2, 0, 0, 0, &r), KTC_EEPS);
    check_status("err_g0", ktc_pl_transport(&p, 0.1, 1, 0.9, 0, 0, 0, &r), KTC_EPARAM);
    check_status("err_inv_t12x", ktc_pl_transport(&p, 0.1, 1, 1.2, -1, 0, 0, &r), KTC_EPARAM);
    check_status("err_nan_k12", ktc_pl_transport(&p, 0.1, 1, 1.2, 0, NAN, 0, &r), KTC_ENAN);
    check_status("err_null_out", ktc_pl_transport(&p, 0.1, 1, 1.2, 0, 0, 0, NULL), KTC_EARG);
    ktc_pl_params bad = p;
    bad.d = 0;
    check_status("err_d", ktc_pl_transport(&bad, 0.1, 1, 1.2, 0, 0, 0, &r), KTC_EDIAM);
    bad = p;
    bad.e = 1.5;
    check_status("err_e", ktc_pl_transport(&bad, 0.1, 1, 1.2, 0, 0, 0, &r), KTC_EREST);
    double x;
    check_status("err_hs_L", ktc_foam_viscosity(KTC_FOAM_TRANSPORT_HRENYA_SINCLAIR, 0, 0.1, 1, 1.2, 1e-4, 0.9, &x), KTC_EPARAM);
    check_status("err_foam_model", ktc_foam_conductivity((ktc_foam_transport_model)9, 0, 0.1, 1, 1.2, 1, 1e-4, 0.9, &x), KTC_EMODEL);
    size_t ib = 0;
    T[5] = NAN;
    check_status("err_array", ktc_pl_transport_array(&p, KTC_PP(p.d, p.rho_s), N, eps, T, g0, NULL, NULL, NULL, a[0], NULL, NULL, NULL, NULL, NULL, &ib), KTC_ENAN);
    check_true("err_array_index", ib == 5);
    ktc_foam_transport_model fm;
    check_status("name_lookup", ktc_foam_transport_model_from_name("HrenyaSinclair", &fm), KTC_OK);
    check_status("name_unknown", ktc_foam_transport_model_from_name("Gidaspov", &fm), KTC_EMODEL);
    /* Simonin's t12_t (Csanady) and k12 (algebraic, with the realizability
     * cap), against the formulas written out here */
    {
        double t = -1, q = -1;
        check_status("simonin_t12t_status", ktc_simonin_t12t(0.05, 4.0, 0.5, 1.0, &t), KTC_OK);
        check_rel("simonin_t12t_parallel", t, 0.019764235376052371, 1e-15);
        ktc_simonin_t12t(0.05, 4.0, 0.5, 0.0, &t);
        check_rel("simonin_t12t_perpendicular", t, 0.010517579047791782, 1e-15);
        ktc_simonin_t12t(0.05, 4.0, 0.0, 1.0, &t);
        check_rel("simonin_t12t_no_k", t, 0.0, 0);
        check_status("simonin_t12t_bad_cos", ktc_simonin_t12t(0.05, 4.0, 0.5, 1.5, &t), KTC_EPARAM);
        ktc_simonin_k12(0.3, 0.01, 10.0, 0.0, &q);
        check_rel("simonin_k12_capped", q, 0.13416407864998739, 1e-15);
        check_true("simonin_k12_cap_binds_here", 0.54545454545454541 > 0.13416407864998739);
        ktc_simonin_k12(0.3, 0.02, 0.8, 25.0, &q);
        check_rel("simonin_k12_mass_loading", q, 0.077064220183486243, 1e-15);
        ktc_simonin_k12(0.3, 1.0, 0.5, 0.0, &q);
        check_rel("simonin_k12_tchen_hinze_limit", q, 0.19999999999999998, 1e-15);
        ktc_simonin_k12(0.3, 0.0, 0.5, 3.0, &q);
        check_rel("simonin_k12_no_T_capped_to_0", q, 0.0, 0);
        check_status("simonin_k12_negative_k", ktc_simonin_k12(-1.0, 0.1, 0.5, 3.0, &q), KTC_EPARAM);
        check_status("simonin_k12_nan", ktc_simonin_k12(0.3, NAN, 0.5, 3.0, &q), KTC_ENAN);
    }
    /* the algebraic composition (energy.h), written out here from its parts'
     * formulas, and its array form bit for bit the point form */
    {
        const double Cmu = 0.09, rg = 1.2, rs = 2540.0, l = 0.004, mut = 1.5e-3, eps = 0.012, T = 0.03;
        const double beta = 900.0, slip2 = 0.5;
        const double t12x = rs * eps / beta;
        double k = -1, k12 = -1, tt = -1;
        check_status("simonin_alg_status",
                     ktc_simonin_covariance_algebraic(Cmu, rg, rs, l, mut, eps, T, t12x, slip2, 1.0, &k, &k12, &tt),
                     KTC_OK);
        const double c4 = pow(Cmu, 0.25), kw = pow(mut / (rg * c4 * l), 2.0);
        const double tL = 1.5 * c4 * l / sqrt(kw), tw = tL / sqrt(1.0 + 0.45 * 1.5 * slip2 / kw);
        const double X21 = eps * rs / ((1.0 - eps) * rg), er = tw / t12x;
        const double kq = fmin(er / (1.0 + er * (1.0 + X21)) * (2.0 * kw + 3.0 * X21 * T), sqrt(6.0 * kw * T));
        check_rel("simonin_alg_k", k, kw, 1e-13);
        check_rel("simonin_alg_t12t", tt, tw, 1e-13);
        check_rel("simonin_alg_k12", k12, kq, 1e-13);
        ktc_simonin_covariance_algebraic(Cmu, rg, rs, l, 0.0, eps, T, t12x, slip2, 1.0, &k, &k12, &tt);
        check_true("simonin_alg_no_turbulence", k == 0.0 && k12 == 0.0 && tt == 0.0);
        check_status("simonin_alg_bad_t12x",
                     ktc_simonin_covariance_algebraic(Cmu, rg, rs, l, mut, eps, T, 0.0, slip2, 1.0, NULL, &k12, NULL),
                     KTC_EPARAM);
        double a_rg[3] = {rg, rg, rg}, a_y[3] = {0.002, 0.002, 0.002}, a_mut[3] = {mut, 0.0, mut}, a_eps[3] = {eps, eps, 0.0};
        double a_T[3] = {T, T, T}, a_b[3] = {beta, beta, 0.0}, a_s[3] = {slip2, slip2, slip2}, S[3] = {-1, -1, -1};
        double a_d[3] = {129e-6, 129e-6, 129e-6}, a_rs[3] = {rs, rs, rs};
        const ktc_cell_props pp = {a_d, a_rs, 1};
        size_t ibad = 99;
        check_status("simonin_alg_array_status",
                     ktc_simonin_source_algebraic_array(Cmu, 1.0, 0.027, 3, a_rg, &pp, a_y, a_mut, a_eps, a_T, a_b, a_s, S,
                                                        &ibad),
                     KTC_OK);
        double t12x_r, l_r;
        ktc_mixing_length_nikuradse(0.002, 0.027, &l_r);
        ktc_relaxation_time(rs, beta / eps, &t12x_r);
        ktc_simonin_covariance_algebraic(Cmu, rg, rs, l_r, mut, eps, T, t12x_r, slip2, 1.0, NULL, &k12, NULL);
        check_true("simonin_alg_array_bitwise", S[0] == beta * k12 && S[1] == 0.0 && S[2] == 0.0);
        a_eps[1] = 1.5;
        check_status("simonin_alg_array_bad_eps",
                     ktc_simonin_source_algebraic_array(Cmu, 1.0, 0.027, 3, a_rg, &pp, a_y, a_mut, a_eps, a_T, a_b, a_s, S,
                                                        &ibad),
                     KTC_EEPS);
        check_true("simonin_alg_array_ibad", ibad == 1);
    }
    /* the covariance from a given k and t_L: the algebraic composition is it
     * at the k the eddy viscosity implies; the k-l array form bit for bit the
     * point form with the k-l Lagrangian time; k12 in (A3), (A7) through
     * ktc_pl_foam_cov_array as ktc_pl_transport takes it */
    {
        const double Cmu = 0.09, rg = 1.2, rs = 2540.0, l = 0.004, mut = 1.5e-3, eps = 0.012, T = 0.03;
        const double beta = 900.0, slip2 = 0.5, t12x = rs * eps / beta;
        double k = -1, k12a = -1, tta = -1, k12 = -1, tt = -1, tL = -1;
        ktc_simonin_covariance_algebraic(Cmu, rg, rs, l, mut, eps, T, t12x, slip2, 1.0, &k, &k12a, &tta);
        ktc_kl_params kp;
        ktc_kl_params_default(&kp);
        kp.C_mu = Cmu;
        ktc_kl_lagrangian_time(&kp, l, k, &tL);
        check_status("simonin_cov_status", ktc_simonin_covariance(rg, rs, k, tL, eps, T, t12x, slip2, 1.0, &k12, &tt),
                     KTC_OK);
        check_true("simonin_cov_is_the_algebraic_composition", k12 == k12a && tt == tta);
        ktc_simonin_covariance(rg, rs, 0.0, tL, eps, T, t12x, slip2, 1.0, &k12, &tt);
        check_true("simonin_cov_no_turbulence", k12 == 0.0 && tt == 0.0);
        check_status("simonin_cov_bad_k", ktc_simonin_covariance(rg, rs, -0.1, tL, eps, T, t12x, slip2, 1.0, &k12, NULL),
                     KTC_EPARAM);
        check_status("simonin_cov_bad_rho_g", ktc_simonin_covariance(0.0, rs, k, tL, eps, T, t12x, slip2, 1.0, &k12, NULL),
                     KTC_EPARAM);
        check_status("simonin_cov_nan_tL", ktc_simonin_covariance(rg, rs, k, NAN, eps, T, t12x, slip2, 1.0, &k12, NULL),
                     KTC_ENAN);

        double a_rg[4] = {rg, rg, rg, rg}, a_y[4] = {0.002, 0.04, 0.002, 0.002}, a_k[4] = {0.3, 0.3, 0.0, 0.3};
        double a_eps[4] = {eps, eps, eps, eps}, a_T[4] = {T, T, T, T}, a_b[4] = {beta, beta, beta, 0.0};
        double a_s[4] = {slip2, slip2, slip2, slip2}, a_d[4] = {129e-6, 129e-6, 129e-6, 129e-6};
        double a_rs[4] = {rs, rs, rs, rs}, K12[4] = {-1, -1, -1, -1}, TT[4] = {-1, -1, -1, -1};
        const ktc_cell_props pp = {a_d, a_rs, 1};
        ktc_kl_params_default(&kp);
        size_t ibad = 99;
        check_status("simonin_kl_array_status",
                     ktc_simonin_kl_array(&kp, 1.0, 0.027, 4, a_rg, &pp, a_y, a_k, a_eps, a_T, a_b, a_s, K12, TT, &ibad),
                     KTC_OK);
        int same = 1;
        for (int i = 0; i < 2; ++i) {
            double li, tLi, t12xi, v, w;
            ktc_mixing_length_nikuradse(fmin(a_y[i], 0.027), 0.027, &li);
            ktc_kl_lagrangian_time(&kp, li, a_k[i], &tLi);
            ktc_relaxation_time(rs, beta / eps, &t12xi);
            ktc_simonin_covariance(rg, rs, a_k[i], tLi, eps, T, t12xi, slip2, 1.0, &v, &w);
            same = same && K12[i] == v && TT[i] == w && v > 0.0;
        }
        check_true("simonin_kl_array_bitwise_point_form", same);
        check_true("simonin_kl_array_no_k_no_drag", K12[2] == 0.0 && TT[2] == 0.0 && K12[3] == 0.0 && TT[3] == 0.0);
        a_k[1] = 0.3;
        a_y[3] = 0.0;
        a_b[3] = beta;
        ktc_simonin_kl_array(&kp, 1.0, 0.027, 4, a_rg, &pp, a_y, a_k, a_eps, a_T, a_b, a_s, K12, TT, &ibad);
        check_true("simonin_kl_array_wall_face", K12[3] < 1e-12 * K12[0] && TT[3] < 1e-12 * TT[0] && K12[0] > 0.0);
        a_k[1] = -0.1;
        check_status("simonin_kl_array_negative_k",
                     ktc_simonin_kl_array(&kp, 1.0, 0.027, 4, a_rg, &pp, a_y, a_k, a_eps, a_T, a_b, a_s, K12, TT, &ibad),
                     KTC_EPARAM);
        check_true("simonin_kl_array_ibad", ibad == 1);
        check_status("simonin_kl_array_null_k",
                     ktc_simonin_kl_array(&kp, 1.0, 0.027, 4, a_rg, &pp, a_y, NULL, a_eps, a_T, a_b, a_s, K12, TT, &ibad),
                     KTC_EARG);
        check_status("simonin_kl_array_null_params",
                     ktc_simonin_kl_array(NULL, 1.0, 0.027, 4, a_rg, &pp, a_y, a_k, a_eps, a_T, a_b, a_s, K12, TT, &ibad),
                     KTC_EARG);

        /* (A3), (A7) with the covariance */
        ktc_pl_params plp;
        ktc_pl_params_default(&plp);
        ktc_pl_foam_options o;
        ktc_pl_foam_options_default(&o);
        double ce[2] = {0.012, 0.05}, cT[2] = {0.03, 0.4}, cg[2] = {1.1, 1.6}, cb[2] = {900.0, 3000.0};
        double ck[2] = {0.02, 0.1}, ct[2] = {0.004, 0.01}, nu0[2], ka0[2], nu1[2], ka1[2], nu2[2], ka2[2];
        const ktc_cell_props *ppl = &(ktc_cell_props){&plp.d, &plp.rho_s, 0};
        ktc_pl_foam_opts_array(&plp, ppl, &o, 2, ce, cT, cg, cb, &(ktc_pl_foam_fields){nu0, ka0, NULL, NULL, NULL, NULL}, NULL);
        ktc_pl_foam_cov_array(&plp, ppl, &o, 2, ce, cT, cg, cb, NULL, NULL,
                              &(ktc_pl_foam_fields){nu1, ka1, NULL, NULL, NULL, NULL}, NULL);
        check_true("pl_cov_without_covariance_bitwise", nu0[0] == nu1[0] && nu0[1] == nu1[1] && ka0[0] == ka1[0] &&
                                                           ka0[1] == ka1[1]);
        check_status("pl_cov_status",
                     ktc_pl_foam_cov_array(&plp, ppl, &o, 2, ce, cT, cg, cb, ck, ct,
                                           &(ktc_pl_foam_fields){nu2, ka2, NULL, NULL, NULL, NULL}, NULL),
                     KTC_OK);
        int agree = 1;
        for (int i = 0; i < 2; ++i) {
            ktc_pl_result r;
            ktc_pl_transport(&plp, ce[i], cT[i], cg[i], cb[i] / (ce[i] * plp.rho_s), ck[i], ct[i], &r);
            agree = agree && nu2[i] == ce[i] * (r.nu_t + r.nu_c) && ka2[i] == ktc_pl_conductivity(ce[i], plp.rho_s, r.kappa_t + r.kappa_c) &&
                    nu2[i] > nu0[i] && ka2[i] > ka0[i];
        }
        check_true("pl_cov_as_pl_transport_and_larger", agree);
        check_status("pl_cov_one_null",
                     ktc_pl_foam_cov_array(&plp, ppl, &o, 2, ce, cT, cg, cb, ck, NULL,
                                           &(ktc_pl_foam_fields){nu2, ka2, NULL, NULL, NULL, NULL}, NULL),
                     KTC_EARG);
    }
    /* Cao & Ahmadi as MFiX writes it, against the formulas written out here */
    {
        double mu = -1, ka = -1, pc = -1, S = -1, cm = -1;
        check_status("ahmadi_status", ktc_ahmadi_transport(0.03, 0.05, 1.1, 120e-6, 2400, 0.95, 0.64, 0.02, 0.3, &mu, &ka, &pc), KTC_OK);
        check_rel("ahmadi_mu_s", mu, 0.0064715297974275703, 1e-14);
        check_rel("ahmadi_kappa_s", ka, 0.017042404733038231, 1e-14);
        check_rel("ahmadi_pressure_coeff", pc, 85.01400000000001, 1e-14);
        ktc_ahmadi_source(500, 0.4, 0.02, 0.3, &S);
        check_rel("ahmadi_source", S, 25, 1e-14);
        ktc_ahmadi_cmu(0.09, 0.03, 0.64, 0.02, 0.3, &cm);
        check_rel("ahmadi_cmu", cm, 0.089861168772305364, 1e-14);
        check_status("ahmadi_bad_eps", ktc_ahmadi_transport(0.0, 0.05, 1.1, 120e-6, 2400, 0.95, 0.64, 0.02, 0.3, &mu, &ka, &pc), KTC_EEPS);
        check_status("ahmadi_bad_T", ktc_ahmadi_transport(0.03, -1, 1.1, 120e-6, 2400, 0.95, 0.64, 0.02, 0.3, &mu, &ka, &pc), KTC_ETEMP);
        ktc_ahmadi_transport(0.7, 0.05, 1.1, 120e-6, 2400, 0.95, 0.64, 0.02, 0.3, &mu, NULL, NULL);
        check_rel("ahmadi_fA_1_above_packing", mu, 0.1045 * (1 / 1.1 + 3.2 * 0.7 + 12.1824 * 1.1 * 0.49) * 120e-6 * 2400 * sqrt(0.05), 1e-14);
        ktc_ahmadi_source(500, 0.4, 0.0, 0.3, &S);
        check_rel("ahmadi_source_no_eddies", S, 0.0, 0);
    }
    /* Lun et al. (1984) as MFiX writes it (GT_PDE_LUN, SWITCH = 1, ALPHA = 1.6):
     * the references are MFiX's expressions as written (mu* = rho_s eps g0 T mu
     * / (rho_s eps g0 T + 2 beta mu/(rho_s eps)), K* with 1.2), evaluated in
     * Python at eps 0.03, T 0.05, g0 1.1, d 120 um, rho_s 2400, e 0.95, beta 500 */
    {
        double mu = -1, ka = -1, mb = -1, S = -1, S2 = -1;
        check_status("lun1984_status", ktc_lun1984_transport(0.03, 0.05, 1.1, 120e-6, 2400, 0.95, KTC_LUN1984_ALPHA_MFIX, 500, &mu, &ka, &mb), KTC_OK);
        check_rel("lun1984_mu_s", mu, 0.007069839503029522, 1e-14);
        check_rel("lun1984_kappa_s", ka, 0.020902515643251348, 1e-14);
        check_rel("lun1984_mu_b", mb, 9.591940595711843e-05, 1e-14);
        /* against Peirano-Leckner with k12 = 0: alpha = 1 and no gas, the same;
         * with gas the conductivity is the same with 1/t12_x = beta/(eps rho_s),
         * the viscosity with 1/t12_x = eta (2 - eta) beta/(eps rho_s) */
        ktc_pl_params pl = {120e-6, 2400, 0.95, 0.0, KTC_FREE_PATH_DILUTE};
        const double eps = 0.03, T = 0.05, g0 = 1.1, eta = 0.975, beta = 500;
        ktc_pl_transport(&pl, eps, T, g0, 0.0, 0.0, 0.0, &r);
        ktc_lun1984_transport(eps, T, g0, 120e-6, 2400, 0.95, 1.0, 0.0, &mu, &ka, &mb);
        check_rel("lun1984_is_pl_no_gas_mu_s", mu, eps * 2400 * (r.nu_t + r.nu_c), 1e-13);
        check_rel("lun1984_is_pl_no_gas_kappa_s", ka, ktc_pl_conductivity(eps, 2400, r.kappa_t + r.kappa_c), 1e-13);
        check_rel("lun1984_eta_mu_b_is_pl_zeta", eta * mb, r.zeta, 1e-13);
        const double kt0 = r.kappa_t;
        ktc_lun1984_transport(eps, T, g0, 120e-6, 2400, 0.95, 1.0, beta, &mu, &ka, &mb);
        ktc_pl_transport(&pl, eps, T, g0, beta / (eps * 2400), 0.0, 0.0, &r);
        /* with gas the kinetic parts are PL's at 1/t12_x = beta/(eps rho_s); MFiX
         * also reduces the purely collisional 4 eta eps^2 rho_s g0 d sqrt(T/pi)
         * by the same factor K* / K = kappa_t(gas)/kappa_t(no gas), PL does not */
        const double kcoll = 4 * eta * eps * eps * 2400 * g0 * 120e-6 * sqrt(T / M_PI);
        check_rel("lun1984_is_pl_gas_kappa_s_but_collisional_reduced", ka,
                  ktc_pl_conductivity(eps, 2400, r.kappa_t + r.kappa_c) - kcoll * (1 - r.kappa_t / kt0), 1e-13);
        const double mu_pl = eps * 2400 * (r.nu_t + r.nu_c);
        check_true("lun1984_gas_mu_s_differs_from_pl", fabs(mu / mu_pl - 1) > 1e-6);
        ktc_pl_transport(&pl, eps, T, g0, eta * (2 - eta) * beta / (eps * 2400), 0.0, 0.0, &r);
        check_rel("lun1984_is_pl_gas_mu_s_with_eta_2_minus_eta", mu, eps * 2400 * (r.nu_t + r.nu_c), 1e-13);
        double mu16;
        ktc_lun1984_transport(eps, T, g0, 120e-6, 2400, 0.95, 1.6, beta, &mu16, NULL, NULL);
        check_rel("lun1984_alpha_factor_1.2", mu16, 1.2 * mu, 1e-14);
        ktc_lun1984_transport(eps, 0.0, g0, 120e-6, 2400, 0.95, 1.6, beta, &mu, &ka, NULL);
        check_rel("lun1984_T0_mu", mu, 0.0, 0);
        check_rel("lun1984_T0_kappa", ka, 0.0, 0);
        check_status("lun1984_bad_eps", ktc_lun1984_transport(0.0, T, g0, 120e-6, 2400, 0.95, 1.6, beta, &mu, &ka, NULL), KTC_EEPS);
        check_status("lun1984_bad_beta", ktc_lun1984_transport(eps, T, g0, 120e-6, 2400, 0.95, 1.6, -1, &mu, &ka, NULL), KTC_EPARAM);
        check_status("lun1984_bad_T", ktc_lun1984_transport(eps, -1, g0, 120e-6, 2400, 0.95, 1.6, beta, &mu, &ka, NULL), KTC_ETEMP);
        /* Koch & Sangani as MFiX writes it: 81 eps (mu_g |u_r|)^2/(g0 d^3 rho_s sqrt(pi) sqrt(T)) */
        check_status("koch_sangani_status", ktc_koch_sangani_source(eps, g0, 1.8e-5, 120e-6, 2400, 0.25, T, &S), KTC_OK);
        check_rel("koch_sangani_source", S, 0.1088638499380147, 1e-14);
        /* = the Koch form of ktc_gas_source (laminar mu, no 8T/pi) over g0 */
        ktc_gas_source_params gp;
        ktc_gas_source_params_default(&gp);
        gp.form = KTC_SOURCE_KOCH;
        gp.fluctuations = 0;
        ktc_gas_source(&gp, eps, 1.8e-5, 2400, 120e-6, 0.25, T, &S2, NULL);
        check_rel("koch_sangani_is_koch_over_g0", S, S2 / g0, 1e-14);
        check_status("koch_sangani_T0", ktc_koch_sangani_source(eps, g0, 1.8e-5, 120e-6, 2400, 0.25, 0.0, &S), KTC_ETEMP);
        check_status("koch_sangani_bad_g0", ktc_koch_sangani_source(eps, 0.0, 1.8e-5, 120e-6, 2400, 0.25, T, &S), KTC_EPARAM);
    }
    return ktc_test_done();
}
