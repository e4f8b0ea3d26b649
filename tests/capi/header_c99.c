/* Compiled as strict C99 (-std=c99 -pedantic-errors): proves lucent.h is
 * valid C on its own, and exposes one function the C++ tests call. */
#include "capi/include/lucent.h"

int lucent_test_c99_version_matches(void) {
  LucentRenderSettings s;
  if (lucent_render_settings_init(&s) != LUCENT_OK) return 0;
  return lucent_version() == LUCENT_VERSION && s.struct_size == sizeof(LucentRenderSettings);
}
