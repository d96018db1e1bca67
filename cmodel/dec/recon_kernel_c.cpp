// The reference reconstruction kernels and the process-wide choice of kernels (dec/recon_kernel.h).
#include <atomic>
#include <cstdlib>
#include <cstring>

#include "dec/recon_kernel.h"

namespace famc {
namespace {

void prepare_c(const ClusterAffine*, uint32_t, uint32_t, ClusterTracks&) {}

void reconstruct_vertex_plain_c(const VertexRecon& r) {
  reconstruct_vertex_c(r, [](uint32_t, const int64_t*, const std::array<uint16_t, 3>&) {});
}

constexpr ReconKernels kReconKernelsC = {"c", inverse_dct, prepare_c, reconstruct_vertex_plain_c};

// FAMC_KERNELS=c selects the reference kernels at start-up (any other value, or none: the fast ones).
ReconKernelChoice initial_choice() {
  const char* env = std::getenv("FAMC_KERNELS");
  return env && std::strcmp(env, "c") == 0 ? ReconKernelChoice::c : ReconKernelChoice::fast;
}

std::atomic<ReconKernelChoice>& choice() {
  static std::atomic<ReconKernelChoice> c{initial_choice()};
  return c;
}

}  // namespace

const ReconKernels& recon_kernels_c() { return kReconKernelsC; }

void select_recon_kernels(ReconKernelChoice c) { choice().store(c, std::memory_order_relaxed); }

const ReconKernels* selected_fast_recon_kernels() {
  static const ReconKernels* const best = recon_kernels_fast_variants().back();
  return choice().load(std::memory_order_relaxed) == ReconKernelChoice::fast ? best : nullptr;
}

}  // namespace famc
