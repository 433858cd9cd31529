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
