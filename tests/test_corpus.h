// The test corpus: the committed streams that every tier's tests decode, by name, and the one way a
// test reads a file. Committed data that cannot be read fails the test (the functions throw, naming
// the file): a suite that silently found nothing to check would pass on a broken checkout.
//
//   frozen_streams()        tests/codec/frozen/*.famc, in the order of its md5.txt (with its md5s)
//   vector_streams()        the conformance suite's valid vectors, in vectors/manifest.json's order
//   error_vector_streams()  its error vectors (vectors/errors/.../stream.famc)
//   suite_stream_paths()    the paths of all of them, sorted
//
// Streams made by the tests themselves (tests/synthetic.h, the demo's stream) are encoded where they
// are used: they need the encoder.
#pragma once

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace famc::test {

inline const std::string kCorpusVectorsDir = FAMC_CORPUS_VECTORS_DIR;
inline const std::string kCorpusFrozenDir = FAMC_CORPUS_FROZEN_DIR;

// The whole file; throws std::runtime_error when it cannot be opened.
inline std::vector<uint8_t> read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("famc test: cannot read " + path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline std::string read_text(const std::string& path) {
  const std::vector<uint8_t> b = read_file(path);
  return {b.begin(), b.end()};
}

// vectors/manifest.json, parsed.
inline nlohmann::json suite_manifest() {
  const std::vector<uint8_t> m = read_file(kCorpusVectorsDir + "/manifest.json");
  return nlohmann::json::parse(m.begin(), m.end());
}

struct NamedStream {
  std::string name;
  std::vector<uint8_t> bytes;
  std::string output_md5, stream_md5;  // as recorded where the corpus records them (frozen streams)
};

// tests/codec/frozen/md5.txt: a line per stream, "name output_md5 stream_md5" (the bytes not read).
inline std::vector<NamedStream> frozen_list() {
  const std::string list_path = kCorpusFrozenDir + "/md5.txt";
  std::ifstream list(list_path);
  if (!list) throw std::runtime_error("famc test: cannot read " + list_path);
  std::vector<NamedStream> v;
  std::string name, output_md5, stream_md5;
  while (list >> name >> output_md5 >> stream_md5) v.push_back({name, {}, output_md5, stream_md5});
  if (v.empty()) throw std::runtime_error("famc test: " + list_path + " lists no stream");
  return v;
}

inline std::string frozen_path(const NamedStream& f) { return kCorpusFrozenDir + "/" + f.name + ".famc"; }

inline std::vector<NamedStream> frozen_streams() {
  std::vector<NamedStream> v = frozen_list();
  for (NamedStream& f : v) f.bytes = read_file(frozen_path(f));
  return v;
}

// A manifest entry's folder under vectors/: its "folder" (error vectors) or its name.
inline std::string vector_folder(const nlohmann::json& entry) {
  return kCorpusVectorsDir + "/" + entry.value("folder", entry.at("name").get<std::string>());
}

inline std::vector<NamedStream> manifest_streams(const char* list) {
  const nlohmann::json m = suite_manifest();  // a local: a range-for over a temporary's member dangles
  std::vector<NamedStream> v;
  for (const nlohmann::json& e : m.at(list))
    v.push_back({e.at("name"), read_file(vector_folder(e) + "/stream.famc"), {}, {}});
  if (v.empty()) throw std::runtime_error(std::string("famc test: the manifest lists no ") + list);
  return v;
}

inline std::vector<NamedStream> vector_streams() { return manifest_streams("vectors"); }

inline std::vector<NamedStream> error_vector_streams() { return manifest_streams("error_vectors"); }

inline std::vector<std::filesystem::path> suite_stream_paths() {
  std::vector<std::filesystem::path> out;
  const nlohmann::json m = suite_manifest();
  for (const char* list : {"vectors", "error_vectors"})
    for (const nlohmann::json& e : m.at(list)) out.emplace_back(vector_folder(e) + "/stream.famc");
  for (const NamedStream& f : frozen_list()) out.emplace_back(frozen_path(f));
  std::sort(out.begin(), out.end());
  for (const auto& p : out)
    if (!std::filesystem::is_regular_file(p)) throw std::runtime_error("famc test: missing " + p.string());
  return out;
}

}  // namespace famc::test
