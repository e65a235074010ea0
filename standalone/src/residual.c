/* The residual of the discretised equations (1)-(7) in stages: the cell
 * state, the cell closures, the face eddy viscosity, the sources, the wall and
 * the assembly of the rows, each re-evaluated only where a perturbation of the
 * local Jacobian reaches. All closures come from closures-c (ktc_*). */
#include "solver.h"

/* Simonin's gas-particle covariance of cell i: k the k-l or k-epsilon unknown
 * or, for an algebraic gas model, the k its eddy viscosity mut implies; the
 * fluid Lagrangian time of that gas model; the eddy-particle interaction time
 * t12_t with Csanady's correction for the mean slip (slip2 = (U - V)^2, slip
 * and particles both axial: cos theta = 1); k12 with the cell's mass loading
 * (ktc_simonin_covariance, energy.h: the composition the CFD shim uses). */
int rs_simonin_covariance(const riser_solver *s, int i, double mut, double slip2, double T, double t12x,
                          double *k_out, double *k12, double *t12t)
{
    const riser_case *c = &s->c;
    ktc_kl_params kp;
    ktc_kl_params_default(&kp);
    double l, k, tL;
    int st;
    *k12 = *t12t = 0.0;
    if ((st = ktc_mixing_length_nikuradse(c->phys.R - s->mesh.rc[i], c->phys.R, &l)))
        return st;
    if (c->model.eddy_model != KTC_EDDY_KL && c->model.eddy_model != KTC_EDDY_K_EPSILON)
        /* an algebraic gas model: closures-c's composition (the CFD shim's too) */
        return ktc_simonin_covariance_algebraic(kp.C_mu, c->phys.rho_g, c->phys.rho_s, l, mut, s->stage.eps[i], T, t12x,
                                                slip2, 1.0, k_out, k12, t12t);
    k = s->stage.kk[i];
    if (k_out)
        *k_out = k;
    if (!(k > 0.0))
        return KTC_OK;
    if (c->model.eddy_model == KTC_EDDY_K_EPSILON) {
        ktc_ke_params kep;
        ktc_ke_params_default(&kep);
        st = ktc_ke_lagrangian_time(&kep, k, s->stage.ee[i], &tL);
    } else {
        st = ktc_kl_lagrangian_time(&kp, l, k, &tL);
    }
    if (st)
        return st;
    return ktc_simonin_covariance(c->phys.rho_g, c->phys.rho_s, k, tL, s->stage.eps[i], T, t12x, slip2, 1.0, k12, t12t);
}

/* eq. (10)-(11)'s source of cell i (W/m3), gsp its constant's form */
int rs_cell_source_eq10(const riser_solver *s, const ktc_gas_source_params *gsp, int i, double mut, double slip2,
                        double T, double *S)
{
    const riser_case *c = &s->c;
    return ktc_gas_source(gsp, s->stage.eps[i], c->phys.mu + mut, c->phys.rho_s, c->phys.d, slip2, T, S, NULL);
}

/* The gas source beta <u'.v'> of cell i (W/m3) at temperature T, with the
 * eddy viscosity mut (Pa s) the source sees, the drag coefficient beta and
 * t12x of that state: eq. (10)-(11) (paper or Koch constant), or Simonin's
 * beta k12 (rs_simonin_covariance). */
int rs_cell_gas_source(const riser_solver *s, const ktc_gas_source_params *gsp, int i, double mut, double slip2,
                    double T, double beta, double t12x, double *S)
{
    const riser_case *c = &s->c;
    if (c->model.kinetic_theory == KT_AHMADI) {
        /* Cao & Ahmadi's exchange with the cell's k and epsilon (as source_stage) */
        ktc_ke_params kep;
        ktc_ke_params_default(&kep);
        double tau1;
        int st;
        if ((st = ktc_ke_lagrangian_time(&kep, s->stage.kk[i], s->stage.ee[i], &tau1)))
            return st;
        return ktc_ahmadi_source(beta, s->stage.kk[i], tau1, t12x, S);
    }
    if (c->model.kinetic_theory == KT_LUN_1984) /* MFiX's: the laminar viscosity, the mean slip, over g0 */
        return ktc_koch_sangani_source(s->stage.eps[i], s->stage.g0[i], c->phys.mu, c->phys.d, c->phys.rho_s, slip2, T,
                                       S);
    if (c->model.source_form != SOURCE_SIMONIN)
        return rs_cell_source_eq10(s, gsp, i, mut, slip2, T, S);
    double k12, t12t;
    int st;
    if ((st = rs_simonin_covariance(s, i, mut, slip2, T, t12x, NULL, &k12, &t12t)))
        return st;
    *S = beta * k12;
    return rs_blend_source(s, gsp, i, mut, slip2, T, S);
}

/* On a continuation path from eq. (10)'s source toward Simonin's (path
 * source_blend w < 1): S = w S_simonin + (1 - w) S_(10), with gsp eq. (10)'s
 * parameters (model.c: the paper's constant for sourceForm simonin). */
int rs_blend_source(const riser_solver *s, const ktc_gas_source_params *gsp, int i, double mut, double slip2, double T,
                    double *S)
{
    const riser_case *c = &s->c;
    const double w = c->path.source_blend;
    if (w >= 1.0)
        return KTC_OK;
    double Sp;
    const int st = rs_cell_source_eq10(s, gsp, i, mut, slip2, T, &Sp);
    if (st)
        return st;
    *S = w * *S + (1.0 - w) * Sp;
    return KTC_OK;
}

/* Residual evaluation in stages. Each stage depends only on the state of the
 * cells it is given (and the global unknowns), which is what lets the
 * Jacobian (rs_jacobian() below) re-evaluate the closures only where a
 * perturbation reaches:
 *   cell stage   cell i: eps, T, g0, drag, transport, dissipation, time scales
 *                (x of cell i, P0)
 *   face stage   face f: the gas eddy viscosity (V of cells f-1 and f, their
 *                eps and k, u_tau)
 *   source stage cell i: mu_t at the centre, the gas source (faces i, i+1 and
 *                the cell stage of i); the k-l sinks of cell i
 *   wall stage   the wall cell's shear and energy flux (cell N-1, P0, V_s)
 *   assembly     residual rows, row scales and the contributions to the
 *                global constraints (every cell, plain arithmetic). */

