/* The solver object (create, free, the case it holds) and riser_solve: the
 * strategy that chooses between Newton from a previous state, the continuation
 * from the anchor case and the homotopy at the target, and the result message. */
#include "riser.h"
#include "solver.h"

#include "alloc.h"

/* Every double array of the solver with its length: the one list that
 * riser_create allocates and riser_free frees. Returns the count (at most
 * RS_MAX_ARRAYS). */
enum { RS_MAX_ARRAYS = 128 };
typedef struct {
    double **p;
    size_t n;
} rs_array;

static size_t solver_arrays(riser_solver *s, rs_array *a)
{
    const size_t nt = (size_t)s->nt, N = (size_t)s->N;
    size_t k = 0;
    double **vec_nt[] = {&s->x, &s->xt, &s->F, &s->Ft, &s->absF, &s->w, &s->dx, &s->jac.h, &s->jac.Fm, &s->newton_w, &s->newton_m,
                         &s->arc.t, &s->arc.x0, &s->arc.w, &s->stage.x, &s->work.solve_x0, &s->work.hom_xs,
                         &s->work.fade_xs, &s->work.fade_xp, &s->work.fade_xl, &s->work.cont_xs,
                         &s->work.cont_xp, &s->work.parc_xa, &s->work.parc_xb, &s->work.barc_xa,
                         &s->work.barc_xb, &s->work.barc_xs};
    double **vec_N[] = {&s->mesh.rc,      &s->mesh.vol,    &s->eps_guess,   &s->stage.eps,   &s->stage.T,
                        &s->stage.g0,     &s->stage.beta,  &s->stage.mus,   &s->stage.Kt,    &s->stage.gam,
                        &s->stage.S,      &s->stage.mutc,  &s->stage.prod,  &s->stage.nus,   &s->stage.kap,
                        &s->stage.t12x,   &s->stage.t2c,   &s->stage.nut_s, &s->stage.nuc_s, &s->stage.cond,
                        &s->stage.ur,     &s->stage.kk,    &s->stage.Pk,    &s->stage.Dk,    &s->stage.Sk,
                        &s->stage.pc,     &s->stage.gcoll, &s->stage.ee,    &s->hom.wT,      &s->hom.lnTref,
                        &s->work.diag_tmp, &s->stage.mutk};
    double **vec_faces[] = {&s->mesh.rf, &s->mesh.af, &s->stage.mutf, &s->stage.mutf_raw};
    riser_profiles *p = &s->prof;
    double **vec_prof[] = {&p->r, &p->eps, &p->U, &p->V, &p->T, &p->Ps, &p->nu_s, &p->kappa, &p->mu_t,
                           &p->beta, &p->Gr, &p->prod, &p->src, &p->diss_coll, &p->diss_drag,
                           &p->t12x, &p->t2c, &p->t_eddy, &p->stokes, &p->re_p, &p->coll_ratio,
                           &p->cond, &p->k, &p->k_prod, &p->k_diss, &p->k_sink, &p->epsk};
#define RS_ADD(list, len)                                                                                         \
    for (size_t j = 0; j < sizeof list / sizeof list[0]; ++j, ++k)                                                 \
        if (a)                                                                                                     \
            a[k] = (rs_array){list[j], len};
    RS_ADD(vec_nt, nt)
    RS_ADD(vec_N, N)
    RS_ADD(vec_faces, N + 1)
    RS_ADD(vec_prof, N)
#undef RS_ADD
    for (int j = 0; j < RISER_PRED_MAX; ++j, ++k)
        if (a)
            a[k] = (rs_array){&s->pred.x[j], nt};
    if (a) {
        a[k++] = (rs_array){&s->contrib, N * RISER_NG};
        a[k++] = (rs_array){&s->contribt, N * RISER_NG};
        a[k++] = (rs_array){&s->jac.cm, N * RISER_NG};
        a[k++] = (rs_array){&s->jac.save, (size_t)NSTAGE_CELL * N + 2 * (N + 1) + 9};
    } else {
        k += 4;
    }
    return k;
}

/* Allocate everything in one place; any failure frees what was allocated
 * (riser_free copes with a partly built solver) and returns NULL. */
