/* Tests of ktc/energy.h: eq. (7), drag dissipation, eqs. (10)-(11), OpenFOAM twins. */
#include "ktc_test.h"

static double S_of(double T, void *v)
{
    const double *a = v;
    ktc_gas_source_params p;
    ktc_gas_source_params_default(&p);
    double S;
    ktc_gas_source(&p, a[0], a[1], 2540, 129e-6, a[2], T, &S, NULL);
    return S;
}

/* eq. (5) terms of one cell: the balance's sum at T (production, source and
 * the state otherwise fixed), for the T-derivative check */
static double balance_sum_of(double T, void *v)
{
    const ktc_energy_state *s0 = v;
    ktc_energy_state s = *s0;
    s.T = T;
    ktc_energy_options o;
    ktc_energy_options_default(&o);
    o.gas_source = 0; /* its derivative is the caller's dsource_dT */
    ktc_particle p;
    ktc_particle_default(&p);
    ktc_energy_balance b;
    ktc_energy_balance_cell(&o, &p, &s, &b);
    return b.sum;
}

/* ktc_energy_balance_cell against the terms written out by hand */
static void test_energy_balance(void)
{
    ktc_particle p;
    ktc_particle_default(&p);
    check_true("balance_particle_default",
               p.d == 129e-6 && p.rho_s == 2540 && p.e == 0.98 && p.eps_max == 0.645);
    ktc_radial_params rp;
    ktc_radial_params_default(&rp);
    double g0, gam, I, J1, Rd, S, dS;
    const double eps = 0.05, T = 0.02, beta = 400.0, W = 12.5, cond = -3.25, pw = 0.75;
    ktc_radial_g0(&rp, eps, &g0, NULL);
    ktc_collisional_dissipation(eps, T, g0, p.rho_s, p.d, p.e, &gam, &I);
    ktc_drag_dissipation(beta, T, &J1, &Rd);
    ktc_gas_source_params sp;
    ktc_gas_source_params_default(&sp);
    ktc_gas_source(&sp, eps, 1.8e-5 + 1e-3, p.rho_s, p.d, 0.64, T, &S, &dS);
    const ktc_energy_state st = {eps, T, g0, beta, W, S, dS, cond, pw, 0.0};
    ktc_energy_options o;
    ktc_energy_options_default(&o);
    check_true("balance_options_default",
               o.shear_production && o.gas_source && o.conduction && o.pressure_work &&
                   o.collisional_dissipation && o.drag_dissipation && !o.clip_production);
    ktc_energy_balance b;
    check_status("balance_status", ktc_energy_balance_cell(&o, &p, &st, &b), KTC_OK);
    /* the hand-written sums, in the order riser1d and foam-wrapper wrote them */
    check_true("balance_production", b.terms.production == W);
    check_true("balance_source", b.terms.source == S);
    check_true("balance_conduction", b.terms.conduction == cond && b.terms.pressure_work == pw);
    check_true("balance_coll", b.terms.diss_coll == -gam * T && b.gamma == gam);
    {
        /* the caller's gamma (ktc_collisional_dissipation at the same state): the same balance, bit for bit */
        ktc_energy_state sg = st;
        sg.gamma = gam;
        ktc_energy_balance bg;
        check_status("balance_given_gamma_status", ktc_energy_balance_cell(&o, &p, &sg, &bg), KTC_OK);
        check_true("balance_given_gamma_same",
                   bg.sum == b.sum && bg.dsum_dT == b.dsum_dT && bg.magnitude == b.magnitude &&
                       bg.terms.diss_coll == b.terms.diss_coll && bg.gamma == b.gamma);
        /* and it is what is used: twice the gamma, twice the collisional term */
        sg.gamma = 2.0 * gam;
        check_status("balance_given_gamma_used", ktc_energy_balance_cell(&o, &p, &sg, &bg), KTC_OK);
        check_true("balance_given_gamma_used_value", bg.terms.diss_coll == -(2.0 * gam) * T);
        sg.gamma = INFINITY;
        check_status("balance_given_gamma_nonfinite", ktc_energy_balance_cell(&o, &p, &sg, &bg), KTC_ENAN);
    }
    check_true("balance_drag", b.terms.diss_drag == -3.0 * beta * T && b.J1 == 3.0 * beta);
    check_true("balance_sum", b.sum == W + S + cond + pw - gam * T - 3.0 * beta * T);
    check_true("balance_magnitude",
               b.magnitude == W + S + fabs(cond) + pw + gam * T + 3.0 * beta * T);
    check_true("balance_dsum", b.dsum_dT == dS - 1.5 * gam - 3.0 * beta);
    check_rel("balance_rate_eq7", b.terms.diss_coll, I, 0.0);
    check_true("balance_rate_drag", b.terms.diss_drag == Rd);
    check_true("balance_not_clipped", !b.production_clipped);
    /* the T-derivative of the local sinks against a finite difference */
    {
        ktc_energy_state s0 = st;
        o.gas_source = 0;
        ktc_energy_balance_cell(&o, &p, &s0, &b);
        check_fd("balance_dsum_fd", balance_sum_of, &s0, T, b.dsum_dT, 1e-6);
        o.gas_source = 1;
    }
    /* riser1d's switches: no conduction, no pressure work in the balance, and
     * each term off in turn gives exactly the sum without it */
    ktc_energy_options r = o;
    r.conduction = r.pressure_work = 0;
    ktc_energy_balance_cell(&r, &p, &st, &b);
    check_true("balance_riser_sum", b.sum == W + S - gam * T - 3.0 * beta * T);
    r.collisional_dissipation = 0;
    ktc_energy_balance_cell(&r, &p, &st, &b);
    check_true("balance_coll_off", b.sum == W + S - 3.0 * beta * T && b.gamma == 0.0 &&
                                       b.terms.diss_coll == 0.0 && b.dterms_dT.diss_coll == 0.0);
    r.drag_dissipation = 0;
    ktc_energy_balance_cell(&r, &p, &st, &b);
    check_true("balance_drag_off", b.sum == W + S && b.J1 == 0.0);
    r.gas_source = 0;
    r.shear_production = 0;
    ktc_energy_balance_cell(&r, &p, &st, &b);
    check_true("balance_all_off", b.sum == 0.0 && b.magnitude == 0.0 && b.dsum_dT == 0.0);
    /* a term switched off is not read: a NaN there is no error */
    {
        ktc_energy_state sn = st;
        sn.source = NAN;
        sn.beta = -1.0;
        check_status("balance_off_not_read", ktc_energy_balance_cell(&r, &p, &sn, &b), KTC_OK);
    }
    /* clipping: foam-wrapper's negative discrete production */
    {
        ktc_energy_options oc = o;
        oc.clip_production = 1;
        ktc_energy_state sn = st;
        sn.shear_work = -1.0;
        ktc_energy_balance_cell(&oc, &p, &sn, &b);
        check_true("balance_clip", b.terms.production == 0.0 && b.production_clipped);
        ktc_energy_balance_cell(&o, &p, &sn, &b);
        check_true("balance_no_clip", b.terms.production == -1.0 && !b.production_clipped);
    }
    /* errors */
    {
        ktc_energy_state sn = st;
        sn.T = -1.0;
        check_status("err_balance_T", ktc_energy_balance_cell(&o, &p, &sn, &b), KTC_ETEMP);
        sn = st;
        sn.beta = -1.0;
        check_status("err_balance_beta", ktc_energy_balance_cell(&o, &p, &sn, &b), KTC_EPARAM);
        sn = st;
        sn.shear_work = INFINITY;
        check_status("err_balance_work", ktc_energy_balance_cell(&o, &p, &sn, &b), KTC_ENAN);
        ktc_particle pb = p;
        pb.d = 0.0;
        check_status("err_balance_d", ktc_energy_balance_cell(&o, &pb, &st, &b), KTC_EDIAM);
        check_status("err_balance_null", ktc_energy_balance_cell(NULL, &p, &st, &b), KTC_EARG);
    }
    /* the array form is the scalar form cell by cell */
    {
        enum { M = 5 };
        double e5[M], T5[M], g5[M], b5[M], W5[M], S5[M];
        double prod[M], src[M], dc[M], dd[M], sum[M], ga[M], j1[M];
        for (int i = 0; i < M; ++i) {
            e5[i] = 0.01 + 0.1 * i;
            T5[i] = 0.001 * (i + 1);
            ktc_radial_g0(&rp, e5[i], g5 + i, NULL);
            b5[i] = 100.0 * (i + 1);
            W5[i] = i == 2 ? -0.5 : 3.0 * i;
            S5[i] = 0.25 * i;
        }
        ktc_energy_options oc = o;
        oc.clip_production = 1;
        const ktc_energy_cells in = {e5, T5, g5, b5, W5, S5, NULL, NULL, NULL};
        const ktc_energy_fields out = {prod, src, NULL, NULL, dc, dd, sum, ga, j1};
        size_t nclip = 0, ib = 99;
        check_status("balance_array", ktc_energy_balance_array(&oc, &p, KTC_PP(p.d, p.rho_s), M, &in, &out, &nclip, &ib),
                     KTC_OK);
        check_true("balance_array_clipped", nclip == 1);
        int same = 1;
        for (int i = 0; i < M; ++i) {
            const ktc_energy_state si = {e5[i], T5[i], g5[i], b5[i], W5[i], S5[i], 0, 0, 0, 0};
            ktc_energy_balance_cell(&oc, &p, &si, &b);
            same &= prod[i] == b.terms.production && src[i] == b.terms.source &&
                    dc[i] == b.terms.diss_coll && dd[i] == b.terms.diss_drag && sum[i] == b.sum &&
                    ga[i] == b.gamma && j1[i] == b.J1;
        }
        check_true("balance_array_equals_scalar", same);
        T5[3] = -1.0;
        check_status("err_balance_array", ktc_energy_balance_array(&oc, &p, KTC_PP(p.d, p.rho_s), M, &in, &out, NULL, &ib),
                     KTC_ETEMP);
        check_true("err_balance_array_index", ib == 3);
        const ktc_energy_cells nobeta = {e5, T5, g5, NULL, W5, S5, NULL, NULL, NULL};
        check_status("err_balance_array_beta",
                     ktc_energy_balance_array(&oc, &p, KTC_PP(p.d, p.rho_s), M, &nobeta, &out, NULL, &ib), KTC_EARG);
    }
}

