# Fig. 4.10 — the shading subsystem, one span of one light a run (docs/THESIS.md §5.2;
# blocks/figures/ch4/fig4_10.hpp).
# Pass 1: the pass-1 source — BVNT's normal generator, or for the angular
# method BVDS's recurrence (Fig. 3.5) — streams one pixel a clock with its
# strobe VS, and VS itself drives the three-stage pipeline: stage 0 takes the
# pixel's diffuse term (BVIK.RGD1) and cos γ (BVBRDF's RG1, or the line buffer
# CGB), stage 1 its specular terms (BVSS.RGS), stage 2 adds them into the
# line buffer ACC (the ambient term under them on the first light). The
# angular method's cos γ comes from Fig. 3.2, started beside it, into CGB.
# BVNV's HL gates COS.start and BRDF.load in hardware: without a highlight
# the specular blocks are never started.
# Pass 2, only for the angular method and cos^n (status TWO: they need CGB)
# and only with a highlight: RD feeds CGB[x] to BVBRDF in pixel order, the
# same pipeline adds the specular terms into ACC.
# EMIT lets BVIK write the 8-bit sums to the frame buffer; BVIK gates it with
# LAST, the span's last light. The sources never emit a pixel in their first
# clock, and P1.done (NP.done ∧ COS.done) rises after their last pixel's
# stage 0: one more clock finishes stage 2.
        NP.start COS.start BRDF.load LA.load CTX.clr if TWO goto w1
f1:     EMIT if !P1.done goto f1                 ; the only pass
        EMIT done                                ; stage 2 of the last pixel
w1:     if !P1.done goto w1                      ; pass 1 fills ACC and CGB
        CTX.clr if MULTI goto pm                 ; stage 2 of pass 1's last pixel
ps:     P2 RD EMIT if !CTX.last goto ps          ; RG1 ← CGB[CTX], CTX++: one pixel a clock
        P2 EMIT                                  ; stage 1 of the last pixel
        P2 EMIT done                             ; stage 2
# cos^n (Phong, Blinn): one powering run a pixel.
pm:     P2 EMIT BRDF.start                       ; COSN: X ← CGB[CTX], N ← n, P ← 1
pw:     P2 EMIT if !BRDF.done goto pw
        P2 RD EMIT if !CTX.last goto pm          ; the result is in RGP: stage 0, CTX++
        P2 EMIT
        P2 EMIT done

# The control word as the device wires it: its fields (LSB first) and the
# status signals it may branch on. A --microcode file may leave these out or
# must declare the same.
.field  NP.start     1  "start the pass-1 source: BVNT's generator, or BVDS's (and BVcos's) Fig. 3.5"
.field  COS.start    1  "start BVcos's Fig. 3.2 (angular; BVcos.GC closes it without a highlight)"
.field  BRDF.load    1  "start a one-clock model: RG2–RG5 ← n, ks·I_s (BVBRDF.GB closes it without a highlight)"
.field  BRDF.start   1  "start one cos^n run (COSN loads CGB[CTX])"
.field  LA.load      1  "BVN: LA ← L at pixel 0"
.field  CTX.clr      1  "CTX ← 0"
.field  P2           1  "pass 2: the stage-0 strobe is RD, the diffuse terms are 0, ACC is the base"
.field  RD           1  "pass 2: stage 0 takes pixel CTX (RG1 ← CGB[CTX]), CTX++"
.field  EMIT         1  "BVIK writes stage 2's sums to the frame buffer (on the last light)"
.status P1.done         "the pass-1 sources have finished (GD: NP.done ∧ COS.done)"
.status BRDF.done       "the cos^n run has finished"
.status TWO             "a second pass is due: HL, for the angular method and cos^n (else a tie to 0)"
.status CTX.last        "CTX = m − 1"
.status MULTI           "the model takes several clocks a pixel (cos^n; a tie)"
