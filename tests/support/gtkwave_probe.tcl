# GTKWave Tcl probe: prints what GTKWave loaded, one fact per line, then quits.
# Run headless by tests/support/gtkwave.cpp:
#   HWSIM_GTKWAVE_TIMES="0 10" timeout 60 xvfb-run -a gtkwave -f FILE.vcd [-a FILE.gtkw] -S gtkwave_probe.tcl
# Output lines (the value/name is always the LAST field, it may contain spaces
# and may be empty):
#   PROBE_BEGIN
#   DUMPFILE: <name>               gtkwave::getDumpFileName
#   SAVEFILE: <name>               gtkwave::getSaveFileName (empty without -a)
#   NUMFACS: <n>                   gtkwave::getNumFacs
#   FAC: <name>                    gtkwave::getFacName i, for i in 0..n-1 (sorted
#                                  by GTKWave; vectors carry "[msb:lsb]")
#   FACTYPE: <vtype> <name>        gtkwave::getFacVtype i ("wire", "reg", "real", ...)
#   MINTIME: <t>                   gtkwave::getMinTime (in timescale base units)
#   MAXTIME: <t>                   gtkwave::getMaxTime
#   TIMEDIM: <c>                   gtkwave::getTimeDimension ("n" for ns, ...)
#   MARKER: <t>                    gtkwave::getMarker after loading (-1 = none)
#   WINDOW: <start> <end>          gtkwave::getWindowStartTime / getWindowEndTime
#                                  (start follows a save file's [timestart])
#   NUMTRACES: <n>                 gtkwave::getTotalNumTraces (wave window rows,
#                                  group begin/end and comment rows included)
#   TRACE: <index> <flags> <name>  getTraceFlagsFromIndex (decimal) and
#                                  getTraceNameFromIndex (as shown, usually
#                                  without the hierarchy)
#   SHOWN: <full name>             each entry of gtkwave::getDisplayedSignals
#                                  (signal rows only, full names)
#   VALUE: <time> <index> <value>  for each time in $env(HWSIM_GTKWAVE_TIMES):
#                                  gtkwave::setMarker time, then
#                                  getTraceValueAtMarkerFromIndex index, i.e.
#                                  the value as formatted by the trace's flags
#   PROBE_ERROR: <message>         if a Tcl error interrupted the probe
#   PROBE_END

# Prints "LABEL: value" for each LABEL and gtkwave:: command of `facts`.
proc puts_facts {facts} {
    foreach {label command} $facts {
        puts "$label: [gtkwave::$command]"
    }
}

proc hwsim_probe {} {
    puts "PROBE_BEGIN"
    puts_facts {DUMPFILE getDumpFileName SAVEFILE getSaveFileName NUMFACS getNumFacs}
    set nfacs [gtkwave::getNumFacs]
    for {set i 0} {$i < $nfacs} {incr i} {
        puts "FAC: [gtkwave::getFacName $i]"
    }
    for {set i 0} {$i < $nfacs} {incr i} {
        puts "FACTYPE: [gtkwave::getFacVtype $i] [gtkwave::getFacName $i]"
    }
    puts_facts {MINTIME getMinTime MAXTIME getMaxTime TIMEDIM getTimeDimension MARKER getMarker}
    puts "WINDOW: [gtkwave::getWindowStartTime] [gtkwave::getWindowEndTime]"
    puts_facts {NUMTRACES getTotalNumTraces}
    set ntraces [gtkwave::getTotalNumTraces]
    for {set i 0} {$i < $ntraces} {incr i} {
        puts "TRACE: $i [gtkwave::getTraceFlagsFromIndex $i] [gtkwave::getTraceNameFromIndex $i]"
    }
    foreach s [gtkwave::getDisplayedSignals] {
        puts "SHOWN: $s"
    }
    if {[info exists ::env(HWSIM_GTKWAVE_TIMES)]} {
        foreach t $::env(HWSIM_GTKWAVE_TIMES) {
            gtkwave::setMarker $t
            for {set i 0} {$i < $ntraces} {incr i} {
                puts "VALUE: $t $i [gtkwave::getTraceValueAtMarkerFromIndex $i]"
            }
        }
    }
}

if {[catch hwsim_probe message]} {
    puts "PROBE_ERROR: [string map {"\n" " "} $message]"
}
puts "PROBE_END"
flush stdout
gtkwave::/File/Quit
