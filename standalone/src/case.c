/* Case schema: every key, its type, default, range and meaning. */
#include "case.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ktc/drag.h"
#include "ktc/radial.h"
#include "ktc/turbulence.h"
#include "ktc/reduced.h"

_Static_assert(RISER_MAX_KEY == DICT_MAX_KEY, "riser_case.sweep.key holds a dictionary key");
/* model.radial's and model.drag's words are closures-c's models in their order */
_Static_assert(KTC_RADIAL_LUN_SAVAGE == 0 && KTC_RADIAL_FOAM_CARNAHAN_STARLING == 1, "model.radial's words");
_Static_assert(KTC_DRAG_WEN_YU == 0 && KTC_DRAG_GIDASPOW == 1 && KTC_DRAG_SYAMLAL_OBRIEN == 2, "model.drag's words");

/* K_TEXT: any word (a dotted key: sweep.key), stored as text */
typedef enum { K_NUM, K_INT, K_BOOL, K_WORD, K_TEXT } kind;

typedef struct key_spec {
    const char *key;
    kind type;
    const char *def;   /* NULL: required */
    double lo, hi;     /* numeric range */
    int lo_open, hi_open;
    const char *words; /* for K_WORD: allowed words, '|' separated */
    size_t offset;
    const char *help;
    const int *values; /* for K_WORD: the value stored for each word (NULL: its index) */
} key_spec;

/* model.eddyViscosity's words as closures-c's ktc_eddy_model (the one
 * enumeration of the concept) */
static const int EDDY_VALUES[] = {KTC_EDDY_MIXING_LENGTH, KTC_EDDY_REICHARDT, KTC_EDDY_MIXING_LENGTH_FLOOR, KTC_EDDY_KL,
                                  KTC_EDDY_K_EPSILON};

#define OFF(f) offsetof(riser_case, f)

