/* Tests of ktc/regime.h (time scales, Stokes and Reynolds numbers, stress
 * ratios, energy shares) and of ktc_pl_foam_opts_array (the reduced models'
 * options of ktc_pl_foam_array, KTC_PP((the reduced models'
 * options of ktc_pl_foam_array)->d, (the reduced models'
 * options of ktc_pl_foam_array)->rho_s)). Values are hand-computed; the error paths
 * run with FE_INVALID, FE_DIVBYZERO and FE_OVERFLOW trapped, as in OpenFOAM. */
#define _GNU_SOURCE
#include <fenv.h>
#include "ktc_test.h"

static void time_scales(void)
{
    double t = -1;
    check_status("time_scale_status", ktc_time_scale(4.0, 0.0, &t), KTC_OK);
    check_rel("time_scale_inverse", t, 0.25, 0);
    ktc_time_scale(0.2, 10.0, &t);
    check_rel("time_scale_below_cap", t, 5.0, 0);
    ktc_time_scale(0.05, 10.0, &t);
    check_rel("time_scale_capped", t, 10.0, 0);
    ktc_time_scale(0.0, 10.0, &t);
    check_rel("time_scale_zero_rate_capped", t, 10.0, 0);
    check_status("time_scale_zero_rate_uncapped", ktc_time_scale(0.0, 0.0, &t), KTC_ESINGULAR);
    check_status("time_scale_negative_rate", ktc_time_scale(-1.0, 0.0, &t), KTC_EPARAM);
    check_status("time_scale_nan_rate", ktc_time_scale(NAN, 0.0, &t), KTC_ENAN);
    check_status("time_scale_negative_cap", ktc_time_scale(1.0, -1.0, &t), KTC_EPARAM);
    check_status("time_scale_subnormal_cap", ktc_time_scale(1.0, 1e-310, &t), KTC_EPARAM);
    check_status("time_scale_inf_cap", ktc_time_scale(1.0, INFINITY, &t), KTC_ENAN);
    check_status("time_scale_overflow", ktc_time_scale(1e-310, 0.0, &t), KTC_ERANGE);
    check_status("time_scale_null_output", ktc_time_scale(2.0, 0.0, NULL), KTC_OK);

    /* eddy time 1/|dV/dr| */
    ktc_eddy_time(250.0, 0.0, &t);
    check_rel("eddy_time", t, 4e-3, 0);
    check_status("eddy_time_zero_shear", ktc_eddy_time(0.0, 0.0, &t), KTC_ESINGULAR);
    ktc_eddy_time(0.0, 1e15, &t);
    check_rel("eddy_time_zero_shear_capped", t, 1e15, 0);

    /* t12_x = rho_s / (beta/eps), (A4): 2540 / 1.27e5 = 0.02 s */
    check_status("relaxation_time_status", ktc_relaxation_time(2540, 1.27e5, &t), KTC_OK);
    check_rel("relaxation_time_A4", t, 0.02, 1e-15);
    {
        /* with the Wen-Yu drag: t12_x = eps rho_s / beta */
        double beta, bpe;
        ktc_drag_wenyu(0.05, 1.2, 1.8e-5, 129e-6, 0.8, &beta, &bpe);
        ktc_relaxation_time(2540, bpe, &t);
        check_rel("relaxation_time_eps_rho_over_beta", t, 0.05 * 2540 / beta, 1e-14);
    }
    check_status("relaxation_time_no_gas", ktc_relaxation_time(2540, 0.0, &t), KTC_ESINGULAR);
    check_status("relaxation_time_rho", ktc_relaxation_time(0.0, 1.0, &t), KTC_EDENS);
    check_status("relaxation_time_negative", ktc_relaxation_time(2540, -1.0, &t), KTC_EPARAM);
    check_status("relaxation_time_overflow", ktc_relaxation_time(1e10, 1e-300, &t), KTC_ERANGE);

    /* t2_c from (A5): 1/t2_c = 24 eps g0 sqrt(T/pi)/d */
    {
        ktc_pl_params p;
        ktc_pl_params_default(&p);
        ktc_pl_result r;
        ktc_pl_transport(&p, 0.05, 0.1, 1.2, 0.0, 0.0, 0.0, &r);
        ktc_time_scale(r.inv_t2c, 0.0, &t);
        check_rel("collision_time_A5", t, 129e-6 / (24 * 0.05 * 1.2 * sqrt(0.1 / M_PI)), 1e-14);
    }
}

