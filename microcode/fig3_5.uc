# Fig. 3.5 — I(t+1) = 2I(t)·cos θ − I(t−1) along a span (docs/THESIS.md §4.3.2).
# The frame buffer takes RG1 (the oldest value) one pixel a clock, so I(0)
# and I(1), computed in software, leave through the same port as the rest.
# CT ← m − 2: the loop runs while CT counts m − 2 … 0 (m − 1 clocks), and
# Kin (CT.tc) ends it; the last clock writes I(m−1). m + 1 clocks a span.
        MS.sel RG1.en RG2.en RG3.en CT.load        ; RG1 ← I(0), RG3 ← I(1), RG2 ← cos θ, CT ← m − 2
loop:   FB.we RG1.en RG3.en CT.en if !CT.tc goto loop ; write I(t−1); RG1 ← I(t); RG3 ← I(t+1) from Sm; CT−−
        FB.we done                                 ; write I(m−1)

# The control word as the device wires it: its fields (LSB first) and the
# status signals it may branch on. A --microcode file may leave these out or
# must declare the same.
.field  MS.sel    1  "MS1/MS3 pass the host's I(0), I(1) (set-up) instead of RG3, Sm"
.field  RG1.en    1  "load RG1 from MS1"
.field  RG2.en    1  "load RG2 ← cos θ"
.field  RG3.en    1  "load RG3 from MS3"
.field  CT.load   1  "load CT ← m − 2"
.field  CT.en     1  "count CT down"
.field  FB.we     1  "write RG1 to the frame buffer (next pixel)"
.status CT.tc        "Kin: CT = 0"
