// Sm (blocks/primitives/adder.hpp): a W-bit adder / subtractor, the
// hardware's subtraction: b inverted when sub = 1 plus the carry-in (cin = 1
// with sub = 1 makes a − b). a and b share the sum's binary point and are
// sign- or zero-extended to its width; the sum wraps or saturates. co is the
// carry out of the top bit of the W-bit addition, sign the sum's top bit.
module adder #(
    parameter WA = 8, SA = 1, // a's width and signedness
    parameter WB = 8, SB = 1, // b's
    parameter W = 8, S = 1,   // the sum's (W ≥ WA, WB)
    parameter OVF = 0         // 0 wrap, 1 saturate
) (
    input [WA-1:0] a, // augend
    input [WB-1:0] b, // addend (inverted when sub = 1)
    input cin,        // carry in
    input sub,        // subtract mode: invert b
    output [W-1:0] sum, // a ± b, wrapped or saturated
    output co,        // carry out of the top bit
    output sign       // top bit of sum
);
  // The extended operands, two bits wider than the sum: their exact sum fits.
  wire signed [W+1:0] ax = {{(W + 2 - WA){SA != 0 && a[WA-1]}}, a};
  wire signed [W+1:0] bx = {{(W + 2 - WB){SB != 0 && b[WB-1]}}, b};
  wire signed [W+1:0] bi = sub ? ~bx : bx;
  wire signed [W+1:0] exact = ax + bi + {{(W + 1){1'b0}}, cin};
  wire [W:0] full = {1'b0, ax[W-1:0]} + {1'b0, bi[W-1:0]} + {{W{1'b0}}, cin};
  requantize #(.IW(W + 2), .SHIFT(0), .W(W), .S(S), .QUANT(0), .OVF(OVF)) fit (.x(exact), .y(sum));
  assign co = full[W];
  assign sign = sum[W-1];
endmodule
