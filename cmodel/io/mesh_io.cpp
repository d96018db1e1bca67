#include "io/mesh_io.h"

#include "io/file_output.h"
#include "io/gltf_reader.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <optional>
#include <string_view>
#include <system_error>
#include <utility>

namespace fs = std::filesystem;

namespace famc {

namespace {

std::string error_message(const std::string& path, std::size_t line, const std::string& what) {
  return line == 0 ? path + ": " + what : path + ":" + std::to_string(line) + ": " + what;
}

// ---------------------------------------------------------------------------------------------
// Parsing

// What mesh files held that the codec has no place for, counted for the warnings (ReadOptions::warn).
struct Dropped {
  uint64_t normals = 0, texcoords = 0, material_lines = 0, vertex_colours = 0, face_colours = 0, polylines = 0,
           points = 0, polygons = 0, polygon_triangles = 0;
  void add(const Dropped& o) {
    normals += o.normals, texcoords += o.texcoords, material_lines += o.material_lines;
    vertex_colours += o.vertex_colours, face_colours += o.face_colours, polylines += o.polylines;
    points += o.points, polygons += o.polygons, polygon_triangles += o.polygon_triangles;
  }
};

// An OBJ object: its name and where its vertices and faces start.
struct ObjObject {
  std::string name;
  std::size_t first_vertex, first_triangle;
};

// One frame as it comes out of an OBJ or OFF file.
struct MeshFile {
  std::vector<Position> positions;
  std::vector<Triangle> triangles;
  Dropped dropped;
  std::vector<ObjObject> objects;  // OBJ "o" lines
};

// The whole file in one read: the parsers then run at std::from_chars speed over memory instead of
// paying for a stream extraction per token (400 chicken frames are 105 MB of text).
void load_file(const std::string& path, std::string& contents) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (!file) throw InputError(path, 0, std::string("cannot open: ") + std::strerror(errno));
  contents.clear();
  char chunk[1 << 16];
  std::size_t got;
  while ((got = std::fread(chunk, 1, sizeof chunk, file)) > 0) contents.append(chunk, got);
  const bool failed = std::ferror(file) != 0;
  std::fclose(file);
  if (failed) throw InputError(path, 0, "read error");
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// Walks a text file line by line and token by token, keeping the 1-based line number so that
// every error can point at the offending line.
class TextCursor {
 public:
  TextCursor(const std::string& path, std::string_view text) : path_(path), text_(text) {}

  // Advances to the next line; false at the end of the text. The line excludes the newline and
  // everything from a '#' on, so comments need no handling elsewhere.
  bool next_line() {
    if (next_ >= text_.size()) return false;
    const char* begin = text_.data() + next_;
    const std::size_t remaining = text_.size() - next_;
    const char* newline = static_cast<const char*>(std::memchr(begin, '\n', remaining));
    const char* end = newline ? newline : begin + remaining;
    next_ = static_cast<std::size_t>(end - text_.data()) + 1;
    if (const void* hash = std::memchr(begin, '#', static_cast<std::size_t>(end - begin))) {
      end = static_cast<const char*>(hash);
    }
    cur_ = begin;
    end_ = end;
    ++line_;
    return true;
  }

  // Skips blanks; true when nothing but blanks is left on the line.
  bool line_done() {
    while (cur_ != end_ && is_space(*cur_)) ++cur_;
    return cur_ == end_;
  }

  // The next blank-delimited token (empty at the end of the line).
  std::string_view token() {
    line_done();
    const char* begin = cur_;
    while (cur_ != end_ && !is_space(*cur_)) ++cur_;
    return {begin, static_cast<std::size_t>(cur_ - begin)};
  }

  // A finite decimal number that forms a whole token.
  double coordinate() {
    line_done();
    const char* begin = cur_;
    // from_chars does not accept a leading '+'; skip it unless a sign follows ("+-1").
    if (end_ - cur_ >= 2 && cur_[0] == '+' && cur_[1] != '-' && cur_[1] != '+') ++cur_;
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(cur_, end_, value);
    if (ec == std::errc::result_out_of_range) fail("number " + quote(begin) + " is out of range");
    if (ec != std::errc() || !at_separator(ptr)) fail("expected a number, found " + quote(begin));
    cur_ = ptr;
    if (!std::isfinite(value)) fail("coordinate " + quote(begin) + " is not finite");
    return value;
  }

