// Icarus testbench for fig3_6.v: the stimulus and hash of
// host/bench/workload.hpp in Verilog. Run:
//   vvp fig3_6_icarus.vvp +clocks=N +prom=fig3_6_prom.hex +crom=fig3_6_crom.hex
`timescale 1ps/1ps
module tb;
  reg clk = 0, start = 1; // held high: a pixel every clock
  reg [17:0] cos_gamma = 0;
  reg [7:0] n_exp = 0;
  reg [16:0] ks_r = 0, ks_g = 0, ks_b = 0;
  wire [16:0] w, spec_r, spec_g, spec_b;
  wire busy, done;
  fig3_6 dut (.clk(clk), .start(start), .cos_gamma(cos_gamma), .n(n_exp), .ks_r(ks_r), .ks_g(ks_g), .ks_b(ks_b),
              .w(w), .spec_r(spec_r), .spec_g(spec_g), .spec_b(spec_b), .busy(busy), .done(done));

`include "workload.vh"

  task load_pixel;
    begin
      next;
      cos_gamma = 64'h10000 - (z & 64'h3fff);
      n_exp = (z >> 14) & 64'hff;
      ks_r = (z >> 22) & 64'hffff;
      ks_g = (z >> 38) & 64'hffff;
      ks_b = (z >> 48) & 64'hffff;
    end
  endtask

  initial begin
    begin_run;
    load_pixel;
    #5000;
    while (clocks < n) begin
      clk = 1;
      #5000;
      mix(w);
      mix(spec_r);
      mix(spec_g);
      mix(spec_b);
      clocks = clocks + 1;
      load_pixel;
      clk = 0;
      #5000;
    end
    $display("clocks=%0d pixels=%0d hash=%h", clocks, clocks, h);
    $finish;
  end
endmodule
