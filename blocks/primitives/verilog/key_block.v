// BK (blocks/primitives/key_block.hpp): passes d when open, else zero.
module key_block #(
    parameter W = 8 // word width
) (
    input [W-1:0] d,   // word to gate
    input open,        // 1: pass d, 0: output zero
    output [W-1:0] y_out   // d or 0
);
  assign y_out = open ? d : {W{1'b0}};
endmodule
