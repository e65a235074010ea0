/* Fully developed riser flow: finite volumes on a radial grid, Newton's method
 * with a coloured finite-difference Jacobian, banded LU (GSL) with the global
 * unknowns bordered, damped Newton, pseudo-transient fallback, homotopy in the
 * energy equation, continuation in every physical parameter from an anchor case,
 * pseudo-arclength along that path, and a diagnosis of the failures.
 * All closures come from closures-c (ktc_*). */
#include "riser.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "ktc/ktc.h"

/* unknowns per cell: U, V, q = logit(eps/eps_max), and z = ln k with the k-l
 * gas model; band widths: cells i-1..i+1 */
#define NV (s->nv)
#define LB (s->lb)
#define UB (s->ub)
/* per-cell arrays written by the stages of one evaluation */
#define NSTAGE_CELL 23

struct riser_solver {
    riser_case c;
    int N, n, nt; /* cells, band unknowns (NV N), total (n + NG) */
    int nv, lb, ub; /* unknowns per cell (3, or 4 with k), band widths (2 nv - 1) */
    double *kk, *Pk, *Dk, *Sk; /* k-l model: k, its production, dissipation, particle sink */
    double *rf, *rc, *vol, *af, Vtot, delta_w;
    double *x, *xt, *F, *Ft, *absF, *w, *contrib, *contribt, *dx, *h;
    double *eps_guess;
    /* cell and face work arrays of the last evaluation */
    double *eps, *T, *g0, *beta, *mus, *Kt, *gam, *S, *mutc, *mutf, *prod, *nus, *kap, *t12x, *t2c;
    double *nut_s, *nuc_s, *cond, *ur, *mutf_raw, *pc;
    double Uw, cs_w, qgen_w, qdiss_w, tauw_g, tauw_s;
    gsl_matrix *AB, *Bm, *Cm, *Dm, *Sm;
    gsl_vector_uint *piv;
    gsl_permutation *perm;
    int have_state;
    /* the stage arrays (evaluate_masked) hold the stages of x_stages when
     * stages_valid; the local Jacobian saves them in stage_save and re-evaluates
     * the cells of mask only */
    int stages_valid;
    double *x_stages, *stage_save;
    riser_case c_stages;
    double **stage_cell[NSTAGE_CELL];
    unsigned char *mask;
    /* the built-in guess of riser_reset is in x, for the case fresh_case */
    int fresh, need_guess;
    /* the factorised Jacobian can serve chord steps (solver.jacobianReuse): a
     * Newton-mode one, or with a pseudo-time step of 1 s or more, from a solve
     * that converged or is running */
    int factor_ok;
    riser_case fresh_case;
    int skip_factor; /* test aid: leave the band matrix unfactorised */
    /* homotopy: energy rows are theta F_energy + (1 - theta) wT (ln T - ln Tref) */
    double theta, *wT, *lnTref;
    /* pseudo-arclength continuation: parameter x[n+3] = p / p_ref (key 1: G_s, 2: V_s);
     * row n+3 is sum_k wk tk (x_k - x0_k) - ds, or x[n+3] - 1 when inactive */
    int arc_key;
    double p_ref, arc_ds, *arc_t, *arc_x0, *arc_w;
    double u_ref;
    /* arclength along the continuation path (arc_key 3): the case is
     * blend(arc_a, arc_b, x[n+3]) with the solver controls of arc_ctl */
    riser_case arc_a, arc_b, arc_ctl;
    /* diagnosis of the last failed continuation: kind (DIAG_*) and text */
    int diag_kind;
    char diag[600];
    riser_profiles prof;
    char fail[1024];
};

enum { DIAG_NONE = 0, DIAG_FOLD = 1, DIAG_NO_T = 2, DIAG_PACKING = 3 };

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static double *dalloc(size_t n) { return calloc(n ? n : 1, sizeof(double)); }

/* The radial grid for radius (half-width) R: faces r_f = R tanh(b xi)/tanh(b),
 * clustered at the wall for b > 0, cell centres, volumes (per radian, or per m
 * of depth) and face areas. The continuation in R calls it at every step; the
 * unknowns are nondimensional in r/R, so a state carries over. */
static void set_grid(riser_solver *s, double R)
{
    const riser_case *c = &s->c;
    const int N = s->N;
    const double b = c->clustering;
    for (int f = 0; f <= N; ++f) {
        double xi = (double)f / N;
        s->rf[f] = b > 1e-6 ? R * tanh(b * xi) / tanh(b) : R * xi;
        s->af[f] = c->geometry == GEOM_PIPE ? s->rf[f] : 1.0;
    }
    s->rf[N] = R;
    s->Vtot = 0;
    for (int i = 0; i < N; ++i) {
        s->rc[i] = 0.5 * (s->rf[i] + s->rf[i + 1]);
        s->vol[i] = c->geometry == GEOM_PIPE
                        ? 0.5 * (s->rf[i + 1] * s->rf[i + 1] - s->rf[i] * s->rf[i])
                        : s->rf[i + 1] - s->rf[i];
        s->Vtot += s->vol[i];
    }
    s->delta_w = R - s->rc[N - 1];
}

riser_solver *riser_create(const riser_case *c)
{
    if (c->cells < 4)
        return NULL;
    riser_solver *s = calloc(1, sizeof *s);
    if (!s)
        return NULL;
    s->c = *c;
    const int N = c->cells;
    s->N = N;
    s->nv = c->eddy_model == EDDY_KL ? 4 : 3;
    s->lb = s->ub = 2 * s->nv - 1;
    s->n = NV * N;
    s->nt = s->n + RISER_NG;
    size_t nt = (size_t)s->nt, Nz = (size_t)N;
    double **arrs[] = {&s->x, &s->xt, &s->F, &s->Ft, &s->absF, &s->w, &s->dx, &s->h};
    for (size_t k = 0; k < sizeof arrs / sizeof arrs[0]; ++k)
        *arrs[k] = dalloc(nt);
    s->contrib = dalloc(Nz * RISER_NG);
    s->contribt = dalloc(Nz * RISER_NG);
    double **carr[] = {&s->rc, &s->vol, &s->eps_guess, &s->eps, &s->T, &s->g0, &s->beta, &s->mus,
                       &s->Kt, &s->gam, &s->S, &s->mutc, &s->prod, &s->nus, &s->kap, &s->t12x,
                       &s->t2c, &s->nut_s, &s->nuc_s, &s->cond, &s->ur, &s->kk, &s->Pk, &s->Dk, &s->Sk, &s->pc};
    for (size_t k = 0; k < sizeof carr / sizeof carr[0]; ++k)
        *carr[k] = dalloc(Nz);
    s->rf = dalloc(Nz + 1);
    s->wT = dalloc(Nz);
    s->lnTref = dalloc(Nz);
    s->theta = 1.0;
    s->arc_t = dalloc(nt);
    s->arc_x0 = dalloc(nt);
    s->arc_w = dalloc(nt);
    s->af = dalloc(Nz + 1);
    s->mutf = dalloc(Nz + 1);
    s->mutf_raw = dalloc(Nz + 1);
    s->AB = gsl_matrix_alloc((size_t)s->n, 2 * LB + UB + 1);
    s->Bm = gsl_matrix_alloc((size_t)s->n, RISER_NG);
    s->Cm = gsl_matrix_alloc(RISER_NG, (size_t)s->n);
    s->Dm = gsl_matrix_alloc(RISER_NG, RISER_NG);
    s->Sm = gsl_matrix_alloc(RISER_NG, RISER_NG);
    s->piv = gsl_vector_uint_alloc((size_t)s->n);
    s->perm = gsl_permutation_alloc(RISER_NG);
    riser_profiles *p = &s->prof;
    double **parr[] = {&p->r, &p->eps, &p->U, &p->V, &p->T, &p->Ps, &p->nu_s, &p->kappa, &p->mu_t,
                       &p->beta, &p->Gr, &p->prod, &p->src, &p->diss_coll, &p->diss_drag,
                       &p->t12x, &p->t2c, &p->t_eddy, &p->stokes, &p->re_p, &p->coll_ratio,
                       &p->cond, &p->k, &p->k_prod, &p->k_diss, &p->k_sink};
    for (size_t k = 0; k < sizeof parr / sizeof parr[0]; ++k)
        *parr[k] = dalloc(Nz);
    double **stage[NSTAGE_CELL] = {&s->eps, &s->T,  &s->g0,  &s->beta, &s->kk,   &s->nus, &s->nut_s, &s->nuc_s,
                                   &s->ur,  &s->kap, &s->mus, &s->Kt,   &s->gam,  &s->t12x, &s->t2c, &s->mutc,
                                   &s->S,   &s->Dk, &s->Sk,  &s->prod, &s->cond, &s->Pk,  &s->pc};
    memcpy(s->stage_cell, stage, sizeof stage);
    s->x_stages = dalloc(nt);
    s->stage_save = dalloc((size_t)NSTAGE_CELL * Nz + 2 * (Nz + 1) + 6);
    s->mask = calloc(4 * Nz + 4, 1); /* cells, faces, none, all */
    set_grid(s, c->R);
    s->need_guess = 1; /* computed by the first solve (inside its timing) */
    return s;
}

void riser_free(riser_solver *s)
{
    if (!s)
        return;
    double *all[] = {s->x, s->xt, s->F, s->Ft, s->absF, s->w, s->dx, s->h, s->contrib,
                     s->contribt, s->rc, s->vol, s->eps_guess, s->eps, s->T, s->g0, s->beta,
                     s->mus, s->Kt, s->gam, s->S, s->mutc, s->prod, s->nus, s->kap, s->t12x,
                     s->t2c, s->nut_s, s->nuc_s, s->cond, s->ur, s->kk, s->Pk, s->Dk, s->Sk, s->prof.k, s->prof.k_prod, s->prof.k_diss, s->prof.k_sink, s->arc_t, s->arc_x0, s->arc_w, s->rf, s->af, s->mutf, s->mutf_raw, s->wT, s->lnTref, s->prof.r, s->prof.eps, s->prof.U,
                     s->prof.V, s->prof.T, s->prof.Ps, s->prof.nu_s, s->prof.kappa, s->prof.mu_t,
                     s->prof.beta, s->prof.Gr, s->prof.prod, s->prof.src, s->prof.diss_coll,
                     s->prof.diss_drag, s->prof.t12x, s->prof.t2c, s->prof.t_eddy, s->prof.stokes,
                     s->prof.re_p, s->prof.coll_ratio, s->prof.cond};
    for (size_t k = 0; k < sizeof all / sizeof all[0]; ++k)
        free(all[k]);
    free(s->x_stages);
    free(s->stage_save);
    free(s->pc);
    free(s->mask);
    gsl_matrix_free(s->AB);
    gsl_matrix_free(s->Bm);
    gsl_matrix_free(s->Cm);
    gsl_matrix_free(s->Dm);
    gsl_matrix_free(s->Sm);
    gsl_vector_uint_free(s->piv);
    gsl_permutation_free(s->perm);
    free(s);
}

/* gas-source options of the case (the constant's form: ktc_source_form) */
static void source_params(const riser_case *c, ktc_gas_source_params *gsp)
{
    ktc_gas_source_params_default(gsp);
    gsp->c_source = c->c_source;
    gsp->fluctuations = c->source_fluctuations;
    gsp->form = c->source_form == SOURCE_KOCH ? KTC_SOURCE_KOCH : KTC_SOURCE_PAPER;
}

/* The gas source beta <u'.v'> of cell i (W/m3) at temperature T, with the
 * eddy viscosity mut (Pa s) the source sees, the drag coefficient beta and
 * t12x of that state: eq. (10)-(11) (paper or Koch constant), or Simonin's
 * beta k12 with k the k-l unknown or, for an algebraic gas model, the k its
 * eddy viscosity implies. */
static int cell_gas_source(const riser_solver *s, const ktc_gas_source_params *gsp, int i, double mut, double slip2,
                           double T, double beta, double t12x, double *S)
{
    const riser_case *c = &s->c;
    if (c->source_form != SOURCE_SIMONIN)
        return ktc_gas_source(gsp, s->eps[i], c->mu + mut, c->rho_s, c->d, slip2, T, S, NULL);
    ktc_kl_params kp;
    ktc_kl_params_default(&kp);
    double l, k, tL;
    int st;
    if ((st = ktc_mixing_length_nikuradse(c->R - s->rc[i], c->R, &l)))
        return st;
    if (c->eddy_model == EDDY_KL)
        k = s->kk[i];
    else if ((st = ktc_kl_k_from_viscosity(&kp, c->rho_g, l, mut, &k)))
        return st;
    if (!(k > 0.0)) {
        *S = 0.0;
        return KTC_OK;
    }
    if ((st = ktc_kl_lagrangian_time(&kp, l, k, &tL)))
        return st;
    return ktc_gas_source_simonin(beta, k, tL, t12x, S);
}

/* k-l constants; the near-wall damping only when the wall is resolved */
static void kl_params(const riser_case *c, ktc_kl_params *kp)
{
    ktc_kl_params_default(kp);
    if (c->gas_wall == GASWALL_FUNCTION)
        kp->A_mu = kp->A_eps = 0.0;
}

static void radial_params(const riser_case *c, ktc_radial_params *rp)
{
    ktc_radial_params_default(rp);
    rp->model = (ktc_radial_model)c->radial;
    rp->eps_max = c->eps_max;
}

/* eps from P_s(eps, T) = P0 (radial solids momentum: constant particle
 * pressure), by Newton's method safeguarded by bisection on [0, eps_max). */
static int eps_from_pressure_d(const riser_case *c, const ktc_radial_params *rp, double P0, double T,
                               double guess, double *eps_out, double *dlnp);

static int eps_from_pressure(const riser_case *c, const ktc_radial_params *rp, double P0, double T,
                             double guess, double *eps_out)
{
    return eps_from_pressure_d(c, rp, P0, T, guess, eps_out, NULL);
}

