// The entropy coder's efficiency on the shared sequences (issue 4, deliverable 4): every sequence is
// encoded with coder3 (the default) at Q = 8 and Q = 12, K = 16, and its stream measured by
// vectors/efficiency.h: per syntax part the coded bits against the ideal adaptive code length under
// the context models. Prints one Markdown table per sequence, then the parts over all streams.
// Usage: coder_efficiency [NAME=FOLDER ...]   (the CMake target run_coder_efficiency passes the
// unpacked shared sequences)
#include <cstdio>
#include <cstring>
#include <string>

#include "enc/encoder.h"
#include "io/mesh_io.h"
#include "vectors/efficiency.h"

int main(int argc, char** argv) {
  famc::vectors::EfficiencyReport all;
  int sequences = 0;
  for (int i = 1; i < argc; ++i) {
    const char* eq = std::strchr(argv[i], '=');
    if (!eq || eq[1] == 0) continue;  // a sequence whose archive is absent
    const std::string name(argv[i], static_cast<size_t>(eq - argv[i]));
    const famc::AnimatedMesh mesh = famc::read_animation(eq + 1);
    famc::vectors::EfficiencyReport seq;
    for (int q : {8, 12}) {
      famc::EncoderConfig cfg;
      cfg.rate_distortion = false;  // the streams of docs/results.md (the entropy coder, not the encoder's choices)
      cfg.quant_bits = q;
      cfg.clusters = 16;
      cfg.coder = famc::EntropyCoder::coder3;
      const famc::EncodeResult r = famc::encode_animation(mesh, cfg);
      const famc::Status st = famc::vectors::measure_coder_efficiency(r.stream, seq);
      if (!st.ok()) {
        std::fprintf(stderr, "coder_efficiency: %s Q%d: %s\n", name.c_str(), q, st.message);
        return 1;
      }
    }
    const famc::vectors::PartTally t = seq.total();
    std::printf("\n### %s (%u vertices, %zu frames; coder3, Q = 8 and 12, K = 16): coded / ideal %.4f\n\n%s",
                name.c_str(), mesh.num_vertices, mesh.frames.size(), t.coded_bits / t.ideal_bits,
                famc::vectors::format_efficiency(seq).c_str());
    std::fflush(stdout);
    all += seq;
    ++sequences;
  }
  if (sequences == 0) {
    std::fprintf(stderr, "coder_efficiency: no sequence given (are the ../shared/data archives present?)\n");
    return 1;
  }
  std::printf("\n### all %d sequences, %llu streams\n\n%s", sequences, static_cast<unsigned long long>(all.streams),
              famc::vectors::format_efficiency(all).c_str());
  return 0;
}
