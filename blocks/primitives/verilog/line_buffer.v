// CGB / ACC of Fig. 4.10 (blocks/primitives/line_buffer.hpp): 2^AB words of W
// bits, one write port written on the rising edge when we, one asynchronous
// read port; a read of the address being written sees the new word once the
// edge has passed (write-through). Every word starts at 0.
module line_buffer #(
    parameter W = 8, // word width
    parameter AB = 4 // address bits
) (
    input clk,             // clock
    input [AB-1:0] waddr,  // write address
    input [W-1:0] wdata,   // word to write
    input we,              // write on this edge
    input [AB-1:0] raddr,  // read address
    output [W-1:0] rdata   // word at raddr
);
  reg [W-1:0] mem [0:(1 << AB) - 1];
  integer i;
  initial // hwsim's buffer starts cleared (Yosys: the RAM's initial contents)
    for (i = 0; i < (1 << AB); i = i + 1) mem[i] = {W{1'b0}};
  always @(posedge clk)
    if (we) mem[waddr] <= wdata;
  assign rdata = mem[raddr];
endmodule