riser_solver *riser_create(const riser_case *c)
{
    if (c->grid.cells < 4)
        return NULL;
    riser_solver *s = rs_calloc(1, sizeof *s);
    if (!s)
        return NULL;
    s->c = *c;
    const int N = c->grid.cells;
    s->N = N;
    s->nv = c->model.eddy_model == KTC_EDDY_K_EPSILON ? 5 : c->model.eddy_model == KTC_EDDY_KL ? 4 : 3;
    s->lb = s->ub = 2 * s->nv - 1;
    s->n = NV * N;
    s->nt = s->n + RISER_NG;
    rs_array arrays[RS_MAX_ARRAYS];
    const size_t na = solver_arrays(s, arrays);
    int ok = 1;
    for (size_t k = 0; k < na && ok; ++k)
        ok = (*arrays[k].p = rs_dalloc(arrays[k].n)) != NULL;
    const size_t Nz = (size_t)N;
    ok = ok && (s->jac.AB = rs_matrix_alloc((size_t)s->n, 2 * LB + UB + 1)) &&
         (s->jac.Bm = rs_matrix_alloc((size_t)s->n, RISER_NG)) &&
         (s->jac.Cm = rs_matrix_alloc(RISER_NG, (size_t)s->n)) && (s->jac.Dm = rs_matrix_alloc(RISER_NG, RISER_NG)) &&
         (s->jac.Sm = rs_matrix_alloc(RISER_NG, RISER_NG)) && (s->jac.piv = rs_vector_uint_alloc((size_t)s->n)) &&
         (s->jac.perm = rs_permutation_alloc(RISER_NG)) &&
         (s->jac.mask = rs_calloc(4 * Nz + 4, 1)); /* cells, faces, none, all */
    if (!ok) {
        riser_free(s);
        return NULL;
    }
    s->hom.theta = 1.0;
    double **stage[NSTAGE_CELL] = {&s->stage.eps,  &s->stage.T,     &s->stage.g0,    &s->stage.beta,  &s->stage.kk,
                                   &s->stage.nus,  &s->stage.nut_s, &s->stage.nuc_s, &s->stage.ur,    &s->stage.kap,
                                   &s->stage.mus,  &s->stage.Kt,    &s->stage.gam,   &s->stage.t12x,  &s->stage.t2c,
                                   &s->stage.mutc, &s->stage.S,     &s->stage.Dk,    &s->stage.Sk,    &s->stage.prod,
                                   &s->stage.cond, &s->stage.Pk,    &s->stage.pc,    &s->stage.gcoll, &s->stage.ee,
                                   &s->stage.mutk};
    memcpy(s->stage.cell, stage, sizeof stage);
    rs_set_grid(s, c->phys.R);
    s->need_guess = 1; /* computed by the first solve (inside its timing) */
    return s;
}

void riser_free(riser_solver *s)
{
    if (!s)
        return;
    rs_array arrays[RS_MAX_ARRAYS];
    const size_t na = solver_arrays(s, arrays);
    for (size_t k = 0; k < na; ++k)
        free(*arrays[k].p);
    free(s->jac.mask);
    gsl_matrix_free(s->jac.AB);
    gsl_matrix_free(s->jac.Bm);
    gsl_matrix_free(s->jac.Cm);
    gsl_matrix_free(s->jac.Dm);
    gsl_matrix_free(s->jac.Sm);
    gsl_vector_uint_free(s->jac.piv);
    gsl_permutation_free(s->jac.perm);
    free(s);
}

/* The predictor of riser_set_predictor: x + sum_j w_j (x - x_j); the state
 * before it is kept in x_unpredicted for the fallback. */
static void predict(riser_solver *s, double *x_unpredicted)
{
    memcpy(x_unpredicted, s->x, (size_t)s->nt * sizeof(double));
    for (int k = 0; k < s->nt; ++k) {
        if (k == s->n + 3)
            continue; /* the continuation parameter is not extrapolated */
        double d = 0.0;
        for (int j = 0; j < s->pred.m; ++j)
            d += s->pred.w[j] * (x_unpredicted[k] - s->pred.x[j][k]);
        s->x[k] += d;
    }
}

void riser_set_predictor(riser_solver *s, const double *const *x_prev, const double *w, int m)
{
    s->pred.m = 0;
    if (!s->have_state || m < 1 || m > RISER_PRED_MAX)
        return;
    for (int j = 0; j < m; ++j)
        if (!x_prev[j] || !(fabs(w[j]) <= 8.0) || w[j] == 0.0)
            return;
    for (int j = 0; j < m; ++j) {
        memcpy(s->pred.x[j], x_prev[j], (size_t)s->nt * sizeof(double));
        s->pred.w[j] = w[j];
    }
    s->pred.m = m;
}

const double *riser_state(const riser_solver *s, int *n)
{
    if (n)
        *n = s->nt;
    return s->have_state ? s->x : NULL;
}

/* the start another solver's solution gives (its cell unknowns already in
 * s->x): its global unknowns with the homotopy parameter at the target, its
 * velocity scale; not a converged state of s (have_state 0) until s converges */
static void adopt_start(riser_solver *s, const riser_solver *cs)
{
    for (int g = 0; g < RISER_NG; ++g)
        s->x[s->n + g] = cs->x[cs->n + g];
    s->x[s->n + 3] = 1.0;
    s->u_ref = cs->u_ref;
    s->need_guess = 0;
    s->fresh = 0;
    s->have_state = 0;
}

/* Grid sequencing (solver.gridSequencing): a cold start on N >= 4 SEQ_MIN
 * cells first solves the same case on N / 4 cells (itself by riser_solve,
 * so that 400 cells and more descend further), within a third of the time
 * limit, and starts Newton on this grid from its solution interpolated
 * linearly in r between the coarse cell centres: constant towards the axis
 * (symmetry), and towards the wall U to the coarse solids slip velocity and,
 * with the resolved gas wall, V to 0 at r = R; q (and ln k) on the line
 * through the last two coarse cells there.
 * The globals (dP/dz, ln P0, u_tau) are the coarse ones. Returns 1 with s->x
 * so set (the coarse solve's Newton iterations and Jacobians in *its, *jac),
 * else 0 with the reason in fail (-1: out of memory). */
