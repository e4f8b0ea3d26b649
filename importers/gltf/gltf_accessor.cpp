// Bounds-checked reading of glTF accessors: every component type, normalized
// integers, byteStride (interleaved views), accessors without a bufferView
// (zeros) and sparse substitutions. Every byte range is checked against its
// bufferView and buffer before anything is read; a bad one is an Error with
// the JSON path and the offending byte range.
#include <cmath>
#include <cstring>

#include "core/base/memory_budget.h"
#include "importers/gltf/gltf_internal.h"

namespace lucent::gltf {

namespace {

int component_size(int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return 2;
    case TINYGLTF_COMPONENT_TYPE_INT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return 4;
    default:
      return 0;
  }
}

int type_components(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return 1;
    case TINYGLTF_TYPE_VEC2:
      return 2;
    case TINYGLTF_TYPE_VEC3:
      return 3;
    case TINYGLTF_TYPE_VEC4:
      return 4;
    case TINYGLTF_TYPE_MAT2:
      return 4;
    case TINYGLTF_TYPE_MAT3:
      return 9;
    case TINYGLTF_TYPE_MAT4:
      return 16;
    default:
      return 0;
  }
}

// One component at `p` (little-endian, as glTF stores it), normalized when
// asked: unsigned n-bit c / (2^n - 1), signed max(c / (2^(n-1) - 1), -1).
double read_component(const unsigned char* p, int type, bool normalized) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      int8_t v;
      std::memcpy(&v, p, 1);
      return normalized ? std::max(v / 127.0, -1.0) : double(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return normalized ? p[0] / 255.0 : double(p[0]);
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      int16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? std::max(v / 32767.0, -1.0) : double(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      uint16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? v / 65535.0 : double(v);
    }
    case TINYGLTF_COMPONENT_TYPE_INT: {
      int32_t v;
      std::memcpy(&v, p, 4);
      return normalized ? std::max(v / 2147483647.0, -1.0) : double(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
      uint32_t v;
      std::memcpy(&v, p, 4);
      return normalized ? v / 4294967295.0 : double(v);
    }
    default: {
      float v;
      std::memcpy(&v, p, 4);
      return double(v);
    }
  }
}

using u128 = unsigned __int128;

std::string range_str(u128 begin, u128 end) {
  auto s = [](u128 v) {
    if (v > u128(UINT64_MAX)) return std::string("(overflow)");
    return std::to_string(uint64_t(v));
  };
  return s(begin) + ".." + s(end);
}

// The bytes of bufferView `view`, checked against its buffer.
const unsigned char* view_bytes(const Context& ctx, int view, const std::string& path,
                                size_t& length) {
  const tinygltf::Model& m = ctx.model;
  if (view < 0 || size_t(view) >= m.bufferViews.size())
    ctx.fail(path, "bufferView " + std::to_string(view) + " does not exist (the file has " +
                       std::to_string(m.bufferViews.size()) + ")");
  const tinygltf::BufferView& bv = m.bufferViews[size_t(view)];
  std::string vpath = at("bufferViews", size_t(view));
  if (bv.buffer < 0 || size_t(bv.buffer) >= m.buffers.size())
    ctx.fail(vpath, "buffer " + std::to_string(bv.buffer) + " does not exist (the file has " +
                        std::to_string(m.buffers.size()) + ")");
  const tinygltf::Buffer& buf = m.buffers[size_t(bv.buffer)];
  u128 end = u128(bv.byteOffset) + u128(bv.byteLength);
  if (end > u128(buf.data.size()))
    ctx.fail(vpath, "reads bytes " + range_str(bv.byteOffset, end) + " of buffer " +
                        std::to_string(bv.buffer) + " (size " + std::to_string(buf.data.size()) +
                        ")");
  length = bv.byteLength;
  return buf.data.data() + bv.byteOffset;
}

