// Reading glTF accessors (internal to famc_io's glTF reader, built with tinygltf): an accessor's
// elements as doubles, with its type, component type, bounds and sparse substitution checked.
#pragma once

#if FAMC_HAVE_TINYGLTF

#include <string>
#include <vector>

#include <tiny_gltf.h>

namespace famc::gltf {

// Throws InputError(path, 0, what).
[[noreturn]] void fail(const std::string& path, const std::string& what);

// Which component types an accessor may have, and how its values are turned into numbers.
enum class Components {
  float_only,           // FLOAT
  float_or_normalized,  // FLOAT, or normalized (U)BYTE / (U)SHORT mapped to [0, 1] or [-1, 1]
  unsigned_integer,     // UNSIGNED_BYTE / SHORT / INT, not normalized (indices, joints)
};

class AccessorReader {
 public:
  AccessorReader(const std::string& path, const tinygltf::Model& model) : path_(path), model_(model) {}

  // Reads accessor `index` (`what` names it in messages) as count * components doubles, with the
  // sparse substitution applied. The accessor must be of `type` (TINYGLTF_TYPE_*) and of a component
  // type `allowed`; every value must be finite. Throws InputError otherwise.
  std::vector<double> read(int index, int type, Components allowed, const std::string& what) const;

 private:
  void check_component_type(int ct, bool normalized, Components allowed, const std::string& name) const;
  const tinygltf::BufferView& buffer_view(int index, const std::string& name) const;
  const unsigned char* view_data(const tinygltf::BufferView& view) const;
  void apply_sparse(const tinygltf::Accessor& a, std::size_t n, std::size_t csize, const std::string& name,
                    std::vector<double>& values) const;

  const std::string& path_;
  const tinygltf::Model& model_;
};

}  // namespace famc::gltf

#endif  // FAMC_HAVE_TINYGLTF
