/* The radial grid. */
#include "solver.h"

/* The radial grid for radius (half-width) R: faces r_f = R tanh(b xi)/tanh(b),
 * clustered at the wall for b > 0, cell centres, volumes (per radian, or per m
 * of depth) and face areas. The continuation in R calls it at every step; the
 * unknowns are nondimensional in r/R, so a state carries over. */
void rs_set_grid(riser_solver *s, double R)
{
    const riser_case *c = &s->c;
    const int N = s->N;
    const double b = c->grid.clustering;
    for (int f = 0; f <= N; ++f) {
        double xi = (double)f / N;
        s->mesh.rf[f] = b > 1e-6 ? R * tanh(b * xi) / tanh(b) : R * xi;
        s->mesh.af[f] = c->phys.geometry == GEOM_PIPE ? s->mesh.rf[f] : 1.0;
    }
    s->mesh.rf[N] = R;
    s->mesh.Vtot = 0;
    for (int i = 0; i < N; ++i) {
        s->mesh.rc[i] = 0.5 * (s->mesh.rf[i] + s->mesh.rf[i + 1]);
        s->mesh.vol[i] = c->phys.geometry == GEOM_PIPE
                        ? 0.5 * (s->mesh.rf[i + 1] * s->mesh.rf[i + 1] - s->mesh.rf[i] * s->mesh.rf[i])
                        : s->mesh.rf[i + 1] - s->mesh.rf[i];
        s->mesh.Vtot += s->mesh.vol[i];
    }
    s->mesh.delta_w = R - s->mesh.rc[N - 1];
}

/* Set the solver's case to c (a point of a continuation path), with its grid. */
void rs_set_case(riser_solver *s, const riser_case *c)
{
    const double R_old = s->c.phys.R;
    s->c = *c;
    s->stage.valid = 0;
    if (c->phys.R != R_old)
        rs_set_grid(s, c->phys.R);
}