static const key_spec SPEC[] = {
    {"geometry", K_WORD, "pipe", 0, 0, 0, 0, "pipe|channel", OFF(phys.geometry), "pipe (axisymmetric) or planar channel", NULL},
    {"R", K_NUM, NULL, 1e-4, 10, 0, 0, NULL, OFF(phys.R), "pipe radius or channel half-width, m", NULL},
    {"g", K_NUM, "9.81", 0, 100, 0, 0, NULL, OFF(phys.g), "gravity, m/s2", NULL},
    {"gas.rho", K_NUM, "1.2", 1e-3, 1e3, 0, 0, NULL, OFF(phys.rho_g), "gas density, kg/m3", NULL},
    {"gas.mu", K_NUM, "1.8e-5", 1e-7, 1e-1, 0, 0, NULL, OFF(phys.mu), "gas viscosity, Pa s", NULL},
    {"particles.d", K_NUM, "129e-6", 1e-6, 1e-2, 0, 0, NULL, OFF(phys.d), "particle diameter, m", NULL},
    {"particles.rho", K_NUM, "2540", 1, 2e4, 0, 0, NULL, OFF(phys.rho_s), "particle density, kg/m3", NULL},
    {"particles.e", K_NUM, "0.98", 0, 1, 1, 0, NULL, OFF(phys.e), "restitution coefficient, (0, 1]", NULL},
    {"particles.eps_max", K_NUM, "0.645", 0, 1, 1, 1, NULL, OFF(phys.eps_max), "maximum packing, (0, 1)", NULL},
    {"wall.specularity", K_NUM, "0.3", 0, 1, 0, 0, NULL, OFF(phys.phi), "Johnson-Jackson specularity, [0, 1]", NULL},
    {"wall.e_w", K_NUM, "0.9", 0, 1, 1, 0, NULL, OFF(phys.e_w), "particle-wall restitution, (0, 1]", NULL},
    {"wall.model", K_WORD, "jenkinsLouge", 0, 0, 0, 0, "johnsonJackson|jenkinsLouge", OFF(model.wall_model), "particle wall: Johnson-Jackson (specularity, e_w) or Jenkins-Louge flat frictional wall, sliding (friction, e_w)", NULL},
    {"wall.friction", K_NUM, "0.092", 0, 0.5, 0, 0, NULL, OFF(phys.mu_w), "particle-wall friction coefficient (jenkinsLouge), [0, 0.5]", NULL},
    {"wall.gas", K_WORD, "resolved", 0, 0, 0, 0, "resolved|wallFunction", OFF(model.gas_wall), "gas wall treatment", NULL},
    {"wall.A_plus", K_NUM, "26", 1, 100, 0, 0, NULL, OFF(model.A_plus), "van Driest constant (resolved wall and wallFunction)", NULL},
    {"operating.Vs", K_NUM, NULL, 0.01, 100, 0, 0, NULL, OFF(op.Vs), "superficial gas velocity, m/s", NULL},
    {"operating.Gs", K_NUM, NULL, 0, 5000, 1, 0, NULL, OFF(op.Gs), "solids mass flux, kg/m2/s (required in flux mode; inventory mode solves for it, a value given is its first estimate)", NULL},
    {"operating.mode", K_WORD, "flux", 0, 0, 0, 0, "flux|inventory", OFF(op.mode), "flux: G_s given, -dP/dz and the solids fraction solved; inventory: the mean solids fraction given, G_s and -dP/dz solved (periodic CFD and MFiX cases)", NULL},
    {"operating.meanSolidsFraction", K_NUM, "0", 0, 0.6, 0, 1, NULL, OFF(op.mean_eps_target), "mean solids fraction of the cross-section (inventory mode; required there), [0, 0.6)", NULL},
    {"model.radialMomentum", K_BOOL, "on", 0, 0, 0, 0, NULL, OFF(model.radial_momentum), "radial solids momentum (a uniform particle pressure sets the solids fraction profile); off: the solids fraction uniform across the section, its level set by G_s or the inventory (the code-to-code mode of MFiX's fully developed tutorials, MOMENTUM_X_EQ .FALSE.)", NULL},
    {"model.gasWeight", K_BOOL, "off", 0, 0, 0, 0, NULL, OFF(model.gas_weight), "the gas weight eps_g rho_g g in the gas momentum (off keeps the published results; MFiX includes it)", NULL},
    {"model.kineticTheory", K_WORD, "peiranoLeckner", 0, 0, 0, 0, "peiranoLeckner|ahmadi|lun1984", OFF(model.kinetic_theory), "particle stresses and their exchange with the gas: the paper's Peirano-Leckner (A1)-(A7), or Cao & Ahmadi (1995) as MFiX implements it (its own pressure, viscosity, conductivity and source; needs model.eddyViscosity kEpsilon), or Lun et al. (1984) as MFiX implements it (KT_TYPE LUN_1984: its viscosity and conductivity with the drag's reduction, Koch & Sangani's source)", NULL},
    {"model.filteredDrag", K_WORD, "off", 0, 0, 0, 0, "off|igciSundaresan", OFF(model.filtered_drag), "mesoscale drag correction for unresolved clusters: none, or Igci & Sundaresan (2011) with the wall correction of Igci et al. (2012)", NULL},
    {"model.filterSize", K_NUM, "0", 0, 10, 0, 0, NULL, OFF(model.filter_size), "filter size of model.filteredDrag, m (0: the pipe diameter or channel width, the largest structure a fully developed profile averages over)", NULL},
    {"model.drag", K_WORD, "wenYu", 0, 0, 0, 0, "wenYu|gidaspow|syamlalOBrien", OFF(model.drag), "drag law: Wen & Yu (1966), Gidaspow (1994: Ergun below a gas fraction of 0.8), Syamlal & O'Brien (1988)", NULL},
    {"model.gasSource", K_BOOL, "on", 0, 0, 0, 0, NULL, OFF(model.gas_source), "gas-turbulence energy source (10)-(11)", NULL},
    {"model.psi", K_BOOL, "off", 0, 0, 0, 0, NULL, OFF(model.psi), "turbulence modulation psi (13)", NULL},
    {"model.psiInSource", K_BOOL, "on", 0, 0, 0, 0, NULL, OFF(model.psi_in_source), "the source (10) uses the psi-reduced eddy viscosity", NULL},
    {"model.collisionalStresses", K_BOOL, "on", 0, 0, 0, 0, NULL, OFF(model.collisional_stresses), "collisional pressure, viscosity, conductivity", NULL},
    {"model.collisionalDissipation", K_BOOL, "on", 0, 0, 0, 0, NULL, OFF(model.collisional_dissipation), "inelastic dissipation (7)", NULL},
    {"model.dragDissipation", K_BOOL, "on", 0, 0, 0, 0, NULL, OFF(model.drag_dissipation), "drag dissipation 3 beta T", NULL},
    {"model.shearProduction", K_BOOL, "on", 0, 0, 0, 0, NULL, OFF(model.shear_production), "shear production of T", NULL},
    {"model.conduction", K_BOOL, "on", 0, 0, 0, 0, NULL, OFF(model.conduction), "conduction of T (6)", NULL},
    {"model.dragFluctuations", K_BOOL, "on", 0, 0, 0, 0, NULL, OFF(model.drag_fluctuations), "|u_r| = sqrt((U-V)^2 + 8T/pi) in the drag", NULL},
    {"model.sourceFluctuations", K_BOOL, "on", 0, 0, 0, 0, NULL, OFF(model.source_fluctuations), "8T/pi term of (11) in the source", NULL},
    {"model.gasInStresses", K_BOOL, "on", 0, 0, 0, 0, NULL, OFF(model.gas_in_stresses), "1/t12_x from the drag in (A3), (A7); off: Jenkins-Richman / Lun limit", NULL},
    {"model.reduced", K_WORD, "full", 0, 0, 0, 0, "full|jenkinsRichman|kineticStresses|algebraicT|noGasSource", OFF(model.reduced), "named reduced model (sets the switches, see docs)", NULL},
    {"model.cSource", K_NUM, "1", 0, 100, 0, 0, NULL, OFF(model.c_source), "multiplier of the paper's source constant", NULL},
    {"model.eddyViscosity", K_WORD, "mixingLengthFloor", 0, 0, 0, 0, "mixingLength|reichardt|mixingLengthFloor|kl|kEpsilon", OFF(model.eddy_model), "gas eddy viscosity: Nikuradse mixing length, Reichardt (u_tau), mixing length with Reichardt floor, one-equation k-l, standard k-epsilon with wall functions (Launder-Spalding; needs wall.gas wallFunction)", EDDY_VALUES},
    {"model.klParticleSink", K_BOOL, "on", 0, 0, 0, 0, NULL, OFF(model.kl_sink), "particle sink 2 beta k/(1+eta) in the k equation (kl)", NULL},
    {"model.kFaceDiffusivity", K_WORD, "arithmetic", 0, 0, 0, 0, "arithmetic|harmonic", OFF(model.k_face), "k-epsilon's k and epsilon diffusion coefficient at a face: (1 - eps) (mu_g + mu_t/sigma) with mu_t from the arithmetic means of the two cells' k and epsilon; or the harmonic mean of the two cells' (1 - eps) (mu_g + mu_t/sigma), each with its own cell's mu_t, as MFiX 21.3.2 writes it (conv_dif_phi.f; a discretisation choice for code-to-code comparison; needs model.eddyViscosity kEpsilon)", NULL},
    {"model.freePath", K_WORD, "hrenyaSinclair", 0, 0, 0, 0, "unbounded|hrenyaSinclair|hrenyaSinclairAllKinetic", OFF(model.free_path), "kinetic stresses: as (A3), (A7); bounded by the mean free path over R as Hrenya & Sinclair (1997) (their dilute term divided by 1 + lambda_mfp/R); or the whole kinetic nu_t and kappa_t so divided (the zhangReese2003Tuned form)", NULL},
    {"model.sourceForm", K_WORD, "simonin", 0, 0, 0, 0, "paper|koch|simonin", OFF(model.source_form), "gas source beta <u'.v'>: eq. (10) as printed, its Koch (9) limit (paper / (2 sqrt(pi))), or Simonin's beta k12", NULL},
    {"model.particleStresses", K_BOOL, "on", 0, 0, 0, 0, NULL, OFF(model.particle_stresses), "solids viscosity and solids wall shear (off: test of the drag-weight limit)", NULL},
    {"model.preset", K_WORD, "recommended", 0, 0, 0, 0, "asWritten|recommended|zhangReese2003Tuned", OFF(model.preset), "defaults of the model keys: the paper as written; the recommended, energy-consistent set (Simonin's gas-particle covariance as the source); or the earlier default, whose paper source creates energy (docs/paper-reproduction.md, docs/energy-study.md)", NULL},
    {"model.radial", K_WORD, "LunSavage", 0, 0, 0, 0, "LunSavage|CarnahanStarling", OFF(model.radial), "radial distribution", NULL},
    {"grid.cells", K_INT, "200", 4, 100000, 0, 0, NULL, OFF(grid.cells), "radial cells", NULL},
    {"grid.clustering", K_NUM, "3", 0, 8, 0, 0, NULL, OFF(grid.clustering), "tanh wall clustering (0 = uniform)", NULL},
    {"solver.tolerance", K_NUM, "1e-9", 1e-14, 1e-2, 0, 0, NULL, OFF(ctl.tol), "max scaled residual and flux error", NULL},
    {"solver.maxIterations", K_INT, "200", 1, 100000, 0, 0, NULL, OFF(ctl.max_iter), "Newton iterations per stage", NULL},
    {"solver.timeLimit", K_NUM, "30", 0.01, 86400, 0, 0, NULL, OFF(ctl.time_limit), "wall-time limit per solve, s", NULL},
    {"solver.globalisation", K_WORD, "auto", 0, 0, 0, 0, "auto|newton", OFF(ctl.newton_only), "auto: damped Newton, pseudo-transient, homotopy; newton: damped Newton only", NULL},
    {"solver.jacobian", K_WORD, "local", 0, 0, 0, 0, "local|full", OFF(ctl.jac_full), "finite-difference Jacobian: closures re-evaluated only in the cells a perturbation reaches, or the whole residual per colour (the reference; the same matrix)", NULL},
    {"solver.jacobianReuse", K_BOOL, "on", 0, 0, 0, 0, NULL, OFF(ctl.jac_reuse), "Newton mode: keep the factorised Jacobian while each step at least halves the residual (chord steps)", NULL},
    {"solver.gridSequencing", K_BOOL, "on", 0, 0, 0, 0, NULL, OFF(ctl.grid_seq), "cold start on 100 cells or more: solve on a quarter of the cells first and start Newton from its interpolation (off: the strategy from the built-in guess directly)", NULL},
    {"solver.guess", K_WORD, "uniformT", 0, 0, 0, 0, "uniformT|coreAnnulus", OFF(ctl.guess), "temperature profile the homotopy starts from (branch search)", NULL},
    {"solver.verbose", K_BOOL, "off", 0, 0, 0, 0, NULL, OFF(ctl.verbose), "print Newton history", NULL},
    {"sweep.key", K_TEXT, "none", 0, 0, 0, 0, NULL, OFF(sweep.key), "dotted key to sweep (sweep mode)", NULL},
    {"sweep.from", K_NUM, "0", -1e9, 1e9, 0, 0, NULL, OFF(sweep.from), "first value", NULL},
    {"sweep.to", K_NUM, "0", -1e9, 1e9, 0, 0, NULL, OFF(sweep.to), "last value", NULL},
    {"sweep.spacing", K_WORD, "linear", 0, 0, 0, 0, "linear|log", OFF(sweep.log), "spacing of the sweep values", NULL},
    {"sweep.method", K_WORD, "natural", 0, 0, 0, 0, "natural|arclength", OFF(sweep.arc), "natural-parameter steps, or pseudo-arclength (operating.Gs or operating.Vs; finds turning points)", NULL},
    {"sweep.points", K_INT, "10", 1, 100000, 0, 0, NULL, OFF(sweep.points), "number of points", NULL},
};
#define NSPEC (sizeof SPEC / sizeof SPEC[0])