/* closure parameters of one evaluation, set once per call */
typedef struct eval_ctx {
    const riser_case *c;
    double G, P0, ut, Gs, Vs, nu_g;
    int kl, ke, tk; /* k-l, k-epsilon, either (k transported) */
    double fd_lg, fd_delta; /* filtered drag: g / v_t^2 (1/m) and the filter size (m) */
    ktc_ke_params kep;
    ktc_radial_params rp;
    ktc_pl_params pl;
    ktc_gas_source_params gsp;
    ktc_kl_params klp;
    ktc_loglaw_params lp_w;
    ktc_energy_options eo;
    ktc_particle part;
} eval_ctx;

/* the context of state x */
static int eval_context(riser_solver *s, const double *x, eval_ctx *e)
{
    const riser_case *c = &s->c;
    e->c = c;
    e->G = x[s->n];
    e->P0 = exp(x[s->n + 1]);
    e->ut = x[s->n + 2];
    rs_augment_operating_point(s, x, &e->Gs, &e->Vs);
    if (!(e->Gs > 0.0 && e->Vs > 0.0))
        return KTC_EPARAM;
    e->nu_g = c->phys.mu / c->phys.rho_g;
    rs_radial_params(c, &e->rp);
    e->pl = (ktc_pl_params){c->phys.d, c->phys.rho_s, c->phys.e, c->model.free_path ? c->phys.R : 0.0,
                            c->model.free_path == FREE_PATH_HS ? KTC_FREE_PATH_DILUTE : KTC_FREE_PATH_KINETIC};
    rs_source_params(c, &e->gsp);
    rs_kl_params(c, &e->klp);
    e->kl = c->model.eddy_model == KTC_EDDY_KL;
    e->ke = c->model.eddy_model == KTC_EDDY_K_EPSILON;
    e->tk = e->kl || e->ke;
    e->fd_lg = e->fd_delta = 0.0;
    if (c->model.filtered_drag) {
        double vt;
        int st;
        if ((st = ktc_stokes_settling_velocity(c->phys.g, c->phys.d, c->phys.rho_s, c->phys.rho_g, c->phys.mu, &vt)))
            return st;
        e->fd_lg = vt > 0.0 ? c->phys.g / (vt * vt) : 0.0;
        e->fd_delta = c->model.filter_size > 0.0 ? c->model.filter_size : 2.0 * c->phys.R;
    }
    ktc_ke_params_default(&e->kep);
    ktc_loglaw_params_default(&e->lp_w);
    rs_energy_options(c, &e->eo);
    rs_particle(c, &e->part);
    return KTC_OK;
}

/* eps, g0 and the pressure coefficient of cell i (from q alone) */
static int cell_state(riser_solver *s, const eval_ctx *e, const double *x, int i)
{
    const riser_case *c = e->c;
    int st;
    /* eps = eps_max / (1 + exp(-q)) stays in (0, eps_max); q is the cell's
     * unknown, or with a uniform solids fraction the global one */
    const double q = c->model.radial_momentum ? x[NV * i + 2] : x[s->n + 1];
    const double eps = c->phys.eps_max / (1.0 + exp(-q));
    double g0, pc;
    if (!(eps > 0.0))
        return KTC_EEPS;
    /* (the coefficient alone reads no g0': not evaluated, one pow less per cell) */
    if ((st = ktc_radial_g0(&e->rp, eps, &g0, NULL)))
        return st;
    if (c->model.kinetic_theory == KT_AHMADI)
        st = ktc_ahmadi_pressure_coeff(eps, g0, c->phys.rho_s, c->phys.e, &pc);
    else
        st = ktc_pressure_coeff(KTC_PRESSURE_LUN, eps, g0, 0.0, c->phys.rho_s, c->phys.e, &pc, NULL);
    if (st)
        return st;
    s->stage.eps[i] = eps;
    s->stage.g0[i] = g0;
    s->stage.pc[i] = pc;
    return KTC_OK;
}

/* the solids viscosity and conductivity of cell i from the Peirano-Leckner
 * coefficients r (the model switches applied) */
static void store_transport(riser_solver *s, const riser_case *c, int i, const ktc_pl_result *r)
{
    const double eps = s->stage.eps[i];
    s->stage.nus[i] = c->model.particle_stresses ? r->nu_t + (c->model.collisional_stresses ? r->nu_c : 0.0) : 0.0;
    s->stage.nut_s[i] = r->nu_t;
    s->stage.nuc_s[i] = c->model.collisional_stresses ? r->nu_c : 0.0;
    s->stage.kap[i] = c->model.conduction
                          ? c->path.cond_scale * (r->kappa_t + (c->model.collisional_stresses ? r->kappa_c : 0.0))
                          : 0.0;
    s->stage.mus[i] = eps * c->phys.rho_s * s->stage.nus[i];
    s->stage.Kt[i] = ktc_pl_conductivity(eps, c->phys.rho_s, s->stage.kap[i]);
}

/* the viscosity and conductivity of cell i of the kinetic theories other
 * than Peirano-Leckner's, in place of store_transport's: Cao & Ahmadi's, or
 * Lun et al.'s as MFiX writes them (beta the cell's drag coefficient) */
