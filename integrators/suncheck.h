/* Checking SUNDIALS calls: every call's flag is tested, and a failure names the call
 * and the flag (SUNDIALS' own name for it) in the recorded error. */
#ifndef SELM_SUNCHECK_H
#define SELM_SUNCHECK_H

#include <stdlib.h>

#include "error.h"

/* Record "CALL failed: NAME (FLAG)"; name is the malloc'd string SUNDIALS'
 * *GetReturnFlagName functions return, and is freed here. */
static inline int selm_sun_fail(const char *call, char *name, int flag) {
  int rc = selm_fail(SELM_ESOLVER, "%s failed: %s (%d)", call, name ? name : "?", flag);
  free(name);
  return rc;
}

#define SELM_SUN(call, flagname)                                                         \
  do {                                                                                   \
    int flag_ = (call);                                                                  \
    if (flag_ < 0) return selm_sun_fail(#call, flagname(flag_), flag_);                  \
  } while (0)

#endif