enum { SEQ_MIN = 25 };

static int coarse_start(riser_solver *s, const riser_case *c, int *its, int *jac, int *ncoarse, char *fail,
                        size_t len)
{
    riser_case cc = *c;
    cc.grid.cells = c->grid.cells / 4;
    cc.ctl.time_limit = c->ctl.time_limit / 3.0;
    cc.ctl.verbose = 0;
    *ncoarse = cc.grid.cells;
    riser_solver *cs = riser_create(&cc);
    if (!cs) {
        snprintf(fail, len, "out of memory: cannot allocate the solver of the coarse grid (%d cells)", cc.grid.cells);
        return -1;
    }
    riser_result cr;
    const int st = riser_solve(cs, &cc, &cr);
    *its = cr.newton_iterations;
    *jac = cr.jacobians;
    if (st) {
        snprintf(fail, len, "the solve on %d cells failed: %.200s", cc.grid.cells, cr.message);
        riser_free(cs);
        return st == RISER_ENOMEM ? -1 : 0;
    }
    const int N = s->N, Nc = cs->N, nv = NV, L = Nc - 1;
    int i = 0; /* the coarse interval of r: both grids run from the axis out */
    for (int j = 0; j < N; ++j) {
        const double r = s->mesh.rc[j];
        while (i + 1 < L && cs->mesh.rc[i + 1] < r)
            ++i;
        for (int v = 0; v < nv; ++v) {
            double val;
            if (r <= cs->mesh.rc[0]) {
                val = cs->x[v];
            } else if (r >= cs->mesh.rc[L]) {
                /* between the last coarse centre and the wall */
                const double a = (r - cs->mesh.rc[L]) / (c->phys.R - cs->mesh.rc[L]);
                const double xL = cs->x[nv * L + v];
                if (v == 0)
                    val = xL + a * (cs->stage.Uw - xL);
                else if (v == 1 && c->model.gas_wall == GASWALL_RESOLVED)
                    val = (1.0 - a) * xL;
                else /* q, ln k: the line through the last two coarse cells */
                    val = xL +
                          (r - cs->mesh.rc[L]) * (xL - cs->x[nv * (L - 1) + v]) / (cs->mesh.rc[L] - cs->mesh.rc[L - 1]);
            } else {
                const double a = (r - cs->mesh.rc[i]) / (cs->mesh.rc[i + 1] - cs->mesh.rc[i]);
                val = (1.0 - a) * cs->x[nv * i + v] + a * cs->x[nv * (i + 1) + v];
            }
            s->x[nv * j + v] = val;
        }
    }
    adopt_start(s, cs);
    riser_free(cs);
    return 1;
}

/* A failed solve in one line of engineering terms, from the diagnosis of
 * the continuation (the details, in the solver's terms, go to the message) */
/* packed_rr: r/R of the last iterate's densest cell when it has packed
 * (eps >= PACKED_FRACTION eps_max), else < 0 */
static void failure_reason(const riser_solver *s, const riser_case *c, int timed_out, double packed_rr, char *buf,
                           size_t n)
{
    const char *geo = c->phys.geometry == GEOM_PIPE ? "pipe" : "channel";
    switch (s->diagnosis.kind) {
    case DIAG_PACKING: {
        const double rr = s->diagnosis.r_over_R;
        snprintf(buf, n,
                 "no fully developed flow at G_s = %g kg/m2/s, V_s = %g m/s in this %s: the solids pack %s on "
                 "the way there, and the model (no frictional stresses) has no packed solution",
                 c->op.Gs, c->op.Vs, geo, rr > 0.9 ? "at the wall" : rr < 0.1 ? "on the axis" : "inside the flow");
        break;
    }
    case DIAG_FOLD:
        snprintf(buf, n,
                 "no fully developed flow at V_s = %g m/s, G_s = %g kg/m2/s: the solution branch followed toward "
                 "it turns back before reaching it (a fold; in V_s or G_s, the choking transition)",
                 c->op.Vs, c->op.Gs);
        break;
    case DIAG_NO_T:
        snprintf(buf, n,
                 "no fully developed flow at V_s = %g m/s, G_s = %g kg/m2/s without the gas-turbulence source: "
                 "shear and the wall alone do not sustain the particles' fluctuations (T -> 0)",
                 c->op.Vs, c->op.Gs);
        break;
    default:
        if (timed_out)
            snprintf(buf, n,
                     "no solution within solver.timeLimit = %g s at V_s = %g m/s, G_s = %g kg/m2/s on %d cells: "
                     "give it more time or fewer cells",
                     c->ctl.time_limit, c->op.Vs, c->op.Gs, c->grid.cells);
        else if (packed_rr >= 0.0)
            snprintf(buf, n,
                     "the solver did not converge at V_s = %g m/s, G_s = %g kg/m2/s: its last iterate has the "
                     "solids packed %s (outside the model, which has no frictional stresses); no fold or packing "
                     "was confirmed on a continuation path",
                     c->op.Vs, c->op.Gs,
                     packed_rr > 0.9 ? "at the wall" : packed_rr < 0.1 ? "on the axis" : "inside the flow");
        else
            snprintf(buf, n,
                     "the solver did not converge at V_s = %g m/s, G_s = %g kg/m2/s: a numerical failure, no "
                     "physical limit (packing, choking) was found",
                     c->op.Vs, c->op.Gs);
        break;
    }
}

