/**
 * @file transport.h
 * @brief Particle-phase transport coefficients: the seed paper's
 *        Peirano-Leckner viscosities and conductivities (A1)-(A7), the bulk
 *        viscosity, and OpenFOAM v1912's kinetic-theory viscosity and
 *        conductivity sub-models (exact twins, same formulas and operation order).
 *
 * Peirano & Leckner (1998), as printed in the seed paper's appendix:
 *   1/t2_c   = 24 eps g0 sqrt(T/pi) / d                                 (A5, inverted)
 *   nu_t     = [ (2/3) t12_t/t12_x k12 + (1 + eps g0 A) T ] / ( 2/t12_x + B/t2_c )  (A3)
 *   nu_c     = (4/5) eps g0 (1+e) ( nu_t + d sqrt(T/pi) )                (A2)
 *   zeta     = (4/3) d eps^2 rho_s g0 (1+e) sqrt(T/pi)                   (A1)
 *   kappa_t  = [ (3/5) t12_t/t12_x k12 + (1 + eps g0 C) T ] / ( 9/(5 t12_x) + D/t2_c ) (A7)
 *   kappa_c  = eps g0 (1+e) ( (6/5) kappa_t + (4/3) d sqrt(T/pi) )       (A6)
 *   A = (2/5)(1+e)(3e-1), B = (1/5)(1+e)(3-e), C = (3/5)(1+e)^2(2e-1), D = (1+e)(49-33e)/100.
 * Stress (3): tau = (P_s - zeta div U) I - 2 eps rho_s (nu_c + nu_t) dev(S);
 * energy flux (6): q = -(3/2) eps rho_s (kappa_t + kappa_c) grad T.
 * The gas enters through 1/t12_x (pass 0 for no gas: the Jenkins-Richman /
 * Lun et al. (1984) limit), k12 (gas-particle covariance, 0 allowed) and t12_t.
 *
 * Units: d m, rho_s kg/m3, T and k12 m2/s2, 1/t12_x 1/s, t12_t s;
 * nu_t, nu_c, kappa_t, kappa_c m2/s (kinematic); zeta Pa s.
 * Domain: 0 <= eps < 1, T >= 0, g0 >= 1, 0 < e <= 1, d > 0, 1/t12_x >= 0,
 * k12 >= 0, t12_t >= 0.
 * Limits: as T -> 0 with eps > 0 every coefficient -> 0 (nu_t ~ sqrt(T));
 * T = 0 returns exactly 0. The dilute limit with no gas (eps = 0 and
 * 1/t12_x = 0) has infinite kinetic viscosity: KTC_ESINGULAR.
 * With gas (1/t12_x > 0) the dilute limit is finite: nu_t -> T t12_x / 2.
 *
 * Mean free path bounded by the pipe scale (L_free > 0): Hrenya & Sinclair
 * (1997, AIChE J. 43, 853) divide the kinetic parts of the viscosity and the
 * conductivity by
 *   lambda = 1 + lambda_mfp / L_free,   lambda_mfp = d / (6 sqrt(2) eps),
 * the particles' mean free path over a length of the apparatus (they take the
 * riser radius), so that in a dilute suspension the kinetic stresses vanish
 * with the collision rate instead of growing to T t12_x / 2 (OpenFOAM's
 * HrenyaSinclair sub-model uses the same lambda with eps + 1e-5). Two forms
 * (ktc_pl_params.free_path_form):
 *  - KTC_FREE_PATH_DILUTE, Hrenya & Sinclair's own: only the dilute term is
 *    divided, the free-flight transport that survives as eps -> 0 (in a gas-free
 *    suspension nu_t's 1 T / (B/t2_c) = d sqrt(pi T) / (24 B eps g0), the 1/g0
 *    term of Lun et al.'s viscosity that they bound):
 *      nu_t    = [ (2/3) t12_t/t12_x k12 + (1/lambda + eps g0 A) T ] / ( 2/t12_x + B/t2_c ),
 *      kappa_t = [ (3/5) t12_t/t12_x k12 + (1/lambda + eps g0 C) T ] / ( 9/(5 t12_x) + D/t2_c );
 *    the collisional cross terms eps g0 A, eps g0 C and the gas covariance
 *    term are not divided (OpenFOAM's HrenyaSinclair viscosity, too, divides
 *    its 1/g0 term by lambda and leaves its collisional cross term);
 *  - KTC_FREE_PATH_KINETIC: the whole nu_t and kappa_t of (A3), (A7) divided by
 *    lambda (the cross and gas terms too).
 * In both, the collisional parts (A2), (A6) use the bounded nu_t, kappa_t; eps
 * = 0 gives nu_t = kappa_t = 0 (the dilute form keeps the gas covariance term,
 * finite: (1/3) t12_t k12 with 1/t2_c = 0).
 */