static int other_transport(riser_solver *s, const eval_ctx *e, int i, double eps, double T, double g0, double beta)
{
    const riser_case *c = e->c;
    int st;
    double mu, ka;
    if (c->model.kinetic_theory == KT_AHMADI) {
        /* Cao & Ahmadi's viscosity and conductivity in place of (A1)-(A7) */
        double tau1;
        if ((st = ktc_ke_lagrangian_time(&e->kep, s->stage.kk[i], s->stage.ee[i], &tau1)) ||
            (st = ktc_ahmadi_transport(eps, T, g0, c->phys.d, c->phys.rho_s, c->phys.e, c->phys.eps_max, tau1,
                                       s->stage.t12x[i], &mu, &ka, NULL)))
            return st;
    } else if ((st = ktc_lun1984_transport(eps, T, g0, c->phys.d, c->phys.rho_s, c->phys.e, KTC_LUN1984_ALPHA_MFIX,
                                           c->model.gas_in_stresses ? beta : 0.0, &mu, &ka, NULL))) {
        /* Lun et al.'s as MFiX writes them, with the drag's reduction (beta = 0
         * with model.gasInStresses off) */
        return st;
    }
    s->stage.mus[i] = c->model.particle_stresses ? mu : 0.0;
    s->stage.nus[i] = s->stage.mus[i] / (eps * c->phys.rho_s);
    s->stage.nut_s[i] = s->stage.nus[i];
    s->stage.nuc_s[i] = 0.0;
    s->stage.Kt[i] = c->model.conduction ? c->path.cond_scale * ka : 0.0;
    s->stage.kap[i] = s->stage.Kt[i] / (1.5 * eps * c->phys.rho_s);
    return KTC_OK;
}

/* the k-epsilon eddy viscosity rho_g C_mu k^2/epsilon at k, epsilon, and
 * with Cao & Ahmadi's C_mu, reduced by the particles, at the solids fraction
 * eps and t12_x */
static int ke_viscosity(const eval_ctx *e, double k, double epsilon, double eps, double t12x, double *mut)
{
    const riser_case *c = e->c;
    int st;
    ktc_ke_params kp = e->kep;
    if (c->model.kinetic_theory == KT_AHMADI) {
        double tau1;
        if ((st = ktc_ke_lagrangian_time(&e->kep, k, epsilon, &tau1)) ||
            (st = ktc_ahmadi_cmu(e->kep.C_mu, eps, c->phys.eps_max, tau1, t12x, &kp.C_mu)))
            return st;
    }
    return ktc_ke_viscosity(&kp, c->phys.rho_g, k, epsilon, mut);
}

/* the closures of cell i at its eps, g0 (cell_state), its U, V and P0 */
static int cell_stage(riser_solver *s, const eval_ctx *e, const double *x, int i)
{
    const riser_case *c = e->c;
    int st;
    const double U = x[NV * i], V = x[NV * i + 1];
    const double eps = s->stage.eps[i], g0 = s->stage.g0[i];
    /* T from the constant particle pressure, T = P0 / coeff(eps) (eq. 4), is > 0;
     * with a uniform solids fraction T is the cell's unknown (ln T) */
    const double T = c->model.radial_momentum ? e->P0 / s->stage.pc[i] : exp(x[NV * i + 2]);
    if (!isfinite(T) || T <= 0)
        return KTC_ETEMP;
    s->stage.T[i] = T;
    double ur, beta, bpe;
    if ((st = ktc_slip_speed(U - V, T, c->model.drag_fluctuations, &ur)) ||
        (st = ktc_drag((ktc_drag_model)c->model.drag, eps, c->phys.rho_g, c->phys.mu, c->phys.d, ur, &beta, &bpe)))
        return st;
    if (c->model.filtered_drag) {
        /* the clusters below the filter size lower the drag (Igci & Sundaresan) */
        double Fd;
        if ((st =
                 ktc_filtered_drag_factor(eps, e->fd_delta * e->fd_lg, (c->phys.R - s->mesh.rc[i]) * e->fd_lg, 1, &Fd)))
            return st;
        beta *= Fd;
        bpe *= Fd;
    }
    s->stage.beta[i] = beta;
    s->stage.kk[i] = e->tk ? exp(x[NV * i + 3]) : 0.0;
    if (e->tk && !(s->stage.kk[i] > 0.0 && isfinite(s->stage.kk[i])))
        return KTC_ERANGE;
    s->stage.ee[i] = e->ke ? exp(x[NV * i + 4]) : 0.0;
    if (e->ke && !(s->stage.ee[i] > 0.0 && isfinite(s->stage.ee[i])))
        return KTC_ERANGE;
    s->stage.ur[i] = ur;
    /* time scales (A4), (A5) (regime.h); no collisions (1/t2_c = 0): infinite */
    if ((st = ktc_relaxation_time(c->phys.rho_s, bpe, &s->stage.t12x[i])))
        return st;
    /* Simonin's covariance in (A3), (A7) with a transported k: local to the
     * cell (from an algebraic eddy viscosity it would depend on the faces'
     * velocities, and the solids viscosity in the fluxes would reach two cells
     * on either side, beyond the Jacobian's band: that set keeps k12 out of
     * (A3), (A7), as docs/model.md says) */
    double k12 = 0.0, t12t = 0.0;
    if (rs_cov_in_stresses(c) &&
        (st = rs_simonin_covariance(s, i, 0.0, (U - V) * (U - V), T, s->stage.t12x[i], NULL, &k12, &t12t)))
        return st;
    ktc_pl_result r;
    if ((st =
             ktc_pl_transport(&e->pl, eps, T, g0,
                              c->model.gas_in_stresses ? c->path.gas_stress_scale * bpe / c->phys.rho_s : 0.0, k12,
                              t12t, &r)))
        return st;
    store_transport(s, c, i, &r);
    if (c->model.kinetic_theory != KT_PEIRANO_LECKNER && (st = other_transport(s, e, i, eps, T, g0, beta)))
        return st;
    /* model.kFaceDiffusivity harmonic: the cell's own mu_t (psi-reduced as at
     * the faces), which that face form of k and epsilon averages (right_face) */
    s->stage.mutk[i] = 0.0;
    if (e->ke && c->model.k_face == KFACE_HARMONIC) {
        double psi = 1.0;
        if ((st = ke_viscosity(e, s->stage.kk[i], s->stage.ee[i], eps, s->stage.t12x[i], &s->stage.mutk[i])) ||
            (c->model.psi && (st = ktc_psi(eps, &psi, NULL))))
            return st;
        s->stage.mutk[i] *= psi;
    }
    /* the collisional coefficient of (7) (0 when off or elastic: the balance
     * then evaluates it, to the same 0) */
    s->stage.gcoll[i] = 0.0;
    if (e->eo.collisional_dissipation &&
        (st = ktc_collisional_dissipation(eps, T, g0, c->phys.rho_s, c->phys.d, c->phys.e, &s->stage.gcoll[i], NULL)))
        return st;
    if (ktc_time_scale(r.inv_t2c, 0.0, &s->stage.t2c[i]) != KTC_OK)
        s->stage.t2c[i] = INFINITY;
    return KTC_OK;
}