int main(void)
{
    ktc_test_suite = "energy";
    ktc_radial_params rp;
    ktc_radial_params_default(&rp);
    double g, gam, I;
    ktc_radial_g0(&rp, 0.05, &g, NULL);
    check_status("diss_status", ktc_collisional_dissipation(0.05, 0.01, g, 2540, 129e-6, 0.98, &gam, &I), KTC_OK);
    check_rel("diss_eq7_a", I, -15.03114080966108374, 1e-13);
    check_rel("diss_gamma_times_T", -gam * 0.01, I, 1e-15);
    ktc_radial_g0(&rp, 0.3, &g, NULL);
    ktc_collisional_dissipation(0.3, 0.5, g, 2540, 129e-6, 0.98, NULL, &I);
    check_rel("diss_eq7_b", I, -460706.95326447522383, 1e-13);
    ktc_collisional_dissipation(0.3, 0.5, g, 2540, 129e-6, 1.0, &gam, &I);
    check_true("diss_elastic_zero", gam == 0.0 && I == 0.0);
    /* OpenFOAM gammaCoeff: residual limiter acts only below sqrt(residual) */
    double gf;
    ktc_foam_gamma_coeff(1e-3, 0.1, 1.0, 2500, 1e-4, 0.8, 1e-4, &gf);
    check_rel("foam_gamma_residual", gf, 12 * (1 - 0.64) * 1e-4 * 2500 * 1.0 / 1e-4 * sqrt(0.1) / sqrt(M_PI), 1e-14);
    ktc_collisional_dissipation(0.3, 0.5, g, 2540, 129e-6, 0.9, &gam, NULL);
    ktc_foam_gamma_coeff(0.3, 0.5, g, 2540, 129e-6, 0.9, 1e-4, &gf);
    check_rel("foam_gamma_equals_eq7", gf, gam, 1e-15);

    double J1, rate;
    ktc_drag_dissipation(300.0, 0.2, &J1, &rate);
    check_rel("drag_dissipation", rate, -180.0, 1e-15);
    check_rel("drag_J1", J1, 900.0, 1e-15);
    double J2;
    ktc_foam_J2(300.0, 2e-4, 0.64, 0.1, 2500, 0.04, 1e-4, 1e-6, &J2);
    check_rel("foam_J2", J2, 0.25 * 9e4 * 2e-4 * 0.64 / (0.1 * 2500 * sqrt(M_PI) * (0.2 + 1e-3)), 1e-14);

    /* gas source (10)-(11) per unit volume: mpmath reference computed from the
     * per-particle form times n = 6 eps/(pi d^3) */
    ktc_gas_source_params sp;
    ktc_gas_source_params_default(&sp);
    double S, dS;
    check_status("source_status", ktc_gas_source(&sp, 0.01, 1.8e-5 + 1e-3, 2540, 129e-6, 0.64, 0.64, &S, &dS), KTC_OK);
    check_rel("source_eq10_a", S, 873.56477503233649122, 1e-13);
    ktc_gas_source(&sp, 0.01, 1.8e-5, 2540, 129e-6, 0.64, 1.6e-3, &S, NULL);
    check_rel("source_eq10_b", S, 1.5500053634656054402, 1e-13);
    /* the local balance of model-notes table (eps 0.01, mu_t 0): T ~ 1.6e-3 */
    {
        double beta;
        ktc_drag_wenyu(0.01, 1.2, 1.8e-5, 129e-6, 0.8, &beta, NULL);
        double lo = 1e-6, hi = 1.0;
        ktc_radial_g0(&rp, 0.01, &g, NULL);
        for (int it = 0; it < 200; ++it) {
            double T = sqrt(lo * hi), Sx, Ix;
            ktc_gas_source(&sp, 0.01, 1.8e-5, 2540, 129e-6, 0.64, T, &Sx, NULL);
            ktc_collisional_dissipation(0.01, T, g, 2540, 129e-6, 0.98, NULL, &Ix);
            if (Sx + Ix - 3 * beta * T > 0)
                lo = T;
            else
                hi = T;
        }
        check_rel("source_local_balance_notes_table", lo, 1.6e-3, 0.05);
    }
    double args[3] = {0.05, 2e-3, 0.7};
    const double Ts[] = {1e-4, 0.01, 1.0, 30.0};
    for (int k = 0; k < 4; ++k) {
        char name[64];
        ktc_gas_source(&sp, args[0], args[1], 2540, 129e-6, args[2], Ts[k], &S, &dS);
        snprintf(name, sizeof name, "source_dS_dT_fd_%g", Ts[k]);
        check_fd(name, S_of, args, Ts[k], dS, 1e-6);
    }
    /* without fluctuations and mu_t = 0: 2 sqrt(pi) times Koch (1990) eq. (9) */
    {
        ktc_gas_source_params nf = sp;
        nf.fluctuations = 0;
        const double mu = 1.8e-5, d = 129e-6, rho = 2540, eps = 0.02, w2 = 0.5, T = 0.01;
        const double ts = rho * d * d / (18 * mu);
        const double koch = rho * d * eps * w2 / (4 * sqrt(M_PI) * ts * ts * sqrt(T));
        ktc_gas_source(&nf, eps, mu, rho, d, w2, T, &S, NULL);
        check_rel("source_koch_ratio_2sqrtpi", S / koch, 2 * sqrt(M_PI), 1e-13);
        /* the Koch form reduces to Koch's (9) itself */
        nf.form = KTC_SOURCE_KOCH;
        ktc_gas_source(&nf, eps, mu, rho, d, w2, T, &S, NULL);
        check_rel("source_koch_form_equals_koch", S / koch, 1.0, 1e-13);
        nf.form = (ktc_source_form)7;
        check_status("source_form_bad", ktc_gas_source(&nf, eps, mu, rho, d, w2, T, &S, NULL), KTC_EMODEL);
    }
    /* arrays */
    enum { N = 30 };
    double eps[N], T[N], g0[N], mu[N], sl[N], A[N], B[N], beta[N];
    for (int i = 0; i < N; ++i) {
        eps[i] = 0.6 * i / N;
        T[i] = 1e-4 + 0.1 * i;
        mu[i] = 1.8e-5 + 1e-4 * i;
        sl[i] = 0.01 * i;
        beta[i] = 10.0 * i;
        ktc_radial_g0(&rp, eps[i], g0 + i, NULL);
    }
    ktc_collisional_dissipation_array(N, eps, T, g0, KTC_PP(129e-6, 2540), 0.9, NULL, A, NULL);
    for (int i = 0; i < N; ++i)
        ktc_collisional_dissipation(eps[i], T[i], g0[i], 2540, 129e-6, 0.9, NULL, B + i);
    check_bits("array_equals_scalar_diss", A, B, N);
    ktc_foam_gamma_coeff_array(N, eps, T, g0, KTC_PP(129e-6, 2540), 0.9, 1e-4, A, NULL);
    for (int i = 0; i < N; ++i)
        ktc_foam_gamma_coeff(eps[i], T[i], g0[i], 2540, 129e-6, 0.9, 1e-4, B + i);
    check_bits("array_equals_scalar_gamma", A, B, N);
    ktc_foam_J2_array(N, beta, sl, eps, T, KTC_PP(129e-6, 2540), 1e-4, 1e-6, A, NULL);
    for (int i = 0; i < N; ++i)
        ktc_foam_J2(beta[i], 129e-6, sl[i], eps[i], 2540, T[i], 1e-4, 1e-6, B + i);
    check_bits("array_equals_scalar_J2", A, B, N);
    ktc_gas_source_array(&sp, N, eps, mu, KTC_PP(129e-6, 2540), sl, T, A, NULL, NULL);
    for (int i = 0; i < N; ++i)
        ktc_gas_source(&sp, eps[i], mu[i], 2540, 129e-6, sl[i], T[i], B + i, NULL);
    check_bits("array_equals_scalar_source", A, B, N);
    /* errors */
    check_status("err_source_T0", ktc_gas_source(&sp, 0.1, 1e-3, 2540, 1e-4, 1.0, 0.0, &S, NULL), KTC_ETEMP);
    check_status("err_source_mu", ktc_gas_source(&sp, 0.1, 0.0, 2540, 1e-4, 1.0, 0.1, &S, NULL), KTC_EDENS);
    check_status("err_source_slip", ktc_gas_source(&sp, 0.1, 1e-3, 2540, 1e-4, -1.0, 0.1, &S, NULL), KTC_EPARAM);
    ktc_gas_source_params bad = sp;
    bad.c_source = -1;
    check_status("err_source_c", ktc_gas_source(&bad, 0.1, 1e-3, 2540, 1e-4, 1.0, 0.1, &S, NULL), KTC_EPARAM);
    check_status("err_source_null", ktc_gas_source(NULL, 0.1, 1e-3, 2540, 1e-4, 1.0, 0.1, &S, NULL), KTC_EARG);
    check_status("err_diss_d", ktc_collisional_dissipation(0.1, 0.1, 1.2, 2540, 0, 0.9, &gam, NULL), KTC_EDIAM);
    check_status("err_diss_e", ktc_collisional_dissipation(0.1, 0.1, 1.2, 2540, 1e-4, 0, &gam, NULL), KTC_EREST);
    check_status("err_drag_beta", ktc_drag_dissipation(-1, 0.1, &J1, NULL), KTC_EPARAM);
    check_status("err_J2_singular", ktc_foam_J2(1, 1e-4, 1, 0.0, 2500, 0.0, 0.0, 0.0, &J2), KTC_ESINGULAR);
    check_status("err_J2_inf", ktc_foam_J2(INFINITY, 1e-4, 1, 0.1, 2500, 0.1, 1e-4, 1e-6, &J2), KTC_ENAN);
    size_t ib = 0;
    T[7] = -1;
    check_status("err_array", ktc_gas_source_array(&sp, N, eps, mu, KTC_PP(129e-6, 2540), sl, T, A, NULL, &ib), KTC_ETEMP);
    check_true("err_array_index", ib == 7);
    test_energy_balance();
    return ktc_test_done();
}
