# Fig. 2.10 with its set-up block Fig. 2.11 (docs/THESIS.md §3.3.7), one program:
# three set-up clocks in SU (BK closed, open, closed), then the generator,
# one pixel a clock: N ← N + W, W ← W + D. m + 3 clocks a span.
# The set-up of N_c, G, P, Q (HN, GPQ) is combinational from the held na,
# nb; Δt comes from DT. CT is loaded with m − 2 (SmM).
        SU.RG.en                                            ; RG ← G·Δt (Mx: G; BK closed: Sm = G + 0)
        SU.Mx.sel SU.BK.open Rg1.load Rg2.load CT.load      ; Rg1 ← W_0 = (G·Δt + P)·Δt; Rg2 ← Q'; CT ← m − 2
        SU.Mx.sel SU.RG.en                                  ; RG ← G·Δt² (BK closed): D = 2G·Δt² on SHL's wires
pix:    OUT.valid Rg1.en Rg2.en CT.en if !CT.tc goto pix    ; emit N_i; N ← N + W; W ← W + D
        OUT.valid done                                      ; the last pixel, N_(m−1)

# The control word as the device wires it: its fields (LSB first) and the
# status signals it may branch on. A --microcode file may leave these out or
# must declare the same.
.field  CT.load      1  "load CT with the pixel count (SmM: m − offset)"
.field  CT.en        1  "count CT down (one pixel done)"
.field  OUT.valid    1  "the sinks NX–NZ store this clock's pixel normal"
.field  SU.Mx.sel    1  "SU's adder takes 0 G, 1 RG"
.field  SU.BK.open   1  "BK passes P (else 0) to SU's adder"
.field  SU.RG.en     1  "RG ← MUL (Sm·Δt)"
.field  Rg1.load     1  "Rg1 ← W_0 (SU.MUL)"
.field  Rg1.en       1  "Rg1 ← Rg1 + D (W_t+Δt)"
.field  Rg2.load     1  "Rg2 ← Q' (Q with the rounding half LSB)"
.field  Rg2.en       1  "Rg2 ← Rg2 + Rg1 (N_t+Δt)"
.status CT.tc           "CT = 0: the last pixels (the thesis's Kin)"
