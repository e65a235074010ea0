/**
 * @file particle.h
 * @brief The particle properties shared by the closures of every family.
 *
 * Units: d m, rho_s kg/m3, e and eps_max dimensionless.
 * Domain: d > 0, rho_s > 0, 0 < e <= 1, 0 < eps_max < 1.
 */
#ifndef KTC_PARTICLE_H
#define KTC_PARTICLE_H

#include <stddef.h>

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

/**
 * Per-cell particle properties of the array forms. Every *_array function
 * that depends on the particle diameter or density takes them through this
 * struct (the scalar forms keep plain double arguments). Cell i (0 <= i < n)
 * reads
 *     d[i * stride]  and  rho_s[i * stride]:
 *   stride 1: arrays of n values, one per cell (e.g. the density and
 *             diameter fields of a CFD phase, which may vary cell by cell);
 *   stride 0: one value for every cell (the address of a scalar);
 *   any other stride: every stride-th value of a longer array.
 * Where the function's parameter struct has d or rho_s members too
 * (ktc_pl_params, ktc_particle), the array forms read these from the cell
 * properties, not from the struct.
 * A member the function does not read may be NULL (each function's comment
 * names what it reads); pp NULL, or a member it reads NULL, with n > 0:
 * KTC_EARG. The values are checked cell by cell exactly as the scalar form
 * checks its arguments: the status and *ibad are those of the first cell
 * whose scalar call would fail (KTC_EDIAM for a diameter, KTC_EDENS for a
 * density, KTC_ENAN for a NaN or inf), and the results of every cell are
 * bit for bit those of the scalar form at that cell's d and rho_s.
 */
typedef struct ktc_cell_props {
    const double *d;     /**< particle diameter, m (> 0) */
    const double *rho_s; /**< particle (material) density, kg/m3 (> 0) */
    size_t stride;       /**< 1: one value per cell; 0: one value for all cells */
} ktc_cell_props;

#ifdef __cplusplus
}
#endif
#endif /* KTC_PARTICLE_H */
