// Sm with more than two operands (blocks/primitives/multi_operand_adder.hpp):
// the exact sum of N operands of one format on the sum's binary point,
// wrapped or saturated into the sum's format. Operand i is in[i*WI +: WI]
// (hwsim's in<i>).
module multi_operand_adder #(
    parameter WI = 8, SI = 1, // each operand's width and signedness (WI ≤ W)
    parameter N = 3,          // operands (2 or more)
    parameter W = 8, S = 1,   // the sum's width and signedness
    parameter OVF = 0         // 0 wrap, 1 saturate
) (
    input [N*WI-1:0] in, // the operands, operand 0 in the low bits
    output [W-1:0] sum   // Σ in_i
);
  // |Σ| < N · 2^WI: the exact sum in WI + ⌈log2 N⌉ + 1 bits.
  localparam EW = WI + $clog2(N) + 1;
  reg signed [EW-1:0] exact;
  integer i;
  always @* begin
    exact = {EW{1'b0}};
    for (i = 0; i < N; i = i + 1)
      exact = exact + {{(EW - WI){SI != 0 && in[i*WI+WI-1]}}, in[i*WI +: WI]};
  end
  requantize #(.IW(EW), .SHIFT(0), .W(W), .S(S), .QUANT(0), .OVF(OVF)) fit (.x(exact), .y(sum));
endmodule
