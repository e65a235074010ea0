/**
 * @file reduced.h
 * @brief The named reduced models of the seed paper's kinetic theory: one
 *        table, used by the 1D solver (model.reduced, riser1d --recommend)
 *        and meant for foam-wrapper's reducedModel.
 *
 * A reduced model drops terms of the full model (Zhang & Reese 2003, the
 * equation numbers below are the paper's); it never changes the unknowns.
 * Each entry gives
 *  - name: the word a case file uses ("jenkinsRichman");
 *  - drops: the switches it sets, as ::ktc_reduced_drop bits;
 *  - dropped: what those switches remove, in words;
 *  - estimate: the diagnostic share that sizes the dropped term (regime.h:
 *    a first-order estimate, in [0, 1], of the relative change of -dP/dz
 *    the reduced model causes);
 *  - bound_factor: the stated error bound is bound_factor x estimate
 *    (relative change of -dP/dz, dimensionless). 2: on the seven tutorial
 *    cases of the 1D solver the measured change stayed below twice the
 *    estimate (docs/reduced-models.md);
 *  - validity: where that statement was checked and where it fails.
 * Entry 0 is the full model (drops nothing). The order is stable: an entry's
 * index is the value the 1D solver stores for model.reduced.
 * No global mutable state: the table is constant.
 */
#ifndef KTC_REDUCED_H
#define KTC_REDUCED_H

#ifdef __cplusplus
extern "C" {
#endif

/** The switches a reduced model sets (bits of ktc_reduced_model.drops). */
typedef enum ktc_reduced_drop {
    KTC_REDUCED_DROP_GAS_IN_STRESSES = 1u << 0,      /**< 1/t12_x = 0 in (A3), (A7): the Jenkins-Richman / Lun limit */
    KTC_REDUCED_DROP_COLLISIONAL_STRESSES = 1u << 1, /**< collisional viscosity and conductivity (A2), (A6) */
    KTC_REDUCED_DROP_CONDUCTION = 1u << 2,           /**< conduction of T (6): each cell's own balance sets T */
    KTC_REDUCED_DROP_GAS_SOURCE = 1u << 3            /**< the gas-turbulence source of granular energy (10)-(11) */
} ktc_reduced_drop;

/** One named reduced model (see the file comment). */
typedef struct ktc_reduced_model {
    const char *name;     /**< case-file word: "full", "jenkinsRichman", ... */
    unsigned drops;       /**< ::ktc_reduced_drop bits; 0 for the full model */
    const char *dropped;  /**< what it drops, with the paper's equation numbers */
    const char *estimate; /**< the share that estimates its error, and how it is weighted ("" for full) */
    double bound_factor;  /**< stated bound on |relative change of -dP/dz| = bound_factor x estimate (0 for full) */
    const char *validity; /**< where the stated bound was checked, and where it does not hold */
} ktc_reduced_model;

/** Number of entries of the table (the full model included). */
int ktc_reduced_count(void);

/** Entry i (0 <= i < ktc_reduced_count(); 0 is the full model), or NULL for
 * i out of range. The pointer is to constant storage, valid for the life of
 * the program. */
const ktc_reduced_model *ktc_reduced_get(int i);

/** Index of the entry named name (exact, case-sensitive match), or -1 for an
 * unknown name or name NULL. */
int ktc_reduced_index(const char *name);

/** Name of the switch bit drop (a single ::ktc_reduced_drop bit):
 * "gasInStresses", "collisionalStresses", "conduction", "gasSource" (the
 * 1D solver's model.* keys of the same switches), or NULL for anything else. */
const char *ktc_reduced_drop_name(unsigned drop);

#ifdef __cplusplus
}
#endif
#endif /* KTC_REDUCED_H */
