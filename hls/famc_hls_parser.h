// Process 1 of the famc HLS decoder: the CABAC syntax parser. It reads the byte stream and emits the
// in-band command stream (famc_hls_tokens.h) to the inverse delta prediction: the stream-level data
// (header, vertex order, I-mesh positions, triangles, clusters, centres, neighbour lists, weights),
// each segment's header, and per DCT row its side information (p, f) and its non-zero residuals.
//
// The syntax is a hierarchy of FSMs, one per part of docs/bitstream.md, each in its own file:
//
//   famc_hls_stream_header.h     StreamHeader     the 40-byte stream header
//   famc_hls_section_framer.h    SectionFramer    byte counts, engine start, contexts, end_of_section
//   famc_hls_imesh_section.h     ImeshSection     vertex order, positions, triangles
//   famc_hls_skinning_section.h  SkinningSection  clusters, partition, centres, neighbours, weights
//   famc_hls_segment_header.h    SegmentHeader    a segment's frames, DCT length, steps, level coding
//   famc_hls_dct_row.h           DctRow           a segment's rows
//
// decoding through one datapath (famc_hls_binarizer.h: ParserDatapath): the arithmetic decoding engine
// and its input (famc_hls_cabac_engine.h), the binarizer of the multi-bin elements, the first error.
// The Parser below is their top: its phase says which FSM runs; it passes the stream's structure
// (header, I mesh, skinning, then segments until F frames are decoded, then the end of the data).
//
// Structure for HLS: one pipelined loop (parser_process in famc_hls_top.h) whose body is step(): at
// most one bin, at most one input byte and at most one output token per iteration. In a state that
// decodes a multi-bin element, the iteration decodes one bin of it, and when that completes the
// element the state consumes its value in the same iteration. Every FIFO access is non-blocking: an
// iteration that needs a byte that has not arrived, or has a token the next FIFO cannot take, stalls
// without changing any state.
//
// The first error ends the stream: the parser emits the end token with the status and then only drains
// its input up to the end-of-stream marker, ready for the next stream.
#pragma once

#include "famc_hls_binarizer.h"
#include "famc_hls_cabac_engine.h"
#include "famc_hls_dct_row.h"
#include "famc_hls_imesh_section.h"
#include "famc_hls_process.h"
#include "famc_hls_section_framer.h"
#include "famc_hls_segment_header.h"
#include "famc_hls_skinning_section.h"
#include "famc_hls_stream_header.h"
#include "famc_hls_tokens.h"
#include "famc_hls_types.h"

