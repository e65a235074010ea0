/**
 * @file pressure.h
 * @brief Particle (granular) pressure P_s = coeff(eps) * T and its derivatives.
 *
 * Models (ktc_pressure_model):
 *  - KTC_PRESSURE_LUN: the seed paper's eq. (4), Lun et al. (1984); identical
 *    to OpenFOAM v1912's granularPressureModel Lun:
 *      coeff = rho_s eps (1 + 2 (1+e) eps g0)                    [kg/m3]
 *      dcoeff/deps = rho_s (1 + (1+e) eps (4 g0 + 2 g0' eps))
 *  - KTC_PRESSURE_SYAMLAL_ROGERS_OBRIEN: OpenFOAM v1912 SyamlalRogersOBrien
 *    (collisional part only, no kinetic term):
 *      coeff = 2 rho_s (1+e) eps^2 g0
 *      dcoeff/deps = rho_s eps (1+e) (4 g0 + 2 g0' eps)
 * g0 and g0' = dg0/deps come from radial.h, so the derivative is the total
 * derivative along the chosen radial model.
 *
 * Units: rho_s kg/m3, T m2/s2, P_s Pa, dP_s/deps Pa, dP_s/dT kg/m3.
 * Domain: 0 <= eps < 1, g0 >= 1 finite, rho_s > 0, 0 < e <= 1, T >= 0.
 * Errors: KTC_ENAN, KTC_EEPS, KTC_EPARAM (g0 < 1 or g0' < 0), KTC_EDENS,
 * KTC_EREST, KTC_ETEMP, KTC_EMODEL, KTC_EARG.
 */
#ifndef KTC_PRESSURE_H
#define KTC_PRESSURE_H

#include <stddef.h>
#include "ktc/radial.h"
#include "ktc/status.h"
#include "ktc/particle.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum ktc_pressure_model {
    KTC_PRESSURE_LUN = 0,
    KTC_PRESSURE_SYAMLAL_ROGERS_OBRIEN = 1
} ktc_pressure_model;

/** Pressure coefficient and its eps-derivative; coeff or dcoeff may be NULL.
 *  g0p may be anything finite when dcoeff is NULL. */
int ktc_pressure_coeff(ktc_pressure_model m, double eps, double g0, double g0p, double rho_s,
                       double e, double *coeff, double *dcoeff);

/** Array form; g0p may be NULL only when dcoeff is NULL. Bit-identical to the scalar form.
 * Array form: rho_s from pp per cell (ktc_cell_props, particle.h); the
 * other arguments shared. Results bit for bit the scalar form's at each cell;
 * errors as the scalar form at the first failing cell (*ibad); pp NULL, or
 * one of its arrays read NULL, with n > 0: KTC_EARG.
 */
int ktc_pressure_coeff_array(ktc_pressure_model m, size_t n, const double *eps, const double *g0,
                             const double *g0p, const ktc_cell_props *pp, double e, double *coeff,
                             double *dcoeff, size_t *ibad);

/**
 * Paper eq. (4) with a radial model: P_s, dP_s/deps (at fixed T) and
 * dP_s/dT (at fixed eps). Any output may be NULL.
 * Domain as ktc_radial_g0 for eps, T >= 0.
 */
int ktc_particle_pressure(const ktc_radial_params *rp, double eps, double T, double rho_s, double e,
                          double *Ps, double *dPs_deps, double *dPs_dT);

/** Array form of ktc_particle_pressure.
 * Array form: rho_s from pp per cell (ktc_cell_props, particle.h); the
 * other arguments shared. Results bit for bit the scalar form's at each cell;
 * errors as the scalar form at the first failing cell (*ibad); pp NULL, or
 * one of its arrays read NULL, with n > 0: KTC_EARG.
 */
int ktc_particle_pressure_array(const ktc_radial_params *rp, size_t n, const double *eps,
                                const double *T, const ktc_cell_props *pp, double e, double *Ps,
                                double *dPs_deps, double *dPs_dT, size_t *ibad);

/** "Lun" or "SyamlalRogersOBrien". */
const char *ktc_pressure_model_name(ktc_pressure_model m);
int ktc_pressure_model_from_name(const char *name, ktc_pressure_model *m);

#ifdef __cplusplus
}
#endif
#endif /* KTC_PRESSURE_H */
