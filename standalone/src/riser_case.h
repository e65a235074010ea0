/* The parameters of one fully developed riser case, in parts: physics,
 * operating point, model, continuation knobs, grid, solver controls and an
 * optional sweep. The solver's input; the file
 * reader that fills it is case.h. */
#ifndef RISER_RISER_CASE_H
#define RISER_RISER_CASE_H

#include "ktc/turbulence.h"

#define RISER_MAX_KEY 128 /* a dotted key, with its NUL (= DICT_MAX_KEY, checked in case.c) */

typedef enum { GEOM_PIPE = 0, GEOM_CHANNEL = 1 } geometry_kind;
typedef enum { GASWALL_RESOLVED = 0, GASWALL_FUNCTION = 1 } gas_wall_kind;
typedef enum { WALL_JOHNSON_JACKSON = 0, WALL_JENKINS_LOUGE = 1 } wall_kind;
typedef enum { SOURCE_PAPER = 0, SOURCE_KOCH = 1, SOURCE_SIMONIN = 2 } source_kind;
typedef enum { GUESS_UNIFORM_T = 0, GUESS_CORE_ANNULUS = 1 } guess_kind;
/* model.preset, in the order of its words */
typedef enum { PRESET_AS_WRITTEN = 0, PRESET_RECOMMENDED = 1, PRESET_ZR_TUNED = 2 } preset_kind;
/* model.freePath: unbounded, Hrenya & Sinclair's dilute-term bound, the whole kinetic part bounded */
typedef enum { FREE_PATH_NONE = 0, FREE_PATH_HS = 1, FREE_PATH_HS_ALL_KINETIC = 2 } free_path_kind;
typedef enum { MODE_FLUX = 0, MODE_INVENTORY = 1 } mode_kind;
typedef enum { KT_PEIRANO_LECKNER = 0, KT_AHMADI = 1, KT_LUN_1984 = 2 } kinetic_theory_kind;
/* model.kFaceDiffusivity: the k and epsilon diffusion coefficient at a face */
typedef enum { KFACE_ARITHMETIC = 0, KFACE_HARMONIC = 1 } k_face_kind;

/* the physics: the geometry, the gas, the particles and the wall */
typedef struct riser_physics {
    geometry_kind geometry;
    double R;          /* pipe radius or channel half-width, m */
    double g;          /* gravity, m/s2 */
    double rho_g, mu;  /* gas density kg/m3, viscosity Pa s */
    double d, rho_s, e, eps_max; /* particles */
    double phi, e_w;   /* Johnson-Jackson wall: specularity, particle-wall restitution */
    double mu_w;       /* particle-wall friction coefficient (wall.friction) */
} riser_physics;

/* the operating point */
typedef struct riser_operating {
    double Vs, Gs;     /* superficial gas velocity m/s, solids mass flux kg/m2/s (inventory mode: its
                        * first estimate, 0 for the built-in one) */
    mode_kind mode;    /* operating.mode: G_s given (flux) or the mean solids fraction (inventory) */
    double mean_eps_target; /* operating.meanSolidsFraction (inventory mode) */
} riser_operating;

/* the model: its choices and switches (1 = on) */
typedef struct riser_model {
    gas_wall_kind gas_wall;
    double A_plus;     /* van Driest constant */
    int drag;          /* ktc_drag_model (model.drag) */
    int filtered_drag; /* 1: Igci-Sundaresan's filtered (mesoscale) drag correction (model.filteredDrag) */
    double filter_size; /* its filter size, m (model.filterSize; 0: the pipe diameter or channel width) */
    kinetic_theory_kind
        kinetic_theory;  /* the paper's Peirano-Leckner stresses, Cao & Ahmadi's or MFiX's Lun et al. (model.kineticTheory) */
    int radial_momentum; /* 0: solids fraction uniform across the section (no radial solids
                          * momentum; the per-cell unknown is ln T and the global one the logit of
                          * that fraction instead of ln P0) */
    int gas_source, psi, collisional_stresses, collisional_dissipation, drag_dissipation,
        shear_production, conduction, drag_fluctuations, source_fluctuations;
    double c_source;
    int gas_in_stresses; /* model.gasInStresses: 1/t12_x from the drag in (A3), (A7); 0: 1/t12_x =
                          * 0, the Jenkins-Richman / Lun limit of the stresses */
    int reduced;       /* named reduced model (model.reduced; ktc/reduced.h), informational */
    int gas_weight;    /* 1: the gas weight eps_g rho_g g in the gas momentum (model.gasWeight) */
    int psi_in_source; /* 1: the source (10) uses mu_t* = psi mu_t; 0: mu_t */
    ktc_eddy_model eddy_model; /* gas eddy viscosity (model.eddyViscosity; closures-c's models) */
    wall_kind wall_model; /* particle-wall condition (wall.model) */
    int free_path;     /* free_path_kind: the kinetic stresses' mean-free-path bound over R */
    source_kind source_form; /* constant of the gas source (model.sourceForm) */
    int kl_sink;       /* 1: particle sink in the k equation (model.klParticleSink) */
    k_face_kind k_face; /* k-epsilon's face diffusion coefficient (model.kFaceDiffusivity) */
    int particle_stresses; /* 0: no solids viscosity and no solids wall shear (test aid) */
    preset_kind preset; /* the preset the defaults came from (model.preset) */
    int radial;        /* ktc_radial_model */
} riser_model;

/* the continuation's own knobs (no keys: 1 in a case; a path moves them) */
typedef struct riser_path {
    double cond_scale; /* multiplies the conductivity */
    double sink_scale; /* multiplies the k equation's particle term */
    double gas_stress_scale; /* multiplies the gas's 1/t12_x in (A3), (A7) (and with it k12's term) */
    double source_blend;     /* Simonin's source: its weight against eq. (10)'s (1 - source_blend) */
} riser_path;

/* the radial grid */
typedef struct riser_grid {
    int cells;
    double clustering;
} riser_grid;

/* the solver's controls (solver.*; Newton's travel as rs_controls) */
typedef struct riser_controls {
    double tol;
    int max_iter;
    double time_limit;
    int verbose;
    guess_kind guess;  /* prescribed T profile the homotopy starts from (solver.guess) */
    int newton_only;   /* solver.globalisation newton: no pseudo-transient, no homotopy */
    int jac_full;      /* solver.jacobian full: every finite-difference colour a whole residual */
    int jac_reuse;     /* solver.jacobianReuse: chord steps while the residual contracts */
    int grid_seq;      /* solver.gridSequencing: a cold start begins on a coarser grid */
} riser_controls;

/* an optional sweep */
typedef struct riser_sweep {
    char key[RISER_MAX_KEY];
    double from, to;
    int points;
    int log;           /* 1: logarithmic spacing */
    int arc;           /* 1: pseudo-arclength continuation (G_s or V_s) */
} riser_sweep;

typedef struct riser_case {
    riser_physics phys;
    riser_operating op;
    riser_model model;
    riser_path path;
    riser_grid grid;
    riser_controls ctl;
    riser_sweep sweep;
} riser_case;

#endif
