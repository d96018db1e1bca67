#include "io/gltf_reader.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <memory>
#include <set>
#include <stdexcept>
#include <vector>

#include "io/gltf_accessor.h"
#include "io/gltf_animation.h"
#include "io/mesh_io.h"

namespace famc {

bool is_gltf_path(const std::string& path) {
  return ends_with_ignoring_case(path, ".gltf") || ends_with_ignoring_case(path, ".glb");
}

#if !FAMC_HAVE_TINYGLTF

bool gltf_input_supported() { return false; }

AnimatedMesh read_gltf_animation(const std::string& path, double, const std::function<void(const std::string&)>&) {
  throw InputError(path, 0,
                   "glTF input is not available: famc was built without tinygltf (install the Debian package "
                   "libtinygltf-dev and configure again)");
}

#else

bool gltf_input_supported() { return true; }

namespace {

using gltf::AccessorReader;
using gltf::Components;
using gltf::fail;
using gltf::Mat4;

// The largest frame count sampling at --fps may produce (memory guard against a typo like 1e9).
constexpr uint64_t kMaxSampledFrames = uint64_t{1} << 20;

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

// The first node that shows mesh `mesh` with a skin, or -1.
int skinned_node(const tinygltf::Model& model, int mesh) {
  for (std::size_t n = 0; n < model.nodes.size(); ++n)
    if (model.nodes[n].mesh == mesh && model.nodes[n].skin >= 0) return static_cast<int>(n);
  return -1;
}

// The first primitive animated by morph targets or by a skin.
struct Animated {
  int mesh = -1, primitive = -1;
  int skin_node = -1;  // the node showing the mesh with its skin, or -1
  const tinygltf::Primitive* prim = nullptr;
};

Animated find_animated_primitive(const tinygltf::Model& model) {
  for (std::size_t m = 0; m < model.meshes.size(); ++m) {
    const int node = skinned_node(model, static_cast<int>(m));
    for (std::size_t p = 0; p < model.meshes[m].primitives.size(); ++p) {
      const tinygltf::Primitive& prim = model.meshes[m].primitives[p];
      const bool skinned = node >= 0 && prim.attributes.count("JOINTS_0") && prim.attributes.count("WEIGHTS_0");
      if (!prim.targets.empty() || skinned)
        return {static_cast<int>(m), static_cast<int>(p), skinned ? node : -1, &prim};
    }
  }
  return {};
}

// The skin of a primitive: per joint the inverse bind matrix, per vertex its (joint, weight) pairs
// from JOINTS_n / WEIGHTS_n, n = 0, 1, ...
struct Skin {
  std::vector<int> joints;      // node indices
  std::vector<Mat4> inverse_bind;
  std::size_t per_vertex = 0;   // 4 per JOINTS_n set
  std::vector<uint32_t> joint;  // [v * per_vertex + i]: index into `joints`
  std::vector<double> weight;
};

Skin read_skin(const std::string& path, const tinygltf::Model& model, const AccessorReader& reader,
               const tinygltf::Primitive& prim, int node, std::size_t num_vertices, const std::string& where) {
  const int skin_index = model.nodes[static_cast<std::size_t>(node)].skin;
  if (static_cast<std::size_t>(skin_index) >= model.skins.size())
    fail(path, "node " + std::to_string(node) + ": skin " + std::to_string(skin_index) + " does not exist");
  const tinygltf::Skin& s = model.skins[static_cast<std::size_t>(skin_index)];
  const std::string name = "skin " + std::to_string(skin_index);
  Skin skin;
  skin.joints = s.joints;
  if (skin.joints.empty()) fail(path, name + ": has no joints");
  for (int j : skin.joints)
    if (j < 0 || static_cast<std::size_t>(j) >= model.nodes.size())
      fail(path, name + ": joint node " + std::to_string(j) + " does not exist");
  skin.inverse_bind.assign(skin.joints.size(), gltf::kIdentity);  // absent: identity matrices
  if (s.inverseBindMatrices >= 0) {
    const std::vector<double> m = reader.read(s.inverseBindMatrices, TINYGLTF_TYPE_MAT4, Components::float_only,
                                              name + " inverseBindMatrices");
    if (m.size() != 16 * skin.joints.size())
      fail(path, name + ": " + std::to_string(m.size() / 16) + " inverse bind matrices for " +
                     std::to_string(skin.joints.size()) + " joints");
    for (std::size_t j = 0; j < skin.joints.size(); ++j)
      std::copy(m.begin() + static_cast<std::ptrdiff_t>(16 * j), m.begin() + static_cast<std::ptrdiff_t>(16 * j + 16),
                skin.inverse_bind[j].begin());
  }
  std::size_t sets = 0;
  while (prim.attributes.count("JOINTS_" + std::to_string(sets)) && prim.attributes.count("WEIGHTS_" + std::to_string(sets))) ++sets;
  skin.per_vertex = 4 * sets;
  skin.joint.resize(num_vertices * skin.per_vertex);
  skin.weight.resize(num_vertices * skin.per_vertex);
  for (std::size_t set = 0; set < sets; ++set) {
    const std::string n = std::to_string(set);
    const std::vector<double> j = reader.read(prim.attributes.at("JOINTS_" + n), TINYGLTF_TYPE_VEC4,
                                              Components::unsigned_integer, where + " JOINTS_" + n);
    const std::vector<double> w = reader.read(prim.attributes.at("WEIGHTS_" + n), TINYGLTF_TYPE_VEC4,
                                              Components::float_or_normalized, where + " WEIGHTS_" + n);
    if (j.size() != 4 * num_vertices || w.size() != 4 * num_vertices)
      fail(path, where + ": JOINTS_" + n + " or WEIGHTS_" + n + " does not have one element per vertex");
    for (std::size_t v = 0; v < num_vertices; ++v)
      for (std::size_t i = 0; i < 4; ++i) {
        const std::size_t at = v * skin.per_vertex + 4 * set + i;
        if (j[4 * v + i] >= static_cast<double>(skin.joints.size()) && w[4 * v + i] != 0)
          fail(path, where + ": vertex " + std::to_string(v) + " names joint " + std::to_string(static_cast<uint64_t>(j[4 * v + i])) +
                         " of a skin of " + std::to_string(skin.joints.size()) + " joints");
        skin.joint[at] = j[4 * v + i] < static_cast<double>(skin.joints.size()) ? static_cast<uint32_t>(j[4 * v + i]) : 0;
        skin.weight[at] = w[4 * v + i];
      }
  }
  return skin;
}

// The node animations that move the skeleton: every channel of translation, rotation or scale on a
// joint or an ancestor of one. Exporters often write one animation per joint (COLLADA2GLTF), which
// together are one clip; when two animations drive the same property of the same node they are
// different clips, and only the first is used.
gltf::Pose skeleton_pose(const std::string& path, const tinygltf::Model& model, const AccessorReader& reader,
                         const Skin& skin, const std::function<void(const std::string&)>& warn) {
  gltf::Pose pose(path, model);
  auto moves_skeleton = [&](int node) {
    for (int j : skin.joints)
      if (pose.is_below(j, node)) return true;
    return false;
  };
  std::vector<std::size_t> candidates;
  std::set<std::pair<int, std::string>> driven;
  bool clash = false;
  for (std::size_t a = 0; a < model.animations.size(); ++a) {
    bool moves = false;
    for (const tinygltf::AnimationChannel& ch : model.animations[a].channels) {
      const bool trs = ch.target_path == "translation" || ch.target_path == "rotation" || ch.target_path == "scale";
      if (!trs || ch.target_node < 0 || static_cast<std::size_t>(ch.target_node) >= model.nodes.size() ||
          !moves_skeleton(ch.target_node))
        continue;
      moves = true;
      clash |= !driven.insert({ch.target_node, ch.target_path}).second;
    }
    if (moves) candidates.push_back(a);
  }
  if (candidates.empty()) fail(path, "no animation moves the joints of the skin (translation, rotation or scale channels)");
  if (clash) {
    if (warn && candidates.size() > 1)
      warn(path + ": " + std::to_string(candidates.size() - 1) + " more animations move the skeleton (the first is " +
           std::to_string(candidates[0]) + "); they drive the same nodes, so they are other clips: only animation " +
           std::to_string(candidates[0]) + " is read");
    candidates.resize(1);
  }
  for (std::size_t a : candidates) {
    const tinygltf::Animation& anim = model.animations[a];
    for (std::size_t c = 0; c < anim.channels.size(); ++c) {
      const tinygltf::AnimationChannel& ch = anim.channels[c];
      const bool rotation = ch.target_path == "rotation";
      if ((!rotation && ch.target_path != "translation" && ch.target_path != "scale") || ch.target_node < 0 ||
          static_cast<std::size_t>(ch.target_node) >= model.nodes.size() || !moves_skeleton(ch.target_node))
        continue;
      const std::string what = "animation " + std::to_string(a) + " channel " + std::to_string(c);
      pose.add_channel(ch.target_node, ch.target_path,
                       gltf::Sampler(reader, path, anim, ch.sampler, rotation ? TINYGLTF_TYPE_VEC4 : TINYGLTF_TYPE_VEC3,
                                     rotation ? 4 : 3, "components", rotation, what));
    }
  }
  return pose;
}

// The sampler of the first channel driving the morph weights of a node that shows mesh `mesh`.
std::unique_ptr<gltf::Sampler> weights_sampler(const std::string& path, const tinygltf::Model& model,
                                               const AccessorReader& reader, int mesh, std::size_t targets) {
  for (std::size_t a = 0; a < model.animations.size(); ++a) {
    const tinygltf::Animation& anim = model.animations[a];
    for (std::size_t c = 0; c < anim.channels.size(); ++c) {
      const tinygltf::AnimationChannel& ch = anim.channels[c];
      if (ch.target_path != "weights" || ch.target_node < 0 || static_cast<std::size_t>(ch.target_node) >= model.nodes.size() ||
          model.nodes[static_cast<std::size_t>(ch.target_node)].mesh != mesh)
        continue;
      return std::make_unique<gltf::Sampler>(reader, path, anim, ch.sampler, TINYGLTF_TYPE_SCALAR,
                                             static_cast<int>(targets), "morph targets", false,
                                             "animation " + std::to_string(a) + " channel " + std::to_string(c));
    }
  }
  return nullptr;
}

// The sampling times: every keyframe time (fps == 0), or t0 + k / fps while within the keyframes.
std::vector<double> sample_times(const std::string& path, std::vector<double> keys, double fps) {
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  if (fps == 0.0) return keys;
  const double t0 = keys.front(), t1 = keys.back();
  const double last = std::floor((t1 - t0 + 1e-9) * fps);
  if (last + 1 > static_cast<double>(kMaxSampledFrames))
    fail(path, "sampling " + std::to_string(t1 - t0) + " s at " + std::to_string(fps) + " fps gives more than " +
                   std::to_string(kMaxSampledFrames) + " frames");
  std::vector<double> times(static_cast<std::size_t>(last) + 1);
  for (std::size_t k = 0; k < times.size(); ++k) times[k] = t0 + static_cast<double>(k) / fps;
  return times;
}

// One warning per kind of thing the reader leaves out.
void warn_dropped(const std::string& path, const tinygltf::Model& model, const Animated& a, const std::string& where,
                  const std::function<void(const std::string&)>& warn) {
  if (!warn) return;
  std::string attributes;
  for (const auto& [name, accessor] : a.prim->attributes)
    if (name != "POSITION" && name.rfind("JOINTS_", 0) != 0 && name.rfind("WEIGHTS_", 0) != 0)
      attributes += (attributes.empty() ? "" : ", ") + name;
  for (const auto& target : a.prim->targets)
    for (const auto& [name, accessor] : target)
      if (name != "POSITION" && attributes.find("morph " + name) == std::string::npos)
        attributes += (attributes.empty() ? "morph " : ", morph ") + name;
  if (!attributes.empty()) warn(path + ": " + where + ": attributes " + attributes + " dropped (famc codes positions and triangles only)");
  if (a.prim->material >= 0) warn(path + ": " + where + ": material " + std::to_string(a.prim->material) + " dropped");
  std::size_t others = 0;
  for (const tinygltf::Mesh& m : model.meshes) others += m.primitives.size();
  if (others > 1) warn(path + ": " + std::to_string(others - 1) + " other mesh primitives dropped (famc reads one animated primitive)");
  if (a.skin_node >= 0) return;
  // Morph targets without a skin are read in the mesh's own coordinates.
  for (std::size_t n = 0; n < model.nodes.size(); ++n) {
    const tinygltf::Node& node = model.nodes[n];
    if (node.mesh == a.mesh && (!node.matrix.empty() || !node.translation.empty() || !node.rotation.empty() || !node.scale.empty())) {
      warn(path + ": the transform of node " + std::to_string(n) + " is not applied: positions are in the mesh's own coordinates");
      return;
    }
  }
}

}  // namespace

AnimatedMesh read_gltf_animation(const std::string& path, double fps, const std::function<void(const std::string&)>& warn) {
  if (!(fps >= 0.0) || !std::isfinite(fps))
    throw std::invalid_argument("the glTF sampling rate (fps) must be 0 (keyframe times) or positive and finite");
  const tinygltf::Model model = load_model(path);
  const AccessorReader reader(path, model);

  const Animated a = find_animated_primitive(model);
  if (!a.prim)
    fail(path, "no mesh primitive has morph targets or a skin (JOINTS_0 and WEIGHTS_0, shown by a node with a skin): "
               "famc reads meshes animated by morph targets or by skeletal animation");
  const tinygltf::Primitive* prim = a.prim;
  const std::string where = "mesh " + std::to_string(a.mesh) + " primitive " + std::to_string(a.primitive);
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

  // The animation: the morph weights' channel, and the skeleton's.
  const std::unique_ptr<gltf::Sampler> weights =
      num_targets ? weights_sampler(path, model, reader, a.mesh, num_targets) : nullptr;
  std::vector<double> static_weights(num_targets, 0.0);  // without a channel: the mesh's default weights
  const std::vector<double>& mesh_weights = model.meshes[static_cast<std::size_t>(a.mesh)].weights;
  if (mesh_weights.size() == num_targets) static_weights = mesh_weights;
  std::vector<double> keys;
  if (weights) keys = weights->times();
  Skin skin;
  std::unique_ptr<gltf::Pose> pose;
  if (a.skin_node >= 0) {
    skin = read_skin(path, model, reader, *prim, a.skin_node, num_vertices, where);
    pose = std::make_unique<gltf::Pose>(skeleton_pose(path, model, reader, skin, warn));
    const std::vector<double> k = pose->key_times();
    keys.insert(keys.end(), k.begin(), k.end());
  } else if (!weights) {
    fail(path, "no animation channel drives the morph weights (path \"weights\") of a node showing mesh " +
                   std::to_string(a.mesh));
  }
  warn_dropped(path, model, a, where, warn);

  const std::vector<double> times = sample_times(path, keys, fps);
  out.frames.resize(times.size());
  std::vector<double> morphed(base.size());
  for (std::size_t f = 0; f < times.size(); ++f) {
    const std::vector<double> w = weights ? weights->at(times[f]) : static_weights;
    for (std::size_t x = 0; x < base.size(); ++x) {
      double v = base[x];
      for (std::size_t i = 0; i < num_targets; ++i) v += w[i] * targets[i][x];
      morphed[x] = v;
    }
    std::vector<Position>& frame = out.frames[f];
    frame.resize(num_vertices);
    if (!pose) {
      for (std::size_t v = 0; v < num_vertices; ++v) frame[v] = {morphed[3 * v], morphed[3 * v + 1], morphed[3 * v + 2]};
    } else {
      // Linear blend skinning: sum over the vertex's joints of weight * global(joint) * inverse bind
      // * position; the transform of the node showing the mesh is not applied (glTF 2.0, 3.8.3).
      const std::vector<Mat4> global = pose->globals(times[f]);
      std::vector<Mat4> joint(skin.joints.size());
      for (std::size_t j = 0; j < joint.size(); ++j)
        joint[j] = gltf::multiply(global[static_cast<std::size_t>(skin.joints[j])], skin.inverse_bind[j]);
      for (std::size_t v = 0; v < num_vertices; ++v) {
        Position p{0, 0, 0};
        const double* x = &morphed[3 * v];
        for (std::size_t i = 0; i < skin.per_vertex; ++i) {
          const double wt = skin.weight[v * skin.per_vertex + i];
          if (wt == 0) continue;
          const Mat4& m = joint[skin.joint[v * skin.per_vertex + i]];
          for (int r = 0; r < 3; ++r) p[r] += wt * (m[r] * x[0] + m[4 + r] * x[1] + m[8 + r] * x[2] + m[12 + r]);
        }
        frame[v] = p;
      }
    }
    for (const Position& p : frame)
      for (double c : p)
        if (!std::isfinite(c)) fail(path, "frame " + std::to_string(f) + ": a position is not finite");
  }
  return out;
}

#endif  // FAMC_HAVE_TINYGLTF

}  // namespace famc
