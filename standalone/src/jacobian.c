/* The finite-difference Jacobian (local or full, solver.jacobian), its
 * factorisation (GSL banded LU, the global unknowns bordered through a Schur
 * complement) and the solve, and the tests of it. */
#include "solver.h"

#include <float.h>

static int bordered_factor(riser_solver *s);

/* Finite-difference steps of every unknown at x: sqrt(machine epsilon) times
 * the unknown's size plus its scale (velocities V_s, dP/dz 10 Pa/m, u_tau its
 * reference, the logarithmic unknowns 1), the step that balances truncation
 * against rounding for a forward difference (a smaller one costs Newton
 * iterations on dilute cases: docs/solver-choices.md). */
static void fd_steps(riser_solver *s, const double *x)
{
    const int n = s->n, nt = s->nt;
    const double rel = sqrt(DBL_EPSILON);
    for (int j = 0; j < nt; ++j)
        s->jac.h[j] = rel * (fabs(x[j]) + (j < n ? (j % NV >= 2 ? 1.0 : s->c.op.Vs) : 1.0));
    s->jac.h[n] = rel * (fabs(x[n]) + 10.0);
    s->jac.h[n + 2] = rel * (fabs(x[n + 2]) + s->u_ref);
}

/* column j (a cell unknown) of the band block and of C from the perturbed
 * residual Ft against F (the base state's, or the backward state's for a
 * central difference), dx the difference of the two states in unknown j;
 * rows are those of cells i-1 .. i+1 (the stencil) */
static void set_cell_column(riser_solver *s, int j, const double *F, const double *contrib, double dx)
{
    const int n = s->n, cell = j / NV;
    const int r0 = cell > 0 ? NV * (cell - 1) : 0, r1 = cell + 2 <= s->N ? NV * (cell + 2) - 1 : n - 1;
    for (int i = r0; i <= r1; ++i)
        gsl_matrix_set(s->jac.AB, (size_t)j, (size_t)(UB + LB + i - j), (s->Ft[i] - F[i]) / dx);
    for (int g = 0; g < RISER_NG; ++g)
        gsl_matrix_set(s->jac.Cm, (size_t)g, (size_t)j,
                       (s->contribt[RISER_NG * cell + g] - contrib[RISER_NG * cell + g]) / dx);
}

/* The central differences of s->jac.central: the residual is quadratic in
 * the differences of neighbouring cells' velocities (the shear production
 * mu_s |dU/dr|^2 of eq. (5), the k production, the mixing-length stress
 * l^2 |dV/dr| dV/dr), so a forward difference of a cell's own velocity
 * carries the error h mu_s vol / dr^2 against an entry of order
 * mu_s vol d2U/dr2: relative to the entry it grows as the square of the
 * cell count at a fixed step h (sqrt(machine epsilon) x the velocity's
 * size), until the Newton direction is no descent direction
 * (docs/solver-choices.md). A central difference is exact for a quadratic.
 * central_minus evaluates the backward states of a colour (the unknowns
 * `cols` stepped back by h) into jac.Fm, jac.cm and returns whether it could
 * (a closure error: the colour is differenced forward, as without central);
 * eval is the colour's evaluation (local: masked; full: whole). */
typedef int (*colour_eval)(riser_solver *s, const void *arg);
static int central_minus(riser_solver *s, const double *x, int first, int stride, int last, colour_eval eval,
                         const void *arg)
{
    for (int j = first; j < last; j += stride)
        s->xt[j] = x[j] - s->jac.h[j];
    const int st = eval(s, arg);
    for (int j = first; j < last; j += stride)
        s->xt[j] = x[j];
    if (st)
        return 0;
    memcpy(s->jac.Fm, s->Ft, (size_t)s->nt * sizeof(double));
    memcpy(s->jac.cm, s->contribt, (size_t)s->N * RISER_NG * sizeof(double));
    return 1;
}

/* column n + g (a global unknown) of B and D */
static void set_global_column(riser_solver *s, int g, const double *F)
{
    const int n = s->n, j = n + g;
    for (int i = 0; i < n; ++i)
        gsl_matrix_set(s->jac.Bm, (size_t)i, (size_t)g, (s->Ft[i] - F[i]) / s->jac.h[j]);
    for (int k = 0; k < RISER_NG; ++k)
        gsl_matrix_set(s->jac.Dm, (size_t)k, (size_t)g, (s->Ft[n + k] - F[n + k]) / s->jac.h[j]);
}

/* The global columns whose residual dependence is linear and explicit, set
 * analytically at the stages of x: dP/dz enters the U and V rows only, as
 * -eps vol and -(1 - eps) vol (the body-force terms of assemble_cell); the
 * continuation parameter without arclength only its own row, x - 1. Returns
 * whether global g is set so (the others are differenced). */
