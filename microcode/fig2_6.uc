# Fig. 2.6 — one bisection step (docs/THESIS.md §3.1, §3.3.2), one clock per result:
# Rg3 ← N_a, Rg2 ← N_b and Rg1 ← z = 2(N_a·N_b) load together; Sm2, POLY
# and MUL3 are combinational from them.
        NORM.en done                         ; N = (N_a + N_b)·y(z)

# The control word as the device wires it: its fields (LSB first) and the
# status signals it may branch on. A --microcode file may leave these out or
# must declare the same.
.field  NORM.en   1  "load Rg3 ← N_a, Rg2 ← N_b, Rg1 ← z"
