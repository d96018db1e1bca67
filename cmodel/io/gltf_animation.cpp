#include "io/gltf_animation.h"

#if FAMC_HAVE_TINYGLTF

#include <algorithm>
#include <cmath>

namespace famc::gltf {

Mat4 multiply(const Mat4& a, const Mat4& b) {
  Mat4 m{};
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) {
      double sum = 0;
      for (int k = 0; k < 4; ++k) sum += a[k * 4 + r] * b[c * 4 + k];
      m[c * 4 + r] = sum;
    }
  return m;
}

Mat4 compose_trs(const std::array<double, 3>& t, const std::array<double, 4>& rotation,
                 const std::array<double, 3>& s) {
  // Normalising makes a float32-rounded quaternion an exact rotation.
  const double n = std::sqrt(rotation[0] * rotation[0] + rotation[1] * rotation[1] + rotation[2] * rotation[2] +
                             rotation[3] * rotation[3]);
  const double x = rotation[0] / n, y = rotation[1] / n, z = rotation[2] / n, w = rotation[3] / n;
  const double r[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
                          {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
                          {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}};
  Mat4 m = kIdentity;
  for (int c = 0; c < 3; ++c)
    for (int row = 0; row < 3; ++row) m[c * 4 + row] = r[row][c] * s[c];
  for (int row = 0; row < 3; ++row) m[12 + row] = t[row];
  return m;
}

Sampler::Sampler(const AccessorReader& reader, const std::string& path, const tinygltf::Animation& anim, int s,
                 int accessor_type, int width, const char* unit, bool rotation, const std::string& what)
    : width_(width), rotation_(rotation) {
  if (s < 0 || static_cast<std::size_t>(s) >= anim.samplers.size())
    fail(path, what + ": sampler " + std::to_string(s) + " does not exist");
  const tinygltf::AnimationSampler& sampler = anim.samplers[static_cast<std::size_t>(s)];
  if (sampler.interpolation == "LINEAR") {
    kind_ = Kind::linear;
  } else if (sampler.interpolation == "STEP") {
    kind_ = Kind::step;
  } else if (sampler.interpolation == "CUBICSPLINE") {
    kind_ = Kind::cubic;
  } else {
    fail(path, what + ": unknown interpolation \"" + sampler.interpolation + "\" (expected LINEAR, STEP or CUBICSPLINE)");
  }
  times_ = reader.read(sampler.input, TINYGLTF_TYPE_SCALAR, Components::float_only, what + " input");
  for (std::size_t k = 1; k < times_.size(); ++k)
    if (!(times_[k] > times_[k - 1]))
      fail(path, what + ": keyframe times do not increase strictly (key " + std::to_string(k) + ")");
  output_ = reader.read(sampler.output, accessor_type,
                        accessor_type == TINYGLTF_TYPE_VEC3 ? Components::float_only : Components::float_or_normalized,
                        what + " output");
  const std::size_t per_key = static_cast<std::size_t>(width) * (kind_ == Kind::cubic ? 3 : 1);
  if (output_.size() != times_.size() * per_key)
    fail(path, what + ": " + std::to_string(output_.size()) + " output values for " + std::to_string(times_.size()) +
                   " keyframes and " + std::to_string(width) + " " + unit + " (expected " +
                   std::to_string(times_.size() * per_key) + ")");
  if (rotation_ && kind_ != Kind::cubic) {
    // Keys rounded to float32 are unit only within 1e-7; slerp between exact unit quaternions.
    for (std::size_t k = 0; k < output_.size(); k += 4) {
      const double n = std::sqrt(output_[k] * output_[k] + output_[k + 1] * output_[k + 1] +
                                 output_[k + 2] * output_[k + 2] + output_[k + 3] * output_[k + 3]);
      if (n > 0)
        for (std::size_t i = 0; i < 4; ++i) output_[k + i] /= n;
    }
  }
}

double Sampler::value(std::size_t k, std::size_t i) const {
  const std::size_t w = static_cast<std::size_t>(width_);
  return kind_ == Kind::cubic ? output_[(3 * k + 1) * w + i] : output_[k * w + i];
}

std::vector<double> Sampler::at(double t) const {
  const std::size_t w = static_cast<std::size_t>(width_);
  std::vector<double> v(w);
  auto key = [&](std::size_t k) {
    for (std::size_t i = 0; i < w; ++i) v[i] = value(k, i);
    return v;
  };
  if (t <= times_.front()) return key(0);
  if (t >= times_.back()) return key(times_.size() - 1);
  const std::size_t k1 = static_cast<std::size_t>(std::upper_bound(times_.begin(), times_.end(), t) - times_.begin());
  const std::size_t k0 = k1 - 1;
  if (kind_ == Kind::step) return key(k0);
  const double td = times_[k1] - times_[k0];
  const double s = (t - times_[k0]) / td;
  if (kind_ == Kind::linear && rotation_) {
    // Slerp along the shorter arc (glTF 2.0, Appendix C); nearly equal quaternions interpolate linearly.
    double d = 0;
    for (std::size_t i = 0; i < w; ++i) d += value(k0, i) * value(k1, i);
    const double sign = d < 0 ? -1.0 : 1.0, a = std::acos(std::min(1.0, std::fabs(d)));
    const double w0 = a < 1e-9 ? 1.0 - s : std::sin((1.0 - s) * a) / std::sin(a);
    const double w1 = a < 1e-9 ? s : std::sin(s * a) / std::sin(a);
    for (std::size_t i = 0; i < w; ++i) v[i] = w0 * value(k0, i) + sign * w1 * value(k1, i);
  } else if (kind_ == Kind::linear) {
    for (std::size_t i = 0; i < w; ++i) v[i] = (1.0 - s) * value(k0, i) + s * value(k1, i);
  } else {
    // The Hermite spline, tangents scaled by the keyframe interval.
    const double s2 = s * s, s3 = s2 * s;
    for (std::size_t i = 0; i < w; ++i)
      v[i] = (2 * s3 - 3 * s2 + 1) * value(k0, i) + (s3 - 2 * s2 + s) * td * output_[(3 * k0 + 2) * w + i] +
             (-2 * s3 + 3 * s2) * value(k1, i) + (s3 - s2) * td * output_[(3 * k1) * w + i];
  }
  if (rotation_) {  // a unit quaternion again (a cubic spline does not keep the length)
    double n = 0;
    for (double x : v) n += x * x;
    if (n > 0)
      for (double& x : v) x /= std::sqrt(n);
  }
  return v;
}

Pose::Pose(const std::string& path, const tinygltf::Model& model)
    : path_(path), model_(model), parent_(model.nodes.size(), -1) {
  const int count = static_cast<int>(model.nodes.size());
  for (int n = 0; n < count; ++n)
    for (int c : model.nodes[static_cast<std::size_t>(n)].children) {
      if (c < 0 || c >= count) fail(path, "node " + std::to_string(n) + ": child " + std::to_string(c) + " does not exist");
      if (parent_[static_cast<std::size_t>(c)] >= 0)
        fail(path, "node " + std::to_string(c) + " has two parents (" + std::to_string(parent_[static_cast<std::size_t>(c)]) +
                       " and " + std::to_string(n) + ")");
      parent_[static_cast<std::size_t>(c)] = n;
    }
  for (int n = 0; n < count; ++n) {
    int steps = 0;
    for (int p = n; p >= 0; p = parent_[static_cast<std::size_t>(p)])
      if (++steps > count) fail(path, "the node hierarchy has a cycle through node " + std::to_string(n));
  }
}

void Pose::add_channel(int node, const std::string& property, Sampler sampler) {
  if (!model_.nodes[static_cast<std::size_t>(node)].matrix.empty())
    fail(path_, "an animation drives the " + property + " of node " + std::to_string(node) +
                    ", which has a matrix (glTF allows animating only translation, rotation and scale)");
  const int p = property == "translation" ? 0 : property == "rotation" ? 1 : 2;
  channels_.push_back({node, p, std::move(sampler)});
}

std::vector<double> Pose::key_times() const {
  std::vector<double> t;
  for (const Channel& c : channels_) t.insert(t.end(), c.sampler.times().begin(), c.sampler.times().end());
  return t;
}

bool Pose::is_below(int node, int ancestor) const {
  for (int p = node; p >= 0; p = parent_[static_cast<std::size_t>(p)])
    if (p == ancestor) return true;
  return false;
}

std::vector<Mat4> Pose::globals(double t) const {
  const std::size_t count = model_.nodes.size();
  struct Trs {
    std::array<double, 3> t{0, 0, 0};
    std::array<double, 4> r{0, 0, 0, 1};
    std::array<double, 3> s{1, 1, 1};
  };
  std::vector<Trs> trs(count);
  for (std::size_t n = 0; n < count; ++n) {
    const tinygltf::Node& node = model_.nodes[n];
    std::copy(node.translation.begin(), node.translation.end(), trs[n].t.begin());
    std::copy(node.rotation.begin(), node.rotation.end(), trs[n].r.begin());
    std::copy(node.scale.begin(), node.scale.end(), trs[n].s.begin());
  }
  for (const Channel& c : channels_) {
    const std::vector<double> v = c.sampler.at(t);
    Trs& x = trs[static_cast<std::size_t>(c.node)];
    if (c.property == 1) std::copy(v.begin(), v.end(), x.r.begin());
    else std::copy(v.begin(), v.end(), (c.property == 0 ? x.t : x.s).begin());
  }
  std::vector<Mat4> global(count);
  std::vector<char> done(count, 0);
  // Parents first: walk up to the first node whose global is known, then down again.
  std::vector<int> chain;
  for (std::size_t n = 0; n < count; ++n) {
    for (int p = static_cast<int>(n); p >= 0 && !done[static_cast<std::size_t>(p)]; p = parent_[static_cast<std::size_t>(p)])
      chain.push_back(p);
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      const std::size_t m = static_cast<std::size_t>(*it);
      const tinygltf::Node& node = model_.nodes[m];
      Mat4 local = kIdentity;
      if (node.matrix.size() == 16) std::copy(node.matrix.begin(), node.matrix.end(), local.begin());
      else local = compose_trs(trs[m].t, trs[m].r, trs[m].s);
      global[m] = parent_[m] < 0 ? local : multiply(global[static_cast<std::size_t>(parent_[m])], local);
      done[m] = 1;
    }
    chain.clear();
  }
  return global;
}

}  // namespace famc::gltf

#endif  // FAMC_HAVE_TINYGLTF