/* The schema's defaults are those of the default preset, model.preset
 * recommended (the choice and its sources: docs/paper-reproduction.md and
 * docs/energy-study.md), so that what --keys, ktc.keys() and Case.get() list
 * is what a solve uses. The other presets change some of these defaults (keys
 * given in the case file or on the command line still win): asWritten back to
 * the paper as written, zhangReese2003Tuned to the earlier default (the
 * paper's source, which gives the particles more energy than the gas has). */
typedef struct preset_value {
    int preset;
    const char *key, *value;
} preset_value;
static const preset_value PRESET_VALUES[] = {
    {PRESET_AS_WRITTEN, "model.eddyViscosity", "mixingLength"},
    {PRESET_AS_WRITTEN, "model.psi", "on"},
    {PRESET_AS_WRITTEN, "wall.model", "johnsonJackson"},
    {PRESET_AS_WRITTEN, "model.freePath", "unbounded"},
    {PRESET_AS_WRITTEN, "model.sourceForm", "paper"},
    {PRESET_ZR_TUNED, "model.freePath", "hrenyaSinclairAllKinetic"},
    {PRESET_ZR_TUNED, "model.sourceForm", "paper"},
};
#define NPRESET_VALUES (sizeof PRESET_VALUES / sizeof PRESET_VALUES[0])

