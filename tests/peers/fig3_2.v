// Fig. 3.2 — cos γ = cos β · cos(ψ − tΔφ) along a span, one pixel a clock:
// the netlist of blocks/figures/ch3/fig3_2.cpp (default parameters: angles
// s3.26, cos β and cos γ s2.16, a 14-bit PROM address, 18-bit PROM words)
// with the same instance names. The frame buffer's write port (FBx, FBd) is
// the outputs fb_*: the testbench stores what is there at each rising edge.
`timescale 1ps/1ps
module fig3_2 (
    input clk,
    input start,           // begin a span (host)
    input [28:0] dphi,     // Δφ
    input [17:0] cos_beta, // cos β
    input [28:0] psi,      // ψ
    input [28:0] phi,      // φ = (m − 1)·Δφ
    input [9:0] m1,        // m − 1
    output fb_we,          // WG: write this clock
    output [9:0] fb_addr,  // CT
    output [17:0] fb_data, // MUL: cos γ
    output busy, output done);

  wire [8:0] ctl;
  wire rg1_en = ctl[0], rg2_en = ctl[1], ms_sel = ctl[2], psm_load = ctl[3], psm_en = ctl[4],
       ct_clr = ctl[5], ct_load = ctl[6], ct_up = ctl[7], we = ctl[8];

  wire [28:0] rg1_q, sm_sum, ms_y, psm_q;
  wire [17:0] rg2_q, prom_data;
  wire sm_sign, psm_sign, ct_tc;
  wire [9:0] ct_q;

  register #(.W(29)) RG1 (.clk(clk), .en(rg1_en), .clr(1'b0), .d(dphi), .q(rg1_q));
  register #(.W(18)) RG2 (.clk(clk), .en(rg2_en), .clr(1'b0), .d(cos_beta), .q(rg2_q));
  // Sm = φ + ~ψ, carry-in 0: φ − ψ − 1 LSB; its sign is ψ ≥ φ.
  adder #(.W(29)) Sm (.a(phi), .b(psi), .sub(1'b1), .cin(1'b0), .sum(sm_sum), .sign(sm_sign));
  assign ms_y = ms_sel ? sm_sum : psi; // MS
  // PSm subtracts for good: its sub input, the carry-in P, is wired to 1.
  accumulating_adder #(.W(29)) PSm (.clk(clk), .d(rg1_q), .ld(ms_y), .load(psm_load), .clr(1'b0),
                                    .en(psm_en), .sub(1'b1), .q(psm_q), .sign(psm_sign));
  // AW: the PROM address, the top bits of |angle| below PSm's sign (a
  // truncating wired shift).
  prom #(.AW(14), .DW(18), .PLUSARG("prom=%s")) PROM (.addr(psm_q[27:14]), .data(prom_data));
  multiplier #(.AW(18), .AS(1), .BW(18), .BS(1), .S(16), .RNE(1), .W(18), .OS(1))
      MUL (.a(rg2_q), .b(prom_data), .p(fb_data));
  assign fb_we = psm_sign ? 1'b0 : we; // WG: no write once PSm is negative
  counter #(.W(10)) CT (.clk(clk), .ld(m1), .load(ct_load), .clr(ct_clr), .en(fb_we), .up(ct_up),
                        .q(ct_q), .tc(ct_tc));
  wire cmp_eq = ct_q == m1; // Cmp
  assign fb_addr = ct_q;
  sequencer #(.AW(4), .NF(9), .SW(4), .TW(4), .NS(4), .PLUSARG("crom=%s"))
      SEQ (.clk(clk), .start(start), .status({cmp_eq, ct_tc, sm_sign, psm_sign}), .ctl(ctl), .busy(busy),
           .done(done));
endmodule
