/**
 * @file turbulence.h
 * @brief Gas-phase turbulence closures: the seed paper's modulation psi (13),
 *        zero-equation eddy viscosities (mixing length with Nikuradse's length
 *        and van Driest damping, Reichardt's distribution, their floor), a
 *        log-law wall function, and the one-equation k-l model.
 *
 * psi (13):          psi(eps) = (1 - eps^(1/3))^2,  mu_t* = psi mu_t.
 * Nikuradse (pipe or channel of radius/half-width R, y = distance from the wall):
 *                    l = R [0.14 - 0.08 (1 - y/R)^2 - 0.06 (1 - y/R)^4]
 * van Driest:        f = 1 - exp(-y+/A+),  A+ = 26,  l_damped = f l.
 * Eddy viscosity:    mu_t = rho_g l^2 |dV/dy|.
 * Log law:           V/u_tau = (1/kappa) ln(y+) + B,  y+ = y u_tau / nu, kappa = 0.41, B = 5.2,
 *                    and V/u_tau = y+ below the intersection y+_lam (about 11.1).
 * Spalding (1961):   y+ = u+ + (1/E)[e^k - 1 - k - k^2/2 - k^3/6], k = kappa u+, u+ = V/u_tau
 *                    (continuous through the buffer layer; kappa = 0.41, E = 9.8).
 * Units: lengths m, rho kg/m3, mu Pa s, nu m2/s, velocities m/s.
 */
#ifndef KTC_TURBULENCE_H
#define KTC_TURBULENCE_H

#include <stddef.h>
#include "ktc/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- Zero-equation gas eddy viscosity ------------------------------------ */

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

/**
 * Mixing length with a finite core: the smooth maximum
 *   mu_t = (mu_ml + mu_R + sqrt((mu_ml - mu_R)^2 + (0.05 (mu_ml + mu_R))^2)) / 2
 * the mixing-length value mu_ml and Reichardt's distribution mu_R (both Pa s,
 * >= 0, computed by the caller with ktc_mixing_length_viscosity and
 * ktc_eddy_viscosity_reichardt). Reichardt's profile is the measured
 * single-phase eddy viscosity (about 0.07 u_tau R on the axis, kappa u_tau y,
 * the mixing-length value, in the log region), so it is the floor where the
 * mixing length collapses (flat V in the core) and leaves the wall region to
 * the mixing length. The rounding is 5 % where the two are equal (a kink
 * would stall Newton's method at the crossing; sqrt(a^2 + b^2) would put the
 * log-region viscosity 41 % high, where the two agree).
 */
int ktc_eddy_viscosity_floor(double mu_ml, double mu_R, double *mu_t);

/** The gas eddy viscosity models: the zero-equation ones that
 * ktc_gas_eddy_viscosity_array composes per cell, and the transported ones
 * (kl.h, keps.h) that a solver composes from its k (and epsilon); the array
 * forms refuse those with KTC_EARG. */
typedef enum ktc_eddy_model {
    KTC_EDDY_MIXING_LENGTH = 0,       /**< rho l^2 |S|, l Nikuradse's */
    KTC_EDDY_MIXING_LENGTH_FLOOR = 1, /**< ktc_eddy_viscosity_floor(mixing length, Reichardt) */
    KTC_EDDY_REICHARDT = 2,           /**< Reichardt's distribution, scaled by u_tau */
    KTC_EDDY_KL = 3,                  /**< one-equation k-l (ktc_kl_viscosity) */
    KTC_EDDY_K_EPSILON = 4            /**< standard k-epsilon (ktc_ke_viscosity) */
} ktc_eddy_model;

/**
 * Zero-equation gas eddy viscosity per cell (pipe or channel flow with an
 * undamped mixing length, i.e. with a wall function; the 1D solver composes
 * the same at its faces):
 *   mu_ml = rho l(y)^2 |S|                         (ktc_mixing_length_viscosity, l Nikuradse's)
 *   mu_R  = rho kappa u_tau R (1 - xi^2)(1 + 2 xi^2)/6   (ktc_eddy_viscosity_reichardt)
 *   mu_t  = psi(eps_s) * { mu_ml | ktc_eddy_viscosity_floor(mu_ml, mu_R) | mu_R }
 * with y clipped to [0, R]. u_tau (m/s, >= 0) per cell (not read for
 * KTC_EDDY_MIXING_LENGTH, may then be NULL); eps_s may be NULL (psi = 1).
 * Domain: R > 0, 0 < kappa < 1, y >= 0, rho > 0, |S| finite, 0 <= eps_s <= 1.
 */