/* what one solve tried: the deadlines, the strategies used, the grid
 * sequencing's outcome, and why the attempts failed */
typedef struct {
    double t0, t_end, t_cont, t_diag;
    int damp, ptc, hom, seq, seq_n, twin;
    char seq_fail[300], first_fail[1024], cont[96], why[1024];
} attempts;

/* From a previous solution (sweeps, continuation), a prediction or the coarse
 * grid's solution: Newton directly (a direct Newton solve from the built-in
 * guess was measured to fail on the paper's cases: the cold start is the
 * homotopy's, cold_attempts). x0 keeps the start for the fallbacks. */
static int first_newton(riser_solver *s, const riser_case *c, attempts *a, riser_result *res, double *x0)
{
    int st = KTC_ENOCONV;
    const int predicted = s->have_state && s->pred.m > 0;
    if (predicted)
        predict(s, x0); /* x0: the previous solution, for the fallbacks below */
    s->pred.m = 0;
    if (s->have_state || c->ctl.newton_only || a->seq) {
        const rs_controls ctl = rs_controls_of(c, a->t_end);
        st = rs_newton(s, &ctl, res, &a->damp, &a->ptc);
        if (st && predicted) {
            /* the secant prediction failed: Newton from the previous solution itself */
            memcpy(s->x, x0, (size_t)s->nt * sizeof(double));
            st = rs_newton(s, &ctl, res, &a->damp, &a->ptc);
        }
        snprintf(a->first_fail, sizeof a->first_fail, "%s%.900s",
                 a->seq ? "Newton from the coarse grid's solution: " : "", s->fail);
        if (st && a->seq) {
            /* the strategy from the built-in guess on this grid */
            riser_reset(s);
            memcpy(x0, s->x, (size_t)s->nt * sizeof(double));
        }
    } else if (a->seq_fail[0]) {
        snprintf(a->first_fail, sizeof a->first_fail, "grid sequencing: %s", a->seq_fail);
    }
    return st;
}

/* T vanished (or the solids packed) as the source faded out at the target's
 * parameters: that branch has no solution within the model without the
 * source, but another may (shear production and the wall holding T up): the
 * path that fades the source along the way from the anchor case. The first
 * diagnosis stands if that fails too. */
static int fade_on_path(riser_solver *s, const riser_case *c, attempts *a, riser_result *res)
{
    char diag1[sizeof s->diagnosis.text], cont2[96];
    const int kind1 = s->diagnosis.kind;
    snprintf(diag1, sizeof diag1, "%s", s->diagnosis.text);
    s->diagnosis.kind = DIAG_NONE;
    s->diagnosis.text[0] = 0;
    s->fade_on_path = 1;
    double lam2;
    const int st = rs_continuation(s, c, res, a->t_diag, a->t_end, &a->damp, &a->ptc, cont2, sizeof cont2, &lam2);
    s->fade_on_path = 0;
    if (!st) {
        snprintf(a->cont, sizeof a->cont, "%s", cont2);
    } else {
        snprintf(a->why + strlen(a->why), sizeof a->why - strlen(a->why),
                 "; continuation with the source faded along the path reached %.3g of the way (%.200s)",
                 lam2 < 0 ? 0.0 : lam2, s->fail);
        snprintf(s->diagnosis.text, sizeof s->diagnosis.text, "%s", diag1);
        s->diagnosis.kind = kind1;
    }
    return st;
}

/* Cold start: if the case lies outside the range where the homotopy is
 * known to work, continue from the anchor case first; the homotopy at the
 * target itself is the last resort (and the first choice inside the range). */
