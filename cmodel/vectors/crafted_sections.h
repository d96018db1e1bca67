// Sections written bin by bin, for the crafted streams of the suite (errors.cpp: the checks no
// single-byte change of a valid stream reaches; boundaries.cpp: the values at and past each limit
// that no section writer writes). Internal to cmodel/vectors.
#pragma once

#include <cstdint>
#include <vector>

#include "common/binarization.h"
#include "common/cabac_encoder.h"
#include "common/stream_format.h"
#include "enc/section_writer.h"

namespace famc::vectors {

inline std::vector<uint8_t> header_bytes(const StreamHeader& h) {
  std::vector<uint8_t> s;
  write_stream_header(h, s);
  return s;
}

// One section written bin by bin: `body` codes the payload into the writer, then end_of_section.
template <class Body>
void raw_section(std::vector<uint8_t>& stream, Body&& body) {
  std::vector<uint8_t> payload;
  CabacWriter w(payload);
  body(w);
  w.encode_terminate(1);
  append_section(payload, stream);
}

// A skinning section payload of K clusters with every vertex (one) in cluster 0, each cluster's
// translation coded as `translation` on every axis, then the neighbour lists `lists` writes.
template <class Lists>
void skinning_payload(BinEncoder& w, uint32_t K, uint32_t translation, Lists&& lists) {
  SkinningContexts c;
  c.init();
  encode_fl(w, BinContexts::bypass(), K - 1, 6);
  const uint32_t sym = 0;
  encode_symbol_runs(w, BinContexts::one(c.partition_symbol), BinContexts::one(c.partition_run), &sym, 1,
                     index_bits(K));
  for (uint32_t k = 0; k < K; ++k)
    for (int a = 0; a < 3; ++a) encode_fl(w, BinContexts::bypass(), translation, 8);
  lists(w, c);
}

}  // namespace famc::vectors