namespace famc_hls {
inline namespace FAMC_HLS_NS {

#ifndef __SYNTHESIS__
struct ParserStats : ProcessStats, EngineCounts {};
#endif

class Parser : public Process<Parser, Token, ParserStats> {
 public:
  enum Phase : uint8_t {
    STREAM_HEADER,   // StreamHeader
    SECTION_START,   // SectionFramer: the byte count, the engine, the contexts of the section
    IMESH,           // ImeshSection
    SKINNING,        // SkinningSection
    SEGMENT_HEADER,  // SegmentHeader
    DCT_ROWS,        // DctRow
    SECTION_END,     // SectionFramer: end_of_section, alignment, byte count
    TRAILING_BYTES,  // SectionFramer: the data end after the last segment
    END_OF_STREAM,   // the end token with the status
    DRAIN,           // the input up to its end marker
  };

  // Prepares for a new stream (control registers only; the arrays are always written before read).
  void reset() {
    phase = STREAM_HEADER;
    reset_output();
    dp.reset();
    header.reset();
    drained = false;
  }

  // True once this stream's end token has been written and the input drained to its end marker.
  bool finished() const { return drained; }
#ifndef __SYNTHESIS__
  Phase current_phase() const { return static_cast<Phase>(static_cast<unsigned>(phase)); }  // instrumentation
#endif

  // The process's work in one iteration (Process::step): false = stalled on the input.
  template <class In>
  bool work(In& in) {
#ifndef __SYNTHESIS__
    dp.engine.probe = probe;
#endif
    const bool was_ok = dp.ok();
    const bool progress = syntax(in);
    if (dp.word_produced) {
      // A token of the iteration that raised the stream's error is dropped: it may come from a bin
      // decoded past the section's end (a sign flag, a skip flag), and a multi-bin element's value is
      // never used then either, however many bins an iteration decodes (the RTL's bypass slices).
      // The end token is not the parser's last word on its link: the drain follows.
      if (!was_ok || dp.ok()) emit(dp.word);
      dp.word_produced = false;
    }
#ifndef __SYNTHESIS__
    static_cast<EngineCounts&>(stats) = dp.engine.counts;
#endif
    if (!progress) return false;
    if (!dp.ok() && phase != END_OF_STREAM && phase != DRAIN) phase = END_OF_STREAM;
    return true;
  }

 private:
  // The state's FSM does one iteration; false = stall.
  template <class In>
  bool syntax(In& in) {
    if (decodes_element()) {
      if (!dp.element_step(in)) return false;
      if (!dp.element.done() || !dp.ok()) return true;
    }
    switch (static_cast<unsigned>(phase)) {
      case STREAM_HEADER: return next(header.step(in, dp));
      case SECTION_START:
      case SECTION_END:
      case TRAILING_BYTES: return next(framer.step(in, dp));
      case IMESH: return next(imesh.step(in, dp, header.params));
      case SKINNING: return next(skinning.step(in, dp, header.params));
      case SEGMENT_HEADER: return next(segment_header.step(in, dp, header.params, to_u64(frames_decoded)));
      case DCT_ROWS: return next(dct_row.step(in, dp, header.params, skinning.clusters(), segment_header.params));
      case END_OF_STREAM: {
        dp.emit(end_token(to_u64(dp.status.code), to_u64(dp.status.error), famc::ProcessId::parser));
        phase = DRAIN;
        return true;
      }
      default: {  // DRAIN: discard the rest of this stream, up to its end marker
        unsigned b = 0;
        bool end = false;
        if (!dp.engine.end_of_data_seen() && !dp.engine.read_byte(in, b, end)) return false;
        if (dp.engine.end_of_data_seen()) drained = true;
        return true;
      }
    }
  }
  bool decodes_element() const {
    switch (static_cast<unsigned>(phase)) {
      case IMESH: return imesh.decodes_element();
      case SKINNING: return skinning.decodes_element();
      case SEGMENT_HEADER: return segment_header.decodes_element();
      case DCT_ROWS: return dct_row.decodes_element();
      default: return false;
    }
  }
  // After an iteration of the phase's FSM: when it is done, the stream's next part.
  bool next(Step s) {
    if (s == Step::stall) return false;
    if (s == Step::busy) return true;
    switch (static_cast<unsigned>(phase)) {
      case STREAM_HEADER:
        frames_decoded = 0;
        open(Section::imesh);
        break;
      case SECTION_START:  // the section's syntax
        if (dp.engine.current_section() == Section::imesh) {
          imesh.begin();
          phase = IMESH;
        } else if (dp.engine.current_section() == Section::skinning) {
          skinning.begin(dp);
          phase = SKINNING;
        } else {
          segment_header.begin(dp);
          phase = SEGMENT_HEADER;
        }
        break;
      case SEGMENT_HEADER:
        dct_row.begin_segment(segment_header.params);
        phase = DCT_ROWS;
        break;
      case SECTION_END:  // the next section: skinning after the I mesh, then segments up to F frames
        if (dp.engine.current_section() == Section::imesh) {
          open(Section::skinning);
          break;
        }
        if (dp.engine.current_section() == Section::segment)
          frames_decoded = to_u64(frames_decoded) + to_u64(header.params.segment_frames);
        if (frames_decoded < header.params.num_p_frames) {
          open(Section::segment);
        } else {
          framer.check_trailing();
          phase = TRAILING_BYTES;
        }
        break;
      case TRAILING_BYTES: phase = END_OF_STREAM; break;
      default:  // IMESH, SKINNING, DCT_ROWS: the section's syntax is complete
        framer.close();
        phase = SECTION_END;
        break;
    }
    return true;
  }
  void open(Section s) {
    framer.open(s, dp);
    phase = SECTION_START;
  }

  uint_t<4> phase;
  bool drained;                   // the end marker has been read after the end token
  uint_t<kFramesDoneBits> frames_decoded;    // P frames of the segments so far
  ParserDatapath dp;
  StreamHeader header;
  SectionFramer framer;
  ImeshSection imesh;
  SkinningSection skinning;
  SegmentHeader segment_header;
  DctRow dct_row;
};

}  // namespace FAMC_HLS_NS
}  // namespace famc_hls
