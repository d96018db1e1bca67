// Compiled by the test "decoder_flags_reject_floating_point" with the flags of the fixed-point
// decoder libraries: it must fail to compile, and fail because of the floating-point arithmetic
// (the test checks the compiler's message), which shows that those flags turn any floating-point
// operation in famc_common or famc_dec into a compile error. Its integer signature is the case that
// matters: a float hidden inside a fixed-point function.
#include <cstdint>

int32_t scale(int32_t x) { return static_cast<int32_t>(x * 0.5); }