#ifndef KTC_TRANSPORT_H
#define KTC_TRANSPORT_H

#include <stddef.h>
#include "ktc/status.h"
#include "ktc/particle.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Particle properties used by the Peirano-Leckner closures. */
typedef struct ktc_pl_params {
    double d;     /**< particle diameter, m (> 0); paper 129e-6 */
    double rho_s; /**< particle density, kg/m3 (> 0); paper 2540 */
    double e;     /**< restitution coefficient, (0, 1]; paper 0.98 */
    double L_free; /**< length of the mean-free-path bound, m (>= 0; 0: no bound, the paper). See above. */
    int free_path_form; /**< ktc_free_path_form of the bound (used when L_free > 0); 0: KTC_FREE_PATH_KINETIC */
} ktc_pl_params;

/** Which terms of (A3), (A7) the mean-free-path bound divides (see above). */
typedef enum ktc_free_path_form {
    KTC_FREE_PATH_KINETIC = 0, /**< the whole kinetic nu_t, kappa_t */
    KTC_FREE_PATH_DILUTE = 1   /**< the dilute term only: Hrenya & Sinclair (1997) */
} ktc_free_path_form;

/** Peirano-Leckner coefficients at one point. */
typedef struct ktc_pl_result {
    double nu_t;    /**< kinetic ("turbulent") viscosity (A3), m2/s */
    double nu_c;    /**< collisional viscosity (A2), m2/s */
    double zeta;    /**< bulk viscosity (A1), Pa s */
    double kappa_t; /**< kinetic diffusion coefficient (A7), m2/s */
    double kappa_c; /**< collisional diffusion coefficient (A6), m2/s */
    double inv_t2c; /**< collision frequency 1/t2_c (A5), 1/s */
} ktc_pl_result;

/** Paper Table 1 values: d = 129 um, rho_s = 2540 kg/m3, e = 0.98; no
 *  mean-free-path bound (L_free 0; free_path_form KTC_FREE_PATH_DILUTE for
 *  when a caller sets L_free). */
void ktc_pl_params_default(ktc_pl_params *p);

/**
 * Conductivity of the energy flux (6), q = -K grad T:
 *   K = (3/2) eps rho_s kappa     [kg/(m s)]
 * with kappa the diffusion coefficient (m2/s) the model keeps, kappa_t +
 * kappa_c of (A7), (A6) (or kappa_t alone without the collisional parts).
 * Plain arithmetic, no checks: the one place of the factor, for callers that
 * have checked eps, rho_s and kappa (ktc_pl_transport's results).
 */
static inline double ktc_pl_conductivity(double eps, double rho_s, double kappa)
{
    return 1.5 * eps * rho_s * kappa;
}

/** Peirano-Leckner coefficients (A1)-(A7) at one point. */
int ktc_pl_transport(const ktc_pl_params *p, double eps, double T, double g0, double inv_t12x,
                     double k12, double t12t, ktc_pl_result *out);

