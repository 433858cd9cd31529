# Fig. 2.9a — N_t = G t² + P t + Q by direct evaluation (docs/THESIS.md §3.3.5),
# m + 1 clocks a span. The set-up (HN: r, h, N_c; GPQ: G, P, Q) is
# combinational from the held na, nb and settles in the first clock.
# CT is loaded with m − 2 (SmM); t = i·Δt, Δt = 1/(m − 1) from DT.
        Rg.clr CT.load                              ; set-up: t ← 0, CT ← m − 2
pix:    OUT.valid Rg.en CT.en if !CT.tc goto pix    ; emit N(t); t ← t + Δt
        OUT.valid done                              ; the last pixel, t = (m − 1)·Δt
