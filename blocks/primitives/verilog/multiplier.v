// MUL / ⊗ (blocks/primitives/multiplier.hpp): the exact product of a and b,
// requantised from FA + FB fraction bits into p's format with QUANT and OVF;
// LATENCY 0 is combinational (clk unused), each further stage one register
// clocked by clk, the last of them p. a, b: WA + WB ≤ 120 as in hwsim (any
// width works here).
module multiplier #(
    parameter WA = 8, FA = 0, SA = 1, // a's width, fraction bits, signedness
    parameter WB = 8, FB = 0, SB = 1, // b's
    parameter WP = 8, FP = 0, SP = 1, // p's
    parameter QUANT = 2,              // 0 truncate, 1 round half up, 2 round half to even
    parameter OVF = 1,                // 0 wrap, 1 saturate
    parameter LATENCY = 0             // pipeline registers after the product
) (
    input clk,          // clock of the pipeline registers
    input [WA-1:0] a,   // multiplicand
    input [WB-1:0] b,   // multiplier
    output [WP-1:0] p   // product, requantised
);
  // Signed or unsigned, the product fits WA + WB + 1 bits signed.
  localparam PW = WA + WB + 1;
  wire signed [PW-1:0] ax = {{(PW - WA){SA != 0 && a[WA-1]}}, a};
  wire signed [PW-1:0] bx = {{(PW - WB){SB != 0 && b[WB-1]}}, b};
  wire signed [PW-1:0] full = ax * bx;
  wire [WP-1:0] pq;
  requantize #(.IW(PW), .SHIFT(FA + FB - FP), .W(WP), .S(SP), .QUANT(QUANT), .OVF(OVF)) fit (.x(full), .y(pq));
  generate
    if (LATENCY == 0) begin : g_comb
      assign p = pq;
      wire unused_clk = clk; // a combinational multiplier keeps hwsim's clk port
    end else begin : g_pipe
      // Stage k in st[k*WP +: WP]; the last stage is p.
      reg [LATENCY*WP-1:0] st;
      initial st = {(LATENCY * WP){1'b0}}; // hwsim's stages start at 0
      if (LATENCY == 1) begin : g_one
        always @(posedge clk) st <= pq;
      end else begin : g_shift
        always @(posedge clk) st <= {st[(LATENCY-1)*WP-1:0], pq};
      end
      assign p = st[LATENCY*WP-1 -: WP];
    end
  endgenerate
endmodule
