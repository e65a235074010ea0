/* Newton's method over an nl_problem (newton.h): step bounds, Armijo
 * backtracking, chord steps with a contraction monitor and the
 * pseudo-transient phase. */
#include "newton.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "clock.h"

static double merit(int n, const double *F, const double *w)
{
    double m = 0;
    for (int k = 0; k < n; ++k) {
        double v = F[k] / w[k];
        m += v * v;
    }
    return m;
}

static double max_scaled(int n, const double *F, const double *absF)
{
    double m = 0;
    for (int k = 0; k < n; ++k) {
        double v = fabs(F[k]) / (absF[k] + 1e-300);
        if (v > m)
            m = v;
    }
    return m;
}

/* the pseudo-time schedule: the first step, the step above which the
 * pseudo-time phase hands back to Newton, and the hand-back when a step of
 * at least NEWTON_DT leaves a scaled residual below NEWTON_R (the pseudo-time
 * steps converge linearly there; if Newton's step is then refused,
 * pseudo-time resumes at the step it left) */
static const double DT0 = 1e-4, DT_NEWTON = 1e3, NEWTON_R = 1e-4, NEWTON_DT = 0.1;

/* the pseudo-time step after an accepted step of relative size chg: aim at
 * chg = 1, at most doubled or halved; 0 (Newton) when it is large enough
 * (the trial's scaled residual, from w, only then) */
static double next_dt(int n, const nl_work *w, double dt, double chg, double *dt_back)
{
    double f = chg > 0 ? 1.0 / chg : 2.0;
    dt *= f > 2.0 ? 2.0 : f < 0.5 ? 0.5 : f;
    if (dt > DT_NEWTON)
        return 0.0;
    if (dt >= NEWTON_DT && max_scaled(n, w->Ft, w->absF) < NEWTON_R) {
        *dt_back = dt;
        return 0.0;
    }
    return dt;
}

/* The line search along dx from x (bounded fraction lam): Armijo in Newton
 * mode (12 halvings), the contraction test of a chord step (one try: the
 * merit must fall fourfold), any evaluable point in pseudo-time (4 tries,
 * the step size then set from the change). Returns whether a point was
 * accepted (w->xt, w->Ft), with *lam its fraction and *m1 its merit; *st the
 * status of the last evaluation. */
static int line_search(const nl_problem *p, nl_work *w, int chord, double *dt, double *dt_back, double *lam,
                       double m0, double *m1, int *st, nl_stats *stats)
{
    const int n = p->n;
    for (int ls = 0; ls < (*dt > 0 ? 4 : chord ? 1 : 12); ++ls) {
        for (int k = 0; k < n; ++k)
            w->xt[k] = w->x[k] + *lam * w->dx[k];
        *st = p->eval(p->ctx, w->xt, w->Ft, w->absF, 1);
        if (!*st) {
            *m1 = merit(n, w->Ft, w->w);
            if (*dt > 0 || (chord ? *m1 <= 0.25 * m0 : *m1 <= (1.0 - 1e-4 * *lam) * m0)) {
                if (*dt > 0)
                    *dt = next_dt(n, w, *dt, p->change(p->ctx, w->x, w->dx, *lam), dt_back);
                return 1;
            }
        }
        *lam *= 0.5;
        if (*dt == 0)
            stats->used_damping = 1;
    }
    return 0;
}

/* (long: one iteration's decisions read as one sequence: convergence,
 * limits, the Jacobian or a chord step, the step, its acceptance, the
 * switch between Newton and pseudo-time) */