/* the same, with d eps / d ln P0 = coeff / coeff' at the last iterate */
static int eps_from_pressure_d(const riser_case *c, const ktc_radial_params *rp, double P0, double T,
                               double guess, double *eps_out, double *dlnp)
{
    double lo = 0.0, hi = c->eps_max, x = guess;
    if (!(x > lo && x < hi))
        x = 0.5 * (lo + hi);
    for (int it = 0; it < 200; ++it) {
        double g0, g0p, co, dco;
        int st = ktc_radial_g0(rp, x, &g0, &g0p);
        if (!st)
            st = ktc_pressure_coeff(KTC_PRESSURE_LUN, x, g0, g0p, c->rho_s, c->e, &co, &dco);
        if (st)
            return st;
        double f = co * T - P0;
        if (f > 0)
            hi = x;
        else
            lo = x;
        double xn = x - f / (dco * T);
        if (dlnp)
            *dlnp = dco > 0.0 ? co / dco : 0.0;
        if (!(xn > lo && xn < hi))
            xn = 0.5 * (lo + hi);
        if (fabs(xn - x) <= 1e-15 * x + 1e-300 || hi - lo <= 4e-16 * hi) {
            *eps_out = xn;
            return KTC_OK;
        }
        x = xn;
    }
    *eps_out = x;
    return KTC_ENOCONV;
}

static void path_case(riser_solver *s, double lam);
static void arc_weights(riser_solver *s);
static double arc_norm(const riser_solver *s, const double *a, const double *b);
/* Residual evaluation in stages. Each stage depends only on the state of the
 * cells it is given (and the global unknowns), which is what lets the
 * Jacobian (jacobian() below) re-evaluate the closures only where a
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
    int kl;
    ktc_radial_params rp;
    ktc_pl_params pl;
    ktc_gas_source_params gsp;
    ktc_kl_params klp;
    ktc_loglaw_params lp_w;
} eval_ctx;

/* the context of state x (sets the path case first along an arclength path) */
static int eval_context(riser_solver *s, const double *x, eval_ctx *e)
{
    if (s->arc_key == 3)
        path_case(s, x[s->n + 3]);
    const riser_case *c = &s->c;
    e->c = c;
    e->G = x[s->n];
    e->P0 = exp(x[s->n + 1]);
    e->ut = x[s->n + 2];
    e->Gs = s->arc_key == 1 ? x[s->n + 3] * s->p_ref : c->Gs;
    e->Vs = s->arc_key == 2 ? x[s->n + 3] * s->p_ref : c->Vs;
    if (!(e->Gs > 0.0 && e->Vs > 0.0))
        return KTC_EPARAM;
    e->nu_g = c->mu / c->rho_g;
    radial_params(c, &e->rp);
    e->pl = (ktc_pl_params){c->d, c->rho_s, c->e, c->free_path ? c->R : 0.0};
    source_params(c, &e->gsp);
    kl_params(c, &e->klp);
    e->kl = c->eddy_model == EDDY_KL;
    ktc_loglaw_params_default(&e->lp_w);
    return KTC_OK;
}

/* eps, g0 and the pressure coefficient of cell i (from q alone) */
static int cell_state(riser_solver *s, const eval_ctx *e, const double *x, int i)
{
    const riser_case *c = e->c;
    int st;
    /* eps = eps_max / (1 + exp(-q)) stays in (0, eps_max) */
    const double q = x[NV * i + 2];
    const double eps = c->eps_max / (1.0 + exp(-q));
    double g0, g0p, pc;
    if (!(eps > 0.0))
        return KTC_EEPS;
    if ((st = ktc_radial_g0(&e->rp, eps, &g0, &g0p)) ||
        (st = ktc_pressure_coeff(KTC_PRESSURE_LUN, eps, g0, g0p, c->rho_s, c->e, &pc, NULL)))
        return st;
    s->eps[i] = eps;
    s->g0[i] = g0;
    s->pc[i] = pc;
    return KTC_OK;
}

/* the closures of cell i at its eps, g0 (cell_state), its U, V and P0 */
static int cell_stage(riser_solver *s, const eval_ctx *e, const double *x, int i)
{
    const riser_case *c = e->c;
    int st;
    const double U = x[NV * i], V = x[NV * i + 1];
    const double eps = s->eps[i], g0 = s->g0[i];
    /* T from the constant particle pressure, T = P0 / coeff(eps) (eq. 4), is > 0 */
    const double T = e->P0 / s->pc[i];
    if (!isfinite(T) || T <= 0)
        return KTC_ETEMP;
    s->T[i] = T;
    double ur, beta, bpe;
    if ((st = ktc_slip_speed(U - V, T, c->drag_fluctuations, &ur)) ||
        (st = ktc_drag_wenyu(eps, c->rho_g, c->mu, c->d, ur, &beta, &bpe)))
        return st;
    ktc_pl_result r;
    if ((st = ktc_pl_transport(&e->pl, eps, T, g0, c->jr_limit ? 0.0 : bpe / c->rho_s, 0.0, 0.0, &r)))
        return st;
    double gam = 0.0;
    if (c->collisional_dissipation &&
        (st = ktc_collisional_dissipation(eps, T, g0, c->rho_s, c->d, c->e, &gam, NULL)))
        return st;
    s->beta[i] = beta;
    s->kk[i] = e->kl ? exp(x[NV * i + 3]) : 0.0;
    if (e->kl && !(s->kk[i] > 0.0 && isfinite(s->kk[i])))
        return KTC_ERANGE;
    s->nus[i] = c->particle_stresses ? r.nu_t + (c->collisional_stresses ? r.nu_c : 0.0) : 0.0;
    s->nut_s[i] = r.nu_t;
    s->nuc_s[i] = c->collisional_stresses ? r.nu_c : 0.0;
    s->ur[i] = ur;
    s->kap[i] = c->conduction ? c->cond_scale * (r.kappa_t + (c->collisional_stresses ? r.kappa_c : 0.0)) : 0.0;
    s->mus[i] = eps * c->rho_s * s->nus[i];
    s->Kt[i] = 1.5 * eps * c->rho_s * s->kap[i];
    s->gam[i] = gam;
    /* time scales (A4), (A5) (regime.h); no collisions (1/t2_c = 0): infinite */
    if ((st = ktc_relaxation_time(c->rho_s, bpe, &s->t12x[i])))
        return st;
    if (ktc_time_scale(r.inv_t2c, 0.0, &s->t2c[i]) != KTC_OK)
        s->t2c[i] = INFINITY;
    return KTC_OK;
}

/* gas eddy viscosity at the interior face f (1 <= f < N) */
static int face_stage(riser_solver *s, const eval_ctx *e, const double *x, int f)
{
    const riser_case *c = e->c;
    int st;
    const double y = c->R - s->rf[f];
    double l, fvd = 1.0, mut, psi = 1.0;
    if ((st = ktc_mixing_length_nikuradse(y, c->R, &l)))
        return st;
    if (c->gas_wall == GASWALL_RESOLVED && !e->kl &&
        (st = ktc_van_driest(y * fabs(e->ut) / e->nu_g, c->A_plus, &fvd)))
        return st;
    l *= fvd;
    const double dVdr = (x[NV * f + 1] - x[NV * (f - 1) + 1]) / (s->rc[f] - s->rc[f - 1]);
    if (e->kl) {
        /* k at the face: arithmetic mean of the cells */
        if ((st = ktc_kl_viscosity(&e->klp, c->rho_g, e->nu_g, l, y, 0.5 * (s->kk[f - 1] + s->kk[f]), &mut,
                                   NULL)))
            return st;
    } else if (c->eddy_model == EDDY_REICHARDT) {
        if ((st = ktc_eddy_viscosity_reichardt(c->rho_g, e->lp_w.kappa, fabs(e->ut), c->R, y, &mut)))
            return st;
        mut *= fvd * fvd;
    } else if ((st = ktc_mixing_length_viscosity(c->rho_g, l, dVdr, &mut))) {
        return st;
    } else if (c->eddy_model == EDDY_MIXING_LENGTH_FLOOR) {
        double mR;
        if ((st = ktc_eddy_viscosity_reichardt(c->rho_g, e->lp_w.kappa, fabs(e->ut), c->R, y, &mR)) ||
            (st = ktc_eddy_viscosity_floor(mut, mR * fvd * fvd, &mut)))
            return st;
    }
    if (c->psi && (st = ktc_psi(0.5 * (s->eps[f - 1] + s->eps[f]), &psi, NULL)))
        return st;
    s->mutf[f] = psi * mut;
    s->mutf_raw[f] = mut;
    return KTC_OK;
}

/* the axis and wall faces: extrapolated on the axis (dV/dr = 0), zero at the wall */
static void boundary_faces(riser_solver *s)
{
    const int N = s->N;
    s->mutf[0] = N > 1 ? s->mutf[1] : 0.0;
    s->mutf[N] = 0.0;
    s->mutf_raw[0] = N > 1 ? s->mutf_raw[1] : 0.0;
    s->mutf_raw[N] = 0.0;
}

/* mu_t at the centre of cell i, its gas source, and the k-l dissipation and
 * particle sink (the k production needs the face gradients: in the assembly) */
static int source_stage(riser_solver *s, const eval_ctx *e, const double *x, int i)
{
    const riser_case *c = e->c;
    int st;
    s->mutc[i] = 0.5 * (s->mutf[i] + s->mutf[i + 1]);
    s->S[i] = 0.0;
    if (c->gas_source) {
        const double dU = x[NV * i] - x[NV * i + 1];
        /* the source's eddy viscosity: psi-reduced (mu_t*) or not (model.psiInSource) */
        const double mut_src = c->psi_in_source ? s->mutc[i] : 0.5 * (s->mutf_raw[i] + s->mutf_raw[i + 1]);
        if ((st = cell_gas_source(s, &e->gsp, i, mut_src, dU * dU, s->T[i], s->beta[i], s->t12x[i], &s->S[i])))
            return st;
    }
    if (!e->kl)
        return KTC_OK;
    const double y = c->R - s->rc[i];
    double l;
    if ((st = ktc_mixing_length_nikuradse(y, c->R, &l)) ||
        (st = ktc_kl_dissipation(&e->klp, c->rho_g, e->nu_g, l, y, s->kk[i], &s->Dk[i], NULL)))
        return st;
    s->Dk[i] *= 1.0 - s->eps[i];
    s->Sk[i] = 0.0;
    if (c->kl_sink &&
        (st = ktc_kl_particle_sink(&e->klp, s->beta[i], 1.0 / s->t12x[i], l, s->kk[i], &s->Sk[i])))
        return st;
    return KTC_OK;
}

/* wall: Johnson-Jackson or Jenkins-Louge for the solids, resolved or log-law
 * for the gas */
static int wall_stage(riser_solver *s, const eval_ctx *e, const double *x)
{
    const riser_case *c = e->c;
    const int L = s->N - 1;
    const double dw = s->delta_w;
    int st;
    if (!c->particle_stresses) {
        /* no solids stresses: no wall shear, the wall exchanges no energy */
        s->Uw = x[NV * L];
        s->cs_w = s->qgen_w = s->qdiss_w = s->tauw_s = 0.0;
    } else if (c->wall_model == WALL_JENKINS_LOUGE) {
        /* sliding: the wall shear is mu_w P_s against the slip, with P_s = P0
         * (uniform across the pipe). The theory holds while the slip is large
         * against sqrt(3 T) (all collisions slide); below that speed the
         * direction is interpolated (ktc_jl_wall_shear: tau = mu_w P_s u /
         * sqrt(u^2 + u0^2), u0 = sqrt(3 T) + 1e-6 V_s, u the wall-cell
         * velocity), so the shear goes to zero with the slip and the residual
         * stays differentiable. */
        const ktc_jl_params jlp = {c->mu_w, c->e_w};
        double qg, qd;
        const double UN = x[NV * L];
        if ((st = ktc_jl_wall(&jlp, e->P0, s->T[L], NULL, &qg, &qd)) ||
            (st = ktc_jl_wall_shear(&jlp, e->P0, s->T[L], UN, 1e-6 * e->Vs, &s->tauw_s, NULL)))
            return st;
        s->Uw = s->mus[L] > 0.0 ? UN - s->tauw_s * dw / s->mus[L] : UN;
        s->cs_w = s->Uw != 0.0 ? s->tauw_s / s->Uw : 0.0;
        s->qgen_w = qg;
        s->qdiss_w = qd;
    } else {
        double cs, qg, qd;
        if ((st = ktc_jj_wall(&(ktc_jj_params){c->phi, c->e_w, c->eps_max}, s->eps[L], s->g0[L], c->rho_s,
                              s->T[L], 0.0, &cs, NULL, NULL)))
            return st;
        const double k = s->mus[L];
        s->Uw = k * x[NV * L] / (k + cs * dw);
        if ((st = ktc_jj_wall(&(ktc_jj_params){c->phi, c->e_w, c->eps_max}, s->eps[L], s->g0[L], c->rho_s,
                              s->T[L], s->Uw, &cs, &qg, &qd)))
            return st;
        s->cs_w = cs;
        s->qgen_w = qg;
        s->qdiss_w = qd;
        s->tauw_s = cs * s->Uw;
    }
    const double VN = x[NV * L + 1];
    if (c->gas_wall == GASWALL_RESOLVED) {
        s->tauw_g = (1.0 - s->eps[L]) * c->mu * VN / dw;
    } else {
        double us;
        ktc_loglaw_params lp;
        ktc_loglaw_params_default(&lp);
        if ((st = ktc_loglaw_utau(&lp, fabs(VN), dw, e->nu_g, &us, NULL, NULL)))
            return st;
        s->tauw_g = (1.0 - s->eps[L]) * c->rho_g * us * us * (VN >= 0 ? 1.0 : -1.0);
    }
    return KTC_OK;
}

/* residual rows of cell i from the stage arrays; *Fl carries the fluxes and
 * gradients through the left face (U, V, T, k fluxes, dU/dr, dV/dr) */