int ktc_gas_eddy_viscosity_array(ktc_eddy_model model, size_t n, const double *y, double R,
                                 double kappa, const double *rho, const double *strain,
                                 const double *u_tau, const double *eps_s, double *mu_t,
                                 size_t *ibad);

/**
 * One point of the composition of the arrays below and above, without psi:
 * the gas eddy viscosity mu_t (Pa s) of model at wall distance y (m) in a pipe
 * or channel of radius (half-width) R (m), with van Driest's damping of the
 * mixing length when A_plus > 0 (f = 1 - exp(-y+/A+), y+ = y |u_tau| / nu;
 * A_plus <= 0: none, nu not read):
 *   mu_ml = rho (f l(y))^2 |S|,  l Nikuradse's        (KTC_EDDY_MIXING_LENGTH)
 *   mu_R  = f^2 rho kappa |u_tau| R (1 - xi^2)(1 + 2 xi^2)/6   (KTC_EDDY_REICHARDT)
 *   ktc_eddy_viscosity_floor(mu_ml, mu_R)              (KTC_EDDY_MIXING_LENGTH_FLOOR)
 * Sources: Nikuradse's mixing length and Reichardt's distribution (Schlichting,
 * Boundary-Layer Theory, ch. 19-20), van Driest (1956). The one composition of
 * the algebraic models: riser1d's faces and foam-wrapper's cells call it.
 * Domain: 0 <= y <= R, R > 0, 0 < kappa < 1, rho > 0, nu > 0 (with damping),
 * S and u_tau finite (|u_tau| taken). KTC_EMODEL for a transported model
 * (k-l, k-epsilon: their own viscosities), else the components' statuses.
 */
int ktc_gas_eddy_viscosity_point(ktc_eddy_model model, double y, double R, double kappa, double A_plus, double rho,
                                 double nu, double strain, double u_tau, double *mu_t);

/**
 * The same with van Driest's damping of the mixing length (a resolved wall, or
 * a continuous wall function such as Spalding's whose first cell may lie in
 * the buffer layer), as the 1D solver composes it at its faces:
 *   f = 1 - exp(-y+/A+),  y+ = y u_tau / nu         (ktc_van_driest)
 *   mu_ml = rho (f l)^2 |S|,  mu_R -> f^2 mu_R,  then as above.
 * nu (m2/s, > 0) and u_tau (m/s) per cell are required for every model.
 * Domain: A_plus > 0; the others as ktc_gas_eddy_viscosity_array.
 */
int ktc_gas_eddy_viscosity_vd_array(ktc_eddy_model model, size_t n, const double *y, double R,
                                    double kappa, double A_plus, const double *rho, const double *nu,
                                    const double *strain, const double *u_tau, const double *eps_s,
                                    double *mu_t, size_t *ibad);

/* ---- Wall law (log law) -------------------------------------------------- */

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

/* ---- Continuous law of the wall (Spalding 1961) --------------------------- */

/**
 * Spalding's (1961) single formula for the law of the wall, valid through the
 * viscous sublayer, the buffer layer and the log layer (D. B. Spalding, "A
 * single formula for the law of the wall", J. Appl. Mech. 28, 455-458, 1961):
 *   y+ = u+ + (1/E) [exp(k) - 1 - k - k^2/2 - k^3/6],  k = kappa u+,
 * with 1/E = exp(-kappa B). It tends to u+ = y+ as y+ -> 0 and to the log law
 * u+ = ln(E y+)/kappa for large y+. As OpenFOAM v1912's
 * nutUSpaldingWallFunction (nutUSpaldingWallFunctionFvPatchScalarField.C,
 * calcUTau) k is capped at 50 (u+ = 122 for kappa 0.41), and its defaults
 * (nutWallFunction) are kappa = 0.41, E = 9.8 (B = ln(E)/kappa = 5.57).
 */
typedef struct ktc_spalding_params {
    double kappa; /**< von Karman constant, (0, 1); 0.41 */
    double E;     /**< wall roughness parameter, > 1; 9.8 */
} ktc_spalding_params;

/** Defaults: kappa 0.41, E 9.8 (OpenFOAM v1912's nutWallFunction). */
void ktc_spalding_params_default(ktc_spalding_params *p);

/** y+ of Spalding's law at u+ (>= 0) and dy+/du+ (either output may be NULL). */
int ktc_spalding_yplus(const ktc_spalding_params *p, double uplus, double *yplus, double *dyplus_duplus);

