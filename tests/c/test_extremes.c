/* Extreme and invalid arguments for every public closures-c function.
 *
 * Every evaluation function (scalar and array form, table in ktc_calls.h) is
 * called at a valid nominal point with one argument at a time replaced by
 * NaN, +-inf, negative, zero, denormal, near-one and huge values, for every
 * model selector (and unknown ones), then with every pair of arguments from a
 * shorter list. The contract (ktc/status.h): a documented status, never
 * KTC_OK with a NaN/inf output or a NaN/inf argument; a single non-finite
 * argument is KTC_ENAN and all-finite arguments never are; the array form
 * agrees with the scalar form (status, *ibad, bits). Then NULL pointers,
 * n = 0, unknown model names and enum values. One PASS/FAIL line per
 * function and argument. */
#include <float.h>
#include <stdint.h>
#include "ktc_test.h"
#include "ktc_calls.h"

static const double single_vals[] = {
    NAN, -NAN, INFINITY, -INFINITY, -DBL_MAX, -1e300, -1.0, -DBL_MIN, -DBL_TRUE_MIN, -0.0, 0.0,
    DBL_TRUE_MIN, 1e-310, DBL_MIN, 1e-300, 1e-30, 1e-10, 0.5, 0.9999999999999999, 1.0,
    1.0000000000000002, 2.0, 1e10, 1e30, 1e154, 1e300, DBL_MAX,
};
#define NSINGLE (sizeof single_vals / sizeof single_vals[0])

static const double pair_vals[] = {
    NAN, INFINITY, -1.0, 0.0, DBL_TRUE_MIN, 1e-300, 0.9999999999999999, 1e300, DBL_MAX,
};
#define NPAIR (sizeof pair_vals / sizeof pair_vals[0])

static long nvectors; /* argument vectors checked (each: scalar and array form) */

/* models to try: the valid ones, plus unknown ones for real selectors */
static int model_list(const kc_case *c, int *m)
{
    int n = 0;
    for (int i = 0; i < c->nmodels; ++i)
        m[n++] = i;
    if (c->nmodels > 1 && !c->flag) {
        m[n++] = -1;
        m[n++] = c->nmodels;
        m[n++] = 1000;
    }
    return n;
}

static void test_case(const kc_case *c)
{
    char name[160], msg[1024], first[1024];
    int models[16];
    const int nm = model_list(c, models);

    /* nominal point: valid, KTC_OK for every model; unknown models KTC_EMODEL */
    int ok = 1;
    first[0] = 0;
    for (int i = 0; i < c->nmodels; ++i) {
        double out[KC_MAXOUT * KC_N];
        size_t ib;
        double col[KC_MAXARG][KC_N];
        for (int k = 0; k < c->nargs; ++k)
            col[k][0] = col[k][1] = col[k][2] = c->nom[k];
        int st = c->scalar ? c->scalar(c->nom, i, out) : c->array(c->nom, col, i, out, &ib);
        if (st != KTC_OK && ok) {
            ok = 0;
            snprintf(first, sizeof first, "model %d: %s", i, ktc_status_name(st));
        }
        if (kc_check(c, c->nom, i, 1, msg, sizeof msg) && ok) {
            ok = 0;
            snprintf(first, sizeof first, "%s", msg);
        }
    }
    snprintf(name, sizeof name, "%s/nominal", c->name);
    ktc_test_result(ok, name, first);
    if (c->nmodels > 1 && !c->flag) {
        ok = 1;
        first[0] = 0;
        const int bad[] = {-1, c->nmodels, 1000};
        for (int j = 0; j < 3; ++j) {
            double out[KC_MAXOUT * KC_N], col[KC_MAXARG][KC_N];
            size_t ib;
            for (int k = 0; k < c->nargs; ++k)
                col[k][0] = col[k][1] = col[k][2] = c->nom[k];
            int st = c->scalar ? c->scalar(c->nom, bad[j], out) : KTC_EMODEL;
            int sa = c->array ? c->array(c->nom, col, bad[j], out, &ib) : KTC_EMODEL;
            if ((st != KTC_EMODEL || sa != KTC_EMODEL) && ok) {
                ok = 0;
                snprintf(first, sizeof first, "model %d: scalar %s, array %s", bad[j],
                         ktc_status_name(st), ktc_status_name(sa));
            }
        }
        snprintf(name, sizeof name, "%s/unknown_model", c->name);
        ktc_test_result(ok, name, first);
    }

    /* one argument at a time */
    for (int k = 0; k < c->nargs; ++k) {
        int nbad = 0;
        first[0] = 0;
        for (int mi = 0; mi < nm; ++mi)
            for (size_t v = 0; v < NSINGLE; ++v) {
                double a[KC_MAXARG];
                memcpy(a, c->nom, sizeof a);
                a[k] = single_vals[v];
                nvectors++;
                if (kc_check(c, a, models[mi], 1, msg, sizeof msg) && nbad++ == 0)
                    snprintf(first, sizeof first, "%s", msg);
            }
        snprintf(name, sizeof name, "%s/%s", c->name, c->argn[k]);
        char detail[1100];
        snprintf(detail, sizeof detail, "%d violations, first: %s", nbad, first);
        ktc_test_result(nbad == 0, name, detail);
    }

    /* every pair of arguments */
    if (c->nargs >= 2) {
        int nbad = 0;
        long ncalls = 0;
        first[0] = 0;
        for (int mi = 0; mi < nm; ++mi)
            for (int k1 = 0; k1 < c->nargs; ++k1)
                for (int k2 = k1 + 1; k2 < c->nargs; ++k2)
                    for (size_t v1 = 0; v1 < NPAIR; ++v1)
                        for (size_t v2 = 0; v2 < NPAIR; ++v2) {
                            double a[KC_MAXARG];
                            memcpy(a, c->nom, sizeof a);
                            a[k1] = pair_vals[v1];
                            a[k2] = pair_vals[v2];
                            ncalls++;
                            nvectors++;
                            if (kc_check(c, a, models[mi], 0, msg, sizeof msg) && nbad++ == 0)
                                snprintf(first, sizeof first, "%s", msg);
                        }
        snprintf(name, sizeof name, "%s/pairs", c->name);
        char detail[1100];
        snprintf(detail, sizeof detail, "%d of %ld violate, first: %s", nbad, ncalls, first);
        ktc_test_result(nbad == 0 && ncalls > 0, name, detail);
    }
}

