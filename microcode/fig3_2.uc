# Fig. 3.2 — cos γ = cos β · cos(ψ − tΔφ) along a span (docs/THESIS.md §4.2.2).
# One pixel a clock: MUL's output is written to the frame buffer at address
# CT on every clock with WE, unless PSm is negative (WG gates WE, and with it
# CT's count, by PSm.sign): the clock on which PSm goes negative writes
# nothing and leaves the loop. Sm holds φ − ψ − 1 LSB; its sign is ψ ≥ φ.
# Clocks: m + 5 (foot inside the span), m + 4 (ψ < 0), m + 2 (ψ ≥ φ).
        RG1.en RG2.en PSm.load CT.clr if Sm.sign goto only_left ; Δφ, cos β; PSm ← ψ (MS ch0); CT ← 0
left:   WE CT.up PSm.en if !PSm.sign goto left      ; pixel CT ← cos β·cos(ψ − tΔφ); CT++; PSm −= Δφ
        MS.sel PSm.load CT.load if CT.tc goto only_right    ; seam: PSm ← φ − ψ (MS ch1), CT ← m − 1; CT was 0: ψ < 0
right:  WE PSm.en if !PSm.sign goto right          ; pixel CT, from N_b back to the foot; CT−−
        done
only_right: WE PSm.en if !CT.tc goto only_right    ; ψ < 0: every pixel, from N_b back to N_a
        done
only_left:  WE CT.up PSm.en if !Cmp.eq goto only_left ; ψ ≥ φ: every pixel, from N_a to N_b
        done

# The control word as the device wires it: its fields (LSB first) and the
# status signals it may branch on. A --microcode file may leave these out or
# must declare the same.
.field  RG1.en     1  "load RG1 ← Δφ"
.field  RG2.en     1  "load RG2 ← cos β"
.field  MS.sel     1  "PSm's load value: 0 ψ, 1 φ − ψ (Sm)"
.field  PSm.load   1  "load PSm from MS"
.field  PSm.en     1  "PSm −= RG1 (PSm's sub input, the carry-in P, is wired to 1)"
.field  CT.clr     1  "clear CT (address of pixel 0)"
.field  CT.load    1  "load CT ← m − 1 (address of the last pixel)"
.field  CT.up      1  "CT counts up (left part); down otherwise"
.field  WE         1  "write MUL's cos γ at address CT and count CT (gated off by PSm.sign)"
.status PSm.sign      "PSm < 0: the part has passed the foot of H"
.status Sm.sign       "φ − ψ − 1 LSB < 0: ψ ≥ φ, the foot at or past N_b"
.status CT.tc         "CT = 0 counting down (Kin)"
.status Cmp.eq        "CT = m − 1"