/* gas eddy viscosity at the interior face f (1 <= f < N) */
static int face_stage(riser_solver *s, const eval_ctx *e, const double *x, int f)
{
    const riser_case *c = e->c;
    int st;
    const double y = c->phys.R - s->mesh.rf[f];
    double mut, psi = 1.0;
    const double dVdr = (x[NV * f + 1] - x[NV * (f - 1) + 1]) / (s->mesh.rc[f] - s->mesh.rc[f - 1]);
    if (e->ke) {
        /* k and epsilon at the face: arithmetic means of the cells; Cao &
         * Ahmadi's C_mu reduced by the particles (their t12_x and eps, means too) */
        const double kf = 0.5 * (s->stage.kk[f - 1] + s->stage.kk[f]), ef = 0.5 * (s->stage.ee[f - 1] + s->stage.ee[f]);
        if ((st = ke_viscosity(e, kf, ef, 0.5 * (s->stage.eps[f - 1] + s->stage.eps[f]),
                               0.5 * (s->stage.t12x[f - 1] + s->stage.t12x[f]), &mut)))
            return st;
    } else if (e->kl) {
        /* k at the face: arithmetic mean of the cells (k-l's own near-wall damping) */
        double l;
        if ((st = ktc_mixing_length_nikuradse(y, c->phys.R, &l)) ||
            (st = ktc_kl_viscosity(&e->klp, c->phys.rho_g, e->nu_g, l, y, 0.5 * (s->stage.kk[f - 1] + s->stage.kk[f]),
                                   &mut, NULL)))
            return st;
    } else if ((st = ktc_gas_eddy_viscosity_point(c->model.eddy_model, y, c->phys.R, e->lp_w.kappa, c->model.A_plus,
                                                  c->phys.rho_g, e->nu_g, dVdr, e->ut, &mut))) {
        /* the algebraic models, closures-c's one composition, with van Driest's
         * damping for the resolved wall and for Spalding's wall function
         * (continuous to the wall, it needs the damped length in the buffer layer) */
        return st;
    }
    if (c->model.psi && (st = ktc_psi(0.5 * (s->stage.eps[f - 1] + s->stage.eps[f]), &psi, NULL)))
        return st;
    s->stage.mutf[f] = psi * mut;
    s->stage.mutf_raw[f] = mut;
    return KTC_OK;
}

/* the axis and wall faces: extrapolated on the axis (dV/dr = 0), zero at the wall */
static void boundary_faces(riser_solver *s)
{
    const int N = s->N;
    s->stage.mutf[0] = N > 1 ? s->stage.mutf[1] : 0.0;
    s->stage.mutf[N] = 0.0;
    s->stage.mutf_raw[0] = N > 1 ? s->stage.mutf_raw[1] : 0.0;
    s->stage.mutf_raw[N] = 0.0;
}

/* mu_t at the centre of cell i, its gas source, and the k-l dissipation and
 * particle sink (the k production needs the face gradients: in the assembly) */
static int source_stage(riser_solver *s, const eval_ctx *e, const double *x, int i)
{
    const riser_case *c = e->c;
    int st;
    s->stage.mutc[i] = 0.5 * (s->stage.mutf[i] + s->stage.mutf[i + 1]);
    s->stage.S[i] = 0.0;
    double k12 = 0.0, t12t = 0.0;
    if (c->model.kinetic_theory == KT_AHMADI) {
        /* Cao & Ahmadi's exchange: 2 beta k / (1 + t12_x/tau_1) */
        double tau1;
        if ((st = ktc_ke_lagrangian_time(&e->kep, s->stage.kk[i], s->stage.ee[i], &tau1)))
            return st;
        if (c->model.gas_source &&
            (st = ktc_ahmadi_source(s->stage.beta[i], s->stage.kk[i], tau1, s->stage.t12x[i], &s->stage.S[i])))
            return st;
    } else if (c->model.source_form == SOURCE_SIMONIN && c->model.kinetic_theory == KT_PEIRANO_LECKNER) {
        /* Simonin's model in full: the same k12 as the stresses' (cell stage)
         * in the source and in the k equation's particle term */
        const double dU = x[NV * i] - x[NV * i + 1];
        const double mut_src =
            c->model.psi_in_source ? s->stage.mutc[i] : 0.5 * (s->stage.mutf_raw[i] + s->stage.mutf_raw[i + 1]);
        if ((st = rs_simonin_covariance(s, i, mut_src, dU * dU, s->stage.T[i], s->stage.t12x[i], NULL, &k12, &t12t)))
            return st;
        if (c->model.gas_source) {
            s->stage.S[i] = s->stage.beta[i] * k12;
            if ((st = rs_blend_source(s, &e->gsp, i, mut_src, dU * dU, s->stage.T[i], &s->stage.S[i])))
                return st;
        }
    } else if (c->model.gas_source) {
        const double dU = x[NV * i] - x[NV * i + 1];
        /* the source's eddy viscosity: psi-reduced (mu_t*) or not (model.psiInSource) */
        const double mut_src =
            c->model.psi_in_source ? s->stage.mutc[i] : 0.5 * (s->stage.mutf_raw[i] + s->stage.mutf_raw[i + 1]);
        if ((st = rs_cell_gas_source(s, &e->gsp, i, mut_src, dU * dU, s->stage.T[i], s->stage.beta[i], s->stage.t12x[i],
                                     &s->stage.S[i])))
            return st;
    }
    if (!e->tk)
        return KTC_OK;
    const double y = c->phys.R - s->mesh.rc[i];
    double l;
    if ((st = ktc_mixing_length_nikuradse(y, c->phys.R, &l)))
        return st;
    if (e->ke)
        s->stage.Dk[i] = c->phys.rho_g * s->stage.ee[i];
    else if ((st = ktc_kl_dissipation(&e->klp, c->phys.rho_g, e->nu_g, l, y, s->stage.kk[i], &s->stage.Dk[i], NULL)))
        return st;
    s->stage.Dk[i] *= 1.0 - s->stage.eps[i];
    s->stage.Sk[i] = 0.0;
    if (c->model.kinetic_theory == KT_AHMADI && c->model.kl_sink) {
        /* its k equation's particle term 3 beta T - 2 beta k */
        s->stage.Sk[i] = s->stage.beta[i] * (2.0 * s->stage.kk[i] - 3.0 * s->stage.T[i]);
    } else if (e->ke && c->model.kl_sink && c->model.source_form != SOURCE_SIMONIN) {
        /* Tchen-Hinze's covariance 2k eta/(1 + eta), eta = t_L/t12_x: the
         * sink 2 beta k - beta k12 */
        double tL, Sth;
        if ((st = ktc_ke_lagrangian_time(&e->kep, s->stage.kk[i], s->stage.ee[i], &tL)) ||
            (st = ktc_gas_source_simonin(s->stage.beta[i], s->stage.kk[i], tL, s->stage.t12x[i], &Sth)))
            return st;
        s->stage.Sk[i] = 2.0 * s->stage.beta[i] * s->stage.kk[i] - Sth;
    } else if (c->model.kl_sink && c->model.source_form == SOURCE_SIMONIN)
        s->stage.Sk[i] =
            s->stage.beta[i] * (2.0 * s->stage.kk[i] - k12); /* Simonin: beta (2k - k12), k12 as in the source */
    else if (c->model.kl_sink && (st = ktc_kl_particle_sink(&e->klp, s->stage.beta[i], 1.0 / s->stage.t12x[i], l,
                                                            s->stage.kk[i], &s->stage.Sk[i])))
        return st;
    if (c->path.sink_scale != 1.0)
        s->stage.Sk[i] *= c->path.sink_scale; /* a continuation path toward the particle term */
    return KTC_OK;
}