static void numbers(void)
{
    double v = -1;
    check_status("stokes_status", ktc_stokes_number(0.02, 0.005, &v), KTC_OK);
    check_rel("stokes_t12x_over_teddy", v, 4.0, 1e-15);
    check_status("stokes_zero_teddy", ktc_stokes_number(0.02, 0.0, &v), KTC_EPARAM);
    check_status("stokes_negative_t12x", ktc_stokes_number(-0.02, 1.0, &v), KTC_EPARAM);
    check_status("stokes_overflow", ktc_stokes_number(1e300, 1e-300, &v), KTC_ERANGE);

    /* (1 - 0.01) 1.2 0.8 129e-6 / 1.8e-5 = 6.8112 */
    check_status("reynolds_status", ktc_particle_reynolds(0.01, 1.2, 1.8e-5, 129e-6, 0.8, &v),
                 KTC_OK);
    check_rel("reynolds_value", v, 6.8112, 1e-14);
    ktc_particle_reynolds(0.0, 1.2, 1.8e-5, 129e-6, 0.0, &v);
    check_true("reynolds_no_slip_zero", v == 0.0);
    check_status("reynolds_eps_one", ktc_particle_reynolds(1.0, 1.2, 1.8e-5, 129e-6, 0.8, &v),
                 KTC_EEPS);
    check_status("reynolds_mu_zero", ktc_particle_reynolds(0.1, 1.2, 0.0, 129e-6, 0.8, &v),
                 KTC_EDENS);
    check_status("reynolds_rho_zero", ktc_particle_reynolds(0.1, 0.0, 1.8e-5, 129e-6, 0.8, &v),
                 KTC_EDENS);
    check_status("reynolds_d_zero", ktc_particle_reynolds(0.1, 1.2, 1.8e-5, 0.0, 0.8, &v),
                 KTC_EDIAM);
    check_status("reynolds_negative_slip", ktc_particle_reynolds(0.1, 1.2, 1.8e-5, 1e-4, -1, &v),
                 KTC_EPARAM);
    check_status("reynolds_overflow",
                 ktc_particle_reynolds(0.0, DBL_MAX, 1e-300, 1.0, DBL_MAX, &v), KTC_ERANGE);

    check_status("coll_ratio_status", ktc_collisional_ratio(0.3, 1.5, &v), KTC_OK);
    check_rel("coll_ratio_value", v, 0.2, 1e-15);
    check_status("coll_ratio_T_zero", ktc_collisional_ratio(0.0, 0.0, &v), KTC_ESINGULAR);
    check_status("coll_ratio_negative", ktc_collisional_ratio(-1.0, 1.0, &v), KTC_EPARAM);
    check_status("coll_ratio_overflow", ktc_collisional_ratio(1e300, 1e-300, &v), KTC_ERANGE);
    {
        /* the ratio of (A2) to (A3) at a dilute-riser point */
        ktc_pl_params p;
        ktc_pl_params_default(&p);
        ktc_pl_result r;
        ktc_pl_transport(&p, 0.05, 0.1, 1.2, 50.0, 0.0, 0.0, &r);
        ktc_collisional_ratio(r.nu_c, r.nu_t, &v);
        check_rel("coll_ratio_A2_over_A3", v, r.nu_c / r.nu_t, 0);
    }

    check_status("coll_share_status", ktc_collisional_share(1.0, 3.0, &v), KTC_OK);
    check_rel("coll_share_value", v, 0.25, 0);
    check_status("coll_share_zero", ktc_collisional_share(0.0, 0.0, &v), KTC_ESINGULAR);
    check_status("coll_share_overflow", ktc_collisional_share(DBL_MAX, DBL_MAX, &v), KTC_ERANGE);

    /* e = 1: B = 0.8; 20 / (20 + 80) = 0.2. e = 0.98: B = 0.79992 */
    check_status("gas_share_status", ktc_gas_stress_share(1.0, 10.0, 100.0, &v), KTC_OK);
    check_rel("gas_share_e1", v, 0.2, 1e-15);
    ktc_gas_stress_share(0.98, 10.0, 100.0, &v);
    check_rel("gas_share_e098", v, 20.0 / 99.992, 1e-15);
    ktc_gas_stress_share(0.98, 0.0, 100.0, &v);
    check_true("gas_share_no_gas_zero", v == 0.0);
    ktc_gas_stress_share(0.98, 10.0, 0.0, &v);
    check_true("gas_share_no_collisions_one", v == 1.0);
    check_status("gas_share_both_zero", ktc_gas_stress_share(0.98, 0.0, 0.0, &v), KTC_ESINGULAR);
    check_status("gas_share_e0", ktc_gas_stress_share(0.0, 1.0, 1.0, &v), KTC_EREST);
    check_status("gas_share_overflow", ktc_gas_stress_share(0.9, DBL_MAX, 1.0, &v), KTC_ERANGE);

    check_status("t2c_t12x_status", ktc_collision_relaxation_ratio(1e-3, 0.02, &v), KTC_OK);
    check_rel("t2c_t12x_value", v, 0.05, 1e-15);
    check_status("t2c_t12x_zero_t12x", ktc_collision_relaxation_ratio(1e-3, 0.0, &v), KTC_EPARAM);
}

