/* Post-processing of a converged state: profiles, integrated energy and k
 * budgets, flux errors, regime diagnostics (riser_result, riser_profiles). */
#include "solver.h"

/* the k-th smallest of a[0..n-1] (0-based; a is reordered), by quickselect:
 * the value a sorted array would hold at k */
static double kth_smallest(double *a, int n, int k)
{
    int lo = 0, hi = n - 1;
    while (lo < hi) {
        const double pivot = a[lo + (hi - lo) / 2];
        int i = lo, j = hi;
        while (i <= j) {
            while (a[i] < pivot)
                ++i;
            while (a[j] > pivot)
                --j;
            if (i <= j) {
                const double t = a[i];
                a[i++] = a[j];
                a[j--] = t;
            }
        }
        if (k <= j)
            hi = j;
        else if (k >= i)
            lo = i;
        else
            break;
    }
    return a[k];
}

static double max_of(const double *a, int n)
{
    double m = a[0];
    for (int i = 1; i < n; ++i)
        if (a[i] > m)
            m = a[i];
    return m;
}

/* t2_c / t12_x, 0 where there are no collisions (t2_c infinite) */
static double t2c_over_t12x(double t2c, double t12x)
{
    double r = 0.0;
    if (isfinite(t2c) && ktc_collision_relaxation_ratio(t2c, t12x, &r) != KTC_OK)
        r = NAN;
    return r;
}

/* The two-phase mechanical energy budget and the -dP/dz split of the
 * current state, from the same face values as the residual (assemble_cell):
 * the solids and gas momentum rows times U_i and V_i, summed over the cells
 * and summed by parts, give
 *   pressure work = lifting + drag work + gas-stress work + solids shear
 *                   + solids wall work
 * up to sum_i (U_i F_U,i + V_i F_V,i), which the tolerance bounds. The wall
 * cell's half-face (first centre to wall) counts as shear of its phase; the
 * solids wall work is the wall shear times the solids slip velocity U_w.
 * Lifting is the solids', and the gas's with model.gasWeight on. */
static void mechanical_budget(const riser_solver *s, riser_result *res)
{
    const riser_case *c = &s->c;
    const int N = s->N;
    const double G = s->x[s->n]; /* dP/dz */
    double pw = 0, lift = 0, drag = 0, shs = 0, shg = 0, me = 0, resid_abs = 0;
    for (int i = 0; i < N; ++i) {
        const double U = s->x[NV * i], V = s->x[NV * i + 1], eps = s->stage.eps[i], vol = s->mesh.vol[i];
        pw += vol * (-G) * (eps * U + (1.0 - eps) * V);
        lift += vol * eps * c->phys.rho_s * c->phys.g * U +
                (c->model.gas_weight ? vol * (1.0 - eps) * c->phys.rho_g * c->phys.g * V : 0.0);
        drag += vol * s->stage.beta[i] * (V - U) * (V - U);
        me += vol * eps;
        resid_abs += fabs(U) * s->absF[NV * i] + fabs(V) * s->absF[NV * i + 1];
        if (i < N - 1) {
            const double dr = s->mesh.rc[i + 1] - s->mesh.rc[i], a = s->mesh.af[i + 1];
            const double dU = s->x[NV * (i + 1)] - U, dV = s->x[NV * (i + 1) + 1] - V;
            const double epsf = 0.5 * (eps + s->stage.eps[i + 1]);
            shs += a * 0.5 * (s->stage.mus[i] + s->stage.mus[i + 1]) * dU * dU / dr;
            shg += a * (1.0 - epsf) * (c->phys.mu + s->stage.mutf[i + 1]) * dV * dV / dr;
        }
    }
    const double aw = s->mesh.af[N], UN = s->x[NV * (N - 1)], VN = s->x[NV * (N - 1) + 1];
    shs += aw * s->stage.tauw_s * (UN - s->stage.Uw);
    shg += aw * s->stage.tauw_g * VN;
    const double wallw = aw * s->stage.tauw_s * s->stage.Uw;
    const double geo = c->phys.geometry == GEOM_PIPE ? 2.0 * M_PI : 2.0;
    res->mech_pressure_work = geo * pw;
    res->mech_lifting = geo * lift;
    res->mech_drag_work = geo * drag;
    res->mech_gas_stress_work = geo * shg;
    res->mech_solids_shear = geo * shs;
    res->mech_solids_wall_work = geo * wallw;
    const double spent = lift + drag + shg + shs + wallw;
    res->mech_imbalance = fabs(pw - spent) / (fabs(pw) + fabs(spent) + 1e-300);
    res->mech_imbalance_bound = c->ctl.tol * resid_abs / (fabs(pw) + fabs(spent) + 1e-300);
    res->dpdz_weight = c->phys.rho_s * c->phys.g * me / s->mesh.Vtot +
                       (c->model.gas_weight ? c->phys.rho_g * c->phys.g * (1.0 - me / s->mesh.Vtot) : 0.0);
    res->dpdz_solids_wall = aw * s->stage.tauw_s / s->mesh.Vtot;
    res->dpdz_gas_wall = aw * s->stage.tauw_g / s->mesh.Vtot;
}

