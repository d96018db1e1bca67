#include "vectors/stress.h"

#include <algorithm>
#include <cstdlib>

#include "common/binarization.h"
#include "common/delta_prediction.h"
#include "common/idct.h"
#include "enc/section_writer.h"

namespace famc::vectors {

uint64_t Rng::next() {  // splitmix64
  uint64_t z = (s_ += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

uint32_t Rng::below(uint32_t n) { return static_cast<uint32_t>(next() % n); }

int64_t Rng::range(int64_t lo, int64_t hi) {
  return lo + static_cast<int64_t>(next() % static_cast<uint64_t>(hi - lo + 1));
}

namespace {

using Spec = StressSpec;

// Generates the rows of one array of the DCT stage, keeping the decoder's delta-prediction state.
class ArrayGenerator {
 public:
  // `last_counter`: the last significant position of sparse rows cycles over 0..N-1 through it (the
  // three residual arrays share one, as they share their contexts).
  ArrayGenerator(Rng& rng, int log2n, int f_shift, Spec::Rows mode, uint32_t* last_counter)
      : rng_(rng), n_(1u << log2n), log2n_(log2n), f_shift_(f_shift), f_max_(delta_f_max(1u << log2n, f_shift)),
        f_pred_(f_max_), mode_(mode), next_last_(*last_counter) {}

  // One row whose levels stay within +-lmax (the profile bound for the row's step).
  // `explicit_skip` (non-canonical vectors): set when the row repeats the skip candidate but is to be
  // coded with skip_flag = 0.
  RowPlan row(int32_t lmax, std::vector<int32_t>& levels_out, bool* explicit_skip = nullptr) {
    const uint32_t r = static_cast<uint32_t>(hist_.size());
    const uint32_t p_limit = std::min<uint32_t>(r, profile::kMaxDeltaOffset);
    RowPlan plan;
    int kind = choose_kind();
    // side information
    uint32_t p = 0, f = f_pred_;
    if (kind == kMaxEscape && r >= 1 && last_was_max_) {
      p = 1, f = f_max_;
    } else {
      if (kind == kMaxEscape) kind = kMaxLevel;
      const uint32_t c = rng_.below(100);
      if (c < 30) {
        p = p_prev_ <= p_limit ? p_prev_ : 0;  // the skip candidate (p_prev, f_pred)
        if (explicit_skip) *explicit_skip = rng_.chance(60);
      }
      else if (c < 45) p = 0;
      else if (c < 75) p = p_limit ? 1 + rng_.below(p_limit) : 0;
      else p = p_limit;                                   // as far back as allowed (32 at most)
      if (p > 0 && !(c < 30)) {
        const uint32_t fc = rng_.below(100);
        const uint32_t steps = ((f_max_ - 1) >> f_shift_) + 1;  // admissible f: 1 + i 2^b, i < steps
        if (fc < 25) f = f_pred_;                               // dimRes = 0
        else if (fc < 40) f = 1;
        else if (fc < 55) f = f_max_;
        else f = 1 + (rng_.below(steps) << f_shift_);
      }
    }
    if (kind == kAccumulator) p = 0, f = f_pred_;  // the coefficients exactly as generated
    last_was_max_ = false;
    const int32_t* ref = p > 0 ? hist_[r - p].data() : nullptr;
    // residual pattern, then the levels it gives, kept within the profile bound
    int64_t res[profile::kMaxDctLength] = {};
    fill_residual(kind, lmax, res);
    std::vector<int32_t> level(n_);
    for (uint32_t k = 0; k < n_; ++k) {
      const int64_t pred = ref && k < f ? ref[k] : 0;
      int64_t l = res[k] + pred;
      if (kind == kMaxEscape) l = ref && k < f ? -pred : 0;  // |residual| = 2 |ref| up to 2^18 - 2
      if (kind == kMaxLevel) l = rng_.chance(50) ? lmax : -lmax;
      l = std::clamp<int64_t>(l, -lmax, lmax);
      level[k] = static_cast<int32_t>(l);
      plan.residual[k] = static_cast<int32_t>(l - pred);
    }
    if (kind == kMaxLevel) last_was_max_ = true;
    plan.p = p;
    plan.f = p > 0 ? f : f_pred_;
    p_prev_ = p;
    if (p > 0) f_pred_ = f;
    hist_.push_back(level);
    levels_out = level;
    return plan;
  }

 private:
  enum Kind { kEmpty, kSparse, kDense, kDcOnly, kLastOnly, kMaxLevel, kMaxEscape, kAccumulator, kSmall, kSweep };

  int choose_kind() {
    switch (mode_) {
      case Spec::Rows::empty: return kEmpty;
      case Spec::Rows::max_level: return kMaxLevel;
      case Spec::Rows::max_accumulator: return kAccumulator;
      case Spec::Rows::last_only: return rng_.chance(50) ? kLastOnly : kEmpty;
      case Spec::Rows::small: return rng_.chance(30) ? kEmpty : kSmall;
      case Spec::Rows::last_sweep: return kSweep;
      case Spec::Rows::escapes: {
        const uint32_t c = rng_.below(100);
        return c < 35 ? kMaxLevel : c < 75 ? kMaxEscape : c < 90 ? kSparse : kDense;
      }
      case Spec::Rows::mixed: break;
    }
    const uint32_t c = rng_.below(100);
    return c < 15 ? kEmpty : c < 50 ? kSparse : c < 62 ? kDense : c < 70 ? kDcOnly : c < 78 ? kLastOnly
         : c < 83 ? kMaxLevel : c < 88 ? kMaxEscape : kSmall;
  }

  int64_t magnitude(int32_t lmax) {
    const uint32_t c = rng_.below(100);
    int64_t m;
    if (c < 50) m = 1 + rng_.below(3);
    else if (c < 80) m = 1 + rng_.below(1u << (1 + rng_.below(10)));
    else m = 1 + rng_.below(static_cast<uint32_t>(lmax));
    return std::min<int64_t>(m, lmax);
  }

  void fill_residual(int kind, int32_t lmax, int64_t* res) {
    auto sign = [&] { return rng_.chance(50) ? -1 : 1; };
    switch (kind) {
      case kEmpty:
      case kMaxLevel:
      case kMaxEscape: return;
      case kSparse: {
        const uint32_t last = next_last_++ % n_;  // the last significant position cycles over 0..N-1
        res[last] = sign() * magnitude(lmax);
        for (uint32_t k = 0; k < last; ++k)
          if (rng_.chance(35)) res[k] = sign() * magnitude(lmax);
        return;
      }
      case kSweep: {  // last significant position = the counter, a few small levels before it
        const uint32_t last = next_last_++ % n_;
        res[last] = sign() * (1 + rng_.below(2));
        for (uint32_t k = 0; k < last; ++k)
          if (rng_.chance(15)) res[k] = sign();
        return;
      }
      case kDense:
        for (uint32_t k = 0; k < n_; ++k) res[k] = sign() * magnitude(lmax);
        return;
      case kDcOnly: res[0] = sign() * magnitude(lmax); return;
      case kLastOnly: res[n_ - 1] = sign() * magnitude(lmax); return;  // every flag 0, position N-1 inferred
      case kSmall:
        for (uint32_t k = 0; k < n_; ++k)
          if (rng_.chance(30)) res[k] = sign() * (1 + rng_.below(2));
        return;
      case kAccumulator: {
        // Every coefficient at the bound, with the sign of the basis at one output: the inverse DCT
        // accumulator reaches its largest magnitude there.
        const uint32_t at = rng_.below(n_);
        const int s = sign();
        for (uint32_t k = 0; k < n_; ++k) res[k] = (idct_basis(log2n_, k, at) >= 0 ? s : -s) * int64_t{lmax};
        return;
      }
    }
  }

  Rng& rng_;
  uint32_t n_;
  int log2n_;
  int f_shift_;
  uint32_t f_max_;
  uint32_t p_prev_ = 0, f_pred_;
  Spec::Rows mode_;
  bool last_was_max_ = false;
  uint32_t& next_last_;
  std::vector<std::vector<int32_t>> hist_;
};

int32_t level_bound(uint32_t step) {
  const int64_t by_step = profile::kMaxAbsCoefficient / step;
  return static_cast<int32_t>(std::min<int64_t>(profile::kMaxAbsLevel, by_step));
}

uint32_t choose_step(Rng& rng, Spec::Steps mode) {
  switch (mode) {
    case Spec::Steps::one: return 1;
    case Spec::Steps::max: return profile::kMaxStep;             // levels up to +-128
    case Spec::Steps::big_levels: return 16384;                  // levels up to 2^17 - 1, |X| up to 2^31 - 2^14
    case Spec::Steps::random: break;
  }
  const uint32_t c = rng.below(100);
  if (c < 20) return 1;
  if (c < 30) return profile::kMaxStep;
  return 1 + rng.below(1u << (1 + rng.below(16)));
}

void add_feature(std::vector<std::string>& f, const std::string& s) {
  if (std::find(f.begin(), f.end(), s) == f.end()) f.push_back(s);
}

}  // namespace

StressVector generate_stress_vector(const StressSpec& spec) {
  Rng rng(spec.seed);
  StressVector out;
  StreamHeader& h = out.header;
  h.entropy_coder = static_cast<EntropyCoder>(spec.entropy_coder);
  h.grid_bits = static_cast<uint8_t>(spec.grid_bits);
  h.weight_bits = static_cast<uint8_t>(spec.weight_bits);
  h.f_shift = static_cast<uint8_t>(spec.f_shift);
  h.segment_frames = static_cast<uint8_t>(spec.segment_frames);
  h.num_vertices = spec.vertices;
  h.num_triangles = spec.triangles;
  h.num_p_frames = spec.p_frames;
  if (spec.random_float_bits) {
    for (uint32_t& b : h.bbox_min_bits) b = static_cast<uint32_t>(rng.next());
    h.grid_step_bits = static_cast<uint32_t>(rng.next());
  } else {
    h.bbox_min_bits[0] = 0xbf800000u;  // -1.0f
    h.bbox_min_bits[1] = 0x00000000u;  // 0.0f
    h.bbox_min_bits[2] = 0x3f000000u;  // 0.5f
    h.grid_step_bits = 0x3a800000u;    // 2^-10
  }
  const uint32_t V = spec.vertices, K = spec.clusters;
  const int64_t grid_max = (int64_t{1} << spec.grid_bits) - 1;
  std::vector<std::string>& feat = out.features;

  // I mesh
  ImeshSyntax im;
  im.vertex_order_present = spec.vertex_order;
  im.coded_to_original.resize(V);
  for (uint32_t i = 0; i < V; ++i) im.coded_to_original[i] = i;
  if (spec.vertex_order) {
    for (uint32_t i = V; i-- > 1;) std::swap(im.coded_to_original[i], im.coded_to_original[rng.below(i + 1)]);
    add_feature(feat, "vertex_order_present");
  }
  im.positions.resize(V);
  for (uint32_t v = 0; v < V; ++v)
    for (int a = 0; a < 3; ++a) {
      int64_t x;
      switch (spec.positions) {
        case Spec::Positions::extremes: x = ((v + a) % 2) ? grid_max : 0; break;  // deltas of +-(2^G - 1)
        case Spec::Positions::small: x = grid_max / 2 + rng.range(-3, 3); break;
        default: x = rng.range(0, grid_max);
      }
      im.positions[v][a] = static_cast<uint16_t>(x);
    }
  if (spec.positions == Spec::Positions::extremes) add_feature(feat, "max_position_deltas");
  im.triangles.resize(spec.triangles);
  for (auto& t : im.triangles)
    for (uint32_t& i : t) i = rng.below(V);
  if (spec.triangles == 0) add_feature(feat, "no_triangles");

  // skinning
  SkinningSyntax sk;
  sk.num_clusters = K;
  sk.cluster_of_vertex.assign(V, 0);
  std::vector<std::pair<uint32_t, uint32_t>> pairs;  // (symbol, run) as coded in non-canonical vectors
  if (K > 1) {
    uint32_t v = 0, run_i = 0;
    while (v < V) {
      uint32_t len = spec.partition_runs.empty() ? (rng.chance(30) ? 1 : 1 + rng.below(2 + V / 2))
                                                 : spec.partition_runs[run_i++ % spec.partition_runs.size()];
      len = std::min(std::max(len, 1u), V - v);
      const uint32_t sym = rng.below(K);
      for (uint32_t i = 0; i < len; ++i) sk.cluster_of_vertex[v++] = sym;
      if (spec.noncanonical && len >= 2) {  // one run as two pairs with the same symbol
        const uint32_t first = 1 + rng.below(len - 1);
        pairs.push_back({sym, first});
        pairs.push_back({sym, len - first});
        add_feature(feat, "partition_pairs_with_the_same_symbol");
      } else if (!pairs.empty() && pairs.back().first == sym) {
        pairs.push_back({sym, len});  // the run after a run of the same symbol: not merged
        add_feature(feat, "partition_pairs_with_the_same_symbol");
      } else {
        pairs.push_back({sym, len});
      }
    }
  }
  sk.centres.resize(K);
  for (auto& c : sk.centres)
    for (int a = 0; a < 3; ++a) {
      const uint32_t cc = rng.below(10);
      c[a] = static_cast<int32_t>(cc == 0 ? 0 : cc == 1 ? grid_max : rng.range(0, grid_max));
    }
  sk.neighbours.assign(K, {});
  if (K > 1 && spec.neighbours != Spec::Neighbours::none) {
    for (uint32_t k = 0; k < K; ++k) {
      const uint32_t most = std::min<uint32_t>(profile::kMaxClusterNeighbours, K - 1);
      const uint32_t count = spec.neighbours == Spec::Neighbours::max ? most : rng.below(most + 1);
      std::vector<uint32_t> pool;
      for (uint32_t j = 0; j < K; ++j)
        if (j != k) pool.push_back(j);
      for (uint32_t i = 0; i < count; ++i) std::swap(pool[i], pool[i + rng.below(static_cast<uint32_t>(pool.size()) - i)]);
      pool.resize(count);
      std::sort(pool.begin(), pool.end());
      sk.neighbours[k] = pool;
      if (count == profile::kMaxClusterNeighbours) add_feature(feat, "8_neighbours");
    }
  }
  sk.eta.assign(V, 0);
  sk.weights.assign(V, {});
  const uint32_t total = 1u << spec.weight_bits;
  for (uint32_t v = 0; v < V; ++v) {
    const auto& nb = sk.neighbours[sk.cluster_of_vertex[v]];
    if (nb.empty()) continue;
    bool e = false;
    switch (spec.eta) {
      case Spec::Eta::all: e = true; break;
      case Spec::Eta::none: e = false; break;
      case Spec::Eta::alternate: e = v % 2 == 0; break;
      case Spec::Eta::random: e = rng.chance(50); break;
    }
    sk.eta[v] = e;
    if (!e) continue;
    std::vector<uint32_t> w(nb.size(), 0);
    const uint32_t c = rng.below(4);
    if (spec.weights == Spec::Weights::extreme && c == 0) {
      w[rng.below(static_cast<uint32_t>(w.size()))] = total;  // own weight 0, the top bit plane used
    } else if (spec.weights == Spec::Weights::extreme && c == 1) {
      // all zero: own weight 2^Qw
    } else {
      uint32_t left = total;
      for (auto& x : w) {
        x = rng.below(left + 1);
        if (rng.chance(50)) x /= 2;
        left -= x;
      }
    }
    sk.weights[v] = w;
  }

  std::vector<uint8_t> stream;
  write_stream_header(h, stream);
  SectionBits bits;
  append_section(write_imesh_section(h, im, bits), stream);
  if (spec.noncanonical) sk.explicit_partition = pairs;
  append_section(write_skinning_section(h, sk, bits), stream);

  // segments
  const uint32_t S = spec.segment_frames, F = spec.p_frames;
  for (uint32_t s = 0; s * S < F; ++s) {
    SegmentSyntax seg;
    seg.num_frames = std::min(S, F - s * S);
    int smallest = 0;
    while ((1u << smallest) < seg.num_frames) ++smallest;
    switch (spec.dct_length) {
      case Spec::DctLength::smallest: seg.log2_dct_length = smallest; break;
      case Spec::DctLength::max: seg.log2_dct_length = profile::kMaxLog2DctLength; break;
      case Spec::DctLength::random:
        // the smallest length, or one or two steps longer (the decoder must accept any N >= n)
        seg.log2_dct_length = std::min(profile::kMaxLog2DctLength, smallest + (rng.chance(50) ? static_cast<int>(rng.range(1, 2)) : 0));
    }
    if (seg.log2_dct_length > smallest) add_feature(feat, "dct_longer_than_segment");
    if (seg.num_frames < S) add_feature(feat, "short_last_segment");
    for (uint32_t& st : seg.step) st = choose_step(rng, spec.steps);
    for (int i = 0; i < 4; ++i) {
      const int c = spec.random_coding ? static_cast<int>(rng.below(16)) : spec.coding_offset + i + 4 * static_cast<int>(s);
      seg.coding[i].k = static_cast<uint8_t>(c % 8 + 1);
      seg.coding[i].two_prefix_ctx = (c / 8) % 2 == 1;
    }
    std::vector<int32_t> levels;
    uint32_t motion_last = 0, residual_last = 0;
    ArrayGenerator motion(rng, seg.log2_dct_length, spec.f_shift, spec.motion_rows, &motion_last);
    seg.motion_rows.resize(size_t{K} * profile::kAffineParams);
    for (uint32_t r = 0; r < seg.motion_rows.size(); ++r) {
      const uint32_t param = r / K;
      bool ex = false;
      seg.motion_rows[r] = motion.row(level_bound(seg.step[param >= 9 ? 1 : 0]), levels, spec.noncanonical ? &ex : nullptr);
      seg.motion_rows[r].explicit_skip = ex;
      out.row_levels.push_back(levels);
    }
    ArrayGenerator axis[3] = {{rng, seg.log2_dct_length, spec.f_shift, spec.rows, &residual_last},
                              {rng, seg.log2_dct_length, spec.f_shift, spec.rows, &residual_last},
                              {rng, seg.log2_dct_length, spec.f_shift, spec.rows, &residual_last}};
    for (auto& a : seg.axis_rows) a.resize(V);
    for (uint32_t v = 0; v < V; ++v)
      for (int a = 0; a < 3; ++a) {
        bool ex = false;
        seg.axis_rows[a][v] = axis[a].row(level_bound(seg.step[2]), levels, spec.noncanonical ? &ex : nullptr);
        seg.axis_rows[a][v].explicit_skip = ex;
        out.row_levels.push_back(levels);
      }
    append_section(write_segment_section(h, seg, bits), stream);
    if (spec.noncanonical) add_feature(feat, "explicit_rows_repeating_the_skip_candidate");
  }
  out.stream = std::move(stream);
  return out;
}

std::vector<StressSpec> stress_suite() {
  std::vector<StressSpec> v;
  using P = Spec::Positions;
  using N = Spec::Neighbours;
  using E = Spec::Eta;
  using D = Spec::DctLength;
  using St = Spec::Steps;
  using R = Spec::Rows;
  auto add = [&](const char* name, const char* what) -> StressSpec& {
    StressSpec s;
    s.name = name;
    s.description = what;
    s.seed = 0x5eed0000u + v.size();
    s.coding_offset = static_cast<int>(v.size() * 4);
    v.push_back(s);
    return v.back();
  };
  {
    auto& s = add("stress_minimal", "V = 1, no triangles, no P frames: the stream ends after the skinning section");
    s.vertices = 1, s.triangles = 0, s.p_frames = 0, s.segment_frames = 64;
  }
  {
    auto& s = add("stress_v1_dct1", "one vertex, one P frame per segment, DCT length 1 (empty significance map)");
    s.vertices = 1, s.triangles = 1, s.p_frames = 3, s.segment_frames = 1, s.dct_length = D::smallest;
  }
  {
    auto& s = add("stress_seg1_dct64", "segments of one frame coded with a DCT of length 64");
    s.vertices = 1, s.p_frames = 2, s.segment_frames = 1, s.dct_length = D::max, s.clusters = 1, s.rows = R::small,
    s.motion_rows = R::small;
  }
  {
    auto& s = add("stress_seg2_short", "segments of 2 frames and a short last one of 1");
    s.vertices = 4, s.p_frames = 5, s.segment_frames = 2, s.clusters = 2, s.vertex_order = true;
  }
  {
    auto& s = add("stress_seg64", "one segment of 64 frames (the longest), DCT length 64");
    s.vertices = 3, s.p_frames = 64, s.segment_frames = 64, s.clusters = 1, s.rows = R::small, s.motion_rows = R::small;
  }
  {
    auto& s = add("stress_seg64_short", "64 frames then a short last segment of 6 (DCT lengths 64 and 8 or more)");
    s.vertices = 2, s.p_frames = 70, s.segment_frames = 64, s.clusters = 1, s.rows = R::small, s.motion_rows = R::small,
    s.dct_length = D::random;
  }
  {
    auto& s = add("stress_k64", "K = 64 > V: clusters without vertices, 8 neighbours each, Qw = 12 (13 bit planes)");
    s.vertices = 8, s.clusters = 64, s.neighbours = N::max, s.eta = E::all, s.weight_bits = 12, s.p_frames = 1,
    s.segment_frames = 1, s.rows = R::small, s.motion_rows = R::empty;
  }
  {
    auto& s = add("stress_k9_max_neighbours", "K = 9: every cluster lists all 8 others; eta alternating");
    s.vertices = 18, s.clusters = 9, s.neighbours = N::max, s.eta = E::alternate, s.p_frames = 1, s.segment_frames = 4,
    s.weights = Spec::Weights::extreme, s.motion_rows = R::small, s.rows = R::small;
  }
  {
    auto& s = add("stress_k2_eta_none", "K = 2 with neighbour lists but every eta = 0; long partition runs (> 14)");
    s.vertices = 40, s.clusters = 2, s.neighbours = N::max, s.eta = E::none, s.partition_runs = {20, 1, 19},
    s.p_frames = 2, s.segment_frames = 2, s.motion_rows = R::empty;
  }
  {
    auto& s = add("stress_k1", "K = 1: no partition, no neighbours, no eta, no weights");
    s.vertices = 10, s.clusters = 1, s.p_frames = 4, s.segment_frames = 4;
  }
  {
    auto& s = add("stress_weights_qw1", "Qw = 1 (2 bit planes), a neighbour taking the whole weight 2^Qw, eta all 1");
    s.vertices = 16, s.clusters = 5, s.neighbours = N::random, s.eta = E::all, s.weight_bits = 1,
    s.weights = Spec::Weights::extreme, s.p_frames = 2, s.segment_frames = 2;
  }
  {
    auto& s = add("stress_p32", "p up to 32 (the largest offset) in the motion and residual arrays, 36 vertices");
    s.vertices = 36, s.clusters = 3, s.p_frames = 2, s.segment_frames = 2, s.dct_length = D::smallest, s.rows = R::small,
    s.motion_rows = R::small;
  }
  {
    auto& s = add("stress_dimres_b0", "b = 0 with N = 64: f_max = 64, |dimRes| up to 63 (escapes), sign coded and inferred");
    s.vertices = 14, s.clusters = 2, s.f_shift = 0, s.p_frames = 3, s.segment_frames = 4, s.dct_length = D::max,
    s.rows = R::empty, s.motion_rows = R::empty;
  }
  {
    auto& s = add("stress_fshift5", "b = 5 with N = 64: f is 1 or 33 (f_max), |dimRes| at most 1");
    s.vertices = 6, s.clusters = 2, s.f_shift = 5, s.p_frames = 9, s.segment_frames = 8, s.dct_length = D::max,
    s.rows = R::empty, s.motion_rows = R::empty;
  }
  {
    auto& s = add("stress_escape_max", "levels +-(2^17 - 1) then their negation: abs_level_minus1 = 262141 (the longest escape)");
    s.vertices = 3, s.clusters = 1, s.p_frames = 2, s.segment_frames = 2, s.steps = St::one, s.rows = R::escapes,
    s.motion_rows = R::escapes;
  }
  {
    auto& s = add("stress_escape_max_k8", "the longest escapes again, with k = 8 and two prefix contexts");
    s.vertices = 2, s.clusters = 1, s.p_frames = 2, s.segment_frames = 2, s.steps = St::one, s.rows = R::escapes,
    s.motion_rows = R::escapes;
    s.coding_offset = 15;  // k = 8 with two contexts first
  }
  {
    auto& s = add("stress_max_step", "step 2^24 - 1 everywhere: levels +-128, |X| up to 2^31 - 2^7");
    s.vertices = 3, s.clusters = 1, s.p_frames = 2, s.segment_frames = 2, s.steps = St::max, s.rows = R::max_level,
    s.motion_rows = R::max_level;
  }
  {
    auto& s = add("stress_max_coeff", "step 16384 and levels +-(2^17 - 1): |X| = 2^31 - 2^14");
    s.vertices = 3, s.clusters = 1, s.p_frames = 2, s.segment_frames = 2, s.steps = St::big_levels,
    s.rows = R::max_level, s.motion_rows = R::max_level;
  }
  {
    auto& s = add("stress_max_accumulator", "64 coefficients at the bound with the basis's signs: the largest inverse DCT sums; D, b, r clipped");
    s.vertices = 1, s.clusters = 1, s.p_frames = 64, s.segment_frames = 64, s.steps = St::max,
    s.rows = R::max_accumulator, s.motion_rows = R::empty, s.dct_length = D::max;
  }
  {
    auto& s = add("stress_prediction_extremes", "G = 16, x0 and centres at 0 and 2^16 - 1, D and b clipped at +-2^26 and +-2^30, Qw = 12");
    s.vertices = 6, s.clusters = 2, s.positions = P::extremes, s.neighbours = N::max, s.eta = E::all,
    s.weight_bits = 12, s.weights = Spec::Weights::extreme, s.p_frames = 1, s.segment_frames = 1,
    s.steps = St::big_levels, s.motion_rows = R::max_level, s.rows = R::small;
  }
  {
    auto& s = add("stress_grid4", "G = 4 (positions 0..15), reconstructions clipped at both ends");
    s.grid_bits = 4, s.vertices = 8, s.clusters = 2, s.p_frames = 4, s.segment_frames = 2;
  }
  {
    auto& s = add("stress_vertex_order", "a random vertex permutation with V = 33 (6-bit indices), many triangles");
    s.vertices = 33, s.triangles = 70, s.vertex_order = true, s.clusters = 4, s.p_frames = 1, s.segment_frames = 1,
    s.positions = P::extremes, s.motion_rows = R::small, s.rows = R::small;
  }
  {
    auto& s = add("stress_coder3_floats", "entropy_coder = 3, arbitrary float bit patterns in the header (not checked)");
    s.entropy_coder = 3, s.random_float_bits = true, s.vertices = 5, s.clusters = 3, s.p_frames = 5,
    s.segment_frames = 5, s.random_coding = true, s.dct_length = D::random;
  }
  {
    auto& s = add("stress_empty_rows", "every row empty (coded_block_flag = 0), side information only; 24 frames, N = 32");
    s.vertices = 16, s.clusters = 4, s.p_frames = 24, s.segment_frames = 24, s.rows = R::empty, s.motion_rows = R::empty;
  }
  {
    auto& s = add("stress_last_only", "rows whose only coefficient is the last one (N - 1, inferred significant)");
    s.vertices = 6, s.clusters = 1, s.p_frames = 16, s.segment_frames = 16, s.rows = R::last_only,
    s.motion_rows = R::last_only;
  }
  {
    auto& s = add("stress_gentle", "identity motion and small residuals: reconstructions inside the grid");
    s.vertices = 20, s.clusters = 3, s.positions = P::small, s.p_frames = 8, s.segment_frames = 8,
    s.motion_rows = R::empty, s.rows = R::small, s.steps = St::one;
  }
  {
    auto& s = add("stress_last_sweep", "N = 64: the last significant coefficient at every position 0..63 in both context sets");
    s.vertices = 22, s.clusters = 6, s.p_frames = 2, s.segment_frames = 2, s.dct_length = D::max, s.rows = R::last_sweep,
    s.motion_rows = R::last_sweep;
  }
  {
    auto& s = add("stress_noncanonical", "legal forms the encoder never writes: skip_flag = 0 with p = p_prev and "
                                         "f = f_pred, partition pairs repeating a symbol");
    s.vertices = 12, s.clusters = 3, s.p_frames = 4, s.segment_frames = 4, s.noncanonical = true,
    s.rows = R::small, s.motion_rows = R::small;
  }
  for (int i = 0; i < 4; ++i) {
    static const char* const names[4] = {"stress_random_a", "stress_random_b", "stress_random_c", "stress_random_d"};
    auto& s = add(names[i], "random mix of every row kind, side-information choice and level coding");
    const uint32_t u = static_cast<uint32_t>(i);
    s.vertices = 4 + u, s.clusters = 1 + 2 * u, s.p_frames = 4 + u, s.segment_frames = 2 + u, s.f_shift = i, s.grid_bits = 10 + 2 * i, s.weight_bits = 4 + 2 * i,
    s.random_coding = true, s.triangles = 5 * static_cast<uint32_t>(i), s.dct_length = D::random;
  }
  return v;
}

}  // namespace famc::vectors
