// famc_assert.svh: the assertion macros of the RTL, one text for the simulation and the proofs. It is
// the first source of every tool that reads the RTL with its assertions (rtl_sim/CMakeLists.txt's
// FAMC_RTL_SOURCES for Verilator and the lint, scripts/formal for yosys), so that the modules use the
// macros without an include path. Synthesis (scripts/synth) skips the modules' `ifndef SYNTHESIS`
// blocks and needs none of it.
//
// In a module with clk_i and rst_ni, PROP is a boolean of the cycle, checked at clk_i's rising edge
// and not while rst_ni is low. yosys 0.23 parses no `|->`, `disable iff` or clocking inside a
// property, so an implication is written `!(a) || (b)` and a rule over two cycles with $past, its
// antecedent including $past(rst_ni) (the cycle after the reset does not look back into it).
`ifndef FAMC_ASSERT_SVH
`define FAMC_ASSERT_SVH

`ifdef FORMAL
// yosys -formal (scripts/formal): an immediate assertion in a clocked block, proven by yosys' sat and ABC's PDR.
`define ASSERT(name, prop) always @(posedge clk_i) if (rst_ni) name: assert (prop);
// The proofs are two-valued: no X to look for.
`define ASSERT_KNOWN(name, sig)
`else
// Simulation and lint (Verilator): a concurrent assertion; a failure is an $error, counted by the
// testbench (the test that ran the stream names it).
`define ASSERT(name, prop) \
  name: assert property (@(posedge clk_i) disable iff (!rst_ni) (prop)) else $error("%m: %s failed", `"name`");
// A signal that others act on is never X or Z out of reset (for four-state simulators; Verilator's
// values are two-state, so there it always holds).
`define ASSERT_KNOWN(name, sig) `ASSERT(name, !$isunknown(sig))
`endif

// A proof harness's first cycle is in reset (rtl_sim/formal/ only; first_q is high in that cycle
// only, for the harness's own assumptions about the cycles after it). Defined for every tool, so that
// a lint of the whole folder reads the harnesses too.
`define FORMAL_STARTS_IN_RESET \
  logic first_q = 1'b1; \
  always_ff @(posedge clk_i) first_q <= 1'b0; \
  always_comb if (first_q) assume (!rst_ni);

`endif
