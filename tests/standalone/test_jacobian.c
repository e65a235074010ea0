/* The coloured finite-difference Jacobian of riser1d equals the true
 * directional derivative of the residual (checked at the initial state of the
 * paper case for several grids and model options). Prints PASS/FAIL lines. */
#include <stdio.h>
#include "case.h"
#include "riser.h"
#include "solver.h"
#include "ktc/riser1d.h"

/* Directional-derivative check of the coloured Jacobian at the current state:
 * returns max_k |(J v)_k - (F(x + t v) - F(x))_k / t| / max_k |(J v)_k|.
 * It proves the coloured Jacobian is the true one. */
static double check_jacobian(riser_solver *s, unsigned seed)
{
    const int n = s->n, nt = s->nt;
    if (s->need_guess)
        rs_guess_reset(s);
    if (rs_evaluate(s, s->x, s->F, s->absF, s->contrib))
        return INFINITY;
    memcpy(s->eps_guess, s->stage.eps, (size_t)s->N * sizeof(double));
    if (rs_jacobian_assemble(s, s->x, s->F, s->contrib, 0))
        return INFINITY;
    double *v = malloc((size_t)nt * sizeof(double)), *Jv = calloc((size_t)nt, sizeof(double));
    srand(seed);
    for (int k = 0; k < nt; ++k)
        v[k] = ((double)rand() / RAND_MAX - 0.5) * (k < n ? 0.1 : (k == n ? 10.0 : 0.01));
    for (int i = 0; i < n; ++i) {
        for (int j = i - LB; j <= i + UB; ++j)
            if (j >= 0 && j < n)
                Jv[i] += gsl_matrix_get(s->jac.AB, (size_t)j, (size_t)(UB + LB + i - j)) * v[j];
        for (int g = 0; g < RISER_NG; ++g)
            Jv[i] += gsl_matrix_get(s->jac.Bm, (size_t)i, (size_t)g) * v[n + g];
    }
    for (int k = 0; k < RISER_NG; ++k) {
        for (int j = 0; j < n; ++j)
            Jv[n + k] += gsl_matrix_get(s->jac.Cm, (size_t)k, (size_t)j) * v[j];
        for (int g = 0; g < RISER_NG; ++g)
            Jv[n + k] += gsl_matrix_get(s->jac.Dm, (size_t)k, (size_t)g) * v[n + g];
    }
    const double t = 1e-6;
    for (int k = 0; k < nt; ++k)
        s->xt[k] = s->x[k] + t * v[k];
    double err = 0;
    if (rs_evaluate(s, s->xt, s->Ft, NULL, s->contribt))
        err = INFINITY;
    double jmax = 0;
    for (int k = 0; k < nt; ++k) {
        double fd = (s->Ft[k] - s->F[k]) / t;
        double e = fabs(fd - Jv[k]) / (s->absF[k] + 1e-300);
        if (e > err)
            err = e;
        if (fabs(Jv[k]) / (s->absF[k] + 1e-300) > jmax)
            jmax = fabs(Jv[k]) / (s->absF[k] + 1e-300);
    }
    free(v);
    free(Jv);
    return err / (jmax + 1e-300);
}

/* The local and the full finite-difference Jacobians at the current state
 * (forward differences, or with central 1 the central differences a refused
 * Newton step asks for): the number of entries (band block, B, C, D) in
 * which they differ (as values: +0 and -0 are equal); -1 on a closure
 * error: the test of solver.jacobian local. */
static long compare_jacobians(riser_solver *s, int central)
{
    s->jac.central = central;
    gsl_matrix *m[4] = {s->jac.AB, s->jac.Bm, s->jac.Cm, s->jac.Dm}, *copy[4];
    long ndiff = -1;
    if (s->need_guess)
        rs_guess_reset(s);
    if (rs_evaluate(s, s->x, s->F, s->absF, s->contrib))
        return -1;
    int st = rs_jacobian_assemble(s, s->x, s->F, s->contrib, 0);
    for (int k = 0; k < 4; ++k) {
        copy[k] = gsl_matrix_alloc(m[k]->size1, m[k]->size2);
        gsl_matrix_memcpy(copy[k], m[k]);
    }
    if (!st)
        st = rs_evaluate(s, s->x, s->F, s->absF, s->contrib);
    if (!st)
        st = rs_jacobian_assemble(s, s->x, s->F, s->contrib, 1);
    if (!st) {
        ndiff = 0;
        for (int k = 0; k < 4; ++k)
            for (size_t i = 0; i < m[k]->size1; ++i)
                for (size_t j = 0; j < m[k]->size2; ++j)
                    ndiff += gsl_matrix_get(m[k], i, j) != gsl_matrix_get(copy[k], i, j);
    }
    for (int k = 0; k < 4; ++k)
        gsl_matrix_free(copy[k]);
    s->jac.central = 0;
    return ndiff;
}

