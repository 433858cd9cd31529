# Fig. 2.7 — adaptive normalisation of a span (docs/THESIS.md §3.3.3).
# Rg3/Rg2 (in NORM) hold the current segment's ends L, R; STK the right ends
# still to visit with their halvings left; CTL the halvings left for the
# current segment; RgS the position s of the next pixel in it; CT the pixels
# left after the next one.
#
# Set-up: L ← N_a, R ← N_b, Rg1 ← z₀; E ← (2 − z₀)·5/32; Du ← Δt = 1/(m − 1);
# CT ← m − 1; K, stack and s cleared.
        NORM.en RgE.en RgDu.en CT.load CTL.clr CTS.clr RgS.clr
# Depth: halve until E < d (or every pixel is a segment end: m − 1 = 2^K).
depth:  if Stop goto tree
        RgE.en MxE.sel RgDu.en MxDu.sel CTL.en CTL.up goto depth     ; E/4, 2·Du, K + 1
tree:   if Leaf goto leaf                                             ; K = 0: one segment
# Halve the current segment toward its left: push (R, halvings − 1),
# R ← (L + R)/sqrt(2 + z), one clock each, until it is a leaf.
desc:   NORM.en MxA.sel=2 MxB.sel=1 STK.en CTS.en CTS.up CTL.en if !Lvl1 goto desc
leaf:   if Last goto plast                                            ; the span's last segment
        if Sge1 goto segend                                           ; a segment with no pixel
# One pixel a clock: N = L + s(R − L), s += Du, while the next one is here.
pmid:   OUT.valid RgS.en CT.en if Snlt1 goto pmid
# Next segment: L ← R, R ← pop, its halvings from the stack, s ← s − 1.
segend: NORM.en MxA.sel=1 MxB.sel=2 STK.en STK.pop CTS.en CTL.load RgS.en MxS.sel if TopLeaf goto leaf
        goto desc
# The last segment: pixels until CT runs out (its last is t = 1, N_b).
plast:  OUT.valid RgS.en CT.en if !CT.tc goto plast
        done

# The control word as the device wires it: its fields (LSB first) and the
# status signals it may branch on. A --microcode file may leave these out or
# must declare the same.
.field  NORM.en     1  "load the bisection device: Rg3 ← MxA, Rg2 ← MxB, Rg1 ← z"
.field  MxA.sel     2  "device's N_a input: 0 N_a, 1 R (Rg2), 2 L (Rg3)"
.field  MxB.sel     2  "device's N_b input: 0 N_b, 1 the midpoint, 2 STK's top"
.field  STK.en      1  "shift the stack (push, or pop with STK.pop)"
.field  STK.pop     1  "the stack shift is a pop"
.field  CTS.en      1  "count the stack's entries (up with CTS.up)"
.field  CTS.up      1  "CTS counts up"
.field  CTS.clr     1  "clear CTS"
.field  CTL.en      1  "count CTL (up with CTL.up)"
.field  CTL.up      1  "CTL counts up"
.field  CTL.load    1  "load CTL from the stack's top level"
.field  CTL.clr     1  "clear CTL"
.field  CT.load     1  "load CT with m − 1"
.field  CT.en       1  "count CT down"
.field  RgS.en      1  "load RgS from MxS"
.field  RgS.clr     1  "clear RgS"
.field  MxS.sel     1  "RgS's input: 0 s + Du, 1 s − 1"
.field  RgE.en      1  "load RgE from MxE"
.field  MxE.sel     1  "RgE's input: 0 E₀, 1 E/4"
.field  RgDu.en     1  "load RgDu from MxDu"
.field  MxDu.sel    1  "RgDu's input: 0 Δt (PROM), 1 2·Du"
.field  OUT.valid   1  "write LI's normal to the sinks"
.status Stop           "the current level is fine enough (CMP.lt: E < d, or every pixel is a segment end)"
.status Leaf           "no halvings left for this segment (CTL.tc)"
.status Lvl1           "one halving left (CMPL.eq)"
.status Last           "the stack is empty: this is the span's last segment (CTS.tc)"
.status Sge1           "s ≥ 1: this segment holds no more pixels (CMPS.lt)"
.status Snlt1          "s + Du < 1: the next pixel is in this segment too (CMPN.lt)"
.status TopLeaf        "the segment on top of the stack needs no halving (CMPT.eq)"
.status CT.tc          "the last pixel (CT = 0)"
