/**
 * @file energy.h
 * @brief The granular energy equation (5) of the seed paper: its sources and
 *        sinks, OpenFOAM v1912's twins (gammaCoeff, J1, J2), and the terms of
 *        one cell assembled with the term switches (ktc_energy_balance).
 *
 * Conventions: a source is > 0, a sink < 0; all rates per unit volume of
 * mixture (W/m3) unless stated. T is the granular temperature (m2/s2).
 *
 * Collisional dissipation, eq. (7) (Jenkins & Savage 1983; Lun et al. 1984):
 *   I = 12 eps^2 (e^2 - 1) g0 rho_s T^(3/2) / (d sqrt(pi)) = -gamma T,
 *   gamma = 12 (1 - e^2) eps^2 g0 rho_s sqrt(T) / (d sqrt(pi))     [kg/(m3 s)]
 * Drag dissipation, eq. (5): -3 beta T (J1 = 3 beta, kg/(m3 s)).
 * Gas-turbulence source, eqs. (10)-(11), per unit volume. Eq. (10) as printed
 * is per particle; it is multiplied by the number density n = 6 eps/(pi d^3)
 * (model-notes OPEN point 1), with m = rho_s pi d^3/6:
 *   S = c_source * 162 eps (mu + mu_t)^2 ( (U-V)^2 + f 8T/pi ) / (rho_s d^3 sqrt(T))
 * where f = 1 keeps the fluctuation part (11) and c_source = 1 is the paper's
 * constant (with mu_t = 0, f = 0 this is 2 sqrt(pi) times Koch's (1990) eq. (9)).
 * S is singular as T -> 0 (like 1/sqrt(T)) when the slip is non-zero:
 * T = 0 returns KTC_ETEMP; callers that need T -> 0 use the coefficient form
 * S = a (slip2/sqrt(T) + f (8/pi) sqrt(T)) and linearise.
 */
#ifndef KTC_ENERGY_H
#define KTC_ENERGY_H

#include <stddef.h>
#include "ktc/status.h"
#include "ktc/particle.h"
#include "ktc/turbulence.h"

