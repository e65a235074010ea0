/**
 * @file turbulence.h
 * @brief Gas-phase turbulence closures: the seed paper's modulation psi (13),
 *        a mixing-length eddy viscosity (Nikuradse length, van Driest damping)
 *        and a log-law wall function.
 *
 * psi (13):          psi(eps) = (1 - eps^(1/3))^2,  mu_t* = psi mu_t.
 * Nikuradse (pipe or channel of radius/half-width R, y = distance from the wall):
 *                    l = R [0.14 - 0.08 (1 - y/R)^2 - 0.06 (1 - y/R)^4]
 * van Driest:        f = 1 - exp(-y+/A+),  A+ = 26,  l_damped = f l.
 * Eddy viscosity:    mu_t = rho_g l^2 |dV/dy|.
 * Log law:           V/u_tau = (1/kappa) ln(y+) + B,  y+ = y u_tau / nu, kappa = 0.41, B = 5.2,
 *                    and V/u_tau = y+ below the intersection y+_lam (about 11.1).
 * Units: lengths m, rho kg/m3, mu Pa s, nu m2/s, velocities m/s.
 */
#ifndef KTC_TURBULENCE_H
#define KTC_TURBULENCE_H

#include <stddef.h>
#include "ktc/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/** psi(eps) of eq. (13) and dpsi/deps (either may be NULL). Domain 0 <= eps <= 1;
 *  dpsi/deps -> -inf as eps -> 0: at eps = 0 it is returned as 0 only if psi is
 *  requested alone; asking for the derivative at eps = 0 returns KTC_ESINGULAR. */
int ktc_psi(double eps, double *psi, double *dpsi);
int ktc_psi_array(size_t n, const double *eps, double *psi, size_t *ibad);

/** Nikuradse mixing length. Domain: R > 0, 0 <= y <= R. */
int ktc_mixing_length_nikuradse(double y, double R, double *l);

/** van Driest damping factor f in [0, 1). Domain: yplus >= 0, A_plus > 0. */
int ktc_van_driest(double yplus, double A_plus, double *f);

/** mu_t = rho l^2 |dVdy| (Pa s). Domain: rho > 0, l >= 0, dVdy finite. */
int ktc_mixing_length_viscosity(double rho, double l, double dVdy, double *mu_t);

/** Log-law constants. */
typedef struct ktc_loglaw_params {
    double kappa; /**< von Karman constant, (0, 1); 0.41 */
    double B;     /**< log-law intercept; 5.2 */
} ktc_loglaw_params;

void ktc_loglaw_params_default(ktc_loglaw_params *p);

/** Intersection y+ of the linear and log profiles for these constants. */
int ktc_loglaw_yplus_lam(const ktc_loglaw_params *p, double *yplus_lam);

/**
 * Friction velocity from the velocity V at distance y from the wall (wall
 * function), m/s: the root of V/u_tau = ln(y u_tau/nu)/kappa + B by Brent's
 * method (bracket [u_lin, 2^k u_lin], u_lin the linear-law value, stopped at a
 * bracket width of 1e-14 relative; the same iterates as GSL's Brent fsolver,
 * without its global error handler), the linear law u_tau = sqrt(V nu / y)
 * below y+_lam. Also returns y+ and du_tau/dV (dimensionless, for
 * Newton Jacobians); any output may be NULL. Domain: V >= 0, y > 0, nu > 0.
 * Errors: KTC_ENAN, KTC_EPARAM, KTC_EDENS on bad arguments; KTC_ENOCONV if
 * the root is not bracketed or not found in 200 steps (not expected).
 */
int ktc_loglaw_utau(const ktc_loglaw_params *p, double V, double y, double nu, double *utau,
                    double *yplus, double *dutau_dV);

/* ---- Added by foam-wrapper ------------------------------------------------ */

/**
 * Mixing-length gas eddy viscosity reduced by psi (13), per cell:
 *   l    = Nikuradse length at wall distance y (y clipped to [0, R]),
 *   mu_t = psi(eps_s) rho l^2 |S|      (Pa s),
 * |S| the strain-rate magnitude (1/s; |dV/dy| in a pipe). eps_s may be NULL
 * (psi = 1, single-phase). l_out and psi_out may be NULL.
 * Domain: R > 0, y >= 0, rho > 0, |S| finite, 0 <= eps_s <= 1.
 */
int ktc_mixing_length_psi_array(size_t n, const double *y, double R, const double *rho,
                                const double *strain, const double *eps_s, double *mu_t,
                                double *l_out, double *psi_out, size_t *ibad);

/**
 * Reichardt's (1951) eddy-viscosity distribution for fully developed pipe or
 * channel flow, a zero-equation alternative to the mixing length that stays
 * finite on the axis (the mixing length's mu_t = rho l^2 |dV/dy| vanishes
 * there because dV/dy does):
 *   mu_t = rho kappa u_tau R (1/6) (1 - xi^2)(1 + 2 xi^2),  xi = 1 - y/R
 * (near the wall mu_t -> rho kappa u_tau y, the log-law value).
 * Domain: rho > 0, 0 < kappa < 1, u_tau >= 0, R > 0, 0 <= y <= R.
 */
int ktc_eddy_viscosity_reichardt(double rho, double kappa, double u_tau, double R, double y,
                                 double *mu_t);

#ifdef __cplusplus
}
#endif
#endif /* KTC_TURBULENCE_H */
