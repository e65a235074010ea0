/* Pseudo-arclength continuation: along the continuation path (around folds)
 * and in G_s or V_s for riser_arclength (turning points of a sweep). */
#include "solver.h"

static void arc_weights(riser_solver *s);
static double arc_norm(const riser_solver *s, const double *a, const double *b);

/* the secant tangent through the last two points xa, xb, the arclength row
 * about xb with step ds, and the predictor x = xb + ds t (the corrector is
 * Newton on the augmented problem) */
static void arc_predict(riser_solver *s, const double *xa, const double *xb, double ds)
{
    const int nt = s->nt;
    const double len = arc_norm(s, xb, xa);
    for (int k = 0; k < nt; ++k)
        s->arc.t[k] = (xb[k] - xa[k]) / len;
    memcpy(s->arc.x0, xb, (size_t)nt * sizeof(double));
    s->arc.ds = ds;
    for (int k = 0; k < nt; ++k)
        s->x[k] = xb[k] + ds * s->arc.t[k];
}

/* Pseudo-arclength continuation along the path anchor -> target in its
 * parameter lam, from two converged states xa (at la) and xb (at lb): follows
 * the branch around folds of the path. Returns 0 when lam = 1 is reached and
 * the target solved (state in s->x); otherwise nonzero, with the folds met
 * (*nfolds, the first at *lam_fold) and the largest lam reached. */
int rs_path_arclength(riser_solver *s, const riser_case *anchor, const riser_case *target, const rs_controls *final,
                      const double *xa_in, double la, const double *xb_in, double lb, double t_end,
                      riser_result *res, int *damp, int *ptc, double *lam_fold, int *nfolds, double *lam_max)
{
    const int n = s->n, nt = s->nt;
    double *xa = s->work.parc_xa, *xb = s->work.parc_xb;
    memcpy(xa, xa_in, (size_t)nt * sizeof(double));
    memcpy(xb, xb_in, (size_t)nt * sizeof(double));
    xa[n + 3] = la;
    xb[n + 3] = lb;
    s->arc.a = *anchor;
    s->arc.b = *target;
    /* the path's points: Newton alone (the arclength step is the globalisation) */
    rs_controls ctl = *final;
    ctl.newton_only = 1;
    ctl.max_iter = 25;
    ctl.tol = ctl.tol > 1e-7 ? ctl.tol : 1e-7;
    ctl.t_end = t_end;
    ctl.dt_start = ctl.dt_floor = 0.0;
    rs_controls ctl_final = *final;
    ctl_final.t_end = t_end;
    s->arc.p_ref = 1.0;
    rs_path_case(s, lb);
    arc_weights(s);
    s->arc.key = 3;
    double ds = arc_norm(s, xb, xa), prev_dl = lb - la;
    const double ds_min = 1e-3 * ds;
    *lam_fold = -1.0;
    *nfolds = 0;
    *lam_max = lb;
    int rc = 1;
    for (int npts = 0; npts < 300 && rs_now_s() < t_end; ++npts) {
        arc_predict(s, xa, xb, ds);
        const int it0 = res->newton_iterations;
        int st = rs_newton(s, &ctl, res, damp, ptc);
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
    s->arc.key = 0;
    if (rc == 0) {
        /* the target: Newton from the state interpolated to lam = 1 */
        const double w = (1.0 - xa[n + 3]) / (xb[n + 3] - xa[n + 3]);
        for (int k = 0; k < nt; ++k)
            s->x[k] = xa[k] + w * (xb[k] - xa[k]);
        s->x[n + 3] = 1.0;
        rs_set_case(s, target);
        rc = rs_newton(s, &ctl_final, res, damp, ptc) ? 2 : 0;
    }
    s->x[n + 3] = 1.0;
    return rc;
}

/* Weights of the arclength norm: velocities by V_s, dP/dz by 1000 Pa/m,
 * u_tau by its reference, the rest (q, ln P0, p/p_ref) as they are. */
static void arc_weights(riser_solver *s)
{
    for (int k = 0; k < s->nt; ++k) {
        double sc = 1.0;
        if (k < s->n && k % NV < 2)
            sc = s->c.op.Vs;
        else if (k == s->n)
            sc = 1000.0;
        else if (k == s->n + 2)
            sc = s->u_ref;
        s->arc.w[k] = 1.0 / (sc * sc);
    }
}

static double arc_norm(const riser_solver *s, const double *a, const double *b)
{
    double r = 0;
    for (int k = 0; k < s->nt; ++k)
        r += s->arc.w[k] * (a[k] - b[k]) * (a[k] - b[k]);
    return sqrt(r);
}

/* The branch from its first two points (s->work.barc_xa and barc_xb, at p0
 * and p0 (1 + 0.02 dir); bp the first's summary): riser_arclength's steps. */
int rs_branch_arclength(riser_solver *s, const riser_case *c, int key, double p0, double dir, double p_end,
                        int max_points, riser_branch_point bp, void (*cb)(const riser_branch_point *, void *),
                        void *ctx, char *msg, size_t msglen)
{
    const int n = s->n, nt = s->nt;
    double *xa = s->work.barc_xa, *xb = s->work.barc_xb, *xs = s->work.barc_xs;
    int st;
    s->arc.p_ref = p0;
    xa[n + 3] = 1.0;
    xb[n + 3] = 1.0 + 0.02 * dir;
    s->c = *c;
    arc_weights(s);
    if (cb)
        cb(&bp, ctx);
    int npts = 1;
    double ds = arc_norm(s, xb, xa), prev_dp = dir;
    const double ds_min = 1e-6 * ds;
    /* the branch's points: Newton alone (the arclength step is the globalisation) */
    rs_controls ctl = rs_controls_of(c, 0.0);
    ctl.newton_only = 1;
    ctl.max_iter = 20;
    s->c = *c;
    s->arc.key = key;
    while (npts < max_points) {
        arc_predict(s, xa, xb, ds);
        memcpy(xs, s->x, (size_t)nt * sizeof(double));
        riser_result r2;
        memset(&r2, 0, sizeof r2);
        int damp = 0, ptc = 0;
        ctl.t_end = rs_now_s() + c->ctl.time_limit;
        st = rs_newton(s, &ctl, &r2, &damp, &ptc);
        if (st) {
            ds *= 0.5;
            if (ds < ds_min) {
                snprintf(msg, msglen, "arclength step fell below %.2g at p = %.6g: %s", ds_min,
                         xb[n + 3] * s->arc.p_ref, s->fail);
                break;
            }
            continue;
        }
        const double pnew = s->x[n + 3] * s->arc.p_ref;
        const double dp_ds = (s->x[n + 3] - xb[n + 3]) / ds;
        memcpy(xa, xb, (size_t)nt * sizeof(double));
        memcpy(xb, s->x, (size_t)nt * sizeof(double));
        /* point summary */
        double me = 0;
        for (int i = 0; i < s->N; ++i)
            me += s->stage.eps[i] * s->mesh.vol[i];
        bp.p = pnew;
        bp.dpdz = -s->x[n];
        bp.mean_eps = me / s->mesh.Vtot;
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
        snprintf(msg, msglen, "sweep.points = %d points reached at p = %.6g", max_points, xb[n + 3] * s->arc.p_ref);
    s->arc.key = 0;
    s->c = *c;
    return npts;
}
