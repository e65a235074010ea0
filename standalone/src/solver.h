/* Internal interface of the riser solver (the files of standalone/src listed
 * below, each layer calling only those under it): the solver state and the
 * functions the files share. Not installed; the solver's interface is
 * riser.h (and the library's, ktc/riser1d.h, above it). From the top:
 *   riser.c        create, free, riser_solve (the strategy between Newton,
 *                  continuation and homotopy), riser_arclength's start
 *   strategy.c     homotopy and continuation from the anchor case
 *   arclength.c    pseudo-arclength continuation (along a path, in G_s or V_s)
 *   problem.c      the riser problem for Newton (newton.h) and rs_newton
 *   diagnostics.c  profiles, budgets and regime diagnostics of a solution
 *   guess.c        the built-in initial guess
 *   jacobian.c     the finite-difference Jacobian, its factorisation and solve
 *   path.c         the case along a continuation path
 *   augment.c      the homotopy and arclength augmentations of the problem
 *   residual.c     the residual in stages (cell state, cell closures, faces,
 *                  sources, wall, assembly)
 *   model.c        closures-c's parameter structs from the case
 *   grid.c         the case's radial grid
 *   band.c         band LU
 * and, under all of them, newton.c (generic: knows no riser), alloc.c,
 * clock.h, result.h, riser_case.h. validity.c checks a result (riser.c). */
#ifndef RISER_SOLVER_H
#define RISER_SOLVER_H

#include "clock.h"
#include "result.h"
#include "riser_case.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "ktc/ktc.h"

/* unknowns per cell: U, V, q = logit(eps/eps_max), z = ln k with the k-l
 * or k-epsilon gas model, and ln epsilon with k-epsilon; band widths: cells
 * i-1..i+1 */
#define NV (s->nv)
#define LB (s->lb)
#define UB (s->ub)
/* per-cell arrays written by the stages of one evaluation */
#define NSTAGE_CELL 26

typedef struct riser_solver riser_solver;