/**
 * Array form, struct of arrays over n cells. p gives e and L_free; the
 * diameter and the density of each cell come from pp (ktc_cell_props,
 * particle.h; p->d and p->rho_s are not read). inv_t12x, k12, t12t may be
 * NULL (taken as 0). Any output array may be NULL (skipped). Bit-identical to
 * the scalar form at each cell's d and rho_s; errors as the scalar form at the
 * first failing cell (*ibad); p, pp, pp->d or pp->rho_s NULL with n > 0: KTC_EARG.
 */
int ktc_pl_transport_array(const ktc_pl_params *p, const ktc_cell_props *pp, size_t n,
                           const double *eps, const double *T, const double *g0,
                           const double *inv_t12x, const double *k12, const double *t12t,
                           double *nu_t, double *nu_c, double *zeta, double *kappa_t,
                           double *kappa_c, double *inv_t2c, size_t *ibad);

/**
 * Kinematic bulk viscosity (Lun et al. 1984; paper (A1) divided by rho_s;
 * OpenFOAM v1912 kineticTheoryModel lambda):
 *   lambda = (4/3) eps^2 d g0 (1+e) sqrt(T) / sqrt(pi)     [m2/s]
 * Domain: 0 <= eps < 1, T >= 0, g0 >= 1, d > 0, 0 < e <= 1.
 * Errors: KTC_EEPS, KTC_ETEMP, KTC_EPARAM (g0), KTC_EDIAM, KTC_EREST, KTC_ENAN;
 * overflow KTC_ERANGE.
 * Array form: d from pp per cell (ktc_cell_props, particle.h); the
 * other arguments shared. Results bit for bit the scalar form's at each cell;
 * errors as the scalar form at the first failing cell (*ibad); pp NULL, or
 * one of its arrays read NULL, with n > 0: KTC_EARG.
 */
int ktc_bulk_viscosity(double eps, double T, double g0, double d, double e, double *lambda);
int ktc_bulk_viscosity_array(size_t n, const double *eps, const double *T, const double *g0,
                             const ktc_cell_props *pp, double e, double *lambda, size_t *ibad);

/** OpenFOAM v1912 kinetic-theory viscosity and conductivity sub-models. */
typedef enum ktc_foam_transport_model {
    KTC_FOAM_TRANSPORT_NONE = 0,           /**< "none": zero */
    KTC_FOAM_TRANSPORT_GIDASPOW = 1,       /**< "Gidaspow" */
    KTC_FOAM_TRANSPORT_SYAMLAL = 2,        /**< "Syamlal" */
    KTC_FOAM_TRANSPORT_HRENYA_SINCLAIR = 3 /**< "HrenyaSinclair" (uses length L) */
} ktc_foam_transport_model;

/**
 * OpenFOAM v1912 viscosityModel::nu (kinematic, m2/s; OpenFOAM multiplies by
 * alpha rho in the stress). Formulas (sqrtPi = sqrt(pi)):
 *  Gidaspow: d sqrt(T) [ (4/5) eps^2 g0 (1+e)/sqrtPi + (1/15) sqrtPi g0 (1+e) eps^2
 *            + (1/6) sqrtPi eps + (10/96) sqrtPi / ((1+e) g0) ]
 *  Syamlal:  d sqrt(T) [ (4/5) eps^2 g0 (1+e)/sqrtPi
 *            + (1/15) sqrtPi g0 (1+e)(3e-1) eps^2/(3-e) + (1/6) eps sqrtPi/(3-e) ]
 *  HrenyaSinclair: lamda = 1 + d/(6 sqrt2 (eps + 1e-5))/L;
 *            d sqrt(T) [ (4/5) eps^2 g0 (1+e)/sqrtPi + (1/15) sqrtPi g0 (1+e)(3e-1) eps^2/(3-e)
 *            + (1/6) sqrtPi eps (lamda/2 + (3e-1)/4)/((3-e) lamda/2)
 *            + (10/96) sqrtPi/((1+e)(3-e)/2 g0 lamda) ]
 * Domain: 0 <= eps < 1, T >= 0, g0 >= 1, d > 0, 0 < e <= 1, L > 0 (HrenyaSinclair
 * only; ignored otherwise). Gidaspow's dilute term is finite at eps = 0.
 * Errors: KTC_EDIAM, KTC_EREST, KTC_EMODEL (unknown m), KTC_EPARAM (L, g0),
 * KTC_EEPS, KTC_ETEMP, KTC_ENAN; overflow KTC_ERANGE.
 * Array form: d from pp per cell (ktc_cell_props, particle.h); the
 * other arguments shared. Results bit for bit the scalar form's at each cell;
 * errors as the scalar form at the first failing cell (*ibad); pp NULL, or
 * one of its arrays read NULL, with n > 0: KTC_EARG.
 */
