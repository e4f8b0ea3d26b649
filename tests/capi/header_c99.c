/* Compiled as strict C99 (-std=c99 -pedantic-errors): proves lucent.h is
 * valid C on its own, and exposes one function the C++ tests call. */
#include "capi/include/lucent.h"

int lucent_test_c99_version_matches(void) {
  LucentRenderSettings s;
  LucentCamera c;
  LucentPbrMaterial m;
  LucentPovMaterial p;
  LucentMeshData d = {0};
  LucentLight l = {0};
  if (lucent_render_settings_init(&s) != LUCENT_OK || lucent_camera_init(&c) != LUCENT_OK ||
      lucent_pbr_material_init(&m) != LUCENT_OK || lucent_pov_material_init(&p) != LUCENT_OK)
    return 0;
  d.struct_size = sizeof d;
  l.kind = LUCENT_LIGHT_DISK;
  return lucent_version() == LUCENT_VERSION && s.struct_size == sizeof(LucentRenderSettings) &&
         c.struct_size == sizeof(LucentCamera) && m.struct_size == sizeof(LucentPbrMaterial) &&
         p.struct_size == sizeof(LucentPovMaterial) && lucent_pass_channels(LUCENT_PASS_NORMAL) == 3 &&
         d.positions == 0 && l.kind == 4;
}
