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