// Charges an accessor's values (doubles) to the memory budget before they are
// allocated; over the budget is an error naming the accessor.
void charge(const Context& ctx, const std::string& path, const std::string& name,
            const AccessorData& d) {
  try {
    charge_memory(uint64_t(d.count) * uint64_t(d.components), sizeof(double),
                  name + ", " + std::to_string(d.count) + " elements");
  } catch (const MemoryLimitError& e) {
    ctx.fail(path, e.what());
  }
}

// Checks that `count` elements of `elem` bytes, `stride` apart from
// `offset`, lie inside a view of `length` bytes.
void check_range(const Context& ctx, const std::string& path, const std::string& what,
                 size_t offset, size_t count, size_t stride, size_t elem, int view, size_t length) {
  if (count == 0) return;
  u128 end = u128(offset) + u128(stride) * u128(count - 1) + u128(elem);
  if (end > u128(length))
    ctx.fail(path, what + " reads bytes " + range_str(offset, end) + " of bufferView " +
                       std::to_string(view) + " (size " + std::to_string(length) + ")");
}

}  // namespace

AccessorData read_accessor(const Context& ctx, int index, const std::string& path) {
  const tinygltf::Model& m = ctx.model;
  if (index < 0 || size_t(index) >= m.accessors.size())
    ctx.fail(path, "accessor " + std::to_string(index) + " does not exist (the file has " +
                       std::to_string(m.accessors.size()) + ")");
  const tinygltf::Accessor& a = m.accessors[size_t(index)];
  std::string name = "accessor " + std::to_string(index);
  AccessorData d;
  d.components = type_components(a.type);
  d.component_type = a.componentType;
  d.normalized = a.normalized;
  int csize = component_size(a.componentType);
  if (d.components == 0) ctx.fail(path, name + " has an unknown type");
  if (csize == 0)
    ctx.fail(path, name + " has an unknown componentType " + std::to_string(a.componentType));
  if (a.normalized && (a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT))
    ctx.fail(path, name + " is normalized but its components are floats");
  d.count = a.count;
  // Matrices of 1- and 2-byte components pad each column to 4 bytes.
  int rows = a.type == TINYGLTF_TYPE_MAT2   ? 2
             : a.type == TINYGLTF_TYPE_MAT3 ? 3
             : a.type == TINYGLTF_TYPE_MAT4 ? 4
                                            : 0;
  size_t column_stride = rows > 0 ? (size_t(rows * csize) + 3) / 4 * 4 : 0;
  size_t elem =
      rows > 0 ? column_stride * size_t(d.components / rows) : size_t(csize) * size_t(d.components);

  // With a bufferView the range check bounds the count (and so the
  // allocation) by the view's size.
  if (a.bufferView < 0 && !a.sparse.isSparse && a.count > 0)
    ctx.fail(path, name + " has neither a bufferView nor sparse values");
  if (a.bufferView >= 0) {
    size_t length = 0;
    const unsigned char* bytes = view_bytes(ctx, a.bufferView, path, length);
    size_t stride = m.bufferViews[size_t(a.bufferView)].byteStride;
    if (stride == 0) stride = elem;
    if (stride < elem)
      ctx.fail(path, name + ": byteStride " + std::to_string(stride) +
                         " is smaller than the element (" + std::to_string(elem) + " bytes)");
    check_range(ctx, path, name, a.byteOffset, a.count, stride, elem, a.bufferView, length);
    charge(ctx, path, name, d);
    d.values.resize(d.count * size_t(d.components));
    for (size_t i = 0; i < d.count; ++i) {
      const unsigned char* e = bytes + a.byteOffset + i * stride;
      for (int c = 0; c < d.components; ++c) {
        size_t off = rows > 0 ? size_t(c / rows) * column_stride + size_t(c % rows * csize)
                              : size_t(c * csize);
        d.values[i * size_t(d.components) + size_t(c)] =
            read_component(e + off, a.componentType, a.normalized);
      }
    }
  } else {
    // Only sparse values give this accessor data: its count is not bounded
    // by any buffer, so cap it (2^26 elements) rather than allocate blindly.
    if (d.count > (size_t(1) << 26))
      ctx.fail(path, name + ": count " + std::to_string(d.count) +
                         " is too large for an accessor without a bufferView");
    charge(ctx, path, name, d);
    d.values.assign(d.count * size_t(d.components), 0.0);
  }

  if (a.sparse.isSparse) {
    std::string spath = path + " (" + name + ".sparse)";
    if (a.sparse.count < 0 || size_t(a.sparse.count) > d.count)
      ctx.fail(spath, "sparse count " + std::to_string(a.sparse.count) +
                          " exceeds the accessor's count " + std::to_string(d.count));
    size_t n = size_t(a.sparse.count);
    int itype = a.sparse.indices.componentType;
    if (itype != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
        itype != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        itype != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
      ctx.fail(spath, "sparse indices must be unsigned byte, short or int");
    if (a.sparse.indices.byteOffset < 0 || a.sparse.values.byteOffset < 0)
      ctx.fail(spath, "negative byteOffset");
    size_t ilen = 0, vlen = 0;
    const unsigned char* ib = view_bytes(ctx, a.sparse.indices.bufferView, spath, ilen);
    const unsigned char* vb = view_bytes(ctx, a.sparse.values.bufferView, spath, vlen);
    size_t isize = size_t(component_size(itype));
    check_range(ctx, spath, "sparse indices", size_t(a.sparse.indices.byteOffset), n, isize, isize,
                a.sparse.indices.bufferView, ilen);
    check_range(ctx, spath, "sparse values", size_t(a.sparse.values.byteOffset), n, elem, elem,
                a.sparse.values.bufferView, vlen);
    ib += a.sparse.indices.byteOffset;
    vb += a.sparse.values.byteOffset;
    for (size_t k = 0; k < n; ++k) {
      double target = read_component(ib + k * isize, itype, false);
      if (target >= double(d.count))
        ctx.fail(spath, "sparse index " + std::to_string(uint64_t(target)) + " (entry " +
                            std::to_string(k) + ") >= the accessor's count " +
                            std::to_string(d.count));
      size_t t = size_t(target);
      for (int c = 0; c < d.components; ++c) {
        size_t off = rows > 0 ? size_t(c / rows) * column_stride + size_t(c % rows * csize)
                              : size_t(c * csize);
        d.values[t * size_t(d.components) + size_t(c)] =
            read_component(vb + k * elem + off, a.componentType, a.normalized);
      }
    }
  }
  // NaN or infinity would poison whatever they reach (a BVH, a material, a
  // light): refused, naming the element.
  if (a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT)
    for (size_t i = 0; i < d.values.size(); ++i)
      if (!std::isfinite(d.values[i]))
        ctx.fail(path, name + ": element " + std::to_string(i / size_t(d.components)) +
                           " component " + std::to_string(i % size_t(d.components)) +
                           " is not a finite number (NaN or infinity)");
  return d;
}

std::vector<uint32_t> read_indices(const Context& ctx, int index, const std::string& path,
                                   size_t vertex_count) {
  AccessorData d = read_accessor(ctx, index, path);
  if (d.components != 1) ctx.fail(path, "indices must be SCALAR");
  if (d.normalized || (d.component_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
                       d.component_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
                       d.component_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT))
    ctx.fail(path, "indices must be unsigned byte, short or int (not normalized)");
  std::vector<uint32_t> out(d.count);
  for (size_t i = 0; i < d.count; ++i) {
    double v = d.values[i];
    if (v >= double(vertex_count))
      ctx.fail(path, "index " + std::to_string(uint64_t(v)) + " (element " + std::to_string(i) +
                         ") >= the vertex count " + std::to_string(vertex_count));
    out[i] = uint32_t(v);
  }
  return out;
}

}  // namespace lucent::gltf