static int cold_attempts(riser_solver *s, const riser_case *c, attempts *a, riser_result *res, const double *x0,
                         int st)
{
    for (int attempt = 0; attempt < 3 && st && rs_now_s() < a->t_end && !c->ctl.newton_only; ++attempt) {
        if (attempt == 2) {
            /* Simonin's source: continue from the target with eq. (10)'s
             * source, which heats the particles more and converges where
             * the homotopy toward the weak covariance source does not
             * (Johnson-Jackson walls: docs/solver-choices.md) */
            if (c->model.source_form != SOURCE_SIMONIN || !c->model.gas_source ||
                c->model.kinetic_theory != KT_PEIRANO_LECKNER ||
                s->diagnosis.kind == DIAG_NO_T || s->diagnosis.kind == DIAG_PACKING)
                break;
            double lam;
            char what[96];
            s->source_path = 1;
            if (s->have_state)
                memcpy(s->x, x0, (size_t)s->nt * sizeof(double));
            /* the last attempt: its steps may take the time the diagnosis
             * would have had */
            st = rs_continuation(s, c, res, a->t_diag, a->t_end, &a->damp, &a->ptc, what, sizeof what, &lam);
            s->source_path = 0;
            if (!st)
                snprintf(a->cont, sizeof a->cont, "%s", what);
            else
                snprintf(a->why + strlen(a->why), sizeof a->why - strlen(a->why),
                         "%scontinuation in %s from the anchor case reached %.3g of the way (%.300s)",
                         a->why[0] ? "; " : "", what, lam < 0 ? 0.0 : lam, s->fail);
            continue;
        }
        if (attempt == 0) {
            double lam;
            st = rs_continuation(s, c, res, a->t_cont, a->t_diag, &a->damp, &a->ptc, a->cont, sizeof a->cont, &lam);
            if (!a->cont[0])
                continue; /* inside the anchor range: nothing to continue in */
            a->hom = 1;   /* the anchor is solved by the homotopy */
            if (st)
                snprintf(a->why + strlen(a->why), sizeof a->why - strlen(a->why),
                         "%scontinuation in %s from the anchor case reached %.3g of the way (%.300s)",
                         a->why[0] ? "; " : "", a->cont, lam < 0 ? 0.0 : lam, s->fail);
            if (st && (s->diagnosis.kind == DIAG_NO_T || s->diagnosis.kind == DIAG_PACKING) && !c->model.gas_source &&
                rs_now_s() < a->t_diag)
                st = fade_on_path(s, c, a, res);
        } else {
            if (s->diagnosis.kind == DIAG_NO_T || s->diagnosis.kind == DIAG_PACKING)
                break; /* no solution on the paths tried (T vanishes, or the solids pack):
                        * the homotopy at the target converged none of the
                        * design-space or stability-map points after either */
            a->hom = 1;
            s->c = *c;
            if (s->have_state)
                memcpy(s->x, x0, (size_t)s->nt * sizeof(double));
            else
                rs_reset_if_needed(s);
            double reached = -1;
            st = rs_homotopy(s, res, a->t_end, &a->damp, &a->ptc, &reached);
            if (st)
                snprintf(a->why + strlen(a->why), sizeof a->why - strlen(a->why),
                         "%shomotopy from uniform T reached theta = %.4g (%.300s)", a->why[0] ? "; " : "", reached,
                         s->fail);
        }
    }
    return st;
}

/* the message of a failed solve: the diagnosis first (a physical limit the
 * continuation found: a fold, T vanishing without the source, packing; else
 * a numerical failure), what was tried, and the last iterate */
static void failed_result(riser_solver *s, const riser_case *c, const attempts *a, riser_result *res)
{
    res->converged = 0;
    char diag[200] = "";
    double packed_rr = -1.0;
    if (!rs_evaluate(s, s->x, s->Ft, s->w, s->contribt)) {
        int im = 0, it = 0, iT = 0;
        for (int i = 0; i < s->N; ++i) {
            if (s->stage.eps[i] > s->stage.eps[im])
                im = i;
            if (s->stage.T[i] < s->stage.T[it])
                it = i;
            if (s->stage.T[i] > s->stage.T[iT])
                iT = i;
        }
        snprintf(diag, sizeof diag, "; last iterate: max eps/eps_max %.4g at r/R %.3f%s, T from %.3g to %.3g m2/s2",
                 s->stage.eps[im] / c->phys.eps_max, s->mesh.rc[im] / c->phys.R,
                 s->stage.eps[im] >= PACKED_FRACTION * c->phys.eps_max
                     ? " (packing reached: outside the model's validity)"
                     : "",
                 s->stage.T[it], s->stage.T[iT]);
        if (s->stage.eps[im] >= PACKED_FRACTION * c->phys.eps_max)
            packed_rr = s->mesh.rc[im] / c->phys.R;
    }
    const char *lead = s->diagnosis.kind ? s->diagnosis.text
                       : a->cont[0] ? "numerical failure: no physical limit found (no fold on the path "
                                      "from the anchor case, T stays positive)"
                                    : "numerical failure";
    failure_reason(s, c, rs_now_s() >= a->t_end, packed_rr, res->reason, sizeof res->reason);
    snprintf(res->message, sizeof res->message, "%.560s; tried: %.250s%s%.300s%s", lead, a->first_fail,
             a->first_fail[0] && strcmp(a->first_fail, s->fail) ? "; then " : "",
             strcmp(a->first_fail, s->fail) ? s->fail : "", diag);
}

/* a converged state: its result (rs_finish), the invariants, the validity checks */
static int converged_result(riser_solver *s, const riser_case *c, riser_result *res)
{
    rs_finish(s, res);
    res->converged = res->max_scaled_residual < c->ctl.tol && res->flux_error_solids < 1e-8 &&
                     res->flux_error_gas < 1e-8;
    for (int i = 0; i < s->N; ++i)
        if (!(s->stage.eps[i] > 0 && s->stage.eps[i] < c->phys.eps_max && s->stage.T[i] > 0))
            res->converged = 0;
    res->validity = 0;
    res->reason[0] = 0;
    if (res->converged)
        riser_validity(c, &s->prof, s->N, res);
    snprintf(res->message, sizeof res->message, "%s",
             res->converged ? "converged" : "converged residual but an invariant failed");
    s->have_state = 1;
    return res->converged ? 0 : KTC_ENOCONV;
}

