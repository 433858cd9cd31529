# cos^n γ by right-to-left binary powering (blocks/figures/ch3/cosn.hpp).
# A pass: P ← P·(N₀ ? X : 1) (MUL2 through MSB), X ← X² (MUL1), N ← N >> 1.
# Passes = bit length of n (at least 2, harmless: a pass with N = 0 leaves P
# as it is), the last one carrying `done`: 1 + max(2, bit length) clocks.
        LD RGX.en RGN.en RGP.en              ; X ← cos γ, N ← n, P ← 1
loop:   RGX.en RGN.en RGP.en if N_gt3 goto loop ; a pass; again while two or more remain
        RGX.en RGN.en RGP.en done            ; the last pass
