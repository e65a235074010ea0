/* Allocation failure injection: every allocation that ktc_riser_new, a cold
 * solve (with and without grid sequencing), a warm sweep and an arclength
 * run make is failed in turn (ktc_riser_test_fail_allocation). Each must
 * return KTC_RISER_ENOMEM, and the handle must stay usable: the same
 * operation, run again without the failure, succeeds with the same result as
 * an undisturbed run. Run under valgrind by tests/standalone/Alltest, which
 * also finds any leak on the failure paths. Prints PASS/FAIL lines; exit
 * status 1 on any failure. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ktc/riser1d.h"

static int fails;

static void check(int ok, const char *name, const char *fmt, long a, long b)
{
    if (ok) {
        printf("PASS standalone/alloc/%s\n", name);
        return;
    }
    printf("FAIL standalone/alloc/%s: ", name);
    printf(fmt, a, b);
    printf("\n");
    fails = 1;
}

/* the paper's case on `cells` cells */
static ktc_riser_case *paper_case(const char *cells)
{
    ktc_riser_case *c;
    if (ktc_riser_case_new(&c))
        return NULL;
    if (ktc_riser_case_set(c, "R", "0.027") || ktc_riser_case_set(c, "operating.Vs", "10") ||
        ktc_riser_case_set(c, "operating.Gs", "300") || ktc_riser_case_set(c, "grid.cells", cells)) {
        ktc_riser_case_free(c);
        return NULL;
    }
    return c;
}

typedef enum { OP_NEW, OP_SOLVE, OP_SWEEP, OP_ARCLENGTH } op_kind;
static const char *const op_names[] = {"new", "cold-solve", "sweep", "arclength"};

static void on_branch(const ktc_riser_branch_point *p, void *ctx)
{
    (void)p;
    (void)ctx;
}

/* The operation on handle *s (OP_NEW creates it); its status (the sweep's
 * and arclength's negative statuses made positive) and the -dP/dz it ends
 * with (NAN if none) in *dpdz. */
static int run_op(op_kind op, const ktc_riser_case *c, ktc_riser **s, double *dpdz)
{
    char err[256];
    int st = 0;
    *dpdz = NAN;
    switch (op) {
    case OP_NEW:
        st = ktc_riser_new(s, c, err, sizeof err);
        break;
    case OP_SOLVE:
        st = ktc_riser_solve(*s);
        break;
    case OP_SWEEP:
        st = ktc_riser_sweep(*s, "operating.Gs", 300.0, 320.0, 3, 0, NULL, NULL);
        st = st < 0 ? -st : st > 0 ? KTC_RISER_ENOCONV : 0;
        break;
    case OP_ARCLENGTH:
        st = ktc_riser_arclength(*s, "operating.Gs", 330.0, 3, on_branch, NULL);
        st = st < 0 ? -st : 0;
        break;
    }
    if (!st && op != OP_NEW && op != OP_ARCLENGTH)
        ktc_riser_summary_by_name(*s, "dpdz", dpdz);
    return st;
}

/* a handle ready for op: none for OP_NEW, solved for the warm sweep */
static ktc_riser *fixture(op_kind op, const ktc_riser_case *c)
{
    ktc_riser *s = NULL;
    char err[256];
    if (op == OP_NEW)
        return NULL;
    if (ktc_riser_new(&s, c, err, sizeof err))
        return NULL;
    if (op == OP_SWEEP && ktc_riser_solve(s)) {
        ktc_riser_free(s);
        return NULL;
    }
    return s;
}

static void one_op(op_kind op, const char *cells)
{
    char name[96];
    snprintf(name, sizeof name, "%s-%s-cells", op_names[op], cells);
    ktc_riser_case *c = paper_case(cells);
    if (!c) {
        check(0, name, "cannot make the case (%ld %ld)", 0, 0);
        return;
    }
    /* the undisturbed run: its allocation count and result */
    ktc_riser *s = fixture(op, c);
    double ref;
    ktc_riser_test_fail_allocation(0);
    int st = run_op(op, c, &s, &ref);
    const long count = ktc_riser_test_fail_allocation(0);
    ktc_riser_free(s);
    if (st) {
        check(0, name, "the undisturbed run failed (status %ld, %ld allocations)", st, count);
        ktc_riser_case_free(c);
        return;
    }
    if (count == 0) {
        /* nothing to fail: the handle's buffers serve the whole operation */
        printf("PASS standalone/alloc/%s-allocates-nothing\n", name);
        ktc_riser_case_free(c);
        return;
    }
    long wrong_status = 0, first_wrong = 0, not_usable = 0, first_unusable = 0;
    for (long k = 1; k <= count; ++k) {
        s = fixture(op, c);
        if (op != OP_NEW && !s) {
            check(0, name, "cannot make the fixture (allocation %ld of %ld)", k, count);
            break;
        }
        double v;
        ktc_riser_test_fail_allocation(k);
        st = run_op(op, c, &s, &v);
        ktc_riser_test_fail_allocation(0);
        if (st != KTC_RISER_ENOMEM && !wrong_status++)
            first_wrong = k;
        /* usable afterwards: the same operation succeeds, with the same result
         * (a cold start again for the solve: the failure reset the state) */
        if (op == OP_NEW && !s)
            st = run_op(op, c, &s, &v);
        else if (op == OP_SWEEP)
            st = ktc_riser_solve(s) || run_op(op, c, &s, &v);
        else
            st = run_op(op, c, &s, &v);
        const int same = op == OP_ARCLENGTH || op == OP_NEW || v == ref;
        if ((st || !same) && !not_usable++)
            first_unusable = k;
        ktc_riser_free(s);
    }
    char nm[128];
    snprintf(nm, sizeof nm, "%s-returns-enomem", name);
    check(!wrong_status, nm, "%ld allocations failed without KTC_RISER_ENOMEM, the first at allocation %ld",
          wrong_status, first_wrong);
    snprintf(nm, sizeof nm, "%s-usable-after-failure", name);
    check(!not_usable, nm, "%ld failures left the handle unusable (or its result changed), the first at allocation %ld",
          not_usable, first_unusable);
    printf("# %s: %ld allocations, each failed in turn\n", name, count);
    ktc_riser_case_free(c);
}

int main(void)
{
    ktc_riser_init();
    one_op(OP_NEW, "40");
    one_op(OP_SOLVE, "40");
    one_op(OP_SOLVE, "100"); /* grid sequencing: a coarse grid's solver inside the solve */
    one_op(OP_SWEEP, "40");
    one_op(OP_ARCLENGTH, "40");
    return fails;
}