static int assemble_cell(riser_solver *s, const eval_ctx *e, const double *x, int i, double *Fl, double *F,
                         double *absF, double *contrib)
{
    const riser_case *c = e->c;
    const int N = s->N, kl = e->kl;
    const double dw = s->delta_w;
    double FU_r, FV_r, FT_r, FK_r = 0, gU_r, gV_r;
    const double FU_l = Fl[0], FV_l = Fl[1], FT_l = Fl[2], FK_l = Fl[3], gU_l = Fl[4], gV_l = Fl[5];
    if (i < N - 1) {
        const double dr = s->rc[i + 1] - s->rc[i], a = s->af[i + 1];
        gU_r = (x[NV * (i + 1)] - x[NV * i]) / dr;
        gV_r = (x[NV * (i + 1) + 1] - x[NV * i + 1]) / dr;
        FU_r = a * 0.5 * (s->mus[i] + s->mus[i + 1]) * gU_r;
        const double epsf = 0.5 * (s->eps[i] + s->eps[i + 1]);
        FV_r = a * (1.0 - epsf) * (c->mu + s->mutf[i + 1]) * (x[NV * (i + 1) + 1] - x[NV * i + 1]) / dr;
        FT_r = a * 0.5 * (s->Kt[i] + s->Kt[i + 1]) * (s->T[i + 1] - s->T[i]) / dr;
        if (kl)
            FK_r = a * (1.0 - epsf) * (c->mu + s->mutf[i + 1] / e->klp.sigma_k) * (s->kk[i + 1] - s->kk[i]) / dr;
    } else {
        const double a = s->af[N];
        gU_r = (s->Uw - x[NV * i]) / dw;
        gV_r = -x[NV * i + 1] / dw;
        /* resolved wall: k = 0 on the wall (only the wall-function row is replaced below) */
        if (kl)
            FK_r = -a * (1.0 - s->eps[i]) * c->mu * s->kk[i] / dw;
        FU_r = -a * s->tauw_s;
        FV_r = -a * s->tauw_g;
        FT_r = a * (s->qgen_w - s->qdiss_w);
    }
    const double U = x[NV * i], V = x[NV * i + 1], eps = s->eps[i], T = s->T[i];
    const double vol = s->vol[i];
    const double drag = s->beta[i] * (V - U);
    const double wU = -eps * e->G, wg = eps * c->rho_s * c->g, wV = -(1.0 - eps) * e->G;
    F[NV * i] = FU_r - FU_l + vol * (wU + drag - wg);
    absF[NV * i] = fabs(FU_r) + fabs(FU_l) + vol * (fabs(wU) + fabs(drag) + fabs(wg));
    F[NV * i + 1] = FV_r - FV_l + vol * (wV - drag);
    absF[NV * i + 1] = fabs(FV_r) + fabs(FV_l) + vol * (fabs(wV) + fabs(drag));
    const double prod = c->shear_production ? s->mus[i] * 0.5 * (gU_l * gU_l + gU_r * gU_r) : 0;
    const double dcol = s->gam[i] * T, ddrag = c->drag_dissipation ? 3.0 * s->beta[i] * T : 0;
    s->prod[i] = prod;
    F[NV * i + 2] = FT_r - FT_l + vol * (prod + s->S[i] - dcol - ddrag);
    s->cond[i] = (FT_r - FT_l) / vol;
    absF[NV * i + 2] = fabs(FT_r) + fabs(FT_l) + vol * (prod + s->S[i] + dcol + ddrag);
    if (s->theta < 1.0) {
        const double hom = s->wT[i] * (log(T) - s->lnTref[i]);
        F[NV * i + 2] = s->theta * F[NV * i + 2] + (1.0 - s->theta) * hom;
        absF[NV * i + 2] = s->theta * absF[NV * i + 2] + (1.0 - s->theta) * s->wT[i];
    }
    if (kl) {
        /* k equation: diffusion + eps_g mu_t* |dV/dr|^2 - eps_g rho_g eps_k - Pi_k */
        const double Pk = (1.0 - eps) * s->mutc[i] * 0.5 * (gV_l * gV_l + gV_r * gV_r);
        s->Pk[i] = Pk;
        F[NV * i + 3] = FK_r - FK_l + vol * (Pk - s->Dk[i] - s->Sk[i]);
        absF[NV * i + 3] = fabs(FK_r) + fabs(FK_l) + vol * (Pk + s->Dk[i] + s->Sk[i]);
        if (i == N - 1 && c->gas_wall == GASWALL_FUNCTION) {
            /* wall function: k of the first cell from u_tau */
            double kw;
            int st;
            if ((st = ktc_kl_wall_k(&e->klp, fabs(e->ut), &kw)))
                return st;
            F[NV * i + 3] = x[NV * i + 3] - log(kw > 1e-300 ? kw : 1e-300);
            absF[NV * i + 3] = 1.0;
        }
    }
    Fl[0] = FU_r;
    Fl[1] = FV_r;
    Fl[2] = FT_r;
    Fl[3] = FK_r;
    Fl[4] = gU_r;
    Fl[5] = gV_r;
    /* contributions to the global constraints */
    contrib[RISER_NG * i + 0] = eps * c->rho_s * U * vol / (s->Vtot * e->Gs);
    contrib[RISER_NG * i + 1] = (1.0 - eps) * V * vol / (s->Vtot * e->Vs);
    contrib[RISER_NG * i + 2] = 0.0;
    contrib[RISER_NG * i + 3] = 0.0;
    if (s->arc_key)
        for (int a = 0; a < NV; ++a)
            contrib[RISER_NG * i + 3] += s->arc_w[NV * i + a] * s->arc_t[NV * i + a] * (x[NV * i + a] - s->arc_x0[NV * i + a]);
    return KTC_OK;
}

