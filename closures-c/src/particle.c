/* The particle properties: see ktc/particle.h. */
#include "ktc/particle.h"

void ktc_particle_default(ktc_particle *p)
{
    if (!p)
        return;
    *p = (ktc_particle){129e-6, 2540.0, 0.98, 0.645};
}