  // A decimal integer starting exactly at the cursor (no blanks skipped, so that "1/ 2" is
  // rejected); false if there is none. The caller checks what follows it.
  bool integer_here(int64_t& value) {
    const auto [ptr, ec] = std::from_chars(cur_, end_, value);
    if (ec != std::errc()) return false;
    cur_ = ptr;
    return true;
  }

  // A whole-token integer.
  int64_t integer(const char* what) {
    line_done();
    const char* begin = cur_;
    int64_t value = 0;
    if (!integer_here(value) || !at_separator(cur_)) {
      fail(std::string("expected ") + what + ", found " + quote(begin));
    }
    return value;
  }

  bool consume(char c) {
    if (cur_ == end_ || *cur_ != c) return false;
    ++cur_;
    return true;
  }

  bool at_separator(const char* p) const { return p == end_ || is_space(*p); }
  const char* position() const { return cur_; }

  [[noreturn]] void fail(const std::string& what) const { throw InputError(path_, line_, what); }

  // The token that starts at `begin`, quoted for an error message.
  std::string quote(const char* begin) const {
    const char* end = begin;
    while (end != end_ && !is_space(*end)) ++end;
    constexpr std::size_t kMaxQuote = 40;
    const std::size_t length = std::min(static_cast<std::size_t>(end - begin), kMaxQuote);
    return length == 0 ? "the end of the line" : "'" + std::string(begin, length) + "'";
  }

