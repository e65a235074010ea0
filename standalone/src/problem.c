/* The riser problem for Newton's method (newton.h): the residual of
 * residual.c, the finite-difference Jacobian and bordered solve of
 * jacobian.c, the riser's step bounds, pseudo-time mass matrix and step size,
 * and rs_newton, which solves the solver's state with the controls it is
 * given. */
#include "solver.h"

#include "newton.h"

/* the problem's state: the solver and the Jacobian's mode (solver.jacobian) */
typedef struct {
    riser_solver *s;
    int jac_full;
} riser_problem;

static int p_eval(void *ctx, const double *x, double *F, double *absF, int slot)
{
    riser_solver *s = ((riser_problem *)ctx)->s;
    return rs_evaluate_path(s, x, F, absF, slot ? s->contribt : s->contrib);
}

static int p_jacobian(void *ctx, const double *x, const double *F, double shift, const double *M)
{
    const riser_problem *p = ctx;
    return rs_jacobian(p->s, x, F, p->s->contrib, shift, M, p->jac_full);
}

static int p_solve(void *ctx, const double *F, double *dx)
{
    return rs_bordered_solve(((riser_problem *)ctx)->s, F, dx);
}

/* Mass matrix of the pseudo-time derivative at the state of the last evaluation:
 * U rows eps rho_s vol, V rows eps_g rho_g vol, energy rows (3/2) eps rho_s vol dT/dq. */
static void p_mass(void *ctx, double *M)
{
    const riser_solver *s = ((riser_problem *)ctx)->s;
    ktc_radial_params rp;
    rs_radial_params(&s->c, &rp);
    for (int i = 0; i < s->N; ++i) {
        M[NV * i] = s->stage.eps[i] * s->c.phys.rho_s * s->mesh.vol[i];
        M[NV * i + 1] = (1.0 - s->stage.eps[i]) * s->c.phys.rho_g * s->mesh.vol[i];
        /* T = P0/coeff(eps(q)): dT/dq = -T coeff'(eps)/coeff(eps) deps/dq */
        double g0, g0p, co, dco;
        const double e = s->stage.eps[i];
        ktc_radial_g0(&rp, e, &g0, &g0p);
        ktc_pressure_coeff(KTC_PRESSURE_LUN, e, g0, g0p, s->c.phys.rho_s, s->c.phys.e, &co, &dco);
        const double deps_dq = e * (1.0 - e / s->c.phys.eps_max);
        /* with a uniform solids fraction the unknown is ln T: dT/d ln T = T */
        M[NV * i + 2] = 1.5 * e * s->c.phys.rho_s * s->mesh.vol[i] *
                        (s->c.model.radial_momentum ? -s->stage.T[i] * dco / co * deps_dq : s->stage.T[i]);
        if (NV > 3) /* k = exp(z): dk/dz = k */
            M[NV * i + 3] = (1.0 - e) * s->c.phys.rho_g * s->mesh.vol[i] * s->stage.kk[i];
        if (NV > 4) /* epsilon = exp(z_e), its equation divided by nothing: d epsilon / d z_e = epsilon */
            M[NV * i + 4] = (1.0 - e) * s->c.phys.rho_g * s->mesh.vol[i] * s->stage.ee[i];
    }
    /* the wall cell's algebraic rows hold at every pseudo-time step (no mass):
     * epsilon from k by k-epsilon's wall functions, k from u_tau by k-l's (a
     * mass there let them lag behind k and u_tau, and the pseudo-transient
     * phase stalled on them) */
    const int L = s->N - 1;
    if (s->c.model.eddy_model == KTC_EDDY_K_EPSILON)
        M[NV * L + 4] = 0.0;
    else if (s->c.model.eddy_model == KTC_EDDY_KL && s->c.model.gas_wall == GASWALL_FUNCTION)
        M[NV * L + 3] = 0.0;
}

/* bounds: q, ln k, ln epsilon and ln P0 change by at most 2 per step,
 * velocities by 0.5 V_s plus half their size */