/* the volume integrals of the profile loop, which the budgets below share */
typedef struct cell_sums {
    double me, ms, mg, pr, sr, dc, dd;
} cell_sums;

/* the energy equation's terms of cell i into the profiles */
static void profile_energy_terms(const riser_solver *s, const ktc_energy_options *eo,
                                 const ktc_particle *part, int i, riser_profiles *p)
{
    /* the terms of eq. (5) as the residual has them (its production) */
    const ktc_energy_state es = {s->stage.eps[i], s->stage.T[i], s->stage.g0[i], s->stage.beta[i], s->stage.prod[i],
                                 s->stage.S[i], 0.0, 0.0, 0.0, 0.0};
    ktc_energy_balance eb;
    if (ktc_energy_balance_cell(eo, part, &es, &eb) != KTC_OK)
        eb.terms.production = eb.terms.source = eb.gamma = eb.J1 = NAN;
    p->prod[i] = eb.terms.production;
    p->src[i] = eb.terms.source;
    /* the sinks as positive rates (gamma T, 3 beta T; +0 when off) */
    p->diss_coll[i] = eb.gamma * s->stage.T[i];
    p->diss_drag[i] = eb.J1 * s->stage.T[i];
}

/* regime diagnostics: eddy time 1/|dV/dr| (mixing-length turnover time),
 * Stokes number t12_x / t_eddy, particle Reynolds number, ratio of
 * collisional to kinetic viscosity, conduction (W/m3) */
static void profile_regime(const riser_solver *s, int i, riser_profiles *p)
{
    const riser_case *c = &s->c;
    const int N = s->N;
    const int a = i > 0 ? i - 1 : 0, b = i < N - 1 ? i + 1 : N - 1;
    const double dV = fabs(s->x[NV * b + 1] - s->x[NV * a + 1]) / (s->mesh.rc[b] - s->mesh.rc[a]);
    /* zero shear: infinite eddy time, Stokes number 0 */
    if (ktc_eddy_time(dV, 0.0, &p->t_eddy[i]) != KTC_OK)
        p->t_eddy[i] = INFINITY;
    if (!isfinite(p->t_eddy[i]) ||
        ktc_stokes_number(s->stage.t12x[i], p->t_eddy[i], &p->stokes[i]) != KTC_OK)
        p->stokes[i] = 0.0;
    if (ktc_particle_reynolds(s->stage.eps[i], c->phys.rho_g, c->phys.mu, c->phys.d, s->stage.ur[i], &p->re_p[i]) !=
        KTC_OK)
        p->re_p[i] = NAN;
    if (ktc_collisional_ratio(s->stage.nuc_s[i], s->stage.nut_s[i], &p->coll_ratio[i]) != KTC_OK)
        p->coll_ratio[i] = NAN;
    p->cond[i] = s->stage.cond[i];
}

