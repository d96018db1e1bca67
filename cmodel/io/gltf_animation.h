// glTF animation (internal to famc_io's glTF reader, built with tinygltf): keyframe samplers with
// their three interpolations, node transforms and the global pose of a node hierarchy at a time,
// in double precision from the file's float32 values (glTF 2.0, sections 3.7 "Concepts: nodes",
// 3.8 "Skins" and 3.11 "Animations", and Appendix C on interpolation).
#pragma once

#if FAMC_HAVE_TINYGLTF

#include <array>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "io/gltf_accessor.h"

namespace famc::gltf {

// A 4x4 affine transform, column-major as glTF stores matrices: m[c * 4 + r] is row r, column c.
using Mat4 = std::array<double, 16>;
constexpr Mat4 kIdentity = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
Mat4 multiply(const Mat4& a, const Mat4& b);
// T * R * S from a translation, a unit quaternion (x, y, z, w) and a scale.
Mat4 compose_trs(const std::array<double, 3>& t, const std::array<double, 4>& q, const std::array<double, 3>& s);

// One animation sampler: keyframe times and `width` output values per keyframe (three times as many
// for CUBICSPLINE: in-tangent, value, out-tangent).
class Sampler {
 public:
  enum class Kind { linear, step, cubic };

  // Reads sampler `s` of `anim`: its output accessor is of `accessor_type` (TINYGLTF_TYPE_*) and holds
  // `width` values per keyframe (`unit` names them in messages, e.g. "morph targets"); `rotation` for
  // unit quaternions (LINEAR then interpolates by slerp, CUBICSPLINE results are normalised). `what`
  // names the sampler in messages. Throws InputError on an unknown interpolation, times that do not
  // increase strictly, or an output count that does not match.
  Sampler(const AccessorReader& reader, const std::string& path, const tinygltf::Animation& anim, int s,
          int accessor_type, int width, const char* unit, bool rotation, const std::string& what);

  const std::vector<double>& times() const { return times_; }
  // The value at time t, clamped to the keyframe range; at a keyframe time, that keyframe's value.
  std::vector<double> at(double t) const;

 private:
  double value(std::size_t k, std::size_t i) const;

  Kind kind_ = Kind::linear;
  int width_;
  bool rotation_;
  std::vector<double> times_, output_;
};

// The node hierarchy of a glTF model with the node transforms an animation drives: the global
// transform (the product of the local transforms from the root down) of every node at any time.
class Pose {
 public:
  // Throws InputError when a node has two parents, the hierarchy has a cycle, or a channel drives a
  // node that has a matrix (glTF forbids it).
  Pose(const std::string& path, const tinygltf::Model& model);

  // Drives property `path` ("translation", "rotation" or "scale") of node `node` by `sampler`.
  void add_channel(int node, const std::string& property, Sampler sampler);
  bool animated() const { return !channels_.empty(); }
  // The keyframe times of every channel.
  std::vector<double> key_times() const;
  // True when `node` is `ancestor` or below it.
  bool is_below(int node, int ancestor) const;

  // The global transform of every node at time t.
  std::vector<Mat4> globals(double t) const;

 private:
  struct Channel {
    int node;
    int property;  // 0 translation, 1 rotation, 2 scale
    Sampler sampler;
  };

  const std::string& path_;
  const tinygltf::Model& model_;
  std::vector<int> parent_;  // -1 for a root
  std::vector<Channel> channels_;
};

}  // namespace famc::gltf

#endif  // FAMC_HAVE_TINYGLTF