int nl_solve(const nl_problem *p, const nl_controls *ctl, nl_work *w, nl_stats *stats, int noconv)
{
    const int n = p->n;
    int st = p->eval(p->ctx, w->x, w->F, w->absF, 0);
    if (st) {
        if (p->strerror)
            snprintf(stats->fail, sizeof stats->fail, "closure error at the initial state: %s", p->strerror(st));
        else
            snprintf(stats->fail, sizeof stats->fail, "closure error at the initial state: status %d", st);
        return st;
    }
    p->accept(p->ctx, 0);
    double dt = ctl->dt_start; /* 0: Newton; > 0: pseudo-time step, s */
    double dt_back = 0.0;
    if (dt > 0)
        stats->used_ptc = 1;
    /* the factorisation of the previous Newton solve, if it converged, is the
     * first chord step's (continuation and sweep steps start next to it) */
    int nfail = 0, rc = noconv, reuse_ok = ctl->jac_reuse && p->factor_ok(p->ctx);
    for (int it = 0; it < ctl->max_iter; ++it) {
        const double r = max_scaled(n, w->F, w->absF);
        stats->max_scaled_residual = r;
        if (ctl->verbose && p->trace_iter)
            p->trace_iter(p->ctx, it, w->x, w->F, w->absF, r, dt);
        if (r < ctl->tol) {
            rc = 0;
            break;
        }
        if (ctl->dt_floor > 0.0 && dt > 0.0 && dt < ctl->dt_floor) {
            snprintf(stats->fail, sizeof stats->fail,
                     "pseudo-time step %.3g s below the floor %.3g s after %d iterations", dt, ctl->dt_floor, it);
            break;
        }
        if (rs_now_s() > ctl->t_end) {
            snprintf(stats->fail, sizeof stats->fail,
                     "time limit %.3g s reached after %d Newton iterations (scaled residual %.2e)", ctl->time_limit,
                     stats->iterations, r);
            break;
        }
        memcpy(w->w, w->absF, (size_t)n * sizeof(double));
        const int chord = dt == 0.0 && reuse_ok;
        if (!chord) {
            p->mass(p->ctx, w->M);
            st = p->jacobian(p->ctx, w->x, w->F, dt > 0 ? 1.0 / dt : 0.0, w->M);
            stats->jacobians++;
        }
        if (!st)
            st = p->solve(p->ctx, w->F, w->dx);
        if (st && chord) {
            reuse_ok = 0;
            continue;
        }
        if (st) {
            if (dt == 0.0 && !ctl->newton_only) {
                dt = dt_back > 0.0 ? dt_back : DT0;
                dt_back = 0.0;
                stats->used_ptc = 1;
                continue;
            }
            snprintf(stats->fail, sizeof stats->fail, "singular Jacobian at iteration %d", it);
            rc = st;
            break;
        }
        double lam = p->step_bound(p->ctx, w->x, w->dx);
        if (lam < 1.0)
            stats->used_damping = 1;
        if (ctl->verbose && p->trace_step)
            p->trace_step(p->ctx, w->x, w->dx, lam);
        const double m0 = merit(n, w->F, w->w), lam0 = lam;
        double m1 = m0;
        const int accepted = line_search(p, w, chord, &dt, &dt_back, &lam, m0, &m1, &st, stats);
        stats->iterations++;
        if (ctl->verbose)
            fprintf(stderr, "        %s, step %.3g of the bounded step%s; merit ratio %.3g\n",
                    accepted ? "accepted" : "refused", accepted ? lam / lam0 : 0.0, chord ? " (chord)" : "",
                    m0 > 0 ? m1 / m0 : 0.0);
        if (chord && !accepted) {
            /* the old factorisation no longer contracts: rebuild it at x */
            reuse_ok = 0;
            if ((st = p->eval(p->ctx, w->x, w->F, w->absF, 0))) {
                rc = st;
                break;
            }
            continue;
        }
        /* a full step that reduced the residual tenfold keeps its Jacobian */
        reuse_ok = ctl->jac_reuse && accepted && dt == 0.0 && lam == lam0 && lam0 == 1.0 && m1 <= 0.01 * m0;
        if (!accepted && dt == 0.0 && p->refine && p->refine(p->ctx)) {
            /* a Newton direction that is no descent direction: an inaccurate
             * Jacobian is the first suspect (before the pseudo-transient
             * phase, which would creep with the same Jacobian) */
            if ((st = p->eval(p->ctx, w->x, w->F, w->absF, 0))) {
                rc = st;
                break;
            }
            continue;
        }
        if (!accepted) {
            if (ctl->newton_only) {
                snprintf(stats->fail, sizeof stats->fail, "damped Newton found no descent step at iteration %d", it);
                break;
            }
            if (dt == 0.0) {
                dt = dt_back > 0.0 ? dt_back : DT0;
                dt_back = 0.0;
                stats->used_ptc = 1;
            } else {
                dt *= 0.25;
            }
            if (++nfail > 40 || (dt > 0 && dt < 1e-12)) {
                snprintf(stats->fail, sizeof stats->fail,
                         "no acceptable step after backtracking and pseudo-transient continuation (%d failures)",
                         nfail);
                break;
            }
            if ((st = p->eval(p->ctx, w->x, w->F, w->absF, 0))) {
                rc = st;
                break;
            }
            continue;
        }
        memcpy(w->x, w->xt, (size_t)n * sizeof(double));
        memcpy(w->F, w->Ft, (size_t)n * sizeof(double));
        p->accept(p->ctx, 1);
        if (it == ctl->max_iter - 1)
            snprintf(stats->fail, sizeof stats->fail, "no convergence in %d iterations (scaled residual %.2e)",
                     ctl->max_iter, stats->max_scaled_residual);
    }
    if (rc && ctl->verbose && p->trace_fail)
        p->trace_fail(p->ctx, w->x);
    if (rc)
        p->factor_forget(p->ctx);
    return rc;
}