static void shares(void)
{
    const ktc_energy_terms t = {6.0, 2.0, -1.0, 0.5, -3.0, -0.5};
    ktc_energy_terms s, g;
    check_status("shares_status", ktc_energy_shares(&t, &s, &g), KTC_OK);
    check_rel("share_production", s.production, 6.0 / 13.0, 1e-15);
    check_rel("share_source", s.source, 2.0 / 13.0, 1e-15);
    check_rel("share_conduction", s.conduction, 1.0 / 13.0, 1e-15);
    check_rel("share_pressure_work", s.pressure_work, 0.5 / 13.0, 1e-15);
    check_rel("share_diss_coll", s.diss_coll, 3.0 / 13.0, 1e-15);
    check_rel("share_diss_drag", s.diss_drag, 0.5 / 13.0, 1e-15);
    check_rel("shares_sum_one",
              s.production + s.source + s.conduction + s.pressure_work + s.diss_coll + s.diss_drag,
              1.0, 1e-15);
    check_rel("gain_share_production", g.production, 6.0 / 8.5, 1e-15);
    check_rel("gain_share_source", g.source, 2.0 / 8.5, 1e-15);
    check_rel("gain_share_pressure_work", g.pressure_work, 0.5 / 8.5, 1e-15);
    check_true("gain_share_sinks_zero", g.conduction == 0 && g.diss_coll == 0 && g.diss_drag == 0);
    /* magnitudes give the same shares of all terms */
    const ktc_energy_terms m = {6.0, 2.0, 1.0, 0.5, 3.0, 0.5};
    ktc_energy_terms sm;
    ktc_energy_shares(&m, &sm, NULL);
    check_true("shares_sign_independent", memcmp(&sm, &s, sizeof s) == 0);
    const ktc_energy_terms z = {0, 0, 0, 0, 0, 0};
    check_status("shares_empty_status", ktc_energy_shares(&z, &s, &g), KTC_OK);
    check_true("shares_empty_zero", s.production == 0 && s.diss_drag == 0 && g.source == 0);
    const ktc_energy_terms bad = {1.0, NAN, 0, 0, 0, 0};
    check_status("shares_nan", ktc_energy_shares(&bad, &s, NULL), KTC_ENAN);
    check_status("shares_null", ktc_energy_shares(NULL, &s, NULL), KTC_EARG);
    const ktc_energy_terms big = {DBL_MAX, DBL_MAX, 0, 0, 0, 0};
    check_status("shares_overflow", ktc_energy_shares(&big, &s, NULL), KTC_ERANGE);
    ktc_energy_terms arr[3] = {t, m, bad}, out[3];
    size_t ib = 99;
    check_status("shares_array_bad_cell", ktc_energy_shares_array(3, arr, out, NULL, &ib), KTC_ENAN);
    check_true("shares_array_ibad", ib == 2);
    check_true("shares_array_bits", ktc_energy_shares_array(2, arr, out, NULL, NULL) == KTC_OK &&
                                        memcmp(&out[1], &sm, sizeof sm) == 0);
}

