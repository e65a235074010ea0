/**
 * @file drag.h
 * @brief Gas-particle drag: the momentum exchange coefficient beta (kg/(m3 s)),
 *        F_drag = beta (V - U) (seed paper eq. 14), and OpenFOAM v1912's drag laws.
 *
 * Wen & Yu (1966), the usual choice for the paper's beta0 (model-notes OPEN 2):
 *   Re = eps_g rho_g |u_r| d / mu,  eps_g = 1 - eps,
 *   C_D = 24/Re (1 + 0.15 Re^0.687) for Re < 1000, 0.44 above,
 *   beta = (3/4) C_D eps eps_g rho_g |u_r| / d * eps_g^(-2.65).
 * Evaluated as beta = (3/4) (C_D Re) mu eps eps_g^(-2.65) / d^2, which is
 * finite at |u_r| = 0 (Stokes limit). beta/eps is also returned: the
 * particle relaxation rate 1/t12_x = beta/(eps rho_s) stays finite as eps -> 0,
 * which keeps (A4) consistent with the drag law.
 * The fluctuation-corrected relative speed of the paper's argument:
 *   |u_r| = sqrt((U - V)^2 + 8 T/pi)  (ktc_slip_speed with fluctuations = 1).
 *
 * OpenFOAM v1912 drag models (twoPhaseEulerFoam interfacialModels/dragModels),
 * K = max(alpha_d, residual_alpha_d) * 0.75 * CdRe * rho_c * nu_c / d^2 with
 * Re = |U_d - U_c| d / nu_c and no swarm correction:
 *  SchillerNaumann: CdRe = 24 (1 + 0.15 Re^0.687) (Re < 1000), 0.44 max(Re, residualRe)
 *  WenYu: a2 = max(1 - alpha_d, residual_alpha_c), Res = a2 Re,
 *         CdRe = CdsRes a2^(-3.65) max(alpha_c, residual_alpha_c), CdsRes as SchillerNaumann at Res
 *  Ergun: CdRe = (4/3) (150 max(1 - alpha_c, res_c)/max(alpha_c, res_c) + 1.75 Re)
 *  GidaspowErgunWenYu: WenYu where alpha_c >= 0.8, Ergun below
 *  GidaspowSchillerNaumann: CdsRe = 24 (1 + 0.15 Res^0.687)/a2 (Res < 1000), 0.44 max(Res, residualRe);
 *         CdRe = CdsRe a2^(-2.65) max(alpha_c, res_c)
 * Units: rho kg/m3, mu Pa s, nu m2/s, d m, speeds m/s, beta and K kg/(m3 s).
 */
#ifndef KTC_DRAG_H
#define KTC_DRAG_H

#include <stddef.h>
#include "ktc/status.h"
#include "ktc/particle.h"

