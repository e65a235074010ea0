/* Newton's method (standalone/src/newton.h) on small problems of its own,
 * with nothing of the riser: F = (x0^2 - 2, x0 x1 - 1), root (sqrt 2,
 * 1/sqrt 2), analytic Jacobian. Checks quadratic convergence, chord steps,
 * the pseudo-transient phase at a singular Jacobian, the refusal without it,
 * a refused step that switches to the problem's more accurate Jacobian,
 * the iteration and time limits, a failing evaluation, and that the counters
 * accumulate. Prints PASS/FAIL lines; exit status 1 on any failure. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "clock.h"
#include "newton.h"

static int fails;

static void check(int ok, const char *name, const char *detail)
{
    printf("%s standalone/newton/%s%s%s\n", ok ? "PASS" : "FAIL", name, ok ? "" : ": ", ok ? "" : detail);
    fails |= !ok;
}

/* the problem's state: its Jacobian's factorisation (2 x 2, kept as the
 * matrix itself), evaluations counted, and a failure to inject */
typedef struct {
    double J[2][2];
    int have_factor, evals, fail_eval_at;
    int coarse, refines; /* coarse: a wrong Jacobian (dF0/dx0 of the wrong sign) until refined */
} toy;

static int t_eval(void *ctx, const double *x, double *F, double *absF, int slot)
{
    (void)slot;
    toy *t = ctx;
    if (++t->evals == t->fail_eval_at)
        return 7;
    F[0] = x[0] * x[0] - 2.0;
    F[1] = x[0] * x[1] - 1.0;
    absF[0] = x[0] * x[0] + 2.0;
    absF[1] = fabs(x[0] * x[1]) + 1.0;
    return 0;
}

static int t_jacobian(void *ctx, const double *x, const double *F, double shift, const double *M)
{
    (void)F;
    toy *t = ctx;
    t->J[0][0] = (t->coarse ? -2.0 : 2.0) * x[0] - shift * M[0];
    t->J[0][1] = 0.0;
    t->J[1][0] = x[1];
    t->J[1][1] = x[0] - shift * M[1];
    t->have_factor = 1;
    return 0;
}

/* dx = J^-1 F (the sign convention of the riser problem: x_new = x - dx
 * would be Newton; the solver steps x + lam dx, so dx = -J^-1 F) */
static int t_solve(void *ctx, const double *F, double *dx)
{
    const toy *t = ctx;
    const double det = t->J[0][0] * t->J[1][1] - t->J[0][1] * t->J[1][0];
    if (det == 0.0)
        return 5;
    dx[0] = -(t->J[1][1] * F[0] - t->J[0][1] * F[1]) / det;
    dx[1] = -(-t->J[1][0] * F[0] + t->J[0][0] * F[1]) / det;
    return 0;
}

static void t_mass(void *ctx, double *M)
{
    (void)ctx;
    M[0] = M[1] = 1.0;
}

static double t_bound(void *ctx, const double *x, const double *dx)
{
    (void)ctx;
    (void)x;
    double lam = 1.0;
    for (int k = 0; k < 2; ++k)
        if (fabs(dx[k]) * lam > 10.0)
            lam = 10.0 / fabs(dx[k]);
    return lam;
}

static double t_change(void *ctx, const double *x, const double *dx, double lam)
{
    (void)ctx;
    (void)x;
    return fmax(fabs(lam * dx[0]), fabs(lam * dx[1])) / 0.2;
}

static void t_accept(void *ctx, int trial)
{
    (void)ctx;
    (void)trial;
}

static int t_refine(void *ctx)
{
    toy *t = ctx;
    if (!t->coarse)
        return 0;
    t->coarse = 0;
    t->refines++;
    return 1;
}

static int t_factor_ok(void *ctx) { return ((toy *)ctx)->have_factor; }

static void t_forget(void *ctx) { ((toy *)ctx)->have_factor = 0; }

static int run(toy *t, const double x0[2], nl_controls ctl, double x[2], nl_stats *st)
{
    const nl_problem p = {.n = 2,
                          .ctx = t,
                          .eval = t_eval,
                          .jacobian = t_jacobian,
                          .solve = t_solve,
                          .mass = t_mass,
                          .step_bound = t_bound,
                          .change = t_change,
                          .accept = t_accept,
                          .refine = t->coarse ? t_refine : NULL,
                          .factor_ok = t_factor_ok,
                          .factor_forget = t_forget};
    double xt[2], F[2], Ft[2], absF[2], w[2], dx[2], M[2];
    x[0] = x0[0];
    x[1] = x0[1];
    nl_work wk = {x, xt, F, Ft, absF, w, dx, M};
    return nl_solve(&p, &ctl, &wk, st, 11);
}

static nl_controls controls(void)
{
    return (nl_controls){.tol = 1e-13, .max_iter = 50, .t_end = rs_now_s() + 10.0, .time_limit = 10.0};
}

