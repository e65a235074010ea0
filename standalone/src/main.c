/* riser1d: fully developed gas-solid flow in a vertical pipe or channel.
 *   riser1d CASE_DIR [key=value ...]      solve the case in CASE_DIR/riserDict
 *   riser1d --sweep CASE_DIR [key=value]  sweep sweep.key with continuation
 *   riser1d --recommend CASE_DIR [...]    solve, print regime diagnostics, recommend a reduced model
 *   riser1d --keys                        list every key, default and range */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "ktc/ktc.h"
#include "ktcriser_internal.h"
#include "numfmt.h"

static int write_atomic(const char *dir, const char *name, const char *tmpl_suffix,
                        int (*writer)(FILE *, void *), void *ctx, char *err, size_t errlen)
{
    char path[1200], tmp[1300];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    snprintf(tmp, sizeof tmp, "%s/.%s.%s%ld", dir, name, tmpl_suffix, (long)getpid());
    FILE *f = fopen(tmp, "w");
    if (!f) {
        snprintf(err, errlen, "%.900s: cannot write (%s)", tmp, strerror(errno));
        return -1;
    }
    int rc = writer(f, ctx);
    if (fclose(f) != 0)
        rc = -1;
    if (rc || rename(tmp, path) != 0) {
        remove(tmp);
        snprintf(err, errlen, "%.900s: write failed", path);
        return -1;
    }
    return 0;
}

typedef struct out_ctx {
    const riser_case *c;
    const riser_result *r;
    const ktc_riser *s;
    int n;
} out_ctx;

/* profiles.csv: every column of the library's profile table */
static int write_profiles(FILE *f, void *v)
{
    const out_ctx *o = v;
    const int nc = ktc_riser_profile_count(), n = o->n;
    double *cols = malloc((size_t)nc * (size_t)n * sizeof(double));
    if (!cols)
        return -1;
    for (int k = 0; k < nc; ++k) {
        fprintf(f, "%s%s", k ? "," : "", ktc_riser_profile_name(k));
        if (ktc_riser_profile(o->s, k, cols + (size_t)k * (size_t)n, (size_t)n)) {
            free(cols);
            return -1;
        }
    }
    fputc('\n', f);
    /* each number as "%.10g" (rs_format_g10: the same bytes, faster) */
    char num[RS_G10_MAX];
    for (int i = 0; i < n; ++i)
        for (int k = 0; k < nc; ++k) {
            const int len = rs_format_g10(cols[(size_t)k * (size_t)n + (size_t)i], num, sizeof num);
            fwrite(num, 1, (size_t)len, f);
            fputc(k + 1 < nc ? ',' : '\n', f);
        }
    free(cols);
    return ferror(f) ? -1 : 0;
}

static void json_str(FILE *f, const char *s)
{
    fputc('"', f);
    for (; *s; ++s) {
        if (*s == '"' || *s == '\\')
            fputc('\\', f);
        if ((unsigned char)*s >= 0x20)
            fputc(*s, f);
    }
    fputc('"', f);
}

/* a JSON number, or null where the value is not finite (a failed solve's
 * budget, an infinite ratio): JSON has no NaN or Infinity */
static const char *jnum(char *buf, size_t n, double v)
{
    if (isfinite(v))
        snprintf(buf, n, "%.10g", v);
    else
        snprintf(buf, n, "null");
    return buf;
}

