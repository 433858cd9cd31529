// Mx / MS (blocks/primitives/multiplexer.hpp): an N-channel multiplexer; a
// select value with no channel outputs zero. Channel i is in[i*W +: W]
// (hwsim's in<i>), so a netlist connects .in({in2, in1, in0}).
module multiplexer #(
    parameter W = 8, // word width
    parameter N = 2  // channels (2 or more)
) (
    input [N*W-1:0] in,        // the channels, channel 0 in the low bits
    input [$clog2(N)-1:0] sel, // channel number (hwsim's select_width: N ≥ 2 makes it 1 bit or more)
    output reg [W-1:0] y_out       // the selected channel
);
  localparam SW = $clog2(N);
  integer i;
  always @* begin
    y_out = {W{1'b0}};
    for (i = 0; i < N; i = i + 1)
      if (sel == i[SW-1:0]) y_out = in[i*W +: W];
  end
endmodule