/* wall: Johnson-Jackson or Jenkins-Louge for the solids, resolved or log-law
 * for the gas */
static int wall_stage(riser_solver *s, const eval_ctx *e, const double *x)
{
    const riser_case *c = e->c;
    const int L = s->N - 1;
    const double dw = s->mesh.delta_w;
    int st;
    if (!c->model.particle_stresses) {
        /* no solids stresses: no wall shear, the wall exchanges no energy */
        s->stage.Uw = x[NV * L];
        s->stage.cs_w = s->stage.qgen_w = s->stage.qdiss_w = s->stage.tauw_s = 0.0;
    } else if (c->model.wall_model == WALL_JENKINS_LOUGE) {
        /* sliding: the wall shear is mu_w P_s against the slip, with P_s = P0
         * (uniform across the pipe). The theory holds while the slip is large
         * against sqrt(3 T) (all collisions slide); below that speed the
         * direction is interpolated (ktc_jl_wall_shear: tau = mu_w P_s u /
         * sqrt(u^2 + u0^2), u0 = sqrt(3 T) + 1e-6 V_s, u the wall-cell
         * velocity), so the shear goes to zero with the slip and the residual
         * stays differentiable. */
        const ktc_jl_params jlp = {c->phys.mu_w, c->phys.e_w};
        double qg, qd;
        const double UN = x[NV * L];
        /* the particle pressure at the wall: P0, or with a uniform solids
         * fraction the wall cell's own */
        const double Pw = c->model.radial_momentum ? e->P0 : s->stage.pc[L] * s->stage.T[L];
        if ((st = ktc_jl_wall(&jlp, Pw, s->stage.T[L], NULL, &qg, &qd)) ||
            (st = ktc_jl_wall_shear(&jlp, Pw, s->stage.T[L], UN, 1e-6 * e->Vs, &s->stage.tauw_s, NULL)))
            return st;
        s->stage.Uw = s->stage.mus[L] > 0.0 ? UN - s->stage.tauw_s * dw / s->stage.mus[L] : UN;
        s->stage.cs_w = s->stage.Uw != 0.0 ? s->stage.tauw_s / s->stage.Uw : 0.0;
        s->stage.qgen_w = qg;
        s->stage.qdiss_w = qd;
    } else {
        double cs, qg, qd;
        if ((st = ktc_jj_wall(&(ktc_jj_params){c->phys.phi, c->phys.e_w, c->phys.eps_max}, s->stage.eps[L],
                              s->stage.g0[L], c->phys.rho_s, s->stage.T[L], 0.0, &cs, NULL, NULL)))
            return st;
        const double k = s->stage.mus[L];
        s->stage.Uw = k * x[NV * L] / (k + cs * dw);
        if ((st = ktc_jj_wall(&(ktc_jj_params){c->phys.phi, c->phys.e_w, c->phys.eps_max}, s->stage.eps[L],
                              s->stage.g0[L], c->phys.rho_s, s->stage.T[L], s->stage.Uw, &cs, &qg, &qd)))
            return st;
        s->stage.cs_w = cs;
        s->stage.qgen_w = qg;
        s->stage.qdiss_w = qd;
        s->stage.tauw_s = cs * s->stage.Uw;
    }
    const double VN = x[NV * L + 1];
    if (c->model.gas_wall == GASWALL_RESOLVED) {
        s->stage.tauw_g = (1.0 - s->stage.eps[L]) * c->phys.mu * VN / dw;
    } else if (e->ke) {
        double tw;
        if ((st = ktc_ke_wall(&e->kep, c->phys.rho_g, e->nu_g, dw, VN, s->stage.kk[L], &tw, &s->stage.Pk_w,
                              &s->stage.Dk_w, &s->stage.eps_w, NULL)))
            return st;
        s->stage.tauw_g = (1.0 - s->stage.eps[L]) * tw;
    } else {
        /* Spalding's continuous law of the wall (OpenFOAM's nutUSpaldingWallFunction);
         * k-l keeps the log law of its k wall function (k = u_tau^2/sqrt(C_mu)) */
        double us;
        ktc_spalding_params sp;
        ktc_spalding_params_default(&sp);
        ktc_loglaw_params lp;
        ktc_loglaw_params_default(&lp);
        if ((st = e->kl ? ktc_loglaw_utau(&lp, fabs(VN), dw, e->nu_g, &us, NULL, NULL)
                        : ktc_spalding_utau(&sp, fabs(VN), dw, e->nu_g, &us, NULL, NULL)))
            return st;
        s->stage.tauw_g = (1.0 - s->stage.eps[L]) * c->phys.rho_g * us * us * (VN >= 0 ? 1.0 : -1.0);
    }
    return KTC_OK;
}

