/* Validity checks of a converged state (validity.c): where the result is
 * outside the model's range. */
#ifndef RISER_VALIDITY_H
#define RISER_VALIDITY_H

#include "result.h"
#include "riser_case.h"

/* Fill res's validity fields from the case and the converged result (the
 * energy budget and mean_eps must be set); returns res->validity. */
unsigned riser_validity(const riser_case *c, const riser_profiles *p, int ncells, riser_result *res);

/* Check k (0 <= k < RISER_VALID_NCHECKS): its name ("terminalVelocity", ...)
 * and, when it failed (bit set in res->validity), a one-line message in
 * engineering terms into buf; returns the name, or NULL for k out of range. */
const char *riser_validity_check(int k, const riser_case *c, const riser_result *res, char *buf, size_t n);

#endif
