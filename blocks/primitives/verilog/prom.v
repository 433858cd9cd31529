// PROM (blocks/primitives/prom.hpp): a read-only table of N words, read
// combinationally; an address past the last word reads zero (PAST_END = 0) or
// the last word (PAST_END = 1). The words come from FILE, one hex word a
// line as $readmemh reads it, which Yosys turns into the ROM's contents.
module prom #(
    parameter WA = 8,          // address width (unsigned, N ≤ 2^WA)
    parameter WD = 8,          // data width
    parameter N = 256,         // words
    parameter PAST_END = 0,    // 0: zero past the end, 1: the last word
    parameter FILE = "prom.hex" // the contents
) (
    input [WA-1:0] addr,  // address
    output [WD-1:0] data  // word at addr
);
  localparam IW = N > 1 ? $clog2(N) : 1; // index bits
  localparam [31:0] WORDS = N;
  localparam [31:0] LAST = N - 1;
  reg [WD-1:0] mem [0:N-1];
  initial $readmemh(FILE, mem);
  wire in_range = {32'd0, addr} < {{WA{1'b0}}, WORDS};
  // One read port: past the end it reads the last word, or is not used.
  wire [IW-1:0] idx = in_range ? addr[IW-1:0] : LAST[IW-1:0];
  assign data = in_range || PAST_END != 0 ? mem[idx] : {WD{1'b0}};
endmodule