/* the k (and epsilon) rows of cell i: gV_l, gV_r the gas velocity gradients
 * on its faces, FK_*, FE_* the k and epsilon fluxes through them */
static int assemble_k_rows(riser_solver *s, const eval_ctx *e, const double *x, int i, double gV_l, double gV_r,
                           double FK_l, double FK_r, double FE_l, double FE_r, double *F, double *absF)
{
    const riser_case *c = e->c;
    const int N = s->N, ke = e->ke;
    const double eps = s->stage.eps[i], vol = s->mesh.vol[i];
    /* k equation: diffusion + eps_g mu_t* |dV/dr|^2 - eps_g rho_g eps_k - Pi_k */
    double Pk = (1.0 - eps) * s->stage.mutc[i] * 0.5 * (gV_l * gV_l + gV_r * gV_r);
    if (ke && i == N - 1) {
        /* the wall functions replace the wall cell's production and
         * dissipation, and drop its particle term (MFiX's form) */
        Pk = (1.0 - eps) * s->stage.Pk_w;
        s->stage.Dk[i] = (1.0 - eps) * s->stage.Dk_w;
        s->stage.Sk[i] = 0.0;
    }
    s->stage.Pk[i] = Pk;
    F[NV * i + 3] = FK_r - FK_l + vol * (Pk - s->stage.Dk[i] - s->stage.Sk[i]);
    if (absF)
        absF[NV * i + 3] = fabs(FK_r) + fabs(FK_l) + vol * (Pk + s->stage.Dk[i] + fabs(s->stage.Sk[i]));
    if (ke) {
        /* epsilon equation: (epsilon/k)(C1 P - C2 rho eps_g epsilon + C3 Pi_k), Pi_k = -Sk */
        const double r = s->stage.ee[i] / s->stage.kk[i];
        const double C3 = c->model.kinetic_theory == KT_AHMADI ? 0.0 : e->kep.C_eps3; /* Ahmadi: no particle term */
        F[NV * i + 4] =
            FE_r - FE_l + vol * r * (e->kep.C_eps1 * Pk - e->kep.C_eps2 * s->stage.Dk[i] - C3 * s->stage.Sk[i]);
        if (absF)
            absF[NV * i + 4] =
                fabs(FE_r) + fabs(FE_l) +
                vol * r * (e->kep.C_eps1 * Pk + e->kep.C_eps2 * s->stage.Dk[i] + C3 * fabs(s->stage.Sk[i]));
        if (i == N - 1) {
            /* the wall cell's epsilon from its k (wall function) */
            F[NV * i + 4] = x[NV * i + 4] - log(s->stage.eps_w);
            if (absF)
                absF[NV * i + 4] = 1.0;
        }
    } else if (i == N - 1 && c->model.gas_wall == GASWALL_FUNCTION) {
        /* wall function: k of the first cell from u_tau */
        double kw;
        int st;
        if ((st = ktc_kl_wall_k(&e->klp, fabs(e->ut), &kw)))
            return st;
        F[NV * i + 3] = x[NV * i + 3] - log(kw > 1e-300 ? kw : 1e-300);
        if (absF)
            absF[NV * i + 3] = 1.0;
    }
    return KTC_OK;
}

/* model.kFaceDiffusivity harmonic: the diffusion coefficient of k (sigma =
 * sigma_k) or epsilon (sigma_eps) at the face between cells i and i + 1, the
 * harmonic mean of the cells' (1 - eps)(mu + mu_t/sigma), each with its own
 * mu_t, as MFiX writes it (conv_dif_phi.f with AVG_X_H, docs/mfix-forms.md
 * section 6). Weighted by the half-cell distances, the two halves'
 * resistances in series: on a uniform grid 2 a b/(a + b), MFiX's form on its
 * uniform grids. */
static double harmonic_face(const riser_solver *s, int i, double mu, double sigma)
{
    const double da = (1.0 - s->stage.eps[i]) * (mu + s->stage.mutk[i] / sigma),
                 db = (1.0 - s->stage.eps[i + 1]) * (mu + s->stage.mutk[i + 1] / sigma);
    const double la = s->mesh.rf[i + 1] - s->mesh.rc[i], lb = s->mesh.rc[i + 1] - s->mesh.rf[i + 1];
    return (la + lb) * da * db / (la * db + lb * da);
}

/* the fluxes and gradients through the right face of cell i (the wall's for
 * the last cell), in the layout of assemble_cell's Fl */
