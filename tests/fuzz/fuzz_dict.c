/* libFuzzer target for the standalone solver's case reader: the
 * OpenFOAM-syntax dictionary parser (standalone/src/dict.c) and the case
 * schema (standalone/src/case.c), compiled into the target.
 *
 * Checks beyond "no crash, no sanitizer report":
 *  - a failure comes with a non-empty one-line message that names the file;
 *  - a parsed dictionary has at most DICT_MAX_ENTRIES terminated keys and
 *    values, each with a line number inside the file;
 *  - a case accepted by the schema has finite parameters that pass the
 *    schema's range check again (case_set_number);
 *  - the same text parses to the same result twice (no hidden state).
 * A violation aborts (a crash for libFuzzer). */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "case.h"
#include "dict.h"

#define NAME "riserDict"

static dict d1, d2; /* large: keep them off the stack */

static void fail(const char *what, const char *detail)
{
    fprintf(stderr, "fuzz_dict: %s: %s\n", what, detail);
    abort();
}

static void check_message(const char *err, size_t errlen)
{
    if (!memchr(err, 0, errlen))
        fail("error message", "not NUL-terminated");
    if (!err[0])
        fail("error message", "empty");
    if (strchr(err, '\n'))
        fail("error message is not one line", err);
    if (strncmp(err, NAME, strlen(NAME)) != 0)
        fail("error message does not name the file", err);
}

/* Every numeric parameter of an accepted case must pass the schema's own
 * range check again (case_set_number validates against the same table). */
static void check_case(const riser_case *c)
{
    const struct {
        const char *key;
        double v;
    } num[] = {
        {"R", c->phys.R}, {"g", c->phys.g}, {"gas.rho", c->phys.rho_g}, {"gas.mu", c->phys.mu},
        {"particles.d", c->phys.d}, {"particles.rho", c->phys.rho_s}, {"particles.e", c->phys.e},
        {"particles.eps_max", c->phys.eps_max}, {"wall.specularity", c->phys.phi}, {"wall.e_w", c->phys.e_w},
        {"wall.A_plus", c->model.A_plus}, {"operating.Vs", c->op.Vs}, {"operating.Gs", c->op.Gs},
        {"model.cSource", c->model.c_source}, {"grid.clustering", c->grid.clustering},
        {"solver.tolerance", c->ctl.tol}, {"solver.timeLimit", c->ctl.time_limit},
        {"sweep.from", c->sweep.from}, {"sweep.to", c->sweep.to},
    };
    riser_case tmp;
    char err[1024];
    for (size_t i = 0; i < sizeof num / sizeof num[0]; ++i) {
        if (!isfinite(num[i].v))
            fail("accepted case has a non-finite parameter", num[i].key);
        if (case_set_number(&tmp, num[i].key, num[i].v, err, sizeof err))
            fail("accepted case has a parameter outside its range", err);
    }
    if (c->grid.cells < 1 || c->ctl.max_iter < 1 || c->sweep.points < 1)
        fail("accepted case has a non-positive count", "cells, maxIterations or points");
    if (!memchr(c->sweep.key, 0, sizeof c->sweep.key))
        fail("accepted case", "sweep.key not terminated");
}

static void check_dict(const dict *d, int nlines)
{
    if (d->n > DICT_MAX_ENTRIES)
        fail("dictionary", "more entries than DICT_MAX_ENTRIES");
    for (size_t i = 0; i < d->n; ++i) {
        const dict_entry *e = &d->e[i];
        if (!memchr(e->key, 0, sizeof e->key) || !memchr(e->value, 0, sizeof e->value))
            fail("dictionary entry", "key or value not terminated");
        /* "" is a valid (empty) word: empty keys and values are left to the schema */
        if (e->line < 1 || e->line > nlines)
            fail("dictionary entry", "line number outside the file");
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char err[1024], err2[1024];
    const char *text = (const char *)data;
    int nlines = 1;
    for (size_t i = 0; i < size; ++i)
        nlines += data[i] == '\n';
    memset(err, 0, sizeof err);
    int rc = dict_read_text(&d1, NAME, text, size, err, sizeof err);
    memset(err2, 0, sizeof err2);
    int rc2 = dict_read_text(&d2, NAME, text, size, err2, sizeof err2);
    if (rc != rc2 || (rc && strcmp(err, err2)) || (!rc && d1.n != d2.n))
        fail("dict_read_text", "not deterministic");
    if (rc) {
        check_message(err, sizeof err);
        return 0;
    }
    check_dict(&d1, nlines);
    riser_case c;
    memset(err, 0, sizeof err);
    if (case_from_dict(&c, &d1, err, sizeof err)) {
        check_message(err, sizeof err);
        return 0;
    }
    check_case(&c);
    return 0;
}