 private:
  const std::string& path_;
  std::string_view text_;
  std::size_t next_ = 0;  // offset of the next line
  const char* cur_ = nullptr;
  const char* end_ = nullptr;
  std::size_t line_ = 0;
};

void add_vertex(TextCursor& text, MeshFile& mesh, const Position& position) {
  if (mesh.positions.size() == std::numeric_limits<uint32_t>::max()) text.fail("too many vertices");
  mesh.positions.push_back(position);
}

// Fan triangulation (i0 i1 i2), (i0 i2 i3), ...: exact for the convex polygons exporters write, and
// it keeps the vertex order, hence the orientation, of the polygon.
void add_polygon(TextCursor& text, MeshFile& mesh, const std::vector<uint32_t>& polygon) {
  if (polygon.size() < 3) text.fail("a face needs at least 3 vertices");
  for (std::size_t i = 2; i < polygon.size(); ++i) {
    mesh.triangles.push_back({polygon[0], polygon[i - 1], polygon[i]});
  }
  if (polygon.size() > 3) ++mesh.dropped.polygons, mesh.dropped.polygon_triangles += polygon.size() - 2;
}

// One "f" entry: i, i/t, i//n or i/t/n. Returns the 0-based vertex index.
uint32_t parse_obj_face_vertex(TextCursor& text, std::size_t vertices_so_far) {
  const char* entry = text.position();
  int64_t index = 0;
  int64_t unused = 0;  // texture coordinate and normal indices
  bool well_formed = text.integer_here(index);
  if (well_formed && text.consume('/')) {
    // After "i/": either "t", "t/n" or "/n".
    const bool has_texture = !text.consume('/');
    well_formed = text.integer_here(unused);
    if (well_formed && has_texture && text.consume('/')) well_formed = text.integer_here(unused);
  }
  if (!well_formed || !text.at_separator(text.position())) {
    text.fail("malformed face entry " + text.quote(entry) + " (expected i, i/t, i//n or i/t/n)");
  }

  const auto count = static_cast<int64_t>(vertices_so_far);
  if (index == 0) text.fail("face index 0 is invalid (OBJ indices start at 1)");
  // Positive indices are 1-based; negative ones count back from the last vertex read so far.
  const int64_t resolved = index > 0 ? index - 1 : count + index;
  if (resolved < 0 || resolved >= count) {
    text.fail("face index " + text.quote(entry) + " names no vertex (" + std::to_string(count) +
              " vertices defined so far)");
  }
  return static_cast<uint32_t>(resolved);
}

void parse_obj(const std::string& path, std::string_view contents, MeshFile& mesh) {
  TextCursor text(path, contents);
  std::vector<uint32_t> polygon;
  while (text.next_line()) {
    const std::string_view keyword = text.token();
    if (keyword == "v") {
      // x y z, or x y z r g b (the common per-vertex colour extension; the colour is dropped).
      std::array<double, 7> values;
      std::size_t count = 0;
      while (count < values.size() && !text.line_done()) values[count++] = text.coordinate();
      if (count != 3 && count != 6) {
        text.fail("a vertex needs 3 coordinates (or 6 with a colour), found " +
                  std::string(count == values.size() ? "more" : std::to_string(count)));
      }
      mesh.dropped.vertex_colours += count == 6;
      add_vertex(text, mesh, {values[0], values[1], values[2]});
    } else if (keyword == "f") {
      polygon.clear();
      while (!text.line_done())
        polygon.push_back(parse_obj_face_vertex(text, mesh.positions.size()));
      add_polygon(text, mesh, polygon);
    } else if (keyword == "o") {
      const std::string_view name = text.token();
      mesh.objects.push_back({std::string(name), mesh.positions.size(), mesh.triangles.size()});
    } else {
      // The rest carries nothing the codec codes; what a user may miss is counted for a warning.
      Dropped& d = mesh.dropped;
      d.normals += keyword == "vn";
      d.texcoords += keyword == "vt";
      d.material_lines += keyword == "usemtl" || keyword == "mtllib";
      d.polylines += keyword == "l";
      d.points += keyword == "p";
    }
  }
}

// Moves to the next line that is not blank; false at the end of the text.
bool next_content_line(TextCursor& text) {
  while (text.next_line()) {
    if (!text.line_done()) return true;
  }
  return false;
}

uint32_t parse_off_count(TextCursor& text, const char* what) {
  const int64_t value = text.integer(what);
  if (value < 0 || value > std::numeric_limits<uint32_t>::max()) {
    text.fail(std::string(what) + " out of range: " + std::to_string(value));
  }
  return static_cast<uint32_t>(value);
}

void parse_off(const std::string& path, std::string_view contents, MeshFile& mesh) {
  TextCursor text(path, contents);
  if (!next_content_line(text) || text.token() != "OFF") {
    text.fail("expected the keyword OFF (variants such as COFF or NOFF are not supported)");
  }
  // The counts may follow OFF on the same line.
  if (text.line_done() && !next_content_line(text)) text.fail("missing vertex and face counts");
  const uint32_t vertex_count = parse_off_count(text, "a vertex count");
  const uint32_t face_count = parse_off_count(text, "a face count");
  if (!text.line_done()) parse_off_count(text, "an edge count");  // optional and unused
  if (!text.line_done()) text.fail("expected 'vertices faces [edges]'");

  // A corrupt header must not trigger a huge allocation: a vertex line takes at least 6 bytes.
  mesh.positions.reserve(std::min<std::size_t>(vertex_count, contents.size() / 6));
  for (uint32_t v = 0; v < vertex_count; ++v) {
    if (!next_content_line(text)) {
      text.fail("file ends after " + std::to_string(v) + " of " + std::to_string(vertex_count) +
                " vertices");
    }
    Position position;
    for (double& coordinate : position) coordinate = text.coordinate();
    if (!text.line_done()) text.fail("a vertex needs exactly 3 coordinates");
    add_vertex(text, mesh, position);
  }

  std::vector<uint32_t> polygon;
  for (uint32_t f = 0; f < face_count; ++f) {
    if (!next_content_line(text)) {
      text.fail("file ends after " + std::to_string(f) + " of " + std::to_string(face_count) +
                " faces");
    }
    const int64_t corners = text.integer("a face vertex count");
    if (corners < 3) text.fail("a face needs at least 3 vertices");
    polygon.clear();
    for (int64_t i = 0; i < corners; ++i) {
      if (text.line_done()) text.fail("face has fewer indices than its vertex count");
      const int64_t index = text.integer("a vertex index");
      if (index < 0 || index >= vertex_count) {
        text.fail("face index " + std::to_string(index) + " names no vertex (" +
                  std::to_string(vertex_count) + " vertices)");
      }
      polygon.push_back(static_cast<uint32_t>(index));
    }
    // The rest of the line is the optional face colour.
    mesh.dropped.face_colours += !text.line_done();
    add_polygon(text, mesh, polygon);
  }
  if (next_content_line(text)) text.fail("unexpected content after the last face");
}

enum class MeshFormat { obj, off };

std::optional<MeshFormat> format_of(const fs::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == ".obj") return MeshFormat::obj;
  if (extension == ".off") return MeshFormat::off;
  return std::nullopt;
}

// Reads one OBJ or OFF file into `mesh` (cleared first); `contents` is a reusable buffer.
void read_mesh_file(const std::string& path, MeshFormat format, std::string& contents,
                    MeshFile& mesh) {
  load_file(path, contents);
  mesh.positions.clear();  // clear() keeps the capacity for the next frame
  mesh.triangles.clear();
  mesh.dropped = {};
  mesh.objects.clear();
  if (format == MeshFormat::obj) {
    parse_obj(path, contents, mesh);
  } else {
    parse_off(path, contents, mesh);
  }
  if (mesh.positions.empty()) throw InputError(path, 0, "the mesh has no vertices");
}

// ---------------------------------------------------------------------------------------------
// Folders of frames

struct FrameFile {
  uint64_t number;
  fs::path path;
};

// The number of a frame file: the last run of decimal digits in its name without the extension.
std::optional<uint64_t> frame_number(const fs::path& dir, const fs::path& file) {
  const std::string stem = file.stem().string();
  constexpr const char* kDigits = "0123456789";
  const std::size_t last = stem.find_last_of(kDigits);
  if (last == std::string::npos) return std::nullopt;
  const std::size_t before_first = stem.find_last_not_of(kDigits, last);
  const std::size_t first = before_first == std::string::npos ? 0 : before_first + 1;
  uint64_t number = 0;
  if (std::from_chars(stem.data() + first, stem.data() + last + 1, number).ec != std::errc()) {
    throw InputError((dir / file).string(), 0, "frame number too large");
  }
  return number;
}

std::vector<FrameFile> list_frames(const std::string& dir, MeshFormat& format) {
  std::vector<FrameFile> frames;
  std::optional<fs::path> obj_example, off_example;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    std::error_code type_ec;
    if (!it->is_regular_file(type_ec)) continue;
    const fs::path name = it->path().filename();
    const std::optional<MeshFormat> file_format = format_of(name);
    if (!file_format) continue;
    (*file_format == MeshFormat::obj ? obj_example : off_example) = name;
    const std::optional<uint64_t> number = frame_number(dir, name);
    if (!number) {
      throw InputError(it->path().string(), 0, "frame file name has no number to order it by");
    }
    frames.push_back({*number, it->path()});
  }
  if (ec) throw InputError(dir, 0, "cannot list folder: " + ec.message());
  if (obj_example && off_example) {
    throw InputError(dir, 0,
                     "folder mixes .obj files ('" + obj_example->string() + "') and .off files ('" +
                         off_example->string() + "')");
  }
  if (frames.empty()) throw InputError(dir, 0, "folder holds no .obj or .off files");
  format = obj_example ? MeshFormat::obj : MeshFormat::off;