/* the position of v in the '|'-separated list words; -1 if absent */
static int word_index(const char *words, const char *v)
{
    int idx = 0;
    const size_t vl = strlen(v);
    for (const char *w = words; w && *w; ++idx) {
        const char *bar = strchr(w, '|');
        const size_t wl = bar ? (size_t)(bar - w) : strlen(w);
        if (wl == vl && !strncmp(w, v, wl))
            return idx;
        w = bar ? bar + 1 : NULL;
    }
    return -1;
}

static const char *preset_default(int preset, const key_spec *s)
{
    for (size_t i = 0; i < NPRESET_VALUES; ++i)
        if (PRESET_VALUES[i].preset == preset && !strcmp(PRESET_VALUES[i].key, s->key))
            return PRESET_VALUES[i].value;
    return s->def;
}

/* 1 if some preset changes the default of key s */
static int preset_sets(const key_spec *s)
{
    for (size_t i = 0; i < NPRESET_VALUES; ++i)
        if (!strcmp(PRESET_VALUES[i].key, s->key))
            return 1;
    return 0;
}

static size_t lev(const char *a, const char *b)
{
    size_t la = strlen(a), lb = strlen(b);
    if (la > 63 || lb > 63)
        return 99;
    size_t prev[64], cur[64];
    for (size_t j = 0; j <= lb; ++j)
        prev[j] = j;
    for (size_t i = 1; i <= la; ++i) {
        cur[0] = i;
        for (size_t j = 1; j <= lb; ++j) {
            size_t c = prev[j - 1] + (a[i - 1] != b[j - 1]);
            if (prev[j] + 1 < c)
                c = prev[j] + 1;
            if (cur[j - 1] + 1 < c)
                c = cur[j - 1] + 1;
            cur[j] = c;
        }
        memcpy(prev, cur, (lb + 1) * sizeof(size_t));
    }
    return prev[lb];
}

