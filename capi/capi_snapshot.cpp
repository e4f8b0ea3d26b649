// A scene's tables -> the SceneDesc snapshot that renders share, and the
// snapshot's render-ready Scene, built once on first use and kept while only
// the camera changes (capi_internal.h). Removed meshes, instances and lights
// leave tombstones in the tables; the snapshot packs the live ones, so ids
// stay valid after other removals.
#include "capi/capi_internal.h"

#include <chrono>
#include <variant>

namespace lucent::capi {

namespace {

bool eye_dependent(const SceneDesc& d) {
  for (const ObjectDesc& o : d.objects)
    if (!std::holds_alternative<MeshRefDesc>(o.shape)) return true;
  return false;
}

// Renumbers a material's texture slots from ids to the snapshot's images.
void remap(TextureRef& ref, int own_base) {
  if (ref.image >= kOwnImage) ref.image = own_base + (ref.image - kOwnImage);
}

}  // namespace

Snapshot::Snapshot(std::shared_ptr<const SceneDesc> desc, std::shared_ptr<MemoryBudget> budget)
    : desc_(std::move(desc)), budget_(std::move(budget)), eye_dependent_(eye_dependent(*desc_)) {}

Snapshot::~Snapshot() {
  if (builder_.joinable()) builder_.join();
}

std::shared_ptr<const Scene> Snapshot::scene_for(const CameraDesc& camera, const std::atomic<bool>& cancel,
                                                 bool* built_now) {
  std::unique_lock<std::mutex> lock(mutex_);
  *built_now = false;
  for (;;) {
    if (built_ && (!eye_dependent_ || built_eye_ == camera.location)) return built_;
    if (!building_) {
      if (error_) {
        std::exception_ptr e = error_;
        error_ = nullptr;  // the next render tries again
        std::rethrow_exception(e);
      }
      if (builder_.joinable()) builder_.join();  // a finished build for another eye
      building_ = true;
      *built_now = true;
      builder_ = std::thread([this, camera] {
        std::shared_ptr<const Scene> scene;
        std::exception_ptr error;
        try {
          MemoryBudgetScope scope(budget_);
          if (eye_dependent_) {
            SceneDesc d = *desc_;
            d.camera = camera;
            scene = Scene::build(d);
          } else {
            scene = Scene::build(*desc_);
          }
        } catch (...) {
          error = std::current_exception();
        }
        std::lock_guard<std::mutex> done(mutex_);
        if (scene) {
          built_ = std::move(scene);
          built_eye_ = camera.location;
        }
        error_ = error;
        building_ = false;
        done_cv_.notify_all();
      });
    }
    while (building_) {
      if (cancel.load()) return nullptr;
      done_cv_.wait_for(lock, std::chrono::milliseconds(5));
    }
    if (error_ && *built_now) {
      std::exception_ptr e = error_;
      error_ = nullptr;
      std::rethrow_exception(e);
    }
  }
}

void adopt(LucentScene& s, SceneDesc&& d) {
  for (ImageDesc& im : d.images) s.textures.push_back(std::make_shared<const ImageDesc>(std::move(im)));
  for (MaterialDesc& m : d.materials) s.materials.push_back({std::move(m), {}});
  for (MeshDesc& m : d.meshes) s.meshes.push_back(std::make_shared<const MeshDesc>(std::move(m)));
  for (PhysicalLightDesc& l : d.physical_lights) s.lights.emplace_back(std::move(l));
  d.images.clear();
  d.materials.clear();
  d.meshes.clear();
  d.physical_lights.clear();
  s.base = std::move(d);
}

}  // namespace lucent::capi

uint64_t LucentScene::data_bytes(bool with_textures) const {
  uint64_t bytes = 0;
  auto image = [&](const lucent::ImageDesc* im) {
    if (im && with_textures) bytes += im->pixels.bytes();
  };
  for (const auto& m : meshes)
    if (m) bytes += m->bytes();
  for (const auto& t : textures) image(t.get());
  for (const lucent::capi::MaterialRecord& r : materials)
    for (const auto& im : r.own) image(im.get());
  image(world_decoded.get());
  return bytes;
}

std::shared_ptr<lucent::MemoryBudget> LucentScene::budget() const {
  auto b = std::make_shared<lucent::MemoryBudget>(
      device ? device->memory_limit.load() : lucent::default_memory_limit(), "lucent_device_set_memory_limit");
  b->charge(data_bytes(), "the scene's meshes and textures");
  return b;
}

std::shared_ptr<lucent::capi::Snapshot> LucentScene::snapshot() const {
  using namespace lucent;
  if (snapshot_) return snapshot_;
  // The snapshot copies the meshes (and shares the images' pixels): charged
  // before copying, and the build charges the rest.
  std::shared_ptr<MemoryBudget> b = budget();
  b->charge(data_bytes(false), "the render snapshot's copy of the meshes");
  auto d = std::make_shared<SceneDesc>(base);
  d->objects.clear();
  for (const auto& t : textures) d->images.push_back(*t);
  for (const capi::MaterialRecord& r : materials) {
    MaterialDesc m = r.desc;
    if (!r.own.empty() && m.pbr) {
      const int own_base = int(d->images.size());
      for (const auto& im : r.own) d->images.push_back(*im);
      auto p = std::make_shared<PbrMaterialDesc>(*m.pbr);
      for (TextureRef* ref : {&p->base_color_tex, &p->metallic_roughness_tex, &p->normal_tex, &p->occlusion_tex,
                              &p->emissive_tex, &p->transmission_tex})
        capi::remap(*ref, own_base);
      m.pbr = p;
    }
    d->materials.push_back(std::move(m));
  }
  std::vector<int> mesh_index(meshes.size(), -1);
  for (size_t i = 0; i < meshes.size(); ++i)
    if (meshes[i]) {
      mesh_index[i] = int(d->meshes.size());
      d->meshes.push_back(*meshes[i]);
    }
  for (const ObjectDesc& o : base.objects) {
    if (const auto* ref = std::get_if<MeshRefDesc>(&o.shape)) {
      if (ref->mesh < 0 || size_t(ref->mesh) >= mesh_index.size() || mesh_index[size_t(ref->mesh)] < 0) continue;
      ObjectDesc copy = o;
      std::get<MeshRefDesc>(copy.shape).mesh = mesh_index[size_t(ref->mesh)];
      d->objects.push_back(std::move(copy));
    } else {
      d->objects.push_back(o);
    }
  }
  for (const auto& inst : instances) {
    if (!inst) continue;
    ObjectDesc o;
    o.shape = MeshRefDesc{mesh_index[size_t(inst->mesh)]};
    o.transform = inst->transform;
    o.material = 0;
    d->objects.push_back(std::move(o));
  }
  for (const auto& l : lights)
    if (l) d->physical_lights.push_back(*l);
  if (world_texture >= 0 && !d->environment.empty()) {
    EnvironmentDesc& e = d->environment.back();
    if (world_decoded) {
      e.image = int(d->images.size());
      d->images.push_back(*world_decoded);
    } else {
      e.image = world_texture;
    }
  }
  snapshot_ = std::make_shared<capi::Snapshot>(std::move(d), std::move(b));
  return snapshot_;
}