struct riser_solver {
    riser_case c;
    int N, n, nt; /* cells, band unknowns (NV N), total (n + NG) */
    int nv, lb, ub; /* unknowns per cell (3, 4 with k, 5 with k and epsilon), band widths (2 nv - 1) */
    /* the grid of the case (grid.c) */
    struct {
        double *rf, *rc, *vol, *af, Vtot, delta_w;
    } mesh;
    /* Newton's iterate and trial (problem.c): state, residual, row scales,
     * the global rows' cell contributions, step; the merit weights and the
     * pseudo-time mass matrix */
    double *x, *xt, *F, *Ft, *absF, *w, *contrib, *contribt, *dx;
    double *newton_w, *newton_m;
    double *eps_guess;
    /* the cell and face arrays of the last evaluation (residual.c): they hold
     * the stages of x at the case c when valid; cell lists the per-cell ones
     * (the local Jacobian saves and restores them) */
    struct {
        double *eps, *T, *g0, *beta, *mus, *Kt, *gam, *S, *mutc, *mutf, *prod, *nus, *kap, *t12x, *t2c;
        double *nut_s, *nuc_s, *cond, *ur, *mutf_raw, *pc;
        double *gcoll;             /* the collisional coefficient of (7) from the cell stage */
        double *kk, *Pk, *Dk, *Sk; /* k-l or k-epsilon model: k, its production, dissipation, particle sink */
        double *ee;                /* k-epsilon: epsilon */
        double *mutk;              /* k-epsilon, model.kFaceDiffusivity harmonic: the cell's own mu_t */
        double Pk_w, Dk_w, eps_w;  /* k-epsilon wall functions: the wall cell's k production, dissipation, epsilon */
        double Uw, cs_w, qgen_w, qdiss_w, tauw_g, tauw_s; /* the wall stage */
        int valid;
        double *x;
        riser_case c;
        double **cell[NSTAGE_CELL];
    } stage;
    /* the Jacobian and its factorisation (jacobian.c, band.c): the band block
     * AB, the borders Bm, Cm, Dm and the Schur complement Sm with their
     * pivots, the finite-difference steps h, the local Jacobian's masks and
     * its copy of the stages; factor_ok: the factorisation can serve chord
     * steps (solver.jacobianReuse: a Newton-mode one, or with a pseudo-time
     * step of 0.1 s or more, from a solve that converged or is running);
     * central: the cell unknowns' columns by central differences (rs_newton
     * asks for them after a refused Newton step), Fm and cm the residual and
     * constraint contributions of the backward states */
    struct {
        gsl_matrix *AB, *Bm, *Cm, *Dm, *Sm;
        gsl_vector_uint *piv;
        gsl_permutation *perm;
        double *h, *save, *Fm, *cm;
        unsigned char *mask;
        int factor_ok, central;
    } jac;
    int have_state;
    /* the built-in guess of riser_reset is in x, for the case fresh_case */
    int fresh, need_guess;
    riser_case fresh_case;
    /* predictor for the next solve (riser_set_predictor): the earlier
     * solutions x[k] and their weights w[k], k < m (0: none) */
    struct {
        double *x[RISER_PRED_MAX], w[RISER_PRED_MAX];
        int m;
    } pred;
    double u_ref;
    /* the augmentations of the problem (augment.c), which the strategies set
     * and the residual applies after its own rows: the homotopy, whose
     * energy rows are theta F_energy + (1 - theta) wT (ln T - ln Tref) */
    struct {
        double theta, *wT, *lnTref;
    } hom;
    /* and the pseudo-arclength continuation: parameter x[n+3] = p / p_ref
     * (key 1: G_s, 2: V_s; key 3: along the continuation path, whose case is
     * blend(a, b, x[n+3]), with the gas source's constant geometric in lam
     * when geo_src, the fade-out of the source at the target); row n+3 is
     * sum_k w_k t_k (x_k - x0_k) - ds, or x[n+3] - 1 when inactive (key 0) */
    struct {
        int key, geo_src;
        double p_ref, ds, *t, *x0, *w;
        riser_case a, b;
    } arc;
    /* the continuation toward a target without the gas source fades the
     * source along the path from the anchor case (the second attempt) instead
     * of at the target's parameters */
    int fade_on_path;
    /* the built-in guess's energy balance with eq. (10)'s source in place of
     * Cao & Ahmadi's (the second cold start of an Ahmadi case, riser.c) */
    int guess_paper_source;
    /* the continuation starts from the target with eq. (10)'s source in
     * place of Simonin's (the last cold attempt; path.source_blend) */
    int source_path;
    /* diagnosis of the last failed continuation (strategy.c): kind (DIAG_*),
     * text, and with DIAG_PACKING where the solids packed */
    struct {
        int kind;
        char text[600];
        double r_over_R;
    } diagnosis;
    riser_profiles prof;
    char fail[1024];
    /* work vectors of the strategies, one per use (none is in use by two
     * functions at once), allocated with the solver: a solve allocates
     * nothing but the coarse grid's solver */
    struct {
        double *solve_x0;                   /* riser.c: the start of the solve */
        double *hom_xs;                     /* strategy.c: rs_homotopy */
        double *fade_xs, *fade_xp, *fade_xl; /* strategy.c: fade_source */
        double *cont_xs, *cont_xp;          /* strategy.c: rs_continuation */
        double *parc_xa, *parc_xb;          /* arclength.c: rs_path_arclength */
        double *barc_xa, *barc_xb, *barc_xs; /* arclength.c: riser_arclength */
        double *diag_tmp;                   /* diagnostics.c: medians (N) */
    } work;
};

enum { DIAG_NONE = 0, DIAG_FOLD = 1, DIAG_NO_T = 2, DIAG_PACKING = 3 };
/* a solids fraction of at least this fraction of eps_max counts as packing
 * (the model's edge: g0 diverges at eps_max) in the failure diagnoses */
