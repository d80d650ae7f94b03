#include "units.h"

#include <stdio.h>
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

const char *selm_units_text(const selm_units *u, int m, int l, int t, char *buf,
                            size_t cap) {
  const char *name[3] = {u->mass, u->length, u->time};
  const int power[3] = {m, l, t};
  size_t used = 0;
  buf[0] = '\0';
  for (int k = 0; k < 3; k++) {
    /* reduced units name every base unit "1": no "1 1^-1 1^-2" */
    if (power[k] == 0 || !strcmp(name[k], "1") || used >= cap) continue;
    const char *sep = used ? " " : "";
    used +=
        (size_t)(power[k] == 1 ? snprintf(buf + used, cap - used, "%s%s", sep, name[k])
                               : snprintf(buf + used, cap - used, "%s%s^%d", sep, name[k],
                                          power[k]));
  }
  if (!used) snprintf(buf, cap, "1");
  return buf;
}
