// CT (blocks/primitives/counter.hpp): a W-bit counter with synchronous clear,
// parallel load, enable and up/down (wrapping). tc is the terminal count
// (Kin): all ones counting up, zero counting down; combinational from q, up.
module counter #(
    parameter W = 8 // count width (unsigned)
) (
    input clk,            // clock
    input [W-1:0] ld,     // parallel-load value
    input load,           // q <- ld (wins over en)
    input clr,            // q <- 0 (wins over load)
    input en,             // count on the edge
    input up,             // 1: count up, 0: count down
    output reg [W-1:0] q, // count
    output tc             // terminal count
);
  initial q = {W{1'b0}}; // hwsim's registers start at 0
  always @(posedge clk)
    if (clr) q <= {W{1'b0}};
    else if (load) q <= ld;
    else if (en) q <= up ? q + 1'b1 : q - 1'b1;
  assign tc = up ? &q : ~|q;
endmodule
