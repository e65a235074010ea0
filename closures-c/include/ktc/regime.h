/**
 * @file regime.h
 * @brief Regime diagnostics: the local time scales of the seed paper's
 *        closures, the particle Stokes and Reynolds numbers, the ratio of
 *        collisional to kinetic stress, the first-order size of the terms the
 *        named reduced models drop, and the shares of the granular energy
 *        balance. Used by the 1D solver (profiles.csv, summary.json "regime",
 *        riser1d --recommend) and by foam-wrapper (writeDiagnostics).
 *
 * Time scales (all in s):
 *   t12_x  = eps rho_s / beta = rho_s / (beta/eps)     gas-particle relaxation, (A4)
 *   t2_c   = d / (24 eps g0 sqrt(T/pi))                 inter-particle collisions, (A5)
 *   t_eddy = 1 / |dV/dr|                                gas eddy turnover time of the
 *            mixing-length model (in a CFD field: 1/|grad U_g|, the magnitude of
 *            the gas velocity gradient, equal to |dV/dr| in a fully developed pipe)
 * Numbers (dimensionless):
 *   St   = t12_x / t_eddy                               particle Stokes number
 *   Re_p = (1 - eps) rho_g |u_r| d / mu                 particle Reynolds number
 *                                                       (the Wen-Yu drag's Re)
 *   nu_c / nu_t                                         collisional over kinetic
 *        viscosity, (A2) over (A3): the ratio of the collisional to the kinetic
 *        shear stress (both act on the same strain rate in (3))
 * First-order sizes of dropped terms (dimensionless, in [0, 1]):
 *   gas share of the stresses   (2/t12_x) / (2/t12_x + B/t2_c), B = (1/5)(1+e)(3-e):
 *        the gas relaxation's part of the denominator of (A3) (jenkinsRichman);
 *   collisional share           nu_c / (nu_t + nu_c) (kineticStresses).
 * Energy shares: the terms of the granular energy equation (5), each the
 * term's contribution to the right-hand side (the closures-c convention:
 * sources > 0, sinks < 0; magnitudes are also accepted, only |term| and the
 * sign of gains matter), see ::ktc_energy_terms (energy.h).
 *
 * Singular limits: a rate of 0 has an infinite time scale. The time-scale
 * functions take a cap t_max: with t_max > 0 the result is min(1/rate, t_max)
 * (never singular, for CFD fields); with t_max = 0 a zero rate returns
 * KTC_ESINGULAR (the caller chooses what to store, the 1D solver INFINITY).
 * No function divides before checking its domain: no floating-point
 * exception is raised for any input (tests/c/test_fpe.c).
 */
#ifndef KTC_REGIME_H
#define KTC_REGIME_H

#include <stddef.h>
#include "ktc/status.h"
#include "ktc/energy.h" /* ktc_energy_terms */
#include "ktc/drag.h"   /* ktc_drag_model */