/* The k-l twin's start for a k-epsilon case: the same case with
 * model.eddyViscosity kl solved by its own strategy (on the same grid, with
 * half the time left), and its state as the k-epsilon unknowns: U, V, q and
 * ln k as they are, ln epsilon from the k-l dissipation rate C_D k^(3/2)/l
 * (the rate the epsilon equation transports). Why: the continuation's
 * anchors may not reach Simonin's model in full with k-epsilon, while k-l's
 * solution of the same case lies near it (docs/solver-choices.md measures
 * both). Returns 1 with the start in s->x, 0
 * when the twin did not converge (why in fail), -1 out of memory. */
static int kl_twin_start(riser_solver *s, const riser_case *c, double t_end, int *its, int *jac, char *fail,
                         size_t len)
{
    riser_case cc = *c;
    cc.model.eddy_model = KTC_EDDY_KL;
    cc.ctl.verbose = 0;
    cc.ctl.time_limit = fmax(0.5 * (t_end - rs_now_s()), 0.01);
    riser_solver *cs = riser_create(&cc);
    if (!cs) {
        snprintf(fail, len, "out of memory: cannot allocate the solver of the k-l twin");
        return -1;
    }
    riser_result cr;
    const int st = riser_solve(cs, &cc, &cr);
    *its = cr.newton_iterations;
    *jac = cr.jacobians;
    if (!st && rs_evaluate(cs, cs->x, cs->Ft, NULL, cs->contribt) == KTC_OK) {
        const int nk = cs->nv;
        for (int i = 0; i < s->N; ++i) {
            for (int v = 0; v < nk; ++v)
                s->x[NV * i + v] = cs->x[nk * i + v];
            /* the source stage's Dk is (1 - eps) rho_g times the rate */
            const double e = cs->stage.Dk[i] / ((1.0 - cs->stage.eps[i]) * c->phys.rho_g);
            s->x[NV * i + 4] = log(e > 1e-300 ? e : 1e-300);
        }
        adopt_start(s, cs);
    } else {
        snprintf(fail, len, "the k-l twin did not converge: %.300s", cr.message);
    }
    riser_free(cs);
    return st == RISER_ENOMEM ? -1 : !st;
}

/* the last cold attempt of a k-epsilon case with Peirano & Leckner's
 * particles: Newton from the k-l twin's solution (kl_twin_start); returns
 * the status (RISER_ENOMEM out of memory), a->why extended on a failure */
static int twin_attempt(riser_solver *s, const riser_case *c, attempts *a, riser_result *res)
{
    int its = 0, jac = 0;
    char fail[400] = "";
    const int ok = kl_twin_start(s, c, a->t_end, &its, &jac, fail, sizeof fail);
    res->newton_iterations += its;
    res->jacobians += jac;
    int st = ok < 0 ? RISER_ENOMEM : KTC_ENOCONV;
    if (ok == 1) {
        rs_set_case(s, c);
        const rs_controls ctl = rs_controls_of(c, a->t_end);
        st = rs_newton(s, &ctl, res, &a->damp, &a->ptc);
        if (st)
            snprintf(fail, sizeof fail, "%.300s", s->fail);
    }
    if (!st) {
        /* the solution stands: what the failed attempts diagnosed does not */
        a->twin = 1;
        a->hom = 0;
        a->cont[0] = 0;
        s->diagnosis.kind = DIAG_NONE;
        s->diagnosis.text[0] = 0;
    } else {
        snprintf(a->why + strlen(a->why), sizeof a->why - strlen(a->why), "%sNewton from the k-l twin's solution: %s",
                 a->why[0] ? "; " : "", fail);
    }
    return st;
}

