/* The allocation layer of alloc.h, with its failure injection. */
#include "alloc.h"

#include <stdlib.h>

/* _Thread_local: tests in different threads count their own allocations */
static _Thread_local long countdown; /* > 0: allocations until the failing one */
static _Thread_local long made;      /* allocations since the last rs_alloc_fail_nth */

int rs_alloc_fails(void)
{
    ++made;
    if (countdown > 0 && --countdown == 0)
        return 1;
    return 0;
}

long rs_alloc_fail_nth(long n)
{
    const long m = made;
    made = 0;
    countdown = n > 0 ? n : 0;
    return m;
}

void *rs_malloc(size_t n) { return rs_alloc_fails() ? NULL : malloc(n ? n : 1); }

void *rs_calloc(size_t count, size_t size)
{
    return rs_alloc_fails() ? NULL : calloc(count ? count : 1, size ? size : 1);
}

double *rs_dalloc(size_t n) { return rs_calloc(n, sizeof(double)); }

gsl_matrix *rs_matrix_alloc(size_t n1, size_t n2) { return rs_alloc_fails() ? NULL : gsl_matrix_alloc(n1, n2); }

gsl_vector_uint *rs_vector_uint_alloc(size_t n) { return rs_alloc_fails() ? NULL : gsl_vector_uint_alloc(n); }

gsl_permutation *rs_permutation_alloc(size_t n) { return rs_alloc_fails() ? NULL : gsl_permutation_alloc(n); }