static int global_is_analytic(const riser_solver *s, int g)
{
    return g == 0 || (g == 3 && !rs_augment_parameter_active(s));
}

static void global_column_analytic(riser_solver *s, int g)
{
    const int n = s->n;
    if (g == 0) {
        /* (B holds Z = A^-1 B of the last factorisation: every entry is set) */
        for (int i = 0; i < n; ++i)
            gsl_matrix_set(s->jac.Bm, (size_t)i, 0, 0.0);
        for (int i = 0; i < s->N; ++i) {
            gsl_matrix_set(s->jac.Bm, (size_t)(NV * i), 0, -s->stage.eps[i] * s->mesh.vol[i]);
            gsl_matrix_set(s->jac.Bm, (size_t)(NV * i + 1), 0, -(1.0 - s->stage.eps[i]) * s->mesh.vol[i]);
        }
        for (int k = 0; k < RISER_NG; ++k)
            gsl_matrix_set(s->jac.Dm, (size_t)k, 0, 0.0);
    } else if (g == 3 && !rs_augment_parameter_active(s)) {
        for (int i = 0; i < n; ++i)
            gsl_matrix_set(s->jac.Bm, (size_t)i, 3, 0.0);
        for (int k = 0; k < RISER_NG; ++k)
            gsl_matrix_set(s->jac.Dm, (size_t)k, 3, k == 3 ? 1.0 : 0.0);
    }
}

/* a whole evaluation at s->xt (the full Jacobian's colours) */
static int eval_whole(riser_solver *s, const void *arg)
{
    (void)arg;
    return rs_evaluate_path(s, s->xt, s->Ft, NULL, s->contribt);
}

/* The reference Jacobian (solver.jacobian full): a whole residual evaluation
 * per colour of the band (columns LB + UB + 1 apart) and per global. */
static int jacobian_full(riser_solver *s, const double *x, const double *F, const double *contrib)
{
    const int n = s->n;
    const int ncol = LB + UB + 1;
    for (int color = 0; color < ncol; ++color) {
        const int central = s->jac.central && central_minus(s, x, color, ncol, n, eval_whole, NULL);
        for (int j = color; j < n; j += ncol)
            s->xt[j] = x[j] + s->jac.h[j];
        int st = rs_evaluate_path(s, s->xt, s->Ft, NULL /* no row scales */, s->contribt);
        if (st) {
            /* try the other side */
            for (int j = color; j < n; j += ncol)
                s->xt[j] = x[j] - s->jac.h[j], s->jac.h[j] = -s->jac.h[j];
            st = rs_evaluate_path(s, s->xt, s->Ft, NULL, s->contribt);
            if (st)
                return st;
        }
        for (int j = color; j < n; j += ncol) {
            if (central && s->jac.h[j] > 0)
                set_cell_column(s, j, s->jac.Fm, s->jac.cm, 2.0 * s->jac.h[j]);
            else
                set_cell_column(s, j, F, contrib, s->jac.h[j]);
            s->xt[j] = x[j];
            if (s->jac.h[j] < 0)
                s->jac.h[j] = -s->jac.h[j];
        }
    }
    for (int g = 0; g < RISER_NG; ++g) {
        const int j = n + g;
        if (global_is_analytic(s, g))
            continue;
        s->xt[j] = x[j] + s->jac.h[j];
        int st = rs_evaluate_path(s, s->xt, s->Ft, NULL, s->contribt);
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
        double *a = *s->stage.cell[k], *b = s->jac.save + (size_t)k * N;
        memcpy(save ? b : a, save ? a : b, N * sizeof(double));
    }
    double *fb = s->jac.save + (size_t)NSTAGE_CELL * N;
    memcpy(save ? fb : s->stage.mutf, save ? s->stage.mutf : fb, (N + 1) * sizeof(double));
    memcpy(save ? fb + N + 1 : s->stage.mutf_raw, save ? s->stage.mutf_raw : fb + N + 1, (N + 1) * sizeof(double));
    double *w = fb + 2 * (N + 1);
    double *sc[] = {&s->stage.Uw,     &s->stage.cs_w, &s->stage.qgen_w, &s->stage.qdiss_w, &s->stage.tauw_g,
                    &s->stage.tauw_s, &s->stage.Pk_w, &s->stage.Dk_w,   &s->stage.eps_w};
    for (int k = 0; k < 9; ++k) {
        if (save)
            w[k] = *sc[k];
        else
            *sc[k] = w[k];
    }
}

