/* libFuzzer target: the scene parser must reject or accept any input without a
 * crash, a leak or undefined behaviour (run by .ci/run for a bounded time; seed
 * corpus: the shipped scenes and the malformed ones). */
#include <stddef.h>
#include <stdint.h>

#include "scene.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  selm_scene sc;
  if (selm_scene_parse("fuzz.yaml", (const char *)data, size, &sc) == 0) selm_scene_free(&sc);
  return 0;
}
