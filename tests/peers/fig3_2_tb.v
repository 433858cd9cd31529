// Icarus testbench for fig3_2.v: the stimulus and hash of
// host/bench/workload.hpp, spelled in Verilog. Run:
//   vvp fig3_2_icarus.vvp +clocks=N +prom=fig3_2_prom.hex +crom=fig3_2_crom.hex
// and it prints the line `hwsim bench` parses (without a time: the bench
// times the process).
`timescale 1ps/1ps
module tb;
  reg clk = 0, start = 0;
  reg [28:0] dphi = 0, psi = 0, phi = 0;
  reg [17:0] cos_beta = 0;
  reg [9:0] m1 = 0;
  wire fb_we, busy, done;
  wire [9:0] fb_addr;
  wire [17:0] fb_data;
  fig3_2 dut (.clk(clk), .start(start), .dphi(dphi), .cos_beta(cos_beta), .psi(psi), .phi(phi), .m1(m1),
              .fb_we(fb_we), .fb_addr(fb_addr), .fb_data(fb_data), .busy(busy), .done(done));

`include "workload.vh"
  reg [63:0] r, r2, m, dp, k, pixels;

  task load_span;
    begin
      next; r = z;
      next; r2 = z;
      m = 2 + (r & 64'hff);
      dp = ((r >> 8) & 64'h3ffffff) / (m - 1);
      dphi = dp[28:0];
      phi = dp * (m - 1);
      psi = ((r >> 34) & 64'h7ffffff) - 64'h2000000;
      cos_beta = (r2 & 64'h1ffff) - 64'h10000;
      m1 = m - 1;
      start = 1;
      k = 0;
    end
  endtask

  initial begin
    begin_run;
    pixels = 0;
    load_span;
    #5000;
    while (clocks < n) begin
      // The frame buffer's write port samples before the edge.
      if (fb_we) begin
        mix(fb_addr);
        mix(fb_data);
        pixels = pixels + 1;
      end
      clk = 1;
      #5000;
      clocks = clocks + 1;
      k = k + 1;
      if (k == 1) start = 0;
      if (done && !busy) begin
        mix(k);
        load_span;
      end
      clk = 0;
      #5000;
    end
    $display("clocks=%0d pixels=%0d hash=%h", clocks, pixels, h);
    $finish;
  end
endmodule