static void where(char *buf, size_t n, const dict *d, const dict_entry *e)
{
    if (e && e->line > 0)
        snprintf(buf, n, "%s:%d", d->file, e->line);
    else if (e)
        snprintf(buf, n, "command line");
    else
        snprintf(buf, n, "%s", d->file);
}

static void range_text(char *buf, size_t n, const key_spec *s)
{
    snprintf(buf, n, "%c%g, %g%c", s->lo_open ? '(' : '[', s->lo, s->hi, s->hi_open ? ')' : ']');
}

static int set_value(riser_case *c, const key_spec *s, const char *v, const char *loc, char *err,
                     size_t errlen)
{
    char *p = (char *)c + s->offset;
    char rng[96];
    switch (s->type) {
    case K_NUM:
    case K_INT: {
        char *end;
        double x = strtod(v, &end);
        if (end == v || *end) {
            snprintf(err, errlen, "%s: key '%s' = '%s' is not a number (%s)", loc, s->key, v, s->help);
            return -1;
        }
        /* (the range's text only for a message: formatting it for every key
         * would double the cost of setting one) */
        if (!isfinite(x) || x < s->lo || x > s->hi || (s->lo_open && x == s->lo) ||
            (s->hi_open && x == s->hi)) {
            range_text(rng, sizeof rng, s);
            snprintf(err, errlen, "%s: key '%s' = %s outside the allowed range %s (%s)", loc, s->key,
                     v, rng, s->help);
            return -1;
        }
        if (s->type == K_INT) {
            if (x != floor(x)) {
                range_text(rng, sizeof rng, s);
                snprintf(err, errlen, "%s: key '%s' = %s must be an integer in %s", loc, s->key, v, rng);
                return -1;
            }
            *(int *)p = (int)x;
        } else {
            *(double *)p = x;
        }
        return 0;
    }
    case K_BOOL:
        if (!strcmp(v, "on") || !strcmp(v, "true") || !strcmp(v, "yes") || !strcmp(v, "1"))
            *(int *)p = 1;
        else if (!strcmp(v, "off") || !strcmp(v, "false") || !strcmp(v, "no") || !strcmp(v, "0"))
            *(int *)p = 0;
        else {
            snprintf(err, errlen, "%s: key '%s' = '%s' must be on or off (%s)", loc, s->key, v, s->help);
            return -1;
        }
        return 0;
    case K_TEXT:
        snprintf((char *)p, RISER_MAX_KEY, "%s", v);
        return 0;
    case K_WORD:
        {
            const int idx = word_index(s->words, v);
            if (idx >= 0) {
                *(int *)p = s->values ? s->values[idx] : idx;
                return 0;
            }
            snprintf(err, errlen, "%s: key '%s' = '%s' is not one of %s", loc, s->key, v, s->words);
            return -1;
        }
    }
    return -1;
}