static void right_face(const riser_solver *s, const eval_ctx *e, const double *x, int i, double *Fr)
{
    const riser_case *c = e->c;
    const int N = s->N, kl = e->tk, ke = e->ke;
    const double dw = s->mesh.delta_w;
    double FU_r, FV_r, FT_r, FK_r = 0, FE_r = 0, gU_r, gV_r;
    if (i < N - 1) {
        const double dr = s->mesh.rc[i + 1] - s->mesh.rc[i], a = s->mesh.af[i + 1];
        gU_r = (x[NV * (i + 1)] - x[NV * i]) / dr;
        gV_r = (x[NV * (i + 1) + 1] - x[NV * i + 1]) / dr;
        FU_r = a * 0.5 * (s->stage.mus[i] + s->stage.mus[i + 1]) * gU_r;
        const double epsf = 0.5 * (s->stage.eps[i] + s->stage.eps[i + 1]);
        FV_r = a * (1.0 - epsf) * (c->phys.mu + s->stage.mutf[i + 1]) * (x[NV * (i + 1) + 1] - x[NV * i + 1]) / dr;
        FT_r = a * 0.5 * (s->stage.Kt[i] + s->stage.Kt[i + 1]) * (s->stage.T[i + 1] - s->stage.T[i]) / dr;
        if (ke && c->model.k_face == KFACE_HARMONIC) {
            FK_r = a * harmonic_face(s, i, c->phys.mu, e->kep.sigma_k) * (s->stage.kk[i + 1] - s->stage.kk[i]) / dr;
            FE_r = a * harmonic_face(s, i, c->phys.mu, e->kep.sigma_eps) * (s->stage.ee[i + 1] - s->stage.ee[i]) / dr;
        } else {
            if (kl)
                FK_r = a * (1.0 - epsf) *
                       (c->phys.mu + s->stage.mutf[i + 1] / (ke ? e->kep.sigma_k : e->klp.sigma_k)) *
                       (s->stage.kk[i + 1] - s->stage.kk[i]) / dr;
            if (ke)
                FE_r = a * (1.0 - epsf) * (c->phys.mu + s->stage.mutf[i + 1] / e->kep.sigma_eps) *
                       (s->stage.ee[i + 1] - s->stage.ee[i]) / dr;
        }
    } else {
        const double a = s->mesh.af[N];
        gU_r = (s->stage.Uw - x[NV * i]) / dw;
        gV_r = -x[NV * i + 1] / dw;
        /* resolved wall: k = 0 on the wall (only the wall-function row is replaced below) */
        /* (k-epsilon: wall functions, no flux of k or epsilon through the wall) */
        if (kl && !ke)
            FK_r = -a * (1.0 - s->stage.eps[i]) * c->phys.mu * s->stage.kk[i] / dw;
        FU_r = -a * s->stage.tauw_s;
        FV_r = -a * s->stage.tauw_g;
        FT_r = a * (s->stage.qgen_w - s->stage.qdiss_w);
    }
    Fr[0] = FU_r;
    Fr[1] = FV_r;
    Fr[2] = FT_r;
    Fr[3] = FK_r;
    Fr[4] = gU_r;
    Fr[5] = gV_r;
    Fr[6] = FE_r;
}

/* residual rows of cell i from the stage arrays; *Fl carries the fluxes and
 * gradients through the left face (U, V, T, k fluxes, dU/dr, dV/dr) */
static int assemble_cell(riser_solver *s, const eval_ctx *e, const double *x, int i, double *Fl, double *F,
                         double *absF, double *contrib)
{
    const riser_case *c = e->c;
    const int kl = e->tk;
    int st;
    const double FU_l = Fl[0], FV_l = Fl[1], FT_l = Fl[2], FK_l = Fl[3], gU_l = Fl[4], gV_l = Fl[5], FE_l = Fl[6];
    double Fr[7];
    right_face(s, e, x, i, Fr);
    const double FU_r = Fr[0], FV_r = Fr[1], FT_r = Fr[2], FK_r = Fr[3], gU_r = Fr[4], gV_r = Fr[5], FE_r = Fr[6];
    const double U = x[NV * i], V = x[NV * i + 1], eps = s->stage.eps[i], T = s->stage.T[i];
    const double vol = s->mesh.vol[i];
    const double drag = s->stage.beta[i] * (V - U);
    const double wU = -eps * e->G, wg = eps * c->phys.rho_s * c->phys.g;
    const double wV = -(1.0 - eps) * e->G - (c->model.gas_weight ? (1.0 - eps) * c->phys.rho_g * c->phys.g : 0.0);
    F[NV * i] = FU_r - FU_l + vol * (wU + drag - wg);
    if (absF)
        absF[NV * i] = fabs(FU_r) + fabs(FU_l) + vol * (fabs(wU) + fabs(drag) + fabs(wg));
    F[NV * i + 1] = FV_r - FV_l + vol * (wV - drag);
    if (absF)
        absF[NV * i + 1] = fabs(FV_r) + fabs(FV_l) + vol * (fabs(wV) + fabs(drag));
    /* eq. (5): the local terms (closures-c), the conduction as the flux difference */
    ktc_energy_balance eb;
    {
        /* gamma of (7) from the cell stage (the same ktc_collisional_dissipation
         * call: bit for bit what the balance would evaluate), so that a
         * Jacobian colour re-assembling a row whose cell did not move does
         * not evaluate it again */
        const ktc_energy_state es = {eps, T, s->stage.g0[i], s->stage.beta[i],
                                     s->stage.mus[i] * 0.5 * (gU_l * gU_l + gU_r * gU_r), s->stage.S[i], 0.0,
                                     0.0, 0.0, s->stage.gcoll[i]};
        if ((st = ktc_energy_balance_cell(&e->eo, &e->part, &es, &eb)))
            return st;
    }
    s->stage.prod[i] = eb.terms.production;
    s->stage.gam[i] = eb.gamma;
    F[NV * i + 2] = FT_r - FT_l + vol * eb.sum;
    s->stage.cond[i] = (FT_r - FT_l) / vol;
    if (absF)
        absF[NV * i + 2] = fabs(FT_r) + fabs(FT_l) + vol * eb.magnitude;
    if (kl && (st = assemble_k_rows(s, e, x, i, gV_l, gV_r, FK_l, FK_r, FE_l, FE_r, F, absF)))
        return st;
    memcpy(Fl, Fr, sizeof Fr);
    /* contributions to the global constraints */
    /* (inventory mode with a uniform solids fraction holds the fraction
     * itself: its row has no cell contributions) */
    contrib[RISER_NG * i + 0] = c->op.mode == MODE_INVENTORY && !c->model.radial_momentum
                                    ? 0.0
                                    : eps * c->phys.rho_s * U * vol / (s->mesh.Vtot * e->Gs);
    contrib[RISER_NG * i + 1] = (1.0 - eps) * V * vol / (s->mesh.Vtot * e->Vs);
    contrib[RISER_NG * i + 2] = 0.0;
    contrib[RISER_NG * i + 3] = 0.0; /* (the continuation parameter's row: augment.c) */
    return KTC_OK;
}

