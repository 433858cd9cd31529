# Fig. 3.3 — arccos x ≈ A x² + B x + C (docs/THESIS.md §4.2.3), 4 clocks per result.
# CT2 drives MS: 0 → C, 1 → A, 2 → RG, 3 → B. MUL always forms MS · x.
# For x < 0 the coefficient PROMs give C' = π − C and the sum is
# C' − A x² + B x = π − arccos(−x).
        PSm.load CT2.inc  if Xneg goto neg   ; PSm ← C (MS ch0); MS → A
        RG.en CT2.inc                        ; RG ← A·x; MS → RG
        PSm.en CT2.inc                       ; PSm ← C + A·x²; MS → B
        PSm.en CT2.clr done                  ; PSm ← C + A·x² + B·x; MS → C
neg:    RG.en CT2.inc                        ; RG ← A·x; MS → RG
        PSm.en PSm.sub CT2.inc               ; PSm ← C' − A·x²; MS → B
        PSm.en CT2.clr done                  ; PSm ← C' − A·x² + B·x

# The control word as the device wires it: its fields (LSB first) and the
# status signals it may branch on. A --microcode file may leave these out or
# must declare the same.
.field  CT2.inc    1  "count CT2 up (steps MS to the next channel)"
.field  CT2.clr    1  "clear CT2 (MS back to C)"
.field  RG.en      1  "load RG from MUL"
.field  PSm.load   1  "load PSm from MS (C, bypassing the multiplier)"
.field  PSm.en     1  "accumulate MUL into PSm"
.field  PSm.sub    1  "PSm subtracts (inverted addend, carry-in 1)"
.status Xneg          "x < 0 (Cmp.neg)"
