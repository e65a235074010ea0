/* Internal access to the structures behind the libktcriser handles, for
 * riser1d's summary writer (not part of the installed API). */
#ifndef KTC_RISER_INTERNAL_H
#define KTC_RISER_INTERNAL_H

#include "ktc/riser1d.h"
#include "case.h"
#include "riser.h"

/* The validated case of c, or NULL while c is incomplete. */
const riser_case *ktc_riser_case_internal(const ktc_riser_case *c);

/* The solver's validated case (never NULL). */
const riser_case *ktc_riser_internal_case(const ktc_riser *s);

/* The result of the last solve, or NULL before the first solve. */
const riser_result *ktc_riser_internal_result(const ktc_riser *s);

#endif
