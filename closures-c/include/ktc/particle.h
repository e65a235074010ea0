/**
 * @file particle.h
 * @brief The particle properties shared by the closures of every family.
 *
 * Units: d m, rho_s kg/m3, e and eps_max dimensionless.
 * Domain: d > 0, rho_s > 0, 0 < e <= 1, 0 < eps_max < 1.
 */
#ifndef KTC_PARTICLE_H
#define KTC_PARTICLE_H

#ifdef __cplusplus
extern "C" {
#endif

/** A particle species (monodisperse). */
typedef struct ktc_particle {
    double d;       /**< diameter, m (> 0); paper 129e-6 */
    double rho_s;   /**< material density, kg/m3 (> 0); paper 2540 */
    double e;       /**< particle-particle restitution coefficient, (0, 1]; paper 0.98 */
    double eps_max; /**< maximum packing fraction, (0, 1); paper 0.645 */
} ktc_particle;

/** The seed paper's Table 1: d = 129 um, rho_s = 2540 kg/m3, e = 0.98, eps_max = 0.645. */
void ktc_particle_default(ktc_particle *p);

#ifdef __cplusplus
}
#endif
#endif /* KTC_PARTICLE_H */
