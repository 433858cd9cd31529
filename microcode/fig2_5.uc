# Fig. 2.5 — 1/sqrt(2+z) (docs/THESIS.md §3.1, §3.3.2), one clock per result: Rg1
# loads z; ⊗1, Sm1, ⊗2, Sm3 are combinational from it.
        Rg1.en done                          ; Rg1 ← z; y = (c2·z + c1)·z + c0