/* every residual row from the stage arrays */
static int assemble(riser_solver *s, const eval_ctx *e, const double *x, double *F, double *absF, double *contrib)
{
    const int N = s->N, L = N - 1;
    int st;
    double Fl[6] = {0, 0, 0, 0, 0, 0}; /* axis: no flux, no gradient */
    for (int i = 0; i < N; ++i)
        if ((st = assemble_cell(s, e, x, i, Fl, F, absF, contrib)))
            return st;
    {
        const double VN = x[NV * L + 1];
        double target;
        if (e->c->gas_wall == GASWALL_RESOLVED) {
            target = sqrt(fabs(e->nu_g * VN / s->delta_w));
        } else {
            ktc_loglaw_params lp;
            ktc_loglaw_params_default(&lp);
            if ((st = ktc_loglaw_utau(&lp, fabs(VN), s->delta_w, e->nu_g, &target, NULL, NULL)))
                return st;
        }
        contrib[RISER_NG * L + 2] = (e->ut - target) / s->u_ref;
    }
    for (int g = 0; g < RISER_NG; ++g) {
        double sum = 0;
        for (int i = 0; i < N; ++i)
            sum += contrib[RISER_NG * i + g];
        F[s->n + g] = g < 2 ? sum - 1.0 : sum;
        absF[s->n + g] = 1.0;
    }
    if (s->arc_key) {
        for (int k = s->n; k < s->nt; ++k)
            F[s->n + 3] += s->arc_w[k] * s->arc_t[k] * (x[k] - s->arc_x0[k]);
        F[s->n + 3] -= s->arc_ds;
    } else {
        F[s->n + 3] = x[s->n + 3] - 1.0;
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

/* Residuals F (length nt), absolute term sums absF (row scales), and the
 * per-cell contributions to the global constraints, with eps, g0 and the
 * pressure coefficient re-evaluated for the cells with states[i] != 0 (masks
 * covering states must cover cells too), the cell stage for the cells with
 * cells[i] != 0 and the face stage for the
 * faces with faces[f] != 0 only (the source stage where either reaches, the
 * wall stage with the wall cell); NULL masks: every cell and face. With masks
 * the stage arrays must hold the stages of a state from which x differs only
 * in what the masks cover (and the unknowns no stage reads: dP/dz, the
 * continuation parameter without arclength). Returns 0 or a ktc status. */
static int evaluate_masked(riser_solver *s, const double *x, double *F, double *absF, double *contrib,
                           const unsigned char *states, const unsigned char *cells, const unsigned char *faces)
{
    const int N = s->N;
    eval_ctx e;
    int st;
    s->stages_valid = 0;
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
    memcpy(s->x_stages, x, (size_t)s->nt * sizeof(double));
    s->c_stages = s->c;
    s->stages_valid = 1;
    return KTC_OK;
}

static int evaluate(riser_solver *s, const double *x, double *F, double *absF, double *contrib)
{
    return evaluate_masked(s, x, F, absF, contrib, NULL, NULL, NULL);
}

/* the guess's local granular energy balance of one cell (riser_reset) */
typedef struct guess_ctx {
    riser_solver *s;
    const ktc_radial_params *rp;
    int i;
    double dU;
    ktc_gas_source_params gsp;
} guess_ctx;

/* the local balance of cell g->i at T = e^lnT, without transport:
 * ln(gas source) - ln(collisional + drag dissipation), nearly linear in ln T
 * (source and dissipation are near powers of T); -1e3 without a source */
static double local_balance(double lnT, void *ctx)
{
    const guess_ctx *g = ctx;
    const riser_solver *s = g->s;
    const riser_case *c = &s->c;
    const int i = g->i;
    const double T = exp(lnT);
    double S = 0, gam = 0, beta, bpe, ur, g0;
    ktc_radial_g0(g->rp, s->eps[i], &g0, NULL);
    ktc_slip_speed(g->dU, T, c->drag_fluctuations, &ur);
    ktc_drag_wenyu(s->eps[i], c->rho_g, c->mu, c->d, ur, &beta, &bpe);
    double t12x = 1.0;
    ktc_relaxation_time(c->rho_s, bpe, &t12x);
    cell_gas_source(s, &g->gsp, i, s->mutc[i], g->dU * g->dU, T, beta, t12x, &S);
    if (c->collisional_dissipation)
        ktc_collisional_dissipation(s->eps[i], T, g0, c->rho_s, c->d, c->e, &gam, NULL);
    const double D = (gam + 3.0 * beta) * T;
    return S > 0.0 && D > 0.0 ? log(S) - log(D) : (S > 0.0 ? 1e3 : -1e3);
}

/* The root of a decreasing f in [a, b] by the Illinois variant of regula
 * falsi (the end kept has its value halved), until the bracket is shorter
 * than tol (at most 100 steps). Without a sign change: b if f > 0 throughout,
 * a if f < 0. Used by the built-in guess. */
static void illinois(double (*f)(double, void *), void *ctx, double a, double b, double tol, double *root)
{
    double fa = f(a, ctx), fb = f(b, ctx);
    if (!(fa > 0.0 && fb < 0.0)) {
        *root = fa > 0.0 ? b : a;
        return;
    }
    double x = 0.5 * (a + b);
    for (int k = 0; k < 100 && fabs(b - a) > tol; ++k) {
        x = b - fb * (b - a) / (fb - fa);
        if (!(x > fmin(a, b) && x < fmax(a, b)))
            x = 0.5 * (a + b);
        const double fx = f(x, ctx);
        if (fx == 0.0 || !isfinite(fx))
            break;
        if ((fx > 0.0) != (fb > 0.0)) {
            a = b; /* the root lies between b and x */
            fa = fb;
        } else {
            fa *= 0.5; /* a kept again: halve its value */
        }
        b = x;
        fb = fx;
    }
    *root = x;
}

/* The built-in guess: a turbulent single-phase gas profile (1/7 power law,
 * Blasius wall shear), the solids at the terminal slip, then the local
 * algebraic energy balance for T and P0 from the solids flux (the homotopy
 * starts from this guess's mean T). */
void riser_reset(riser_solver *s)
{
    s->fresh = 0;
    s->need_guess = 0;
    s->x[s->n + 3] = 1.0;
    const riser_case *c = &s->c;
    const int N = s->N;
    const double nu = c->mu / c->rho_g, Dh = c->geometry == GEOM_PIPE ? 2 * c->R : 4 * c->R;
    const double Re = c->Vs * Dh / nu, f = 0.316 * pow(Re, -0.25);
    const double tauw = f * c->rho_g * c->Vs * c->Vs / 8.0;
    s->u_ref = sqrt(tauw / c->rho_g);
    /* terminal velocity from the drag law (fixed point) */
    double vt = 0.5;
    for (int k = 0; k < 100; ++k) {
        double bpe;
        if (ktc_drag_wenyu(0.0, c->rho_g, c->mu, c->d, vt, NULL, &bpe))
            break;
        vt = 0.5 * vt + 0.5 * (c->rho_s - c->rho_g) * c->g / bpe;
    }
    double Um = c->Vs - vt;
    if (Um < 0.3 * c->Vs)
        Um = 0.3 * c->Vs;
    double eps0 = c->Gs / (c->rho_s * Um);
    if (eps0 > 0.3)
        eps0 = 0.3;
    if (eps0 < 1e-10)
        eps0 = 1e-10;
    double shape_mean = 0;
    for (int i = 0; i < N; ++i)
        shape_mean += pow(1.0 - s->rc[i] / c->R, 1.0 / 7.0) * s->vol[i];
    shape_mean /= s->Vtot;
    const double T0 = 0.05;
    s->x[s->n] = -(eps0 * c->rho_s * c->g + (c->geometry == GEOM_PIPE ? 2.0 : 1.0) * tauw / c->R);
    for (int i = 0; i < N; ++i) {
        double sh = pow(1.0 - s->rc[i] / c->R, 1.0 / 7.0) / shape_mean;
        double V = c->Vs / (1 - eps0) * sh;
        s->x[NV * i] = Um * (0.2 + 0.8 * sh);
        s->x[NV * i + 1] = V;
        s->x[NV * i + 2] = log(eps0 / (c->eps_max - eps0));
        if (NV > 3) {
            /* k: single-phase pipe shape, about 3.3 u_tau^2 near the wall and
             * u_tau^2 on the axis (Laufer's measurements) */
            const double yw = (c->R - s->rc[i]) / c->R;
            s->x[NV * i + 3] = log(s->u_ref * s->u_ref * (1.0 + 2.3 * exp(-yw / 0.1)));
        }
        s->eps_guess[i] = eps0;
    }
    ktc_radial_params rp;
    radial_params(c, &rp);
    double P0 = 1.0;
    ktc_particle_pressure(&rp, eps0, T0, c->rho_s, c->e, &P0, NULL, NULL);
    s->x[s->n + 1] = log(P0);
    s->x[s->n + 2] = s->u_ref;
    /* Better start: the local algebraic granular energy balance of each cell
     * (gas source = collisional + drag dissipation, no transport) on the
     * evaluated eddy viscosity, then P0 chosen so that the solids flux matches.
     * Three sweeps of this fixed point are enough for a start. */
    for (int sweep = 0; sweep < 3; ++sweep) {
        if (evaluate(s, s->x, s->F, s->absF, s->contrib))
            break;
        guess_ctx g = {.s = s, .rp = &rp};
        source_params(c, &g.gsp);
        for (int i = 0; i < N; ++i) {
            double T = T0;
            if (c->gas_source) {
                g.i = i;
                g.dU = s->x[NV * i] - s->x[NV * i + 1];
                /* the local balance: S(T) = (gamma + 3 beta) T, in ln T */
                double lnT;
                illinois(local_balance, &g, log(1e-8), log(1e3), 1e-10, &lnT);
                T = exp(lnT);
            }
            if (T < 1e-6)
                T = 1e-6;
            s->T[i] = T;
        }
        /* P0 from the solids flux: Newton in ln P0 inside a bracket (the flux
         * grows with P0; d eps / d ln P0 = coeff / coeff' at fixed T) */
        double lo = log(1e-12), hi = log(1e8), y = s->x[s->n + 1];
        if (!(y > lo && y < hi))
            y = 0.5 * (lo + hi);
        for (int k = 0; k < 100; ++k) {
            double flux = 0, dflux = 0;
            double *dl = s->Ft; /* scratch: d eps_i / d ln P0 */
            for (int i = 0; i < N; ++i) {
                double e_i = 0.0, d_i = 0.0;
                if (eps_from_pressure_d(c, &rp, exp(y), s->T[i], s->eps_guess[i], &e_i, &d_i))
                    e_i = 0, d_i = 0;
                s->eps_guess[i] = e_i;
                dl[i] = d_i;
                flux += e_i * c->rho_s * s->x[NV * i] * s->vol[i];
                dflux += d_i * c->rho_s * s->x[NV * i] * s->vol[i];
            }
            const double fl = flux / s->Vtot - c->Gs;
            if (fl > 0)
                hi = y;
            else
                lo = y;
            double yn = dflux != 0.0 ? y - fl * s->Vtot / dflux : 0.5 * (lo + hi);
            if (!(yn > lo && yn < hi))
                yn = 0.5 * (lo + hi);
            const int done = fabs(yn - y) <= 1e-13 * (1.0 + fabs(y)) || hi - lo <= 1e-13 * (1.0 + fabs(y));
            /* first-order prediction of each eps at the new P0: the start of its Newton solve */
            for (int i = 0; i < N; ++i) {
                const double ep = s->eps_guess[i] + dl[i] * (yn - y);
                if (ep > 0.0 && ep < c->eps_max)
                    s->eps_guess[i] = ep;
            }
            y = yn;
            if (done)
                break;
        }
        s->x[s->n + 1] = y;
        for (int i = 0; i < N; ++i) {
            double e_i = 0.0;
            if (eps_from_pressure(c, &rp, exp(y), s->T[i], s->eps_guess[i], &e_i))
                e_i = 0;
            if (e_i < 1e-12)
                e_i = 1e-12;
            if (e_i > 0.999 * c->eps_max)
                e_i = 0.999 * c->eps_max;
            s->eps_guess[i] = e_i;
            s->x[NV * i + 2] = log(e_i / (c->eps_max - e_i));
        }
    }
    s->x[s->n + 3] = 1.0;
    s->have_state = 0;
    s->fresh = 1;
    s->fresh_case = s->c;
}

/* the built-in guess for the current case, unless x holds it already */
static void reset_if_needed(riser_solver *s)
{
    if (!(s->fresh && !memcmp(&s->fresh_case, &s->c, sizeof s->c)))
        riser_reset(s);
}

static int bordered_factor(riser_solver *s);

/* finite-difference steps of every unknown at x */
static void fd_steps(riser_solver *s, const double *x)
{
    const int n = s->n, nt = s->nt;
    for (int j = 0; j < nt; ++j)
        s->h[j] = 1e-7 * (fabs(x[j]) + (j < n ? (j % NV >= 2 ? 1.0 : s->c.Vs) : 1.0));
    s->h[n] = 1e-7 * (fabs(x[n]) + 10.0);
    s->h[n + 2] = 1e-7 * (fabs(x[n + 2]) + s->u_ref);
}

/* column j (a cell unknown) of the band block and of C from the perturbed
 * residual Ft; rows are those of cells i-1 .. i+1 (the stencil) */
static void set_cell_column(riser_solver *s, int j, const double *F, const double *contrib)
{
    const int n = s->n, cell = j / NV;
    const int r0 = cell > 0 ? NV * (cell - 1) : 0, r1 = cell + 2 <= s->N ? NV * (cell + 2) - 1 : n - 1;
    for (int i = r0; i <= r1; ++i)
        gsl_matrix_set(s->AB, (size_t)j, (size_t)(UB + LB + i - j), (s->Ft[i] - F[i]) / s->h[j]);
    for (int g = 0; g < RISER_NG; ++g)
        gsl_matrix_set(s->Cm, (size_t)g, (size_t)j,
                       (s->contribt[RISER_NG * cell + g] - contrib[RISER_NG * cell + g]) / s->h[j]);
}

/* column n + g (a global unknown) of B and D */
static void set_global_column(riser_solver *s, int g, const double *F)
{
    const int n = s->n, j = n + g;
    for (int i = 0; i < n; ++i)
        gsl_matrix_set(s->Bm, (size_t)i, (size_t)g, (s->Ft[i] - F[i]) / s->h[j]);
    for (int k = 0; k < RISER_NG; ++k)
        gsl_matrix_set(s->Dm, (size_t)k, (size_t)g, (s->Ft[n + k] - F[n + k]) / s->h[j]);
}

/* The reference Jacobian (solver.jacobian full): a whole residual evaluation
 * per colour of the band (columns LB + UB + 1 apart) and per global. */
static int jacobian_full(riser_solver *s, const double *x, const double *F, const double *contrib)
{
    const int n = s->n;
    const int ncol = LB + UB + 1;
    for (int color = 0; color < ncol; ++color) {
        for (int j = color; j < n; j += ncol)
            s->xt[j] = x[j] + s->h[j];
        int st = evaluate(s, s->xt, s->Ft, s->w /* scratch */, s->contribt);
        if (st) {
            /* try the other side */
            for (int j = color; j < n; j += ncol)
                s->xt[j] = x[j] - s->h[j], s->h[j] = -s->h[j];
            st = evaluate(s, s->xt, s->Ft, s->w, s->contribt);
            if (st)
                return st;
        }
        for (int j = color; j < n; j += ncol) {
            set_cell_column(s, j, F, contrib);
            s->xt[j] = x[j];
            if (s->h[j] < 0)
                s->h[j] = -s->h[j];
        }
    }
    for (int g = 0; g < RISER_NG; ++g) {
        const int j = n + g;
        s->xt[j] = x[j] + s->h[j];
        int st = evaluate(s, s->xt, s->Ft, s->w, s->contribt);
        s->xt[j] = x[j];
        if (st)
            return st;
        set_global_column(s, g, F);
    }
    return KTC_OK;
}

/* the stage arrays of the base state, saved and restored around the perturbations */
static void stages_copy(riser_solver *s, int save)
{
    const size_t N = (size_t)s->N;
    for (int k = 0; k < NSTAGE_CELL; ++k) {
        double *a = *s->stage_cell[k], *b = s->stage_save + (size_t)k * N;
        memcpy(save ? b : a, save ? a : b, N * sizeof(double));
    }
    double *fb = s->stage_save + (size_t)NSTAGE_CELL * N;
    memcpy(save ? fb : s->mutf, save ? s->mutf : fb, (N + 1) * sizeof(double));
    memcpy(save ? fb + N + 1 : s->mutf_raw, save ? s->mutf_raw : fb + N + 1, (N + 1) * sizeof(double));
    double *w = fb + 2 * (N + 1);
    double *sc[] = {&s->Uw, &s->cs_w, &s->qgen_w, &s->qdiss_w, &s->tauw_g, &s->tauw_s};
    for (int k = 0; k < 6; ++k) {
        if (save)
            w[k] = *sc[k];
        else
            *sc[k] = w[k];
    }
}

/* The local Jacobian (solver.jacobian local, the default): the same
 * finite differences as jacobian_full, column for column, but a perturbed
 * residual re-evaluates only the stages the perturbation reaches: the
 * colours are one unknown of every third cell (3 NV colours); U moves the
 * cell stage, V the cell and its faces, q the cell (and its faces with psi),
 * k the cell and its faces; ln P0 every cell stage, u_tau every face; dP/dz
 * and, without arclength, the continuation parameter only the assembly. */
static int jacobian_local(riser_solver *s, const double *x, const double *F, const double *contrib)
{
    const int n = s->n, N = s->N;
    unsigned char *cells = s->mask, *faces = s->mask + N, *none = s->mask + 2 * N + 1,
                  *all = s->mask + 3 * N + 2; /* length N + 1 each */
    memset(none, 0, (size_t)N + 1);
    memset(all, 1, (size_t)N + 1);
    stages_copy(s, 1);
    for (int v = 0; v < NV; ++v) {
        const int moves_faces = v == 1 || v == 3 || (v == 2 && s->c.psi);
        const unsigned char *sm = v == 2 ? cells : none; /* q moves eps */
        for (int r = 0; r < 3; ++r) {
            memset(cells, 0, (size_t)N);
            memset(faces, 0, (size_t)N + 1);
            for (int i = r; i < N; i += 3) {
                cells[i] = 1;
                if (moves_faces)
                    faces[i] = faces[i + 1] = 1;
                s->xt[NV * i + v] = x[NV * i + v] + s->h[NV * i + v];
            }
            int st = evaluate_masked(s, s->xt, s->Ft, s->w, s->contribt, sm, cells, faces);
            if (st) {
                stages_copy(s, 0);
                for (int i = r; i < N; i += 3) {
                    const int j = NV * i + v;
                    s->xt[j] = x[j] - s->h[j], s->h[j] = -s->h[j];
                }
                st = evaluate_masked(s, s->xt, s->Ft, s->w, s->contribt, sm, cells, faces);
                if (st)
                    return st;
            }
            for (int i = r; i < N; i += 3) {
                const int j = NV * i + v;
                set_cell_column(s, j, F, contrib);
                s->xt[j] = x[j];
                if (s->h[j] < 0)
                    s->h[j] = -s->h[j];
            }
            stages_copy(s, 0);
        }
    }
    for (int g = 0; g < RISER_NG; ++g) {
        const int j = n + g;
        const int whole = g == 3 && s->arc_key != 0; /* the case itself moves */
        const unsigned char *cm = g == 1 ? all : none, *fm = g == 2 ? all : none;
        s->xt[j] = x[j] + s->h[j];
        int st = whole ? evaluate(s, s->xt, s->Ft, s->w, s->contribt)
                       : evaluate_masked(s, s->xt, s->Ft, s->w, s->contribt, none, cm, fm);
        s->xt[j] = x[j];
        if (st)
            return st;
        set_global_column(s, g, F);
        stages_copy(s, 0);
    }
    /* the stages are x's again (the case as well: a masked evaluation sets
     * the same path case as x's) */
    memcpy(s->x_stages, x, (size_t)s->nt * sizeof(double));
    s->c_stages = s->c;
    s->stages_valid = 1;
    return KTC_OK;
}

/* Jacobian by finite differences (local or full, solver.jacobian), shifted
 * by the pseudo-time term and factorised; returns 0 or a status. */
static int jacobian(riser_solver *s, const double *x, const double *F, const double *contrib,
                    double ptc_shift, const double *w)
{
    const int n = s->n, nt = s->nt;
    s->factor_ok = 0;
    gsl_matrix_set_zero(s->AB);
    memcpy(s->xt, x, (size_t)nt * sizeof(double));
    fd_steps(s, x);
    int st;
    if (s->c.jac_full) {
        st = jacobian_full(s, x, F, contrib);
    } else {
        /* the stage arrays must be those of x */
        if (!s->stages_valid || memcmp(s->x_stages, x, (size_t)nt * sizeof(double)) ||
            memcmp(&s->c_stages, &s->c, sizeof s->c))
            if ((st = evaluate(s, x, s->Ft, s->w, s->contribt)))
                return st;
        st = jacobian_local(s, x, F, contrib);
    }
    if (st)
        return st;
    if (ptc_shift > 0) {
        /* pseudo-transient continuation: J - M/dt, M the physical mass matrix */
        for (int i = 0; i < n; ++i)
            *gsl_matrix_ptr(s->AB, (size_t)i, UB + LB) -= ptc_shift * w[i];
    }
    if (s->skip_factor)
        return KTC_OK;
    /* GSL's error handler is off process-wide (ktc_riser_init): toggling it
     * here would race with other threads */
    int gst = gsl_linalg_LU_band_decomp((size_t)n, LB, UB, s->AB, s->piv);
    if (gst || (gst = bordered_factor(s)))
        return KTC_ESINGULAR;
    /* a Newton-mode factorisation, or one of a pseudo-time step of 1 s or more
     * (the end of a pseudo-transient solve), can serve chord steps */
    s->factor_ok = ptc_shift <= 1.0;
    return KTC_OK;
}

/* The bordered part of the factorisation, after the band block's LU:
 * Z = A^-1 B (stored back into B; a zero column of B, the continuation
 * parameter without arclength, is skipped) and the LU of the Schur complement
 * S = D - C Z. */
static int bordered_factor(riser_solver *s)
{
    const int n = s->n;
    int st = 0; /* GSL's error handler is off (ktc_riser_init): failures are statuses */
    for (int g = 0; g < RISER_NG; ++g) {
        gsl_vector_view cv = gsl_matrix_column(s->Bm, (size_t)g);
        int nonzero = 0;
        for (int i = 0; i < n && !nonzero; ++i)
            nonzero = gsl_vector_get(&cv.vector, (size_t)i) != 0.0;
        if (nonzero)
            st |= gsl_linalg_LU_band_svx(LB, UB, s->AB, s->piv, &cv.vector);
    }
    const double *Bz = s->Bm->data, *Cz = s->Cm->data;
    const size_t bt = s->Bm->tda, ct = s->Cm->tda;
    double S[RISER_NG][RISER_NG];
    for (int k = 0; k < RISER_NG; ++k) {
        for (int g = 0; g < RISER_NG; ++g)
            S[k][g] = gsl_matrix_get(s->Dm, (size_t)k, (size_t)g);
        const double *ck = Cz + (size_t)k * ct;
        for (int i = 0; i < n; ++i) {
            const double cki = ck[i];
            const double *zi = Bz + (size_t)i * bt;
            for (int g = 0; g < RISER_NG; ++g)
                S[k][g] -= cki * zi[g];
        }
    }
    for (int k = 0; k < RISER_NG; ++k)
        for (int g = 0; g < RISER_NG; ++g)
            gsl_matrix_set(s->Sm, (size_t)k, (size_t)g, S[k][g]);
    int sign;
    st |= gsl_linalg_LU_decomp(s->Sm, s->perm, &sign);
    return st ? KTC_ESINGULAR : KTC_OK;
}

/* Solve J dx = -F with the factorised band block and bordered part
 * (bordered_factor): y = A^-1 (-F_band), the globals from S dx_g = -F_g - C y,
 * then dx = y - Z dx_g. */
static int bordered_solve(riser_solver *s, const double *F, double *dx)
{
    const int n = s->n;
    int st = 0;
    gsl_vector_view y = gsl_vector_view_array(dx, (size_t)n);
    for (int i = 0; i < n; ++i)
        dx[i] = -F[i];
    st |= gsl_linalg_LU_band_svx(LB, UB, s->AB, s->piv, &y.vector);
    const double *Bz = s->Bm->data, *Cz = s->Cm->data;
    const size_t bt = s->Bm->tda, ct = s->Cm->tda;
    double rhs[RISER_NG];
    for (int k = 0; k < RISER_NG; ++k) {
        double r = -F[n + k];
        const double *ck = Cz + (size_t)k * ct;
        for (int i = 0; i < n; ++i)
            r -= ck[i] * dx[i];
        rhs[k] = r;
    }
    gsl_vector_view rv = gsl_vector_view_array(rhs, RISER_NG);
    st |= gsl_linalg_LU_svx(s->Sm, s->perm, &rv.vector);
    for (int g = 0; g < RISER_NG; ++g)
        dx[n + g] = rhs[g];
    for (int i = 0; i < n; ++i) {
        const double *zi = Bz + (size_t)i * bt;
        for (int g = 0; g < RISER_NG; ++g)
            dx[i] -= zi[g] * rhs[g];
    }
    for (int k = 0; k < s->nt; ++k)
        if (!isfinite(dx[k]))
            return KTC_ESINGULAR;
    return st ? KTC_ESINGULAR : KTC_OK;
}

static double merit(const riser_solver *s, const double *F, const double *w)
{
    double m = 0;
    for (int k = 0; k < s->nt; ++k) {
        double v = F[k] / w[k];
        m += v * v;
    }
    return m;
}

static double max_scaled(const riser_solver *s, const double *F, const double *absF)
{
    double m = 0;
    for (int k = 0; k < s->nt; ++k) {
        double v = fabs(F[k]) / (absF[k] + 1e-300);
        if (v > m)
            m = v;
    }
    return m;
}

/* Mass matrix of the pseudo-time derivative at the state of the last evaluation:
 * U rows eps rho_s vol, V rows eps_g rho_g vol, energy rows (3/2) eps rho_s vol dT/dq. */
static void mass_matrix(const riser_solver *s, double *M)
{
    for (int i = 0; i < s->N; ++i) {
        M[NV * i] = s->eps[i] * s->c.rho_s * s->vol[i];
        M[NV * i + 1] = (1.0 - s->eps[i]) * s->c.rho_g * s->vol[i];
        /* T = P0/coeff(eps(q)): dT/dq = -T coeff'(eps)/coeff(eps) deps/dq */
        ktc_radial_params rp;
        radial_params(&s->c, &rp);
        double g0, g0p, co, dco;
        const double e = s->eps[i];
        ktc_radial_g0(&rp, e, &g0, &g0p);
        ktc_pressure_coeff(KTC_PRESSURE_LUN, e, g0, g0p, s->c.rho_s, s->c.e, &co, &dco);
        const double deps_dq = e * (1.0 - e / s->c.eps_max);
        M[NV * i + 2] = 1.5 * e * s->c.rho_s * s->vol[i] * (-s->T[i] * dco / co * deps_dq);
        if (NV > 3) /* k = exp(z): dk/dz = k */
            M[NV * i + 3] = (1.0 - e) * s->c.rho_g * s->vol[i] * s->kk[i];
    }
}

/* Newton's method from s->x at the current case parameters: full steps within
 * bounds, Armijo backtracking on the scaled residual, and a pseudo-transient
 * phase (implicit Euler in pseudo-time with the physical mass matrix, step
 * grown by switched evolution relaxation) when backtracking fails. */
static int newton(riser_solver *s, riser_result *res, double t_end, int *used_damping, int *used_ptc,
                  double dt_start)
{
    const riser_case *c = &s->c;
    s->fresh = 0; /* x is about to move */
    int st = evaluate(s, s->x, s->F, s->absF, s->contrib);
    if (st) {
        snprintf(s->fail, sizeof s->fail, "closure error at the initial state: %s", ktc_strerror(st));
        return st;
    }
    memcpy(s->eps_guess, s->eps, (size_t)s->N * sizeof(double));
    const double dt0 = 1e-4, dt_newton = 1e3;
    double dt = dt_start; /* 0: Newton; > 0: pseudo-time step, s */
    if (dt > 0)
        *used_ptc = 1;
    double *w = malloc((size_t)s->nt * sizeof(double));
    double *M = malloc((size_t)s->nt * sizeof(double));
    /* the factorisation of the previous Newton solve, if it converged, is the
     * first chord step's (continuation and sweep steps start next to it) */
    int nfail = 0, rc = KTC_ENOCONV, reuse_ok = c->jac_reuse && s->factor_ok;
    for (int it = 0; it < c->max_iter; ++it) {
        double r = max_scaled(s, s->F, s->absF);
        res->max_scaled_residual = r;
        if (c->verbose) {
            int kw = 0;
            for (int k = 0; k < s->nt; ++k)
                if (fabs(s->F[k]) / s->absF[k] > fabs(s->F[kw]) / s->absF[kw])
                    kw = k;
            fprintf(stderr, "  iter %3d  scaled residual %.3e (row %d: %s %d)  dpdz %.6g  T_axis %.3g  T_wall %.3g  dt %.3g\n",
                    it, r, kw, kw >= s->n ? "global" : (kw % NV == 0 ? "U" : kw % NV == 1 ? "V" : kw % NV == 2 ? "T" : "k"),
                    kw >= s->n ? kw - s->n : kw / NV, -s->x[s->n], s->T[0], s->T[s->N - 1], dt);
            if (kw < s->n) {
                evaluate(s, s->x, s->Ft, s->w, s->contribt);
                int i = kw / NV;
                fprintf(stderr, "        cell %d r/R %.4f eps %.4g T %.4g U %.4g V %.4g | vol*: prod %.3g src %.3g dcoll %.3g ddrag %.3g | K %.3g mus %.3g | F %.3g abs %.3g\n",
                        i, s->rc[i] / c->R, s->eps[i], s->T[i], s->x[NV * i], s->x[NV * i + 1], s->vol[i] * s->prod[i],
                        s->vol[i] * s->S[i], s->vol[i] * s->gam[i] * s->T[i], s->vol[i] * 3 * s->beta[i] * s->T[i],
                        s->Kt[i], s->mus[i], s->F[kw], s->absF[kw]);
                if (i > 0 && i < s->N - 1)
                    fprintf(stderr, "        neighbours: T %.4g | %.4g | %.4g ; eps %.4g | %.4g | %.4g\n", s->T[i - 1], s->T[i], s->T[i + 1],
                            s->eps[i - 1], s->eps[i], s->eps[i + 1]);
            }
        }
        if (r < c->tol) {
            rc = KTC_OK;
            break;
        }
        if (now_s() > t_end) {
            snprintf(s->fail, sizeof s->fail,
                     "time limit %.3g s reached after %d Newton iterations (scaled residual %.2e)",
                     c->time_limit, res->newton_iterations, r);
            break;
        }
        memcpy(w, s->absF, (size_t)s->nt * sizeof(double));
        /* Jacobian reuse (solver.jacobianReuse): in Newton mode, after a full
         * step that cut the residual tenfold, the next step uses
         * the same factorisation (a chord step) while each step cuts the
         * residual tenfold; a chord step that does not at least halve it is
         * refused and the Jacobian rebuilt */
        const int chord = dt == 0.0 && reuse_ok;
        if (!chord) {
            mass_matrix(s, M);
            st = jacobian(s, s->x, s->F, s->contrib, dt > 0 ? 1.0 / dt : 0.0, M);
            res->jacobians++;
        }
        if (!st)
            st = bordered_solve(s, s->F, s->dx);
        if (st && chord) {
            reuse_ok = 0;
            continue;
        }
        if (st) {
            if (dt == 0.0 && !c->newton_only) {
                dt = dt0;
                *used_ptc = 1;
                continue;
            }
            snprintf(s->fail, sizeof s->fail, "singular Jacobian at iteration %d", it);
            rc = st;
            break;
        }
        /* bounds: q and ln P0 change by at most 2 per step, velocities by 0.5 Vs */
        double lam = 1.0;
        for (int k = 0; k < s->n; ++k) {
            if (k % NV >= 2) {
                /* logit of eps/eps_max and ln k: at most 2 per step */
                if (fabs(s->dx[k]) * lam > 2.0)
                    lam = 2.0 / fabs(s->dx[k]);
                continue;
            }
            double lim = 0.5 * c->Vs + 0.5 * fabs(s->x[k]);
            if (fabs(s->dx[k]) * lam > lim)
                lam = lim / fabs(s->dx[k]);
        }
        if (fabs(s->dx[s->n + 1]) * lam > 2.0)
            lam = 2.0 / fabs(s->dx[s->n + 1]);
        if (lam < 1.0)
            *used_damping = 1;
        if (c->verbose) {
            int km = 0;
            for (int k = 0; k < s->nt; ++k)
                if (fabs(s->dx[k]) > fabs(s->dx[km]))
                    km = k;
            fprintf(stderr, "        step bound %.3g; largest |dx| %.3g at %d; d(dpdz) %.3g d(lnP0) %.3g d(utau) %.3g\n", lam,
                    s->dx[km], km, -s->dx[s->n], s->dx[s->n + 1], s->dx[s->n + 2]);
        }
        const double m0 = merit(s, s->F, w);
        int accepted = 0;
        double m1 = m0;
        const double lam0 = lam;
        for (int ls = 0; ls < (dt > 0 ? 4 : chord ? 1 : 12); ++ls) {
            for (int k = 0; k < s->nt; ++k)
                s->xt[k] = s->x[k] + lam * s->dx[k];
            st = evaluate(s, s->xt, s->Ft, s->absF, s->contribt);
            if (!st) {
                m1 = merit(s, s->Ft, w);
                if (dt > 0 || (chord ? m1 <= 0.25 * m0 : m1 <= (1.0 - 1e-4 * lam) * m0)) {
                    accepted = 1;
                    if (dt > 0) {
                        /* pseudo-time step control by the size of the change:
                         * aim at |dq| = 0.2 and relative velocity change 5% per step */
                        double chg = 0.0;
                        for (int k = 0; k < s->n; ++k) {
                            double rel = k % NV >= 2 ? fabs(lam * s->dx[k]) / 0.2
                                                     : fabs(lam * s->dx[k]) / (0.05 * (fabs(s->x[k]) + 0.1 * c->Vs));
                            if (rel > chg)
                                chg = rel;
                        }
                        double f = chg > 0 ? 1.0 / chg : 2.0;
                        dt *= f > 2.0 ? 2.0 : f < 0.5 ? 0.5 : f;
                        if (dt > dt_newton)
                            dt = 0.0; /* back to Newton */
                    }
                    break;
                }
            }
            lam *= 0.5;
            if (dt == 0)
                *used_damping = 1;
        }
        res->newton_iterations++;
        if (chord && !accepted) {
            /* the old factorisation no longer contracts: rebuild it at x */
            reuse_ok = 0;
            if ((st = evaluate(s, s->x, s->F, s->absF, s->contrib))) {
                rc = st;
                break;
            }
            continue;
        }
        /* a full step that reduced the residual tenfold keeps its Jacobian */
        reuse_ok = c->jac_reuse && accepted && dt == 0.0 && lam == lam0 && lam0 == 1.0 && m1 <= 0.01 * m0;
        if (!accepted) {
            if (c->newton_only) {
                snprintf(s->fail, sizeof s->fail, "damped Newton found no descent step at iteration %d", it);
                break;
            }
            if (dt == 0.0) {
                dt = dt0;
                *used_ptc = 1;
            } else {
                dt *= 0.25;
            }
            if (++nfail > 40 || (dt > 0 && dt < 1e-12)) {
                snprintf(s->fail, sizeof s->fail,
                         "no acceptable step after backtracking and pseudo-transient continuation (%d failures)", nfail);
                break;
            }
            st = evaluate(s, s->x, s->F, s->absF, s->contrib);
            if (st) {
                rc = st;
                break;
            }
            continue;
        }
        memcpy(s->x, s->xt, (size_t)s->nt * sizeof(double));
        memcpy(s->F, s->Ft, (size_t)s->nt * sizeof(double));
        memcpy(s->contrib, s->contribt, (size_t)s->N * RISER_NG * sizeof(double));
        memcpy(s->eps_guess, s->eps, (size_t)s->N * sizeof(double));
        if (it == c->max_iter - 1)
            snprintf(s->fail, sizeof s->fail, "no convergence in %d iterations (scaled residual %.2e)",
                     c->max_iter, res->max_scaled_residual);
    }
    if (rc && c->verbose) {
        evaluate(s, s->x, s->Ft, s->w, s->contribt);
        fprintf(stderr, "  state at failure: i r/R eps T U V mu_t S prod\n");
        for (int i = 0; i < s->N; i += (s->N > 60 ? s->N / 30 : 1))
            fprintf(stderr, "  %4d %.4f %.4g %.4g %.4g %.4g %.3g %.3g %.3g\n", i, s->rc[i] / c->R, s->eps[i], s->T[i],
                    s->x[NV * i], s->x[NV * i + 1], s->mutc[i], s->S[i], s->prod[i]);
    }
    if (rc)
        s->factor_ok = 0;
    free(w);
    free(M);
    return rc;
}

static int cmp_double(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

/* t2_c / t12_x, 0 where there are no collisions (t2_c infinite) */
static double t2c_over_t12x(double t2c, double t12x)
{
    double r = 0.0;
    if (isfinite(t2c) && ktc_collision_relaxation_ratio(t2c, t12x, &r) != KTC_OK)
        r = NAN;
    return r;
}

static void finish(riser_solver *s, riser_result *res)
{
    const riser_case *c = &s->c;
    const int N = s->N;
    evaluate(s, s->x, s->F, s->absF, s->contrib);
    riser_profiles *p = &s->prof;
    double me = 0, ms = 0, mg = 0, pr = 0, sr = 0, dc = 0, dd = 0;
    ktc_radial_params rp;
    radial_params(c, &rp);
    for (int i = 0; i < N; ++i) {
        p->r[i] = s->rc[i];
        p->eps[i] = s->eps[i];
        p->U[i] = s->x[NV * i];
        p->V[i] = s->x[NV * i + 1];
        p->T[i] = s->T[i];
        ktc_particle_pressure(&rp, s->eps[i], s->T[i], c->rho_s, c->e, &p->Ps[i], NULL, NULL);
        p->nu_s[i] = s->nus[i];
        p->kappa[i] = s->kap[i];
        p->mu_t[i] = s->mutc[i];
        p->beta[i] = s->beta[i];
        p->Gr[i] = s->eps[i] * c->rho_s * p->U[i];
        p->prod[i] = s->prod[i];
        p->src[i] = s->S[i];
        p->diss_coll[i] = s->gam[i] * s->T[i];
        p->diss_drag[i] = c->drag_dissipation ? 3.0 * s->beta[i] * s->T[i] : 0.0;
        p->t12x[i] = s->t12x[i];
        p->t2c[i] = s->t2c[i];
        p->k[i] = s->kk[i];
        p->k_prod[i] = NV > 3 ? s->Pk[i] : 0.0;
        p->k_diss[i] = NV > 3 ? s->Dk[i] : 0.0;
        p->k_sink[i] = NV > 3 ? s->Sk[i] : 0.0;
        /* regime diagnostics: eddy time 1/|dV/dr| (mixing-length turnover time),
         * Stokes number t12_x / t_eddy, particle Reynolds number, ratio of
         * collisional to kinetic viscosity, conduction (W/m3) */
        {
            const int a = i > 0 ? i - 1 : 0, b = i < N - 1 ? i + 1 : N - 1;
            const double dV = fabs(s->x[NV * b + 1] - s->x[NV * a + 1]) / (s->rc[b] - s->rc[a]);
            /* zero shear: infinite eddy time, Stokes number 0 */
            if (ktc_eddy_time(dV, 0.0, &p->t_eddy[i]) != KTC_OK)
                p->t_eddy[i] = INFINITY;
            if (!isfinite(p->t_eddy[i]) ||
                ktc_stokes_number(s->t12x[i], p->t_eddy[i], &p->stokes[i]) != KTC_OK)
                p->stokes[i] = 0.0;
            if (ktc_particle_reynolds(s->eps[i], c->rho_g, c->mu, c->d, s->ur[i], &p->re_p[i]) !=
                KTC_OK)
                p->re_p[i] = NAN;
            if (ktc_collisional_ratio(s->nuc_s[i], s->nut_s[i], &p->coll_ratio[i]) != KTC_OK)
                p->coll_ratio[i] = NAN;
            p->cond[i] = s->cond[i];
        }
        me += s->eps[i] * s->vol[i];
        ms += p->Gr[i] * s->vol[i];
        mg += (1 - s->eps[i]) * p->V[i] * s->vol[i];
        pr += p->prod[i] * s->vol[i];
        sr += p->src[i] * s->vol[i];
        dc += p->diss_coll[i] * s->vol[i];
        dd += p->diss_drag[i] * s->vol[i];
    }
    const double Vt = s->Vtot;
    res->mean_eps = me / Vt;
    res->flux_error_solids = fabs(ms / Vt - c->Gs) / c->Gs;
    res->flux_error_gas = fabs(mg / Vt - c->Vs) / c->Vs;
    res->dpdz = -s->x[s->n];
    res->P0 = exp(s->x[s->n + 1]);
    res->u_tau = s->x[s->n + 2];
    res->first_cell_yplus = fabs(res->u_tau) * s->delta_w * c->rho_g / c->mu;
    res->wall_shear_gas = s->tauw_g;
    res->wall_shear_solids = s->tauw_s;
    /* integrated energy balance per unit length (pipe: per radian, x 2 pi below) */
    const double geo = c->geometry == GEOM_PIPE ? 2.0 * M_PI : 2.0;
    const double wall = s->af[N] * (s->qgen_w - s->qdiss_w);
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
    res->energy_imbalance_bound = c->tol * asum / (in + out + 1e-300);
    /* k equation (k-l model): its integrated balance over the cells where the
     * k row is the transport equation (every cell with a resolved wall; all but
     * the first cell with the wall function, whose k is set by u_tau), with the
     * diffusive flux through the last face of that region */
    if (NV > 3) {
        const int last = c->gas_wall == GASWALL_FUNCTION ? N - 2 : N - 1;
        double kp = 0, kd = 0, ks = 0, kabs = 0;
        for (int i = 0; i <= last; ++i) {
            kp += s->Pk[i] * s->vol[i];
            kd += s->Dk[i] * s->vol[i];
            ks += s->Sk[i] * s->vol[i];
            kabs += s->absF[NV * i + 3];
        }
        /* the diffusive flux through the region's outer face, from the face values */
        ktc_kl_params klp;
        kl_params(c, &klp);
        double kflux;
        if (last == N - 2) {
            const double dr = s->rc[N - 1] - s->rc[N - 2], epsf = 0.5 * (s->eps[N - 2] + s->eps[N - 1]);
            kflux = s->af[N - 1] * (1.0 - epsf) * (c->mu + s->mutf[N - 1] / klp.sigma_k) *
                    (s->kk[N - 1] - s->kk[N - 2]) / dr;
        } else {
            kflux = -s->af[N] * (1.0 - s->eps[N - 1]) * c->mu * s->kk[N - 1] / s->delta_w;
        }
        res->k_production = geo * kp;
        res->k_dissipation = geo * kd;
        res->k_particle_sink = geo * ks;
        res->k_wall_flux = geo * kflux;
        const double kin = kp + (kflux > 0 ? kflux : 0), kout = kd + ks + (kflux < 0 ? -kflux : 0);
        res->k_imbalance = fabs(kin - kout) / (kin + kout + 1e-300);
        res->k_imbalance_bound = c->tol * kabs / (kin + kout + 1e-300);
    }
    /* regime diagnostics */
    {
        double *tmp = malloc((size_t)N * sizeof(double));
        double wsum = 0, wjr = 0, wkin = 0, acond = 0;
        for (int i = 0; i < N; ++i) {
            const double w = s->eps[i] * s->vol[i];
            const double inv12 = 1.0 / s->t12x[i], inv2c = isfinite(s->t2c[i]) ? 1.0 / s->t2c[i] : 0.0;
            double sh_gas = 0.0, sh_coll = 0.0;
            if (!c->jr_limit)
                ktc_gas_stress_share(c->e, inv12, inv2c, &sh_gas);
            ktc_collisional_share(s->nuc_s[i], s->nut_s[i], &sh_coll);
            wsum += w;
            wjr += w * sh_gas;
            wkin += w * sh_coll;
            acond += fabs(s->cond[i]) * s->vol[i];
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
        int k;
#define KTC_MEDIAN(expr, out)                                                    \
        for (k = 0; k < N; ++k)                                                  \
            tmp[k] = (expr);                                                     \
        qsort(tmp, (size_t)N, sizeof(double), cmp_double);                       \
        out = tmp[N / 2];
        KTC_MEDIAN(t2c_over_t12x(s->t2c[k], s->t12x[k]), res->t2c_over_t12x_median);
        res->t2c_over_t12x_max = tmp[N - 1];
        KTC_MEDIAN(p->stokes[k], res->stokes_median);
        res->stokes_max = tmp[N - 1];
        KTC_MEDIAN(p->re_p[k], res->re_p_max);
        res->re_p_max = tmp[N - 1];
        KTC_MEDIAN(p->coll_ratio[k], res->coll_ratio_median);
#undef KTC_MEDIAN
        free(tmp);
    }
}

/* Homotopy from a problem with a prescribed uniform granular temperature
 * (theta = 0: the energy rows are wT (ln T - ln T_h), so eps is uniform and the
 * rest is an ordinary two-fluid pipe flow) to the full model (theta = 1), with
 * adaptive steps in theta. Returns 0 when theta = 1 is reached. */
static int homotopy(riser_solver *s, riser_result *res, double t_end, int *damp, int *ptc,
                    double *theta_reached)
{
    s->fresh = 0; /* x is about to move */
    const int N = s->N;
    s->theta = 1.0;
    if (evaluate(s, s->x, s->F, s->absF, s->contrib))
        return KTC_ENOCONV;
    double Tmean = 0;
    for (int i = 0; i < N; ++i) {
        s->wT[i] = s->absF[NV * i + 2];
        Tmean += s->T[i] * s->vol[i];
    }
    Tmean /= s->Vtot;
    const double Th = Tmean < 0.01 ? 0.01 : Tmean > 10 ? 10 : Tmean;
    /* prescribed T of the theta = 0 problem: uniform, or (solver.guess
     * coreAnnulus) falling from the axis to a tenth at the wall, with the same
     * volume mean, so that the homotopy starts on a core-annulus profile */
    double shape_mean = 0.0;
    for (int i = 0; i < N; ++i) {
        const double xi = s->rc[i] / s->c.R;
        s->lnTref[i] = s->c.guess == GUESS_CORE_ANNULUS ? log(0.1 + 0.9 * (1.0 - xi * xi)) : 0.0;
        shape_mean += exp(s->lnTref[i]) * s->vol[i];
    }
    shape_mean /= s->Vtot;
    for (int i = 0; i < N; ++i)
        s->lnTref[i] += log(Th / shape_mean);
    /* start the theta = 0 problem from its own consistent state: uniform T = Th,
     * eps uniform with the particle pressure that gives the solids flux */
    {
        const riser_case *c = &s->c;
        double Uq = 0;
        for (int i = 0; i < N; ++i)
            Uq += s->x[NV * i] * s->vol[i];
        Uq /= s->Vtot;
        double eps0 = Uq > 0 ? c->Gs / (c->rho_s * Uq) : 1e-3;
        if (eps0 > 0.5 * c->eps_max)
            eps0 = 0.5 * c->eps_max;
        ktc_radial_params rp;
        radial_params(c, &rp);
        double P0;
        if (!ktc_particle_pressure(&rp, eps0, Th, c->rho_s, c->e, &P0, NULL, NULL)) {
            s->x[s->n + 1] = log(P0);
            for (int i = 0; i < N; ++i)
                s->x[NV * i + 2] = log(eps0 / (c->eps_max - eps0));
        }
    }
    double *xs = malloc((size_t)s->nt * sizeof(double));
    /* first try the whole way at once (theta 0 -> 1, pseudo-transient from the
     * uniform-T solution), then smaller steps in theta */
    double theta = 0.0, dth = 1.0;
    double done = -1.0;
    int st = KTC_ENOCONV;
    while (now_s() < t_end) {
        s->theta = theta;
        memcpy(xs, s->x, (size_t)s->nt * sizeof(double));
        st = newton(s, res, t_end, damp, ptc, theta > 0 ? 1e-4 : 0.0);
        if (!st) {
            done = theta;
            if (theta >= 1.0)
                break;
            dth *= 1.5;
            theta = done + dth > 1.0 ? 1.0 : done + dth;
        } else {
            memcpy(s->x, xs, (size_t)s->nt * sizeof(double));
            if (done < 0.0)
                break; /* the prescribed-T problem itself failed */
            dth *= 0.25;
            if (dth < 1e-4)
                break;
            theta = done + dth > 1.0 ? 1.0 : done + dth;
        }
    }
    free(xs);
    s->theta = 1.0;
    *theta_reached = done;
    return done >= 1.0 ? KTC_OK : (st ? st : KTC_ENOCONV);
}

/* Natural-parameter continuation from an anchor case: the target with the
 * parameters that make cold starts hard clamped into the range where the
 * homotopy is measured to converge (docs/stability-map.md, docs/design-space.md):
 * e into [0.98, 1], G_s into [100, 400] kg/m2/s, V_s into [8, 15] m/s,
 * specularity into [0.01, 0.3], e_w into [0.8, 1], d into [100, 200] um, R into
 * [20, 50] mm, rho_s into [2000, 3000] kg/m3, the gas density into [1, 1.5]
 * kg/m3 and viscosity into [1.5e-5, 2.2e-5] Pa s, eps_max into [0.6, 0.65], the
 * gas-source constant into [0.5, 2], and the gas source and conduction on
 * (terms switched off at the target fade out along the path). The anchor is
 * solved by the homotopy, then the parameters move to the target in adaptive
 * steps (geometric in the dimensional ones, linear in the rest), each a Newton
 * solve (with its pseudo-transient fallback) from the previous one; the grid
 * follows R. */
static double clampd(double x, double lo, double hi) { return x < lo ? lo : x > hi ? hi : x; }

static double geo(double a, double b, double lam) { return a * pow(b / a, lam); }

/* The case at lam of the path from a to b (lam may leave [0, 1] a little in an
 * arclength step: the bounded parameters are clamped). */
static void blend_raw(const riser_case *a, const riser_case *b, double lam, riser_case *out)
{
    *out = *b;
    out->e = clampd(a->e + lam * (b->e - a->e), 1e-3, 1.0);
    out->Gs = geo(a->Gs, b->Gs, lam);
    out->Vs = geo(a->Vs, b->Vs, lam);
    out->phi = clampd(a->phi + lam * (b->phi - a->phi), 0.0, 1.0);
    out->e_w = clampd(a->e_w + lam * (b->e_w - a->e_w), 1e-3, 1.0);
    out->d = geo(a->d, b->d, lam);
    out->R = geo(a->R, b->R, lam);
    out->rho_s = geo(a->rho_s, b->rho_s, lam);
    out->rho_g = geo(a->rho_g, b->rho_g, lam);
    out->mu = geo(a->mu, b->mu, lam);
    out->eps_max = clampd(a->eps_max + lam * (b->eps_max - a->eps_max), 0.05, 0.99);
    /* model terms switched off at the target fade out along the path */
    out->gas_source = a->gas_source;
    out->c_source = fmax(0.0, a->c_source + lam * ((b->gas_source ? b->c_source : 0.0) - a->c_source));
    out->conduction = a->conduction;
    out->cond_scale = fmax(0.0, a->cond_scale + lam * ((b->conduction ? b->cond_scale : 0.0) - a->cond_scale));
}

static void blend(const riser_case *a, const riser_case *b, double lam, riser_case *out)
{
    blend_raw(a, b, lam, out);
    if (lam >= 1.0)
        *out = *b;
}

/* number of continuation parameters, their names */
#define NCONT 13
static const char *const cont_names[NCONT] = {"e", "G_s", "V_s", "specularity", "e_w", "d", "cSource", "conduction",
                                              "R", "rho_s", "rho_g", "mu", "eps_max"};

static void cont_values(const riser_case *c, double *v)
{
    const double vv[NCONT] = {c->e, c->Gs, c->Vs, c->phi, c->e_w, c->d, c->gas_source ? c->c_source : 0.0,
                              c->conduction ? c->cond_scale : 0.0, c->R, c->rho_s, c->rho_g, c->mu, c->eps_max};
    memcpy(v, vv, sizeof vv);
}

/* The anchors of the continuation toward target. Anchor 0: the parameters
 * clamped into the range where the homotopy is measured to converge; anchor 1
 * (when the homotopy fails at anchor 0): the seed paper's case itself (Table 1,
 * V_s = 10 m/s, G_s = 300 kg/m2/s). */
static void anchor_case(const riser_case *target, int which, riser_case *anchor)
{
    *anchor = *target;
    if (which == 0) {
        anchor->e = clampd(target->e, 0.98, 1.0);
        anchor->Gs = clampd(target->Gs, 100.0, 400.0);
        anchor->Vs = clampd(target->Vs, 8.0, 15.0);
        anchor->phi = clampd(target->phi, 0.01, 0.3);
        anchor->e_w = clampd(target->e_w, 0.8, 1.0);
        anchor->d = clampd(target->d, 100e-6, 200e-6);
        anchor->R = clampd(target->R, 0.02, 0.035);
        anchor->rho_s = clampd(target->rho_s, 2000.0, 3000.0);
        anchor->rho_g = clampd(target->rho_g, 1.0, 1.5);
        anchor->mu = clampd(target->mu, 1.5e-5, 2.2e-5);
        anchor->eps_max = clampd(target->eps_max, 0.6, 0.65);
        anchor->c_source = target->gas_source ? clampd(target->c_source, 0.5, 2.0) : 1.0;
    } else {
        anchor->e = 0.98;
        anchor->Gs = 300.0;
        anchor->Vs = 10.0;
        anchor->phi = 0.3;
        anchor->e_w = 0.9;
        anchor->d = 129e-6;
        anchor->R = 0.027;
        anchor->rho_s = 2540.0;
        anchor->rho_g = 1.2;
        anchor->mu = 1.8e-5;
        anchor->eps_max = 0.645;
        anchor->c_source = 1.0;
    }
    anchor->gas_source = 1;
    anchor->conduction = 1;
    anchor->cond_scale = 1.0;
}

/* Set the solver's case to c (a point of a continuation path), with its grid. */
static void set_case(riser_solver *s, const riser_case *c)
{
    const double R_old = s->c.R;
    s->c = *c;
    s->stages_valid = 0;
    if (c->R != R_old)
        set_grid(s, c->R);
}

/* arclength along the path: the case at lam with the solver controls kept */
static void path_case(riser_solver *s, double lam)
{
    riser_case cb;
    blend_raw(&s->arc_a, &s->arc_b, lam, &cb);
    cb.tol = s->arc_ctl.tol;
    cb.max_iter = s->arc_ctl.max_iter;
    cb.newton_only = s->arc_ctl.newton_only;
    cb.verbose = s->arc_ctl.verbose;
    set_case(s, &cb);
}

/* tolerance of the intermediate points of a continuation path (the target
 * itself is solved to solver.tolerance) */
static double path_tol(const riser_case *c) { return c->tol > 1e-7 ? c->tol : 1e-7; }

/* Pseudo-arclength continuation along the path anchor -> target in its
 * parameter lam, from two converged states xa (at la) and xb (at lb): follows
 * the branch around folds of the path. Returns 0 when lam = 1 is reached and
 * the target solved (state in s->x); otherwise nonzero, with the folds met
 * (*nfolds, the first at *lam_fold) and the largest lam reached. */
static int path_arclength(riser_solver *s, const riser_case *anchor, const riser_case *target, const double *xa_in,
                          double la, const double *xb_in, double lb, double t_end, riser_result *res, int *damp,
                          int *ptc, double *lam_fold, int *nfolds, double *lam_max)
{
    const int n = s->n, nt = s->nt;
    double *xa = malloc((size_t)nt * sizeof(double)), *xb = malloc((size_t)nt * sizeof(double));
    memcpy(xa, xa_in, (size_t)nt * sizeof(double));
    memcpy(xb, xb_in, (size_t)nt * sizeof(double));
    xa[n + 3] = la;
    xb[n + 3] = lb;
    s->arc_a = *anchor;
    s->arc_b = *target;
    s->arc_ctl = *target;
    s->arc_ctl.newton_only = 1;
    s->arc_ctl.max_iter = 25;
    s->arc_ctl.tol = path_tol(target);
    s->p_ref = 1.0;
    path_case(s, lb);
    arc_weights(s);
    s->arc_key = 3;
    double ds = arc_norm(s, xb, xa), prev_dl = lb - la;
    const double ds_min = 1e-3 * ds;
    *lam_fold = -1.0;
    *nfolds = 0;
    *lam_max = lb;
    int rc = 1;
    for (int npts = 0; npts < 300 && now_s() < t_end; ++npts) {
        const double len = arc_norm(s, xb, xa);
        for (int k = 0; k < nt; ++k)
            s->arc_t[k] = (xb[k] - xa[k]) / len;
        memcpy(s->arc_x0, xb, (size_t)nt * sizeof(double));
        s->arc_ds = ds;
        for (int k = 0; k < nt; ++k)
            s->x[k] = xb[k] + ds * s->arc_t[k];
        const int it0 = res->newton_iterations;
        int st = newton(s, res, t_end, damp, ptc, 0.0);
        if (st) {
            ds *= 0.5;
            if (ds < ds_min)
                break;
            continue;
        }
        const double lnew = s->x[n + 3], dl = lnew - xb[n + 3];
        if ((dl > 0) != (prev_dl > 0)) {
            if (*nfolds == 0)
                *lam_fold = xb[n + 3];
            ++*nfolds;
        }
        prev_dl = dl;
        memcpy(xa, xb, (size_t)nt * sizeof(double));
        memcpy(xb, s->x, (size_t)nt * sizeof(double));
        if (lnew > *lam_max)
            *lam_max = lnew;
        if (lnew >= 1.0) {
            rc = 0;
            break;
        }
        if (lnew < 0.0 || (*nfolds > 0 && lnew < 0.5 * *lam_fold))
            break; /* the branch returns toward the anchor */
        if (res->newton_iterations - it0 <= 4)
            ds *= 1.5;
    }
    s->arc_key = 0;
    if (rc == 0) {
        /* the target: Newton from the state interpolated to lam = 1 */
        const double w = (1.0 - xa[n + 3]) / (xb[n + 3] - xa[n + 3]);
        for (int k = 0; k < nt; ++k)
            s->x[k] = xa[k] + w * (xb[k] - xa[k]);
        s->x[n + 3] = 1.0;
        set_case(s, target);
        rc = newton(s, res, t_end, damp, ptc, 0.0) ? 2 : 0;
    }
    s->x[n + 3] = 1.0;
    free(xa);
    free(xb);
    return rc;
}

/* minimum of T over the cells of the last evaluation */
static double min_T(const riser_solver *s)
{
    double m = s->T[0];
    for (int i = 1; i < s->N; ++i)
        m = fmin(m, s->T[i]);
    return m;
}

/* Diagnosis of a continuation toward a target without the gas source that
 * stalls near the end, where the source constant is small: from the last
 * converged state, the source constant falls by decades; if the smallest
 * granular temperature falls with it (by more than 30 over three decades),
 * the granular temperature vanishes with the source: shear production alone
 * does not sustain a T > 0 (no fully developed kinetic-theory solution). */
static int diagnose_no_source(riser_solver *s, const riser_case *last, double t_end, riser_result *res, int *damp,
                              int *ptc)
{
    riser_case c = *last;
    const double c0 = last->c_source;
    if (!(c0 > 0.0) || evaluate(s, s->x, s->F, s->absF, s->contrib))
        return 0;
    const double T0 = min_T(s);
    double Tk = T0, ck = c0;
    c.tol = path_tol(last);
    for (int k = 1; k <= 3 && now_s() < t_end; ++k) {
        c.c_source = c0 * pow(10.0, -k);
        set_case(s, &c);
        if (newton(s, res, t_end, damp, ptc, 0.0))
            break;
        Tk = min_T(s);
        ck = c.c_source;
    }
    if (ck <= c0 * 1e-3 * 1.0001 && Tk < T0 / 30.0) {
        snprintf(s->diag, sizeof s->diag,
                 "no fully developed solution: without the gas source the granular temperature vanishes "
                 "(continued to cSource = %.2g: min T falls from %.3g to %.3g m2/s2 as the source constant falls "
                 "from %.3g to %.3g; shear production does not sustain T > 0 on its own)",
                 ck, T0, Tk, c0, ck);
        s->diag_kind = DIAG_NO_T;
        return 1;
    }
    return 0;
}

/* describe the case at lam of the path anchor -> target (the moving keys) */
static void describe_path_point(const riser_case *anchor, const riser_case *target, double lam, char *out,
                                size_t len)
{
    riser_case c;
    blend_raw(anchor, target, lam, &c);
    snprintf(out, len, "V_s = %.4g m/s, G_s = %.4g kg/m2/s", c.Vs, c.Gs);
    double va[NCONT], vt[NCONT], vc[NCONT];
    cont_values(anchor, va);
    cont_values(target, vt);
    cont_values(&c, vc);
    for (int k = 0; k < NCONT; ++k)
        if (k != 1 && k != 2 && va[k] != vt[k])
            snprintf(out + strlen(out), len - strlen(out), ", %s = %.4g", cont_names[k], vc[k]);
}

static int continuation(riser_solver *s, const riser_case *target, riser_result *res, double t_end,
                        double t_diag, int *damp, int *ptc, char *what, size_t whatlen, double *lam_reached)
{
    riser_case anchor;
    anchor_case(target, 0, &anchor);
    what[0] = 0;
    double da[NCONT], dt[NCONT];
    cont_values(&anchor, da);
    cont_values(target, dt);
    for (int k = 0; k < NCONT; ++k)
        if (da[k] != dt[k])
            snprintf(what + strlen(what), whatlen - strlen(what), "%s%s", what[0] ? "," : "", cont_names[k]);
    *lam_reached = -1.0;
    if (!what[0])
        return KTC_ENOCONV; /* nothing to continue in */
    int st = KTC_ENOCONV;
    for (int which = 0; which < 2 && st && now_s() < t_end; ++which) {
        if (which == 1) {
            anchor_case(target, 1, &anchor);
            cont_values(&anchor, da);
            what[0] = 0;
            for (int k = 0; k < NCONT; ++k)
                if (da[k] != dt[k])
                    snprintf(what + strlen(what), whatlen - strlen(what), "%s%s", what[0] ? "," : "", cont_names[k]);
        }
        set_case(s, &anchor);
        reset_if_needed(s);
        double th;
        st = homotopy(s, res, t_end, damp, ptc, &th);
    }
    if (st) {
        set_case(s, target);
        return st;
    }
    *lam_reached = 0.0;
    double lam = 0.0, dl = 0.25, lam_prev = -1.0;
    const size_t bytes = (size_t)s->nt * sizeof(double);
    double *xs = malloc(bytes), *xp = malloc(bytes);
    riser_case cb, last = anchor;
    while (lam < 1.0 && now_s() < t_end) {
        double next = lam + dl > 1.0 ? 1.0 : lam + dl;
        blend(&anchor, target, next, &cb);
        if (next < 1.0)
            cb.tol = path_tol(target);
        set_case(s, &cb);
        memcpy(xs, s->x, bytes);
        st = newton(s, res, t_end, damp, ptc, 0.0);
        if (!st) {
            memcpy(xp, xs, bytes);
            lam_prev = lam;
            lam = next;
            last = cb;
            *lam_reached = lam;
            dl *= 1.5;
        } else {
            memcpy(s->x, xs, bytes);
            dl *= 0.25;
            if (dl < 1e-3)
                break;
        }
    }
    if (lam < 1.0 && lam_prev >= 0.0 && now_s() < t_diag) {
        /* stalled: the diagnosis. Toward a target without the gas source,
         * stalled near the end: does T vanish with the source? Otherwise the
         * pseudo-arclength continuation along the path from the last two
         * states, around folds; if the branch turns back, the path folds. */
        if (!target->gas_source && lam > 0.9 && diagnose_no_source(s, &last, t_diag, res, damp, ptc)) {
            st = KTC_ENOCONV;
        } else {
            memcpy(s->x, xs, bytes);
            set_case(s, &last);
            double lam_fold, lam_max;
            int nfolds;
            st = path_arclength(s, &anchor, target, xp, lam_prev, xs, lam, t_diag, res, damp, ptc, &lam_fold,
                                &nfolds, &lam_max);
            if (!st) {
                snprintf(what + strlen(what), whatlen - strlen(what), "+arclength");
                lam = 1.0;
                *lam_reached = 1.0;
            } else if (nfolds > 0 && !target->gas_source &&
                       (1.0 - lam_fold) * anchor.c_source < 0.01 * anchor.c_source) {
                /* the fold is where the source constant has almost vanished */
                snprintf(s->diag, sizeof s->diag,
                         "no fully developed solution: without the gas source the branch with T > 0 folds at "
                         "cSource = %.2g (pseudo-arclength continuation along the path from the anchor case, %d "
                         "turning point%s): shear production does not sustain T > 0 on its own",
                         (1.0 - lam_fold) * anchor.c_source, nfolds, nfolds > 1 ? "s" : "");
                s->diag_kind = DIAG_NO_T;
            } else if (nfolds > 0) {
                char at[300];
                describe_path_point(&anchor, target, lam_fold, at, sizeof at);
                snprintf(s->diag, sizeof s->diag,
                         "choked: the solution branch on the path from the anchor case folds at %.3g of the way "
                         "(%s); the target lies on the far side of the fold (pseudo-arclength continuation "
                         "followed the branch around %d turning point%s, up to %.3g of the way)",
                         lam_fold, at, nfolds, nfolds > 1 ? "s" : "", lam_max);
                s->diag_kind = DIAG_FOLD;
            }
        }
    }
    free(xs);
    free(xp);
    set_case(s, target);
    return lam >= 1.0 ? KTC_OK : KTC_ENOCONV;
}

int riser_solve(riser_solver *s, const riser_case *c, riser_result *res)
{
    const double t0 = now_s();
    memset(res, 0, sizeof *res);
    set_case(s, c);
    if (s->need_guess)
        riser_reset(s);
    s->theta = 1.0;
    s->diag_kind = DIAG_NONE;
    s->diag[0] = 0;
    /* time: the continuation's natural steps until t_cont, its diagnosis
     * (pseudo-arclength along the path, the source test) until t_diag, the
     * homotopy at the target until t_end */
    const double t_end = t0 + c->time_limit, t_cont = t0 + 0.55 * c->time_limit,
                 t_diag = t0 + 0.85 * c->time_limit;
    int damp = 0, ptc = 0, hom = 0;
    double *x0 = malloc((size_t)s->nt * sizeof(double));
    memcpy(x0, s->x, (size_t)s->nt * sizeof(double));
    /* From a previous solution (sweeps, continuation): Newton directly. From the
     * built-in guess: the homotopy from a uniform-T solution, which is what
     * converges there (a direct Newton solve from the guess was measured to fail
     * on the paper's cases). */
    int st = KTC_ENOCONV;
    char first_fail[1024] = "";
    if (s->have_state || c->newton_only) {
        st = newton(s, res, t_end, &damp, &ptc, 0.0);
        snprintf(first_fail, sizeof first_fail, "%s", s->fail);
    }
    /* Cold start: if the case lies outside the range where the homotopy is
     * known to work, continue from the anchor case first; the homotopy at the
     * target itself is the last resort (and the first choice inside the range). */
    char cont[96] = "", why[1024] = "";
    for (int attempt = 0; attempt < 2 && st && now_s() < t_end && !c->newton_only; ++attempt) {
        const int use_cont = attempt == 0;
        if (use_cont) {
            double lam;
            st = continuation(s, c, res, t_cont, t_diag, &damp, &ptc, cont, sizeof cont, &lam);
            if (!cont[0])
                continue; /* inside the anchor range: nothing to continue in */
            hom = 1; /* the anchor is solved by the homotopy */
            if (st)
                snprintf(why + strlen(why), sizeof why - strlen(why),
                         "%scontinuation in %s from the anchor case reached %.3g of the way (%.300s)",
                         why[0] ? "; " : "", cont, lam < 0 ? 0.0 : lam, s->fail);
        } else {
            if (s->diag_kind == DIAG_NO_T)
                break; /* the target has no solution with T > 0: the homotopy cannot help */
            hom = 1;
            s->c = *c;
            if (s->have_state)
                memcpy(s->x, x0, (size_t)s->nt * sizeof(double));
            else
                reset_if_needed(s);
            double reached = -1;
            st = homotopy(s, res, t_end, &damp, &ptc, &reached);
            if (st)
                snprintf(why + strlen(why), sizeof why - strlen(why),
                         "%shomotopy from uniform T reached theta = %.4g (%.300s)", why[0] ? "; " : "", reached,
                         s->fail);
        }
    }
    if (st) {
        char tmp[1024];
        snprintf(tmp, sizeof tmp, "%s%s%.900s", now_s() >= t_end ? "time limit reached; " : "",
                 why[0] ? "" : "", why[0] ? why : s->fail);
        snprintf(s->fail, sizeof s->fail, "%s", tmp);
    }
    s->c = *c;
    free(x0);
    snprintf(res->strategy, sizeof res->strategy, "%s%s%s%s%s%s", "newton", damp ? "+damping" : "",
             ptc ? "+pseudo-transient" : "", hom ? "+homotopy" : "", cont[0] ? "+continuation-in-" : "", cont);
    res->wall_time_s = now_s() - t0;
    if (st) {
        res->converged = 0;
        char diag[200] = "";
        if (!evaluate(s, s->x, s->Ft, s->w, s->contribt)) {
            int im = 0, it = 0, iT = 0;
            for (int i = 0; i < s->N; ++i) {
                if (s->eps[i] > s->eps[im])
                    im = i;
                if (s->T[i] < s->T[it])
                    it = i;
                if (s->T[i] > s->T[iT])
                    iT = i;
            }
            snprintf(diag, sizeof diag,
                     "; last iterate: max eps/eps_max %.4g at r/R %.3f%s, T from %.3g to %.3g m2/s2",
                     s->eps[im] / c->eps_max, s->rc[im] / c->R,
                     s->eps[im] > 0.99 * c->eps_max ? " (packing reached: outside the model's validity)" : "",
                     s->T[it], s->T[iT]);
        }
        /* the diagnosis first: a physical limit the continuation found (a fold,
         * T vanishing without the source), else a numerical failure */
        const char *lead = s->diag_kind ? s->diag
                                        : cont[0] ? "numerical failure: no physical limit found (no fold on the path "
                                                    "from the anchor case, T stays positive)"
                                                  : "numerical failure";
        snprintf(res->message, sizeof res->message, "%.560s; tried: %.250s%s%.300s%s", lead, first_fail,
                 first_fail[0] && strcmp(first_fail, s->fail) ? "; then " : "",
                 strcmp(first_fail, s->fail) ? s->fail : "", diag);
        return st;
    }
    finish(s, res);
    res->converged = res->max_scaled_residual < c->tol && res->flux_error_solids < 1e-8 &&
                     res->flux_error_gas < 1e-8;
    for (int i = 0; i < s->N; ++i)
        if (!(s->eps[i] > 0 && s->eps[i] < c->eps_max && s->T[i] > 0))
            res->converged = 0;
    snprintf(res->message, sizeof res->message, "%s",
             res->converged ? "converged" : "converged residual but an invariant failed");
    s->have_state = 1;
    res->wall_time_s = now_s() - t0;
    return res->converged ? 0 : KTC_ENOCONV;
}

/* Weights of the arclength norm: velocities by V_s, dP/dz by 1000 Pa/m,
 * u_tau by its reference, the rest (q, ln P0, p/p_ref) as they are. */
static void arc_weights(riser_solver *s)
{
    for (int k = 0; k < s->nt; ++k) {
        double sc = 1.0;
        if (k < s->n && k % NV < 2)
            sc = s->c.Vs;
        else if (k == s->n)
            sc = 1000.0;
        else if (k == s->n + 2)
            sc = s->u_ref;
        s->arc_w[k] = 1.0 / (sc * sc);
    }
}

static double arc_norm(const riser_solver *s, const double *a, const double *b)
{
    double r = 0;
    for (int k = 0; k < s->nt; ++k)
        r += s->arc_w[k] * (a[k] - b[k]) * (a[k] - b[k]);
    return sqrt(r);
}

int riser_arclength(riser_solver *s, const riser_case *c, int key, double p_end, int max_points,
                    void (*cb)(const riser_branch_point *, void *), void *ctx, char *msg, size_t msglen)
{
    riser_result res;
    snprintf(msg, msglen, "end of the range reached");
    s->arc_key = 0;
    if (riser_solve(s, c, &res)) {
        snprintf(msg, msglen, "start point did not converge: %s", res.message);
        return -1;
    }
    const double p0 = key == 1 ? c->Gs : c->Vs;
    const int n = s->n, nt = s->nt;
    double *xa = malloc((size_t)nt * sizeof(double)), *xb = malloc((size_t)nt * sizeof(double));
    double *xs = malloc((size_t)nt * sizeof(double));
    riser_branch_point bp = {p0, res.dpdz, res.mean_eps, 0.0, res.newton_iterations, 0};
    memcpy(xa, s->x, (size_t)nt * sizeof(double));
    /* second point by a natural-parameter step of 2 % */
    riser_case c1 = *c;
    const double dir = p_end > p0 ? 1.0 : -1.0;
    if (key == 1)
        c1.Gs = p0 * (1.0 + 0.02 * dir);
    else
        c1.Vs = p0 * (1.0 + 0.02 * dir);
    if (riser_solve(s, &c1, &res)) {
        snprintf(msg, msglen, "second point did not converge: %s", res.message);
        free(xa);
        free(xb);
        free(xs);
        return -1;
    }
    memcpy(xb, s->x, (size_t)nt * sizeof(double));
    s->p_ref = p0;
    xa[n + 3] = 1.0;
    xb[n + 3] = 1.0 + 0.02 * dir;
    s->c = *c;
    arc_weights(s);
    if (cb)
        cb(&bp, ctx);
    int npts = 1;
    double ds = arc_norm(s, xb, xa), prev_dp = dir;
    const double ds_min = 1e-6 * ds;
    riser_case cn = *c;
    cn.newton_only = 1;
    cn.max_iter = 20;
    s->c = cn;
    s->arc_key = key;
    while (npts < max_points) {
        /* secant tangent, predictor, corrector */
        const double len = arc_norm(s, xb, xa);
        for (int k = 0; k < nt; ++k)
            s->arc_t[k] = (xb[k] - xa[k]) / len;
        memcpy(s->arc_x0, xb, (size_t)nt * sizeof(double));
        s->arc_ds = ds;
        for (int k = 0; k < nt; ++k)
            s->x[k] = xb[k] + ds * s->arc_t[k];
        memcpy(xs, s->x, (size_t)nt * sizeof(double));
        riser_result r2;
        memset(&r2, 0, sizeof r2);
        int damp = 0, ptc = 0;
        int st = newton(s, &r2, now_s() + c->time_limit, &damp, &ptc, 0.0);
        if (st) {
            ds *= 0.5;
            if (ds < ds_min) {
                snprintf(msg, msglen, "arclength step fell below %.2g at p = %.6g: %s", ds_min,
                         xb[n + 3] * s->p_ref, s->fail);
                break;
            }
            continue;
        }
        const double pnew = s->x[n + 3] * s->p_ref;
        const double dp_ds = (s->x[n + 3] - xb[n + 3]) / ds;
        memcpy(xa, xb, (size_t)nt * sizeof(double));
        memcpy(xb, s->x, (size_t)nt * sizeof(double));
        /* point summary */
        double me = 0;
        for (int i = 0; i < s->N; ++i)
            me += s->eps[i] * s->vol[i];
        bp.p = pnew;
        bp.dpdz = -s->x[n];
        bp.mean_eps = me / s->Vtot;
        bp.dp_ds = dp_ds;
        bp.newton_iterations = r2.newton_iterations;
        bp.turning = (dp_ds > 0) != (prev_dp > 0);
        prev_dp = dp_ds;
        if (cb)
            cb(&bp, ctx);
        ++npts;
        if ((dir > 0 && pnew >= p_end) || (dir < 0 && pnew <= p_end) || !(pnew > 0))
            break;
        if (r2.newton_iterations <= 4)
            ds *= 1.5;
    }
    if (npts >= max_points)
        snprintf(msg, msglen, "sweep.points = %d points reached at p = %.6g", max_points, xb[n + 3] * s->p_ref);
    s->arc_key = 0;
    s->c = *c;
    free(xa);
    free(xb);
    free(xs);
    return npts;
}

const riser_profiles *riser_get_profiles(const riser_solver *s, int *ncells)
{
    if (ncells)
        *ncells = s->N;
    return &s->prof;
}

/* Directional-derivative check of the coloured Jacobian at the current state:
 * returns max_k |(J v)_k - (F(x + t v) - F(x))_k / t| / max_k |(J v)_k|.
 * Used by the tests to prove the coloured Jacobian is the true one. */
double riser_check_jacobian(riser_solver *s, unsigned seed)
{
    const int n = s->n, nt = s->nt;
    if (s->need_guess)
        riser_reset(s);
    if (evaluate(s, s->x, s->F, s->absF, s->contrib))
        return INFINITY;
    memcpy(s->eps_guess, s->eps, (size_t)s->N * sizeof(double));
    s->skip_factor = 1;
    int st = jacobian(s, s->x, s->F, s->contrib, 0.0, s->absF);
    s->skip_factor = 0;
    if (st)
        return INFINITY;
    double *v = malloc((size_t)nt * sizeof(double)), *Jv = calloc((size_t)nt, sizeof(double));
    srand(seed);
    for (int k = 0; k < nt; ++k)
        v[k] = ((double)rand() / RAND_MAX - 0.5) * (k < n ? 0.1 : (k == n ? 10.0 : 0.01));
    for (int i = 0; i < n; ++i) {
        for (int j = i - LB; j <= i + UB; ++j)
            if (j >= 0 && j < n)
                Jv[i] += gsl_matrix_get(s->AB, (size_t)j, (size_t)(UB + LB + i - j)) * v[j];
        for (int g = 0; g < RISER_NG; ++g)
            Jv[i] += gsl_matrix_get(s->Bm, (size_t)i, (size_t)g) * v[n + g];
    }
    for (int k = 0; k < RISER_NG; ++k) {
        for (int j = 0; j < n; ++j)
            Jv[n + k] += gsl_matrix_get(s->Cm, (size_t)k, (size_t)j) * v[j];
        for (int g = 0; g < RISER_NG; ++g)
            Jv[n + k] += gsl_matrix_get(s->Dm, (size_t)k, (size_t)g) * v[n + g];
    }
    const double t = 1e-6;
    for (int k = 0; k < nt; ++k)
        s->xt[k] = s->x[k] + t * v[k];
    double err = 0;
    if (evaluate(s, s->xt, s->Ft, s->w, s->contribt))
        err = INFINITY;
    double jmax = 0;
    for (int k = 0; k < nt; ++k) {
        double fd = (s->Ft[k] - s->F[k]) / t;
        double e = fabs(fd - Jv[k]) / (s->absF[k] + 1e-300);
        if (e > err)
            err = e;
        if (fabs(Jv[k]) / (s->absF[k] + 1e-300) > jmax)
            jmax = fabs(Jv[k]) / (s->absF[k] + 1e-300);
    }
    free(v);
    free(Jv);
    return err / (jmax + 1e-300);
}

/* The local and the full finite-difference Jacobians at the current state:
 * the number of entries (band block, B, C, D) in which they differ (as
 * values: +0 and -0 are equal); -1 on a closure error. The test of
 * solver.jacobian local (tests/standalone/test_jacobian.c). */
long riser_compare_jacobians(riser_solver *s)
{
    const int full0 = s->c.jac_full;
    gsl_matrix *m[4] = {s->AB, s->Bm, s->Cm, s->Dm}, *copy[4];
    long ndiff = -1;
    if (s->need_guess)
        riser_reset(s);
    if (evaluate(s, s->x, s->F, s->absF, s->contrib))
        return -1;
    s->skip_factor = 1;
    s->c.jac_full = 0;
    int st = jacobian(s, s->x, s->F, s->contrib, 0.0, s->absF);
    for (int k = 0; k < 4; ++k) {
        copy[k] = gsl_matrix_alloc(m[k]->size1, m[k]->size2);
        gsl_matrix_memcpy(copy[k], m[k]);
    }
    s->c.jac_full = 1;
    if (!st)
        st = evaluate(s, s->x, s->F, s->absF, s->contrib);
    if (!st)
        st = jacobian(s, s->x, s->F, s->contrib, 0.0, s->absF);
    if (!st) {
        ndiff = 0;
        for (int k = 0; k < 4; ++k)
            for (size_t i = 0; i < m[k]->size1; ++i)
                for (size_t j = 0; j < m[k]->size2; ++j)
                    ndiff += gsl_matrix_get(m[k], i, j) != gsl_matrix_get(copy[k], i, j);
    }
    for (int k = 0; k < 4; ++k)
        gsl_matrix_free(copy[k]);
    s->skip_factor = 0;
    s->c.jac_full = full0;
    return ndiff;
}