#ifdef __cplusplus
extern "C" {
#endif

/**
 * Collisional dissipation coefficient gamma (>= 0, kg/(m3 s)) of eq. (7), and
 * the rate I = -gamma T (W/m3, <= 0). gamma or I may be NULL.
 * Domain: 0 <= eps < 1, T >= 0, g0 >= 1, rho_s > 0, d > 0, 0 < e <= 1.
 * e = 1 gives exactly 0.
 * Array form: rho_s and d from pp per cell (ktc_cell_props, particle.h); the
 * other arguments shared. Results bit for bit the scalar form's at each cell;
 * errors as the scalar form at the first failing cell (*ibad); pp NULL, or
 * one of its arrays read NULL, with n > 0: KTC_EARG.
 */
int ktc_collisional_dissipation(double eps, double T, double g0, double rho_s, double d, double e,
                                double *gamma, double *I);
int ktc_collisional_dissipation_array(size_t n, const double *eps, const double *T,
                                      const double *g0, const ktc_cell_props *pp, double e,
                                      double *gamma, double *I, size_t *ibad);

/**
 * OpenFOAM v1912 kineticTheoryModel gammaCoeff (Eq. 3.24 of van Wachem's thesis):
 *   12 (1 - e^2) max(eps^2, residual_alpha) rho g0 (1/d) sqrt(T)/sqrt(pi)
 * Domain as ktc_collisional_dissipation plus residual_alpha >= 0 (KTC_EPARAM).
 * Array form: rho (pp->rho_s) and d from pp per cell (ktc_cell_props, particle.h); the
 * other arguments shared. Results bit for bit the scalar form's at each cell;
 * errors as the scalar form at the first failing cell (*ibad); pp NULL, or
 * one of its arrays read NULL, with n > 0: KTC_EARG.
 */
int ktc_foam_gamma_coeff(double eps, double T, double g0, double rho, double d, double e,
                         double residual_alpha, double *gamma);
int ktc_foam_gamma_coeff_array(size_t n, const double *eps, const double *T, const double *g0,
                               const ktc_cell_props *pp, double e, double residual_alpha,
                               double *gamma, size_t *ibad);

/**
 * Drag dissipation of eq. (5): J1 = 3 beta (kg/(m3 s)) and the rate -3 beta T
 * (W/m3). Domain beta >= 0, T >= 0. J1 or rate may be NULL.
 */
int ktc_drag_dissipation(double beta, double T, double *J1, double *rate);
/**
 * Array form of ktc_drag_dissipation: J1 = 3 beta and rate = -3 beta T per cell.
 * T may be NULL when rate is NULL. Any output may be NULL.
 */
int ktc_drag_dissipation_array(size_t n, const double *beta, const double *T, double *J1,
                               double *rate, size_t *ibad);

/**
 * OpenFOAM v1912 J2 (Gidaspow's drag production, W/m3 when multiplied by
 * Theta/(Theta + theta_small)):
 *   J2 = 0.25 beta^2 d |U - Uc|^2 / (max(eps, residual_alpha) rho sqrt(pi) (sqrt(T) + sqrt(theta_small)))
 * Domain: beta >= 0, d > 0, slip2 >= 0, 0 <= eps < 1, rho > 0, T >= 0,
 * residual_alpha > 0 or eps > 0, theta_small >= 0 (OpenFOAM: 1e-6) with
 * T + theta_small > 0. Units: beta kg/(m3 s), d m, slip2 m2/s2, rho kg/m3, T and
 * theta_small m2/s2; J2 kg/(m3 s). Errors: KTC_EPARAM, KTC_EDIAM, KTC_EEPS,
 * KTC_EDENS, KTC_ETEMP, KTC_ENAN; a zero denominator KTC_ESINGULAR; overflow KTC_ERANGE.
 * Array form: d and rho (pp->rho_s) from pp per cell (ktc_cell_props, particle.h); the
 * other arguments shared. Results bit for bit the scalar form's at each cell;
 * errors as the scalar form at the first failing cell (*ibad); pp NULL, or
 * one of its arrays read NULL, with n > 0: KTC_EARG.
 */
int ktc_foam_J2(double beta, double d, double slip2, double eps, double rho, double T,
                double residual_alpha, double theta_small, double *J2);
int ktc_foam_J2_array(size_t n, const double *beta, const double *slip2, const double *eps,
                      const double *T, const ktc_cell_props *pp, double residual_alpha,
                      double theta_small, double *J2, size_t *ibad);

/** Constant of the gas-turbulence source (10): the two readings of the paper. */
typedef enum ktc_source_form {
    KTC_SOURCE_PAPER = 0, /**< eq. (10) as printed, per particle, times n = 6 eps/(pi d^3) */
    KTC_SOURCE_KOCH = 1   /**< the form that reduces to Koch (1990) eq. (9) at mu_t = 0:
                               the paper's divided by 2 sqrt(pi) */
} ktc_source_form;

/**
 * The gas-turbulence source beta <u'.v'> in Simonin's two-fluid form (Simonin
 * 1996, VKI Lecture Series 1996-02; Balzer, Boelle & Simonin 1995; the K_12 of
 * MFiX's Simonin model): beta k12 with the gas-particle covariance of
 * Tchen-Hinze theory
 *   k12 = 2 k eta / (1 + eta),   eta = t_L / t12_x,
 * k the gas turbulent kinetic energy (m2/s2), t_L the fluid Lagrangian time
 * seen by the particles (s), t12_x the particle relaxation time (s). The
 * particles take from the eddies only the part they can follow: heavy
 * particles (eta -> 0) little, tracers (eta -> inf) 2 beta k. Together with the
 * drag dissipation -3 beta T of eq. (5) this is Simonin's interphase term
 * beta (k12 - 2 q^2), q^2 = 3T/2.
 * S in W/m3 (>= 0). Domain: beta >= 0 (kg/(m3 s)), k >= 0, t_L >= 0, t12x > 0.
 */
int ktc_gas_source_simonin(double beta, double k, double t_L, double t12x, double *S);

/**
 * Simonin's gas-particle covariance from a given gas turbulence (Simonin 1996;
 * Peirano & Leckner 1998), the composition every gas model shares:
 *   t12_t = t_L / sqrt(1 + C_beta 3 |u_r|^2/(2k)) (ktc_simonin_t12t, Csanady)
 *   k12   = eta_r/(1 + eta_r (1 + X21)) (2k + 3 X21 T),
 *           eta_r = t12_t/t12_x, X21 = eps rho_s / ((1 - eps) rho_g)   (ktc_simonin_k12)
 * with k the gas turbulent kinetic energy and t_L the fluid Lagrangian time of
 * the gas model (a transported k: the k-l model's ktc_kl_lagrangian_time, the
 * k-epsilon model's ktc_ke_lagrangian_time). The granular source is beta k12
 * (W/m3) and the gas k equation's particle term beta (k12 - 2k).
 * Inputs: rho_g, rho_s kg/m3 > 0, k m2/s2 >= 0, t_L s >= 0, 0 <= eps < 1, T
 * m2/s2 >= 0, t12x s > 0, slip2 = |u_r|^2 m2/s2 >= 0, |cos_theta| <= 1 (1 in
 * fully developed upflow). Outputs (each may be NULL): k12 m2/s2, t12t s; k =
 * 0 gives k12 = t12t = 0. Errors: KTC_EPARAM, KTC_EEPS, KTC_ETEMP, KTC_ENAN.
 */
int ktc_simonin_covariance(double rho_g, double rho_s, double k, double t_L, double eps, double T, double t12x,
                           double slip2, double cos_theta, double *k12, double *t12t);

/**
 * Array form of ktc_simonin_covariance with the k-l model's transported k
 * over n cells (riser1d's `model.eddyViscosity kl` with `model.sourceForm
 * simonin`, Simonin's model in full; ktcPeiranoLecknerKineticTheory's
 * `sourceForm simonin` under ktcOneEquationKL): Nikuradse's mixing length l
 * of each cell's wall distance y over the pipe radius R
 * (ktc_mixing_length_nikuradse at min(y, R)), t_L = ktc_kl_lagrangian_time(kp,
 * l, k), t12_x = rho_s eps / beta (ktc_relaxation_time). A cell with beta = 0,
 * eps = 0 or k = 0 has k12 = t12t = 0; on the wall (y = 0) l, t_L, and with
 * them k12 and t12t, vanish. rho_s from pp (ktc_cell_props,
 * particle.h); rho_g, y, k, eps, T, beta, slip2 per cell; kp, R and
 * cos_theta shared. Outputs k12 m2/s2 and t12t s per cell (each may be NULL).
 * Errors as the point form at the first failing cell (*ibad); kp NULL or a
 * NULL input array with n > 0: KTC_EARG.
 */
int ktc_simonin_kl_array(const ktc_kl_params *kp, double cos_theta, double R, size_t n, const double *rho_g,
                         const ktc_cell_props *pp, const double *y, const double *k, const double *eps,
                         const double *T, const double *beta, const double *slip2, double *k12, double *t12t,
                         size_t *ibad);

/**
 * Simonin's gas-particle covariance with an algebraic gas model (Simonin 1996;
 * Peirano & Leckner 1998; MFiX 21.3.2 calc_mu_s.f GT_PDE_SIMONIN), the
 * composition riser1d's `model.sourceForm simonin` and ktcPeiranoLecknerKineticTheory's
 * `sourceForm simonin` use:
 *   k     = (mu_t / (rho_g C_mu^(1/4) l))^2      the k the eddy viscosity implies (ktc_kl_k_from_viscosity)
 *   t_L   = (3/2) C_mu^(1/4) l / sqrt(k)          (ktc_kl_lagrangian_time)
 *   t12_t = t_L / sqrt(1 + C_beta 3 |u_r|^2/(2k)) (ktc_simonin_t12t, Csanady)
 *   k12   = eta_r/(1 + eta_r (1 + X21)) (2k + 3 X21 T) <= sqrt(6 k T),
 *           eta_r = t12_t/t12_x, X21 = eps rho_s / ((1 - eps) rho_g)   (ktc_simonin_k12)
 * The granular source is beta k12 (W/m3), with the k equation's particle term
 * beta (k12 - 2k) its counterpart in a transported gas model.
 * Inputs: C_mu of the k-l relation (turbulence.h ktc_kl_params; 0.09), rho_g,
 * rho_s kg/m3 > 0, l the mixing length m > 0, mu_t Pa s >= 0, 0 <= eps < 1, T
 * m2/s2 >= 0, t12x s > 0, slip2 = |u_r|^2 m2/s2 >= 0, |cos_theta| <= 1 the
 * cosine between slip and particle velocity (1 in fully developed upflow).
 * Outputs (each may be NULL): k, k12 m2/s2, t12t s; mu_t = 0 gives k = k12 =
 * t12t = 0. Errors: KTC_EPARAM, KTC_EEPS, KTC_ETEMP, KTC_ENAN.
 */
int ktc_simonin_covariance_algebraic(double C_mu, double rho_g, double rho_s, double l, double mu_t, double eps,
                                     double T, double t12x, double slip2, double cos_theta, double *k, double *k12,
                                     double *t12t);

/**
 * Array form of the source beta k12 of ktc_simonin_covariance_algebraic over n
 * cells, with Nikuradse's mixing length l of each cell's wall distance y over
 * the pipe radius R (ktc_mixing_length_nikuradse at min(y, R), turbulence.h)
 * and t12_x = rho_s eps / beta (ktc_relaxation_time; a cell with beta = 0 or
 * eps = 0 has S = 0). rho_s from pp (ktc_cell_props, particle.h); rho_g, y,
 * mu_t, eps, T, beta, slip2 per cell; C_mu, R and cos_theta shared. S W/m3;
 * errors as the point form at the first failing cell (*ibad); a NULL input
 * array with n > 0: KTC_EARG.
 */
int ktc_simonin_source_algebraic_array(double C_mu, double cos_theta, double R, size_t n, const double *rho_g,
                                       const ktc_cell_props *pp, const double *y, const double *mu_t,
                                       const double *eps, const double *T, const double *beta, const double *slip2,
                                       double *S, size_t *ibad);

/** Options of the gas-turbulence energy source (10)-(11). */
typedef struct ktc_gas_source_params {
    double c_source;   /**< multiplies the constant of the chosen form; 1 = as published, >= 0 */
    int fluctuations;  /**< 1: <(u-v)^2> = (U-V)^2 + 8T/pi (eq. 11); 0: (U-V)^2 only */
    ktc_source_form form; /**< KTC_SOURCE_PAPER (default) or KTC_SOURCE_KOCH */
} ktc_gas_source_params;

/** Paper defaults: c_source = 1, fluctuations = 1, form KTC_SOURCE_PAPER. */
void ktc_gas_source_params_default(ktc_gas_source_params *p);

/**
 * Coefficient a (kg/(m2 s2)) such that
 * S = a (slip2/sqrt(T) + f (8/pi) sqrt(T)):  a = c_source 162 eps mu_eff^2 / (rho_s d^3)
 * (form KTC_SOURCE_PAPER), or that divided by 2 sqrt(pi) (KTC_SOURCE_KOCH).
 * mu_eff = mu + mu_t (Pa s, > 0). Domain: 0 <= eps < 1, mu_eff > 0, rho_s > 0, d > 0.
 */
int ktc_gas_source_coeff(const ktc_gas_source_params *p, double eps, double mu_eff,
                         double rho_s, double d, double *a);
/**
 * Array form of ktc_gas_source_coeff (coefficient a of the gas-turbulence
 * source (10)-(11), kg/(m2 s2)): a = c_source 162 eps mu_eff^2 / (rho_s d^3).
 * Array form: rho_s and d from pp per cell (ktc_cell_props, particle.h); the
 * other arguments shared. Results bit for bit the scalar form's at each cell;
 * errors as the scalar form at the first failing cell (*ibad); pp NULL, or
 * one of its arrays read NULL, with n > 0: KTC_EARG.
 */
int ktc_gas_source_coeff_array(const ktc_gas_source_params *p, size_t n, const double *eps,
                               const double *mu_eff, const ktc_cell_props *pp, double *a,
                               size_t *ibad);

/**
 * Gas-turbulence source S (W/m3, >= 0) of eqs. (10)-(11) and dS/dT.
 * slip2 = (U - V)^2 (m2/s2, >= 0); T > 0 (KTC_ETEMP otherwise). S or dS_dT may be NULL.
 * S = a (slip2/sqrt(T) + f (8/pi) sqrt(T)) with a of ktc_gas_source_coeff (its
 * domain and errors), f = 1 with p->fluctuations; dS/dT in W/(m3 m2/s2).
 * Array form: rho_s and d from pp per cell (ktc_cell_props, particle.h); the
 * other arguments shared. Results bit for bit the scalar form's at each cell;
 * errors as the scalar form at the first failing cell (*ibad); pp NULL, or
 * one of its arrays read NULL, with n > 0: KTC_EARG.
 */
int ktc_gas_source(const ktc_gas_source_params *p, double eps, double mu_eff, double rho_s,
                   double d, double slip2, double T, double *S, double *dS_dT);
int ktc_gas_source_array(const ktc_gas_source_params *p, size_t n, const double *eps,
                         const double *mu_eff, const ktc_cell_props *pp, const double *slip2,
                         const double *T, double *S, double *dS_dT, size_t *ibad);

/**
 * Terms of the granular energy equation (5), per unit volume (W/m3, cell
 * values) or integrated (W, or W/m in 1D). Each is the term's contribution to
 * the right-hand side: sources > 0, sinks < 0 (energy.h). The member order is
 * the order of summation in ktc_energy_shares.
 */
typedef struct ktc_energy_terms {
    double production;    /**< shear production tau : grad U, (3) */
    double source;        /**< gas-turbulence source S, (10)-(11) */
    double conduction;    /**< -div q, flux (6) (integrated over a domain: the net boundary flux) */
    double pressure_work; /**< -P_s div U, (4) */
    double diss_coll;     /**< collisional dissipation I = -gamma T, (7) */
    double diss_drag;     /**< drag dissipation -3 beta T */
} ktc_energy_terms;

/* ---- Eq. (5) cell by cell: the terms with their switches ------------------ */

/**
 * Term switches of eq. (5): 1 keeps the term, 0 leaves it out of the equation
 * (its term, derivative and coefficient are then exactly 0 and its inputs are
 * not read or checked). A reduced model of eq. (5) is a set of these switches;
 * the solvers map their own term switches onto them.
 */
typedef struct ktc_energy_options {
    int shear_production;        /**< tau : grad U, stress (3) */
    int gas_source;              /**< gas-turbulence source S, (10)-(11) or Simonin's */
    int conduction;              /**< -div q, flux (6) */
    int pressure_work;           /**< -P_s div U, (4) */
    int collisional_dissipation; /**< -gamma T, (7) */
    int drag_dissipation;        /**< -3 beta T */
    int clip_production;         /**< 1: a negative shear work (a discretisation
                                      artefact of a non-symmetric tau : grad U) gives
                                      production 0, counted; 0: taken as it is */
} ktc_energy_options;

/** Every term on, production not clipped (the paper's eq. (5)). */
void ktc_energy_options_default(ktc_energy_options *o);

/**
 * The state of one cell. The closures of eq. (5) that are local algebra are
 * evaluated here (collisional dissipation (7) from eps, T, g0 and the
 * particle; drag dissipation from beta, by ktc_drag_dissipation); the terms
 * that need the caller's discretisation or a model the caller chooses come in
 * as values: the shear work tau : grad U, the conduction -div q, the pressure
 * work -P_s div U and the gas source S (ktc_gas_source, or
 * ktc_gas_source_simonin).
 */
typedef struct ktc_energy_state {
    double eps;           /**< solids volume fraction, [0, 1) */
    double T;             /**< granular temperature, m2/s2 (>= 0) */
    double g0;            /**< radial distribution (8), >= 1 */
    double beta;          /**< drag coefficient, kg/(m3 s) (>= 0) */
    double shear_work;    /**< tau : grad U with the stress (3), W/m3 (the caller's discretisation) */
    double source;        /**< gas-turbulence source S, W/m3 (>= 0 for the paper's forms) */
    double dsource_dT;    /**< dS/dT at fixed slip, kg/(m3 s) (0 where unknown) */
    double conduction;    /**< -div q, W/m3 (0 when the caller adds the fluxes itself) */
    double pressure_work; /**< -P_s div U, W/m3 (0 in fully developed flow) */
    double gamma;         /**< the collisional coefficient of (7), kg/(m3 s), when the caller
                               has evaluated it with ktc_collisional_dissipation at this eps,
                               T, g0 and particle (a solver whose Jacobian re-assembles rows
                               whose cell did not change); 0: evaluated here. Either way the
                               result is the same, bit for bit (tests/c/test_energy.c) */
} ktc_energy_state;

/** The terms of eq. (5) in one cell. */
typedef struct ktc_energy_balance {
    ktc_energy_terms terms;     /**< contributions to the right-hand side (sources > 0,
                                     sinks < 0), W/m3; 0 for a term switched off */
    ktc_energy_terms dterms_dT; /**< their T-derivatives at fixed eps, g0, beta and shear
                                     work, kg/(m3 s): collisional -(3/2) gamma (gamma ~
                                     sqrt T), drag -3 beta, source dsource_dT; 0 for
                                     production, conduction and pressure work (they are
                                     the caller's discretisation) */
    double sum;       /**< sum of the terms in ktc_energy_terms member order, W/m3 */
    double dsum_dT;   /**< sum of dterms_dT in member order, kg/(m3 s) */
    double magnitude; /**< sum of |terms| in member order, W/m3 (a residual row scale) */
    double gamma;     /**< collisional coefficient of (7), kg/(m3 s): diss_coll = -gamma T
                           (the implicit sink coefficient); 0 when off */
    double J1;        /**< 3 beta, kg/(m3 s): diss_drag = -J1 T; 0 when off */
    int production_clipped; /**< 1 when clip_production set a negative shear work to 0 */
} ktc_energy_balance;

/**
 * The terms of eq. (5) of one cell for the switches o:
 *   production    = shear_work                  (max(shear_work, 0) with clip_production)
 *   source        = S
 *   conduction    = -div q,  pressure_work = -P_s div U   (as given)
 *   diss_coll     = -gamma T, gamma = 12 (1 - e^2) eps^2 g0 rho_s sqrt(T) / (d sqrt(pi))  (7)
 *   diss_drag     = -3 beta T                   (ktc_drag_dissipation)
 * and their sum, T-derivatives and magnitude. Units W/m3 (coefficients kg/(m3 s)).
 * Domain: T >= 0 always (KTC_ETEMP, KTC_ENAN); for the terms switched on:
 * the domain of ktc_collisional_dissipation (p->d, p->rho_s, p->e, eps, g0;
 * not checked again when s->gamma > 0 is given, which must be finite),
 * beta >= 0 (KTC_EPARAM), finite shear work, source, dsource_dT, conduction
 * and pressure work (KTC_ENAN); p->eps_max is not read. o, p, s or b NULL:
 * KTC_EARG. A non-finite result: KTC_ERANGE. On error *b is unchanged.
 */
int ktc_energy_balance_cell(const ktc_energy_options *o, const ktc_particle *p,
                            const ktc_energy_state *s, ktc_energy_balance *b);

/** Inputs of ktc_energy_balance_array, struct of arrays over n cells (ktc_energy_state's members). */
typedef struct ktc_energy_cells {
    const double *eps, *T, *g0; /**< required (T always; eps, g0 with collisional dissipation) */
    const double *beta;         /**< required with drag dissipation */
    const double *shear_work, *source, *dsource_dT, *conduction, *pressure_work;
                                /**< may be NULL: taken as 0 */
} ktc_energy_cells;

/** Outputs of ktc_energy_balance_array; any pointer may be NULL (skipped). */
typedef struct ktc_energy_fields {
    double *production, *source, *conduction, *pressure_work, *diss_coll, *diss_drag; /**< terms */
    double *sum;   /**< ktc_energy_balance::sum */
    double *gamma; /**< ktc_energy_balance::gamma */
    double *J1;    /**< ktc_energy_balance::J1 */
} ktc_energy_fields;

/**
 * Array form of ktc_energy_balance_cell over n cells, bit for bit the scalar
 * form per cell. p gives e; with o->collisional_dissipation the diameter and
 * the density of each cell come from pp (ktc_cell_props, particle.h; p->d and
 * p->rho_s are not read; without it pp may be NULL). nclipped (may be NULL)
 * counts the cells whose production was clipped. A required input NULL with
 * n > 0: KTC_EARG. Errors as the scalar form, with the first failing cell in *ibad.
 */
int ktc_energy_balance_array(const ktc_energy_options *o, const ktc_particle *p,
                             const ktc_cell_props *pp, size_t n, const ktc_energy_cells *in,
                             const ktc_energy_fields *out, size_t *nclipped, size_t *ibad);

#ifdef __cplusplus
}
#endif
#endif /* KTC_ENERGY_H */
