#include "io/gltf_reader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <vector>

#include "io/mesh_io.h"

#if FAMC_HAVE_TINYGLTF
#include <tiny_gltf.h>
#endif

namespace famc {

bool is_gltf_path(const std::string& path) {
  const std::size_t dot = path.find_last_of('.');
  const std::size_t slash = path.find_last_of("/\\");
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return false;
  std::string ext = path.substr(dot + 1);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == "gltf" || ext == "glb";
}

#if !FAMC_HAVE_TINYGLTF

bool gltf_input_supported() { return false; }

AnimatedMesh read_gltf_animation(const std::string& path, double) {
  throw InputError(path, 0,
                   "glTF input is not available: famc was built without tinygltf (install the Debian package "
                   "libtinygltf-dev and configure again)");
}

#else

bool gltf_input_supported() { return true; }

namespace {

// The largest frame count sampling at --fps may produce (memory guard against a typo like 1e9).
constexpr uint64_t kMaxSampledFrames = uint64_t{1} << 20;

[[noreturn]] void fail(const std::string& path, const std::string& what) { throw InputError(path, 0, what); }

// Which component types an accessor may have, and how its values are turned into numbers.
enum class Components {
  float_only,           // FLOAT
  float_or_normalized,  // FLOAT, or normalized (U)BYTE / (U)SHORT mapped to [0, 1] or [-1, 1]
  unsigned_integer,     // UNSIGNED_BYTE / SHORT / INT, not normalized (indices)
};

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

class AccessorReader {
 public:
  AccessorReader(const std::string& path, const tinygltf::Model& model) : path_(path), model_(model) {}