/* a solve at the G_s of the case (flux mode) */
static int solve_flux(riser_solver *s, const riser_case *c, riser_result *res)
{
    attempts a = {.t0 = rs_now_s()};
    memset(res, 0, sizeof *res);
    rs_set_case(s, c);
    int seq_its = 0, seq_jac = 0;
    if (!s->have_state && !c->ctl.newton_only && c->ctl.grid_seq && c->grid.cells >= 4 * SEQ_MIN)
        a.seq = coarse_start(s, c, &seq_its, &seq_jac, &a.seq_n, a.seq_fail, sizeof a.seq_fail);
    if (a.seq < 0) {
        snprintf(res->message, sizeof res->message, "%s", a.seq_fail);
        snprintf(res->reason, sizeof res->reason, "%s", a.seq_fail);
        return RISER_ENOMEM;
    }
    if (s->need_guess && !a.seq)
        riser_reset(s);
    s->hom.theta = 1.0;
    s->diagnosis.kind = DIAG_NONE;
    s->diagnosis.text[0] = 0;
    /* time: the continuation's natural steps until t_cont, its diagnosis
     * (pseudo-arclength along the path, the source test) until t_diag, the
     * homotopy at the target until t_end (2 % of the limit, at most 0.2 s,
     * before it: the time to assemble the result and its message stays
     * inside the limit) */
    const double lim = c->ctl.time_limit;
    a.t_end = a.t0 + lim - fmin(0.02 * lim, 0.2);
    a.t_cont = a.t0 + 0.55 * lim;
    a.t_diag = a.t0 + 0.85 * lim;
    double *x0 = s->work.solve_x0;
    memcpy(x0, s->x, (size_t)s->nt * sizeof(double));
    int st = first_newton(s, c, &a, res, x0);
    res->newton_iterations += seq_its;
    res->jacobians += seq_jac;
    st = cold_attempts(s, c, &a, res, x0, st);
    if (st && c->model.kinetic_theory == KT_AHMADI && !c->ctl.newton_only && rs_now_s() < a.t_cont &&
        s->diagnosis.kind == DIAG_NONE) {
        /* Cao & Ahmadi's source in the guess starts MFiX's channel cases near
         * their solution but some of the tutorial pipes not at all; eq.
         * (10)'s hotter guess converges those (docs/solver-choices.md): a
         * second cold start from it */
        s->guess_paper_source = 1;
        riser_reset(s);
        memcpy(x0, s->x, (size_t)s->nt * sizeof(double));
        st = cold_attempts(s, c, &a, res, x0, KTC_ENOCONV);
        s->guess_paper_source = 0;
        if (!st)
            snprintf(a.cont + strlen(a.cont), sizeof a.cont - strlen(a.cont), "%s", a.cont[0] ? "+guess-eq10" : "");
    }
    if (st && c->model.eddy_model == KTC_EDDY_K_EPSILON && c->model.kinetic_theory == KT_PEIRANO_LECKNER &&
        !c->ctl.newton_only && rs_now_s() < a.t_end && (st = twin_attempt(s, c, &a, res)) == RISER_ENOMEM) {
        static const char oom[] = "out of memory: cannot allocate the solver of the k-l twin";
        snprintf(res->message, sizeof res->message, "%s", oom);
        snprintf(res->reason, sizeof res->reason, "%s", oom);
        return st;
    }
    if (st) {
        char tmp[1024];
        snprintf(tmp, sizeof tmp, "%s%.900s", rs_now_s() >= a.t_end ? "time limit reached; " : "",
                 a.why[0] ? a.why : s->fail);
        snprintf(s->fail, sizeof s->fail, "%s", tmp);
    }
    s->c = *c;
    char seq_tag[48] = "";
    if (a.seq && !st && !a.hom && !a.cont[0])
        snprintf(seq_tag, sizeof seq_tag, "+grid-sequencing-from-%d-cells", a.seq_n);
    char strategy[sizeof a.cont + 160]; /* (res->strategy keeps its first 127 characters) */
    snprintf(strategy, sizeof strategy, "%s%s%s%s%s%s%s%s", "newton", a.damp ? "+damping" : "",
             a.ptc ? "+pseudo-transient" : "", a.hom ? "+homotopy" : "", a.cont[0] ? "+continuation-in-" : "", a.cont,
             a.twin ? "+from-the-k-l-twin" : "", seq_tag);
    snprintf(res->strategy, sizeof res->strategy, "%.*s", (int)sizeof res->strategy - 1, strategy);
    res->wall_time_s = rs_now_s() - a.t0;
    if (st) {
        failed_result(s, c, &a, res);
        return st;
    }
    st = converged_result(s, c, res);
    res->wall_time_s = rs_now_s() - a.t0;
    return st;
}

/* inventory mode's first G_s: the case's if given, else the solids carried
 * at the terminal slip at the mean solids fraction held (at most 5000) */
static double inventory_first_gs(const riser_case *c)
{
    if (c->op.Gs > 0.0)
        return fmin(5000.0, c->op.Gs);
    double vt = 0.0;
    if (ktc_terminal_velocity((ktc_drag_model)c->model.drag, c->phys.rho_g, c->phys.mu, c->phys.d, c->phys.rho_s,
                              c->phys.g, &vt))
        vt = 0.0;
    return fmin(5000.0, c->op.mean_eps_target * c->phys.rho_s * fmax(c->op.Vs - vt, 0.3 * c->op.Vs));
}

/* Inventory mode: the G_s at which the flux-mode solution holds the given
 * mean solids fraction, by the secant method in (ln G_s, ln mean eps), each
 * solve starting from the last solution. The first estimate is the G_s of
 * the case if given, else the solids carried at the terminal slip. */
