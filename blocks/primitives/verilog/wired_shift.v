// A wired shift (blocks/primitives/wired_shift.hpp): y = x · 2^K by wiring,
// in y's format; bits y does not keep are dropped, truncating toward −∞ and
// wrapping, as hwsim does. With y = x's bits and the binary point moved
// (WY = WX, FY = FX − K, SY = SX) it is wires alone.
module wired_shift #(
    parameter WX = 8, FX = 0, SX = 1, // x's width, fraction bits, signedness
    parameter K = 0,                  // the power of two
    parameter WY = 8, FY = 0, SY = 1  // y's
) (
    input [WX-1:0] x_in, // word in
    output [WY-1:0] y_out // x · 2^K
);
  wire signed [WX:0] xs = {SX != 0 && x_in[WX-1], x_in};
  requantize #(.IW(WX + 1), .SHIFT(FX - K - FY), .W(WY), .S(SY), .QUANT(0), .OVF(0)) fit (.x(xs), .y(y_out));
endmodule
