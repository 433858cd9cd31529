// Cmp of Fig. 3.3 (blocks/primitives/interval_comparator.hpp): x's magnitude
// against N ascending boundaries fixed by wiring, priority-encoded:
// code = {neg, #{boundaries ≤ |x|}}, so the code can address a coefficient
// PROM. Boundary i is BOUNDS[i*(W+1) +: W+1], unsigned (|x| < 2^W, so a
// boundary above 2^W is written as 2^W and one below 0 as 0: the same count).
module interval_comparator #(
    parameter W = 8, S = 1,                     // x's width and signedness
    parameter N = 1,                            // boundaries (1 or more)
    parameter [N*(W+1)-1:0] BOUNDS = {N*(W+1){1'b0}} // the boundaries, boundary 0 in the low bits
) (
    input [W-1:0] x_in,                                 // the word to classify
    output [($clog2(N + 1) > 1 ? $clog2(N + 1) : 1):0] code, // {neg, interval number}
    output neg                                          // x < 0
);
  localparam IB = $clog2(N + 1) > 1 ? $clog2(N + 1) : 1; // hwsim's index_bits
  assign neg = S != 0 && x_in[W-1];
  wire [W:0] xe = {neg, x_in};
  wire [W:0] mag = neg ? -xe : xe;
  reg [IB-1:0] idx;
  integer i;
  always @* begin
    idx = {IB{1'b0}};
    for (i = 0; i < N; i = i + 1)
      idx = idx + {{(IB - 1){1'b0}}, mag >= BOUNDS[i*(W+1) +: W+1]};
  end
  assign code = {neg, idx};
endmodule
