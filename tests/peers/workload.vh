// host/bench/workload.hpp's generator and hash in Verilog, for the Icarus
// testbenches (`include inside their module): SplitMix64 from the seed 1
// every engine uses, FNV-1a over 64-bit words, and the run's clock count
// from +clocks=N (1000 if not given).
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
  task begin_run;
    begin
      if (!$value$plusargs("clocks=%d", n)) n = 1000;
      s = 1;
      h = 64'hcbf29ce484222325;
      clocks = 0;
    end
  endtask
