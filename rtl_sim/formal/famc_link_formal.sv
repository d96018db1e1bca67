// famc_link_formal: the proof harness of a link of famc_dec_top (scripts/formal, proof "link"): a
// process's output register (famc_out_reg) writing into a famc_fifo that the next process reads.
// Every link of the decoder is one of these (the parser, delta, dequant_idct and recon write through
// famc_out_reg; the FIFOs' read sides feed the next process or the output port). Proven:
//  - the valid/ready hold rule on the write side (famc_fifo's a_wdata_held, now an assertion on
//    famc_out_reg) and on the read side (a_rdata_held), with the FIFO's other assertions;
//  - the testbench's deadlock watchdog (rtl_sim/tb: it counts the cycles in which no handshake
//    happens and no process does work, probe_busy = out_held ? out_written : commit) counts only
//    cycles in which the link stands still: no word moves, the output register and the FIFO keep
//    their state (famc_fifo's a_idle_frozen, a_reg_frozen here).
// The processes' side, as each of them does it: a process steps only while its register holds
// nothing (step = !out_held), and produces at most one word in a step that completes (commit).
`default_nettype none

module famc_link_formal #(
  parameter int unsigned WIDTH = 4,
  parameter int unsigned DEPTH = 2
) (
  input  wire logic                       clk_i,
  input  wire logic                       rst_ni,
  input  wire logic [$clog2(DEPTH+1)-1:0] depth_i,
  input  wire logic                       commit_i,  // the producer's step would complete
  input  wire logic                       emit_i,    // ... with a word
  input  wire logic [WIDTH-1:0]           word_i,
  input  wire logic                       rready_i   // the consumer takes a word
);
  localparam int unsigned COUNT_W = $clog2(DEPTH + 1);

  logic commit, word_valid, held, written, wvalid, wready, rvalid;
  logic [WIDTH-1:0] wdata, rdata;
  logic [COUNT_W-1:0] count;

  assign commit = commit_i && !held;
  assign word_valid = commit && emit_i;

  famc_out_reg #(.WIDTH(WIDTH)) u_out_reg (
    .clk_i       (clk_i),
    .rst_ni      (rst_ni),
    .word_valid_i(word_valid),
    .word_i      (word_i),
    .valid_o     (wvalid),
    .ready_i     (wready),
    .data_o      (wdata),
    .held_o      (held),
    .written_o   (written)
  );

  famc_fifo #(.WIDTH(WIDTH), .DEPTH(DEPTH)) u_fifo (
    .clk_i   (clk_i),
    .rst_ni  (rst_ni),
    .depth_i (depth_i),
    .wvalid_i(wvalid),
    .wready_o(wready),
    .wdata_i (wdata),
    .rvalid_o(rvalid),
    .rready_i(rready_i),
    .rdata_o (rdata),
    .count_o (count)
  );

  // The run starts in reset; depth_i is held (famc_dec_top loads it in reset).
  `FORMAL_STARTS_IN_RESET
  always_ff @(posedge clk_i) if (!first_q) assume (depth_i == $past(depth_i));

  // The watchdog's idle cycle: neither process works (the consumer's read is its work).
  logic idle;
  assign idle = !(held ? written : commit) && !(rvalid && rready_i);

  always @(posedge clk_i) begin
    if (rst_ni) begin
      // an idle cycle moves no word into the FIFO (famc_fifo's a_idle_frozen then holds it still)
      a_idle_no_push: assert (!idle || !(wvalid && wready));
      // ... and leaves the output register as it was
      if ($past(rst_ni) && $past(idle)) a_reg_frozen: assert (held == $past(held) && (!held || wdata == $past(wdata)));
    end
  end
endmodule

`default_nettype wire