#define PACKED_FRACTION 0.99

/* grid.c: the grid for R; the solver's case set to c (a point of a
 * continuation path), with its grid when R changes */
void rs_set_grid(riser_solver *s, double R);
void rs_set_case(riser_solver *s, const riser_case *c);

/* model.c: closures-c's parameters from the case */
void rs_kl_params(const riser_case *c, ktc_kl_params *kp);
void rs_radial_params(const riser_case *c, ktc_radial_params *rp);
void rs_energy_options(const riser_case *c, ktc_energy_options *o);
void rs_particle(const riser_case *c, ktc_particle *p);
void rs_source_params(const riser_case *c, ktc_gas_source_params *gsp);
/* a transported gas k (k-l or k-epsilon) */
int rs_transported_k(const riser_case *c);
/* Simonin's covariance k12 enters (A3), (A7): with a transported k (from an
 * algebraic eddy viscosity it would reach beyond the Jacobian's band), the
 * gas in the stresses and the Peirano-Leckner theory (the others' stresses
 * replace (A3), (A7)) */
int rs_cov_in_stresses(const riser_case *c);

/* residual.c */
int rs_cell_gas_source(const riser_solver *s, const ktc_gas_source_params *gsp, int i, double mut, double slip2,
    double T, double beta, double t12x, double *S);
int rs_cell_source_eq10(const riser_solver *s, const ktc_gas_source_params *gsp, int i, double mut, double slip2,
                        double T, double *S);
int rs_blend_source(const riser_solver *s, const ktc_gas_source_params *gsp, int i, double mut, double slip2, double T,
                    double *S);
int rs_simonin_covariance(const riser_solver *s, int i, double mut, double slip2, double T, double t12x,
    double *k_out, double *k12, double *t12t);
int rs_evaluate(riser_solver *s, const double *x, double *F, double *absF, double *contrib);
/* whether the stage arrays are those of state x at the current case (the last evaluation's) */
int rs_stages_of(const riser_solver *s, const double *x);
int rs_evaluate_masked(riser_solver *s, const double *x, double *F, double *absF, double *contrib,
    const unsigned char *states, const unsigned char *cells, const unsigned char *faces);

/* augment.c: the augmented problem. The operating point of state x (G_s,
 * V_s: the case's, or the arclength parameter's); whether the continuation
 * parameter x[n+3] is an unknown (arclength); the arclength row's cell
 * contributions (added to contrib); the parameter's row and the homotopy's
 * energy rows (F and, if not NULL, absF, before their scaling) */
void rs_augment_operating_point(const riser_solver *s, const double *x, double *Gs, double *Vs);
int rs_augment_parameter_active(const riser_solver *s);
void rs_augment_contrib(const riser_solver *s, const double *x, double *contrib);
void rs_augment_rows(const riser_solver *s, const double *x, double *F, double *absF);

/* guess.c: the built-in initial guess into x (riser_reset), and only if x
 * does not hold it already for the current case */
void rs_guess_reset(riser_solver *s);
void rs_reset_if_needed(riser_solver *s);

/* band.c: LU with partial pivoting of a band matrix in GSL's (LAPACK's)
 * band layout, and its solve; KTC_ESINGULAR on a zero or non-finite pivot */
int rs_band_lu(int n, int kl, int ku, double *ab, size_t ld, unsigned *piv);
void rs_band_solve(int n, int kl, int ku, const double *ab, size_t ld, const unsigned *piv, double *b);

/* jacobian.c */
int rs_bordered_solve(riser_solver *s, const double *F, double *dx);
/* the finite-difference Jacobian at x (full: solver.jacobian full, else
 * local; forward differences, or with s->jac.central central differences in
 * the cell unknowns), unfactorised; rs_jacobian shifts it by ptc_shift w
 * (pseudo-time) and factorises it */
