/* Prints the C compiler's layout of every struct of lucent.h, one line per
 * struct ("Struct sizeof SIZE") and per field ("Struct.field OFFSET SIZE"),
 * for check_ctypes_layout.py, which compares it with the addon's ctypes
 * structures (blender_addon/lucent/capi.py) and checks that every field the
 * header declares is listed here. Built as strict C99, like header_c99.c. */
#include <stddef.h>
#include <stdio.h>

#include "capi/include/lucent.h"

#define STRUCT(T) printf("%s sizeof %u\n", #T, (unsigned)sizeof(T))
#define FIELD(T, f) printf("%s.%s %u %u\n", #T, #f, (unsigned)offsetof(T, f), (unsigned)sizeof(((T*)0)->f))

int main(void) {
  STRUCT(LucentRenderSettings);
  FIELD(LucentRenderSettings, struct_size);
  FIELD(LucentRenderSettings, width);
  FIELD(LucentRenderSettings, height);
  FIELD(LucentRenderSettings, samples);
  FIELD(LucentRenderSettings, integrator);
  FIELD(LucentRenderSettings, max_bounces);
  FIELD(LucentRenderSettings, max_diffuse);
  FIELD(LucentRenderSettings, max_glossy);
  FIELD(LucentRenderSettings, max_transmission);
  FIELD(LucentRenderSettings, max_transparent);
  FIELD(LucentRenderSettings, clamp_indirect);
  FIELD(LucentRenderSettings, threads);
  FIELD(LucentRenderSettings, seed);
  FIELD(LucentRenderSettings, progressive);
  FIELD(LucentRenderSettings, passes);
  FIELD(LucentRenderSettings, radiosity_samples);
  FIELD(LucentRenderSettings, radiosity_deeper_samples);

  STRUCT(LucentCamera);
  FIELD(LucentCamera, struct_size);
  FIELD(LucentCamera, kind);
  FIELD(LucentCamera, position);
  FIELD(LucentCamera, forward);
  FIELD(LucentCamera, up);
  FIELD(LucentCamera, aspect);
  FIELD(LucentCamera, yfov);
  FIELD(LucentCamera, focal_length);
  FIELD(LucentCamera, sensor_width);
  FIELD(LucentCamera, sensor_height);
  FIELD(LucentCamera, sensor_fit);
  FIELD(LucentCamera, ortho_scale);
  FIELD(LucentCamera, shift_x);
  FIELD(LucentCamera, shift_y);
  FIELD(LucentCamera, clip_start);
  FIELD(LucentCamera, clip_end);
  FIELD(LucentCamera, aperture_radius);
  FIELD(LucentCamera, focus_distance);

  STRUCT(LucentPbrMaterial);
  FIELD(LucentPbrMaterial, struct_size);
  FIELD(LucentPbrMaterial, base_color);
  FIELD(LucentPbrMaterial, metallic);
  FIELD(LucentPbrMaterial, roughness);
  FIELD(LucentPbrMaterial, emission);
  FIELD(LucentPbrMaterial, emission_strength);
  FIELD(LucentPbrMaterial, transmission);
  FIELD(LucentPbrMaterial, ior);
  FIELD(LucentPbrMaterial, double_sided);
  FIELD(LucentPbrMaterial, alpha_mode);
  FIELD(LucentPbrMaterial, alpha_cutoff);
  FIELD(LucentPbrMaterial, specular);
  FIELD(LucentPbrMaterial, base_color_texture);
  FIELD(LucentPbrMaterial, metallic_texture);
  FIELD(LucentPbrMaterial, roughness_texture);
  FIELD(LucentPbrMaterial, normal_texture);
  FIELD(LucentPbrMaterial, normal_strength);
  FIELD(LucentPbrMaterial, emission_texture);
  FIELD(LucentPbrMaterial, alpha_texture);

  STRUCT(LucentPovMaterial);
  FIELD(LucentPovMaterial, struct_size);
  FIELD(LucentPovMaterial, color);
  FIELD(LucentPovMaterial, filter);
  FIELD(LucentPovMaterial, transmit);
  FIELD(LucentPovMaterial, ambient);
  FIELD(LucentPovMaterial, diffuse);
  FIELD(LucentPovMaterial, brilliance);
  FIELD(LucentPovMaterial, phong);
  FIELD(LucentPovMaterial, phong_size);
  FIELD(LucentPovMaterial, specular);
  FIELD(LucentPovMaterial, roughness);
  FIELD(LucentPovMaterial, reflection);
  FIELD(LucentPovMaterial, metallic);
  FIELD(LucentPovMaterial, ior);

  STRUCT(LucentLight);
  FIELD(LucentLight, kind);
  FIELD(LucentLight, position);
  FIELD(LucentLight, direction);
  FIELD(LucentLight, intensity);
  FIELD(LucentLight, radius);
  FIELD(LucentLight, angle);
  FIELD(LucentLight, inner_cone);
  FIELD(LucentLight, outer_cone);
  FIELD(LucentLight, axis_u);
  FIELD(LucentLight, size);
  FIELD(LucentLight, spot_falloff);
  FIELD(LucentLight, camera_invisible);

  STRUCT(LucentMeshData);
  FIELD(LucentMeshData, struct_size);
  FIELD(LucentMeshData, positions);
  FIELD(LucentMeshData, vertex_count);
  FIELD(LucentMeshData, indices);
  FIELD(LucentMeshData, triangle_count);
  FIELD(LucentMeshData, materials);
  FIELD(LucentMeshData, loop_indices);
  FIELD(LucentMeshData, loop_count);
  FIELD(LucentMeshData, normals);
  FIELD(LucentMeshData, normals_domain);
  FIELD(LucentMeshData, uvs);
  FIELD(LucentMeshData, uvs_domain);
  FIELD(LucentMeshData, tangents);
  FIELD(LucentMeshData, tangents_domain);
  FIELD(LucentMeshData, colors);
  FIELD(LucentMeshData, colors_domain);

  STRUCT(LucentExportObject);
  FIELD(LucentExportObject, name);
  FIELD(LucentExportObject, positions);
  FIELD(LucentExportObject, normals);
  FIELD(LucentExportObject, vertex_count);
  FIELD(LucentExportObject, indices);
  FIELD(LucentExportObject, triangle_count);
  FIELD(LucentExportObject, material);
  FIELD(LucentExportObject, exact);

  STRUCT(LucentLiveCounts);
  FIELD(LucentLiveCounts, struct_size);
  FIELD(LucentLiveCounts, reserved);
  FIELD(LucentLiveCounts, devices);
  FIELD(LucentLiveCounts, scenes);
  FIELD(LucentLiveCounts, renders);
  FIELD(LucentLiveCounts, exports);
  FIELD(LucentLiveCounts, snapshots);
  return 0;
}