/**
 * Friction velocity (m/s) from the velocity V (m/s, >= 0) at the distance
 * y (m, > 0) from the wall, nu (m2/s, > 0): the root of Spalding's law with
 * u+ = V/u_tau, y+ = y u_tau/nu. Solved for u+ from u+ y+(u+) = V y/nu
 * (increasing in u+, bracketed by [0, sqrt(V y/nu)]) by Newton's method
 * safeguarded by bisection, to 1e-15 relative. Also y+ and du_tau/dV
 * (dimensionless; 0 at V = 0, where it is unbounded); outputs may be NULL.
 * Errors: KTC_ENAN, KTC_EPARAM, KTC_EDENS on bad arguments; KTC_ENOCONV if
 * not converged in 200 steps (not expected).
 */
int ktc_spalding_utau(const ktc_spalding_params *p, double V, double y, double nu, double *utau,
                      double *yplus, double *dutau_dV);

/* ---- One-equation (k-l) gas turbulence ----------------------------------- */

/**
 * Constants of the one-equation k-l model (Prandtl-Kolmogorov; the near-wall
 * damping of Wolfshtein 1969, Int. J. Heat Mass Transfer 12, 301):
 *   mu_t  = rho C_mu^(1/4) l sqrt(k) f_mu,   f_mu  = 1 - exp(-Re_y / A_mu)
 *   eps_k = C_mu^(3/4) k^(3/2) / (l f_eps),  f_eps = 1 - exp(-Re_y / A_eps)
 * with l the mixing length (Nikuradse in a pipe, kappa y near the wall) and
 * Re_y = y sqrt(k) / nu. With l = kappa y these are Wolfshtein's
 * l_mu = C_l y f_mu, l_eps = C_l y f_eps, C_l = kappa C_mu^(-3/4) (A_mu = 70,
 * A_eps = 2 C_l = 5.08); in local equilibrium (production = dissipation, no
 * damping) mu_t = rho l^2 |dV/dy|, the mixing-length value.
 * The particle sink of the gas k equation is the two-fluid form of Simonin
 * (1996, VKI LS 1996-02; Balzer, Boelle & Simonin 1995, as coded in MFiX):
 *   Pi_k = beta (k12 - 2 k),  k12 = 2 k eta / (1 + eta),  eta = t_L / t12_x,
 *   so Pi_k = -2 beta k / (1 + eta),  t_L = (3/2) C_mu k / eps_k (the fluid
 * Lagrangian time, here (3/2) C_mu^(1/4) l / sqrt(k)).
 * Wall function: in the first cell k = u_tau^2 / sqrt(C_mu) (log-law region).
 */
typedef struct ktc_kl_params {
    double C_mu;    /**< 0.09, (0, 1) */
    double sigma_k; /**< turbulent Prandtl number of k, 1.0, > 0 */
    double A_mu;    /**< Wolfshtein damping constant of mu_t, 70; 0: no damping */
    double A_eps;   /**< Wolfshtein damping constant of eps_k, 5.08; 0: no damping */
} ktc_kl_params;

/** Defaults: C_mu 0.09, sigma_k 1, A_mu 70, A_eps 5.08 (Wolfshtein 1969). */
void ktc_kl_params_default(ktc_kl_params *p);

/**
 * Eddy viscosity mu_t (Pa s) of the k-l model and d mu_t / dk (either output
 * may be NULL). Inputs: rho (kg/m3, > 0), nu (m2/s, > 0), l (m, >= 0), y wall
 * distance (m, >= 0), k (m2/s2, >= 0). Statuses: KTC_EDENS, KTC_EPARAM, KTC_ENAN.
 */
int ktc_kl_viscosity(const ktc_kl_params *p, double rho, double nu, double l, double y, double k,
                     double *mu_t, double *dmu_dk);

/**
 * Dissipation of k per unit volume, D = rho eps_k (W/m3), and dD/dk. l > 0 and
 * y > 0 (the damping vanishes at the wall), k >= 0; other domains as above.
 */
int ktc_kl_dissipation(const ktc_kl_params *p, double rho, double nu, double l, double y, double k,
                       double *D, double *dD_dk);

/**
 * Particle sink of the gas k equation (W/m3, >= 0, to be subtracted):
 * 2 beta k / (1 + eta), eta = (3/2) C_mu^(1/4) l / sqrt(k) * inv_t12x (Simonin).
 * beta kg/(m3 s) >= 0, inv_t12x = 1/t12_x (1/s) >= 0, l m >= 0, k m2/s2 >= 0.
 */
int ktc_kl_particle_sink(const ktc_kl_params *p, double beta, double inv_t12x, double l, double k,
                         double *Pi);

/**
 * Fluid Lagrangian time of the k-l model, t_L = (3/2) C_mu k / eps_k =
 * (3/2) C_mu^(1/4) l / sqrt(k) (s; undamped), the eddy time the particle sink
 * and Simonin's covariance use. l m > 0, k m2/s2 > 0.
 */
