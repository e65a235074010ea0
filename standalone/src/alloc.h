/* Every allocation of libktcriser goes through these, so that a failure can
 * be injected for the tests (ktc_riser_test_fail_allocation in ktc/riser1d.h)
 * and each object checks its allocations in one place. The counter is the
 * library's only state outside the handles: a test aid, off (no cost beyond
 * one compare) unless a test arms it. */
#ifndef RISER_ALLOC_H
#define RISER_ALLOC_H

#include <gsl/gsl_matrix.h>
#include <gsl/gsl_permutation.h>
#include <gsl/gsl_vector.h>
#include <stddef.h>

/* 1 if the allocation about to be made must fail (the injected failure), else 0. */
int rs_alloc_fails(void);

void *rs_malloc(size_t n);
void *rs_calloc(size_t count, size_t size);
/* n doubles, zeroed (at least one, so that NULL always means failure) */
double *rs_dalloc(size_t n);
gsl_matrix *rs_matrix_alloc(size_t n1, size_t n2);
gsl_vector_uint *rs_vector_uint_alloc(size_t n);
gsl_permutation *rs_permutation_alloc(size_t n);

/* Arm the failure: the n-th allocation from now (n >= 1) fails, and every
 * one after it succeeds again; n <= 0 disarms. Returns how many allocations
 * were made since the last call (so that a test can count the allocations of
 * an operation, then fail each in turn). */
long rs_alloc_fail_nth(long n);

#endif
