// QX–QZ (blocks/primitives/half_lsb_wire.hpp): x on a wider bus with a 1 tied
// half an output LSB (2^−(R+1)) below x's lowest bit: y = x · 2^(FY−FX) +
// 2^(FY−R−1). No logic: the bus holds x (WY − FY ≥ WX − FX) and the tie falls
// in the bits x does not have (FX ≤ R < FY), as hwsim requires.
module half_lsb_wire #(
    parameter WX = 8, FX = 0, SX = 1, // x's width, fraction bits, signedness
    parameter R = 0,                  // the fraction bits the sum is later truncated to
    parameter WY = 10, FY = 2         // y's width and fraction bits (its signedness
                                      // changes no bit)
) (
    input [WX-1:0] x_in, // Q (FX fraction bits)
    output [WY-1:0] y_out // Q + 2^−(R+1) on the wider bus
);
  localparam SH = FY - FX;   // zero bits below x
  localparam XW = WY - SH;   // x's part of y, sign- or zero-extended
  localparam [SH-1:0] TIE = 1; // the half, at bit FY − R − 1 of y
  wire [XW-1:0] xe;
  generate
    if (XW == WX) begin : g_x
      assign xe = x_in;
    end else begin : g_x_ext
      assign xe = {{(XW - WX){SX != 0 && x_in[WX-1]}}, x_in};
    end
  endgenerate
  assign y_out = {xe, TIE << (FY - R - 1)};
endmodule
