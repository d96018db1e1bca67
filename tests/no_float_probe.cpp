// Compiled by the test "decoder_flags_reject_floating_point" with the flags of the fixed-point
// decoder libraries: it must fail to compile, which shows that those flags turn any floating-point
// operation in famc_common or famc_dec into a compile error.
double scale(double x) { return x * 0.5; }
