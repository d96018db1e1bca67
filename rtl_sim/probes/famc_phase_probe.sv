// famc_phase_probe: the phase of the stream (docs/cycles.md, "Phases") a process works on in this
// cycle, from the kinds of the link words it takes (instantiated by the process probes; not part of
// the design). The phases are numbered as `famc cycles` lists them: 0 the header, 1 the I mesh, 2 the
// skinning section, 3 + s segment s, then the end. A word belongs to the phase of its section; a
// process's cycles after a word and before the next one are the phase of the word it last took.
`default_nettype none

module famc_phase_probe (
  input  wire logic                           clk_i,
  input  wire logic                           rst_ni,
  input  wire logic                           take_i,  // the process takes an input word this cycle
  input  wire logic [famc_pkg::TK_KIND_W-1:0] kind_i,  // its kind
  output logic      [15:0]                    phase_o
);
  logic [15:0] phase_q, phase_d, segments_q, segments_d;

  always_comb begin
    phase_d = phase_q;
    segments_d = segments_q;
    if (take_i) begin
      unique case (kind_i)
        famc_spec_pkg::TK_STREAM_HDR: phase_d = 16'd0;
        famc_spec_pkg::TK_ORDER, famc_spec_pkg::TK_PERM, famc_spec_pkg::TK_X0, famc_spec_pkg::TK_TRI: phase_d = 16'd1;
        famc_spec_pkg::TK_SKIN_K, famc_spec_pkg::TK_CENTRE, famc_spec_pkg::TK_NB_COUNT, famc_spec_pkg::TK_NB,
        famc_spec_pkg::TK_WEIGHT, famc_spec_pkg::TK_VTX_SKIN: phase_d = 16'd2;
        famc_spec_pkg::TK_SEG_HDR: begin  // a segment begins
          phase_d = 16'd3 + segments_q;
          segments_d = segments_q + 16'd1;
        end
        famc_spec_pkg::TK_END: phase_d = 16'd3 + segments_q;
        default: ;  // a segment's rows, levels and samples: its phase
      endcase
      if (kind_i == famc_spec_pkg::TK_STREAM_HDR) segments_d = 16'd0;  // the next stream
    end
  end
  assign phase_o = phase_d;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      phase_q <= '0;
      segments_q <= '0;
    end else begin
      phase_q <= phase_d;
      segments_q <= segments_d;
    end
  end
endmodule

`default_nettype wire