int ktc_foam_viscosity(ktc_foam_transport_model m, double L, double eps, double T, double g0,
                       double d, double e, double *nu);
int ktc_foam_viscosity_array(ktc_foam_transport_model m, double L, size_t n, const double *eps,
                             const double *T, const double *g0, const ktc_cell_props *pp,
                             double e, double *nu, size_t *ibad);

/**
 * OpenFOAM v1912 conductivityModel::kappa (dynamic, kg/(m s); enters the
 * Theta equation as laplacian(kappa, Theta)):
 *  Gidaspow: rho d sqrt(T) [ 2 eps^2 g0 (1+e)/sqrtPi + (9/8) sqrtPi g0 (1+e)/2 eps^2
 *            + (15/16) sqrtPi eps + (25/64) sqrtPi/((1+e) g0) ]
 *  Syamlal:  rho d sqrt(T) [ 2 eps^2 g0 (1+e)/sqrtPi
 *            + (9/8) sqrtPi g0 (1+e)^2 (2e-1) eps^2 / (4 (49/16 - 33e/16))
 *            + (15/32) sqrtPi eps/(49/16 - 33e/16) ]
 *  HrenyaSinclair: as Syamlal with the third term
 *            (15/16) sqrtPi eps (e^2/2 + e/4 - 3/4 + lamda)/((49/16 - 33e/16) lamda)
 *            and a fourth (25/64) sqrtPi/((1+e)(49/16 - 33e/16) lamda g0).
 * Domain and errors as ktc_foam_viscosity plus rho > 0 (KTC_EDENS).
 * Array form: rho (pp->rho_s) and d from pp per cell (ktc_cell_props, particle.h); the
 * other arguments shared. Results bit for bit the scalar form's at each cell;
 * errors as the scalar form at the first failing cell (*ibad); pp NULL, or
 * one of its arrays read NULL, with n > 0: KTC_EARG.
 */
int ktc_foam_conductivity(ktc_foam_transport_model m, double L, double eps, double T, double g0,
                          double rho, double d, double e, double *kappa);
int ktc_foam_conductivity_array(ktc_foam_transport_model m, double L, size_t n, const double *eps,
                                const double *T, const double *g0, const ktc_cell_props *pp,
                                double e, double *kappa, size_t *ibad);

/** "none", "Gidaspow", "Syamlal", "HrenyaSinclair". */
const char *ktc_foam_transport_model_name(ktc_foam_transport_model m);
int ktc_foam_transport_model_from_name(const char *name, ktc_foam_transport_model *m);

/* ---- Peirano-Leckner coefficients of the phase, t12_x from the drag ------ */