/* The band LU of band.c against GSL's on random band matrices of the
 * solver's widths (nv 3 and 4), weak diagonals so that rows are interchanged:
 * the largest |x - x_gsl| / max |x_gsl| of the solves; and a zero column must
 * be reported singular. Returns the number of failures. */
static int check_band_lu(void)
{
    int nfail = 0;
    unsigned seed = 12345u;
    for (int nv = 3; nv <= 4; ++nv) {
        const int kl = 2 * nv - 1, ku = kl, n = 40 * nv, ld = 2 * kl + ku + 1;
        gsl_matrix *a = gsl_matrix_calloc((size_t)n, (size_t)ld), *b = gsl_matrix_calloc((size_t)n, (size_t)ld);
        gsl_vector_uint *pa = gsl_vector_uint_alloc((size_t)n), *pb = gsl_vector_uint_alloc((size_t)n);
        double x[200], y[200];
        for (int j = 0; j < n; ++j)
            for (int i = j - ku; i <= j + kl; ++i)
                if (i >= 0 && i < n) {
                    seed = seed * 1103515245u + 12345u;
                    double v = (double)(seed >> 8) / 16777216.0 - 0.5;
                    if (i == j)
                        v *= 0.01; /* weak diagonal: pivoting needed */
                    gsl_matrix_set(a, (size_t)j, (size_t)(kl + ku + i - j), v);
                }
        gsl_matrix_memcpy(b, a);
        int sa = rs_band_lu(n, kl, ku, a->data, a->tda, pa->data);
        int sb = gsl_linalg_LU_band_decomp((size_t)n, (size_t)kl, (size_t)ku, b, pb);
        for (int i = 0; i < n; ++i)
            x[i] = y[i] = sin(1.0 + i);
        rs_band_solve(n, kl, ku, a->data, a->tda, pa->data, x);
        gsl_vector_view yv = gsl_vector_view_array(y, (size_t)n);
        gsl_linalg_LU_band_svx((size_t)kl, (size_t)ku, b, pb, &yv.vector);
        double dmax = 0, ymax = 0;
        for (int i = 0; i < n; ++i) {
            dmax = fmax(dmax, fabs(x[i] - y[i]));
            ymax = fmax(ymax, fabs(y[i]));
        }
        const int ok = sa == 0 && sb == 0 && dmax <= 1e-10 * ymax;
        nfail += !ok;
        printf("%s standalone/band_lu_equals_gsl_nv%d: max |x - x_gsl| / max |x_gsl| %.2e\n", ok ? "PASS" : "FAIL",
               nv, dmax / (ymax + 1e-300));
        /* a zero column: singular */
        for (int i = 0; i < ld; ++i)
            gsl_matrix_set(b, (size_t)(n / 2), (size_t)i, 0.0);
        gsl_matrix_memcpy(a, b);
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < kl; ++i)
                gsl_matrix_set(a, (size_t)j, (size_t)i, 0.0);
        const int ss = rs_band_lu(n, kl, ku, a->data, a->tda, pa->data);
        nfail += ss != KTC_ESINGULAR;
        printf("%s standalone/band_lu_singular_nv%d: status %d\n", ss == KTC_ESINGULAR ? "PASS" : "FAIL", nv, ss);
        gsl_matrix_free(a);
        gsl_matrix_free(b);
        gsl_vector_uint_free(pa);
        gsl_vector_uint_free(pb);
    }
    return nfail;
}

