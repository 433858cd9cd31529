// The narrowing rule of hwsim/fixed/format.hpp's requantize(), the one every
// block that narrows a value applies: x · 2^−SHIFT (an exact signed value)
// into a W-bit word, SHIFT fraction bits dropped with QUANT (or −SHIFT zero
// bits appended), then wrapped or saturated into the signed or unsigned
// range. Exact for any widths: the working width holds every bit.
module requantize #(
    parameter IW = 8,    // width of x, a two's-complement value
    parameter SHIFT = 0, // fraction bits dropped (from_frac − to_frac); < 0 appends zeros
    parameter W = 8,     // result width
    parameter S = 1,     // 1: the result is signed, 0: unsigned
    parameter QUANT = 0, // 0 truncate (toward −∞), 1 round half up, 2 round half to even
    parameter OVF = 0    // 0 wrap, 1 saturate
) (
    input signed [IW-1:0] x, // the exact value, SHIFT fraction bits more than y has
    output [W-1:0] y         // x requantised
);
  localparam R = SHIFT > 0 ? SHIFT : 0;  // bits dropped
  localparam L = SHIFT < 0 ? -SHIFT : 0; // zero bits appended
  // Room for x shifted left, for the bit above the ones dropped (rounding to
  // even reads it), and for the result's range as a signed word (an unsigned
  // W-bit maximum needs W + 1 bits). Rounding up cannot carry out: dropping
  // bits has made the value smaller than x.
  localparam EW0 = IW + L > R + 1 ? IW + L : R + 1;
  localparam EW = (EW0 > W ? EW0 : W) + 1;
  localparam [EW-1:0] ONE = 1;
  localparam signed [EW-1:0] HI = S != 0 ? (ONE << (W - 1)) - ONE : (ONE << W) - ONE;
  localparam signed [EW-1:0] LO = S != 0 ? -(ONE << (W - 1)) : {EW{1'b0}};

  wire signed [EW-1:0] xe = {{(EW - IW){x[IW-1]}}, x};
  wire signed [EW-1:0] fl = xe >>> R; // floor(x / 2^R)
  // Round up: half up when the first dropped bit is 1; to even when it is 1
  // and the rest of the dropped bits or the kept LSB is 1.
  wire up;
  generate
    if (R == 0 || QUANT == 0) begin : g_trunc
      assign up = 1'b0;
    end else if (R == 1) begin : g_round1
      assign up = QUANT == 1 ? xe[0] : xe[0] & xe[1];
    end else begin : g_round
      assign up = QUANT == 1 ? xe[R-1] : xe[R-1] & ((|xe[R-2:0]) | xe[R]);
    end
  endgenerate
  wire signed [EW-1:0] r = L > 0 ? xe <<< L : fl + {{(EW - 1){1'b0}}, up};
  assign y = OVF != 0 && r > HI ? HI[W-1:0] : OVF != 0 && r < LO ? LO[W-1:0] : r[W-1:0];
endmodule