/* a masked evaluation at s->xt (the local Jacobian's colours) */
typedef struct local_colour {
    const unsigned char *state, *cells, *faces;
} local_colour;
static int eval_masked(riser_solver *s, const void *arg)
{
    const local_colour *lc = arg;
    return rs_evaluate_masked(s, s->xt, s->Ft, NULL, s->contribt, lc->state, lc->cells, lc->faces);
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
    unsigned char *cells = s->jac.mask, *faces = s->jac.mask + N, *none = s->jac.mask + 2 * N + 1,
                  *all = s->jac.mask + 3 * N + 2; /* length N + 1 each */
    memset(none, 0, (size_t)N + 1);
    memset(all, 1, (size_t)N + 1);
    for (int g = 0; g < RISER_NG; ++g)
        if (global_is_analytic(s, g))
            global_column_analytic(s, g);
    stages_copy(s, 1);
    for (int v = 0; v < NV; ++v) {
        /* V, k, epsilon move the eddy viscosity; with Cao & Ahmadi's reduced
         * C_mu every unknown does (through t12_x and eps) */
        const int moves_faces =
            v == 1 || v >= 3 || (v == 2 && s->c.model.psi) || s->c.model.kinetic_theory == KT_AHMADI;
        const unsigned char *sm = v == 2 ? cells : none; /* q moves eps */
        for (int r = 0; r < 3; ++r) {
            memset(cells, 0, (size_t)N);
            memset(faces, 0, (size_t)N + 1);
            for (int i = r; i < N; i += 3) {
                cells[i] = 1;
                if (moves_faces)
                    faces[i] = faces[i + 1] = 1;
            }
            const local_colour lc = {sm, cells, faces};
            const int central = s->jac.central && central_minus(s, x, NV * r + v, 3 * NV, n, eval_masked, &lc);
            if (s->jac.central)
                stages_copy(s, 0); /* the base state's stages again */
            for (int i = r; i < N; i += 3)
                s->xt[NV * i + v] = x[NV * i + v] + s->jac.h[NV * i + v];
            int st = rs_evaluate_masked(s, s->xt, s->Ft, NULL, s->contribt, sm, cells, faces);
            if (st) {
                stages_copy(s, 0);
                for (int i = r; i < N; i += 3) {
                    const int j = NV * i + v;
                    s->xt[j] = x[j] - s->jac.h[j], s->jac.h[j] = -s->jac.h[j];
                }
                st = rs_evaluate_masked(s, s->xt, s->Ft, NULL, s->contribt, sm, cells, faces);
                if (st)
                    return st;
            }
            for (int i = r; i < N; i += 3) {
                const int j = NV * i + v;
                if (central && s->jac.h[j] > 0)
                    set_cell_column(s, j, s->jac.Fm, s->jac.cm, 2.0 * s->jac.h[j]);
                else
                    set_cell_column(s, j, F, contrib, s->jac.h[j]);
                s->xt[j] = x[j];
                if (s->jac.h[j] < 0)
                    s->jac.h[j] = -s->jac.h[j];
            }
            stages_copy(s, 0);
        }
    }
    for (int g = 0; g < RISER_NG; ++g) {
        const int j = n + g;
        if (global_is_analytic(s, g))
            continue;
        /* the case itself moves; or with a uniform solids fraction, every eps */
        const int whole = (g == 3 && rs_augment_parameter_active(s)) || (g == 1 && !s->c.model.radial_momentum);
        /* (ln P0 moves T, so t12_x, and with Cao & Ahmadi's C_mu the faces too) */
        const unsigned char *cm = g == 1 ? all : none,
                            *fm = g == 2 || (g == 1 && s->c.model.kinetic_theory == KT_AHMADI) ? all : none;
        s->xt[j] = x[j] + s->jac.h[j];
        int st = whole ? rs_evaluate_path(s, s->xt, s->Ft, NULL, s->contribt)
                       : rs_evaluate_masked(s, s->xt, s->Ft, NULL, s->contribt, none, cm, fm);
        s->xt[j] = x[j];
        if (st)
            return st;
        set_global_column(s, g, F);
        stages_copy(s, 0);
    }
    /* the stages are x's again (the case as well: a masked evaluation sets
     * the same path case as x's) */
    memcpy(s->stage.x, x, (size_t)s->nt * sizeof(double));
    s->stage.c = s->c;
    s->stage.valid = 1;
    return KTC_OK;
}

