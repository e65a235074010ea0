/* ktc_demo: evaluate the seed paper's closures at Table 1 conditions and
 * reproduce the local granular energy balance of the model notes (gas source
 * (10)-(11) against drag and collisional dissipation, slip 0.8 m/s). */
#include <math.h>
#include <stdio.h>
#include "ktc/ktc.h"

static int fail(const char *what, int st)
{
    fprintf(stderr, "ktc_demo: %s: %s\n", what, ktc_strerror(st));
    return 1;
}

int main(void)
{
    ktc_radial_params rp;
    ktc_pl_params pl;
    ktc_gas_source_params gs;
    ktc_radial_params_default(&rp);
    ktc_pl_params_default(&pl);
    ktc_gas_source_params_default(&gs);
    const double rho_g = 1.2, mu = 1.8e-5, slip = 0.8;
    printf("closures-c %s, seed paper Table 1: d = %g m, rho_s = %g kg/m3, e = %g, eps_max = %g\n\n",
           ktc_version(), pl.d, pl.rho_s, pl.e, rp.eps_max);
    printf("%-6s %-8s %-12s %-12s %-12s %-12s\n", "eps", "g0", "Ps/T", "nu_t(T=1)", "kappa_t(T=1)", "t2c(T=1) s");
    const double epss[] = {0.001, 0.01, 0.05, 0.1, 0.3, 0.5, 0.6};
    for (int k = 0; k < 7; ++k) {
        double g0, Ps, beta, bpe;
        ktc_pl_result r;
        int st;
        if ((st = ktc_radial_g0(&rp, epss[k], &g0, NULL)) ||
            (st = ktc_particle_pressure(&rp, epss[k], 1.0, pl.rho_s, pl.e, &Ps, NULL, NULL)) ||
            (st = ktc_drag_wenyu(epss[k], rho_g, mu, pl.d, slip, &beta, &bpe)) ||
            (st = ktc_pl_transport(&pl, epss[k], 1.0, g0, bpe / pl.rho_s, 0, 0, &r)))
            return fail("closure", st);
        printf("%-6g %-8.4f %-12.5g %-12.5g %-12.5g %-12.5g\n", epss[k], g0, Ps, r.nu_t, r.kappa_t,
               1.0 / r.inv_t2c);
    }
    printf("\nLocal granular temperature (m2/s2) where the gas source balances drag + collisional\n"
           "dissipation (no transport), slip %.1f m/s; compare the model notes' table:\n", slip);
    const double muts[] = {0.0, 1e-4, 1e-3, 7e-3};
    printf("%-6s", "eps");
    for (int j = 0; j < 4; ++j)
        printf("  mu_t=%-8g", muts[j]);
    printf("\n");
    const double epsb[] = {0.01, 0.05, 0.10};
    for (int k = 0; k < 3; ++k) {
        printf("%-6g", epsb[k]);
        for (int j = 0; j < 4; ++j) {
            double lo = 1e-9, hi = 1e4, g0, beta;
            ktc_radial_g0(&rp, epsb[k], &g0, NULL);
            ktc_drag_wenyu(epsb[k], rho_g, mu, pl.d, slip, &beta, NULL);
            for (int it = 0; it < 200; ++it) {
                double T = sqrt(lo * hi), S, I;
                int st = ktc_gas_source(&gs, epsb[k], mu + muts[j], pl.rho_s, pl.d, slip * slip, T, &S, NULL);
                if (!st)
                    st = ktc_collisional_dissipation(epsb[k], T, g0, pl.rho_s, pl.d, pl.e, NULL, &I);
                if (st)
                    return fail("energy balance", st);
                if (S + I - 3.0 * beta * T > 0)
                    lo = T;
                else
                    hi = T;
            }
            printf("  %-13.3g", sqrt(lo * hi));
        }
        printf("\n");
    }
    double g;
    int st = ktc_radial_g0(&rp, 0.7, &g, NULL);
    printf("\nOut-of-domain input is an error, not a NaN: g0(eps = 0.7 > eps_max) -> %s (%s)\n",
           ktc_status_name(st), ktc_strerror(st));
    return 0;
}
