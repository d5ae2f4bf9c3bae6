# SpecVLA static timing and power on one mapped netlist (OpenSTA 2.0).
# synth/flow.py sources this after setting:
#   lib netlist top clk_port period_ns activity out_load_pf report_prefix
#   wire_load (a wire_load group of the library, or empty: none)
#   sram_ports sram_access_ns (inputs fed by an SRAM read port, and its access time)
#   inst_power (1: also the per-instance reports synth/power_sim.py combines
#               with a simulation's toggle counts)
# Constraints (docs/synth.md "Timing"): one ideal clock on clk_port; the inputs
# in sram_ports arrive sram_access_ns after the clock edge (the SRAM model's
# access time), every other input at the edge, and every output is captured at
# the next edge (zero external delay, i.e. the neighbours are registers); the
# asynchronous reset is a false path (its tree is built at layout); outputs
# drive out_load_pf. Command units are set explicitly, so the numbers below mean
# ns and pF whatever units the library uses.
read_liberty $lib
read_verilog $netlist
link_design $top
set_cmd_units -time ns -capacitance pF
if {$wire_load ne ""} {
  set_wire_load_model -name $wire_load
}
if {[llength [get_ports -quiet $clk_port]] > 0} {
  create_clock -name clk -period $period_ns [get_ports $clk_port]
} else {
  create_clock -name clk -period $period_ns
}
set other_inputs [delete_from_list [all_inputs] [get_ports -quiet $clk_port]]
if {[llength [get_ports -quiet rst_ni]] > 0} {
  set_false_path -from [get_ports rst_ni]
}
set_input_delay 0 -clock clk $other_inputs
foreach p $sram_ports {
  set_input_delay $sram_access_ns -clock clk [get_ports $p]
}
set_output_delay 0 -clock clk [all_outputs]
set_load $out_load_pf [all_outputs]

report_checks -path_delay max -digits 4 -fields {fanout cap slew} > ${report_prefix}.timing.txt
report_checks -path_delay min -digits 4 > ${report_prefix}.hold.txt
# worst slacks in seconds (OpenSTA's internal unit)
set f [open ${report_prefix}.slack.txt w]
puts $f "worst_slack_max [sta::worst_slack_cmd max]"
puts $f "worst_slack_min [sta::worst_slack_cmd min]"
close $f

# Power: every primary input toggles with probability $activity per cycle
# (duty 0.5); OpenSTA propagates activities through the cell functions; the
# clock toggles twice per period.
set_power_activity -input -activity $activity -duty 0.5
report_power -digits 8 > ${report_prefix}.power.txt

# Per-instance power at activity 0 (A: leakage and clock-pin internal power;
# clock pins always toggle twice per period) and at one transition per cycle
# on every other pin (B). synth/power_sim.py scales B - A per instance with
# the measured transitions per cycle of its outputs (docs/synth.md "Power").
if {$inst_power} {
  set_power_activity -global -activity 0.0 -duty 0.5
  report_power -digits 10 -instances [get_cells *] > ${report_prefix}.power_a.txt
  set_power_activity -global -activity 1.0 -duty 0.5
  report_power -digits 10 -instances [get_cells *] > ${report_prefix}.power_b.txt
}
