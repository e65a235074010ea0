/* The parameters of one fully developed riser case: physics, model options,
 * grid, solver controls and an optional sweep. The solver's input; the file
 * reader that fills it is case.h. */
#ifndef RISER_RISER_CASE_H
#define RISER_RISER_CASE_H

#define RISER_MAX_KEY 128 /* a dotted key, with its NUL (= DICT_MAX_KEY, checked in case.c) */

typedef enum { GEOM_PIPE = 0, GEOM_CHANNEL = 1 } geometry_kind;
typedef enum { GASWALL_RESOLVED = 0, GASWALL_FUNCTION = 1 } gas_wall_kind;
typedef enum { EDDY_MIXING_LENGTH = 0, EDDY_REICHARDT = 1, EDDY_MIXING_LENGTH_FLOOR = 2, EDDY_KL = 3, EDDY_KEPS = 4 } eddy_kind;
typedef enum { WALL_JOHNSON_JACKSON = 0, WALL_JENKINS_LOUGE = 1 } wall_kind;
typedef enum { SOURCE_PAPER = 0, SOURCE_KOCH = 1, SOURCE_SIMONIN = 2 } source_kind;
typedef enum { GUESS_UNIFORM_T = 0, GUESS_CORE_ANNULUS = 1 } guess_kind;
typedef enum { PRESET_AS_WRITTEN = 0, PRESET_RECOMMENDED = 1 } preset_kind;
typedef enum { MODE_FLUX = 0, MODE_INVENTORY = 1 } mode_kind;
typedef enum { KT_PEIRANO_LECKNER = 0, KT_AHMADI = 1 } kinetic_theory_kind;

typedef struct riser_case {
    geometry_kind geometry;
    double R;          /* pipe radius or channel half-width, m */
    double g;          /* gravity, m/s2 */
    double rho_g, mu;  /* gas density kg/m3, viscosity Pa s */
    double d, rho_s, e, eps_max; /* particles */
    double phi, e_w;   /* Johnson-Jackson wall */
    gas_wall_kind gas_wall;
    double A_plus;     /* van Driest constant */
    double Vs, Gs;     /* superficial gas velocity m/s, solids mass flux kg/m2/s (inventory mode: its
                        * first estimate, 0 for the built-in one) */
    int mode;          /* MODE_*: operating.mode: G_s given (flux) or the mean solids fraction (inventory) */
    double mean_eps_target; /* operating.meanSolidsFraction (inventory mode) */
    int drag;          /* ktc_drag_model (model.drag) */
    int filtered_drag; /* 1: Igci-Sundaresan's filtered (mesoscale) drag correction (model.filteredDrag) */
    double filter_size; /* its filter size, m (model.filterSize; 0: the pipe diameter or channel width) */
    int kinetic_theory; /* KT_*: the paper's Peirano-Leckner stresses, or Cao & Ahmadi's (model.kineticTheory) */
    int radial_momentum; /* 0: solids fraction uniform across the section (no radial solids
                          * momentum; the per-cell unknown is ln T and the global one the logit of
                          * that fraction instead of ln P0) */
    /* model switches (1 = on) */
    int gas_source, psi, collisional_stresses, collisional_dissipation, drag_dissipation,
        shear_production, conduction, drag_fluctuations, source_fluctuations;
    double c_source;
    int jr_limit;      /* 1: 1/t12_x = 0 in (A3), (A7): Jenkins-Richman / Lun limit of the stresses */
    int reduced;       /* named reduced model (model.reduced), informational */
    double cond_scale; /* internal (continuation): multiplies the conductivity; 1 */
    double sink_scale; /* internal (continuation): multiplies the k equation's particle term; 1 */
    int gas_weight;    /* 1: the gas weight eps_g rho_g g in the gas momentum (model.gasWeight) */
    int psi_in_source; /* 1: the source (10) uses mu_t* = psi mu_t; 0: mu_t */
    int eddy_model;    /* EDDY_*: gas eddy viscosity (model.eddyViscosity) */
    int wall_model;    /* WALL_*: particle-wall condition (wall.model) */
    double mu_w;       /* particle-wall friction coefficient (wall.friction) */
    int free_path;     /* 1: kinetic stresses bounded by the mean free path over R (Hrenya-Sinclair) */
    int source_form;   /* SOURCE_*: constant of the gas source (model.sourceForm) */
    int kl_sink;       /* 1: particle sink in the k equation (model.klParticleSink) */
    int particle_stresses; /* 0: no solids viscosity and no solids wall shear (test aid) */
    int preset;        /* PRESET_*: the preset the defaults came from (model.preset) */
    int radial;        /* ktc_radial_model */
    /* grid and solver */
    int cells;
    double clustering;
    double tol;
    int max_iter;
    double time_limit;
    int verbose;
    int guess;         /* GUESS_*: prescribed T profile the homotopy starts from (solver.guess) */
    int newton_only;   /* solver.globalisation newton: no pseudo-transient, no homotopy */
    int jac_full;      /* solver.jacobian full: every finite-difference colour a whole residual */
    int jac_reuse;     /* solver.jacobianReuse: chord steps while the residual contracts */
    int grid_seq;      /* solver.gridSequencing: a cold start begins on a coarser grid */
    /* sweep (optional) */
    char sweep_key[RISER_MAX_KEY];
    double sweep_from, sweep_to;
    int sweep_points;
    int sweep_log;     /* 1: logarithmic spacing */
    int sweep_arc;     /* 1: pseudo-arclength continuation (G_s or V_s) */
} riser_case;

#endif