/**
 * Peirano-Leckner coefficients (A2)-(A7) as the coefficients of the phase's
 * stress and energy flux (the form of OpenFOAM v1912's kinetic-theory
 * viscosity and conductivity sub-models), with the relaxation time from the
 * drag coefficient:
 *   inv_t12x = beta / (max(eps, eps_floor) rho_s)  [1/s]  (A4): t12_x = eps rho_s / beta;
 *              beta == NULL gives 0, the Jenkins-Richman / Lun et al. (1984)
 *              limit of a granular gas without interstitial fluid (singular at eps = 0);
 *   k12 = 0 (the paper's case: t2_c << t12_x);
 *   nu       = eps (nu_t + nu_c)                    [m2/s]
 *              (the solids shear viscosity over rho_s, per unit mixture volume:
 *              the stress (3) is 2 eps rho_s (nu_c + nu_t) dev(S); OpenFOAM's
 *              viscosityModel::nu, e.g. Gidaspow's (4/5) eps^2 d g0 (1+e) sqrt(T/pi) + ...);
 *   kappa    = (3/2) eps rho_s (kappa_t + kappa_c)  [kg/(m s)]  (ktc_pl_conductivity)
 *              (the flux (6); OpenFOAM's conductivityModel::kappa, whose Theta
 *              equation is (3/2) alpha rho DTheta/Dt = div(kappa grad Theta) + ...).
 * Any of nu, kappa, inv_t12x_out may be NULL.
 * Domain as ktc_pl_transport, plus beta >= 0 and eps_floor >= 0 (eps_floor > 0
 * keeps inv_t12x finite where eps = 0 with beta > 0).
 * Errors as ktc_pl_transport; KTC_EPARAM for beta < 0 or eps_floor < 0.
 * p gives e and L_free; the diameter and the density of each cell come from
 * pp (ktc_cell_props, particle.h; p->d and p->rho_s are not read); p, pp,
 * pp->d or pp->rho_s NULL with n > 0: KTC_EARG.
 */
int ktc_pl_foam_array(const ktc_pl_params *p, const ktc_cell_props *pp, size_t n,
                      const double *eps, const double *T, const double *g0, const double *beta,
                      double eps_floor, double *nu, double *kappa, double *inv_t12x_out,
                      size_t *ibad);

/** Options of ktc_pl_foam_opts_array: which physics the coefficients keep. */
typedef struct ktc_pl_foam_options {
    int gas_in_stresses; /**< 1: 1/t12_x = beta/(max(eps, eps_floor) rho_s) in (A3), (A7),
                              the gas's part of the kinetic stresses; 0: 1/t12_x = 0
                              there, the Jenkins-Richman / Lun et al. (1984) granular gas
                              (the drag's 1/t12_x is still reported in inv_t12x) */
    int collisional;     /**< 1: the collisional parts nu_c (A2) and kappa_c (A6) are
                              included; 0: the kinetic parts only, nu = eps nu_t,
                              kappa = (3/2) eps rho_s kappa_t (transport by the particles'
                              free flight alone; the pressure (4) and the bulk viscosity
                              (A1) are not affected) */
    double eps_floor;    /**< floor of eps in 1/t12_x, >= 0 (0: none) */
} ktc_pl_foam_options;

/** The full model: gas_in_stresses = 1, collisional = 1, eps_floor = 0. */
void ktc_pl_foam_options_default(ktc_pl_foam_options *o);

/** Outputs of ktc_pl_foam_opts_array, per cell; any pointer may be NULL (skipped). */
typedef struct ktc_pl_foam_fields {
    double *nu;       /**< eps (nu_t + nu_c) as solved, m2/s */
    double *kappa;    /**< (3/2) eps rho_s (kappa_t + kappa_c) as solved, kg/(m s) */
    double *inv_t12x; /**< the drag's 1/t12_x (A4), 1/s */
    double *nu_t;     /**< nu_t (A3), m2/s */
    double *nu_c;     /**< nu_c (A2), m2/s; 0 where o->collisional = 0 (the model as solved) */
    double *inv_t2c;  /**< collision frequency 1/t2_c (A5), 1/s */
} ktc_pl_foam_fields;

/**
 * ktc_pl_foam_array with options, and the per-cell parts for diagnostics
 * (regime.h): with o->gas_in_stresses = 1 and o->collisional = 1 the outputs
 * nu, kappa, inv_t12x are bit for bit those of ktc_pl_foam_array with
 * eps_floor = o->eps_floor; beta == NULL is ktc_pl_foam_array's
 * Jenkins-Richman limit (inv_t12x 0).
 * o or out NULL: KTC_EARG. Domain, errors and pp as ktc_pl_foam_array.
 */
