/**
 * @file radial.h
 * @brief Radial distribution functions g0(eps) (the paper's chi) and their
 *        derivatives dg0/deps.
 *
 * Models (ktc_radial_model):
 *  - KTC_RADIAL_LUN_SAVAGE: the seed paper's eq. (8), Lun & Savage (1986),
 *      g0 = (1 - eps/eps_max)^(-2.5 eps_max),
 *      dg0/deps = 2.5 (1 - eps/eps_max)^(-2.5 eps_max - 1).
 *    Domain 0 <= eps < eps_max. g0 is singular at eps_max: eps >= eps_max
 *    returns KTC_EEPS (no clipping; the caller must keep eps below eps_max,
 *    as the standalone solver does by construction).
 *  - KTC_RADIAL_FOAM_CARNAHAN_STARLING: OpenFOAM v1912 CarnahanStarling,
 *      g0 = 1/(1-eps) + 3 eps/(2 (1-eps)^2) + eps^2/(2 (1-eps)^3),
 *      g0' = 2.5/(1-eps)^2 + 4 eps/(1-eps)^3 + 1.5 eps^2/(1-eps)^4.
 *    Ignores eps_max as OpenFOAM does. Domain 0 <= eps < 1.
 *  - KTC_RADIAL_FOAM_LUN_SAVAGE: OpenFOAM v1912 LunSavage: the same formula
 *    as eq. (8), evaluated in OpenFOAM's operation order. Domain as eq. (8).
 *  - KTC_RADIAL_FOAM_SINCLAIR_JACKSON: OpenFOAM v1912 SinclairJackson,
 *      g0 = 1/(1 - cbrt(min(eps, eps_min_friction)/eps_max)),
 *      g0' = (1/(3 eps_max)) / (x - x^2)^2, x = cbrt(min(max(eps, 1e-3), eps_min_friction)/eps_max)
 *    (OpenFOAM's limiting kept exactly: g0 is frozen above eps_min_friction,
 *    g0' is evaluated at 1e-3 below eps = 1e-3). Domain eps >= 0, any size.
 *
 * All functions: eps dimensionless; g0 dimensionless; g0' dimensionless.
 * Errors: KTC_ENAN (NaN/inf input), KTC_EEPS (eps outside domain),
 * KTC_EPARAM (eps_max outside (0,1), eps_min_friction outside (0, eps_max)),
 * KTC_EMODEL (unknown model), KTC_EARG (NULL params).
 */
#ifndef KTC_RADIAL_H
#define KTC_RADIAL_H

#include <stddef.h>
#include "ktc/status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum ktc_radial_model {
    KTC_RADIAL_LUN_SAVAGE = 0,
    KTC_RADIAL_FOAM_CARNAHAN_STARLING = 1,
    KTC_RADIAL_FOAM_LUN_SAVAGE = 2,
    KTC_RADIAL_FOAM_SINCLAIR_JACKSON = 3
} ktc_radial_model;

/** Parameters of a radial distribution model. */
typedef struct ktc_radial_params {
    ktc_radial_model model;  /**< which g0 */
    double eps_max;          /**< maximum packing, (0, 1); paper: 0.645 */
    double eps_min_friction; /**< SinclairJackson freeze point, (0, eps_max) */
} ktc_radial_params;

/** Paper defaults: Lun-Savage eq. (8), eps_max = 0.645, eps_min_friction = 0.5. */
void ktc_radial_params_default(ktc_radial_params *p);

/** Check a parameter set; KTC_OK or KTC_EPARAM/KTC_EMODEL/KTC_EARG. */
int ktc_radial_params_check(const ktc_radial_params *p);

/**
 * g0 and dg0/deps at one solids fraction. g0 or dg0 may be NULL (skipped).
 */
int ktc_radial_g0(const ktc_radial_params *p, double eps, double *g0, double *dg0);

/**
 * Array form over n cells; g0 or dg0 may be NULL. On failure returns the
 * status of the first failing cell and stores its index in *ibad (if not NULL).
 * Results are bit-identical to the scalar form.
 */
int ktc_radial_g0_array(const ktc_radial_params *p, size_t n, const double *eps,
                        double *g0, double *dg0, size_t *ibad);

/** Model name ("LunSavage", "CarnahanStarling", "foamLunSavage", "SinclairJackson"). */
const char *ktc_radial_model_name(ktc_radial_model m);

/** Look up a model by name; KTC_EMODEL if unknown. */
int ktc_radial_model_from_name(const char *name, ktc_radial_model *m);

#ifdef __cplusplus
}
#endif
#endif /* KTC_RADIAL_H */