int rs_jacobian_assemble(riser_solver *s, const double *x, const double *F, const double *contrib, int full);
int rs_jacobian(riser_solver *s, const double *x, const double *F, const double *contrib,
    double ptc_shift, const double *w, int full);

/* problem.c: Newton's method (newton.h) on the solver's state, with the
 * controls given (never read from the case) */
typedef struct rs_controls {
    double tol;         /* scaled residual to reach */
    int max_iter;       /* Newton iterations at most */
    int newton_only;    /* 1: no pseudo-transient phase */
    int jac_reuse;      /* 1: chord steps while the residual contracts (solver.jacobianReuse) */
    int verbose;        /* 1: a trace on stderr */
    int jac_full;       /* 1: the full finite-difference Jacobian (solver.jacobian full) */
    double t_end;       /* wall-clock deadline (rs_now_s) */
    double time_limit;  /* the limit it stands for, s (for the message) */
    double dt_start;    /* 0: Newton first; > 0: the first pseudo-time step, s */
    double dt_floor;    /* stop below this pseudo-time step, s (0: no floor) */
} rs_controls;
/* the controls a case asks for (solver.*), with the deadline t_end */
rs_controls rs_controls_of(const riser_case *c, double t_end);
/* 0 when converged (the state in s->x), else a status with s->fail saying
 * why; res's counters accumulate */
int rs_newton(riser_solver *s, const rs_controls *ctl, riser_result *res, int *used_damping, int *used_ptc);

/* diagnostics.c */
void rs_finish(riser_solver *s, riser_result *res);

/* strategy.c */
int rs_continuation(riser_solver *s, const riser_case *target, riser_result *res, double t_end,
    double t_diag, int *damp, int *ptc, char *what, size_t whatlen, double *lam_reached);
int rs_homotopy(riser_solver *s, riser_result *res, double t_end, int *damp, int *ptc,
    double *theta_reached);

/* path.c: the case at lam of the path from a to b (rs_blend: b itself at lam
 * >= 1; rs_blend_raw: lam may leave [0, 1] a little in an arclength step,
 * the bounded parameters clamped; geo_src: the gas source's constant
 * geometric in lam); rs_path_case sets the solver's case to the arclength
 * path's at lam (rs_set_case) */
void rs_blend_raw(const riser_case *a, const riser_case *b, double lam, int geo_src, riser_case *out);
void rs_blend(const riser_case *a, const riser_case *b, double lam, riser_case *out);
void rs_path_case(riser_solver *s, double lam);
/* rs_evaluate at x, on the arclength path (arc_key 3) at its x[n + 3]
 * first: the evaluation of Newton's problem and of the Jacobian's whole
 * residuals (a masked evaluation keeps the path's lam, and its case) */
int rs_evaluate_path(riser_solver *s, const double *x, double *F, double *absF, double *contrib);

/* arclength.c */
/* final: the controls of the solve at lam = 1 (the path's points: Newton
 * alone, to at most max(final tol, 1e-7), 25 iterations) */
int rs_path_arclength(riser_solver *s, const riser_case *anchor, const riser_case *target, const rs_controls *final,
                      const double *xa_in, double la, const double *xb_in, double lb, double t_end,
                      riser_result *res, int *damp, int *ptc, double *lam_fold, int *nfolds, double *lam_max);
int rs_branch_arclength(riser_solver *s, const riser_case *c, int key, double p0, double dir, double p_end,
                        int max_points, riser_branch_point bp, void (*cb)(const riser_branch_point *, void *),
                        void *ctx, char *msg, size_t msglen);

static inline double rs_clampd(double x, double lo, double hi) { return x < lo ? lo : x > hi ? hi : x; }

/* tolerance of the intermediate points of a continuation path (the target
 * itself is solved to solver.tolerance) */
static inline double rs_path_tol(const riser_case *c) { return c->ctl.tol > 1e-7 ? c->ctl.tol : 1e-7; }

#endif