/* the profiles of the current state (s->prof) and their volume integrals */
static void fill_profiles(riser_solver *s, cell_sums *m)
{
    const riser_case *c = &s->c;
    const int N = s->N;
    riser_profiles *p = &s->prof;
    double me = 0, ms = 0, mg = 0, pr = 0, sr = 0, dc = 0, dd = 0;
    ktc_radial_params rp;
    rs_radial_params(c, &rp);
    ktc_energy_options eo;
    rs_energy_options(c, &eo);
    ktc_particle part;
    rs_particle(c, &part);
    for (int i = 0; i < N; ++i) {
        p->r[i] = s->mesh.rc[i];
        p->eps[i] = s->stage.eps[i];
        p->U[i] = s->x[NV * i];
        p->V[i] = s->x[NV * i + 1];
        p->T[i] = s->stage.T[i];
        ktc_particle_pressure(&rp, s->stage.eps[i], s->stage.T[i], c->phys.rho_s, c->phys.e, &p->Ps[i], NULL, NULL);
        p->nu_s[i] = s->stage.nus[i];
        p->kappa[i] = s->stage.kap[i];
        p->mu_t[i] = s->stage.mutc[i];
        p->beta[i] = s->stage.beta[i];
        p->Gr[i] = s->stage.eps[i] * c->phys.rho_s * p->U[i];
        profile_energy_terms(s, &eo, &part, i, p);
        p->t12x[i] = s->stage.t12x[i];
        p->t2c[i] = s->stage.t2c[i];
        p->k[i] = s->stage.kk[i];
        p->k_prod[i] = NV > 3 ? s->stage.Pk[i] : 0.0;
        p->k_diss[i] = NV > 3 ? s->stage.Dk[i] : 0.0;
        p->k_sink[i] = NV > 3 ? s->stage.Sk[i] : 0.0;
        p->epsk[i] = NV > 4 ? s->stage.ee[i] : 0.0;
        profile_regime(s, i, p);
        me += s->stage.eps[i] * s->mesh.vol[i];
        ms += p->Gr[i] * s->mesh.vol[i];
        mg += (1 - s->stage.eps[i]) * p->V[i] * s->mesh.vol[i];
        pr += p->prod[i] * s->mesh.vol[i];
        sr += p->src[i] * s->mesh.vol[i];
        dc += p->diss_coll[i] * s->mesh.vol[i];
        dd += p->diss_drag[i] * s->mesh.vol[i];
    }
    *m = (cell_sums){me, ms, mg, pr, sr, dc, dd};
}

/* the mean solids fraction, the flux errors, -dP/dz, P0, u_tau and the wall
 * shears */
static void state_results(riser_solver *s, const cell_sums *m, riser_result *res)
{
    const riser_case *c = &s->c;
    const int N = s->N;
    const double Vt = s->mesh.Vtot;
    /* inventory mode with a uniform solids fraction: G_s is the solution's */
    const int held = c->op.mode == MODE_INVENTORY && !c->model.radial_momentum;
    s->prof.Gs = held ? m->ms / Vt : c->op.Gs;
    res->mean_eps = m->me / Vt;
    res->flux_error_solids = held ? fabs(m->me / Vt - c->op.mean_eps_target) / c->op.mean_eps_target
                                  : fabs(m->ms / Vt - c->op.Gs) / c->op.Gs;
    res->flux_error_gas = fabs(m->mg / Vt - c->op.Vs) / c->op.Vs;
    res->dpdz = -s->x[s->n];
    /* the particle pressure level: uniform, or with a uniform solids fraction
     * (no radial momentum) the wall cell's */
    res->P0 = c->model.radial_momentum ? exp(s->x[s->n + 1]) : s->stage.pc[N - 1] * s->stage.T[N - 1];
    res->u_tau = s->x[s->n + 2];
    res->first_cell_yplus = fabs(res->u_tau) * s->mesh.delta_w * c->phys.rho_g / c->phys.mu;
    res->wall_shear_gas = s->stage.tauw_g;
    res->wall_shear_solids = s->stage.tauw_s;
}

/* the granular energy's net conduction through the wall, per radian (both
 * the budget and the gas-source share need it) */
static double wall_energy_flux(const riser_solver *s)
{
    return s->mesh.af[s->N] * (s->stage.qgen_w - s->stage.qdiss_w);
}

