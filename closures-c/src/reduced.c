/* The table of the named reduced models (ktc/reduced.h). */
#include "ktc/reduced.h"

#include <string.h>

/* The stated bound (twice the estimate) and where it was checked:
 * docs/reduced-models.md (scripts/reduced-models, seven tutorial cases of
 * the 1D solver). */
#define CHECKED "checked on the 1D solver's seven tutorial cases (docs/reduced-models.md)"

static const ktc_reduced_model TABLE[] = {
    {"full", 0u, "nothing", "", 0.0, "the model as published"},
    {"jenkinsRichman", KTC_REDUCED_DROP_GAS_IN_STRESSES,
     "the gas relaxation in the kinetic stresses: 1/t12_x = 0 in (A3), (A7) (Jenkins-Richman / Lun limit)",
     "gas relaxation in the stresses (A3), (A7): (2/t12_x)/(2/t12_x + B/t2_c), solids-mass weighted", 2.0,
     CHECKED "; measured change 0.1-0.24 % of -dP/dz against estimates of 1.3-31 %"},
    {"kineticStresses", KTC_REDUCED_DROP_COLLISIONAL_STRESSES,
     "the collisional viscosity and conductivity (A2), (A6); the collisional pressure stays",
     "collisional viscosity (A2): nu_c/(nu_t + nu_c), solids-mass weighted", 2.0,
     CHECKED "; measured change below 0.04 % of -dP/dz"},
    {"algebraicT", KTC_REDUCED_DROP_CONDUCTION,
     "the conduction of granular energy (6): each cell's local balance sets T",
     "conduction: its share of the granular energy balance", 2.0,
     CHECKED "; no solution where conduction matters (shares of 15-22 %): the dense wall layer collapses "
             "toward packing"},
    {"noGasSource", KTC_REDUCED_DROP_GAS_SOURCE,
     "the gas-turbulence source of granular energy (10)-(11)",
     "gas-turbulence source: its share of the energy production", 2.0,
     CHECKED "; shares of 86-93 % there: never a valid reduction in a riser"},
};
#define NTABLE ((int)(sizeof TABLE / sizeof TABLE[0]))

int ktc_reduced_count(void) { return NTABLE; }

const ktc_reduced_model *ktc_reduced_get(int i) { return i >= 0 && i < NTABLE ? &TABLE[i] : NULL; }

int ktc_reduced_index(const char *name)
{
    for (int i = 0; name && i < NTABLE; ++i)
        if (!strcmp(TABLE[i].name, name))
            return i;
    return -1;
}

const char *ktc_reduced_drop_name(unsigned drop)
{
    switch (drop) {
    case KTC_REDUCED_DROP_GAS_IN_STRESSES:
        return "gasInStresses";
    case KTC_REDUCED_DROP_COLLISIONAL_STRESSES:
        return "collisionalStresses";
    case KTC_REDUCED_DROP_CONDUCTION:
        return "conduction";
    case KTC_REDUCED_DROP_GAS_SOURCE:
        return "gasSource";
    default:
        return NULL;
    }
}