static double p_step_bound(void *ctx, const double *x, const double *dx)
{
    const riser_solver *s = ((riser_problem *)ctx)->s;
    double lam = 1.0;
    for (int k = 0; k < s->n; ++k) {
        if (k % NV >= 2) {
            if (fabs(dx[k]) * lam > 2.0)
                lam = 2.0 / fabs(dx[k]);
            continue;
        }
        double lim = 0.5 * s->c.op.Vs + 0.5 * fabs(x[k]);
        if (fabs(dx[k]) * lam > lim)
            lam = lim / fabs(dx[k]);
    }
    if (fabs(dx[s->n + 1]) * lam > 2.0)
        lam = 2.0 / fabs(dx[s->n + 1]);
    return lam;
}

/* the size the pseudo-time step control aims at: |dq| = 0.2 and a relative
 * velocity change of 5 % per step */
static double p_change(void *ctx, const double *x, const double *dx, double lam)
{
    const riser_solver *s = ((riser_problem *)ctx)->s;
    double chg = 0.0;
    for (int k = 0; k < s->n; ++k) {
        double rel =
            k % NV >= 2 ? fabs(lam * dx[k]) / 0.2 : fabs(lam * dx[k]) / (0.05 * (fabs(x[k]) + 0.1 * s->c.op.Vs));
        if (rel > chg)
            chg = rel;
    }
    return chg;
}

static void p_accept(void *ctx, int trial)
{
    riser_solver *s = ((riser_problem *)ctx)->s;
    if (trial)
        memcpy(s->contrib, s->contribt, (size_t)s->N * RISER_NG * sizeof(double));
    memcpy(s->eps_guess, s->stage.eps, (size_t)s->N * sizeof(double));
}

/* after a refused Newton step: central differences in the cell unknowns
 * (jacobian.c, central_minus: why), for the rest of this solve */
static int p_refine(void *ctx)
{
    riser_solver *s = ((riser_problem *)ctx)->s;
    if (s->jac.central)
        return 0;
    s->jac.central = 1;
    return 1;
}

static int p_factor_ok(void *ctx) { return ((riser_problem *)ctx)->s->jac.factor_ok; }

static void p_factor_forget(void *ctx) { ((riser_problem *)ctx)->s->jac.factor_ok = 0; }

static void p_trace_iter(void *ctx, int it, const double *x, const double *F, const double *absF, double r,
                         double dt)
{
    riser_solver *s = ((riser_problem *)ctx)->s;
    const riser_case *c = &s->c;
    int kw = 0;
    for (int k = 0; k < s->nt; ++k)
        if (fabs(F[k]) / absF[k] > fabs(F[kw]) / absF[kw])
            kw = k;
    fprintf(stderr, "  iter %3d  scaled residual %.3e (row %d: %s %d)  dpdz %.6g  T_axis %.3g  T_wall %.3g  dt %.3g\n",
            it, r, kw, kw >= s->n ? "global" : (kw % NV == 0 ? "U" : kw % NV == 1 ? "V" : kw % NV == 2 ? "T" : "k"),
            kw >= s->n ? kw - s->n : kw / NV, -x[s->n], s->stage.T[0], s->stage.T[s->N - 1], dt);
    if (kw >= s->n)
        return;
    rs_evaluate(s, x, s->Ft, s->w, s->contribt);
    int i = kw / NV;
    fprintf(
        stderr,
        "        cell %d r/R %.4f eps %.4g T %.4g U %.4g V %.4g | vol*: prod %.3g src %.3g dcoll %.3g ddrag %.3g | K "
        "%.3g mus %.3g | F %.3g abs %.3g\n",
        i, s->mesh.rc[i] / c->phys.R, s->stage.eps[i], s->stage.T[i], x[NV * i], x[NV * i + 1],
        s->mesh.vol[i] * s->stage.prod[i], s->mesh.vol[i] * s->stage.S[i],
        s->mesh.vol[i] * s->stage.gam[i] * s->stage.T[i], s->mesh.vol[i] * 3 * s->stage.beta[i] * s->stage.T[i],
        s->stage.Kt[i], s->stage.mus[i], F[kw], absF[kw]);
    if (i > 0 && i < s->N - 1)
        fprintf(stderr, "        neighbours: T %.4g | %.4g | %.4g ; eps %.4g | %.4g | %.4g\n", s->stage.T[i - 1],
                s->stage.T[i], s->stage.T[i + 1], s->stage.eps[i - 1], s->stage.eps[i], s->stage.eps[i + 1]);
}

