// The one type header of the famc HLS model: every datapath value of the synthesizable part is
// declared with one of these bit-accurate integer types.
//
//   uint_t<W>  W-bit unsigned (1 <= W <= 64)
//   int_t<W>   W-bit two's complement signed (1 <= W <= 64)
//
// Default: SystemC datatypes (sc_dt::sc_uint<W>, sc_dt::sc_int<W>), which an HLS tool (Catapult,
// Stratus, Vitis with its SystemC front end) maps to exactly W wires. No value of the decoding process
// is wider than 58 bits (docs/fixed_point.md, "Widest intermediates"), so sc_biguint/sc_bigint are not
// needed (and they allocate their digits on the heap, which the zero-allocation rule forbids).
//
// Build switch FAMC_HLS_STDINT: plain <cstdint> types of at least W bits (for speed in software runs).
// The code never relies on wrap-around at W bits (every value fits its declared width by
// docs/fixed_point.md), so both builds compute the same bits; the tests run both.
//
// To use ap_int (Vitis) or ac_int (Catapult) instead, change the two aliases below:
//   template <int W> using uint_t = ap_uint<W>;        template <int W> using int_t = ap_int<W>;
//   template <int W> using uint_t = ac_int<W, false>;  template <int W> using int_t = ac_int<W, true>;
#pragma once

#include <cstdint>

#ifdef FAMC_HLS_STDINT
#include <type_traits>
#define FAMC_HLS_NS stdint_build
#else
#include <systemc>
#define FAMC_HLS_NS sc_build
#endif

namespace famc_hls {
// The two builds get distinct symbol names (an inline namespace), so they can never be mixed up at
// link time.
inline namespace FAMC_HLS_NS {

#ifdef FAMC_HLS_STDINT
template <int W>
using uint_t = typename std::conditional<
    (W <= 8), uint8_t,
    typename std::conditional<(W <= 16), uint16_t,
                              typename std::conditional<(W <= 32), uint32_t, uint64_t>::type>::type>::type;
template <int W>
using int_t = typename std::conditional<
    (W <= 8), int8_t,
    typename std::conditional<(W <= 16), int16_t,
                              typename std::conditional<(W <= 32), int32_t, int64_t>::type>::type>::type;
constexpr const char* kTypeBuild = "stdint";
#else
template <int W>
using uint_t = sc_dt::sc_uint<W>;
template <int W>
using int_t = sc_dt::sc_int<W>;
constexpr const char* kTypeBuild = "sc_dt";
#endif

// Wide intermediates used in expressions (arithmetic is always carried out in these, never in a
// narrower type, so a product or sum cannot wrap before it is range-checked or stored).
using s64 = int_t<64>;
using u64 = uint_t<64>;

// Converts any of the integer types above to a native integer (for indexing, loop bounds and the
// testbench side).
template <class T>
inline int64_t to_i64(const T& v) {
  return static_cast<int64_t>(v);
}
template <class T>
inline uint64_t to_u64(const T& v) {
  return static_cast<uint64_t>(v);
}

}  // namespace FAMC_HLS_NS
}  // namespace famc_hls