/* Jacobian by finite differences (local or full, solver.jacobian); returns 0 or a status. */
int rs_jacobian_assemble(riser_solver *s, const double *x, const double *F, const double *contrib, int full)
{
    const int nt = s->nt;
    s->jac.factor_ok = 0;
    gsl_matrix_set_zero(s->jac.AB);
    memcpy(s->xt, x, (size_t)nt * sizeof(double));
    fd_steps(s, x);
    int st;
    /* the stage arrays must be those of x (the local differences start from
     * them, the analytic columns read them) */
    if (!rs_stages_of(s, x))
        if ((st = rs_evaluate_path(s, x, s->Ft, NULL, s->contribt)))
            return st;
    if (full) {
        /* the analytic columns first: the differences below leave the stages of perturbed states */
        for (int g = 0; g < RISER_NG; ++g)
            if (global_is_analytic(s, g))
                global_column_analytic(s, g);
        st = jacobian_full(s, x, F, contrib);
    } else {
        st = jacobian_local(s, x, F, contrib);
    }
    return st;
}

/* The Jacobian (rs_jacobian_assemble), shifted by the pseudo-time term and
 * factorised; returns 0 or a status. */
int rs_jacobian(riser_solver *s, const double *x, const double *F, const double *contrib, double ptc_shift,
                const double *w, int full)
{
    const int n = s->n;
    int st = rs_jacobian_assemble(s, x, F, contrib, full);
    if (st)
        return st;
    if (ptc_shift > 0) {
        /* pseudo-transient continuation: J - M/dt, M the physical mass matrix */
        for (int i = 0; i < n; ++i)
            *gsl_matrix_ptr(s->jac.AB, (size_t)i, UB + LB) -= ptc_shift * w[i];
    }
    /* GSL's error handler is off process-wide (ktc_riser_init): toggling it
     * here would race with other threads */
    int gst = rs_band_lu(n, LB, UB, s->jac.AB->data, s->jac.AB->tda, s->jac.piv->data);
    if (gst || (gst = bordered_factor(s)))
        return KTC_ESINGULAR;
    /* a Newton-mode factorisation, or one of a pseudo-time step of 0.1 s or
     * more (the end of a pseudo-transient solve: rs_newton returns to Newton
     * from such a step, and its chord steps finish the solve with it), can
     * serve the chord steps of the next solve (the contraction monitor
     * refuses them if it no longer contracts) */
    s->jac.factor_ok = ptc_shift <= 10.0;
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
        gsl_vector_view cv = gsl_matrix_column(s->jac.Bm, (size_t)g);
        int nonzero = 0;
        for (int i = 0; i < n && !nonzero; ++i)
            nonzero = gsl_vector_get(&cv.vector, (size_t)i) != 0.0;
        if (nonzero) {
            /* the column of B (stride tda) through a contiguous copy */
            double *col = s->Ft; /* scratch of length nt */
            for (int i = 0; i < n; ++i)
                col[i] = gsl_vector_get(&cv.vector, (size_t)i);
            rs_band_solve(n, LB, UB, s->jac.AB->data, s->jac.AB->tda, s->jac.piv->data, col);
            for (int i = 0; i < n; ++i)
                gsl_vector_set(&cv.vector, (size_t)i, col[i]);
        }
    }
    const double *Bz = s->jac.Bm->data, *Cz = s->jac.Cm->data;
    const size_t bt = s->jac.Bm->tda, ct = s->jac.Cm->tda;
    double S[RISER_NG][RISER_NG];
    for (int k = 0; k < RISER_NG; ++k) {
        for (int g = 0; g < RISER_NG; ++g)
            S[k][g] = gsl_matrix_get(s->jac.Dm, (size_t)k, (size_t)g);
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
            gsl_matrix_set(s->jac.Sm, (size_t)k, (size_t)g, S[k][g]);
    int sign;
    st |= gsl_linalg_LU_decomp(s->jac.Sm, s->jac.perm, &sign);
    return st ? KTC_ESINGULAR : KTC_OK;
}

/* Solve J dx = -F with the factorised band block and bordered part
 * (bordered_factor): y = A^-1 (-F_band), the globals from S dx_g = -F_g - C y,
 * then dx = y - Z dx_g. */
int rs_bordered_solve(riser_solver *s, const double *F, double *dx)
{
    const int n = s->n;
    int st = 0;
    for (int i = 0; i < n; ++i)
        dx[i] = -F[i];
    rs_band_solve(n, LB, UB, s->jac.AB->data, s->jac.AB->tda, s->jac.piv->data, dx);
    const double *Bz = s->jac.Bm->data, *Cz = s->jac.Cm->data;
    const size_t bt = s->jac.Bm->tda, ct = s->jac.Cm->tda;
    double rhs[RISER_NG];
    for (int k = 0; k < RISER_NG; ++k) {
        double r = -F[n + k];
        const double *ck = Cz + (size_t)k * ct;
        for (int i = 0; i < n; ++i)
            r -= ck[i] * dx[i];
        rhs[k] = r;
    }
    gsl_vector_view rv = gsl_vector_view_array(rhs, RISER_NG);
    st |= gsl_linalg_LU_svx(s->jac.Sm, s->jac.perm, &rv.vector);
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
