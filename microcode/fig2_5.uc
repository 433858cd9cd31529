# Fig. 2.5 — 1/sqrt(2+z) (docs/THESIS.md §3.1, §3.3.2), one clock per result: Rg1
# loads z; ⊗1, Sm1, ⊗2, Sm3 are combinational from it.
        Rg1.en done                          ; Rg1 ← z; y = (c2·z + c1)·z + c0

# The control word as the device wires it: its fields (LSB first) and the
# status signals it may branch on. A --microcode file may leave these out or
# must declare the same.
.field  Rg1.en   1  "load z into Rg1"
