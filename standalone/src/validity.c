/* Validity checks of a converged state: where the fully developed,
 * homogeneous kinetic-theory model is outside its range, or the state is
 * outside the range the project validated it on (docs/guide.md). Each check
 * gives a one-line message in engineering terms; the solve still returns its
 * result, with the warnings in summary.json and on riser1d's output. */
#include <math.h>
#include <stdio.h>

#include "ktc/regime.h"
#include "validity.h"

/* The solids fraction above which frictional (enduring-contact) stresses,
 * absent from this model, matter: a share of the packing limit. Johnson &
 * Jackson's (1987) frictional stress starts at eps_min = 0.5 for a packing of
 * 0.63-0.65 in its usual use (OpenFOAM's JohnsonJacksonFrictionalStress:
 * alphaMinFriction 0.5, alphaMax 0.62-0.63), about 80 % of packing. */
#define RISER_FRICTION_ONSET 0.8

/* The gas wall function's log layer starts at y+ = 30 (Pope 2000,
 * Turbulent Flows, sec. 7.1.4). */
#define RISER_LOG_LAYER_YPLUS 30.0

/* The range of the cases the model was validated on (docs/guide.md,
 * docs/paper-reproduction.md): the seed paper's four cases (R 27 mm, d 129
 * um glass, rho_s 2540, loading 20-33) and Tsuji et al. (1984) cases 01-03
 * (R 15.25 mm, d 200 um polystyrene, rho_s 1020, loading 1.0-4.2). */
static const struct {
    double R_lo, R_hi, d_lo, d_hi, rho_lo, rho_hi, load_lo, load_hi;
} VALIDATED = {0.01525, 0.027, 129e-6, 200e-6, 1020, 2540, 1.0, 33.4};

static double loading(const riser_case *c, double Gs) { return Gs / (c->phys.rho_g * c->op.Vs); }

static int in(double x, double lo, double hi) { return x >= lo * (1 - 1e-9) && x <= hi * (1 + 1e-9); }

unsigned riser_validity(const riser_case *c, const riser_profiles *p, int ncells, riser_result *res)
{
    unsigned v = 0;
    double vt = NAN;
    if (ktc_terminal_velocity((ktc_drag_model)c->model.drag, c->phys.rho_g, c->phys.mu, c->phys.d, c->phys.rho_s,
                              c->phys.g, &vt) == 0 &&
        c->op.Vs < vt)
        v |= RISER_VALID_TERMINAL;
    res->terminal_velocity = vt;
    int im = 0;
    for (int i = 1; i < ncells; ++i)
        if (p->eps[i] > p->eps[im])
            im = i;
    res->max_eps_over_packing = ncells > 0 ? p->eps[im] / c->phys.eps_max : NAN;
    res->r_max_eps = ncells > 0 ? p->r[im] / c->phys.R : NAN;
    if (res->max_eps_over_packing > RISER_FRICTION_ONSET)
        v |= RISER_VALID_PACKING;
    double lam = INFINITY;
    if (ktc_mean_free_path(res->mean_eps, c->phys.d, &lam) == 0 || res->mean_eps == 0.0)
        res->mfp_over_R = lam / c->phys.R;
    else
        res->mfp_over_R = NAN;
    if (res->mfp_over_R > 1.0)
        v |= RISER_VALID_FREE_PATH;
    /* Spalding's law holds at any y+; the k-l and k-epsilon wall functions
     * (k from u_tau, the log law) need the log layer */
    if (c->model.gas_wall == GASWALL_FUNCTION &&
        (c->model.eddy_model == KTC_EDDY_KL || c->model.eddy_model == KTC_EDDY_K_EPSILON) &&
        res->first_cell_yplus < RISER_LOG_LAYER_YPLUS)
        v |= RISER_VALID_LOG_LAYER;
    /* (1e-6: above the budget closure of a converged state) */
    if (res->source_over_available > 1.0 + 1e-6)
        v |= RISER_VALID_ENERGY;
    if (!in(c->phys.R, VALIDATED.R_lo, VALIDATED.R_hi) || !in(c->phys.d, VALIDATED.d_lo, VALIDATED.d_hi) ||
        !in(c->phys.rho_s, VALIDATED.rho_lo, VALIDATED.rho_hi) ||
        !in(loading(c, p->Gs), VALIDATED.load_lo, VALIDATED.load_hi))
        v |= RISER_VALID_RANGE;
    res->validity = v;
    return v;
}