#ifdef __cplusplus
extern "C" {
#endif

/**
 * Wen & Yu (1966) drag: beta/eps = (3/4) C_D Re mu eps_g^-2.65 / d^2 with
 * Re = eps_g rho_g |u_r| d / mu and Schiller-Naumann's C_D Re (kg/(m3 s)).
 * beta or beta_over_eps may be NULL.
 * Units: rho_g kg/m3, mu Pa s, d m, ur m/s.
 * Domain: 0 <= eps < 1 (KTC_EEPS), rho_g > 0, mu > 0 (KTC_EDENS), d > 0
 * (KTC_EDIAM), ur >= 0 (KTC_EPARAM); NaN/inf KTC_ENAN; overflow KTC_ERANGE.
 * Array form: d from pp per cell (ktc_cell_props, particle.h); the
 * other arguments shared. Results bit for bit the scalar form's at each cell;
 * errors as the scalar form at the first failing cell (*ibad); pp NULL, or
 * one of its arrays read NULL, with n > 0: KTC_EARG.
 */
int ktc_drag_wenyu(double eps, double rho_g, double mu, double d, double ur, double *beta,
                   double *beta_over_eps);
int ktc_drag_wenyu_array(size_t n, const double *eps, double rho_g, double mu,
                         const ktc_cell_props *pp, const double *ur, double *beta,
                         double *beta_over_eps, size_t *ibad);

/**
 * Relative speed |u_r| = sqrt(dU^2 + f 8T/pi), f = 1 if fluctuations else 0.
 * Domain: dU finite, T >= 0.
 */
int ktc_slip_speed(double dU, double T, int fluctuations, double *ur);

/**
 * The drag laws of the 1D solver, a named choice (riser1d's model.drag).
 * Each gives beta (kg/(m3 s)) and beta/eps (finite at eps = 0) from eps, the
 * gas density rho_g, viscosity mu, diameter d and relative speed |u_r|:
 *  - KTC_DRAG_WEN_YU: Wen & Yu (1966), ktc_drag_wenyu above.
 *  - KTC_DRAG_GIDASPOW: Gidaspow (1994, Multiphase Flow and Fluidization,
 *    eqs. 5.58-5.59; MFiX's DRAG_GIDASPOW): Wen & Yu where eps_g >= 0.8,
 *    Ergun (1952) below it:
 *      beta = 150 eps^2 mu / (eps_g d^2) + 1.75 eps rho_g |u_r| / d.
 *    The switch is discontinuous in eps (as published).
 *  - KTC_DRAG_SYAMLAL_OBRIEN: Syamlal & O'Brien (1988; Syamlal, Rogers &
 *    O'Brien 1993, MFIX documentation, eqs. 5.16-5.19, MFiX's
 *    DRAG_SYAM_OBRIEN with its default constants C1 = 0.8, D1 = 2.65):
 *      Re = rho_g d |u_r| / mu,  A = eps_g^4.14,
 *      B = 0.8 eps_g^1.28 (eps_g <= 0.85), eps_g^2.65 (eps_g > 0.85),
 *      V_r = 0.5 (A - 0.06 Re + sqrt((0.06 Re)^2 + 0.12 Re (2B - A) + A^2)),
 *      C_D = (0.63 + 4.8 sqrt(V_r / Re))^2   (Dalla Valle 1948),
 *      beta = (3/4) eps eps_g rho_g C_D |u_r| / (V_r^2 d);
 *    at Re -> 0 it is evaluated as C_D Re = (0.63 sqrt(Re) + 4.8 sqrt(V_r))^2,
 *    finite (Stokes-like) at |u_r| = 0.
 * Domain: 0 <= eps < 1, rho_g > 0, mu > 0, d > 0, |u_r| >= 0.
 */
typedef enum ktc_drag_model {
    KTC_DRAG_WEN_YU = 0,
    KTC_DRAG_GIDASPOW = 1,
    KTC_DRAG_SYAMLAL_OBRIEN = 2
} ktc_drag_model;

/** beta (may be NULL) and beta/eps (may be NULL) of the drag law m. Status
 * as ktc_drag_wenyu; KTC_EMODEL for an unknown m; KTC_ERANGE where Syamlal &
 * O'Brien's V_r is not positive.
 * Array form: d from pp per cell (ktc_cell_props, particle.h); the
 * other arguments shared. Results bit for bit the scalar form's at each cell;
 * errors as the scalar form at the first failing cell (*ibad); pp NULL, or
 * one of its arrays read NULL, with n > 0: KTC_EARG.
 */
int ktc_drag(ktc_drag_model m, double eps, double rho_g, double mu, double d, double ur, double *beta,
             double *beta_over_eps);
int ktc_drag_array(ktc_drag_model m, size_t n, const double *eps, double rho_g, double mu,
                   const ktc_cell_props *pp, const double *ur, double *beta,
                   double *beta_over_eps, size_t *ibad);
/** "wenYu", "gidaspow", "syamlalOBrien" (riser1d's model.drag words); NULL if unknown. */
const char *ktc_drag_model_name(ktc_drag_model m);

/**
 * The filtered (mesoscale) drag correction of Igci & Sundaresan (2011, Ind.
 * Eng. Chem. Res. 50, 13190) with the wall correction of Igci, Pannala,
 * Benyahia & Sundaresan (2012, Ind. Eng. Chem. Res. 51, 2094), as MFiX
 * 21.3.2 implements it (drag_gs.f SUBGRID_DRAG_IGCI, SUBGRID_DRAG_WALL): the
 * drag of a suspension whose clusters are not resolved, below the filter
 * size Delta, is F beta of the homogeneous (microscopic) drag, with
 *   F = (1 - f h G) F_w,   Delta* = Delta g / v_t^2,  v_t = g d^2 (rho_s - rho_g) / (18 mu),
 *   f = Delta*^1.6 / (Delta*^1.6 + 0.4),
 *   h = 2.7 eps^0.234                                 eps < 0.0012
 *       -0.019 / eps^0.455 + 0.963                    eps < 0.014
 *       0.868 exp(-0.38 eps) - 0.176 exp(-119.2 eps)  eps < 0.25
 *       -4.59e-5 exp(19.75 eps) + 0.852 exp(-0.268 eps)  eps < 0.455
 *       (eps - 0.59)(-1501 eps^3 + 2203 eps^2 - 1054 eps + 162)  eps <= 0.59, else 0,
 *   G = eps^0.24 (1.48 + exp(-18 eps)) (eps < 0.18), 1 otherwise,
 *   F_w = 1 / (1 + 6 exp(-0.295 y*)),  y* = y g / v_t^2, y the distance from the wall
 *         (wall = 1; 1 otherwise).
 * delta_star = Delta*, y_star = y* (dimensionless, >= 0). F in (0, 1].
 * Domain: 0 <= eps < 1 (KTC_EEPS), delta_star >= 0, y_star >= 0 (KTC_EPARAM).
 */
int ktc_filtered_drag_factor(double eps, double delta_star, double y_star, int wall, double *F);

/** The Stokes settling velocity g d^2 (rho_s - rho_g) / (18 mu) (m/s) that
 * scales the filtered drag's lengths (Igci & Sundaresan 2011). d > 0, mu > 0,
 * rho_s >= rho_g, g >= 0. */
int ktc_stokes_settling_velocity(double g, double d, double rho_s, double rho_g, double mu, double *v);

typedef enum ktc_foam_drag_model {
    KTC_FOAM_DRAG_SCHILLER_NAUMANN = 0,
    KTC_FOAM_DRAG_WEN_YU = 1,
    KTC_FOAM_DRAG_ERGUN = 2,
    KTC_FOAM_DRAG_GIDASPOW_ERGUN_WEN_YU = 3,
    KTC_FOAM_DRAG_GIDASPOW_SCHILLER_NAUMANN = 4
} ktc_foam_drag_model;

/** Residual values as in the case's phaseProperties. */
typedef struct ktc_foam_drag_params {
    ktc_foam_drag_model model;
    double residual_Re;      /**< residualRe of the drag dictionary, >= 0 */
    double residual_alpha_d; /**< residualAlpha of the dispersed phase, >= 0 */
    double residual_alpha_c; /**< residualAlpha of the continuous phase, >= 0 */
} ktc_foam_drag_params;

/** GidaspowErgunWenYu with residualRe 1e-3, residualAlpha 1e-6 for both phases. */
void ktc_foam_drag_params_default(ktc_foam_drag_params *p);

/**
 * OpenFOAM drag coefficient K (kg/(m3 s)).
 * Domain: 0 <= alpha_d <= 1, 0 <= alpha_c <= 1, magUr >= 0, d > 0, rho_c > 0, nu_c > 0.
 * Array form: d from pp per cell (ktc_cell_props, particle.h); the
 * other arguments shared. Results bit for bit the scalar form's at each cell;
 * errors as the scalar form at the first failing cell (*ibad); pp NULL, or
 * one of its arrays read NULL, with n > 0: KTC_EARG.
 */
int ktc_foam_drag_K(const ktc_foam_drag_params *p, double alpha_d, double alpha_c, double magUr,
                    double d, double rho_c, double nu_c, double *K);
int ktc_foam_drag_K_array(const ktc_foam_drag_params *p, size_t n, const double *alpha_d,
                          const double *alpha_c, const double *magUr, const ktc_cell_props *pp,
                          const double *rho_c, const double *nu_c, double *K, size_t *ibad);

/** "SchillerNaumann", "WenYu", "Ergun", "GidaspowErgunWenYu", "GidaspowSchillerNaumann". */
const char *ktc_foam_drag_model_name(ktc_foam_drag_model m);
int ktc_foam_drag_model_from_name(const char *name, ktc_foam_drag_model *m);

#ifdef __cplusplus
}
#endif
#endif /* KTC_DRAG_H */