static int write_summary(FILE *f, void *v)
{
    const out_ctx *o = v;
    const riser_case *c = o->c;
    const riser_result *r = o->r;
    char w_eddy[32], w_red[32], w_pre[32], w_wall[32], w_fp[32], w_src[32];
    fprintf(f, "{\n  \"converged\": %s,\n  \"message\": ", r->converged ? "true" : "false");
    json_str(f, r->message);
    fprintf(f, ",\n  \"reason\": ");
    json_str(f, ktc_riser_reason(o->s));
    fprintf(f, ",\n  \"strategy\": ");
    json_str(f, r->strategy);
    fprintf(f,
            ",\n  \"dpdz_Pa_per_m\": %.10g,\n  \"mean_solids_fraction\": %.10g,\n"
            "  \"flux_error_solids_rel\": %.3e,\n  \"flux_error_gas_rel\": %.3e,\n"
            "  \"max_scaled_residual\": %.3e,\n  \"newton_iterations\": %d,\n  \"jacobians\": %d,\n"
            "  \"cells\": %d,\n  \"wall_time_s\": %.6f,\n  \"particle_pressure_Pa\": %.10g,\n"
            "  \"u_tau_m_per_s\": %.10g,\n  \"first_cell_yplus\": %.6g,\n  \"wall_shear_gas_Pa\": %.10g,\n  \"wall_shear_solids_Pa\": %.10g,\n"
            "  \"energy_balance_W_per_m\": {\"shear_production\": %.6g, \"gas_source\": %.6g, "
            "\"collisional_dissipation\": %.6g, \"drag_dissipation\": %.6g, \"wall_flux_in\": %.6g, "
            "\"relative_imbalance\": %.3e, \"imbalance_bound_from_tolerance\": %.3e},\n",
            r->dpdz, r->mean_eps, r->flux_error_solids, r->flux_error_gas, r->max_scaled_residual,
            r->newton_iterations, r->jacobians, c->cells, r->wall_time_s, r->P0, r->u_tau, r->first_cell_yplus,
            r->wall_shear_gas, r->wall_shear_solids, r->energy_production, r->energy_source,
            r->energy_diss_coll, r->energy_diss_drag, r->energy_wall_flux, r->energy_imbalance,
            r->energy_imbalance_bound);
    fprintf(f,
            "  \"regime\": {\"t2c_over_t12x_median\": %.4g, \"t2c_over_t12x_max\": %.4g, \"stokes_median\": %.4g, "
            "\"stokes_max\": %.4g, \"Re_p_max\": %.4g, \"nu_c_over_nu_t_median\": %.4g, "
            "\"share_gas_in_stresses\": %.4g, \"share_collisional_viscosity\": %.4g, "
            "\"share_conduction\": %.4g, \"share_gas_source\": %.4g},\n",
            r->t2c_over_t12x_median, r->t2c_over_t12x_max, r->stokes_median, r->stokes_max, r->re_p_max,
            r->coll_ratio_median, r->share_gas_in_stresses, r->share_collisional_viscosity, r->share_conduction,
            r->share_gas_source);
    fprintf(f,
            "  \"k_balance_W_per_m\": {\"production\": %.6g, \"dissipation\": %.6g, \"particle_sink\": %.6g, "
            "\"flux_in\": %.6g, \"relative_imbalance\": %.3e, \"imbalance_bound_from_tolerance\": %.3e},\n",
            r->k_production, r->k_dissipation, r->k_particle_sink, r->k_wall_flux, r->k_imbalance,
            r->k_imbalance_bound);
    /* the budget and validity numbers as JSON (null where not finite) */
    const double jv[] = {r->mech_pressure_work, r->mech_lifting, r->mech_drag_work, r->mech_gas_stress_work,
                         r->mech_solids_shear, r->mech_solids_wall_work, r->mech_imbalance,
                         r->mech_imbalance_bound, r->energy_source, r->gas_available, r->granular_gain,
                         r->source_over_available, r->dpdz_weight, r->dpdz_solids_wall, r->dpdz_gas_wall,
                         r->terminal_velocity, r->max_eps_over_packing, r->mfp_over_R};
    char jb[sizeof jv / sizeof jv[0]][32];
    for (size_t k = 0; k < sizeof jv / sizeof jv[0]; ++k)
        jnum(jb[k], sizeof jb[k], jv[k]);
    fprintf(f,
            "  \"energy_budget_W_per_m\": {\"pressure_work\": %s, \"lifting\": %s, \"drag_work\": %s, "
            "\"gas_stress_work\": %s, \"solids_shear\": %s, \"solids_wall_work\": %s, "
            "\"relative_imbalance\": %s, \"imbalance_bound_from_tolerance\": %s, \"granular_source\": %s, "
            "\"gas_available\": %s, \"granular_gain\": %s, \"source_over_available\": %s},\n"
            "  \"dpdz_split_Pa_per_m\": {\"weight\": %s, \"solids_wall_friction\": %s, \"gas_wall_friction\": %s},\n",
            jb[0], jb[1], jb[2], jb[3], jb[4],
            jb[5], jb[6], jb[7], jb[8], jb[9],
            jb[10], jb[11], jb[12], jb[13], jb[14]);
    fprintf(f,
            "  \"validity\": {\"flags\": %u, \"terminal_velocity_m_per_s\": %s, \"max_eps_over_packing\": %s, "
            "\"mean_free_path_over_R\": %s, \"warnings\": [",
            r->validity, jb[15], jb[16], jb[17]);
    for (int k = 0, first = 1; k < ktc_riser_check_count(); ++k) {
        char msg[600];
        const char *name = ktc_riser_check(o->s, k, msg, sizeof msg);
        if (!msg[0])
            continue;
        fprintf(f, "%s{\"check\": \"%s\", \"message\": ", first ? "" : ", ", name);
        json_str(f, msg);
        fputc('}', f);
        first = 0;
    }
    fprintf(f, "]},\n");
    fprintf(f,
            "  \"operating\": {\"Vs\": %.10g, \"Gs\": %.10g, \"mode\": \"%s\", \"meanSolidsFraction\": %.10g, "
            "\"inventoryIterations\": %d},\n"
            "  \"model\": {\"geometry\": \"%s\", \"gas_wall\": \"%s\", \"gasSource\": %d, \"psi\": %d, "
            "\"collisionalStresses\": %d, \"collisionalDissipation\": %d, \"dragDissipation\": %d, "
            "\"shearProduction\": %d, \"conduction\": %d, \"dragFluctuations\": %d, "
            "\"sourceFluctuations\": %d, \"psiInSource\": %d, \"gasInStresses\": %d, \"eddyViscosity\": \"%s\", \"reduced\": \"%s\", "
            "\"cSource\": %.6g, \"radial\": \"%s\", \"drag\": \"%s\", "
            "\"e\": %.6g, \"e_w\": %.6g, \"specularity\": %.6g, \"d\": %.6g, \"rho_s\": %.6g, "
            "\"eps_max\": %.6g, \"R\": %.6g, \"clustering\": %.6g, \"tolerance\": %.3g, "
            "\"preset\": \"%s\", \"wallModel\": \"%s\", \"friction\": %.6g, \"freePath\": \"%s\", "
            "\"sourceForm\": \"%s\", \"klParticleSink\": %d, \"particleStresses\": %d, \"radialMomentum\": %d, "
            "\"kineticTheory\": \"%s\", \"gasWeight\": %d},\n"
            "  \"closures\": \"ktc %s\"\n}\n",
            c->Vs, r->Gs, c->mode == MODE_INVENTORY ? "inventory" : "flux",
            r->mean_eps, r->inventory_iterations,
            c->geometry == GEOM_PIPE ? "pipe" : "channel",
            c->gas_wall == GASWALL_RESOLVED ? "resolved" : "wallFunction", c->gas_source, c->psi,
            c->collisional_stresses, c->collisional_dissipation, c->drag_dissipation,
            c->shear_production, c->conduction, c->drag_fluctuations, c->source_fluctuations, c->psi_in_source, !c->jr_limit,
            case_word(c, "model.eddyViscosity", w_eddy, sizeof w_eddy),
            case_word(c, "model.reduced", w_red, sizeof w_red),
            c->c_source, ktc_radial_model_name((ktc_radial_model)c->radial),
            ktc_drag_model_name((ktc_drag_model)c->drag), c->e, c->e_w, c->phi,
            c->d, c->rho_s, c->eps_max, c->R, c->clustering, c->tol,
            case_word(c, "model.preset", w_pre, sizeof w_pre), case_word(c, "wall.model", w_wall, sizeof w_wall), c->mu_w,
            case_word(c, "model.freePath", w_fp, sizeof w_fp), case_word(c, "model.sourceForm", w_src, sizeof w_src), c->kl_sink,
            c->particle_stresses, c->radial_momentum, c->kinetic_theory == KT_AHMADI ? "ahmadi" : "peiranoLeckner",
            c->gas_weight, ktc_version());
    return ferror(f) ? -1 : 0;
}

