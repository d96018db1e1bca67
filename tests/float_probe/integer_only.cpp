// The positive control of "decoder_flags_reject_floating_point": uses_float.cpp with the
// floating-point arithmetic written in fixed point. It must compile with the same flags, so that the
// probe's failure is the flags' doing and not a broken compiler command.
#include <cstdint>

int32_t scale(int32_t x) { return (x + 1) >> 1; }