int ktc_kl_lagrangian_time(const ktc_kl_params *p, double l, double k, double *t_L);

/**
 * k that an eddy viscosity mu_t implies in the k-l relation without damping,
 * k = (mu_t / (rho C_mu^(1/4) l))^2 (m2/s2): the local-equilibrium k of an
 * algebraic model (for the mixing length, k = (l dV/dy)^2 / sqrt(C_mu)).
 * rho > 0, l > 0, mu_t >= 0.
 */
int ktc_kl_k_from_viscosity(const ktc_kl_params *p, double rho, double l, double mu_t, double *k);

/** Wall-function value of k in the first cell, u_tau^2 / sqrt(C_mu) (m2/s2); u_tau >= 0. */
int ktc_kl_wall_k(const ktc_kl_params *p, double u_tau, double *k);

/**
 * The standard k-epsilon model of the gas (Launder & Spalding 1974, Comput.
 * Methods Appl. Mech. Eng. 3) with the two-way particle coupling of Simonin
 * (1996, VKI LS 1996-02; Elghobashi & Abou-Arab 1983 for the epsilon term),
 * in the form MFiX 21.3.2 solves with KT_TYPE SIMONIN and K_EPSILON
 * (docs/mfix-forms.md, section 6):
 *   mu_t = rho C_mu k^2 / epsilon,
 *   k:       div(eps_g (mu + mu_t/sigma_k) grad k) + eps_g P - eps_g rho epsilon + Pi_k = 0,
 *   epsilon: div(eps_g (mu + mu_t/sigma_eps) grad epsilon)
 *            + epsilon/k (C_eps1 eps_g P - C_eps2 eps_g rho epsilon + C_eps3 Pi_k) = 0,
 * P = mu_t |dV/dy|^2 the shear production, Pi_k = beta (k12 - 2 k) the
 * particle term (transport.h ktc_simonin_k12), and standard wall functions in
 * the first cell (centre at y_P):
 *   y+ = C_mu^(1/4) sqrt(k_P) y_P / nu,
 *   tau_w = rho C_mu^(1/4) sqrt(k_P) kappa V_P / ln(E y+),
 *   k equation of the wall cell: production rho sqrt(C_mu) k_P |V_P| /
 *     (y_P ln(E y+)) (= tau_w times the log-law shear u_tau / (kappa y_P)),
 *     dissipation rho C_mu^(3/4) k_P^(3/2) / (kappa y_P) (both replace P and
 *     rho epsilon; the particle term is dropped there, as MFiX does),
 *   epsilon_P = C_mu^(3/4) k_P^(3/2) / (kappa y_P) (fixed).
 * Constants (defaults): C_mu 0.09, sigma_k 1.0, sigma_eps 1.3, C_eps1 1.44,
 * C_eps2 1.92 (Launder & Spalding), C_eps3 1.2 (Simonin; MFiX
 * k_epsilon_prop.f:130), kappa 0.42 and E 9.81 (MFiX's log law).
 */
typedef struct ktc_ke_params {
    double C_mu, sigma_k, sigma_eps, C_eps1, C_eps2, C_eps3, kappa, E;
} ktc_ke_params;

/** The defaults above. */
void ktc_ke_params_default(ktc_ke_params *p);

/** mu_t = rho C_mu k^2 / epsilon (Pa s). rho > 0 (KTC_EDENS), k >= 0,
 * epsilon > 0 (KTC_EPARAM). */
int ktc_ke_viscosity(const ktc_ke_params *p, double rho, double k, double epsilon, double *mu_t);

/** Fluid Lagrangian time t_L = (3/2) C_mu k / epsilon (s), the eddy time of
 * Simonin's covariance (MFiX's Tau_1). k >= 0, epsilon > 0. */
int ktc_ke_lagrangian_time(const ktc_ke_params *p, double k, double epsilon, double *t_L);

/**
 * The wall functions of the first cell (centre at y_P m > 0, gas velocity
 * V_P m/s, k_P m2/s2 > 0, rho kg/m3, nu m2/s): the wall shear tau_w (Pa, with
 * the sign of V_P), the k production and dissipation of that cell (W/m3,
 * per unit gas volume: multiply by eps_g) and its fixed epsilon_P (m2/s3).
 * y+ <= 1/E (ln(E y+) <= 0, the first cell inside the viscous sublayer):
 * KTC_ERANGE, the wall function does not apply. Any output may be NULL.
 */
int ktc_ke_wall(const ktc_ke_params *p, double rho, double nu, double y_P, double V_P, double k_P,
                double *tau_w, double *P_w, double *D_w, double *eps_P, double *yplus);

#ifdef __cplusplus
}
#endif
#endif /* KTC_TURBULENCE_H */