/* integrated energy balance per unit length (pipe: per radian, x 2 pi below) */
static void granular_energy_budget(const riser_solver *s, const cell_sums *m, riser_result *res)
{
    const riser_case *c = &s->c;
    const int N = s->N;
    const double pr = m->pr, sr = m->sr, dc = m->dc, dd = m->dd;
    const double geo = c->phys.geometry == GEOM_PIPE ? 2.0 * M_PI : 2.0;
    const double wall = wall_energy_flux(s);
    res->energy_production = geo * pr;
    res->energy_source = geo * sr;
    res->energy_diss_coll = geo * dc;
    res->energy_diss_drag = geo * dd;
    res->energy_wall_flux = geo * wall;
    const double in = pr + sr + (wall > 0 ? wall : 0), out = dc + dd + (wall < 0 ? -wall : 0);
    res->energy_imbalance = fabs(in - out) / (in + out + 1e-300);
    /* |sum_i F_i| <= tol sum_i absF_i for a converged state: the imbalance the
     * residual tolerance allows (before the geometric factor) */
    double asum = 0;
    for (int i = 0; i < N; ++i)
        asum += s->absF[NV * i + 2];
    res->energy_imbalance_bound = c->ctl.tol * asum / (in + out + 1e-300);
}

/* k equation (k-l model): its integrated balance over the cells where the
 * k row is the transport equation (every cell with a resolved wall; all but
 * the first cell with the wall function, whose k is set by u_tau), with the
 * diffusive flux through the last face of that region */
static void k_budget(const riser_solver *s, riser_result *res)
{
    const riser_case *c = &s->c;
    const int N = s->N;
    const double geo = c->phys.geometry == GEOM_PIPE ? 2.0 * M_PI : 2.0;
    /* (k-epsilon: every cell, its wall functions in the wall cell's terms, no wall flux) */
    const int last = c->model.gas_wall == GASWALL_FUNCTION && NV < 5 ? N - 2 : N - 1;
    double kp = 0, kd = 0, ks = 0, kabs = 0;
    for (int i = 0; i <= last; ++i) {
        kp += s->stage.Pk[i] * s->mesh.vol[i];
        kd += s->stage.Dk[i] * s->mesh.vol[i];
        ks += s->stage.Sk[i] * s->mesh.vol[i];
        kabs += s->absF[NV * i + 3];
    }
    /* the diffusive flux through the region's outer face, from the face values */
    ktc_kl_params klp;
    rs_kl_params(c, &klp);
    double kflux;
    if (last == N - 2) {
        const double dr = s->mesh.rc[N - 1] - s->mesh.rc[N - 2],
                     epsf = 0.5 * (s->stage.eps[N - 2] + s->stage.eps[N - 1]);
        kflux = s->mesh.af[N - 1] * (1.0 - epsf) * (c->phys.mu + s->stage.mutf[N - 1] / klp.sigma_k) *
                (s->stage.kk[N - 1] - s->stage.kk[N - 2]) / dr;
    } else if (NV > 4) {
        kflux = 0.0; /* k-epsilon wall functions: no flux of k through the wall */
    } else {
        kflux = -s->mesh.af[N] * (1.0 - s->stage.eps[N - 1]) * c->phys.mu * s->stage.kk[N - 1] / s->mesh.delta_w;
    }
    res->k_production = geo * kp;
    res->k_dissipation = geo * kd;
    res->k_particle_sink = geo * ks;
    res->k_wall_flux = geo * kflux;
    const double kin = kp + (kflux > 0 ? kflux : 0), kout = kd + ks + (kflux < 0 ? -kflux : 0);
    res->k_imbalance = fabs(kin - kout) / (kin + kout + 1e-300);
    res->k_imbalance_bound = c->ctl.tol * kabs / (kin + kout + 1e-300);
}

/* the particles' gain from the gas against what the gas can give, from the
 * budgets above (energy, k and mechanical) */
static void gas_exchange(const riser_solver *s, riser_result *res)
{
    const riser_case *c = &s->c;
    /* what the gas can give the particles' fluctuations: the particle sink of
     * a transported k, else all the mechanical energy the gas dissipates */
    res->gas_available = NV > 3 ? res->k_particle_sink : res->mech_drag_work + res->mech_gas_stress_work;
    /* Simonin's exchange with a transported k: the gas loses beta (2k - k12)
     * (its k equation's particle term) and the particles gain beta (k12 - 3T),
     * the source less the drag dissipation; the rest of beta k12 is the
     * particles' own fluctuation energy returned by the drag. What must not
     * exceed the gas's loss is that net gain. Otherwise the source itself. */
    const int simonin_pair = (c->model.source_form == SOURCE_SIMONIN || c->model.kinetic_theory == KT_AHMADI) && NV > 3;
    res->granular_gain = simonin_pair ? fmax(0.0, res->energy_source - res->energy_diss_drag) : res->energy_source;
    res->source_over_available = res->granular_gain == 0.0 ? 0.0
                                 : res->gas_available > 0.0 ? res->granular_gain / res->gas_available
                                                            : INFINITY;
}

