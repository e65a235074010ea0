/* The augmentations of the riser problem that the strategies switch on: the
 * homotopy in the energy equation and the pseudo-arclength continuation's
 * parameter and row. The residual (residual.c) assembles the model's rows;
 * these functions, called after its cells and before its row scaling, turn
 * them into the augmented problem, so that the cell assembly knows neither. */
#include "solver.h"

void rs_augment_operating_point(const riser_solver *s, const double *x, double *Gs, double *Vs)
{
    *Gs = s->arc.key == 1 ? x[s->n + 3] * s->arc.p_ref : s->c.op.Gs;
    *Vs = s->arc.key == 2 ? x[s->n + 3] * s->arc.p_ref : s->c.op.Vs;
}

int rs_augment_parameter_active(const riser_solver *s) { return s->arc.key != 0; }

void rs_augment_contrib(const riser_solver *s, const double *x, double *contrib)
{
    if (!s->arc.key)
        return;
    const int nv = s->nv;
    for (int i = 0; i < s->N; ++i)
        for (int a = 0; a < nv; ++a)
            contrib[RISER_NG * i + 3] +=
                s->arc.w[nv * i + a] * s->arc.t[nv * i + a] * (x[nv * i + a] - s->arc.x0[nv * i + a]);
}

void rs_augment_rows(const riser_solver *s, const double *x, double *F, double *absF)
{
    const int n = s->n;
    if (s->arc.key) {
        for (int k = n; k < s->nt; ++k)
            F[n + 3] += s->arc.w[k] * s->arc.t[k] * (x[k] - s->arc.x0[k]);
        F[n + 3] -= s->arc.ds;
    } else {
        F[n + 3] = x[n + 3] - 1.0;
    }
    if (s->hom.theta < 1.0) {
        const double th = s->hom.theta;
        for (int i = 0; i < s->N; ++i) {
            const int r = s->nv * i + 2;
            const double hom = s->hom.wT[i] * (log(s->stage.T[i]) - s->hom.lnTref[i]);
            F[r] = th * F[r] + (1.0 - th) * hom;
            if (absF)
                absF[r] = th * absF[r] + (1.0 - th) * s->hom.wT[i];
        }
    }
}
