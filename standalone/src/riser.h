/* Fully developed gas-solid riser flow: discretisation and Newton solver. */
#ifndef RISER_RISER_H
#define RISER_RISER_H

#include <stddef.h>

#include "result.h"
#include "riser_case.h"
#include "validity.h"

typedef struct riser_solver riser_solver;

/* Allocate for a case; NULL on bad grid. The built-in guess is computed by
 * the first riser_solve (inside its wall time) or by riser_reset. GSL's error handler must be off
 * (gsl_set_error_handler_off(), done once by ktc_riser_init()): the solver
 * handles GSL failures through return codes and never toggles the handler. */
riser_solver *riser_create(const riser_case *c);
void riser_free(riser_solver *s);

/* Solve from the current state (initial guess on first call, else the last
 * solution, for continuation). Returns 0 if converged, RISER_ENOMEM when the
 * coarse grid's solver (solver.gridSequencing) cannot be allocated, else the
 * failure's status (res says why). */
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
void riser_set_predictor(riser_solver *s, const double *const *x_prev, const double *w, int m);

/* Reset to the built-in initial guess. */
void riser_reset(riser_solver *s);

/* Pseudo-arclength continuation of the solution branch in G_s (key 1) or V_s
 * (key 2) from the case's value toward p_end, up to max_points points; folds
 * (turning points of the branch) are flagged. Calls cb for every point; returns
 * the number of points, -1 if the start point does not converge, or
 * -RISER_ENOMEM if a solve ran out of memory. msg says why
 * it stopped. */
int riser_arclength(riser_solver *s, const riser_case *c, int key, double p_end, int max_points,
                    void (*cb)(const riser_branch_point *, void *), void *ctx, char *msg, size_t msglen);

#endif
