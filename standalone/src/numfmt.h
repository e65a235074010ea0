/* Number formatting for the result files (numfmt.c). */
#ifndef RISER_NUMFMT_H
#define RISER_NUMFMT_H

#include <stddef.h>

/* the longest "%.10g" of a double, with its terminating 0 */
#define RS_G10_MAX 32

/* Writes v as snprintf(out, len, "%.10g", v) does, byte for byte, and
 * returns the length written (without the 0). len >= RS_G10_MAX for the fast
 * path; shorter buffers and the cases the fast path cannot decide exactly
 * are formatted by snprintf itself. */
int rs_format_g10(double v, char *out, size_t len);

#endif
