#include "units.h"

#include <string.h>

#include "error.h"

/* Paper units: amu, nm, ns, K with k_B = 8.31447e3 amu nm^2 ns^-2 K^-1 (Appendix C). */
static const selm_units systems[] = {
    {SELM_UNITS_PAPER, "paper", "nm", "ns", "amu", "K", 8.31447e3},
    {SELM_UNITS_SI, "si", "m", "s", "kg", "K", 1.380649e-23},
    {SELM_UNITS_REDUCED, "reduced", "1", "1", "1", "1", 1.0},
};

int selm_units_lookup(const char *name, selm_units *units) {
  for (size_t i = 0; i < sizeof systems / sizeof systems[0]; i++)
    if (!strcmp(systems[i].name, name)) {
      *units = systems[i];
      return SELM_OK;
    }
  return SELM_EINVAL;
}