static void p_trace_step(void *ctx, const double *x, const double *dx, double lam)
{
    (void)x;
    const riser_solver *s = ((riser_problem *)ctx)->s;
    int km = 0;
    for (int k = 0; k < s->nt; ++k)
        if (fabs(dx[k]) > fabs(dx[km]))
            km = k;
    fprintf(stderr, "        step bound %.3g; largest |dx| %.3g at %d; d(dpdz) %.3g d(lnP0) %.3g d(utau) %.3g\n", lam,
            dx[km], km, -dx[s->n], dx[s->n + 1], dx[s->n + 2]);
}

static void p_trace_fail(void *ctx, const double *x)
{
    riser_solver *s = ((riser_problem *)ctx)->s;
    rs_evaluate(s, x, s->Ft, s->w, s->contribt);
    fprintf(stderr, "  state at failure: i r/R eps T U V mu_t S prod\n");
    for (int i = 0; i < s->N; i += (s->N > 60 ? s->N / 30 : 1))
        fprintf(stderr, "  %4d %.4f %.4g %.4g %.4g %.4g %.3g %.3g %.3g\n", i, s->mesh.rc[i] / s->c.phys.R,
                s->stage.eps[i], s->stage.T[i], x[NV * i], x[NV * i + 1], s->stage.mutc[i], s->stage.S[i],
                s->stage.prod[i]);
}

static const char *p_strerror(int st) { return ktc_strerror(st); }

rs_controls rs_controls_of(const riser_case *c, double t_end)
{
    return (rs_controls){.tol = c->ctl.tol,
                         .max_iter = c->ctl.max_iter,
                         .newton_only = c->ctl.newton_only,
                         .jac_reuse = c->ctl.jac_reuse,
                         .verbose = c->ctl.verbose,
                         .jac_full = c->ctl.jac_full,
                         .t_end = t_end,
                         .time_limit = c->ctl.time_limit,
                         .dt_start = 0.0,
                         .dt_floor = 0.0};
}

int rs_newton(riser_solver *s, const rs_controls *ctl, riser_result *res, int *used_damping, int *used_ptc)
{
    riser_problem rp = {s, ctl->jac_full};
    const nl_problem p = {.n = s->nt,
                          .ctx = &rp,
                          .strerror = p_strerror,
                          .eval = p_eval,
                          .jacobian = p_jacobian,
                          .solve = p_solve,
                          .mass = p_mass,
                          .step_bound = p_step_bound,
                          .change = p_change,
                          .accept = p_accept,
                          .refine = p_refine,
                          .factor_ok = p_factor_ok,
                          .factor_forget = p_factor_forget,
                          .trace_iter = p_trace_iter,
                          .trace_step = p_trace_step,
                          .trace_fail = p_trace_fail};
    const nl_controls nc = {.tol = ctl->tol,
                            .max_iter = ctl->max_iter,
                            .newton_only = ctl->newton_only,
                            .jac_reuse = ctl->jac_reuse,
                            .verbose = ctl->verbose,
                            .t_end = ctl->t_end,
                            .time_limit = ctl->time_limit,
                            .dt_start = ctl->dt_start,
                            .dt_floor = ctl->dt_floor};
    /* no allocation in a solve: the solver's own vectors */
    nl_work w = {s->x, s->xt, s->F, s->Ft, s->absF, s->newton_w, s->dx, s->newton_m};
    nl_stats st = {res->newton_iterations, res->jacobians, res->max_scaled_residual, *used_damping, *used_ptc, ""};
    snprintf(st.fail, sizeof st.fail, "%s", s->fail);
    s->fresh = 0; /* x is about to move */
    s->jac.central = 0; /* forward differences until a Newton step is refused */
    const int rc = nl_solve(&p, &nc, &w, &st, KTC_ENOCONV);
    s->jac.central = 0;
    res->newton_iterations = st.iterations;
    res->jacobians = st.jacobians;
    res->max_scaled_residual = st.max_scaled_residual;
    *used_damping = st.used_damping;
    *used_ptc = st.used_ptc;
    snprintf(s->fail, sizeof s->fail, "%s", st.fail);
    return rc;
}
