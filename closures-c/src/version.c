#include "ktc/ktc.h"

const char *ktc_version(void) { return "0.1.0"; }