  std::sort(frames.begin(), frames.end(),
            [](const FrameFile& a, const FrameFile& b) { return a.number < b.number; });
  const auto duplicate = std::adjacent_find(
      frames.begin(), frames.end(),
      [](const FrameFile& a, const FrameFile& b) { return a.number == b.number; });
  if (duplicate != frames.end()) {
    throw InputError(dir, 0,
                     "frames '" + duplicate->path.filename().string() + "' and '" +
                         std::next(duplicate)->path.filename().string() +
                         "' have the same number " + std::to_string(duplicate->number));
  }
  return frames;
}

std::string describe_triangle(const Triangle& triangle) {
  return "(" + std::to_string(triangle[0]) + " " + std::to_string(triangle[1]) + " " +
         std::to_string(triangle[2]) + ")";
}

// `dropped` sums what the frames held that is not coded; `objects` are those of the first frame.
AnimatedMesh read_folder(const std::string& dir, Dropped& dropped, std::vector<ObjObject>& objects) {
  MeshFormat format;
  const std::vector<FrameFile> files = list_frames(dir, format);
  const std::string first_path = files.front().path.string();

  AnimatedMesh animation;
  animation.frames.reserve(files.size());
  std::string contents;
  MeshFile frame;
  for (const FrameFile& file : files) {
    const std::string path = file.path.string();
    read_mesh_file(path, format, contents, frame);
    dropped.add(frame.dropped);
    if (animation.frames.empty()) {
      animation.num_vertices = static_cast<uint32_t>(frame.positions.size());
      animation.triangles = frame.triangles;
      objects = frame.objects;
    } else if (frame.positions.size() != animation.num_vertices) {
      throw InputError(path, 0,
                       "has " + std::to_string(frame.positions.size()) +
                           " vertices, but the first frame " + first_path + " has " +
                           std::to_string(animation.num_vertices));
    } else if (frame.triangles != animation.triangles) {
      // Constant connectivity is what the codec assumes; name the first difference.
      if (frame.triangles.size() != animation.triangles.size()) {
        throw InputError(path, 0,
                         "has " + std::to_string(frame.triangles.size()) +
                             " triangles, but the first frame " + first_path + " has " +
                             std::to_string(animation.triangles.size()));
      }
      const auto [here, there] = std::mismatch(frame.triangles.begin(), frame.triangles.end(),
                                               animation.triangles.begin());
      throw InputError(path, 0,
                       "face list differs from the first frame " + first_path + ": triangle " +
                           std::to_string(here - frame.triangles.begin()) + " is " +
                           describe_triangle(*here) + " here and " + describe_triangle(*there) +
                           " there (0-based)");
    }
    animation.frames.push_back(std::move(frame.positions));
    frame.positions = {};
    frame.positions.reserve(animation.num_vertices);
  }
  return animation;
}