static void usage(FILE *f)
{
    fprintf(f, "usage: riser1d CASE_DIR [key=value ...]\n"
               "       riser1d --sweep CASE_DIR [key=value ...]\n"
               "       riser1d --recommend CASE_DIR [key=value ...]   (solve, then rank the reduced models)\n"
               "       riser1d --keys\n"
               "CASE_DIR holds riserDict (OpenFOAM syntax). Results: CASE_DIR/profiles.csv, summary.json\n");
}

static int load(const char *dir, int argc, char **argv, int first, ktc_riser_case **c, char *err,
                size_t errlen)
{
    char path[1100];
    snprintf(path, sizeof path, "%s/riserDict", dir);
    return ktc_riser_case_read(c, path, (const char *const *)argv + first, argc - first, err, errlen) ? -1 : 0;
}

static void remove_file(const char *dir, const char *name)
{
    char p[1200];
    snprintf(p, sizeof p, "%s/%s", dir, name);
    remove(p);
}

/* A run that ends without writing its results leaves none of an earlier run
 * (never a stale result that looks valid): a single solve's are
 * profiles.csv and summary.json, a sweep's sweep.csv (sweep.method list) or
 * branch.csv (arclength). Input rejected before the sweep's method is known
 * removes both. */
static void remove_results(const char *dir)
{
    remove_file(dir, "profiles.csv");
    remove_file(dir, "summary.json");
}

