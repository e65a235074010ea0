/* The case along a continuation path: the blend of two cases in the path
 * parameter lam (strategy.c's natural steps, arclength.c's arclength along
 * the path), and the solver's case set at a point of the path. */
#include "solver.h"

static double geo(double a, double b, double lam) { return a * pow(b / a, lam); }

/* The case at lam of the path from a to b (lam may leave [0, 1] a little in an
 * arclength step: the bounded parameters are clamped). */
void rs_blend_raw(const riser_case *a, const riser_case *b, double lam, int geo_src, riser_case *out)
{
    *out = *b;
    out->e = rs_clampd(a->e + lam * (b->e - a->e), 1e-3, 1.0);
    out->Gs = geo(a->Gs, b->Gs, lam);
    out->Vs = geo(a->Vs, b->Vs, lam);
    out->phi = rs_clampd(a->phi + lam * (b->phi - a->phi), 0.0, 1.0);
    out->e_w = rs_clampd(a->e_w + lam * (b->e_w - a->e_w), 1e-3, 1.0);
    out->d = geo(a->d, b->d, lam);
    out->R = geo(a->R, b->R, lam);
    out->rho_s = geo(a->rho_s, b->rho_s, lam);
    out->rho_g = geo(a->rho_g, b->rho_g, lam);
    out->mu = geo(a->mu, b->mu, lam);
    out->eps_max = rs_clampd(a->eps_max + lam * (b->eps_max - a->eps_max), 0.05, 0.99);
    /* model terms switched off at the target fade out along the path */
    out->gas_source = a->gas_source;
    if (geo_src && a->c_source > 0.0 && b->gas_source && b->c_source > 0.0)
        out->c_source = geo(a->c_source, b->c_source, lam);
    else
        out->c_source = fmax(0.0, a->c_source + lam * ((b->gas_source ? b->c_source : 0.0) - a->c_source));
    out->conduction = a->conduction;
    out->cond_scale = fmax(0.0, a->cond_scale + lam * ((b->conduction ? b->cond_scale : 0.0) - a->cond_scale));
    out->sink_scale = rs_clampd(a->sink_scale + lam * (b->sink_scale - a->sink_scale), 0.0, 1.0);
}

void rs_blend(const riser_case *a, const riser_case *b, double lam, riser_case *out)
{
    rs_blend_raw(a, b, lam, 0, out);
    if (lam >= 1.0)
        *out = *b;
}

/* arclength along the path: the case at lam */
void rs_path_case(riser_solver *s, double lam)
{
    riser_case cb;
    rs_blend_raw(&s->arc.a, &s->arc.b, lam, s->arc.geo_src, &cb);
    rs_set_case(s, &cb);
}


int rs_evaluate_path(riser_solver *s, const double *x, double *F, double *absF, double *contrib)
{
    if (s->arc.key == 3)
        rs_path_case(s, x[s->n + 3]);
    return rs_evaluate(s, x, F, absF, contrib);
}
