# The one-clock specular blocks (Figs. 3.6, 3.7, Lyon's and Schlick's models):
# RG1–RG5 load on the start clock; the datapath after them is combinational,
# so W and the R, G, B products are there after one clock — one pixel a
# clock when the cos γ block (Fig. 3.2) streams a new cos γ every clock.
        RG.en done      ; RG1 ← cos γ, RG2 ← n, RG3–RG5 ← ks·I_light (R, G, B)

# The control word as the device wires it: its fields (LSB first) and the
# status signals it may branch on. A --microcode file may leave these out or
# must declare the same.
.field  RG.en   1  "load RG1–RG5 (cos γ, n, ks·I_light for R, G, B)"
