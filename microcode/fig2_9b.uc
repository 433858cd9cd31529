# Fig. 2.9b — N_t = (G·t + P)·t + Q by Horner on one multiplier (MUL, one
# pipeline register) and one adder (Sm) per component (docs/THESIS.md §3.3.6).
# Two pixels in flight, 2 clocks a pixel; the phases (0–3) of a pair of
# pixels a = 2p, b = 2p + 1 are those of blocks/figures/ch2/fig2_9b.hpp:
#   0  MUL ← G·t_a            Rg ← N_(a−1)        (Mx1 G, Mx2 Q')   t → t_b
#   1  MUL ← G·t_b            Rg ← G·t_a + P      (Mx1 G, Mx2 P)    t → t_a
#   2  MUL ← (G·t_a + P)·t_a  Rg ← G·t_b + P      (Mx1 Rg, Mx2 P)   t → t_b
#   3  MUL ← (G·t_b + P)·t_b  Rg ← N_a            (Mx1 Rg, Mx2 Q')  t → t_(a+2)
# The sinks take N_(a−2), N_(a−1) from Rg in phases 0 and 1 of the next pair.
# CT counts the pairs after the current one: loaded with ⌊(m − 1)/2⌋.
# 2m + 3 clocks (even m), 2m + 4 (odd m: the last pair's second pixel is
# computed and not stored).
        TG.Rg.clr CT.load                                        ; set-up: t ← 0, CT ← ⌊(m − 1)/2⌋
        TG.Rg.en                                                 ; 0 of the first pair: MUL ← G·t_0
        TG.Rg.en TG.Rg.sub Rg.en                                 ; 1: MUL ← G·t_1, Rg ← G·t_0 + P
pair:   Mx1.sel Rg.en TG.Rg.en if CT.tc goto last                ; 2
        Mx1.sel Mx2.sel Rg.en TG.Rg.en CT.en                     ; 3
        Mx2.sel Rg.en TG.Rg.en OUT.valid                         ; 0 of the next pair; emit N_a
        Rg.en TG.Rg.en TG.Rg.sub OUT.valid goto pair             ; 1; emit N_b
last:   Mx1.sel Mx2.sel Rg.en if M0 goto odd                     ; 3 of the last pair: Rg ← N_a
        Mx2.sel Rg.en OUT.valid                                  ; emit N_a, Rg ← N_b
        OUT.valid done                                           ; emit N_b = N_(m−1)
odd:    OUT.valid done                                           ; odd m: emit N_a = N_(m−1)

# The control word as the device wires it: its fields (LSB first) and the
# status signals it may branch on. A --microcode file may leave these out or
# must declare the same.
.field  CT.load     1  "load CT with the pixel count (SmM: m − offset)"
.field  CT.en       1  "count CT down (one pixel done)"
.field  OUT.valid   1  "the sinks NX–NZ store this clock's pixel normal"
.field  TG.Rg.clr   1  "clear TG.Rg: t ← 0"
.field  TG.Rg.en    1  "TG.Rg ← t + Δt (t − Δt with TG.Rg.sub)"
.field  TG.Rg.sub   1  "TG.Rg steps back: t ← t − Δt"
.field  Mx1.sel     1  "⊗'s multiplicand: 0 G, 1 Rg (the running Horner value)"
.field  Mx2.sel     1  "the adder's second operand: 0 P, 1 Q' (Q with the rounding half LSB)"
.field  Rg.en       1  "Rg ← Sm (product + Mx2)"
.status CT.tc          "CT = 0: the last pixels (the thesis's Kin)"
.status M0             "the lowest wire of m: an odd span (its last pair has one pixel)"
