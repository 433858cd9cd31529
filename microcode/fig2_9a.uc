# Fig. 2.9a — N_t = G t² + P t + Q by direct evaluation (docs/THESIS.md §3.3.5),
# m + 1 clocks a span. The set-up (HN: r, h, N_c; GPQ: G, P, Q) is
# combinational from the held na, nb and settles in the first clock.
# CT is loaded with m − 2 (SmM); t = i·Δt, Δt = 1/(m − 1) from DT.
        Rg.clr CT.load                              ; set-up: t ← 0, CT ← m − 2
pix:    OUT.valid Rg.en CT.en if !CT.tc goto pix    ; emit N(t); t ← t + Δt
        OUT.valid done                              ; the last pixel, t = (m − 1)·Δt

# The control word as the device wires it: its fields (LSB first) and the
# status signals it may branch on. A --microcode file may leave these out or
# must declare the same.
.field  CT.load     1  "load CT with the pixel count (SmM: m − offset)"
.field  CT.en       1  "count CT down (one pixel done)"
.field  OUT.valid   1  "the sinks NX–NZ store this clock's pixel normal"
.field  Rg.clr      1  "clear Rg: t ← 0"
.field  Rg.en       1  "Rg ← Rg + Δt (the next pixel's t)"
.status CT.tc          "CT = 0: the last pixels (the thesis's Kin)"
