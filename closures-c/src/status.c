/* Status code text lookup. */
#include "ktc/status.h"

static const struct {
    const char *name;
    const char *text;
} ktc_status_table[] = {
    {"KTC_OK", "success"},
    {"KTC_ENAN", "input is NaN or infinite"},
    {"KTC_EEPS", "solids fraction outside [0, eps_max)"},
    {"KTC_ETEMP", "granular temperature outside its domain (must be >= 0, > 0 where singular)"},
    {"KTC_EREST", "restitution coefficient outside (0, 1]"},
    {"KTC_EDIAM", "particle diameter must be > 0"},
    {"KTC_EDENS", "density or viscosity must be > 0"},
    {"KTC_EPARAM", "parameter outside its documented range"},
    {"KTC_ESINGULAR", "singular limit of the closure reached"},
    {"KTC_EARG", "NULL pointer argument"},
    {"KTC_EMODEL", "unknown model selector"},
    {"KTC_ENOCONV", "iterative evaluation did not converge"},
    {"KTC_ERANGE", "result overflows a double"},
};

#define KTC_NSTATUS ((int)(sizeof ktc_status_table / sizeof ktc_status_table[0]))

const char *ktc_strerror(int status)
{
    if (status < 0 || status >= KTC_NSTATUS)
        return "unknown status code";
    return ktc_status_table[status].text;
}

const char *ktc_status_name(int status)
{
    if (status < 0 || status >= KTC_NSTATUS)
        return "KTC_UNKNOWN";
    return ktc_status_table[status].name;
}
