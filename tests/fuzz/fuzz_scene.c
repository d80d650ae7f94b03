/* libFuzzer target: the scene parser must reject or accept any input without a
 * crash, a leak or undefined behaviour, and so must the sweep points it derives from
 * an accepted scene's sweep section (run by .ci/run for a bounded time; seed corpus:
 * the shipped scenes and the malformed ones). */
#include <stddef.h>
#include <stdint.h>

#include "scene.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  selm_scene sc;
  if (selm_scene_parse("fuzz.yaml", (const char *)data, size, &sc)) return 0;
  for (int i = 0; i < sc.sweep.nvalues && i < 16; i++) {
    selm_scene pt;
    if (selm_scene_sweep_point(&sc, i, &pt) == 0) selm_scene_free(&pt);
  }
  selm_scene_free(&sc);
  return 0;
}
