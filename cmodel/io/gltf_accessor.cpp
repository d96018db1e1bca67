#include "io/gltf_accessor.h"

#if FAMC_HAVE_TINYGLTF

#include <cmath>
#include <cstdint>
#include <cstring>

#include "io/mesh_io.h"

namespace famc::gltf {

void fail(const std::string& path, const std::string& what) { throw InputError(path, 0, what); }

namespace {

int component_size(int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_INT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;
  }
}

const char* type_name(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return "SCALAR";
    case TINYGLTF_TYPE_VEC2: return "VEC2";
    case TINYGLTF_TYPE_VEC3: return "VEC3";
    case TINYGLTF_TYPE_VEC4: return "VEC4";
    case TINYGLTF_TYPE_MAT4: return "MAT4";
    default: return "a matrix or unknown type";
  }
}

// One component at p (little-endian, as glTF stores it; x86-64 and AArch64 are little-endian).
double load_component(const unsigned char* p, int type, bool normalized) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      int8_t v;
      std::memcpy(&v, p, 1);
      return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? p[0] / 255.0 : p[0];
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      int16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? std::max(v / 32767.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      uint16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? v / 65535.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
      uint32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
    case TINYGLTF_COMPONENT_TYPE_INT: {
      int32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
    default: {  // FLOAT
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
}

}  // namespace

std::vector<double> AccessorReader::read(int index, int type, Components allowed, const std::string& what) const {
  if (index < 0 || static_cast<std::size_t>(index) >= model_.accessors.size())
    fail(path_, what + ": accessor " + std::to_string(index) + " does not exist");
  const tinygltf::Accessor& a = model_.accessors[static_cast<std::size_t>(index)];
  const std::string name = what + " (accessor " + std::to_string(index) + ")";
  if (a.type != type) fail(path_, name + ": must be " + type_name(type) + ", is " + type_name(a.type));
  check_component_type(a.componentType, a.normalized, allowed, name);
  if (a.count == 0) fail(path_, name + ": has no elements");
  const std::size_t n = static_cast<std::size_t>(tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type)));
  const std::size_t csize = static_cast<std::size_t>(component_size(a.componentType));
  std::vector<double> values(a.count * n, 0.0);  // an accessor without a buffer view is all zeros
  if (a.bufferView >= 0) {
    const tinygltf::BufferView& view = buffer_view(a.bufferView, name);
    const int stride = a.ByteStride(view);
    if (stride <= 0) fail(path_, name + ": invalid byte stride");
    const uint64_t needed =
        uint64_t{a.byteOffset} + uint64_t(stride) * (uint64_t{a.count} - 1) + uint64_t{n * csize};
    if (needed > view.byteLength) fail(path_, name + ": runs past the end of its buffer view");
    const unsigned char* base = view_data(view) + a.byteOffset;
    for (std::size_t e = 0; e < a.count; ++e)
      for (std::size_t c = 0; c < n; ++c)
        values[e * n + c] = load_component(base + e * std::size_t(stride) + c * csize, a.componentType, a.normalized);
  }
  if (a.sparse.isSparse) apply_sparse(a, n, csize, name, values);
  for (double v : values)
    if (!std::isfinite(v)) fail(path_, name + ": holds a NaN or infinite value");
  return values;
}

void AccessorReader::check_component_type(int ct, bool normalized, Components allowed, const std::string& name) const {
  const bool is_float = ct == TINYGLTF_COMPONENT_TYPE_FLOAT;
  bool ok = false;
  switch (allowed) {
    case Components::float_only: ok = is_float; break;
    case Components::float_or_normalized:
      ok = is_float || (normalized && (ct == TINYGLTF_COMPONENT_TYPE_BYTE || ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                                       ct == TINYGLTF_COMPONENT_TYPE_SHORT || ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT));
      break;
    case Components::unsigned_integer:
      ok = !normalized && (ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE || ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
                           ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
      break;
  }
  if (!ok) {
    static const char* const kAllowed[] = {"FLOAT", "FLOAT or normalized (UNSIGNED_)BYTE/SHORT",
                                           "UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT"};
    fail(path_, name + ": component type " + std::to_string(ct) + (normalized ? " (normalized)" : "") +
                    " is not supported here (expected " + kAllowed[static_cast<int>(allowed)] + ")");
  }
}

const tinygltf::BufferView& AccessorReader::buffer_view(int index, const std::string& name) const {
  if (index < 0 || static_cast<std::size_t>(index) >= model_.bufferViews.size())
    fail(path_, name + ": buffer view " + std::to_string(index) + " does not exist");
  const tinygltf::BufferView& view = model_.bufferViews[static_cast<std::size_t>(index)];
  if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model_.buffers.size())
    fail(path_, name + ": buffer view " + std::to_string(index) + " names no buffer");
  const std::size_t size = model_.buffers[static_cast<std::size_t>(view.buffer)].data.size();
  if (uint64_t{view.byteOffset} + uint64_t{view.byteLength} > size)
    fail(path_, name + ": buffer view " + std::to_string(index) + " runs past the end of its buffer");
  return view;
}

const unsigned char* AccessorReader::view_data(const tinygltf::BufferView& view) const {
  return model_.buffers[static_cast<std::size_t>(view.buffer)].data.data() + view.byteOffset;
}

void AccessorReader::apply_sparse(const tinygltf::Accessor& a, std::size_t n, std::size_t csize,
                                const std::string& name, std::vector<double>& values) const {
  const auto& s = a.sparse;
  if (s.count <= 0 || static_cast<std::size_t>(s.count) > a.count) fail(path_, name + ": bad sparse count");
  const std::size_t count = static_cast<std::size_t>(s.count);
  const int ict = s.indices.componentType;
  if (ict != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && ict != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      ict != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
    fail(path_, name + ": sparse indices must be unsigned integers");
  const std::size_t isize = static_cast<std::size_t>(component_size(ict));
  const tinygltf::BufferView& iview = buffer_view(s.indices.bufferView, name + " sparse indices");
  const tinygltf::BufferView& vview = buffer_view(s.values.bufferView, name + " sparse values");
  if (s.indices.byteOffset < 0 || s.values.byteOffset < 0) fail(path_, name + ": negative sparse byte offset");
  if (uint64_t(s.indices.byteOffset) + uint64_t{count} * isize > iview.byteLength ||
      uint64_t(s.values.byteOffset) + uint64_t{count} * n * csize > vview.byteLength)
    fail(path_, name + ": sparse data run past the end of their buffer views");
  const unsigned char* ip = view_data(iview) + s.indices.byteOffset;
  const unsigned char* vp = view_data(vview) + s.values.byteOffset;
  for (std::size_t k = 0; k < count; ++k) {
    const double target = load_component(ip + k * isize, ict, false);
    if (target >= static_cast<double>(a.count)) fail(path_, name + ": sparse index past the accessor's count");
    const std::size_t e = static_cast<std::size_t>(target);
    for (std::size_t c = 0; c < n; ++c)
      values[e * n + c] = load_component(vp + (k * n + c) * csize, a.componentType, a.normalized);
  }
}

}  // namespace famc::gltf

#endif  // FAMC_HAVE_TINYGLTF
