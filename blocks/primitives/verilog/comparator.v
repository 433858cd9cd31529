// Cmp / CMP (blocks/primitives/comparator.hpp): compares two words of one
// format, in two's-complement order when signed.
module comparator #(
    parameter W = 8, // word width
    parameter S = 1  // 1: signed operands, 0: unsigned
) (
    input [W-1:0] a, // left operand
    input [W-1:0] b, // right operand
    output lt,       // a < b
    output eq,       // a = b
    output gt        // a > b
);
  // One bit more, so signed and unsigned words compare as signed values.
  wire signed [W:0] ax = {S != 0 && a[W-1], a};
  wire signed [W:0] bx = {S != 0 && b[W-1], b};
  assign lt = ax < bx;
  assign eq = ax == bx;
  assign gt = ax > bx;
endmodule
