/* Tests of ktc/radial.h: values, derivatives, limits, array form, errors. */
#include "ktc_test.h"

static double g0_of(double eps, void *ctx)
{
    double g;
    ktc_radial_g0((const ktc_radial_params *)ctx, eps, &g, NULL);
    return g;
}

int main(void)
{
    ktc_test_suite = "radial";
    ktc_radial_params p;
    ktc_radial_params_default(&p);
    double g, gp;

    /* value: mpmath reference (tests/c/reference_values.py) */
    check_status("lunsavage_status", ktc_radial_g0(&p, 0.05, &g, &gp), KTC_OK);
    check_rel("lunsavage_value_0.05", g, 1.1389546515332799364, 1e-14);
    ktc_radial_g0(&p, 0.3, &g, NULL);
    check_rel("lunsavage_value_0.3", g, 2.7427217406451307772, 1e-14);

    /* chi -> 1 as eps -> 0 and monotone up to eps_max */
    ktc_radial_g0(&p, 0.0, &g, NULL);
    check_rel("lunsavage_dilute_limit", g, 1.0, 0.0);
    int mono = 1;
    double prev = 0.0;
    for (int i = 0; i < 2000; ++i) {
        double eps = p.eps_max * i / 2000.0;
        ktc_radial_g0(&p, eps, &g, &gp);
        if (!(g > prev) || !(gp > 0.0))
            mono = 0;
        prev = g;
    }
    check_true("lunsavage_monotone_to_eps_max", mono);

    /* derivatives against central differences, every model */
    const ktc_radial_model models[] = {KTC_RADIAL_LUN_SAVAGE, KTC_RADIAL_FOAM_CARNAHAN_STARLING,
                                       KTC_RADIAL_FOAM_LUN_SAVAGE,
                                       KTC_RADIAL_FOAM_SINCLAIR_JACKSON};
    const double pts[] = {0.01, 0.1, 0.3, 0.45, 0.6};
    for (int m = 0; m < 4; ++m) {
        ktc_radial_params q = p;
        q.model = models[m];
        for (int k = 0; k < 5; ++k) {
            if (q.model == KTC_RADIAL_FOAM_SINCLAIR_JACKSON && pts[k] > q.eps_min_friction)
                continue; /* g0 frozen there by OpenFOAM's limiter; derivative not continued */
            char name[96];
            snprintf(name, sizeof name, "%s_dg0_fd_%.2f", ktc_radial_model_name(q.model), pts[k]);
            ktc_radial_g0(&q, pts[k], &g, &gp);
            check_fd(name, g0_of, &q, pts[k], gp, 1e-6);
        }
    }

    /* Carnahan-Starling independent value: eps = 0.3, (1 - eps/2)/(1 - eps)^3 */
    ktc_radial_params cs = p;
    cs.model = KTC_RADIAL_FOAM_CARNAHAN_STARLING;
    ktc_radial_g0(&cs, 0.3, &g, NULL);
    check_rel("carnahanstarling_value", g, (1 - 0.15) / (0.7 * 0.7 * 0.7), 1e-14);

    /* SinclairJackson value and its freeze above eps_min_friction */
    ktc_radial_params sj = p;
    sj.model = KTC_RADIAL_FOAM_SINCLAIR_JACKSON;
    ktc_radial_g0(&sj, 0.2, &g, NULL);
    check_rel("sinclairjackson_value", g, 1.0 / (1.0 - cbrt(0.2 / 0.645)), 1e-14);
    double g1, g2;
    ktc_radial_g0(&sj, 0.55, &g1, NULL);
    ktc_radial_g0(&sj, 0.7, &g2, NULL);
    check_true("sinclairjackson_frozen_above_min_friction", g1 == g2);

    /* array form bit-identical to scalar */
    double eps[64], ga[64], gpa[64], gs[64], gps[64];
    for (int i = 0; i < 64; ++i)
        eps[i] = 0.6 * i / 63.0;
    for (int m = 0; m < 4; ++m) {
        ktc_radial_params q = p;
        q.model = models[m];
        size_t bad = 99;
        check_status("array_status", ktc_radial_g0_array(&q, 64, eps, ga, gpa, &bad), KTC_OK);
        for (int i = 0; i < 64; ++i)
            ktc_radial_g0(&q, eps[i], gs + i, gps + i);
        check_bits("array_equals_scalar_g0", ga, gs, 64);
        check_bits("array_equals_scalar_dg0", gpa, gps, 64);
        /* single-output calls take the fast path: still bit-identical */
        check_status("array_g0_only_status", ktc_radial_g0_array(&q, 64, eps, ga, NULL, &bad), KTC_OK);
        check_bits("array_g0_only_equals_scalar", ga, gs, 64);
        check_status("array_dg0_only_status", ktc_radial_g0_array(&q, 64, eps, NULL, gpa, &bad), KTC_OK);
        check_bits("array_dg0_only_equals_scalar", gpa, gps, 64);
    }

    /* errors */
    check_status("err_eps_at_max", ktc_radial_g0(&p, 0.645, &g, NULL), KTC_EEPS);
    check_status("err_eps_above_max", ktc_radial_g0(&p, 0.7, &g, NULL), KTC_EEPS);
    check_status("err_eps_negative", ktc_radial_g0(&p, -1e-9, &g, NULL), KTC_EEPS);
    check_status("err_eps_nan", ktc_radial_g0(&p, NAN, &g, NULL), KTC_ENAN);
    check_status("err_eps_inf", ktc_radial_g0(&p, INFINITY, &g, NULL), KTC_ENAN);
    ktc_radial_params bad = p;
    bad.eps_max = 1.0;
    check_status("err_eps_max_1", ktc_radial_g0(&bad, 0.1, &g, NULL), KTC_EPARAM);
    bad.eps_max = NAN;
    check_status("err_eps_max_nan", ktc_radial_g0(&bad, 0.1, &g, NULL), KTC_ENAN);
    bad = sj;
    bad.eps_min_friction = 0.7;
    check_status("err_min_friction", ktc_radial_g0(&bad, 0.1, &g, NULL), KTC_EPARAM);
    bad = p;
    bad.model = (ktc_radial_model)42;
    check_status("err_model", ktc_radial_g0(&bad, 0.1, &g, NULL), KTC_EMODEL);
    check_status("err_null_params", ktc_radial_g0(NULL, 0.1, &g, NULL), KTC_EARG);
    size_t ib = 0;
    eps[17] = 0.65;
    check_status("err_array", ktc_radial_g0_array(&p, 64, eps, ga, NULL, &ib), KTC_EEPS);
    check_true("err_array_index", ib == 17);
    ib = 0;
    check_status("err_array_dg0_only", ktc_radial_g0_array(&p, 64, eps, NULL, gpa, &ib), KTC_EEPS);
    check_true("err_array_dg0_only_index", ib == 17);
    eps[17] = NAN;
    ib = 0;
    check_status("err_array_nan", ktc_radial_g0_array(&p, 64, eps, ga, NULL, &ib), KTC_ENAN);
    check_true("err_array_nan_index", ib == 17);
    check_status("err_array_null", ktc_radial_g0_array(&p, 3, NULL, ga, NULL, &ib), KTC_EARG);
    ktc_radial_model mm;
    check_status("name_lookup", ktc_radial_model_from_name("SinclairJackson", &mm), KTC_OK);
    check_true("name_roundtrip", mm == KTC_RADIAL_FOAM_SINCLAIR_JACKSON);
    check_status("name_unknown", ktc_radial_model_from_name("Foo", &mm), KTC_EMODEL);
    return ktc_test_done();
}
