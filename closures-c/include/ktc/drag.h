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

#ifdef __cplusplus
extern "C" {
#endif

/**
 * Wen & Yu drag. beta or beta_over_eps may be NULL.
 * Domain: 0 <= eps < 1, rho_g > 0, mu > 0, d > 0, ur >= 0.
 */
int ktc_drag_wenyu(double eps, double rho_g, double mu, double d, double ur, double *beta,
                   double *beta_over_eps);
int ktc_drag_wenyu_array(size_t n, const double *eps, double rho_g, double mu, double d,
                         const double *ur, double *beta, double *beta_over_eps, size_t *ibad);

/**
 * Relative speed |u_r| = sqrt(dU^2 + f 8T/pi), f = 1 if fluctuations else 0.
 * Domain: dU finite, T >= 0.
 */
int ktc_slip_speed(double dU, double T, int fluctuations, double *ur);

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
 */
int ktc_foam_drag_K(const ktc_foam_drag_params *p, double alpha_d, double alpha_c, double magUr,
                    double d, double rho_c, double nu_c, double *K);
int ktc_foam_drag_K_array(const ktc_foam_drag_params *p, size_t n, const double *alpha_d,
                          const double *alpha_c, const double *magUr, double d,
                          const double *rho_c, const double *nu_c, double *K, size_t *ibad);

/** "SchillerNaumann", "WenYu", "Ergun", "GidaspowErgunWenYu", "GidaspowSchillerNaumann". */
const char *ktc_foam_drag_model_name(ktc_foam_drag_model m);
int ktc_foam_drag_model_from_name(const char *name, ktc_foam_drag_model *m);

#ifdef __cplusplus
}
#endif
#endif /* KTC_DRAG_H */