// ---------------------------------------------------------------------------------------------
// PC2 point caches

constexpr char kPc2Signature[12] = {'P', 'O', 'I', 'N', 'T', 'C', 'A', 'C', 'H', 'E', '2', '\0'};
constexpr std::size_t kPc2HeaderSize = 32;
constexpr std::size_t kPc2PointSize = 3 * sizeof(float);

uint32_t load_le32(const char* bytes) {
  const auto* b = reinterpret_cast<const unsigned char*>(bytes);
  return uint32_t{b[0]} | (uint32_t{b[1]} << 8) | (uint32_t{b[2]} << 16) | (uint32_t{b[3]} << 24);
}

int32_t load_le_int32(const char* bytes) { return static_cast<int32_t>(load_le32(bytes)); }

float load_le_float(const char* bytes) {
  const uint32_t bits = load_le32(bytes);
  float value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

// Reads the samples of `pc2_path` as the frames of `animation`, whose vertex count is already set.
void read_pc2(const std::string& pc2_path, const std::string& base_path, AnimatedMesh& animation) {
  std::string contents;
  load_file(pc2_path, contents);
  if (contents.size() < kPc2HeaderSize ||
      std::memcmp(contents.data(), kPc2Signature, sizeof kPc2Signature) != 0) {
    throw InputError(pc2_path, 0, "not a PC2 file (no POINTCACHE2 header)");
  }
  const char* header = contents.data();
  const int32_t version = load_le_int32(header + 12);
  const int32_t points = load_le_int32(header + 16);
  const int32_t samples = load_le_int32(header + 28);
  if (version != 1) {
    throw InputError(pc2_path, 0, "unsupported PC2 version " + std::to_string(version));
  }
  if (points < 0 || samples < 0) throw InputError(pc2_path, 0, "negative count in the PC2 header");
  if (samples == 0) throw InputError(pc2_path, 0, "the point cache has no samples");
  if (static_cast<uint32_t>(points) != animation.num_vertices) {
    throw InputError(pc2_path, 0,
                     "has " + std::to_string(points) + " points, but " + base_path + " has " +
                         std::to_string(animation.num_vertices) + " vertices");
  }
  // points > 0 here. Dividing instead of multiplying samples * sample_size (up to 2^62 * 12) avoids
  // an overflow; once the test passes, that product is at most the payload size.
  const uint64_t sample_size = uint64_t{static_cast<uint32_t>(points)} * kPc2PointSize;
  const uint64_t payload = contents.size() - kPc2HeaderSize;
  if (payload / sample_size < static_cast<uint64_t>(samples)) {
    throw InputError(pc2_path, 0,
                     "truncated: " + std::to_string(contents.size()) +
                         " bytes, but the header announces " + std::to_string(samples) +
                         " samples of " + std::to_string(points) + " points");
  }
  if (payload != sample_size * static_cast<uint64_t>(samples)) {
    throw InputError(pc2_path, 0, "unexpected data after the last sample");
  }

  const char* data = contents.data() + kPc2HeaderSize;
  animation.frames.assign(static_cast<std::size_t>(samples),
                          std::vector<Position>(animation.num_vertices));
  for (std::size_t s = 0; s < animation.frames.size(); ++s) {
    for (std::size_t p = 0; p < animation.num_vertices; ++p) {
      for (double& coordinate : animation.frames[s][p]) {
        const float value = load_le_float(data);
        data += sizeof(float);
        if (!std::isfinite(value)) {
          throw InputError(pc2_path, 0,
                           "sample " + std::to_string(s) + ", point " + std::to_string(p) +
                               ": coordinate is not finite");
        }
        coordinate = value;
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Writers

// The text writers print 9 significant digits; above this magnitude the rounded text can exceed
// the double range and would not read back.
constexpr double kMaxTextMagnitude = 1e308;

// Refuses what the readers would reject: a mesh that is not well-formed (see mesh.h), or a
// coordinate that is not finite or above max_magnitude in absolute value.
void check_writable(const AnimatedMesh& mesh, double max_magnitude) {
  if (mesh.frames.empty()) throw std::invalid_argument("animated mesh has no frames");
  if (mesh.num_vertices == 0) throw std::invalid_argument("animated mesh has no vertices");
  for (std::size_t f = 0; f < mesh.frames.size(); ++f) {
    if (mesh.frames[f].size() != mesh.num_vertices) {
      throw std::invalid_argument("frame " + std::to_string(f) + " has " +
                                  std::to_string(mesh.frames[f].size()) + " positions, expected " +
                                  std::to_string(mesh.num_vertices));
    }
    for (const Position& position : mesh.frames[f]) {
      for (const double coordinate : position) {
        // Written so that NaN fails too.
        if (!(std::fabs(coordinate) <= max_magnitude)) {
          throw std::invalid_argument("frame " + std::to_string(f) + ": coordinate " +
                                      std::to_string(coordinate) + " cannot be written");
        }
      }
    }
  }
  for (const Triangle& triangle : mesh.triangles) {
    for (const uint32_t index : triangle) {
      if (index >= mesh.num_vertices) {
        throw std::invalid_argument("triangle index " + std::to_string(index) + " out of range");
      }
    }
  }
}


void create_folder(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error(dir + ": cannot create folder: " + ec.message());
}

// to_chars with general format and precision 9 is specified to print exactly what "%.9g" prints,
// without printf's format parsing and locale.
void append_number(std::string& out, double value) {
  char buffer[32];
  const auto result =
      std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::general, 9);
  out.append(buffer, result.ptr);
}

void append_number(std::string& out, uint64_t value) {
  char buffer[24];
  out.append(buffer, std::to_chars(buffer, buffer + sizeof buffer, value).ptr);
}

void append_positions(std::string& out, const char* prefix, const std::vector<Position>& frame) {
  for (const Position& position : frame) {
    out += prefix;
    for (std::size_t axis = 0; axis < 3; ++axis) {
      if (axis > 0) out += ' ';
      append_number(out, position[axis]);
    }
    out += '\n';
  }
}

void append_triangles(std::string& out, const char* prefix, const std::vector<Triangle>& triangles,
                      uint32_t first_index) {
  for (const Triangle& triangle : triangles) {
    out += prefix;
    for (std::size_t corner = 0; corner < 3; ++corner) {
      if (corner > 0) out += ' ';
      append_number(out, uint64_t{triangle[corner]} + first_index);
    }
    out += '\n';
  }
}

void store_le32(std::string& out, uint32_t value) {
  const char bytes[4] = {static_cast<char>(value & 0xff), static_cast<char>((value >> 8) & 0xff),
                         static_cast<char>((value >> 16) & 0xff),
                         static_cast<char>((value >> 24) & 0xff)};
  out.append(bytes, sizeof bytes);
}

void store_le_float(std::string& out, float value) {
  uint32_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  store_le32(out, bits);
}

// ---------------------------------------------------------------------------------------------
// Objects and what was dropped

// The objects of `file` as frames (ReadOptions::objects_as_frames); `file` is consumed.
AnimatedMesh objects_as_frames(const std::string& path, MeshFile& file) {
  std::vector<ObjObject> objects = std::move(file.objects);
  if (objects.empty() || objects.front().first_vertex > 0 || objects.front().first_triangle > 0)
    objects.insert(objects.begin(), {"(before the first o line)", 0, 0});
  objects.push_back({"", file.positions.size(), file.triangles.size()});  // the end of the last one
  AnimatedMesh animation;
  for (std::size_t k = 0; k + 1 < objects.size(); ++k) {
    const ObjObject& o = objects[k];
    const std::size_t vertices = objects[k + 1].first_vertex - o.first_vertex;
    const std::string name = "object " + std::to_string(k) + " '" + o.name + "'";
    if (vertices == 0) throw InputError(path, 0, name + " has no vertices, so it cannot be a frame");
    std::vector<Triangle> triangles(file.triangles.begin() + static_cast<std::ptrdiff_t>(o.first_triangle),
                                    file.triangles.begin() + static_cast<std::ptrdiff_t>(objects[k + 1].first_triangle));
    for (Triangle& t : triangles)
      for (uint32_t& i : t) {
        if (i < o.first_vertex || i >= o.first_vertex + vertices)
          throw InputError(path, 0, name + ": a face names vertex " + std::to_string(i + 1) + " of another object");
        i -= static_cast<uint32_t>(o.first_vertex);
      }
    if (k == 0) {
      animation.num_vertices = static_cast<uint32_t>(vertices);
      animation.triangles = std::move(triangles);
    } else if (vertices != animation.num_vertices || triangles != animation.triangles) {
      throw InputError(path, 0,
                       name + " has " + std::to_string(vertices) + " vertices and " + std::to_string(triangles.size()) +
                           " triangles, the first object " + std::to_string(animation.num_vertices) + " and " +
                           std::to_string(animation.triangles.size()) +
                           " (as frames, every object needs the vertex count and the faces of the first)");
    }
    animation.frames.emplace_back(file.positions.begin() + static_cast<std::ptrdiff_t>(o.first_vertex),
                                  file.positions.begin() + static_cast<std::ptrdiff_t>(o.first_vertex + vertices));
  }
  return animation;
}

// One warning per kind of thing dropped or changed; `where` names the file or the folder.
void warn_dropped(const ReadOptions& options, const std::string& where, const Dropped& d,
                  const std::vector<ObjObject>& objects, uint32_t merged_vertices) {
  if (!options.warn) return;
  auto say = [&](uint64_t count, const std::string& what) {
    if (count) options.warn(where + ": " + std::to_string(count) + " " + what);
  };
  say(d.normals, "normals (vn lines) dropped: famc codes positions and triangles only");
  say(d.texcoords, "texture coordinates (vt lines) dropped");
  say(d.material_lines, "material lines (mtllib, usemtl) dropped");
  say(d.vertex_colours, "vertex colours dropped");
  say(d.face_colours, "face colours dropped");
  say(d.polylines, "polylines (l lines) dropped");
  say(d.points, "point elements (p lines) dropped");
  if (d.polygons)
    options.warn(where + ": " + std::to_string(d.polygons) + " faces with more than 3 corners split into " +
                 std::to_string(d.polygon_triangles) + " triangles (fan triangulation)");
  if (objects.size() > 1 && !options.objects_as_frames)
    options.warn(where + ": " + std::to_string(objects.size()) + " objects (o lines, '" + objects.front().name +
                 "' .. '" + objects.back().name + "') merged into one mesh of " + std::to_string(merged_vertices) +
                 " vertices (--objects-as-frames reads one frame per object)");
}

}  // namespace

bool ends_with_ignoring_case(const std::string& name, const std::string& suffix) {
  if (name.size() < suffix.size()) return false;
  return std::equal(suffix.begin(), suffix.end(), name.end() - static_cast<std::ptrdiff_t>(suffix.size()),
                    [](char a, char b) { return std::tolower(static_cast<unsigned char>(a)) == std::tolower(static_cast<unsigned char>(b)); });
}

InputError::InputError(const std::string& path, std::size_t line, const std::string& what)
    : std::runtime_error(error_message(path, line, what)), path_(path), line_(line) {}

AnimatedMesh read_animation(const std::string& path, const std::string& pc2_path, const ReadOptions& options) {
  std::error_code gltf_ec;
  const bool gltf = is_gltf_path(path) && fs::is_regular_file(path, gltf_ec);
  if (options.objects_as_frames && (gltf || !pc2_path.empty() || format_of(path) != MeshFormat::obj))
    throw InputError(path, 0, "reading objects as frames applies only to one OBJ file (without a PC2 point cache)");
  if (gltf) {
    if (!pc2_path.empty()) throw InputError(path, 0, "a PC2 point cache cannot be combined with a glTF file");
    return read_gltf_animation(path, options.fps, options.warn);
  }
  if (options.fps != 0.0) throw InputError(path, 0, "a sampling rate (fps) applies only to glTF input");
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (status.type() == fs::file_type::not_found)
    throw InputError(path, 0, "no such file or folder");
  if (!fs::exists(status)) throw InputError(path, 0, "cannot access: " + ec.message());
  if (fs::is_directory(status)) {
    if (!pc2_path.empty()) {
      throw InputError(path, 0, "a PC2 point cache needs a single base mesh file, not a folder");
    }
    Dropped dropped;
    std::vector<ObjObject> objects;
    AnimatedMesh animation = read_folder(path, dropped, objects);
    warn_dropped(options, path + " (" + std::to_string(animation.frames.size()) + " frame files)", dropped, objects,
                 animation.num_vertices);
    return animation;
  }

  const std::optional<MeshFormat> format = format_of(path);
  if (!format) throw InputError(path, 0, "unknown mesh file extension (expected .obj, .off, .gltf or .glb)");
  std::string contents;
  MeshFile base;
  read_mesh_file(path, *format, contents, base);
  warn_dropped(options, path, base.dropped, base.objects, static_cast<uint32_t>(base.positions.size()));
  if (options.objects_as_frames) {
    AnimatedMesh animation = objects_as_frames(path, base);
    if (options.note)
      options.note(path + ": read " + std::to_string(animation.frames.size()) + " objects as " +
                   std::to_string(animation.frames.size()) + " frames of " + std::to_string(animation.num_vertices) +
                   " vertices and " + std::to_string(animation.triangles.size()) + " triangles");
    return animation;
  }
  AnimatedMesh animation;
  animation.num_vertices = static_cast<uint32_t>(base.positions.size());
  animation.triangles = std::move(base.triangles);
  if (pc2_path.empty()) {
    animation.frames.push_back(std::move(base.positions));
  } else {
    read_pc2(pc2_path, path, animation);
  }
  return animation;
}

void write_obj_folder(const AnimatedMesh& mesh, const std::string& dir) {
  check_writable(mesh, kMaxTextMagnitude);
  create_folder(dir);
  std::string text;
  for (std::size_t f = 0; f < mesh.frames.size(); ++f) {
    text.clear();
    append_positions(text, "v ", mesh.frames[f]);
    append_triangles(text, "f ", mesh.triangles, 1);
    write_file_atomically((fs::path(dir) / (std::to_string(f + 1) + ".obj")).string(), text);
  }
}

void write_off_folder(const AnimatedMesh& mesh, const std::string& dir) {
  check_writable(mesh, kMaxTextMagnitude);
  create_folder(dir);
  std::string text;
  for (std::size_t f = 0; f < mesh.frames.size(); ++f) {
    text = "OFF\n";
    append_number(text, uint64_t{mesh.num_vertices});
    text += ' ';
    append_number(text, uint64_t{mesh.triangles.size()});
    text += " 0\n";
    append_positions(text, "", mesh.frames[f]);
    append_triangles(text, "3 ", mesh.triangles, 0);
    write_file_atomically((fs::path(dir) / (std::to_string(f + 1) + ".off")).string(), text);
  }
}

std::string pc2_bytes(const AnimatedMesh& mesh) {
  // The limit also keeps the double -> float conversion below defined (it is not, out of range).
  check_writable(mesh, FLT_MAX);
  constexpr auto kMaxCount = static_cast<std::size_t>(std::numeric_limits<int32_t>::max());
  if (mesh.num_vertices > kMaxCount || mesh.frames.size() > kMaxCount) {
    throw std::invalid_argument("too many vertices or frames for a PC2 file");
  }
  std::string data(kPc2Signature, sizeof kPc2Signature);
  data.reserve(kPc2HeaderSize + mesh.frames.size() * mesh.num_vertices * kPc2PointSize);
  store_le32(data, 1);  // version
  store_le32(data, mesh.num_vertices);
  store_le_float(data, 0.0f);  // start frame
  store_le_float(data, 1.0f);  // sample rate
  store_le32(data, static_cast<uint32_t>(mesh.frames.size()));
  for (const std::vector<Position>& frame : mesh.frames) {
    for (const Position& position : frame) {
      for (const double coordinate : position) {
        store_le_float(data, static_cast<float>(coordinate));
      }
    }
  }
  return data;
}

void write_pc2(const AnimatedMesh& mesh, const std::string& path) { write_file_atomically(path, pc2_bytes(mesh)); }

}  // namespace famc