static void remove_sweep_results(const char *dir)
{
    remove_file(dir, "sweep.csv");
    remove_file(dir, "branch.csv");
}

/* whether dir holds a riserDict (a case whose earlier results may be removed) */
static int is_case(const char *dir)
{
    char p[1100];
    snprintf(p, sizeof p, "%s/riserDict", dir);
    FILE *f = fopen(p, "r");
    if (f)
        fclose(f);
    return f != NULL;
}

static int run_single(const char *dir, const ktc_riser_case *kc, int recommend, double recommend_tol)
{
    char err[1024];
    ktc_riser *s;
    if (ktc_riser_new(&s, kc, err, sizeof err)) {
        fprintf(stderr, "riser1d: %s\n", err);
        return 2;
    }
    const riser_case *c = ktc_riser_internal_case(s);
    remove_results(dir); /* never leave a stale result that looks valid */
    int st = ktc_riser_solve(s);
    const riser_result r = *ktc_riser_internal_result(s);
    out_ctx o = {c, &r, s, ktc_riser_ncells(s)};
    if (st || !r.converged) {
        /* one line in engineering terms first; what the solver tried only in
         * the verbose output (and always in summary.json's message) */
        const char *why = ktc_riser_reason(s);
        fprintf(stderr, "riser1d: %s\n", why[0] ? why : ktc_riser_message(s));
        if (why[0] && c->verbose)
            fprintf(stderr, "riser1d: what was tried: %s\n", ktc_riser_message(s));
        else if (why[0])
            fprintf(stderr, "riser1d: what was tried: summary.json's \"message\" (or solver.verbose=on)\n");
        /* a summary that says converged: false, no profiles */
        if (write_atomic(dir, "summary.json", "tmp", write_summary, &o, err, sizeof err))
            fprintf(stderr, "riser1d: %s\n", err);
        ktc_riser_free(s);
        return 3;
    }
    if (write_atomic(dir, "profiles.csv", "tmp", write_profiles, &o, err, sizeof err) ||
        write_atomic(dir, "summary.json", "tmp", write_summary, &o, err, sizeof err)) {
        fprintf(stderr, "riser1d: %s\n", err);
        remove_results(dir);
        ktc_riser_free(s);
        return 4;
    }
    char w[5][32];
    printf("riser1d: converged (%s) in %d Newton iterations, %.2f ms on %d cells\n", r.strategy,
           r.newton_iterations, 1e3 * r.wall_time_s, c->cells);
    printf("  Vs = %g m/s, Gs = %g kg/m2/s%s, e = %g\n", c->Vs, r.Gs,
           c->mode == MODE_INVENTORY ? " (inventory mode: solved for the mean solids fraction)" : "", c->e);
    printf("  pressure drop -dP/dz = %.1f Pa/m, mean solids fraction = %.5f\n", r.dpdz, r.mean_eps);
    printf("  flux errors: solids %.1e, gas %.1e; max scaled residual %.1e\n", r.flux_error_solids,
           r.flux_error_gas, r.max_scaled_residual);
    printf("  results: %s/profiles.csv, %s/summary.json\n", dir, dir);
    printf("  case: R = %g m, d = %g um, rho_s = %g kg/m3; model.preset %s (%s wall, %s gas eddy viscosity, "
           "psi %s, freePath %s, sourceForm %s)\n",
           c->R, 1e6 * c->d, c->rho_s, case_word(c, "model.preset", w[0], sizeof w[0]),
           case_word(c, "wall.model", w[1], sizeof w[1]), case_word(c, "model.eddyViscosity", w[2], sizeof w[2]),
           c->psi ? "on" : "off", case_word(c, "model.freePath", w[3], sizeof w[3]),
           case_word(c, "model.sourceForm", w[4], sizeof w[4]));
    printf("  -dP/dz split: weight %.1f, solids wall friction %.1f, gas wall friction %.1f Pa/m\n", r.dpdz_weight,
           r.dpdz_solids_wall, r.dpdz_gas_wall);
    printf("  energy budget: pressure work %.3g W/m = lifting %.3g + drag %.3g + gas stress %.3g + solids shear "
           "%.3g + solids wall %.3g; granular %s %.3g of %.3g available (ratio %.2f)\n",
           r.mech_pressure_work, r.mech_lifting, r.mech_drag_work, r.mech_gas_stress_work, r.mech_solids_shear,
           r.mech_solids_wall_work, r.granular_gain != r.energy_source ? "net gain" : "source", r.granular_gain,
           r.gas_available, r.source_over_available);
    for (int k = 0; k < ktc_riser_check_count(); ++k) {
        char msg[600];
        ktc_riser_check(s, k, msg, sizeof msg);
        if (msg[0])
            fprintf(stderr, "riser1d: warning: %s\n", msg);
    }
    if (recommend) {
        /* Each reduced model drops terms whose share the diagnostics measure; that
         * share is a first-order estimate of the relative change it causes. The
         * stated bound is twice the estimate: on the seven tutorial cases the
         * measured dP/dz change stayed below it (docs/reduced-models.md). */
        const struct {
            const char *name, *what;
            double share;
            int applicable;
        } opt[] = {
            {"jenkinsRichman", "gas relaxation in the stresses (A3), (A7): (2/t12_x)/(2/t12_x + B/t2_c), solids-mass weighted",
             r.share_gas_in_stresses, !c->jr_limit},
            {"kineticStresses", "collisional viscosity (A2): nu_c/(nu_t + nu_c), solids-mass weighted",
             r.share_collisional_viscosity, c->collisional_stresses},
            {"algebraicT", "conduction: its share of the granular energy balance", r.share_conduction, c->conduction},
            {"noGasSource", "gas-turbulence source: its share of the energy production", r.share_gas_source,
             c->gas_source},
        };
        printf("\nregime: t2c/t12x median %.3g (max %.3g), Stokes median %.3g (max %.3g), Re_p max %.3g\n",
               r.t2c_over_t12x_median, r.t2c_over_t12x_max, r.stokes_median, r.stokes_max, r.re_p_max);
        printf("%-16s %-10s %-10s %s\n", "reduced model", "estimate", "bound", "term dropped");
        const char *best = NULL;
        double bound = recommend_tol;
        for (size_t k = 0; k < sizeof opt / sizeof opt[0]; ++k) {
            if (!opt[k].applicable)
                continue;
            printf("%-16s %-10.3g %-10.3g %s\n", opt[k].name, opt[k].share, 2.0 * opt[k].share, opt[k].what);
            if (2.0 * opt[k].share < bound) {
                bound = 2.0 * opt[k].share;
                best = opt[k].name;
            }
        }
        if (best)
            printf("recommended: model.reduced=%s (stated error bound %.2g %% in dP/dz, below the %.2g %% asked)\n",
                   best, 100 * bound, 100 * recommend_tol);
        else
            printf("recommended: full model (no reduced model with a stated bound below %.2g %%)\n",
                   100 * recommend_tol);
    }
    ktc_riser_free(s);
    return 0;
}

