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

  reg [63:0] s, h, z, clocks, n;

  task next; // SplitMix64 into z
    begin
      s = s + 64'h9e3779b97f4a7c15;
      z = s;
      z = (z ^ (z >> 30)) * 64'hbf58476d1ce4e5b9;
      z = (z ^ (z >> 27)) * 64'h94d049bb133111eb;
      z = z ^ (z >> 31);
    end
  endtask
  task mix(input [63:0] v);
    h = (h ^ v) * 64'h100000001b3;
  endtask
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
    if (!$value$plusargs("clocks=%d", n)) n = 1000;
    s = 1;
    h = 64'hcbf29ce484222325;
    clocks = 0;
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
