/* Banded LU factorisation with partial pivoting and its solve, for the band
 * block of the Newton matrix (jacobian.c). The algorithm is LAPACK's
 * unblocked dgbtf2 / dgbtrs (Anderson et al., LAPACK Users' Guide, 3rd ed.,
 * SIAM 1999, section 2.4.2: row interchanges within the band, the fill-in
 * kept in kl extra superdiagonals), written for the narrow band of this
 * solver (kl = ku = 2 nv - 1 <= 7): GSL's gsl_linalg_LU_band_decomp does the
 * same elimination through a BLAS call per column, whose call overhead
 * exceeds its arithmetic at this width (measured: docs/standalone-benchmark.md).
 *
 * Storage: GSL's and LAPACK's band layout, one row of ab (length ld >=
 * 2 kl + ku + 1) per column j of A, with A(i, j) at ab[j ld + kl + ku + i - j]
 * for max(0, j - ku) <= i <= min(n - 1, j + kl); the first kl entries of every
 * row are the fill-in and must be zero on entry. */
#include "solver.h"

/* A(i, j) in the band layout */
#define BA(ab, ld, kv, i, j) ((ab)[(size_t)(j) * (ld) + (size_t)((kv) + (i) - (j))])

int rs_band_lu(int n, int kl, int ku, double *ab, size_t ld, unsigned *piv)
{
    const int kv = kl + ku;
    int ju = 0, singular = 0;
    for (int j = 0; j < n; ++j) {
        const int km = kl < n - 1 - j ? kl : n - 1 - j;
        /* pivot: the largest |A(j + i, j)|, i = 0..km */
        int jp = 0;
        double amax = fabs(BA(ab, ld, kv, j, j));
        for (int i = 1; i <= km; ++i) {
            const double a = fabs(BA(ab, ld, kv, j + i, j));
            if (a > amax) {
                amax = a;
                jp = i;
            }
        }
        piv[j] = (unsigned)(j + jp);
        if (!(amax > 0.0) || !isfinite(amax)) {
            singular = 1;
            continue;
        }
        const int last = j + ku + jp < n - 1 ? j + ku + jp : n - 1;
        if (last > ju)
            ju = last;
        if (jp != 0)
            for (int c = j; c <= ju; ++c) {
                double *p = &BA(ab, ld, kv, j, c), *q = &BA(ab, ld, kv, j + jp, c);
                const double t = *p;
                *p = *q;
                *q = t;
            }
        if (km > 0) {
            const double r = 1.0 / BA(ab, ld, kv, j, j);
            double *l = &BA(ab, ld, kv, j + 1, j);
            for (int i = 0; i < km; ++i)
                l[i] *= r;
            /* rank-1 update of the columns the pivot row reaches */
            for (int c = j + 1; c <= ju; ++c) {
                const double u = BA(ab, ld, kv, j, c);
                if (u == 0.0)
                    continue;
                double *a = &BA(ab, ld, kv, j + 1, c);
                for (int i = 0; i < km; ++i)
                    a[i] -= l[i] * u;
            }
        }
    }
    return singular ? KTC_ESINGULAR : KTC_OK;
}

void rs_band_solve(int n, int kl, int ku, const double *ab, size_t ld, const unsigned *piv, double *b)
{
    const int kv = kl + ku;
    /* L: the interchanges and the multipliers, column by column */
    for (int j = 0; j < n - 1; ++j) {
        const int lm = kl < n - 1 - j ? kl : n - 1 - j;
        const int p = (int)piv[j];
        if (p != j) {
            const double t = b[p];
            b[p] = b[j];
            b[j] = t;
        }
        const double bj = b[j];
        if (bj != 0.0) {
            const double *l = &BA(ab, ld, kv, j + 1, j);
            for (int i = 0; i < lm; ++i)
                b[j + 1 + i] -= l[i] * bj;
        }
    }
    /* U: back substitution, u of bandwidth kl + ku */
    for (int j = n - 1; j >= 0; --j) {
        b[j] /= BA(ab, ld, kv, j, j);
        const double bj = b[j];
        if (bj == 0.0)
            continue;
        const int i0 = j - kv > 0 ? j - kv : 0;
        const double *u = &BA(ab, ld, kv, i0, j);
        for (int i = 0; i < j - i0; ++i)
            b[i0 + i] -= u[i] * bj;
    }
}