static void arrays(void)
{
    enum { N = 4 };
    const double rate[N] = {4.0, 0.0, 1e-3, 250.0};
    double t[N], ts;
    size_t ib = 99;
    check_status("time_scale_array_capped", ktc_time_scale_array(N, rate, 100.0, t, &ib), KTC_OK);
    ktc_time_scale(rate[3], 100.0, &ts);
    check_bits("time_scale_array_bits", &t[3], &ts, 1);
    check_true("time_scale_array_cap_cells", t[1] == 100.0 && t[2] == 100.0);
    check_status("time_scale_array_uncapped", ktc_time_scale_array(N, rate, 0.0, t, &ib),
                 KTC_ESINGULAR);
    check_true("time_scale_array_ibad", ib == 1);
    check_status("time_scale_array_null", ktc_time_scale_array(N, NULL, 0.0, t, &ib), KTC_EARG);
    check_status("time_scale_array_n0", ktc_time_scale_array(0, NULL, 0.0, NULL, NULL), KTC_OK);

    const double bpe[N] = {1.27e5, 2e4, 5e5, 1e3};
    double t12[N], te[N], St[N];
    ktc_relaxation_time_array(N, KTC_PP_RHO(2540), bpe, t12, NULL);
    ktc_eddy_time_array(N, rate, 1e15, te, NULL);
    check_status("stokes_array_status", ktc_stokes_number_array(N, t12, te, St, &ib), KTC_OK);
    int ok = 1;
    for (int i = 0; i < N; ++i) {
        double tt, e, s;
        ktc_relaxation_time(2540, bpe[i], &tt);
        ktc_eddy_time(rate[i], 1e15, &e);
        ktc_stokes_number(tt, e, &s);
        ok &= memcmp(&s, &St[i], sizeof s) == 0 && St[i] == t12[i] / te[i];
    }
    check_true("stokes_array_bits_and_quotient", ok);

    const double eps[N] = {0.01, 0.05, 0.3, 0.7}, rg[N] = {1.2, 1.2, 1.1, 1.0},
                 mu[N] = {1.8e-5, 1.8e-5, 1.9e-5, 2e-5}, ur[N] = {0.8, 0.5, 0.1, 0.0};
    double re[N], rs;
    check_status("reynolds_array_status", ktc_particle_reynolds_array(N, eps, rg, mu, KTC_PP_D(129e-6), ur, re, &ib),
                 KTC_OK);
    ktc_particle_reynolds(eps[2], rg[2], mu[2], 129e-6, ur[2], &rs);
    check_bits("reynolds_array_bits", &re[2], &rs, 1);
    const double epsbad[N] = {0.01, 0.05, 1.0, 0.7};
    check_status("reynolds_array_bad", ktc_particle_reynolds_array(N, epsbad, rg, mu, KTC_PP_D(129e-6), ur, re, &ib),
                 KTC_EEPS);
    check_true("reynolds_array_ibad", ib == 2);

    const double nuc[N] = {0.3, 0.0, 1.0, 0.0}, nut[N] = {1.5, 1.0, 4.0, 0.0};
    double cr[N];
    check_status("coll_ratio_array_T_zero", ktc_collisional_ratio_array(N, nuc, nut, cr, &ib),
                 KTC_ESINGULAR);
    check_true("coll_ratio_array_ibad", ib == 3 && cr[2] == 0.25);
}

