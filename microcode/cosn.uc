# cos^n γ by right-to-left binary powering (blocks/figures/ch3/cosn.hpp).
# A pass: P ← P·(N₀ ? X : 1) (MUL2 through MSB), X ← X² (MUL1), N ← N >> 1.
# Passes = bit length of n (at least 2, harmless: a pass with N = 0 leaves P
# as it is), the last one carrying `done`: 1 + max(2, bit length) clocks.
        LD RGX.en RGN.en RGP.en              ; X ← cos γ, N ← n, P ← 1
loop:   RGX.en RGN.en RGP.en if N_gt3 goto loop ; a pass; again while two or more remain
        RGX.en RGN.en RGP.en done            ; the last pass

# The control word as the device wires it: its fields (LSB first) and the
# status signals it may branch on. A --microcode file may leave these out or
# must declare the same.
.field  LD       1  "MSX, MSN, MSP pass cos γ, n and 1 (load) instead of X², N >> 1 and the product"
.field  RGX.en   1  "load RGX"
.field  RGN.en   1  "load RGN"
.field  RGP.en   1  "load RGP"
.status N_gt3       "RGN > 3 (CMPN.gt): after this pass at least two remain"
