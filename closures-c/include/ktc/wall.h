/**
 * @file wall.h
 * @brief Johnson & Jackson (1987) particle wall conditions, as written in the
 *        model notes (OPEN point 5) and coded in MFiX and OpenFOAM.
 *
 * With v_slip the solids velocity at the wall (m/s):
 *   shear stress on the solids:  tau_w = c_s v_slip,
 *        c_s = (pi sqrt(3) / (6 eps_max)) phi rho_s eps g0 sqrt(T)        [kg/(m2 s)]
 *   energy flux from the wall into the granular medium:
 *        q_w = q_gen - q_diss,
 *        q_gen  = c_s v_slip^2                                              [W/m2]
 *        q_diss = (pi sqrt(3) / (4 eps_max)) (1 - e_w^2) rho_s eps g0 T^(3/2) [W/m2]
 * In a pipe (outward normal +r): -(eps rho_s nu_s dU/dr)_w = c_s U_w and
 * -(q_r)_w = q_gen - q_diss, i.e. (3/2) eps rho_s kappa dT/dr|_w = q_gen - q_diss.
 * Domain: 0 <= phi <= 1, 0 < e_w <= 1, 0 < eps_max < 1, 0 <= eps < eps_max,
 * g0 >= 1, rho_s > 0, T >= 0.
 */
#ifndef KTC_WALL_H
#define KTC_WALL_H

#include "ktc/status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct ktc_jj_params {
    double phi;     /**< specularity coefficient, [0, 1]; paper 0.3 */
    double e_w;     /**< particle-wall restitution, (0, 1]; paper 0.9 */
    double eps_max; /**< maximum packing, (0, 1); paper 0.645 */
} ktc_jj_params;

void ktc_jj_params_default(ktc_jj_params *p);

/** Wall coefficients; any output may be NULL. */
int ktc_jj_wall(const ktc_jj_params *p, double eps, double g0, double rho_s, double T,
                double v_slip, double *c_s, double *q_gen, double *q_diss);


/**
 * Flat, frictional wall in the small-friction (all collisions slide) limit of
 * Jenkins (1992, J. Appl. Mech. 59, 120), as written by Jenkins & Louge (1997,
 * Phys. Fluids 9, 2835, eqs. 2-3) and coded in MFiX (JENKINS option):
 *   shear stress on the solids:   tau_w = mu_w P_s               [Pa], against the slip
 *   energy flux into the medium:  q_w = q_gen - q_diss,
 *       q_gen  = (21/16) mu_w^2 (1 + e_w) P_s sqrt(3 T)         [W/m2]
 *       q_diss = (3/8) (1 - e_w) P_s sqrt(3 T)                   [W/m2]
 * with P_s the particle pressure at the wall (eq. 4) and mu_w the particle-wall
 * friction coefficient. Valid for small mu_w (the theory expands in mu_w; in
 * use mu_w <= 0.5) when the slip is large compared with mu_w sqrt(T).
 * Domain: 0 <= mu_w <= 1, 0 < e_w <= 1, P_s >= 0, T >= 0.
 */
typedef struct ktc_jl_params {
    double mu_w; /**< particle-wall friction coefficient, [0, 1] */
    double e_w;  /**< particle-wall normal restitution, (0, 1] */
} ktc_jl_params;

/** mu_w = 0.092 (glass spheres, Foerster et al. 1994, Phys. Fluids 6, 1108), e_w = 0.9. */
void ktc_jl_params_default(ktc_jl_params *p);

/** Wall shear magnitude and energy fluxes; any output may be NULL. */
int ktc_jl_wall(const ktc_jl_params *p, double Ps, double T, double *tau_w, double *q_gen,
                double *q_diss);

/**
 * Signed Jenkins-Louge wall shear on the solids, with the sliding direction
 * interpolated below the fluctuation speed (used by riser1d and by
 * foam-wrapper's ktcJenkinsLougeParticleSlip):
 *   tau = mu_w P_s u / sqrt(u^2 + u0^2),   u0 = sqrt(3 T) + u_small,
 * u the solids velocity next to the wall (m/s, signed: tau has its sign, and
 * acts against it), u_small >= 0 a regularising speed (m/s) for T = 0. While
 * |u| >> sqrt(3 T) all collisions slide and |tau| = mu_w P_s (ktc_jl_wall);
 * below that speed the shear goes to zero with the slip, differentiably.
 * Outputs tau (Pa) and dtau/du (Pa s/m); either may be NULL.
 * Domain: as ktc_jl_wall, u finite, u_small >= 0, u0 > 0.
 */
int ktc_jl_wall_shear(const ktc_jl_params *p, double Ps, double T, double u, double u_small,
                      double *tau, double *dtau_du);

#ifdef __cplusplus
}
#endif
#endif /* KTC_WALL_H */