  // Reads accessor `index` (`what` names it in messages) as count * components doubles, with the
  // sparse substitution applied. The accessor must be of `type` and of a component type `allowed`.
  std::vector<double> read(int index, int type, Components allowed, const std::string& what) const {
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

 private:
  void check_component_type(int ct, bool normalized, Components allowed, const std::string& name) const {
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

  const tinygltf::BufferView& buffer_view(int index, const std::string& name) const {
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

  const unsigned char* view_data(const tinygltf::BufferView& view) const {
    return model_.buffers[static_cast<std::size_t>(view.buffer)].data.data() + view.byteOffset;
  }

  void apply_sparse(const tinygltf::Accessor& a, std::size_t n, std::size_t csize, const std::string& name,
                    std::vector<double>& values) const {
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

  const std::string& path_;
  const tinygltf::Model& model_;
};

// Keeps images out of the way: famc reads geometry only, and the Debian build's image decoder need
// not be able to decode whatever texture the file carries.
bool skip_image(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
  return true;
}

tinygltf::Model load_model(const std::string& path) {
  char magic[4] = {0, 0, 0, 0};
  {
    std::ifstream in(path, std::ios::binary);
    if (!in) fail(path, "cannot open");
    in.read(magic, 4);
  }
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(skip_image, nullptr);
  tinygltf::Model model;
  std::string err, warn;
  const bool binary = std::memcmp(magic, "glTF", 4) == 0;
  const bool ok = binary ? loader.LoadBinaryFromFile(&model, &err, &warn, path)
                         : loader.LoadASCIIFromFile(&model, &err, &warn, path);
  if (!ok) {
    while (!err.empty() && (err.back() == '\n' || err.back() == '\r')) err.pop_back();
    fail(path, std::string("not a readable glTF 2.0 ") + (binary ? "binary (GLB)" : "JSON") + " file: " +
                   (err.empty() ? "tinygltf gave no reason" : err));
  }
  if (!model.extensionsRequired.empty()) {
    std::string list;
    for (const std::string& e : model.extensionsRequired) list += (list.empty() ? "" : ", ") + e;
    fail(path, "requires glTF extensions famc does not support: " + list);
  }
  return model;
}

struct Interpolator {
  enum class Kind { linear, step, cubic } kind = Kind::linear;
  std::vector<double> times;
  std::vector<double> output;
  std::size_t targets = 0;

  // Keyframe k's value, in-tangent and out-tangent of target i.
  double value(std::size_t k, std::size_t i) const {
    return kind == Kind::cubic ? output[(3 * k + 1) * targets + i] : output[k * targets + i];
  }
  double in_tangent(std::size_t k, std::size_t i) const { return output[(3 * k) * targets + i]; }
  double out_tangent(std::size_t k, std::size_t i) const { return output[(3 * k + 2) * targets + i]; }

  // The weights at keyframe k.
  std::vector<double> at_key(std::size_t k) const {
    std::vector<double> w(targets);
    for (std::size_t i = 0; i < targets; ++i) w[i] = value(k, i);
    return w;
  }

  // The weights at time t (clamped to the keyframe range).
  std::vector<double> at_time(double t) const {
    if (t <= times.front()) return at_key(0);
    if (t >= times.back()) return at_key(times.size() - 1);
    const std::size_t k1 = static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin());
    const std::size_t k0 = k1 - 1;
    if (kind == Kind::step) return at_key(k0);
    const double td = times[k1] - times[k0];
    const double s = (t - times[k0]) / td;
    std::vector<double> w(targets);
    for (std::size_t i = 0; i < targets; ++i) {
      if (kind == Kind::linear) {
        w[i] = (1.0 - s) * value(k0, i) + s * value(k1, i);
      } else {
        const double s2 = s * s, s3 = s2 * s;
        w[i] = (2 * s3 - 3 * s2 + 1) * value(k0, i) + (s3 - 2 * s2 + s) * td * out_tangent(k0, i) +
               (-2 * s3 + 3 * s2) * value(k1, i) + (s3 - s2) * td * in_tangent(k1, i);
      }
    }
    return w;
  }
};

}  // namespace

AnimatedMesh read_gltf_animation(const std::string& path, double fps) {
  if (!(fps >= 0.0) || !std::isfinite(fps))
    throw std::invalid_argument("the glTF sampling rate (fps) must be 0 (keyframe times) or positive and finite");
  const tinygltf::Model model = load_model(path);
  const AccessorReader reader(path, model);

  // The first primitive with morph targets.
  std::size_t mesh_index = 0, prim_index = 0;
  const tinygltf::Primitive* prim = nullptr;
  for (std::size_t m = 0; m < model.meshes.size() && !prim; ++m)
    for (std::size_t p = 0; p < model.meshes[m].primitives.size() && !prim; ++p)
      if (!model.meshes[m].primitives[p].targets.empty()) {
        mesh_index = m;
        prim_index = p;
        prim = &model.meshes[m].primitives[p];
      }
  if (!prim) fail(path, "no mesh primitive has morph targets (famc reads meshes animated by morph targets)");
  const std::string where = "mesh " + std::to_string(mesh_index) + " primitive " + std::to_string(prim_index);
  if (prim->extensions.count("KHR_draco_mesh_compression") || prim->extensions.count("EXT_meshopt_compression"))
    fail(path, where + ": compressed primitives are not supported");
  if (prim->mode != TINYGLTF_MODE_TRIANGLES)
    fail(path, where + ": mode " + std::to_string(prim->mode) + " is not supported (only TRIANGLES, mode 4)");

  const auto pos_it = prim->attributes.find("POSITION");
  if (pos_it == prim->attributes.end()) fail(path, where + ": has no POSITION attribute");
  const std::vector<double> base = reader.read(pos_it->second, TINYGLTF_TYPE_VEC3, Components::float_only,
                                               where + " POSITION");
  const std::size_t num_vertices = base.size() / 3;
  if (num_vertices > std::numeric_limits<uint32_t>::max()) fail(path, where + ": too many vertices");

  std::vector<double> indices;
  if (prim->indices >= 0) {
    indices = reader.read(prim->indices, TINYGLTF_TYPE_SCALAR, Components::unsigned_integer, where + " indices");
  } else {
    indices.resize(num_vertices);
    for (std::size_t v = 0; v < num_vertices; ++v) indices[v] = static_cast<double>(v);
  }
  if (indices.size() % 3 != 0)
    fail(path, where + ": " + std::to_string(indices.size()) + " indices is not a multiple of 3");
  AnimatedMesh out;
  out.num_vertices = static_cast<uint32_t>(num_vertices);
  out.triangles.reserve(indices.size() / 3);
  for (std::size_t t = 0; t < indices.size(); t += 3) {
    Triangle tri{};
    for (std::size_t c = 0; c < 3; ++c) {
      if (indices[t + c] >= static_cast<double>(num_vertices))
        fail(path, where + ": index " + std::to_string(static_cast<uint64_t>(indices[t + c])) + " names no vertex (" +
                       std::to_string(num_vertices) + " vertices)");
      tri[c] = static_cast<uint32_t>(indices[t + c]);
    }
    out.triangles.push_back(tri);
  }

  const std::size_t num_targets = prim->targets.size();
  std::vector<std::vector<double>> targets(num_targets);
  for (std::size_t i = 0; i < num_targets; ++i) {
    const auto it = prim->targets[i].find("POSITION");
    if (it == prim->targets[i].end()) {
      targets[i].assign(base.size(), 0.0);
      continue;
    }
    targets[i] = reader.read(it->second, TINYGLTF_TYPE_VEC3, Components::float_only,
                             where + " morph target " + std::to_string(i) + " POSITION");
    if (targets[i].size() != base.size())
      fail(path, where + " morph target " + std::to_string(i) + ": " + std::to_string(targets[i].size() / 3) +
                     " displacements for " + std::to_string(num_vertices) + " vertices");
  }

  // The first channel driving the weights of a node that instances the mesh.
  const tinygltf::AnimationSampler* sampler = nullptr;
  std::string channel_name;
  for (std::size_t a = 0; a < model.animations.size() && !sampler; ++a) {
    const tinygltf::Animation& anim = model.animations[a];
    for (std::size_t c = 0; c < anim.channels.size() && !sampler; ++c) {
      const tinygltf::AnimationChannel& ch = anim.channels[c];
      if (ch.target_path != "weights" || ch.target_node < 0 ||
          static_cast<std::size_t>(ch.target_node) >= model.nodes.size() ||
          model.nodes[static_cast<std::size_t>(ch.target_node)].mesh != static_cast<int>(mesh_index))
        continue;
      channel_name = "animation " + std::to_string(a) + " channel " + std::to_string(c);
      if (ch.sampler < 0 || static_cast<std::size_t>(ch.sampler) >= anim.samplers.size())
        fail(path, channel_name + ": sampler " + std::to_string(ch.sampler) + " does not exist");
      sampler = &anim.samplers[static_cast<std::size_t>(ch.sampler)];
    }
  }
  if (!sampler)
    fail(path, "no animation channel drives the morph weights (path \"weights\") of a node showing mesh " +
                   std::to_string(mesh_index));

  Interpolator interp;
  interp.targets = num_targets;
  if (sampler->interpolation == "LINEAR") {
    interp.kind = Interpolator::Kind::linear;
  } else if (sampler->interpolation == "STEP") {
    interp.kind = Interpolator::Kind::step;
  } else if (sampler->interpolation == "CUBICSPLINE") {
    interp.kind = Interpolator::Kind::cubic;
  } else {
    fail(path, channel_name + ": unknown interpolation \"" + sampler->interpolation +
                   "\" (expected LINEAR, STEP or CUBICSPLINE)");
  }
  interp.times = reader.read(sampler->input, TINYGLTF_TYPE_SCALAR, Components::float_only, channel_name + " input");
  for (std::size_t k = 1; k < interp.times.size(); ++k)
    if (!(interp.times[k] > interp.times[k - 1]))
      fail(path, channel_name + ": keyframe times do not increase strictly (key " + std::to_string(k) + ")");
  interp.output =
      reader.read(sampler->output, TINYGLTF_TYPE_SCALAR, Components::float_or_normalized, channel_name + " output");
  const std::size_t per_key = num_targets * (interp.kind == Interpolator::Kind::cubic ? 3 : 1);
  if (interp.output.size() != interp.times.size() * per_key)
    fail(path, channel_name + ": " + std::to_string(interp.output.size()) + " output values for " +
                   std::to_string(interp.times.size()) + " keyframes and " + std::to_string(num_targets) +
                   " morph targets (expected " + std::to_string(interp.times.size() * per_key) + ")");

  // The weights of every frame.
  std::vector<std::vector<double>> weights;
  if (fps == 0.0) {
    for (std::size_t k = 0; k < interp.times.size(); ++k) weights.push_back(interp.at_key(k));
  } else {
    const double t0 = interp.times.front(), t1 = interp.times.back();
    const double last = std::floor((t1 - t0 + 1e-9) * fps);
    if (last + 1 > static_cast<double>(kMaxSampledFrames))
      fail(path, "sampling " + std::to_string(t1 - t0) + " s at " + std::to_string(fps) + " fps gives more than " +
                     std::to_string(kMaxSampledFrames) + " frames");
    const std::size_t n = static_cast<std::size_t>(last) + 1;
    for (std::size_t k = 0; k < n; ++k) weights.push_back(interp.at_time(t0 + static_cast<double>(k) / fps));
  }

  out.frames.resize(weights.size());
  for (std::size_t f = 0; f < weights.size(); ++f) {
    std::vector<Position>& frame = out.frames[f];
    frame.resize(num_vertices);
    for (std::size_t v = 0; v < num_vertices; ++v) {
      for (std::size_t c = 0; c < 3; ++c) {
        double x = base[3 * v + c];
        for (std::size_t i = 0; i < num_targets; ++i) x += weights[f][i] * targets[i][3 * v + c];
        if (!std::isfinite(x)) fail(path, "frame " + std::to_string(f) + ": a position is not finite");
        frame[v][c] = x;
      }
    }
  }
  return out;
}

#endif  // FAMC_HAVE_TINYGLTF

}  // namespace famc