/* Every key of the schema from d, or its default (the preset's): the preset
 * first (it changes the defaults of the other keys), G_s required in flux
 * mode only. 0 or -1 with the message (file:line of the entry). */
static int set_keys(riser_case *c, dict *d, char *err, size_t errlen)
{
    char loc[600];
    for (size_t i = 0; i < NSPEC; ++i) {
        const key_spec *s = &SPEC[i];
        if (strcmp(s->key, "model.preset"))
            continue;
        dict_entry *e = dict_find(d, s->key);
        where(loc, sizeof loc, d, e);
        if (set_value(c, s, e ? e->value : s->def, e ? loc : "default", err, errlen))
            return -1;
    }
    const int preset = c->model.preset;
    const dict_entry *me = dict_find(d, "operating.mode");
    const int inventory = me && !strcmp(me->value, "inventory");
    for (size_t i = 0; i < NSPEC; ++i) {
        const key_spec *s = &SPEC[i];
        dict_entry *e = dict_find(d, s->key);
        if (!e) {
            const char *def = preset_default(preset, s);
            if (!def && inventory && !strcmp(s->key, "operating.Gs")) {
                c->op.Gs = 0.0; /* solved for; 0: the built-in first estimate */
                continue;
            }
            if (!def) {
                snprintf(err, errlen, "%s: missing required key '%s' (%s)", d->file, s->key, s->help);
                return -1;
            }
            if (set_value(c, s, def, "default", err, errlen))
                return -1;
            continue;
        }
        e->used = 1;
        if (set_value(c, s, e->value, "", err, errlen)) {
            /* the message again with its file:line (formatted only for a message) */
            where(loc, sizeof loc, d, e);
            set_value(c, s, e->value, loc, err, errlen);
            return -1;
        }
    }
    return 0;
}

/* an entry of d that is no key of the schema: -1 with a did-you-mean message */
static int unknown_entries(dict *d, char *err, size_t errlen)
{
    char loc[600];
    for (size_t i = 0; i < d->n; ++i) {
        if (d->e[i].used)
            continue;
        size_t best = 99, bi = 0;
        for (size_t j = 0; j < NSPEC; ++j) {
            size_t l = lev(d->e[i].key, SPEC[j].key);
            if (l < best) {
                best = l;
                bi = j;
            }
        }
        where(loc, sizeof loc, d, &d->e[i]);
        if (best <= 3)
            snprintf(err, errlen, "%s: unknown key '%s' (did you mean '%s'?)", loc, d->e[i].key,
                     SPEC[bi].key);
        else
            snprintf(err, errlen, "%s: unknown key '%s' (riser1d --keys lists the valid keys)", loc,
                     d->e[i].key);
        return -1;
    }
    return 0;
}