static int solve_inventory(riser_solver *s, const riser_case *c, riser_result *res)
{
    const double t0 = rs_now_s(), target = c->op.mean_eps_target;
    riser_case f = *c;
    f.op.mode = MODE_FLUX;
    f.op.Gs = inventory_first_gs(c);
    double lg_prev = 0.0, r_prev = 0.0;
    int its = 0, jacs = 0, st = 0, k;
    const double tol = fmax(10.0 * c->ctl.tol, 1e-12);
    for (k = 0;; ++k) {
        f.ctl.time_limit = c->ctl.time_limit - (rs_now_s() - t0);
        if (f.ctl.time_limit < 0.01) {
            st = KTC_ENOCONV;
            snprintf(res->reason, sizeof res->reason,
                     "inventory mode: no G_s found within solver.timeLimit = %g s for the mean solids fraction %g "
                     "(last G_s %.6g kg/m2/s, mean solids fraction %.6g)",
                     c->ctl.time_limit, target, f.op.Gs, res->mean_eps);
            break;
        }
        st = solve_flux(s, &f, res);
        its += res->newton_iterations;
        jacs += res->jacobians;
        if (st) {
            char why[sizeof res->reason];
            snprintf(why, sizeof why, "%s", res->reason);
            snprintf(res->reason, sizeof res->reason,
                     "inventory mode: the solve at G_s = %.4g kg/m2/s (step %d toward the mean solids fraction %g) "
                     "failed: %.250s",
                     f.op.Gs, k + 1, target, why);
            break;
        }
        const double r = log(res->mean_eps / target), lg = log(f.op.Gs);
        if (fabs(res->mean_eps - target) <= tol * target)
            break;
        if (k >= 40) {
            st = KTC_ENOCONV;
            snprintf(res->reason, sizeof res->reason,
                     "inventory mode: the G_s iteration did not settle in 40 solves (G_s %.6g kg/m2/s, mean solids "
                     "fraction %.6g against %g)",
                     f.op.Gs, res->mean_eps, target);
            break;
        }
        /* the mean solids fraction grows about linearly with G_s: slope 1
         * first, then the secant's (kept in [0.2, 5]); steps at most a factor e */
        double slope = 1.0;
        if (k > 0 && lg != lg_prev) {
            slope = (r - r_prev) / (lg - lg_prev);
            if (!(slope >= 0.2))
                slope = 0.2;
            if (slope > 5.0)
                slope = 5.0;
        }
        const double step = fmax(-1.0, fmin(1.0, -r / slope));
        lg_prev = lg, r_prev = r;
        f.op.Gs = exp(lg + step);
        if (f.op.Gs > 5000.0) {
            st = KTC_ENOCONV;
            snprintf(res->reason, sizeof res->reason,
                     "inventory mode: the mean solids fraction %g needs G_s above 5000 kg/m2/s (the range of "
                     "operating.Gs) at V_s = %g m/s",
                     target, c->op.Vs);
            break;
        }
    }
    if (st) {
        res->converged = 0;
        /* the message keeps what the last flux solve tried */
        char tried[sizeof res->message];
        snprintf(tried, sizeof tried, "%s", res->message);
        snprintf(res->message, sizeof res->message, "%.390s; %.800s", res->reason, tried);
    }
    res->inventory_iterations = k + 1;
    res->newton_iterations = its;
    res->jacobians = jacs;
    res->Gs = f.op.Gs;
    res->wall_time_s = rs_now_s() - t0;
    return st;
}

int riser_solve(riser_solver *s, const riser_case *c, riser_result *res)
{
    if (c->op.mode == MODE_INVENTORY && !c->model.radial_momentum) {
        /* a uniform solids fraction is held directly (one solve); G_s is the
         * solution's, the case's G_s only the guess's (estimated if not given) */
        riser_case f = *c;
        f.op.Gs = inventory_first_gs(c);
        const int st = solve_flux(s, &f, res);
        res->Gs = s->prof.Gs;
        res->inventory_iterations = 1;
        return st;
    }
    if (c->op.mode == MODE_INVENTORY)
        return solve_inventory(s, c, res);
    const int st = solve_flux(s, c, res);
    res->Gs = c->op.Gs;
    return st;
}

int riser_arclength(riser_solver *s, const riser_case *c, int key, double p_end, int max_points,
                    void (*cb)(const riser_branch_point *, void *), void *ctx, char *msg, size_t msglen)
{
    riser_result res;
    snprintf(msg, msglen, "end of the range reached");
    s->arc.key = 0;
    int st = riser_solve(s, c, &res);
    if (st) {
        snprintf(msg, msglen, "start point did not converge: %s", res.message);
        return st == RISER_ENOMEM ? -RISER_ENOMEM : -1;
    }
    const double p0 = key == 1 ? c->op.Gs : c->op.Vs;
    const riser_branch_point bp = {p0, res.dpdz, res.mean_eps, 0.0, res.newton_iterations, 0};
    memcpy(s->work.barc_xa, s->x, (size_t)s->nt * sizeof(double));
    /* second point by a natural-parameter step of 2 % */
    riser_case c1 = *c;
    const double dir = p_end > p0 ? 1.0 : -1.0;
    if (key == 1)
        c1.op.Gs = p0 * (1.0 + 0.02 * dir);
    else
        c1.op.Vs = p0 * (1.0 + 0.02 * dir);
    if ((st = riser_solve(s, &c1, &res))) {
        snprintf(msg, msglen, "second point did not converge: %s", res.message);
        return st == RISER_ENOMEM ? -RISER_ENOMEM : -1;
    }
    memcpy(s->work.barc_xb, s->x, (size_t)s->nt * sizeof(double));
    return rs_branch_arclength(s, c, key, p0, dir, p_end, max_points, bp, cb, ctx, msg, msglen);
}

void riser_reset(riser_solver *s) { rs_guess_reset(s); }

const riser_profiles *riser_get_profiles(const riser_solver *s, int *ncells)
{
    if (ncells)
        *ncells = s->N;
    return &s->prof;
}
