// The primitives of blocks/*.hpp in synthesisable Verilog-2005, bit for bit:
// the same widths, the same rounding and overflow, registers that sample on
// the rising edge and start at zero. Verilator and Icarus both compile it.
// ROM images come from gen_roms (the schematics' own words), named on the
// command line: +<plusarg>=FILE. The modules are generic in their widths,
// and mix widths on purpose (a carry-in added to a word, a select compared
// with small integers), as Verilog defines: Verilator's WIDTH lint is off.
// The wires inside a block that hwsim has no signal for (a multiplier's full
// product, a saturating adder's exact sum) are not traced: a traced run then
// dumps the same nets as hwsim's VCD, the blocks' ports.
`timescale 1ps/1ps
/* verilator lint_off WIDTH */

// RG: load enable, synchronous clear (wins).
module register #(parameter W = 8) (
    input clk, input en, input clr, input [W-1:0] d, output reg [W-1:0] q);
  initial q = 0;
  always @(posedge clk)
    if (clr) q <= 0;
    else if (en) q <= d;
endmodule

// Sm: a + (b ^ sub) + cin on W bits; wrap, or saturate to the signed range.
module adder #(parameter W = 8, SAT = 0) (
    input [W-1:0] a, input [W-1:0] b, input sub, input cin,
    output [W-1:0] sum, output sign);
  /* verilator tracing_off */
  wire [W:0] full = {1'b0, a} + {1'b0, sub ? ~b : b} + {{W{1'b0}}, cin};
  // Saturation: the exact sum of the sign-extended operands, clamped.
  wire signed [W+1:0] ax = {{2{a[W-1]}}, a};
  wire signed [W+1:0] bx = {{2{b[W-1]}}, b};
  wire signed [W+1:0] ex = ax + (sub ? -bx - 1 : bx) + cin;
  wire signed [W+1:0] hi = (1 <<< (W - 1)) - 1;
  wire signed [W+1:0] lo = -(1 <<< (W - 1));
  wire [W-1:0] sat = ex > hi ? hi[W-1:0] : ex < lo ? lo[W-1:0] : ex[W-1:0];
  /* verilator tracing_on */
  assign sum = SAT ? sat : full[W-1:0];
  assign sign = sum[W-1];
endmodule

// PSm: accumulating adder (wrap). sub: q − d as q + ~d + 1. load wins over en.
module accumulating_adder #(parameter W = 8) (
    input clk, input [W-1:0] d, input [W-1:0] ld, input load, input clr, input en, input sub,
    output reg [W-1:0] q, output sign);
  initial q = 0;
  always @(posedge clk)
    if (clr) q <= 0;
    else if (load) q <= ld;
    else if (en) q <= q + (sub ? ~d : d) + {{(W-1){1'b0}}, sub};
  assign sign = q[W-1]; // hwsim's separate sign register always holds q's top bit
endmodule

// CT: counter with clear, load, enable, up/down; tc is Kin.
module counter #(parameter W = 10) (
    input clk, input [W-1:0] ld, input load, input clr, input en, input up,
    output reg [W-1:0] q, output tc);
  initial q = 0;
  always @(posedge clk)
    if (clr) q <= 0;
    else if (load) q <= ld;
    else if (en) q <= up ? q + 1'b1 : q - 1'b1;
  assign tc = up ? &q : ~|q;
endmodule

// PROM: 2^AW words from an image file (gen_roms applied the past-end rule).
module prom #(parameter AW = 8, DW = 8, PLUSARG = "prom=%s") (
    input [AW-1:0] addr, output [DW-1:0] data);
  reg [DW-1:0] mem [0:(1 << AW) - 1];
  reg [8*1024-1:0] file;
  initial begin
    if (!$value$plusargs(PLUSARG, file)) begin
      $display("peer: no +%s given", PLUSARG);
      $finish;
    end
    $readmemh(file, mem);
  end
  assign data = mem[addr];
endmodule

// MUL: the full product of two words, S fraction bits dropped (RNE = 1:
// round to nearest, ties to even; 0: truncate toward −∞), saturated into W
// bits (OS = 1: signed range, 0: unsigned).
module multiplier #(parameter AW = 18, AS = 1, BW = 18, BS = 1, S = 16, RNE = 1, W = 18, OS = 1) (
    input [AW-1:0] a, input [BW-1:0] b, output [W-1:0] p);
  localparam PW = AW + BW + 2;
  /* verilator tracing_off */
  wire signed [AW:0] ax = {AS ? a[AW-1] : 1'b0, a};
  wire signed [BW:0] bx = {BS ? b[BW-1] : 1'b0, b};
  wire signed [PW-1:0] full = ax * bx;
  wire signed [PW-1:0] fl = full >>> S;
  wire [S-1:0] rem = full[S-1:0];
  wire [S-1:0] half = {1'b1, {(S-1){1'b0}}};
  wire up = RNE && (rem > half || (rem == half && fl[0]));
  wire signed [PW-1:0] q = fl + $signed({{(PW-1){1'b0}}, up});
  wire signed [PW-1:0] hi = OS ? (1 <<< (W - 1)) - 1 : (1 <<< W) - 1;
  wire signed [PW-1:0] lo = OS ? -(1 <<< (W - 1)) : 0;
  /* verilator tracing_on */
  assign p = q > hi ? hi[W-1:0] : q < lo ? lo[W-1:0] : q[W-1:0];
endmodule

// SEQ: uPC + CROM + decode, as microcode/sequencer.cpp. Control word, LSB
// first: NF one-bit fields | SW select | TW target | done. Select 0 next,
// 1 always, 2 + 2i if status i, 3 + 2i if not status i.
module sequencer #(parameter AW = 4, NF = 10, SW = 4, TW = 4, NS = 4, PLUSARG = "crom=%s") (
    input clk, input start, input [NS-1:0] status,
    output [NF-1:0] ctl, output reg busy, output reg done);
  localparam WW = NF + SW + TW + 1;
  reg [AW-1:0] upc;
  initial begin upc = 0; busy = 0; done = 0; end
  wire [AW-1:0] addr = busy ? upc : {AW{1'b0}};
  wire [WW-1:0] word;
  prom #(.AW(AW), .DW(WW), .PLUSARG(PLUSARG)) crom (.addr(addr), .data(word));
  /* verilator tracing_off */
  wire active = busy | start;
  assign ctl = active ? word[NF-1:0] : {NF{1'b0}};
  wire [SW-1:0] sel = word[NF +: SW];
  wire [SW-1:0] si = (sel - 2) >> 1;
  wire st = si < NS ? status[si] : 1'b0;
  wire taken = sel == 1 || (sel >= 2 && (sel[0] ? !st : st));
  /* verilator tracing_on */
  always @(posedge clk)
    if (active) begin
      if (word[WW-1]) begin
        busy <= 0; done <= 1; upc <= 0;
      end else begin
        upc <= taken ? word[NF+SW +: TW] : addr + 1'b1;
        busy <= 1; done <= 0;
      end
    end
endmodule
