// A wired constant (blocks/primitives/constant.hpp): a tie to 0/1, a
// coefficient fixed by wiring.
module constant #(
    parameter W = 8,                   // word width
    parameter [W-1:0] VALUE = {W{1'b0}} // the word's bits
) (
    output [W-1:0] y_out // the constant word
);
  assign y_out = VALUE;
endmodule