int main(void)
{
    char d[1200];
    const double root[2] = {sqrt(2.0), 1.0 / sqrt(2.0)};
    double x[2];
    {
        toy t = {0};
        nl_stats st = {0};
        const int rc = run(&t, (double[]){1.0, 1.0}, controls(), x, &st);
        const double err = fmax(fabs(x[0] - root[0]), fabs(x[1] - root[1]));
        snprintf(d, sizeof d, "status %d, error %.2e, %d iterations, %d Jacobians", rc, err, st.iterations,
                 st.jacobians);
        check(rc == 0 && err < 1e-12 && st.iterations <= 7 && st.jacobians == st.iterations && !st.used_ptc,
              "quadratic-from-1-1", d);
    }
    {
        /* chord steps: fewer Jacobians than iterations, the same root */
        toy t = {0};
        nl_stats st = {0};
        nl_controls c = controls();
        c.jac_reuse = 1;
        const int rc = run(&t, (double[]){1.2, 0.8}, c, x, &st);
        const double err = fmax(fabs(x[0] - root[0]), fabs(x[1] - root[1]));
        snprintf(d, sizeof d, "status %d, error %.2e, %d iterations, %d Jacobians", rc, err, st.iterations,
                 st.jacobians);
        check(rc == 0 && err < 1e-12 && st.jacobians < st.iterations, "chord-steps", d);
    }
    {
        /* x0 = 0: the Jacobian is singular; Newton alone refuses, the
         * pseudo-transient phase (J - M/dt is regular) goes on to the root */
        toy t = {0};
        nl_stats st = {0};
        nl_controls c = controls();
        c.newton_only = 1;
        int rc = run(&t, (double[]){0.0, 1.0}, c, x, &st);
        snprintf(d, sizeof d, "status %d, message '%s'", rc, st.fail);
        check(rc == 5 && !strcmp(st.fail, "singular Jacobian at iteration 0") && !t.have_factor,
              "singular-refused-without-pseudo-time", d);
        toy t2 = {0};
        nl_stats st2 = {0};
        rc = run(&t2, (double[]){0.0, 1.0}, controls(), x, &st2);
        /* pseudo-time follows x' = F from x0 = 0 (F_0 = -2): to the root (-sqrt 2, -1/sqrt 2) */
        const double err = fmax(fabs(x[0] + root[0]), fabs(x[1] + root[1]));
        snprintf(d, sizeof d, "status %d, error %.2e, used_ptc %d, %d iterations", rc, err, st2.used_ptc,
                 st2.iterations);
        check(rc == 0 && err < 1e-12 && st2.used_ptc, "singular-through-pseudo-time", d);
    }
    {
        toy t = {0};
        nl_stats st = {0};
        nl_controls c = controls();
        c.max_iter = 2;
        const int rc = run(&t, (double[]){5.0, 5.0}, c, x, &st);
        snprintf(d, sizeof d, "status %d, message '%s'", rc, st.fail);
        check(rc == 11 && strstr(st.fail, "no convergence in 2 iterations") != NULL, "iteration-limit", d);
    }
    {
        toy t = {0};
        nl_stats st = {.iterations = 3}; /* counters accumulate over calls */
        nl_controls c = controls();
        c.t_end = rs_now_s() - 1.0;
        const int rc = run(&t, (double[]){5.0, 5.0}, c, x, &st);
        snprintf(d, sizeof d, "status %d, message '%s'", rc, st.fail);
        check(rc == 11 && strstr(st.fail, "time limit 10 s reached after 3 Newton iterations") != NULL,
              "time-limit", d);
    }
    {
        /* a Jacobian whose Newton direction is no descent direction: the
         * refused step asks the problem for a better one (refine), and
         * Newton converges with it, without the pseudo-transient phase */
        toy t = {.coarse = 1};
        nl_stats st = {0};
        const int rc = run(&t, (double[]){1.2, 0.8}, controls(), x, &st);
        const double err = fmax(fabs(x[0] - root[0]), fabs(x[1] - root[1]));
        snprintf(d, sizeof d, "status %d, error %.2e, %d refines, used_ptc %d, %d iterations", rc, err, t.refines,
                 st.used_ptc, st.iterations);
        check(rc == 0 && err < 1e-12 && t.refines == 1 && !st.used_ptc && st.iterations <= 8,
              "refused-step-refines-the-jacobian", d);
    }
    {
        toy t = {.fail_eval_at = 1};
        nl_stats st = {0};
        const int rc = run(&t, (double[]){1.0, 1.0}, controls(), x, &st);
        snprintf(d, sizeof d, "status %d, message '%s'", rc, st.fail);
        check(rc == 7 && !strcmp(st.fail, "closure error at the initial state: status 7"), "failing-evaluation", d);
    }
    return fails;
}