int ktc_pl_foam_opts_array(const ktc_pl_params *p, const ktc_cell_props *pp,
                           const ktc_pl_foam_options *o, size_t n, const double *eps,
                           const double *T, const double *g0, const double *beta,
                           const ktc_pl_foam_fields *out, size_t *ibad);

/**
 * ktc_pl_foam_opts_array with Simonin's gas-particle covariance in (A3), (A7):
 * k12 (m2/s2 >= 0) and t12t (s >= 0) per cell (ktc_simonin_kl_array,
 * energy.h), the kinetic parts' gas terms (2/3) t12_t/t12_x k12 and (3/5)
 * t12_t/t12_x k12 of Simonin's model in full (riser1d with a transported k
 * and `model.sourceForm simonin`); used only with o->gas_in_stresses = 1 (the
 * covariance needs the drag's 1/t12_x). k12 and t12t both NULL is
 * ktc_pl_foam_opts_array bit for bit; one NULL: KTC_EARG. Domain, errors and
 * pp as ktc_pl_foam_opts_array.
 */
int ktc_pl_foam_cov_array(const ktc_pl_params *p, const ktc_cell_props *pp,
                          const ktc_pl_foam_options *o, size_t n, const double *eps,
                          const double *T, const double *g0, const double *beta,
                          const double *k12, const double *t12t,
                          const ktc_pl_foam_fields *out, size_t *ibad);

/**
 * Simonin's eddy-particle interaction time (Simonin 1996, VKI Lecture Series
 * 1996-02; Peirano & Leckner 1998, Prog. Energy Combust. Sci. 24; as MFiX
 * 21.3.2 implements it, calc_mu_s.f GT_PDE_SIMONIN), the fluid Lagrangian
 * time seen by the particles with Csanady's (1963) crossing-trajectory
 * correction:
 *   t12_t = t_L / sqrt(1 + C_beta xi_r),  xi_r = 3 |u_r|^2 / (2 k),
 *   C_beta = 1.8 - 1.35 cos^2(theta),
 * theta the angle between the mean slip and the particle velocity (in
 * fully developed upflow both are axial: cos theta = 1, C_beta = 0.45).
 * t_L s >= 0, ur2 = |u_r|^2 m2/s2 >= 0, k m2/s2 >= 0 (k = 0: t12_t = 0),
 * |cos theta| <= 1 (KTC_EPARAM). t12t in s.
 */
int ktc_simonin_t12t(double t_L, double ur2, double k, double cos_theta, double *t12t);

/**
 * Simonin's gas-particle velocity covariance k12 = <u'_g . u'_p> (m2/s2) in
 * its local-equilibrium (algebraic) form (Simonin 1996; Peirano & Leckner
 * 1998; MFiX 21.3.2 calc_mu_s.f GT_PDE_SIMONIN), with the realizability cap:
 *   k12 = eta_r / (1 + eta_r (1 + X21)) (2 k + 3 X21 T),   k12 <= sqrt(6 k T),
 * eta_r = t12_t / t12_x, X21 = eps rho_s / (eps_g rho_g) the mass loading of
 * the cell. The cap keeps the mixture's fluctuating-energy exchange
 * dissipative: beta (2 k12 - 2 k - 3 T) <= 0 (by sqrt(6 k T) <= k + 3T/2).
 * Its source of granular energy is beta k12 and the gas k equation's particle
 * term beta (k12 - 2 k) (the same k12 in both).
 * k, T m2/s2 >= 0, eta_r >= 0, X21 >= 0 (KTC_EPARAM).
 */
int ktc_simonin_k12(double k, double T, double eta_r, double X21, double *k12);

