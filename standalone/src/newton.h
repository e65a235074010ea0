/* Newton's method for F(x) = 0, generic over the problem (after the pattern
 * of Cantera's MultiNewton, which solves any OneDim): the problem gives the
 * residual with its row scales, a factorised Jacobian (shifted by the
 * pseudo-time mass matrix), the solve with it, the step bounds and the size
 * of a step; the controls travel as an argument. Globalisation: step bounds,
 * Armijo backtracking on the scaled residual, chord steps with a contraction
 * monitor, and pseudo-transient continuation (implicit Euler in pseudo-time,
 * step grown by switched evolution relaxation) when backtracking fails. */
#ifndef RISER_NEWTON_H
#define RISER_NEWTON_H

#include <stddef.h>

/* the problem: every callback returns 0 or a nonzero status where it returns int */
typedef struct nl_problem {
    int n;     /* unknowns */
    void *ctx; /* the problem's state, passed to every callback */
    /* the text of a status (for the failure message; NULL: its number) */
    const char *(*strerror)(int status);
    /* F(x) and absF, each row's sum of term magnitudes (its scale), into
     * slot 0 (the iterate) or 1 (a trial point) of the problem's own data */
    int (*eval)(void *ctx, const double *x, double *F, double *absF, int slot);
    /* the Jacobian at x (F its residual, slot 0), minus shift M (M the mass
     * matrix of mass(); shift 1/dt, 0 in Newton mode), factorised */
    int (*jacobian)(void *ctx, const double *x, const double *F, double shift, const double *M);
    /* dx = J^-1 F with the last factorisation */
    int (*solve)(void *ctx, const double *F, double *dx);
    /* the pseudo-time mass matrix (diagonal, n) at the last slot-0 evaluation */
    void (*mass)(void *ctx, double *M);
    /* the largest fraction lam <= 1 of dx allowed from x */
    double (*step_bound)(void *ctx, const double *x, const double *dx);
    /* the relative size of the step lam dx from x (1: the change the
     * pseudo-time step control aims at) */
    double (*change)(void *ctx, const double *x, const double *dx, double lam);
    /* the trial point was accepted (trial 1: its slot-1 data become slot 0's)
     * or, trial 0, the iterate evaluated afresh */
    void (*accept)(void *ctx, int trial);
    /* optional (NULL: none): after a Newton step that no backtracking made a
     * descent step, switch the problem's Jacobian to a more accurate one;
     * returns 1 if it did (the step is then tried again with it before the
     * pseudo-transient phase), 0 if there is none left */
    int (*refine)(void *ctx);
    /* whether the problem's factorisation can serve chord steps; forget: it can no longer */
    int (*factor_ok)(void *ctx);
    void (*factor_forget)(void *ctx);
    /* optional (NULL: silent): a line per iteration (scaled residual r,
     * pseudo-time step dt), per step (its bound lam), and the state at a failure */
    void (*trace_iter)(void *ctx, int it, const double *x, const double *F, const double *absF, double r, double dt);
    void (*trace_step)(void *ctx, const double *x, const double *dx, double lam);
    void (*trace_fail)(void *ctx, const double *x);
} nl_problem;

typedef struct nl_controls {
    double tol;        /* converged when max_k |F_k| / absF_k < tol */
    int max_iter;      /* iterations at most */
    int newton_only;   /* 1: no pseudo-transient phase (fail instead) */
    int jac_reuse;     /* 1: chord steps while the residual contracts */
    int verbose;       /* 1: the problem's trace callbacks */
    double t_end;      /* wall-clock deadline (rs_now_s) */
    double time_limit; /* the limit it stands for, s (for the message) */
    double dt_start;   /* 0: start in Newton mode; > 0: the first pseudo-time step, s */
    double dt_floor;   /* stop when the pseudo-time step falls below it, s (0: no floor) */
} nl_controls;

/* vectors of length n the solve works in (x: the start, then the result) */
typedef struct nl_work {
    double *x, *xt, *F, *Ft, *absF, *w, *dx, *M;
} nl_work;

/* counters, accumulated over the calls that share them */
typedef struct nl_stats {
    int iterations, jacobians;
    double max_scaled_residual; /* of the last iterate */
    int used_damping, used_ptc;
    char fail[1024]; /* why it stopped, when it failed */
} nl_stats;

/* Solve from w->x. Returns 0 when converged (x in w->x), else a status: the
 * problem's, or the non-zero `noconv` for no convergence (with the reason in
 * st->fail). */
int nl_solve(const nl_problem *p, const nl_controls *ctl, nl_work *w, nl_stats *st, int noconv);

#endif