typedef struct arc_ctx {
    FILE *f;
    int n, turning, tty;
    double prev_p, prev_dpdz;
} arc_ctx;

static void arc_point(const ktc_riser_branch_point *p, void *v)
{
    arc_ctx *a = v;
    fprintf(a->f, "%.10g,%.10g,%.10g,%.6g,%d,%d\n", p->p, p->dpdz, p->mean_eps, p->dp_ds, p->newton_iterations,
            p->turning);
    a->n++;
    if (p->turning) {
        /* the branch reversed between the previous point and this one: the
         * previous point is the nearest to the fold */
        a->turning++;
        printf("  turning point (fold) of the branch near %.5g (dP/dz %.0f Pa/m; the next point is at %.5g, "
               "%.0f Pa/m)\n", a->prev_p, a->prev_dpdz, p->p, p->dpdz);
    }
    a->prev_p = p->p;
    a->prev_dpdz = p->dpdz;
    if (a->tty)
        fprintf(stderr, "\r  arclength point %d: p = %-10.5g dP/dz = %-10.1f", a->n, p->p, p->dpdz);
}

static int run_arclength(const char *dir, const ktc_riser_case *kc)
{
    const riser_case *c = ktc_riser_case_internal(kc);
    remove_file(dir, "branch.csv"); /* never leave a stale result that looks valid */
    int key = !strcmp(c->sweep_key, "operating.Gs") ? 1 : !strcmp(c->sweep_key, "operating.Vs") ? 2 : 0;
    if (!key) {
        fprintf(stderr, "riser1d: sweep.method arclength needs sweep.key operating.Gs or operating.Vs (got '%s')\n",
                c->sweep_key);
        return 1;
    }
    char err[1024];
    ktc_riser *s;
    if (ktc_riser_new(&s, kc, err, sizeof err))
        return 2;
    if (ktc_riser_set_number(s, c->sweep_key, c->sweep_from)) {
        fprintf(stderr, "riser1d: sweep: %s\n", ktc_riser_message(s));
        ktc_riser_free(s);
        return 1;
    }
    char path[1200], tmp[1300];
    snprintf(path, sizeof path, "%s/branch.csv", dir);
    snprintf(tmp, sizeof tmp, "%s/.branch.csv.tmp%ld", dir, (long)getpid());
    FILE *f = fopen(tmp, "w");
    if (!f) {
        ktc_riser_free(s);
        return 4;
    }
    fprintf(f, "%s,dpdz_Pa_per_m,mean_eps,dp_ds,newton_iterations,turning_point\n", c->sweep_key);
    arc_ctx a = {f, 0, 0, isatty(2), 0.0, 0.0};
    int n = ktc_riser_arclength(s, c->sweep_key, c->sweep_to, c->sweep_points, arc_point, &a);
    if (a.tty)
        fprintf(stderr, "\n");
    fclose(f);
    char msg[1500];
    snprintf(msg, sizeof msg, "%s", ktc_riser_message(s));
    ktc_riser_free(s);
    if (n < 0 || rename(tmp, path)) {
        remove(tmp);
        fprintf(stderr, "riser1d: arclength continuation failed: %s\n", msg);
        return 3;
    }
    printf("riser1d: arclength branch in %s, %d points, %d turning points; stopped: %s -> %s\n", c->sweep_key, n,
           a.turning, msg, path);
    return 0;
}