/* regime diagnostics: the shares of the gas in the stresses, of the
 * collisional viscosity, of the conduction and of the gas source */
static void regime_shares(const riser_solver *s, const cell_sums *m, riser_result *res)
{
    const riser_case *c = &s->c;
    const int N = s->N;
    const double pr = m->pr, sr = m->sr, dc = m->dc, dd = m->dd;
    const double wall = wall_energy_flux(s);
    double wsum = 0, wjr = 0, wkin = 0, acond = 0;
    for (int i = 0; i < N; ++i) {
        const double w = s->stage.eps[i] * s->mesh.vol[i];
        const double inv12 = 1.0 / s->stage.t12x[i], inv2c = isfinite(s->stage.t2c[i]) ? 1.0 / s->stage.t2c[i] : 0.0;
        double sh_gas = 0.0, sh_coll = 0.0;
        if (c->model.gas_in_stresses)
            ktc_gas_stress_share(c->phys.e, inv12, inv2c, &sh_gas);
        ktc_collisional_share(s->stage.nuc_s[i], s->stage.nut_s[i], &sh_coll);
        wsum += w;
        wjr += w * sh_gas;
        wkin += w * sh_coll;
        acond += fabs(s->stage.cond[i]) * s->mesh.vol[i];
    }
    res->share_gas_in_stresses = wjr / wsum;
    res->share_collisional_viscosity = wkin / wsum;
    /* conduction: its share in the local balances (integrals of |term|);
     * gas source: its share of the sources of the integrated balance, in
     * which the conduction integrates to the wall flux */
    ktc_energy_terms local = {pr, sr, acond, 0.0, -dc, -dd}, net = {pr, sr, wall, 0.0, -dc, -dd};
    ktc_energy_terms sh_local, sh_gain;
    ktc_energy_shares(&local, &sh_local, NULL);
    ktc_energy_shares(&net, NULL, &sh_gain);
    res->share_conduction = sh_local.conduction;
    res->share_gas_source = sh_gain.source;
}

/* regime diagnostics: medians and maxima over the cells of t2_c / t12_x,
 * the Stokes number, the particle Reynolds number and the viscosity ratio */
static void regime_medians(riser_solver *s, riser_result *res)
{
    const int N = s->N;
    const riser_profiles *p = &s->prof;
    double *tmp = s->work.diag_tmp;
    int k;
    /* medians (the value at N / 2 of the sorted cells) and maxima */
#define KTC_MEDIAN(expr, out)                                                    \
    for (k = 0; k < N; ++k)                                                      \
        tmp[k] = (expr);                                                         \
    out = kth_smallest(tmp, N, N / 2);
    KTC_MEDIAN(t2c_over_t12x(s->stage.t2c[k], s->stage.t12x[k]), res->t2c_over_t12x_median);
    res->t2c_over_t12x_max = max_of(tmp, N);
    KTC_MEDIAN(p->stokes[k], res->stokes_median);
    res->stokes_max = max_of(tmp, N);
    for (k = 0; k < N; ++k)
        tmp[k] = p->re_p[k];
    res->re_p_max = max_of(tmp, N);
    KTC_MEDIAN(p->coll_ratio[k], res->coll_ratio_median);
#undef KTC_MEDIAN
}

void rs_finish(riser_solver *s, riser_result *res)
{
    /* the stage arrays, F, absF and contrib are x's when the solve's last
     * evaluation was of x at this case (a Newton iteration's, of the full
     * model: theta = 1, no arclength row); else evaluate again */
    const int current = s->hom.theta == 1.0 && s->arc.key == 0 && rs_stages_of(s, s->x);
    if (!current)
        rs_evaluate(s, s->x, s->F, s->absF, s->contrib);
    cell_sums m;
    fill_profiles(s, &m);
    state_results(s, &m, res);
    granular_energy_budget(s, &m, res);
    if (NV > 3)
        k_budget(s, res);
    mechanical_budget(s, res);
    gas_exchange(s, res);
    regime_shares(s, &m, res);
    regime_medians(s, res);
}