int case_check_rules(const riser_case *c, const char *file, char *err, size_t errlen)
{
    if (c->op.mode == MODE_INVENTORY && !(c->op.mean_eps_target > 0.0)) {
        snprintf(err, errlen, "%s: operating.mode inventory needs operating.meanSolidsFraction in (0, 0.6) "
                 "(the mean solids fraction to hold)", file);
        return -1;
    }
    if (c->op.mode == MODE_INVENTORY && c->op.mean_eps_target >= c->phys.eps_max) {
        snprintf(err, errlen, "%s: operating.meanSolidsFraction = %g must be below particles.eps_max = %g", file,
                 c->op.mean_eps_target, c->phys.eps_max);
        return -1;
    }
    if (c->model.eddy_model == KTC_EDDY_K_EPSILON && c->model.gas_wall != GASWALL_FUNCTION) {
        snprintf(err, errlen, "%s: model.eddyViscosity kEpsilon needs wall.gas wallFunction (its wall functions; "
                 "a low-Reynolds form for the resolved wall is not implemented)", file);
        return -1;
    }
    if (c->model.kinetic_theory == KT_AHMADI && c->model.eddy_model != KTC_EDDY_K_EPSILON) {
        snprintf(err, errlen, "%s: model.kineticTheory ahmadi needs model.eddyViscosity kEpsilon (its gas eddy time "
                 "3/2 C_mu k/epsilon)", file);
        return -1;
    }
    if (c->model.k_face == KFACE_HARMONIC && c->model.eddy_model != KTC_EDDY_K_EPSILON) {
        snprintf(err, errlen, "%s: model.kFaceDiffusivity harmonic needs model.eddyViscosity kEpsilon (the face "
                 "form of its k and epsilon equations)", file);
        return -1;
    }
    if (strcmp(c->sweep.key, "none")) {
        int ok = 0;
        for (size_t j = 0; j < NSPEC; ++j)
            if (!strcmp(SPEC[j].key, c->sweep.key) && SPEC[j].type == K_NUM)
                ok = 1;
        if (!ok) {
            snprintf(err, errlen, "%s: sweep.key '%s' is not a numeric case key", file, c->sweep.key);
            return -1;
        }
    }
    return 0;
}

/* the switches of the named reduced model: closures-c's table (ktc/reduced.h),
 * whose order is the order of model.reduced's words */
static void apply_reduced(riser_case *c)
{
    const ktc_reduced_model *red = ktc_reduced_get(c->model.reduced);
    const unsigned drops = red ? red->drops : 0u;
    if (drops & KTC_REDUCED_DROP_GAS_IN_STRESSES)
        c->model.gas_in_stresses = 0;
    if (drops & KTC_REDUCED_DROP_COLLISIONAL_STRESSES)
        c->model.collisional_stresses = 0;
    if (drops & KTC_REDUCED_DROP_CONDUCTION)
        c->model.conduction = 0;
    if (drops & KTC_REDUCED_DROP_GAS_SOURCE)
        c->model.gas_source = 0;
}

int case_from_dict(riser_case *c, dict *d, char *err, size_t errlen)
{
    memset(c, 0, sizeof *c);
    if (set_keys(c, d, err, errlen) || unknown_entries(d, err, errlen))
        return -1;
    c->path.cond_scale = 1.0;
    c->path.sink_scale = 1.0;
    c->path.gas_stress_scale = 1.0;
    c->path.source_blend = 1.0;
    apply_reduced(c);
    return case_check_rules(c, d->file, err, errlen);
}

int case_set_number(riser_case *c, const char *key, double v, char *err, size_t errlen)
{
    for (size_t j = 0; j < NSPEC; ++j)
        if (!strcmp(SPEC[j].key, key) && SPEC[j].type == K_NUM) {
            char buf[64];
            snprintf(buf, sizeof buf, "%.17g", v);
            return set_value(c, &SPEC[j], buf, "sweep", err, errlen);
        }
    snprintf(err, errlen, "sweep: '%s' is not a numeric key", key);
    return -1;
}

size_t case_key_count(void) { return NSPEC; }

int case_key_info(size_t i, const char **key, const char **type, const char **def, char *range, size_t rangelen,
                  const char **help)
{
    if (i >= NSPEC)
        return -1;
    const key_spec *s = &SPEC[i];
    if (key)
        *key = s->key;
    if (type)
        *type = s->type == K_NUM ? "number" : s->type == K_INT ? "int" : s->type == K_BOOL ? "bool" : "word";
    if (def)
        *def = s->def;
    if (help)
        *help = s->help;
    if (range && rangelen) {
        range[0] = 0;
        if (s->type == K_NUM || s->type == K_INT)
            range_text(range, rangelen, s);
        else if (s->type == K_WORD && s->words)
            snprintf(range, rangelen, "%s", s->words);
        else if (s->type == K_BOOL)
            snprintf(range, rangelen, "on|off");
    }
    return 0;
}

