// RG / Rg (blocks/primitives/register.hpp): a parallel register with load
// enable and synchronous clear (clear wins); samples d on the rising edge.
module register #(
    parameter W = 8 // word width (any format: the register keeps the bits)
) (
    input clk,            // clock
    input [W-1:0] d,      // data in
    input en,             // load d on the edge
    input clr,            // synchronous clear, wins over en
    output reg [W-1:0] q  // stored word
);
  initial q = {W{1'b0}}; // hwsim's registers start at 0 (Yosys: the FPGA's init value)
  always @(posedge clk)
    if (clr) q <= {W{1'b0}};
    else if (en) q <= d;
endmodule
