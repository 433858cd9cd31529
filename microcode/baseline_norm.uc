# baseline_norm — the conventional span normaliser, one pixel a clock:
# v = N_a + iΔv by forward differences (VA), n = v/|v| combinational (NORM).
        VA.load CT.load                      ; v ← N_a, CT ← m − 1
pix:    OUT.valid VA.en CT.en if !CT.tc goto pix   ; n(v) out, v += Δv
        done

# The control word as the device wires it: its fields (LSB first) and the
# status signals it may branch on. A --microcode file may leave these out or
# must declare the same.
.field  VA.load     1  "load VA with N_a"
.field  VA.en       1  "VA += Δv"
.field  CT.load     1  "load CT with m − 1"
.field  CT.en       1  "count CT down"
.field  OUT.valid   1  "write the normal to the sinks"
.status CT.tc          "the last pixel (CT = 0)"