/**
 * The kinetic theory of Cao & Ahmadi (1995, Int. J. Multiphase Flow 21, 1203)
 * for gas-solid flows with turbulence-particle interaction, in the form
 * MFiX 21.3.2 implements it (calc_mu_s.f GT_PDE_AHMADI; docs/mfix-forms.md
 * section 5), for a cell at eps, T, g0 with the gas eddy time tau_1 =
 * (3/2) C_mu k/epsilon and the relaxation time t12_x (both s):
 *   P_s     = eps rho_s T [ (1 + 4 eps g0) + (1 - e^2)/2 ]          -> *pcoeff = P_s / T
 *   f_A     = 1 / (1 + tau_1/t12_x (1 - eps/eps_max)^3)             (1 at or above eps_max)
 *   mu_s    = f_A 0.1045 (1/g0 + 3.2 eps + 12.1824 g0 eps^2) d rho_s sqrt(T)      (Pa s)
 *   kappa_s = 0.1306 rho_s d (1 + e^2) (1/g0 + 4.8 eps + 12.1184 eps^2 g0) sqrt(T) (kg/(m s);
 *             the flux of T is -kappa_s grad T)
 * (the constants as MFiX writes them: 12.1824 in mu_s, 12.1184 in kappa_s).
 * Domain: 0 < eps < 1, T >= 0, g0 > 0, d > 0, rho_s > 0, 0 < e <= 1,
 * 0 < eps_max < 1, tau_1 >= 0, t12x > 0. Any output may be NULL.
 */
int ktc_ahmadi_transport(double eps, double T, double g0, double d, double rho_s, double e, double eps_max,
                         double tau_1, double t12x, double *mu_s, double *kappa_s, double *pcoeff);

/** Cao & Ahmadi's particle pressure over T (kg/m3), eps rho_s [(1 + 4 eps g0)
 * + (1 - e^2)/2] (the P_s of ktc_ahmadi_transport). 0 < eps < 1, g0 > 0,
 * rho_s > 0, 0 < e <= 1. */
int ktc_ahmadi_pressure_coeff(double eps, double g0, double rho_s, double e, double *pcoeff);

/**
 * Cao & Ahmadi's gas-particle exchange of fluctuation energy as MFiX writes
 * it (source_granular_energy.f, KT_TYPE AHMADI): the source of granular
 * energy 2 beta k / (1 + t12_x/tau_1) (W/m3); the gas k equation's particle
 * term is 3 beta T - 2 beta k and the epsilon equation has none (C_eps3 = 0).
 * beta >= 0, k >= 0, tau_1 >= 0, t12x > 0.
 */
int ktc_ahmadi_source(double beta, double k, double tau_1, double t12x, double *S);

/**
 * Cao & Ahmadi's reduced C_mu of the gas k-epsilon model (MFiX calc_mu_g.f):
 * C_mu / (1 + t12_x/tau_1 (eps/eps_max)^3). C_mu > 0, eps >= 0, eps_max > 0,
 * tau_1 > 0, t12x >= 0.
 */
int ktc_ahmadi_cmu(double C_mu, double eps, double eps_max, double tau_1, double t12x, double *cmu);

/** MFiX's ALPHA of the Lun et al. viscosity (constant_mod.f): the factor
 * (2 + alpha)/3 = 1.2 on the shear viscosity; alpha = 1 is Lun et al.'s own. */
#define KTC_LUN1984_ALPHA_MFIX 1.6

