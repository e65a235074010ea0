/* The solution of a riser case: its profiles, its result (budgets,
 * diagnostics, validity) and the points of a branch; the types every layer
 * of the solver shares (riser.h is the solver's interface, solver.h its
 * state). */
#ifndef RISER_RESULT_H
#define RISER_RESULT_H

#include <stddef.h>

#define RISER_NG 4 /* global unknowns: dP/dz, ln P0, u_tau, continuation parameter */

/* out of memory (riser_solve's status, riser_arclength's -RISER_ENOMEM): a
 * status beyond the closures' KTC_* */
#define RISER_ENOMEM 100

typedef struct riser_profiles {
    /* per cell */
    double *r, *eps, *U, *V, *T, *Ps, *nu_s, *kappa, *mu_t, *beta, *Gr;
    double *prod, *src, *diss_coll, *diss_drag, *t12x, *t2c;
    /* regime diagnostics */
    double *t_eddy, *stokes, *re_p, *coll_ratio, *cond;
    /* k-l gas model (zero otherwise): k, its production, dissipation, particle sink */
    double *k, *k_prod, *k_diss, *k_sink;
    double *epsk; /* k-epsilon: epsilon (0 otherwise) */
    double Gs; /* the solids mass flux of the solution (kg/m2/s; G_r/G_s is relative to it) */
} riser_profiles;

typedef struct riser_result {
    int converged;
    char message[1200];    /* why it stopped, with what the solver tried */
    char reason[400];      /* a failure in one line of engineering terms ("" when converged) */
    char strategy[128];    /* newton | damped newton | pseudo-transient | continuation in e */
    int newton_iterations;
    int jacobians;
    double wall_time_s;
    double max_scaled_residual;
    double flux_error_solids, flux_error_gas; /* relative */
    double dpdz;            /* -dP/dz, Pa/m (pressure drop per length) */
    double Gs;              /* solids mass flux, kg/m2/s: the case's, or in inventory mode the one solved for */
    int inventory_iterations; /* inventory mode: flux-mode solves of the G_s iteration (0 in flux mode) */
    double P0;              /* particle pressure level, Pa */
    double u_tau;
    double mean_eps;
    double wall_shear_gas, wall_shear_solids; /* Pa */
    /* granular energy balance integrated over the cross-section, W per m of
     * riser length (pipe: the per-radian integral x 2 pi; channel: both
     * halves, per m of depth); energy_wall_flux > 0 into the suspension */
    double energy_production, energy_source, energy_diss_coll, energy_diss_drag,
        energy_wall_flux;
    /* |in - out| / (in + out), in = production + source + wall flux in, out =
     * dissipation + wall flux out (dimensionless) */
    double energy_imbalance;
    /* the relative imbalance the residual tolerance allows: tol sum_i |F_T,i|
     * / (in + out), sum over the energy equations' absolute terms (a converged
     * state has |sum_i F_T,i| <= tol sum_i |F_T,i|) */
    double energy_imbalance_bound;
    /* regime: medians and maxima over the cells, and the first-order size of
     * each term a reduced model drops (solids-mass weighted) */
    double t2c_over_t12x_median, t2c_over_t12x_max, stokes_median, stokes_max, re_p_max,
        coll_ratio_median, share_gas_in_stresses, share_collisional_viscosity, share_conduction,
        share_gas_source;
    /* k-l model: integrated k budget (W per m of pipe, as the energy terms):
     * production, dissipation, particle sink, diffusive flux into the region
     * where k is transported, and the relative imbalance with its bound */
    double k_production, k_dissipation, k_particle_sink, k_wall_flux, k_imbalance, k_imbalance_bound;
    double first_cell_yplus; /* y+ of the first cell centre, u_tau delta / nu */
    /* two-phase mechanical energy budget per unit length (W/m, as the
     * granular terms): the pressure work supplied, and where it goes: lifting
     * the solids, drag work, gas-stress work, solids shear, solids wall work.
     * Each is the discrete sum the residual implies (the momentum rows times
     * U and V), so the budget closes to the solver tolerance: mech_imbalance
     * = |supplied - spent| / (supplied + spent), mech_imbalance_bound the
     * relative imbalance the tolerance allows */
    double mech_pressure_work, mech_lifting, mech_drag_work, mech_gas_stress_work, mech_solids_shear,
        mech_solids_wall_work, mech_imbalance, mech_imbalance_bound;
    /* what the gas can pass to the particles' fluctuations (W/m): with the
     * transported k (k-l) the particle sink of the k equation, else the drag
     * work plus the gas-stress work; source_over_available = energy_source /
     * gas_available, with granular_gain for energy_source (> 1: the gas
     * source creates energy) */
    double gas_available, source_over_available;
    /* what the particles' fluctuations gain from the gas (W/m): the source;
     * with Simonin's pair (a transported k) its net, source - drag dissipation */
    double granular_gain;
    /* -dP/dz split (Pa/m): suspension weight, solids wall friction, gas wall
     * friction (they add up to dpdz: the axial momentum of the mixture) */
    double dpdz_weight, dpdz_solids_wall, dpdz_gas_wall;
    /* validity of the converged state (validity.c): RISER_VALID_* bits of the
     * checks that failed, and the numbers they compare */
    unsigned validity;
    double terminal_velocity;    /* single-particle, m/s (ktc_terminal_velocity) */
    double max_eps_over_packing; /* max eps / eps_max */
    double r_max_eps;            /* r/R where eps is largest */
    double mfp_over_R;           /* mean free path at the mean solids fraction over R */
} riser_result;

/* validity checks of a converged state (bits of riser_result.validity) */
enum {
    RISER_VALID_TERMINAL = 1u << 0,  /* V_s below the single-particle terminal velocity */
    RISER_VALID_PACKING = 1u << 1,   /* eps above RISER_FRICTION_ONSET of packing */
    RISER_VALID_FREE_PATH = 1u << 2, /* mean free path beyond R */
    RISER_VALID_LOG_LAYER = 1u << 3, /* k-l/k-epsilon wall function, first cell below y+ 30 */
    RISER_VALID_ENERGY = 1u << 4,    /* granular source above what the gas supplies */
    RISER_VALID_RANGE = 1u << 5,     /* R, d, rho_s or loading outside the validated range */
    RISER_VALID_NCHECKS = 6
};

/* predictors of a sweep: at most this many earlier solutions (riser_set_predictor) */
#define RISER_PRED_MAX 3

/* One point of a pseudo-arclength branch. */
typedef struct riser_branch_point {
    double p;          /* the parameter (G_s in kg/m2/s or V_s in m/s) */
    double dpdz;       /* -dP/dz, Pa/m */
    double mean_eps;
    double dp_ds;      /* tangent component along the parameter */
    int newton_iterations;
    int turning;       /* 1 if dp/ds changed sign since the previous point: a fold */
} riser_branch_point;

#endif
