// PSm (blocks/primitives/accumulating_adder.hpp): an adder with its register
// in the feedback path. On the rising edge: clr (q <- 0, co <- 0) wins over
// load (q <- ld extended, co <- 0), which wins over en (q <- q ± d, wrapped or
// saturated, co <- carry of the W-bit addition q + (d or ~d) + sub); with none
// of them q and co keep their words. Subtract inverts the extended addend and
// holds the carry-in at 1 (two's complement). d and ld share q's binary point.
module accumulating_adder #(
    parameter W = 8, S = 1,   // the accumulator's width and signedness
    parameter WD = 8, SD = 1, // the addend's (WD ≤ W)
    parameter WL = 8, SL = 1, // the load value's (WL ≤ W)
    parameter OVF = 0         // 0 wrap, 1 saturate
) (
    input clk,            // clock
    input [WD-1:0] d,     // addend
    input [WL-1:0] ld,    // parallel-load value
    input load,           // q <- ld on the edge (wins over en)
    input clr,            // q <- 0 on the edge (wins over load)
    input en,             // q <- q ± d on the edge
    input sub,            // subtract mode
    output reg [W-1:0] q, // accumulator
    output sign,          // top bit of q
    output reg co         // carry out of the last accumulation
);
  initial begin // hwsim's registers start at 0
    q = {W{1'b0}};
    co = 1'b0;
  end
  wire signed [W+1:0] qx = {{2{S != 0 && q[W-1]}}, q};
  wire signed [W+1:0] dx = {{(W + 2 - WD){SD != 0 && d[WD-1]}}, d};
  wire [W-1:0] lx; // ld extended to q's width
  generate
    if (WL == W) begin : g_ld
      assign lx = ld;
    end else begin : g_ld_ext
      assign lx = {{(W - WL){SL != 0 && ld[WL-1]}}, ld};
    end
  endgenerate
  wire [W-1:0] di = sub ? ~dx[W-1:0] : dx[W-1:0];
  wire [W:0] full = {1'b0, q} + {1'b0, di} + {{W{1'b0}}, sub};
  wire signed [W+1:0] exact = sub ? qx - dx : qx + dx;
  wire [W-1:0] next;
  requantize #(.IW(W + 2), .SHIFT(0), .W(W), .S(S), .QUANT(0), .OVF(OVF)) fit (.x(exact), .y(next));
  always @(posedge clk)
    if (clr) begin
      q <= {W{1'b0}};
      co <= 1'b0;
    end else if (load) begin
      q <= lx;
      co <= 1'b0;
    end else if (en) begin
      q <= next;
      co <= full[W];
    end
  // hwsim's sign is a register written with q's top bit: always equal to it.
  assign sign = q[W-1];
endmodule