int main(int argc, char **argv)
{
    if (argc < 2)
        return 2;
    ktc_riser_init(); /* GSL's error handler off, as every user of riser.c needs */
    if (check_band_lu())
        return 1;
    const char *opts[][5] = {{"grid.cells=8", "", "", "", ""},
                             {"grid.cells=50", "", "", "", ""},
                             {"grid.cells=200", "", "", "", ""},
                             {"grid.cells=100", "wall.gas=wallFunction", "grid.clustering=0", "", ""},
                             {"grid.cells=60", "model.gasSource=off", "particles.e=1", "", ""},
                             {"grid.cells=60", "geometry=channel", "model.psi=off", "", ""},
                             {"grid.cells=40", "model.eddyViscosity=kl", "", "", ""},
                             {"grid.cells=40", "model.eddyViscosity=kl", "wall.gas=wallFunction", "", ""},
                             {"grid.cells=40", "wall.model=johnsonJackson", "model.preset=asWritten", "", ""},
                             {"grid.cells=40", "model.psi=on", "model.eddyViscosity=kl", "", ""},
                             {"grid.cells=30", "model.sourceForm=simonin", "model.psi=on", "", ""},
                             {"grid.cells=30", "model.eddyViscosity=reichardt", "model.klParticleSink=on", "", ""},
                             {"grid.cells=40", "model.radialMomentum=off", "", "", ""},
                             {"grid.cells=40", "model.radialMomentum=off", "wall.model=johnsonJackson", "", ""},
                             {"grid.cells=30", "model.radialMomentum=off", "model.eddyViscosity=kl", "", ""},
                             {"grid.cells=30", "model.drag=syamlalOBrien", "model.psi=on", "", ""},
                             {"grid.cells=30", "model.sourceForm=simonin", "model.eddyViscosity=kl", "", ""},
                             {"grid.cells=30", "model.sourceForm=simonin", "model.radialMomentum=off", "", ""},
                             {"grid.cells=20", "model.eddyViscosity=kEpsilon", "wall.gas=wallFunction", "", ""},
                             {"grid.cells=20", "model.eddyViscosity=kEpsilon", "wall.gas=wallFunction", "model.sourceForm=simonin", ""},
                             {"grid.cells=20", "model.eddyViscosity=kEpsilon", "wall.gas=wallFunction", "model.kineticTheory=ahmadi", ""},
                             {"grid.cells=20", "model.eddyViscosity=kEpsilon", "wall.gas=wallFunction", "model.kineticTheory=lun1984", ""},
                             {"grid.cells=30", "model.kineticTheory=lun1984", "model.psi=on", "", ""},
                             {"grid.cells=20", "model.eddyViscosity=kEpsilon", "wall.gas=wallFunction", "model.sourceForm=simonin",
                              "model.kFaceDiffusivity=harmonic"},
                             {"grid.cells=20", "model.eddyViscosity=kEpsilon", "wall.gas=wallFunction", "model.kineticTheory=ahmadi",
                              "model.kFaceDiffusivity=harmonic"},
                             {"grid.cells=20", "model.eddyViscosity=kEpsilon", "wall.gas=wallFunction", "model.psi=on",
                              "model.kFaceDiffusivity=harmonic"},
                             {"grid.cells=30", "model.eddyViscosity=kEpsilon", "wall.gas=wallFunction", "model.radialMomentum=off",
                              "model.kFaceDiffusivity=harmonic"},
                             {"grid.cells=40", "model.filteredDrag=igciSundaresan", "model.preset=asWritten", "", ""},
                             {"grid.cells=5", "", "", "", ""}};
    int nfail = 0;
    for (size_t k = 0; k < sizeof opts / sizeof opts[0]; ++k) {
        static dict d;
        char err[512];
        riser_case c;
        if (dict_read_file(&d, argv[1], err, sizeof err)) {
            printf("FAIL standalone/jacobian: %s\n", err);
            return 1;
        }
        for (int j = 0; j < 5; ++j)
            if (opts[k][j][0] && dict_override(&d, opts[k][j], err, sizeof err))
                return 1;
        if (case_from_dict(&c, &d, err, sizeof err)) {
            printf("FAIL standalone/jacobian: %s\n", err);
            return 1;
        }
        riser_solver *s = riser_create(&c);
        double e = check_jacobian(s, 7u + (unsigned)k);
        /* solver.jacobian local re-evaluates the closures only where a
         * perturbation reaches: the same finite differences, entry for entry */
        long nd = compare_jacobians(s, 0), ndc = compare_jacobians(s, 1);
        riser_free(s);
        /* FD noise with t = 1e-6 is O(1e-6); a wrong colouring gives O(1) */
        int ok = e < 1e-4;
        nfail += !ok;
        char tag[512] = "";
        for (int j = 0; j < 5; ++j)
            if (j < 3 || opts[k][j][0])
                snprintf(tag + strlen(tag), sizeof tag - strlen(tag), "%s%s", j ? "_" : "", opts[k][j]);
        printf("%s standalone/jacobian_%s: relative error %.2e\n", ok ? "PASS" : "FAIL", tag, e);
        nfail += nd != 0;
        printf("%s standalone/jacobian_local_equals_full_%s: %ld entries differ\n", nd == 0 ? "PASS" : "FAIL", tag, nd);
        nfail += ndc != 0;
        printf("%s standalone/jacobian_central_local_equals_full_%s: %ld entries differ\n", ndc == 0 ? "PASS" : "FAIL",
               tag, ndc);
    }
    return nfail ? 1 : 0;
}