int case_preset_index(const char *preset)
{
    if (!preset)
        return PRESET_RECOMMENDED;
    for (size_t j = 0; j < NSPEC; ++j)
        if (!strcmp(SPEC[j].key, "model.preset"))
            return word_index(SPEC[j].words, preset);
    return -1;
}

const char *case_key_default(size_t i, const char *preset)
{
    const int p = case_preset_index(preset);
    if (i >= NSPEC || p < 0)
        return NULL;
    return preset_default(p, &SPEC[i]);
}

int case_key_preset_set(size_t i)
{
    return i < NSPEC && preset_sets(&SPEC[i]);
}

const char *case_word(const riser_case *c, const char *key, char *buf, size_t n)
{
    snprintf(buf, n, "?");
    for (size_t j = 0; j < NSPEC; ++j) {
        const key_spec *s = &SPEC[j];
        if (strcmp(s->key, key) || s->type != K_WORD || !s->words)
            continue;
        const int val = *(const int *)((const char *)c + s->offset);
        const char *w = s->words;
        for (int i = 0; w; ++i) {
            const char *bar = strchr(w, '|');
            const int len = bar ? (int)(bar - w) : (int)strlen(w);
            if ((s->values ? s->values[i] : i) == val) {
                snprintf(buf, n, "%.*s", len, w);
                break;
            }
            w = bar ? bar + 1 : NULL;
        }
    }
    return buf;
}

/* (Below: for the library API's one-key updates, ktcriser.c.) */

/* The message of case_from_dict for an unknown key given on the command
 * line: with the nearest schema key when it is within 3 edits. */
static void unknown_key_message(const char *key, char *err, size_t errlen)
{
    size_t best = 99, bi = 0;
    for (size_t j = 0; j < NSPEC; ++j) {
        size_t l = lev(key, SPEC[j].key);
        if (l < best) {
            best = l;
            bi = j;
        }
    }
    if (best <= 3)
        snprintf(err, errlen, "command line: unknown key '%s' (did you mean '%s'?)", key, SPEC[bi].key);
    else
        snprintf(err, errlen, "command line: unknown key '%s' (riser1d --keys lists the valid keys)", key);
}

int case_check_entry(const char *key, const char *value, char *err, size_t errlen)
{
    for (size_t j = 0; j < NSPEC; ++j) {
        if (strcmp(SPEC[j].key, key))
            continue;
        riser_case scratch; /* set_value writes the field; only its verdict is wanted */
        memset(&scratch, 0, sizeof scratch);
        if (set_value(&scratch, &SPEC[j], value, "command line", err, errlen))
            return -1;
        if (!strcmp(key, "sweep.key") && strcmp(value, "none")) {
            for (size_t k = 0; k < NSPEC; ++k)
                if (!strcmp(SPEC[k].key, value) && SPEC[k].type == K_NUM)
                    return 0;
            snprintf(err, errlen, "case: sweep.key '%s' is not a numeric case key", value);
            return -1;
        }
        return 0;
    }
    unknown_key_message(key, err, errlen);
    return -1;
}

int case_check_number(const char *key, double v, char *err, size_t errlen)
{
    for (size_t j = 0; j < NSPEC; ++j) {
        const key_spec *s = &SPEC[j];
        if (strcmp(s->key, key))
            continue;
        if (s->type != K_NUM && s->type != K_INT)
            return 1;
        char text[64], rng[96];
        /* the value's text only for a message, as set_value shows it */
        if (!isfinite(v) || v < s->lo || v > s->hi || (s->lo_open && v == s->lo) || (s->hi_open && v == s->hi)) {
            snprintf(text, sizeof text, "%.17g", v);
            range_text(rng, sizeof rng, s);
            snprintf(err, errlen, "command line: key '%s' = %s outside the allowed range %s (%s)", s->key, text, rng,
                     s->help);
            return -1;
        }
        if (s->type == K_INT && v != floor(v)) {
            snprintf(text, sizeof text, "%.17g", v);
            range_text(rng, sizeof rng, s);
            snprintf(err, errlen, "command line: key '%s' = %s must be an integer in %s", s->key, text, rng);
            return -1;
        }
        return 0;
    }
    unknown_key_message(key, err, errlen);
    return -1;
}
