// Fig. 3.6 — the cosine-quadratic specular distribution
// W = ((n/2)(cos γ − 1) + 1)², zero where cos γ < 1 − 2/n, and W·ks for R, G,
// B: the netlist of blocks/figures/ch3/fig3_6.cpp (default parameters:
// frac_bits 16, n_bits 8, clamp=prom) with the same instance names.
// RG1–RG5 load on the start clock; the datapath behind them is combinational.
`timescale 1ps/1ps
module fig3_6 (
    input clk,
    input start,            // load RG1–RG5 (host; held high to stream)
    input [17:0] cos_gamma, // cos γ, s2.16
    input [7:0] n,          // the exponent
    input [16:0] ks_r, input [16:0] ks_g, input [16:0] ks_b, // ks·I_light, u1.16
    output [16:0] w,        // W (BK)
    output [16:0] spec_r, output [16:0] spec_g, output [16:0] spec_b, // MUL3–MUL5
    output busy, output done);

  wire rg_en;
  wire [17:0] rg1_q, sm1_sum, mul1_p, sm2_sum, prom_data;
  wire [7:0] rg2_q;
  wire [16:0] rg3_q, rg4_q, rg5_q, mul2_p;
  wire sm1_sign, sm2_sign;
  localparam [17:0] K1 = 18'h10000; // the wired 1.0

  register #(.W(18)) RG1 (.clk(clk), .en(rg_en), .clr(1'b0), .d(cos_gamma), .q(rg1_q));
  register #(.W(8)) RG2 (.clk(clk), .en(rg_en), .clr(1'b0), .d(n), .q(rg2_q));
  register #(.W(17)) RG3 (.clk(clk), .en(rg_en), .clr(1'b0), .d(ks_r), .q(rg3_q));
  register #(.W(17)) RG4 (.clk(clk), .en(rg_en), .clr(1'b0), .d(ks_g), .q(rg4_q));
  register #(.W(17)) RG5 (.clk(clk), .en(rg_en), .clr(1'b0), .d(ks_b), .q(rg5_q));
  // Sm1 = RG1 − 1 (inverted addend, carry-in 1), saturating.
  adder #(.W(18), .SAT(1)) Sm1 (.a(rg1_q), .b(K1), .sub(1'b1), .cin(1'b1), .sum(sm1_sum), .sign(sm1_sign));
  // N2: n/2 by wiring (u7.1, the same bits). MUL1 truncates, saturates.
  multiplier #(.AW(18), .AS(1), .BW(8), .BS(0), .S(1), .RNE(0), .W(18), .OS(1))
      MUL1 (.a(sm1_sum), .b(rg2_q), .p(mul1_p));
  adder #(.W(18), .SAT(1)) Sm2 (.a(mul1_p), .b(K1), .sub(1'b0), .cin(1'b0), .sum(sm2_sum), .sign(sm2_sign));
  multiplier #(.AW(18), .AS(1), .BW(18), .BS(1), .S(16), .RNE(1), .W(17), .OS(0))
      MUL2 (.a(sm2_sum), .b(sm2_sum), .p(mul2_p));
  // The clamp: PROM of boundary words by n, CMP cos γ > word, BK.
  prom #(.AW(8), .DW(18), .PLUSARG("prom=%s")) PROM (.addr(rg2_q), .data(prom_data));
  wire cmp_gt = $signed(rg1_q) > $signed(prom_data);
  assign w = cmp_gt ? mul2_p : 17'd0;
  multiplier #(.AW(17), .AS(0), .BW(17), .BS(0), .S(16), .RNE(1), .W(17), .OS(0)) MUL3 (.a(w), .b(rg3_q), .p(spec_r));
  multiplier #(.AW(17), .AS(0), .BW(17), .BS(0), .S(16), .RNE(1), .W(17), .OS(0)) MUL4 (.a(w), .b(rg4_q), .p(spec_g));
  multiplier #(.AW(17), .AS(0), .BW(17), .BS(0), .S(16), .RNE(1), .W(17), .OS(0)) MUL5 (.a(w), .b(rg5_q), .p(spec_b));
  sequencer #(.AW(1), .NF(1), .SW(1), .TW(1), .NS(1), .PLUSARG("crom=%s"))
      SEQ (.clk(clk), .start(start), .status(1'b0), .ctl(rg_en), .busy(busy), .done(done));
endmodule