typedef struct sweep_ctx {
    FILE *f;
    const char *key;
    int points, tty;
    double total;
} sweep_ctx;

static int sweep_point(ktc_riser *s, int k, double v, int st, void *ctx)
{
    (void)st;
    sweep_ctx *w = ctx;
    const riser_result *r = ktc_riser_internal_result(s);
    w->total += r->wall_time_s;
    fprintf(w->f, "%.10g,%d,%.10g,%.10g,%.10g,%.10g,%d,%.6f,%s,\"%s\"\n", v, r->converged,
            r->converged ? r->dpdz : NAN, r->converged ? r->mean_eps : NAN,
            r->converged ? r->wall_shear_gas : NAN, r->converged ? r->wall_shear_solids : NAN,
            r->newton_iterations, r->wall_time_s, r->strategy, r->message);
    if (w->tty)
        fprintf(stderr, "\r  sweep %3d/%d  %s = %-10.4g %s", k + 1, w->points, w->key, v,
                r->converged ? "ok    " : "FAILED");
    return 0;
}

static int run_sweep(const char *dir, const ktc_riser_case *kc)
{
    const riser_case *c = ktc_riser_case_internal(kc);
    if (c->sweep_arc)
        return run_arclength(dir, kc);
    remove_file(dir, "sweep.csv"); /* never leave a stale result that looks valid */
    char err[1024];
    if (c->sweep_log && !(c->sweep_from > 0 && c->sweep_to > 0)) {
        fprintf(stderr, "riser1d: sweep.spacing log needs sweep.from and sweep.to > 0 (got %g, %g)\n", c->sweep_from,
                c->sweep_to);
        return 1;
    }
    if (!strcmp(c->sweep_key, "none")) {
        fprintf(stderr, "riser1d: --sweep needs sweep.key (for example sweep.key=operating.Gs)\n");
        return 1;
    }
    ktc_riser *s;
    if (ktc_riser_new(&s, kc, err, sizeof err))
        return 2;
    char path[1200], tmp[1300];
    snprintf(path, sizeof path, "%s/sweep.csv", dir);
    snprintf(tmp, sizeof tmp, "%s/.sweep.csv.tmp%ld", dir, (long)getpid());
    FILE *f = fopen(tmp, "w");
    if (!f) {
        fprintf(stderr, "riser1d: %s: cannot write\n", tmp);
        ktc_riser_free(s);
        return 4;
    }
    fprintf(f, "%s,converged,dpdz_Pa_per_m,mean_eps,wall_shear_gas_Pa,wall_shear_solids_Pa,newton_iterations,wall_time_s,strategy,message\n", c->sweep_key);
    sweep_ctx w = {f, c->sweep_key, c->sweep_points, isatty(2), 0.0};
    int nfail = ktc_riser_sweep(s, c->sweep_key, c->sweep_from, c->sweep_to, c->sweep_points, c->sweep_log,
                                sweep_point, &w);
    if (nfail < 0) {
        fprintf(stderr, "riser1d: %s\n", ktc_riser_message(s));
        fclose(f);
        remove(tmp);
        ktc_riser_free(s);
        return nfail == -KTC_RISER_ENOMEM ? 2 : 1;
    }
    if (w.tty)
        fprintf(stderr, "\n");
    fclose(f);
    if (rename(tmp, path)) {
        remove(tmp);
        ktc_riser_free(s);
        return 4;
    }
    printf("riser1d: sweep of %s, %d points, %d failed, total solve time %.3f s -> %s\n", c->sweep_key,
           c->sweep_points, nfail, w.total, path);
    ktc_riser_free(s);
    return nfail ? 3 : 0;
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        usage(stderr);
        return 1;
    }
    if (!strcmp(argv[1], "--keys")) {
        case_print_schema();
        return 0;
    }
    if (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h")) {
        usage(stdout);
        return 0;
    }
    int sweep = !strcmp(argv[1], "--sweep");
    int recommend = !strcmp(argv[1], "--recommend");
    if ((sweep || recommend) && argc < 3) {
        usage(stderr);
        return 1;
    }
    const char *dir = argv[sweep || recommend ? 2 : 1];
    ktc_riser_case *c;
    char err[1024];
    if (load(dir, argc, argv, sweep || recommend ? 3 : 2, &c, err, sizeof err)) {
        fprintf(stderr, "riser1d: %s\n", err);
        if (is_case(dir)) {
            if (sweep)
                remove_sweep_results(dir);
            else
                remove_results(dir);
        }
        return 1;
    }
    int rc = sweep ? run_sweep(dir, c) : run_single(dir, c, recommend, 0.05);
    ktc_riser_case_free(c);
    return rc;
}