/**
 * The kinetic theory of Lun, Savage, Jeffrey & Chepurniy (1984, J. Fluid
 * Mech. 140, 223) in the form MFiX 21.3.2 implements it for a gas-solid flow
 * (KT_TYPE LUN_1984: calc_mu_s.f GT_PDE_LUN with constant_mod.f's SWITCH = 1
 * and ALPHA; docs/mfix-forms.md section 11), for a cell at eps, T, g0 with
 * the drag coefficient beta (kg/(m3 s); beta = 0: no gas, SWITCH = 0):
 *   eta      = (1 + e)/2
 *   mu       = (5/96) d rho_s sqrt(pi T)                        (the elastic dilute viscosity)
 *   mu_b     = (256/(5 pi)) mu eps^2 g0                          (bulk viscosity, Pa s)
 *   mu*      = mu / (1 + 2 beta mu / (rho_s^2 eps^2 g0 T))       (the drag's reduction)
 *   mu_s     = (2 + alpha)/3 [ mu* / (eta (2 - eta) g0) (1 + (8/5) eta eps g0)
 *                             (1 + (8/5) eta (3 eta - 2) eps g0) + (3/5) eta mu_b ]   (Pa s)
 *   lambda_s = eta mu_b - (2/3) mu_s                             (MFiX's second viscosity)
 *   K        = 75 rho_s d sqrt(pi T) / (48 eta (41 - 33 eta))
 *   K*       = K / (1 + (6/5) beta K / (rho_s^2 eps^2 g0 T))
 *   kappa_s  = K* / g0 [ (1 + (12/5) eta eps g0)(1 + (12/5) eta^2 (4 eta - 3) eps g0)
 *                     + 64/(25 pi) (41 - 33 eta) (eta eps g0)^2 ]   (kg/(m s); flux of T -kappa_s grad T)
 * (MFiX writes mu* = rho_s eps g0 T mu / (rho_s eps g0 T + 2 beta mu/(rho_s eps)),
 * K* alike with 1.2; the same.) The pressure is the Lun form,
 * ktc_pressure_coeff(KTC_PRESSURE_LUN): eps rho_s (1 + 4 eta eps g0) T.
 * Without gas (beta = 0) and with alpha = 1 these are the Peirano-Leckner
 * (A1)-(A7) of ktc_pl_transport at 1/t12_x = 0, k12 = 0 (eta mu_b = zeta).
 * With gas, against PL at 1/t12_x = beta/(eps rho_s): the term 2/t12_x of
 * (A3) is here multiplied by eta (2 - eta); the conductivity's kinetic part is
 * PL's, but MFiX's K* also reduces the purely collisional part
 * 4 eta eps^2 rho_s g0 d sqrt(T/pi), which PL's (A6) keeps whole
 * (tests/c/test_transport.c checks these three statements).
 * T = 0 gives 0 (MFiX: mu* = K* = 0 below 1e-15).
 * Domain: 0 < eps < 1, T >= 0, g0 > 0, d > 0, rho_s > 0, 0 < e <= 1,
 * alpha >= 0, beta >= 0. Any output may be NULL.
 */
int ktc_lun1984_transport(double eps, double T, double g0, double d, double rho_s, double e, double alpha,
                          double beta, double *mu_s, double *kappa_s, double *mu_b);

/**
 * Koch & Sangani's (1999, J. Fluid Mech. 400, 229) source of granular energy
 * by the gas-particle slip, as MFiX 21.3.2 writes it with KT_TYPE LUN_1984
 * (source_granular_energy.f SOURCE_GRANULAR_ENERGY, S7_rhs, SWITCH = 1):
 *   S = 81 eps (mu_g |u_r|)^2 / (g0 d^3 rho_s sqrt(pi T))      (W/m3)
 * mu_g the laminar gas viscosity (MFiX's MU_G, not the eddy one), |u_r|^2 =
 * slip2 the squared mean slip (no 8T/pi). It is ktc_gas_source's Koch form
 * (KTC_SOURCE_KOCH, fluctuations off) with mu_eff = mu_g, divided by g0.
 * eps >= 0, g0 > 0, mu_g >= 0, d > 0, rho_s > 0, slip2 >= 0, T > 0
 * (KTC_ETEMP at T <= 0: it diverges like 1/sqrt(T)).
 */
int ktc_koch_sangani_source(double eps, double g0, double mu_g, double d, double rho_s, double slip2, double T,
                            double *S);

#ifdef __cplusplus
}
#endif
#endif /* KTC_TRANSPORT_H */
