/* The coloured finite-difference Jacobian of riser1d equals the true
 * directional derivative of the residual (checked at the initial state of the
 * paper case for several grids and model options). Prints PASS/FAIL lines. */
#include <stdio.h>
#include "case.h"
#include "riser.h"
#include "ktc/riser1d.h"

int main(int argc, char **argv)
{
    if (argc < 2)
        return 2;
    ktc_riser_init(); /* GSL's error handler off, as every user of riser.c needs */
    const char *opts[][3] = {{"grid.cells=8", "", ""},
                             {"grid.cells=50", "", ""},
                             {"grid.cells=200", "", ""},
                             {"grid.cells=100", "wall.gas=wallFunction", "grid.clustering=0"},
                             {"grid.cells=60", "model.gasSource=off", "particles.e=1"},
                             {"grid.cells=60", "geometry=channel", "model.psi=off"},
                             {"grid.cells=40", "model.eddyViscosity=kl", ""},
                             {"grid.cells=40", "model.eddyViscosity=kl", "wall.gas=wallFunction"},
                             {"grid.cells=40", "wall.model=johnsonJackson", "model.preset=asWritten"},
                             {"grid.cells=40", "model.psi=on", "model.eddyViscosity=kl"},
                             {"grid.cells=30", "model.sourceForm=simonin", "model.psi=on"},
                             {"grid.cells=30", "model.eddyViscosity=reichardt", "model.klParticleSink=on"},
                             {"grid.cells=5", "", ""}};
    int nfail = 0;
    for (size_t k = 0; k < sizeof opts / sizeof opts[0]; ++k) {
        static dict d;
        char err[512];
        riser_case c;
        if (dict_read_file(&d, argv[1], err, sizeof err)) {
            printf("FAIL standalone/jacobian: %s\n", err);
            return 1;
        }
        for (int j = 0; j < 3; ++j)
            if (opts[k][j][0] && dict_override(&d, opts[k][j], err, sizeof err))
                return 1;
        if (case_from_dict(&c, &d, err, sizeof err)) {
            printf("FAIL standalone/jacobian: %s\n", err);
            return 1;
        }
        riser_solver *s = riser_create(&c);
        double e = riser_check_jacobian(s, 7u + (unsigned)k);
        /* solver.jacobian local re-evaluates the closures only where a
         * perturbation reaches: the same finite differences, entry for entry */
        long nd = riser_compare_jacobians(s);
        riser_free(s);
        /* FD noise with t = 1e-6 is O(1e-6); a wrong colouring gives O(1) */
        int ok = e < 1e-4;
        nfail += !ok;
        printf("%s standalone/jacobian_%s_%s_%s%s: relative error %.2e\n", ok ? "PASS" : "FAIL",
               opts[k][0], opts[k][1], opts[k][2], "", e);
        nfail += nd != 0;
        printf("%s standalone/jacobian_local_equals_full_%s_%s_%s: %ld entries differ\n", nd == 0 ? "PASS" : "FAIL",
               opts[k][0], opts[k][1], opts[k][2], nd);
    }
    return nfail ? 1 : 0;
}
