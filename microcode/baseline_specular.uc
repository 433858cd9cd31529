# baseline_specular — the conventional per-pixel specular path
# (blocks/figures/ch3/baseline_specular.hpp). COSN, the cos^n device, has its
# own sequencer and takes k = 1 + max(2, bit length of n) clocks a pixel; WG
# and WO hold GO and OUT.we off while it is busy, so `pix` repeats until COSN
# is idle and then, in one clock, writes the last pixel's W (RGP still holds
# it) and starts the next pixel. `more` (MSL) is CT ≠ 0 or COSN busy.
# Clocks: m·k + 3.
        VA.load CT.load                  ; v ← N_a, CT ← m − 1
        GO                               ; pixel 0: COSN ← max(0, N(v)·H), n; v += Δv; CT−−
pix:    GO OUT.we if more goto pix       ; COSN idle: W(i−1) out, pixel i in, v += Δv, CT−−
last:   OUT.we if COSN.busy goto last    ; COSN idle: W(m−1) out
        done

# The control word as the device wires it: its fields (LSB first) and the
# status signals it may branch on. A --microcode file may leave these out or
# must declare the same.
.field  VA.load     1  "load VA with N_a"
.field  CT.load     1  "load CT with m − 1"
.field  GO          1  "start COSN on this pixel's cos γ, VA += Δv, CT−− (held off while COSN is busy: WG)"
.field  OUT.we      1  "write COSN's W and the R, G, B products (held off while COSN is busy: WO)"
.status more           "CT ≠ 0 or COSN busy (MSL): a pixel is still to start"
.status COSN.busy      "COSN is computing"