#ifdef __cplusplus
extern "C" {
#endif

/**
 * Time scale of a rate: t = 1/rate (s, for a rate in 1/s), capped at t_max.
 *   t_max > 0: t = t_max where rate <= 1/t_max (including rate = 0), else 1/rate;
 *   t_max = 0: no cap; rate = 0 returns KTC_ESINGULAR (infinite time scale),
 *              a rate so small that 1/rate overflows returns KTC_ERANGE.
 * Used for t2_c from 1/t2_c (ktc_pl_transport's inv_t2c, (A5)) and t12_x
 * from 1/t12_x (ktc_pl_foam_array's inv_t12x_out, (A4)).
 * Domain: rate >= 0 (KTC_EPARAM), t_max = 0 or DBL_MIN <= t_max (finite)
 * (KTC_EPARAM); NaN/inf: KTC_ENAN.
 */
int ktc_time_scale(double rate, double t_max, double *t);
int ktc_time_scale_array(size_t n, const double *rate, double t_max, double *t, size_t *ibad);

/**
 * Gas eddy time t_eddy = 1/|dV/dr| (s) of the mixing-length model, from the
 * shear rate |dV/dr| (1/s; a CFD field passes |grad U_g|). Same cap rules,
 * domain and statuses as ktc_time_scale (shear_rate >= 0).
 */
int ktc_eddy_time(double shear_rate, double t_max, double *t_eddy);
int ktc_eddy_time_array(size_t n, const double *shear_rate, double t_max, double *t_eddy,
                        size_t *ibad);

/**
 * Gas-particle relaxation time t12_x = rho_s / (beta/eps) (s), (A4), from the
 * drag's beta/eps (kg/(m3 s), ktc_drag_wenyu's beta_over_eps, finite at eps = 0).
 * Domain: rho_s > 0 (KTC_EDENS), beta_over_eps >= 0 (KTC_EPARAM);
 * beta_over_eps = 0 (no gas): KTC_ESINGULAR; overflow: KTC_ERANGE.
 * Array form: rho_s from pp per cell (ktc_cell_props, particle.h); the
 * other arguments shared. Results bit for bit the scalar form's at each cell;
 * errors as the scalar form at the first failing cell (*ibad); pp NULL, or
 * one of its arrays read NULL, with n > 0: KTC_EARG.
 */
int ktc_relaxation_time(double rho_s, double beta_over_eps, double *t12x);
int ktc_relaxation_time_array(size_t n, const ktc_cell_props *pp, const double *beta_over_eps,
                              double *t12x, size_t *ibad);

/**
 * Particle Stokes number St = t12_x / t_eddy (dimensionless).
 * Domain: t12x >= 0, t_eddy > 0 (KTC_EPARAM); overflow: KTC_ERANGE.
 * (An infinite t_eddy, zero shear, has St = 0: pass the capped t_eddy, or
 * store 0 when ktc_eddy_time returned KTC_ESINGULAR.)
 */
int ktc_stokes_number(double t12x, double t_eddy, double *St);
int ktc_stokes_number_array(size_t n, const double *t12x, const double *t_eddy, double *St,
                            size_t *ibad);

/**
 * Particle Reynolds number Re_p = (1 - eps) rho_g |u_r| d / mu (dimensionless),
 * the Reynolds number of the Wen-Yu drag (drag.h).
 * Domain: 0 <= eps < 1 (KTC_EEPS), rho_g > 0 and mu > 0 (KTC_EDENS), d > 0
 * (KTC_EDIAM), slip_speed = |u_r| >= 0 (m/s, KTC_EPARAM); overflow: KTC_ERANGE.
 * Array form: eps, rho_g, mu, slip_speed per cell; d from pp (ktc_cell_props,
 * particle.h, stride 0 for one diameter); results bit for bit the scalar
 * form's at each cell; errors as the scalar form at the first failing cell
 * (*ibad); pp or pp->d NULL with n > 0: KTC_EARG.
 */
int ktc_particle_reynolds(double eps, double rho_g, double mu, double d, double slip_speed,
                          double *Re_p);
int ktc_particle_reynolds_array(size_t n, const double *eps, const double *rho_g,
                                const double *mu, const ktc_cell_props *pp,
                                const double *slip_speed, double *Re_p, size_t *ibad);

/**
 * Ratio of collisional to kinetic viscosity nu_c / nu_t (dimensionless), (A2)
 * over (A3) (ktc_pl_transport's nu_c, nu_t, m2/s): the ratio of the
 * collisional to the kinetic shear stress.
 * Domain: nu_c >= 0, nu_t >= 0 (KTC_EPARAM); nu_t = 0 (T = 0): KTC_ESINGULAR;
 * overflow: KTC_ERANGE.
 */
int ktc_collisional_ratio(double nu_c, double nu_t, double *ratio);
int ktc_collisional_ratio_array(size_t n, const double *nu_c, const double *nu_t, double *ratio,
                                size_t *ibad);

/**
 * Collisional share of the shear viscosity nu_c / (nu_t + nu_c) in [0, 1]: the
 * first-order size of the kineticStresses reduced model (drops (A2), (A6)).
 * Domain: nu_c >= 0, nu_t >= 0 (KTC_EPARAM); both 0: KTC_ESINGULAR.
 */
int ktc_collisional_share(double nu_c, double nu_t, double *share);

/**
 * Gas share of the stresses (2/t12_x) / (2/t12_x + B/t2_c) in [0, 1],
 * B = (1/5)(1+e)(3-e): the gas relaxation's part of the denominator of (A3),
 * the first-order size of the jenkinsRichman reduced model (1/t12_x = 0 in
 * (A3), (A7)). Rates in 1/s (pass inv_t2c = 0 where t2_c is infinite).
 * Domain: 0 < e <= 1 (KTC_EREST), inv_t12x >= 0, inv_t2c >= 0 (KTC_EPARAM);
 * both rates 0: KTC_ESINGULAR; overflow: KTC_ERANGE.
 */
int ktc_gas_stress_share(double e, double inv_t12x, double inv_t2c, double *share);

/**
 * Ratio of the collision time to the relaxation time t2_c / t12_x
 * (dimensionless): the paper's k12 = 0 assumes t2_c << t12_x.
 * Domain: t2c >= 0, t12x > 0 (KTC_EPARAM); overflow: KTC_ERANGE.
 */
int ktc_collision_relaxation_ratio(double t2c, double t12x, double *ratio);

/**
 * Shares of the granular energy balance:
 *   share->x      = |t->x| / sum_y |t->y|           (of all terms, in [0, 1], sum 1)
 *   gain_share->x = max(t->x, 0) / sum_y max(t->y, 0)   (of the sources, in [0, 1])
 * Summation in member order. A balance with every term 0 has every share 0
 * (KTC_OK). share or gain_share may be NULL.
 * Domain: finite terms (KTC_ENAN); t == NULL: KTC_EARG; a sum that overflows:
 * KTC_ERANGE.
 * For cell-by-cell shares pass one cell's terms; for a domain pass the
 * integrated terms (signed: the share of the net balance) or the integrals of
 * |term| (the share in the local balances, what the 1D solver's
 * share_conduction and foam-wrapper's log line report).
 */
int ktc_energy_shares(const ktc_energy_terms *t, ktc_energy_terms *share,
                      ktc_energy_terms *gain_share);
/** Array form over n cells (array of structs); share or gain_share may be NULL. */
int ktc_energy_shares_array(size_t n, const ktc_energy_terms *t, ktc_energy_terms *share,
                            ktc_energy_terms *gain_share, size_t *ibad);

/**
 * Single-particle terminal velocity v_t (m/s) of a sphere falling in still
 * gas under the drag law m (drag.h) at eps -> 0 (for Wen & Yu and Gidaspow
 * it is the Schiller-Naumann C_D = 24/Re (1 + 0.15 Re^0.687), Re < 1000, 0.44
 * above; for Syamlal-O'Brien Dalla Valle's): the root of (rho_s - rho_g) g =
 * (beta/eps)(v_t) v_t, with beta/eps from ktc_drag (the same drag the 1D
 * solver uses), found by bisection to a relative 1e-12 (the drag force is
 * increasing in v_t, so the root is unique).
 * Used for the validity check "V_s below the terminal velocity": below it a
 * dilute suspension cannot be carried up (Kunii & Levenspiel 1991, ch. 3).
 * Domain: rho_g > 0, mu > 0, d > 0, rho_s > rho_g (KTC_EDENS), g >= 0
 * (KTC_EPARAM), m a ktc_drag_model (KTC_EMODEL); g = 0 gives 0.
 */
int ktc_terminal_velocity(ktc_drag_model m, double rho_g, double mu, double d, double rho_s, double g,
                          double *vt);

/**
 * Mean free path of the particles (m), lambda_mfp = d / (6 sqrt(2) eps), the
 * dilute hard-sphere form that Hrenya & Sinclair (1997, AIChE J 43, eq. 19)
 * compare with the pipe scale (the same lambda_mfp as ktc_pl_transport's
 * free-path bound, transport.h). Where lambda_mfp exceeds the pipe radius
 * the particles cross the pipe between collisions: a continuum kinetic
 * theory is outside its range there.
 * Domain: d > 0 (KTC_EDIAM), 0 <= eps < 1 (KTC_EEPS); eps = 0: KTC_ESINGULAR
 * (infinite path).
 */
int ktc_mean_free_path(double eps, double d, double *lambda);

#ifdef __cplusplus
}
#endif
#endif /* KTC_REGIME_H */