/* every residual row from the stage arrays */
static int assemble(riser_solver *s, const eval_ctx *e, const double *x, double *F, double *absF, double *contrib)
{
    const int N = s->N, L = N - 1;
    int st;
    double Fl[7] = {0, 0, 0, 0, 0, 0, 0}; /* axis: no flux, no gradient */
    for (int i = 0; i < N; ++i)
        if ((st = assemble_cell(s, e, x, i, Fl, F, absF, contrib)))
            return st;
    rs_augment_contrib(s, x, contrib);
    {
        const double VN = x[NV * L + 1];
        double target;
        if (e->c->model.gas_wall == GASWALL_RESOLVED) {
            target = sqrt(fabs(e->nu_g * VN / s->mesh.delta_w));
        } else if (e->ke) {
            target = pow(e->kep.C_mu, 0.25) * sqrt(s->stage.kk[L]); /* the k-epsilon wall function's u_tau */
        } else {
            ktc_spalding_params sp;
            ktc_spalding_params_default(&sp);
            ktc_loglaw_params lp;
            ktc_loglaw_params_default(&lp);
            if ((st = e->kl ? ktc_loglaw_utau(&lp, fabs(VN), s->mesh.delta_w, e->nu_g, &target, NULL, NULL)
                            : ktc_spalding_utau(&sp, fabs(VN), s->mesh.delta_w, e->nu_g, &target, NULL, NULL)))
                return st;
        }
        contrib[RISER_NG * L + 2] = (e->ut - target) / s->u_ref;
    }
    for (int g = 0; g < RISER_NG; ++g) {
        double sum = 0;
        for (int i = 0; i < N; ++i)
            sum += contrib[RISER_NG * i + g];
        F[s->n + g] = g < 2 ? sum - 1.0 : sum;
        if (g == 0 && e->c->op.mode == MODE_INVENTORY && !e->c->model.radial_momentum)
            /* the uniform solids fraction held at the inventory's (its logit
             * is the global unknown): G_s follows from the solution */
            F[s->n] = x[s->n + 1] - log(e->c->op.mean_eps_target / (e->c->phys.eps_max - e->c->op.mean_eps_target));
        if (absF)
            absF[s->n + g] = 1.0;
    }
    rs_augment_rows(s, x, F, absF);
    if (!absF) {
        for (int k = 0; k < s->nt; ++k)
            if (!isfinite(F[k]))
                return KTC_ERANGE;
        return KTC_OK;
    }
    /* row scales: the sum of term magnitudes, floored at 1% of the mean over
     * the same equation's cells, so that rows whose terms all vanish (axis)
     * do not dominate the norm */
    for (int a = 0; a < NV; ++a) {
        double mean = 0;
        for (int i = 0; i < N; ++i)
            mean += absF[NV * i + a];
        mean /= N;
        for (int i = 0; i < N; ++i)
            if (absF[NV * i + a] < 1e-2 * mean)
                absF[NV * i + a] = 1e-2 * mean;
    }
    for (int k = 0; k < s->nt; ++k)
        if (!isfinite(F[k]) || !isfinite(absF[k]))
            return KTC_ERANGE;
    return KTC_OK;
}

/* Residuals F (length nt), absolute term sums absF (row scales; absF NULL:
 * not computed, as the Jacobian's perturbed evaluations need none), and the
 * per-cell contributions to the global constraints, with eps, g0 and the
 * pressure coefficient re-evaluated for the cells with states[i] != 0 (masks
 * covering states must cover cells too), the cell stage for the cells with
 * cells[i] != 0 and the face stage for the
 * faces with faces[f] != 0 only (the source stage where either reaches, the
 * wall stage with the wall cell); NULL masks: every cell and face. With masks
 * the stage arrays must hold the stages of a state from which x differs only
 * in what the masks cover (and the unknowns no stage reads: dP/dz, the
 * continuation parameter without arclength). Returns 0 or a ktc status. */
int rs_evaluate_masked(riser_solver *s, const double *x, double *F, double *absF, double *contrib,
                    const unsigned char *states, const unsigned char *cells, const unsigned char *faces)
{
    const int N = s->N;
    eval_ctx e;
    int st;
    s->stage.valid = 0;
    if ((st = eval_context(s, x, &e)))
        return st;
    for (int i = 0; i < N; ++i)
        if ((!states || states[i]) && (st = cell_state(s, &e, x, i)))
            return st;
    for (int i = 0; i < N; ++i)
        if ((!cells || cells[i]) && (st = cell_stage(s, &e, x, i)))
            return st;
    for (int f = 1; f < N; ++f)
        if ((!faces || faces[f]) && (st = face_stage(s, &e, x, f)))
            return st;
    boundary_faces(s);
    for (int i = 0; i < N; ++i) {
        /* cell i sees its own stage and faces i and i + 1 (face 0 copies face 1) */
        const int near = !cells || !faces || cells[i] || faces[i] || faces[i + 1] || (i == 0 && faces[1]);
        if (near && (st = source_stage(s, &e, x, i)))
            return st;
    }
    if ((!cells || cells[N - 1]) && (st = wall_stage(s, &e, x)))
        return st;
    if ((st = assemble(s, &e, x, F, absF, contrib)))
        return st;
    memcpy(s->stage.x, x, (size_t)s->nt * sizeof(double));
    s->stage.c = s->c;
    s->stage.valid = 1;
    return KTC_OK;
}

int rs_stages_of(const riser_solver *s, const double *x)
{
    return s->stage.valid && !memcmp(s->stage.x, x, (size_t)s->nt * sizeof(double)) &&
           !memcmp(&s->stage.c, &s->c, sizeof s->c);
}

int rs_evaluate(riser_solver *s, const double *x, double *F, double *absF, double *contrib)
{
    return rs_evaluate_masked(s, x, F, absF, contrib, NULL, NULL, NULL);
}
