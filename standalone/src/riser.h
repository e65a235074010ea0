/* Fully developed gas-solid riser flow: discretisation and Newton solver. */
#ifndef RISER_RISER_H
#define RISER_RISER_H

#include <stddef.h>
#include "riser_case.h"

#define RISER_NG 4 /* global unknowns: dP/dz, ln P0, u_tau, continuation parameter */

typedef struct riser_profiles {
    /* per cell */
    double *r, *eps, *U, *V, *T, *Ps, *nu_s, *kappa, *mu_t, *beta, *Gr;
    double *prod, *src, *diss_coll, *diss_drag, *t12x, *t2c;
    /* regime diagnostics */
    double *t_eddy, *stokes, *re_p, *coll_ratio, *cond;
    /* k-l gas model (zero otherwise): k, its production, dissipation, particle sink */
    double *k, *k_prod, *k_diss, *k_sink;
} riser_profiles;

typedef struct riser_result {
    int converged;
    char message[1200];    /* why it stopped */
    char strategy[128];    /* newton | damped newton | pseudo-transient | continuation in e */
    int newton_iterations;
    int jacobians;
    double wall_time_s;
    double max_scaled_residual;
    double flux_error_solids, flux_error_gas; /* relative */
    double dpdz;            /* -dP/dz, Pa/m (pressure drop per length) */
    double P0;              /* particle pressure level, Pa */
    double u_tau;
    double mean_eps;
    double wall_shear_gas, wall_shear_solids; /* Pa */
    /* granular energy balance integrated over the cross-section, W per m of
     * riser length (pipe: the per-radian integral x 2 pi; channel: both
     * halves, per m of depth); energy_wall_flux > 0 into the suspension */
    double energy_production, energy_source, energy_diss_coll, energy_diss_drag,
        energy_wall_flux;
    /* |in - out| / (in + out), in = production + source + wall flux in, out =
     * dissipation + wall flux out (dimensionless) */
    double energy_imbalance;
    /* the relative imbalance the residual tolerance allows: tol sum_i |F_T,i|
     * / (in + out), sum over the energy equations' absolute terms (a converged
     * state has |sum_i F_T,i| <= tol sum_i |F_T,i|) */
    double energy_imbalance_bound;
    /* regime: medians and maxima over the cells, and the first-order size of
     * each term a reduced model drops (solids-mass weighted) */
    double t2c_over_t12x_median, t2c_over_t12x_max, stokes_median, stokes_max, re_p_max,
        coll_ratio_median, share_gas_in_stresses, share_collisional_viscosity, share_conduction,
        share_gas_source;
    /* k-l model: integrated k budget (W per m of pipe, as the energy terms):
     * production, dissipation, particle sink, diffusive flux into the region
     * where k is transported, and the relative imbalance with its bound */
    double k_production, k_dissipation, k_particle_sink, k_wall_flux, k_imbalance, k_imbalance_bound;
    double first_cell_yplus; /* y+ of the first cell centre, u_tau delta / nu */
} riser_result;

typedef struct riser_solver riser_solver;

/* Allocate for a case; NULL on bad grid. The built-in guess is computed by
 * the first riser_solve (inside its wall time) or by riser_reset. GSL's error handler must be off
 * (gsl_set_error_handler_off(), done once by ktc_riser_init()): the solver
 * handles GSL failures through return codes and never toggles the handler. */
riser_solver *riser_create(const riser_case *c);
void riser_free(riser_solver *s);

/* Solve from the current state (initial guess on first call, else the last
 * solution, for continuation). Returns 0 if converged. */
int riser_solve(riser_solver *s, const riser_case *c, riser_result *res);

/* Profiles of the current state (valid after riser_solve). */
const riser_profiles *riser_get_profiles(const riser_solver *s, int *ncells);

/* The current solution's state vector (length *n), NULL before a converged solve. */
const double *riser_state(const riser_solver *s, int *n);

/* The predictor of the next solve along a one-key sweep: x + sum_k w[k] (x -
 * x_prev[k]), k < m <= RISER_PRED_MAX, x the current solution and x_prev[k] the
 * earlier ones (nearest first), w the weights of Lagrange's extrapolation in
 * the swept parameter (|w[k]| <= 8, else the predictor is ignored: equal steps
 * give 1 for the secant, 3 and -1 for the parabola, 6, -4 and 1 for the
 * cubic). The next solve starts Newton from the prediction, and from the
 * current solution itself if that fails. */
#define RISER_PRED_MAX 3
void riser_set_predictor(riser_solver *s, const double *const *x_prev, const double *w, int m);

/* Reset to the built-in initial guess. */
void riser_reset(riser_solver *s);

/* One point of a pseudo-arclength branch. */
typedef struct riser_branch_point {
    double p;          /* the parameter (G_s in kg/m2/s or V_s in m/s) */
    double dpdz;       /* -dP/dz, Pa/m */
    double mean_eps;
    double dp_ds;      /* tangent component along the parameter */
    int newton_iterations;
    int turning;       /* 1 if dp/ds changed sign since the previous point: a fold */
} riser_branch_point;

/* Pseudo-arclength continuation of the solution branch in G_s (key 1) or V_s
 * (key 2) from the case's value toward p_end, up to max_points points; folds
 * (turning points of the branch) are flagged. Calls cb for every point; returns
 * the number of points, or -1 if the start point does not converge. msg says why
 * it stopped. */
int riser_arclength(riser_solver *s, const riser_case *c, int key, double p_end, int max_points,
                    void (*cb)(const riser_branch_point *, void *), void *ctx, char *msg, size_t msglen);

/* Test aid: the number of entries in which the local Jacobian (solver.jacobian
 * local) differs from the full one at the current state (0: the same matrix),
 * -1 on a closure error. */
long riser_compare_jacobians(riser_solver *s);

/* Check of the assembled Jacobian J at the current state (test aid): for a
 * random direction v (seed), the finite difference (F(x + t v) - F(x)) / t,
 * t = 1e-6, against J v, each row scaled by its absolute residual terms;
 * returns max_k |fd_k - (J v)_k| / max_k |(J v)_k| (scaled), INFINITY if an
 * evaluation fails. */
double riser_check_jacobian(riser_solver *s, unsigned seed);

#endif