const char *riser_validity_check(int k, const riser_case *c, const riser_result *r, char *buf, size_t n)
{
    static const char *const names[RISER_VALID_NCHECKS] = {"terminalVelocity", "packing", "freePath",
                                                           "logLayer", "energy", "validatedRange"};
    if (k < 0 || k >= RISER_VALID_NCHECKS)
        return NULL;
    if (buf && n)
        buf[0] = 0;
    if (!buf || !n || !(r->validity & (1u << k)))
        return names[k];
    switch (1u << k) {
    case RISER_VALID_TERMINAL:
        snprintf(buf, n,
                 "V_s = %.3g m/s is below the single-particle terminal velocity %.3g m/s (d = %.3g um, "
                 "rho_s = %.4g kg/m3): the gas cannot carry a dilute suspension; a fully developed upflow "
                 "this dense is outside the model",
                 c->op.Vs, r->terminal_velocity, 1e6 * c->phys.d, c->phys.rho_s);
        break;
    case RISER_VALID_PACKING:
        snprintf(buf, n,
                 "the solids fraction reaches %.3g (%.0f %% of packing %.3g) at r/R = %.2f: frictional "
                 "stresses, which the model lacks, matter above about %.0f %% of packing",
                 r->max_eps_over_packing * c->phys.eps_max, 100 * r->max_eps_over_packing, c->phys.eps_max,
                 r->r_max_eps, 100 * RISER_FRICTION_ONSET);
        break;
    case RISER_VALID_FREE_PATH:
        snprintf(buf, n,
                 "the particles' mean free path at the mean solids fraction %.3g is %.3g R: they cross the "
                 "pipe between collisions, where a continuum kinetic theory is outside its range%s",
                 r->mean_eps, r->mfp_over_R,
                 c->model.free_path ? " (model.freePath hrenyaSinclair bounds the kinetic stresses by R)" : "");
        break;
    case RISER_VALID_LOG_LAYER:
        snprintf(buf, n,
                 "wall.gas wallFunction with the first cell centre at y+ = %.3g, below the log layer "
                 "(y+ >= %.0f): the k-l / k-epsilon wall function does not hold on this grid; use wall.gas resolved or "
                 "fewer wall cells",
                 r->first_cell_yplus, RISER_LOG_LAYER_YPLUS);
        break;
    case RISER_VALID_ENERGY:
        snprintf(buf, n,
                 "the gas-turbulence source gives the particles' fluctuations %.3g W/m%s, %.2f times the %.3g "
                 "W/m the gas has to give (%s): this model set creates energy",
                 r->granular_gain, r->granular_gain != r->energy_source ? " net of their drag dissipation" : "",
                 r->source_over_available, r->gas_available,
                 c->model.eddy_model == KTC_EDDY_KL || c->model.eddy_model == KTC_EDDY_K_EPSILON
                     ? "the particle sink of its k equation"
                     : "drag work + gas-stress work");
        break;
    case RISER_VALID_RANGE:
        snprintf(buf, n,
                 "R = %.4g m, d = %.3g um, rho_s = %.4g kg/m3, loading G_s/(rho_g V_s) = %.3g: outside the "
                 "validated range (R %.4g-%.3g m, d %.0f-%.0f um, rho_s %.0f-%.0f kg/m3, loading %.0f-%.0f; "
                 "docs/guide.md)",
                 c->phys.R, 1e6 * c->phys.d, c->phys.rho_s, loading(c, r->Gs), VALIDATED.R_lo, VALIDATED.R_hi,
                 1e6 * VALIDATED.d_lo, 1e6 * VALIDATED.d_hi, VALIDATED.rho_lo, VALIDATED.rho_hi, VALIDATED.load_lo,
                 VALIDATED.load_hi);
        break;
    default:
        break;
    }
    return names[k];
}