static void pl_options(void)
{
    enum { N = 3 };
    ktc_pl_params p;
    ktc_pl_params_default(&p);
    const double eps[N] = {0.01, 0.05, 0.2}, T[N] = {0.05, 0.1, 0.3}, g0[N] = {1.03, 1.2, 2.1},
                 beta[N] = {300.0, 5000.0, 4e4};
    double nu0[N], ka0[N], it0[N], nu[N], ka[N], it[N], nut[N], nuc[N], i2c[N];
    ktc_pl_foam_options o;
    ktc_pl_foam_options_default(&o);
    check_true("pl_options_default",
               o.gas_in_stresses == 1 && o.collisional == 1 && o.eps_floor == 0.0);
    o.eps_floor = 1e-6;
    ktc_pl_foam_array(&p, KTC_PP(p.d, p.rho_s), N, eps, T, g0, beta, 1e-6, nu0, ka0, it0, NULL);
    check_status("pl_options_full_status",
                 ktc_pl_foam_opts_array(&p, KTC_PP(p.d, p.rho_s), &o, N, eps, T, g0, beta, &(ktc_pl_foam_fields){nu, ka, it, nut, nuc, i2c}, NULL),
                 KTC_OK);
    check_bits("pl_options_full_nu_bits", nu, nu0, N);
    check_bits("pl_options_full_kappa_bits", ka, ka0, N);
    check_bits("pl_options_full_inv_t12x_bits", it, it0, N);
    int ok = 1;
    for (int i = 0; i < N; ++i) {
        ktc_pl_result r;
        ktc_pl_transport(&p, eps[i], T[i], g0[i], beta[i] / (eps[i] * p.rho_s), 0, 0, &r);
        ok &= nut[i] == r.nu_t && nuc[i] == r.nu_c && i2c[i] == r.inv_t2c &&
              it[i] == beta[i] / (eps[i] * p.rho_s);
    }
    check_true("pl_options_parts_equal_pl_transport", ok);

    /* kineticStresses: nu = eps nu_t, kappa = 1.5 eps rho_s kappa_t, nu_c reported 0 */
    o.collisional = 0;
    ktc_pl_foam_opts_array(&p, KTC_PP(p.d, p.rho_s), &o, N, eps, T, g0, beta, &(ktc_pl_foam_fields){nu, ka, it, nut, nuc, NULL}, NULL);
    ok = 1;
    for (int i = 0; i < N; ++i) {
        ktc_pl_result r;
        ktc_pl_transport(&p, eps[i], T[i], g0[i], it[i], 0, 0, &r);
        ok &= nu[i] == eps[i] * r.nu_t && ka[i] == 1.5 * eps[i] * p.rho_s * r.kappa_t &&
              nuc[i] == 0.0 && nu[i] < nu0[i] && ka[i] < ka0[i];
    }
    check_true("pl_options_kinetic_only", ok);

    /* jenkinsRichman: the stresses as with beta = NULL, inv_t12x still the drag's */
    o.collisional = 1;
    o.gas_in_stresses = 0;
    ktc_pl_foam_array(&p, KTC_PP(p.d, p.rho_s), N, eps, T, g0, NULL, 1e-6, nu0, ka0, NULL, NULL);
    ktc_pl_foam_opts_array(&p, KTC_PP(p.d, p.rho_s), &o, N, eps, T, g0, beta, &(ktc_pl_foam_fields){nu, ka, it, NULL, NULL, NULL}, NULL);
    check_bits("pl_options_jr_nu_bits", nu, nu0, N);
    check_bits("pl_options_jr_kappa_bits", ka, ka0, N);
    check_bits("pl_options_jr_inv_t12x_drag", it, it0, N);

    size_t ib = 99;
    check_status("pl_options_null", ktc_pl_foam_opts_array(&p, KTC_PP(p.d, p.rho_s), NULL, N, eps, T, g0, beta, &(ktc_pl_foam_fields){nu, ka, it, NULL, NULL, NULL}, &ib),
                 KTC_EARG);
    const double Tbad[N] = {0.05, -1.0, 0.3};
    check_status("pl_options_bad_T", ktc_pl_foam_opts_array(&p, KTC_PP(p.d, p.rho_s), &o, N, eps, Tbad, g0, beta, &(ktc_pl_foam_fields){nu, ka, it, NULL, NULL, NULL}, &ib),
                 KTC_ETEMP);
    check_true("pl_options_bad_T_ibad", ib == 1);
}

/* the Schiller-Naumann force balance of a single sphere, written out here
 * independently of the library: (rho_s - rho_g) g d^2 / (18 mu) = v (1 +
 * 0.15 Re^0.687) (Re < 1000), Re = rho_g v d / mu; relative residual */
static double sn_balance(double rho_g, double mu, double d, double rho_s, double g, double v)
{
    const double Re = rho_g * v * d / mu;
    const double lhs = (rho_s - rho_g) * g * d * d / (18.0 * mu);
    const double rhs = Re < 1000 ? v * (1.0 + 0.15 * pow(Re, 0.687)) : v * 0.44 * Re / 24.0;
    return fabs(lhs - rhs) / lhs;
}

