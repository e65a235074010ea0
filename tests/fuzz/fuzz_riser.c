/* libFuzzer target for riser1d as a whole: the case reader (dict.c, case.c)
 * and, for every case it accepts, the solver (riser.c) on a coarse grid.
 *
 * An accepted case is solved with at most 16 cells, 60 Newton iterations and
 * a 0.2 s time limit (so one input stays cheap); the sweep keys are ignored.
 * Checks beyond "no crash, no sanitizer report, no leak":
 *  - riser_create succeeds for every accepted case (the schema's ranges are
 *    the solver's domain);
 *  - riser_solve returns 0 exactly when the result says converged, with a
 *    NUL-terminated message and strategy either way;
 *  - a converged result has a finite -dP/dz and mean solids fraction in
 *    (0, eps_max), and finite profiles with 0 < eps < eps_max and T > 0.
 * A violation aborts (a crash for libFuzzer). */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "case.h"
#include "dict.h"
#include "riser.h"

static dict d; /* large: keep it off the stack */

static void fail(const char *what, const char *detail)
{
    fprintf(stderr, "fuzz_riser: %s: %s\n", what, detail);
    abort();
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char err[1024];
    if (dict_read_text(&d, "riserDict", (const char *)data, size, err, sizeof err))
        return 0;
    riser_case c;
    if (case_from_dict(&c, &d, err, sizeof err))
        return 0;
    if (c.grid.cells > 16)
        c.grid.cells = 16;
    if (c.ctl.max_iter > 60)
        c.ctl.max_iter = 60;
    if (!(c.ctl.time_limit <= 0.2))
        c.ctl.time_limit = 0.2;
    riser_solver *s = riser_create(&c);
    if (!s)
        fail("riser_create", "NULL for an accepted case");
    riser_result r;
    memset(&r, 0, sizeof r);
    const int st = riser_solve(s, &c, &r);
    if (!memchr(r.message, 0, sizeof r.message) || !memchr(r.strategy, 0, sizeof r.strategy))
        fail("riser_solve", "message or strategy not terminated");
    if ((st == 0) != (r.converged != 0))
        fail("riser_solve", "status and converged disagree");
    if (r.converged) {
        if (!isfinite(r.dpdz) || !(r.mean_eps > 0.0 && r.mean_eps < c.phys.eps_max))
            fail("converged result", "non-finite -dP/dz or mean solids fraction outside (0, eps_max)");
        int n = 0;
        const riser_profiles *p = riser_get_profiles(s, &n);
        if (!p || n != c.grid.cells)
            fail("profiles", "missing or of the wrong length");
        for (int i = 0; i < n; ++i)
            if (!(p->eps[i] > 0.0 && p->eps[i] < c.phys.eps_max) || !(p->T[i] > 0.0) || !isfinite(p->U[i]) ||
                !isfinite(p->V[i]))
                fail("converged profiles", "eps outside (0, eps_max), T <= 0 or a non-finite velocity");
    }
    riser_free(s);
    return 0;
}
