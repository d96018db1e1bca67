// famc_out_reg: the output register of a process. A process produces at most one word per step; the
// word goes out in the same cycle when the FIFO takes it, and is held here otherwise. While a word is
// held the process makes no step (busy_o), so a process never holds more than one word
// (docs/hls.md, "FIFO depths": why depth-1 FIFOs never deadlock).
`default_nettype none

module famc_out_reg #(
  parameter int unsigned WIDTH = 8
) (
  input  wire logic             clk_i,
  input  wire logic             rst_ni,
  // the word the process produced in this step
  input  wire logic             word_valid_i,
  input  wire logic [WIDTH-1:0] word_i,
  // to the FIFO
  output logic                  valid_o,
  input  wire logic             ready_i,
  output logic      [WIDTH-1:0] data_o,
  // a word is held: the process must not step (it only waits for the FIFO)
  output logic                  held_o,
  // the held word, or the word of this step, was written
  output logic                  written_o
);
  logic held_q, held_d;
  logic [WIDTH-1:0] word_q, word_d;

  assign held_o = held_q;
  assign valid_o = held_q || word_valid_i;
  assign data_o = held_q ? word_q : word_i;
  assign written_o = valid_o && ready_i;

  always_comb begin
    held_d = held_q;
    word_d = word_q;
    if (held_q) begin
      if (ready_i) held_d = 1'b0;
    end else if (word_valid_i && !ready_i) begin
      held_d = 1'b1;
      word_d = word_i;
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      held_q <= 1'b0;
      word_q <= '0;
    end else begin
      held_q <= held_d;
      word_q <= word_d;
    end
  end

`ifndef SYNTHESIS
  // A process steps only while nothing is held, so it cannot offer a second word.
  a_one_word: assert property (@(posedge clk_i) disable iff (!rst_ni) !(held_q && word_valid_i))
    else $error("famc_out_reg: a new word while one is held");
`endif
endmodule

`default_nettype wire