static void validity(void)
{
    double vt = -1;
    /* the paper's glass beads, 129 um: about 0.8 m/s (model notes) */
    check_status("terminal_velocity_status", ktc_terminal_velocity(KTC_DRAG_WEN_YU, 1.2, 1.8e-5, 129e-6, 2540, 9.81, &vt), KTC_OK);
    check_true("terminal_velocity_paper_beads_near_0.8", vt > 0.7 && vt < 0.9);
    check_true("terminal_velocity_force_balance_129um", sn_balance(1.2, 1.8e-5, 129e-6, 2540, 9.81, vt) < 1e-10);
    ktc_terminal_velocity(KTC_DRAG_WEN_YU, 1.2, 1.8e-5, 300e-6, 2500, 9.81, &vt);
    check_true("terminal_velocity_force_balance_300um", sn_balance(1.2, 1.8e-5, 300e-6, 2500, 9.81, vt) < 1e-10);
    /* Stokes limit, 10 um: v = (rho_s - rho_g) g d^2 / (18 mu) within 0.5 % */
    ktc_terminal_velocity(KTC_DRAG_WEN_YU, 1.2, 1.8e-5, 10e-6, 2540, 9.81, &vt);
    check_rel("terminal_velocity_stokes_limit", vt, 2538.8 * 9.81 * 1e-10 / (18 * 1.8e-5), 5e-3);
    /* Newton regime, 5 mm: v = sqrt((4/3) g d (rho_s - rho_g) / (0.44 rho_g)) */
    ktc_terminal_velocity(KTC_DRAG_WEN_YU, 1.2, 1.8e-5, 5e-3, 2540, 9.81, &vt);
    check_rel("terminal_velocity_newton_regime", vt, sqrt(4.0 / 3.0 * 9.81 * 5e-3 * 2538.8 / (0.44 * 1.2)), 1e-10);
    check_status("terminal_velocity_no_gravity", ktc_terminal_velocity(KTC_DRAG_WEN_YU, 1.2, 1.8e-5, 1e-4, 2540, 0.0, &vt), KTC_OK);
    check_rel("terminal_velocity_no_gravity_zero", vt, 0.0, 0);
    check_status("terminal_velocity_light_particle", ktc_terminal_velocity(KTC_DRAG_WEN_YU, 1.2, 1.8e-5, 1e-4, 1.0, 9.81, &vt), KTC_EDENS);
    check_status("terminal_velocity_bad_d", ktc_terminal_velocity(KTC_DRAG_WEN_YU, 1.2, 1.8e-5, 0.0, 2540, 9.81, &vt), KTC_EDIAM);
    check_status("terminal_velocity_nan", ktc_terminal_velocity(KTC_DRAG_WEN_YU, NAN, 1.8e-5, 1e-4, 2540, 9.81, &vt), KTC_ENAN);
    check_status("terminal_velocity_bad_model", ktc_terminal_velocity((ktc_drag_model)7, 1.2, 1.8e-5, 1e-4, 2540, 9.81, &vt),
                 KTC_EMODEL);
    /* Gidaspow is Wen & Yu at eps -> 0; Syamlal-O'Brien is Dalla Valle's C_D there:
     * (4/3) g d (rho_s - rho_g) / rho_g = C_D v^2, written out here */
    double vg = -1, vso = -1;
    ktc_terminal_velocity(KTC_DRAG_WEN_YU, 1.2, 1.8e-5, 129e-6, 2540, 9.81, &vt);
    ktc_terminal_velocity(KTC_DRAG_GIDASPOW, 1.2, 1.8e-5, 129e-6, 2540, 9.81, &vg);
    check_rel("terminal_velocity_gidaspow_is_wenyu_dilute", vg, vt, 0);
    ktc_terminal_velocity(KTC_DRAG_SYAMLAL_OBRIEN, 1.2, 1.8e-5, 129e-6, 2540, 9.81, &vso);
    {
        const double Re = 1.2 * vso * 129e-6 / 1.8e-5, cd = pow(0.63 + 4.8 / sqrt(Re), 2);
        check_rel("terminal_velocity_syamlal_obrien_dalla_valle", cd * vso * vso,
                  4.0 / 3.0 * 9.81 * 129e-6 * 2538.8 / 1.2, 1e-10);
    }
    double l = -1;
    check_status("mean_free_path_status", ktc_mean_free_path(0.01, 129e-6, &l), KTC_OK);
    check_rel("mean_free_path_value", l, 129e-6 / (6 * sqrt(2.0) * 0.01), 1e-15);
    check_status("mean_free_path_zero_eps", ktc_mean_free_path(0.0, 129e-6, &l), KTC_ESINGULAR);
    check_status("mean_free_path_bad_eps", ktc_mean_free_path(1.0, 129e-6, &l), KTC_EEPS);
}

int main(void)
{
    ktc_test_suite = "regime";
    feenableexcept(FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW);
    time_scales();
    numbers();
    shares();
    arrays();
    pl_options();
    validity();
    /* reaching this line means no trap fired */
    check_true("no_floating_point_exception", 1);
    return ktc_test_done();
}