/* ---- NULL pointers, n = 0, names ------------------------------------------ */

static void test_null(void)
{
    const double x[3] = {0.05, 0.05, 0.05}, g[3] = {1.2, 1.2, 1.2}, T[3] = {0.1, 0.1, 0.1};
    double o[3], o2[3], o3[3];
    size_t ib = 7;
    ktc_radial_params rp;
    ktc_pl_params pl;
    ktc_gas_source_params gs;
    ktc_foam_drag_params fd;
    ktc_loglaw_params ll;
    ktc_jj_params jj;
    ktc_pl_result r;
    ktc_radial_params_default(&rp);
    ktc_pl_params_default(&pl);
    ktc_gas_source_params_default(&gs);
    ktc_foam_drag_params_default(&fd);
    ktc_loglaw_params_default(&ll);
    ktc_jj_params_default(&jj);

    /* *_default(NULL) must not crash */
    ktc_radial_params_default(NULL);
    ktc_pl_params_default(NULL);
    ktc_gas_source_params_default(NULL);
    ktc_foam_drag_params_default(NULL);
    ktc_loglaw_params_default(NULL);
    ktc_jj_params_default(NULL);
    check_true("null/defaults_accept_NULL", 1);

    /* NULL parameter structs: KTC_EARG */
    check_status("null/radial_params_check", ktc_radial_params_check(NULL), KTC_EARG);
    check_status("null/radial_g0_params", ktc_radial_g0(NULL, 0.1, o, o2), KTC_EARG);
    check_status("null/radial_g0_array_params", ktc_radial_g0_array(NULL, 3, x, o, o2, &ib),
                 KTC_EARG);
    check_status("null/particle_pressure_params", ktc_particle_pressure(NULL, 0.1, 0.1, 2540, 0.9, o, o2, o3),
                 KTC_EARG);
    check_status("null/particle_pressure_array_params",
                 ktc_particle_pressure_array(NULL, 3, x, T, KTC_PP_RHO(2540), 0.9, o, o2, o3, &ib), KTC_EARG);
    check_status("null/pl_transport_params", ktc_pl_transport(NULL, 0.1, 0.1, 1.2, 0, 0, 0, &r),
                 KTC_EARG);
    check_status("null/pl_transport_out", ktc_pl_transport(&pl, 0.1, 0.1, 1.2, 0, 0, 0, NULL),
                 KTC_EARG);
    check_status("null/pl_transport_array_params",
                 ktc_pl_transport_array(NULL, KTC_PP(1e-4, 2540.0), 3, x, T, g, NULL, NULL, NULL, o, o2, o3, NULL, NULL, NULL, &ib),
                 KTC_EARG);
    check_status("null/pl_foam_array_params",
                 ktc_pl_foam_array(NULL, KTC_PP(1e-4, 2540.0), 3, x, T, g, NULL, 0.0, o, o2, o3, &ib), KTC_EARG);
    check_status("null/gas_source_coeff_params", ktc_gas_source_coeff(NULL, 0.1, 1e-3, 2540, 1e-4, o),
                 KTC_EARG);
    check_status("null/gas_source_params", ktc_gas_source(NULL, 0.1, 1e-3, 2540, 1e-4, 0.6, 0.1, o, o2),
                 KTC_EARG);
    check_status("null/gas_source_array_params",
                 ktc_gas_source_array(NULL, 3, x, x, KTC_PP(1e-4, 2540), x, T, o, o2, &ib), KTC_EARG);
    check_status("null/gas_source_coeff_array_params",
                 ktc_gas_source_coeff_array(NULL, 3, x, x, KTC_PP(1e-4, 2540), o, &ib), KTC_EARG);
    check_status("null/foam_drag_K_params", ktc_foam_drag_K(NULL, 0.05, 0.95, 1, 1e-4, 1.2, 1.5e-5, o),
                 KTC_EARG);
    check_status("null/foam_drag_K_array_params",
                 ktc_foam_drag_K_array(NULL, 3, x, g, x, KTC_PP_D(1e-4), g, x, o, &ib), KTC_EARG);
    check_status("null/loglaw_yplus_lam_params", ktc_loglaw_yplus_lam(NULL, o), KTC_EARG);
    check_status("null/loglaw_utau_params", ktc_loglaw_utau(NULL, 10, 1e-3, 1.5e-5, o, o2, o3),
                 KTC_EARG);
    check_status("null/jj_wall_params", ktc_jj_wall(NULL, 0.1, 1.2, 2540, 0.1, 0.5, o, o2, o3),
                 KTC_EARG);

    /* NULL input arrays with n > 0: KTC_EARG */
    int all = 1;
#define EXPECT_EARG(call)             \
    do {                              \
        if ((call) != KTC_EARG) {     \
            all = 0;                  \
            printf("# not KTC_EARG: %s\n", #call); \
        }                             \
    } while (0)
    EXPECT_EARG(ktc_radial_g0_array(&rp, 3, NULL, o, o2, &ib));
    EXPECT_EARG(ktc_pressure_coeff_array(KTC_PRESSURE_LUN, 3, NULL, g, g, KTC_PP_RHO(2540), 0.9, o, o2, &ib));
    EXPECT_EARG(ktc_pressure_coeff_array(KTC_PRESSURE_LUN, 3, x, NULL, g, KTC_PP_RHO(2540), 0.9, o, o2, &ib));
    EXPECT_EARG(ktc_pressure_coeff_array(KTC_PRESSURE_LUN, 3, x, g, NULL, KTC_PP_RHO(2540), 0.9, o, o2, &ib));
    EXPECT_EARG(ktc_particle_pressure_array(&rp, 3, NULL, T, KTC_PP_RHO(2540), 0.9, o, o2, o3, &ib));
    EXPECT_EARG(ktc_particle_pressure_array(&rp, 3, x, NULL, KTC_PP_RHO(2540), 0.9, o, o2, o3, &ib));
    EXPECT_EARG(ktc_pl_transport_array(&pl, KTC_PP(pl.d, pl.rho_s), 3, NULL, T, g, NULL, NULL, NULL, o, o, o, o, o, o, &ib));
    EXPECT_EARG(ktc_pl_transport_array(&pl, KTC_PP(pl.d, pl.rho_s), 3, x, NULL, g, NULL, NULL, NULL, o, o, o, o, o, o, &ib));
    EXPECT_EARG(ktc_pl_transport_array(&pl, KTC_PP(pl.d, pl.rho_s), 3, x, T, NULL, NULL, NULL, NULL, o, o, o, o, o, o, &ib));
    EXPECT_EARG(ktc_pl_foam_array(&pl, KTC_PP(pl.d, pl.rho_s), 3, NULL, T, g, NULL, 0.0, o, o2, o3, &ib));
    EXPECT_EARG(ktc_pl_foam_array(&pl, KTC_PP(pl.d, pl.rho_s), 3, x, NULL, g, NULL, 0.0, o, o2, o3, &ib));
    EXPECT_EARG(ktc_pl_foam_array(&pl, KTC_PP(pl.d, pl.rho_s), 3, x, T, NULL, NULL, 0.0, o, o2, o3, &ib));
    EXPECT_EARG(ktc_bulk_viscosity_array(3, NULL, T, g, KTC_PP_D(1e-4), 0.9, o, &ib));
    EXPECT_EARG(ktc_bulk_viscosity_array(3, x, NULL, g, KTC_PP_D(1e-4), 0.9, o, &ib));
    EXPECT_EARG(ktc_bulk_viscosity_array(3, x, T, NULL, KTC_PP_D(1e-4), 0.9, o, &ib));
    EXPECT_EARG(ktc_foam_viscosity_array(KTC_FOAM_TRANSPORT_GIDASPOW, 1, 3, NULL, T, g, KTC_PP_D(1e-4), 0.9, o, &ib));
    EXPECT_EARG(ktc_foam_viscosity_array(KTC_FOAM_TRANSPORT_GIDASPOW, 1, 3, x, NULL, g, KTC_PP_D(1e-4), 0.9, o, &ib));
    EXPECT_EARG(ktc_foam_viscosity_array(KTC_FOAM_TRANSPORT_GIDASPOW, 1, 3, x, T, NULL, KTC_PP_D(1e-4), 0.9, o, &ib));
    EXPECT_EARG(ktc_foam_conductivity_array(KTC_FOAM_TRANSPORT_GIDASPOW, 1, 3, NULL, T, g, KTC_PP(1e-4, 2540), 0.9, o, &ib));
    EXPECT_EARG(ktc_foam_conductivity_array(KTC_FOAM_TRANSPORT_GIDASPOW, 1, 3, x, NULL, g, KTC_PP(1e-4, 2540), 0.9, o, &ib));
    EXPECT_EARG(ktc_foam_conductivity_array(KTC_FOAM_TRANSPORT_GIDASPOW, 1, 3, x, T, NULL, KTC_PP(1e-4, 2540), 0.9, o, &ib));
    EXPECT_EARG(ktc_collisional_dissipation_array(3, NULL, T, g, KTC_PP(1e-4, 2540), 0.9, o, o2, &ib));
    EXPECT_EARG(ktc_collisional_dissipation_array(3, x, NULL, g, KTC_PP(1e-4, 2540), 0.9, o, o2, &ib));
    EXPECT_EARG(ktc_collisional_dissipation_array(3, x, T, NULL, KTC_PP(1e-4, 2540), 0.9, o, o2, &ib));
    EXPECT_EARG(ktc_foam_gamma_coeff_array(3, NULL, T, g, KTC_PP(1e-4, 2540), 0.9, 1e-6, o, &ib));
    EXPECT_EARG(ktc_foam_gamma_coeff_array(3, x, NULL, g, KTC_PP(1e-4, 2540), 0.9, 1e-6, o, &ib));
    EXPECT_EARG(ktc_foam_gamma_coeff_array(3, x, T, NULL, KTC_PP(1e-4, 2540), 0.9, 1e-6, o, &ib));
    EXPECT_EARG(ktc_drag_dissipation_array(3, NULL, T, o, o2, &ib));
    EXPECT_EARG(ktc_drag_dissipation_array(3, g, NULL, o, o2, &ib)); /* T needed for rate */
    EXPECT_EARG(ktc_foam_J2_array(3, NULL, x, x, T, KTC_PP(1e-4, 2540), 1e-6, 1e-6, o, &ib));
    EXPECT_EARG(ktc_foam_J2_array(3, g, NULL, x, T, KTC_PP(1e-4, 2540), 1e-6, 1e-6, o, &ib));
    EXPECT_EARG(ktc_foam_J2_array(3, g, x, NULL, T, KTC_PP(1e-4, 2540), 1e-6, 1e-6, o, &ib));
    EXPECT_EARG(ktc_foam_J2_array(3, g, x, x, NULL, KTC_PP(1e-4, 2540), 1e-6, 1e-6, o, &ib));
    EXPECT_EARG(ktc_gas_source_coeff_array(&gs, 3, NULL, x, KTC_PP(1e-4, 2540), o, &ib));
    EXPECT_EARG(ktc_gas_source_coeff_array(&gs, 3, x, NULL, KTC_PP(1e-4, 2540), o, &ib));
    EXPECT_EARG(ktc_gas_source_array(&gs, 3, NULL, x, KTC_PP(1e-4, 2540), x, T, o, o2, &ib));
    EXPECT_EARG(ktc_gas_source_array(&gs, 3, x, NULL, KTC_PP(1e-4, 2540), x, T, o, o2, &ib));
    EXPECT_EARG(ktc_gas_source_array(&gs, 3, x, x, KTC_PP(1e-4, 2540), NULL, T, o, o2, &ib));
    EXPECT_EARG(ktc_gas_source_array(&gs, 3, x, x, KTC_PP(1e-4, 2540), x, NULL, o, o2, &ib));
    EXPECT_EARG(ktc_drag_wenyu_array(3, NULL, 1.2, 1.8e-5, KTC_PP_D(1e-4), g, o, o2, &ib));
    EXPECT_EARG(ktc_drag_wenyu_array(3, x, 1.2, 1.8e-5, KTC_PP_D(1e-4), NULL, o, o2, &ib));
    EXPECT_EARG(ktc_foam_drag_K_array(&fd, 3, NULL, g, x, KTC_PP_D(1e-4), g, x, o, &ib));
    EXPECT_EARG(ktc_foam_drag_K_array(&fd, 3, x, NULL, x, KTC_PP_D(1e-4), g, x, o, &ib));
    EXPECT_EARG(ktc_foam_drag_K_array(&fd, 3, x, g, NULL, KTC_PP_D(1e-4), g, x, o, &ib));
    EXPECT_EARG(ktc_foam_drag_K_array(&fd, 3, x, g, x, KTC_PP_D(1e-4), NULL, x, o, &ib));
    EXPECT_EARG(ktc_foam_drag_K_array(&fd, 3, x, g, x, KTC_PP_D(1e-4), g, NULL, o, &ib));
    EXPECT_EARG(ktc_psi_array(3, NULL, o, &ib));
    EXPECT_EARG(ktc_mixing_length_psi_array(3, NULL, 0.027, g, T, x, o, o2, o3, &ib));
    EXPECT_EARG(ktc_mixing_length_psi_array(3, x, 0.027, NULL, T, x, o, o2, o3, &ib));
    EXPECT_EARG(ktc_mixing_length_psi_array(3, x, 0.027, g, NULL, x, o, o2, o3, &ib));
    check_true("null/array_inputs_give_EARG", all);

    /* n = 0: nothing is read or written, KTC_OK, even with NULL arrays */
    all = 1;
#define EXPECT_OK0(call)              \
    do {                              \
        if ((call) != KTC_OK) {       \
            all = 0;                  \
            printf("# not KTC_OK: %s\n", #call); \
        }                             \
    } while (0)
    EXPECT_OK0(ktc_radial_g0_array(&rp, 0, NULL, NULL, NULL, NULL));
    EXPECT_OK0(ktc_pressure_coeff_array(KTC_PRESSURE_LUN, 0, NULL, NULL, NULL, KTC_PP_RHO(2540), 0.9, NULL, NULL, NULL));
    EXPECT_OK0(ktc_particle_pressure_array(&rp, 0, NULL, NULL, KTC_PP_RHO(2540), 0.9, NULL, NULL, NULL, NULL));
    EXPECT_OK0(ktc_pl_transport_array(&pl, KTC_PP(pl.d, pl.rho_s), 0, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL));
    EXPECT_OK0(ktc_pl_foam_array(&pl, KTC_PP(pl.d, pl.rho_s), 0, NULL, NULL, NULL, NULL, 0.0, NULL, NULL, NULL, NULL));
    EXPECT_OK0(ktc_bulk_viscosity_array(0, NULL, NULL, NULL, KTC_PP_D(1e-4), 0.9, NULL, NULL));
    EXPECT_OK0(ktc_foam_viscosity_array(KTC_FOAM_TRANSPORT_GIDASPOW, 1, 0, NULL, NULL, NULL, KTC_PP_D(1e-4), 0.9, NULL, NULL));
    EXPECT_OK0(ktc_foam_conductivity_array(KTC_FOAM_TRANSPORT_GIDASPOW, 1, 0, NULL, NULL, NULL, KTC_PP(1e-4, 2540), 0.9, NULL, NULL));
    EXPECT_OK0(ktc_collisional_dissipation_array(0, NULL, NULL, NULL, KTC_PP(1e-4, 2540), 0.9, NULL, NULL, NULL));
    EXPECT_OK0(ktc_foam_gamma_coeff_array(0, NULL, NULL, NULL, KTC_PP(1e-4, 2540), 0.9, 1e-6, NULL, NULL));
    EXPECT_OK0(ktc_drag_dissipation_array(0, NULL, NULL, NULL, NULL, NULL));
    EXPECT_OK0(ktc_foam_J2_array(0, NULL, NULL, NULL, NULL, KTC_PP(1e-4, 2540), 1e-6, 1e-6, NULL, NULL));
    EXPECT_OK0(ktc_gas_source_coeff_array(&gs, 0, NULL, NULL, KTC_PP(1e-4, 2540), NULL, NULL));
    EXPECT_OK0(ktc_gas_source_array(&gs, 0, NULL, NULL, KTC_PP(1e-4, 2540), NULL, NULL, NULL, NULL, NULL));
    EXPECT_OK0(ktc_drag_wenyu_array(0, NULL, 1.2, 1.8e-5, KTC_PP_D(1e-4), NULL, NULL, NULL, NULL));
    EXPECT_OK0(ktc_foam_drag_K_array(&fd, 0, NULL, NULL, NULL, KTC_PP_D(1e-4), NULL, NULL, NULL, NULL));
    EXPECT_OK0(ktc_psi_array(0, NULL, NULL, NULL));
    EXPECT_OK0(ktc_mixing_length_psi_array(0, NULL, 0.027, NULL, NULL, NULL, NULL, NULL, NULL, NULL));
    check_true("null/n0_with_NULL_arrays", all);

    /* every output NULL (and *ibad NULL): KTC_OK, no crash */
    all = 1;
    EXPECT_OK0(ktc_radial_g0(&rp, 0.1, NULL, NULL));
    EXPECT_OK0(ktc_radial_g0_array(&rp, 3, x, NULL, NULL, NULL));
    EXPECT_OK0(ktc_pressure_coeff(KTC_PRESSURE_LUN, 0.1, 1.2, 3, 2540, 0.9, NULL, NULL));
    EXPECT_OK0(ktc_pressure_coeff_array(KTC_PRESSURE_LUN, 3, x, g, NULL, KTC_PP_RHO(2540), 0.9, NULL, NULL, NULL));
    EXPECT_OK0(ktc_particle_pressure(&rp, 0.1, 0.1, 2540, 0.9, NULL, NULL, NULL));
    EXPECT_OK0(ktc_particle_pressure_array(&rp, 3, x, T, KTC_PP_RHO(2540), 0.9, NULL, NULL, NULL, NULL));
    EXPECT_OK0(ktc_pl_transport_array(&pl, KTC_PP(pl.d, pl.rho_s), 3, x, T, g, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL));
    EXPECT_OK0(ktc_pl_foam_array(&pl, KTC_PP(pl.d, pl.rho_s), 3, x, T, g, NULL, 0.0, NULL, NULL, NULL, NULL));
    EXPECT_OK0(ktc_bulk_viscosity(0.1, 0.1, 1.2, 1e-4, 0.9, NULL));
    EXPECT_OK0(ktc_bulk_viscosity_array(3, x, T, g, KTC_PP_D(1e-4), 0.9, NULL, NULL));
    EXPECT_OK0(ktc_foam_viscosity(KTC_FOAM_TRANSPORT_HRENYA_SINCLAIR, 1, 0.1, 0.1, 1.2, 1e-4, 0.9, NULL));
    EXPECT_OK0(ktc_foam_viscosity_array(KTC_FOAM_TRANSPORT_GIDASPOW, 1, 3, x, T, g, KTC_PP_D(1e-4), 0.9, NULL, NULL));
    EXPECT_OK0(ktc_foam_conductivity(KTC_FOAM_TRANSPORT_SYAMLAL, 1, 0.1, 0.1, 1.2, 2540, 1e-4, 0.9, NULL));
    EXPECT_OK0(ktc_foam_conductivity_array(KTC_FOAM_TRANSPORT_GIDASPOW, 1, 3, x, T, g, KTC_PP(1e-4, 2540), 0.9, NULL, NULL));
    EXPECT_OK0(ktc_collisional_dissipation(0.1, 0.1, 1.2, 2540, 1e-4, 0.9, NULL, NULL));
    EXPECT_OK0(ktc_collisional_dissipation_array(3, x, T, g, KTC_PP(1e-4, 2540), 0.9, NULL, NULL, NULL));
    EXPECT_OK0(ktc_foam_gamma_coeff(0.1, 0.1, 1.2, 2540, 1e-4, 0.9, 1e-6, NULL));
    EXPECT_OK0(ktc_foam_gamma_coeff_array(3, x, T, g, KTC_PP(1e-4, 2540), 0.9, 1e-6, NULL, NULL));
    EXPECT_OK0(ktc_drag_dissipation(100, 0.1, NULL, NULL));
    EXPECT_OK0(ktc_drag_dissipation_array(3, g, NULL, NULL, NULL, NULL)); /* T NULL allowed without rate */
    EXPECT_OK0(ktc_foam_J2(100, 1e-4, 0.6, 0.1, 2540, 0.1, 1e-6, 1e-6, NULL));
    EXPECT_OK0(ktc_foam_J2_array(3, g, x, x, T, KTC_PP(1e-4, 2540), 1e-6, 1e-6, NULL, NULL));
    EXPECT_OK0(ktc_gas_source_coeff(&gs, 0.1, 1e-3, 2540, 1e-4, NULL));
    EXPECT_OK0(ktc_gas_source_coeff_array(&gs, 3, x, x, KTC_PP(1e-4, 2540), NULL, NULL));
    EXPECT_OK0(ktc_gas_source(&gs, 0.1, 1e-3, 2540, 1e-4, 0.6, 0.1, NULL, NULL));
    EXPECT_OK0(ktc_gas_source_array(&gs, 3, x, x, KTC_PP(1e-4, 2540), x, T, NULL, NULL, NULL));
    EXPECT_OK0(ktc_drag_wenyu(0.1, 1.2, 1.8e-5, 1e-4, 0.5, NULL, NULL));
    EXPECT_OK0(ktc_drag_wenyu_array(3, x, 1.2, 1.8e-5, KTC_PP_D(1e-4), g, NULL, NULL, NULL));
    EXPECT_OK0(ktc_slip_speed(0.5, 0.1, 1, NULL));
    EXPECT_OK0(ktc_foam_drag_K(&fd, 0.05, 0.95, 1, 1e-4, 1.2, 1.5e-5, NULL));
    EXPECT_OK0(ktc_psi(0.1, NULL, NULL));
    EXPECT_OK0(ktc_psi_array(3, x, NULL, NULL));
    EXPECT_OK0(ktc_mixing_length_nikuradse(0.01, 0.027, NULL));
    EXPECT_OK0(ktc_van_driest(10, 26, NULL));
    EXPECT_OK0(ktc_mixing_length_viscosity(1.2, 1e-3, 100, NULL));
    EXPECT_OK0(ktc_loglaw_yplus_lam(&ll, NULL));
    EXPECT_OK0(ktc_loglaw_utau(&ll, 10, 1e-3, 1.5e-5, NULL, NULL, NULL));
    EXPECT_OK0(ktc_mixing_length_psi_array(3, x, 0.027, g, T, x, NULL, NULL, NULL, NULL));
    EXPECT_OK0(ktc_eddy_viscosity_reichardt(1.2, 0.41, 0.5, 0.027, 0.01, NULL));
    EXPECT_OK0(ktc_jj_wall(&jj, 0.1, 1.2, 2540, 0.1, 0.5, NULL, NULL, NULL));
    check_true("null/NULL_outputs_skipped", all);

    /* a failing array call with ibad NULL must not crash */
    const double xbad[3] = {0.05, NAN, 0.05};
    check_status("null/ibad_NULL_on_failure", ktc_radial_g0_array(&rp, 3, xbad, o, o2, NULL),
                 KTC_ENAN);
    ib = 99;
    check_status("null/ibad_set_on_failure", ktc_radial_g0_array(&rp, 3, xbad, o, o2, &ib), KTC_ENAN);
    check_true("null/ibad_value", ib == 1);

    /* names: NULL and unknown */
    ktc_radial_model rm;
    ktc_pressure_model pm;
    ktc_foam_transport_model tm;
    ktc_foam_drag_model dm;
    check_status("names/radial_NULL_name", ktc_radial_model_from_name(NULL, &rm), KTC_EARG);
    check_status("names/radial_NULL_out", ktc_radial_model_from_name("LunSavage", NULL), KTC_EARG);
    check_status("names/radial_unknown", ktc_radial_model_from_name("lunsavage", &rm), KTC_EMODEL);
    check_status("names/radial_empty", ktc_radial_model_from_name("", &rm), KTC_EMODEL);
    check_status("names/pressure_NULL_name", ktc_pressure_model_from_name(NULL, &pm), KTC_EARG);
    check_status("names/pressure_NULL_out", ktc_pressure_model_from_name("Lun", NULL), KTC_EARG);
    check_status("names/pressure_unknown", ktc_pressure_model_from_name("Lun ", &pm), KTC_EMODEL);
    check_status("names/transport_NULL_name", ktc_foam_transport_model_from_name(NULL, &tm), KTC_EARG);
    check_status("names/transport_NULL_out", ktc_foam_transport_model_from_name("none", NULL), KTC_EARG);
    check_status("names/transport_unknown", ktc_foam_transport_model_from_name("Gidaspow2", &tm), KTC_EMODEL);
    check_status("names/drag_NULL_name", ktc_foam_drag_model_from_name(NULL, &dm), KTC_EARG);
    check_status("names/drag_NULL_out", ktc_foam_drag_model_from_name("WenYu", NULL), KTC_EARG);
    check_status("names/drag_unknown", ktc_foam_drag_model_from_name("", &dm), KTC_EMODEL);
    const int badm[] = {-1, 4, 5, 1000, INT32_MIN};
    all = 1;
    for (int i = 0; i < 5; ++i) {
        const char *s1 = ktc_radial_model_name((ktc_radial_model)badm[i]);
        const char *s2 = ktc_pressure_model_name((ktc_pressure_model)badm[i]);
        const char *s3 = ktc_foam_transport_model_name((ktc_foam_transport_model)badm[i]);
        const char *s4 = ktc_foam_drag_model_name((ktc_foam_drag_model)badm[i]);
        if (badm[i] == 4) { /* 4 is valid only for the drag models */
            if (!s1 || strcmp(s1, "unknown") || !s4 || !strcmp(s4, "unknown"))
                all = 0;
            continue;
        }
        if (!s1 || !s2 || !s3 || !s4 || strcmp(s1, "unknown") || strcmp(s2, "unknown") ||
            strcmp(s3, "unknown") || strcmp(s4, "unknown"))
            all = 0;
    }
    check_true("names/unknown_enum_values", all);
    all = 1;
    const int bads[] = {-1, 13, 1000, INT32_MIN, INT32_MAX};
    for (int i = 0; i < 5; ++i)
        if (!ktc_strerror(bads[i]) || !ktc_status_name(bads[i]))
            all = 0;
    check_true("names/unknown_status_text", all);
}

/* Every array form over KC_N cells in which every per-cell argument (the
 * particle diameter and density included, ktc_cell_props) differs from cell
 * to cell, against the scalar form at each cell, bit for bit: an array form
 * that read one cell's d or rho_s for all (or the parameter struct's d and
 * rho_s, which the wrappers set to NaN) fails here. */
static void test_cell_props(void)
{
    static const double f[KC_N] = {0.97, 1.0, 1.04};
    for (int ci = 0; ci < KC_NCASES; ++ci) {
        const kc_case *c = &kc_cases[ci];
        if (!c->array || !c->scalar)
            continue;
        for (int m = 0; m < c->nmodels; ++m) {
            double col[KC_MAXARG][KC_N], pt[KC_N][KC_MAXARG];
            for (int k = 0; k < c->nargs; ++k)
                for (int i = 0; i < KC_N; ++i) {
                    /* g0 >= 1 and eps < 1 stay in the domain for these factors */
                    const int cell = (c->percell >> k) & 1u;
                    col[k][i] = cell ? c->nom[k] * f[i] : c->nom[k];
                    pt[i][k] = col[k][i];
                }
            double aout[KC_MAXOUT * KC_N], sout[KC_MAXOUT];
            size_t ib = 99;
            char name[96];
            snprintf(name, sizeof name, "cell_props/%s/model%d", c->name, m);
            int st = c->array(c->nom, col, m, aout, &ib);
            int same = st == KTC_OK;
            for (int i = 0; i < KC_N && same; ++i) {
                same = c->scalar(pt[i], m, sout) == KTC_OK;
                for (int j = 0; j < c->nout && same; ++j)
                    same = memcmp(&aout[j * KC_N + i], &sout[j], sizeof(double)) == 0;
            }
            check_true(name, same);
        }
    }
    /* the pointers: pp NULL, or a member the function reads NULL */
    const double x[3] = {0.1, 0.1, 0.1}, T[3] = {0.1, 0.1, 0.1}, g[3] = {1.2, 1.2, 1.2};
    double o[3];
    size_t ib;
    const ktc_cell_props no_d = {NULL, x, 1}, no_rho = {x, NULL, 1};
    check_status("cell_props/null_pp",
                 ktc_foam_viscosity_array(KTC_FOAM_TRANSPORT_GIDASPOW, 1, 3, x, T, g, NULL, 0.9,
                                          o, &ib),
                 KTC_EARG);
    check_status("cell_props/null_d",
                 ktc_foam_conductivity_array(KTC_FOAM_TRANSPORT_GIDASPOW, 1, 3, x, T, g, &no_d,
                                             0.9, o, &ib),
                 KTC_EARG);
    check_status("cell_props/null_rho",
                 ktc_pressure_coeff_array(KTC_PRESSURE_LUN, 3, x, g, NULL, &no_rho, 0.9, o, NULL,
                                          &ib),
                 KTC_EARG);
    /* a bad diameter in one cell: that cell's status and index */
    const double dd[3] = {1e-4, 1e-4, -1e-4};
    const ktc_cell_props bad_d = {dd, NULL, 1};
    check_status("cell_props/bad_d_cell",
                 ktc_foam_viscosity_array(KTC_FOAM_TRANSPORT_SYAMLAL, 1, 3, x, T, g, &bad_d, 0.9, o,
                                          &ib),
                 KTC_EDIAM);
    check_true("cell_props/bad_d_index", ib == 2);
}

int main(void)
{
    ktc_test_suite = "extremes";
    test_cell_props();
    for (int i = 0; i < KC_NCASES; ++i)
        test_case(&kc_cases[i]);
    test_null();
    printf("# extremes: %d call forms, %ld argument vectors checked\n", KC_NCASES, nvectors);
    return ktc_test_done();
}
