// A loaded scene turned into world-space triangle meshes with physically
// based materials, a camera and physical lights, for a host application's
// importer (lucent_scene_export; the Blender addon's POV-Ray import).
//
// Frame: the result is right-handed with y up (the C ABI's world). A POV-Ray
// scene is left-handed (x right, y up, z into the screen): when the camera's
// right vector points along up x direction, the export negates z everywhere
// (points, normals, camera, lights) and reverses the triangles' winding, so a
// right-handed host shows the image POV-Ray renders rather than its mirror.
// A scene whose camera is already right-handed (right = -(up x direction),
// e.g. glTF, or a .pov written with `right -x*...`) is passed as it is.
//
// CSG: union children are tessellated as they are; merge, intersection,
// difference and clipped_by keep the part of each part's triangles where the
// operation keeps that part's surface (inside or outside the others, by the
// solids' own inside tests), cut along the boundary (mesh_clip.h): the cut is
// as fine as the tessellation (a warning says so).
#pragma once

#include <string>
#include <vector>

#include "core/desc/scene_desc.h"
#include "core/mesh/tri_mesh.h"

namespace lucent {

struct ExportedObject {
  std::string name;
  TriMesh mesh;  // world space (the export's frame)
  PbrMaterialDesc material;
  bool exact = true;  // false: the shape or the material was approximated
};

struct SceneExport {
  std::vector<ExportedObject> objects;
  std::vector<std::string> warnings;
  CameraDesc camera;                      // in the export's frame
  std::vector<PhysicalLightDesc> lights;  // POV-Ray lights converted, then physical ones
  bool mirrored = false;                  // z was negated (a left-handed scene)
};

// Tessellates `desc`; `detail` >= 1 scales the segment counts. Throws Error
// (with the source location) for a malformed shape.
SceneExport export_scene(const SceneDesc& desc, int detail);

// True when the camera is left-handed (right along up x direction).
bool camera_left_handed(const CameraDesc& c);

}  // namespace lucent
