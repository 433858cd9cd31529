// The microprogram sequencer (microcode/sequencer.cpp): the micro-program
// counter uPC, the control PROM CROM holding the assembled program, and the
// decode. Control word, LSB first: the fields (FW bits) | select (SB bits) |
// target (AW bits, uPC's width) | done. Select 0: next, 1: always, 2 + 2i: if status i,
// 3 + 2i: if not status i. The CROM is addressed by uPC while running and by
// 0 when starting, so start begins the program in the same clock; an idle
// sequencer drives every control low; done rises after the done instruction
// and holds until the next start.
module sequencer #(
    parameter N = 4,             // instructions (the CROM's words)
    parameter FW = 4,            // control field bits, all fields together
    parameter NS = 1,            // status inputs (0 or more)
    parameter CROM_FILE = "crom.hex" // the assembled program, one hex word a line
) (
    input clk,                                // clock
    input start,                              // begin the program at address 0
    input [(NS > 0 ? NS : 1)-1:0] status,     // status inputs, input i at bit i (tie 0 when NS = 0)
    output [(N > 1 ? $clog2(N) : 1)-1:0] addr, // address presented to the CROM
    output reg [(N > 1 ? $clog2(N) : 1)-1:0] uPC, // micro-program counter
    output reg busy,                          // running
    output reg done,                          // the last run has finished
    output [FW-1:0] ctrl                      // the control fields, field 0 in the low bits
);
  localparam AW = N > 1 ? $clog2(N) : 1;                  // uPC width (and the target's)
  localparam SB = $clog2(2 + 2 * NS) > 1 ? $clog2(2 + 2 * NS) : 1; // select bits
  localparam WW = FW + SB + AW + 1;                        // control word bits
  initial begin // hwsim's registers start at 0
    uPC = {AW{1'b0}};
    busy = 1'b0;
    done = 1'b0;
  end
  wire [WW-1:0] word;
  assign addr = busy ? uPC : {AW{1'b0}};
  prom #(.WA(AW), .WD(WW), .N(N), .PAST_END(0), .FILE(CROM_FILE)) CROM (.addr(addr), .data(word));

  wire active = busy | start;
  assign ctrl = active ? word[FW-1:0] : {FW{1'b0}};
  wire [SB-1:0] sel = word[FW +: SB];
  wire [AW-1:0] target = word[FW+SB +: AW];
  wire taken;
  generate
    if (NS == 0) begin : g_no_status
      assign taken = sel == 1'b1;
      wire unused_status = status; // the port is there, tied 0, when there is no status
    end else begin : g_status
      // Status (sel − 2) / 2, inverted for an odd select.
      reg st;
      integer i;
      always @* begin
        st = 1'b0;
        for (i = 0; i < NS; i = i + 1)
          if (sel[SB-1:1] == i[SB-2:0] + 1'b1) st = status[i];
      end
      assign taken = sel == {{(SB - 1){1'b0}}, 1'b1} || (sel[SB-1:1] != 0 && (sel[0] ? !st : st));
    end
  endgenerate
  always @(posedge clk)
    if (active) begin
      if (word[WW-1]) begin
        busy <= 1'b0;
        done <= 1'b1;
        uPC <= {AW{1'b0}};
      end else begin
        uPC <= taken ? target : addr + 1'b1;
        busy <= 1'b1;
        done <= 1'b0;
      end
    end
endmodule
