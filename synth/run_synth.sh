#!/usr/bin/env bash
# One command for the area / power / timing table (docs/synth.md):
#   synth/run_synth.sh [BUILD_DIR]          (make synth runs it via CMake)
# Environment: LIBERTY=<file.lib> (or several files, ':' or blanks between them, or a
# folder of .lib/.lib.gz files) uses your own PDK libraries instead of the shipped
# synth/lib/specvla_generic45.lib: the files of one folder are one library split into files
# (ASAP7's five), a folder is one library, and files in different folders are different
# libraries, each run in turn (two at once, SYNTH_JOBS=2) and then compared, e.g.
# LIBERTY="/path/asap7:/path/sky130_fd_sc_hd__tt_025C_1v80.lib.gz" gives the 28 nm range;
# SYNTH_JOBS (default 2) = tool runs at once (libraries side by side, else units of one library); SYNTH_ABC=full uses ABC's default (slow)
# mapping instead of -fast; SYNTH_SRAM_DUTY (default 1) scales SRAM accesses;
# SYNTH_FRESH=1 re-runs Yosys on every unit (by default a unit whose script,
# RTL files and liberty are unchanged since the last run keeps its netlist).
# SYNTH_DONT_USE="pattern ..." keeps cells out of the mapping; SYNTH_TOP=1 adds
# the whole accelerator top (optional unit, not in the table; the longest one);
# SYNTH_CHECK=0 skips the small configurations (hierarchical scaling check; with several
# libraries only the first runs them, SYNTH_CHECK=all runs them for every library);
# SYNTH_POWER_SIM=0 skips the simulated-activity power (propagated estimate only).
# The on-chip buffers are costed with CACTI 7 (BUILD_DIR/bin/cacti, SPECVLA_CACTI
# overrides) at the access counts of BUILD_DIR/bin/specvla_buffer_access
# (SYNTH_DRAM, default hbm2e, is its DRAM preset): BUILD_DIR/synth*/cacti_buffers.*; the
# same for the design point SYNTH_DSE_ARGS (default "--dse": the RTL-timed sweep's answer):
# cacti_buffers_dse.*; then the energy per frame at the operating point and the gap to the paper
# (synth/energy.py: BUILD_DIR/synth*/energy.txt and the 'energy' key of synth_report.json).
# The simulated stream comes from BUILD_DIR/bin/specvla_icarus_vectors (make
# synth builds it; SPECVLA_STREAM_TOOL overrides); SPECVLA_POWER_SEED (default 1)
# picks its seed.
# Reports: BUILD_DIR/synth/synth_report.{txt,json}, per-unit files under
# BUILD_DIR/synth/{default,small}/ for the shipped library; another library's
# results go to BUILD_DIR/synth-<liberty file name>/. At the end the reports of
# every library run so far in BUILD_DIR are compared side by side.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
py=/usr/bin/python3
abc=${SYNTH_ABC:-fast}
duty=${SYNTH_SRAM_DUTY:-1}
jobs=${SYNTH_JOBS:-2}
[[ "$jobs" =~ ^[1-9][0-9]*$ ]] || { echo "run_synth: SYNTH_JOBS must be a positive integer, got '$jobs'" >&2; exit 2; }
reuse=--reuse
[ "${SYNTH_FRESH:-0}" = 1 ] && reuse=
for tool in yosys sta iverilog $py; do
  command -v "$tool" >/dev/null || { echo "run_synth: $tool not found (scripts/setup.sh installs it)" >&2; exit 2; }
done
# The libraries: a folder is one; files are grouped by their folder (one library split into files).
libs=()    # ':'-joined files (or the folder) of each library
names=()   # its results folder: BUILD/synth-<first file or folder name>[+<more files>]
if [ -z "${LIBERTY:-}" ]; then
  libs=("$root/synth/lib/specvla_generic45.lib"); names=(synth)
else
  read -r -a parts <<<"${LIBERTY//:/ }"
  declare -A group=()
  order=()
  for part in "${parts[@]}"; do
    [ -e "$part" ] || { echo "run_synth: liberty file not found: $part" >&2; exit 2; }
    if [ -d "$part" ]; then key=$part; else key=$(dirname "$part"); fi
    if [ -z "${group[$key]+x}" ]; then order+=("$key"); group[$key]=$part
    elif [ -d "$part" ] || [ -d "${group[$key]}" ]; then
      echo "run_synth: $part: give a library's folder or its files, not both" >&2; exit 2
    else group[$key]="${group[$key]}:$part"; fi
  done
  for key in "${order[@]}"; do
    IFS=: read -r -a files <<<"${group[$key]}"
    name=$(basename "${files[0]}"); name=${name%.gz}; name=${name%.lib}
    [ ${#files[@]} -gt 1 ] && name="$name+$((${#files[@]} - 1))"
    libs+=("${group[$key]}"); names+=("synth-$name")
  done
fi
tool=${SPECVLA_STREAM_TOOL:-$build/bin/specvla_icarus_vectors}
psim=(--stream-tool "$tool")
if [ "${SYNTH_POWER_SIM:-1}" = 0 ]; then
  psim=(--no-power-sim)
elif [ ! -x "$tool" ]; then
  echo "run_synth: stream generator $tool not built (cmake --build $build --target specvla_icarus_vectors; or SYNTH_POWER_SIM=0)" >&2
  exit 2
fi
cacti_bin=${SPECVLA_CACTI:-$build/bin/cacti}
access=$build/bin/specvla_buffer_access
# The design point: by default the RTL-timed sweep's answer for the paper's sVLA call
# (specvla_buffer_access --dse: perf::dse_smallest as specvla_workload --dse prints it; its array,
# buffers and memory channels), or SYNTH_DSE_ARGS (its overrides, e.g. "--lanes 16 --pe-per-line 192").
dse=${SYNTH_DSE_ARGS:---dse}
dse_lanes=
if [ -x "$access" ]; then
  dse_json=$("$access" openvla7b $dse) || { echo "run_synth: $access openvla7b $dse failed" >&2; exit 2; }
  dse_lanes=$($py -c "import json, sys; print(json.load(sys.stdin)['hw']['lanes'])" <<<"$dse_json")
  echo "== design point ($dse): $($py -c "import json, sys; h = json.load(sys.stdin)['hw']
print(f\"{h['lanes']} lanes x {h['pe_per_line']} PEs, {h['channels']} memory channels, PortWords {h['port_words']}\")" <<<"$dse_json")"
fi
[ -n "$dse_lanes" ] || dse_lanes=$(sed -n 's/.*--lanes[ =]\([0-9]*\).*/\1/p' <<<"$dse")
dse_lanes=${dse_lanes:-$($py -c "import sys; sys.path.insert(0, '$root/synth'); import flow; print(flow.read_params_vh()['PE_LINES'])")}
# Columns of the design point's cross-line reduction that are synthesized (then scaled by the
# columns: each column is the same adder chain and register; docs/synth.md "Design points").
dse_cols=8
nlib=${#libs[@]}
side=$(( nlib < jobs ? nlib : jobs ))       # libraries run side by side
per=$(( jobs / side )); [ "$per" -ge 1 ] || per=1   # units at once within one library
t0=$(date +%s)
ts=$t0
mkdir -p "$build"
tfile="$build/.run_synth_times"
cpu_now() {  # CPU = user + system seconds of this shell's finished children (the tools); `times`
  times >"$tfile"  # runs in this shell (in $(...) it would report a subshell's children: none)
  CPU=$(tail -n 1 "$tfile" | awk '{n = 0; for (i = 1; i <= 2; i++) { split($i, a, "m"); sub("s", "", a[2]);
                                   n += a[1] * 60 + a[2] } printf "%.0f", n}')
}
load() { cut -d' ' -f1-3 /proc/loadavg; }
cpu_now; cs=$CPU
step_done() {  # the wall and CPU time of each step, with the load average (docs/synth.md "Runtime")
  local now; now=$(date +%s); cpu_now
  echo "== step '$1': $((now - ts)) s wall, $((CPU - cs)) s CPU (load average $(load))"
  ts=$now; cs=$CPU
}
mkdir -p "$build"
# One library's synthesis: the default configuration, pe_array at the design point's line count
# (its reduction, scaled by the columns) and the small configurations (the hierarchical scaling
# check: with several libraries the first one's only, SYNTH_CHECK=all for every library).
synth_lib() {  # library, results folder, 1 = also the small configurations
  local lib=$1 out=$2 skip=() t a
  mkdir -p "$out"
  [ "${SYNTH_TOP:-0}" = 1 ] || skip=(--skip specvla_top)
  t=$(date +%s); a=$t
  echo "== synthesis, paper default parameters (liberty: $lib)"
  $py "$root/synth/flow.py" --config "$root/synth/config/default.json" --out "$out/default" \
      --liberty "$lib" --abc "$abc" $reuse --jobs "$per" "${psim[@]}" "${skip[@]}"
  echo "== step 'default configuration' ($(basename "$out")): $(( $(date +%s) - t )) s wall, load average $(load)"
  t=$(date +%s)
  echo "== design point: pe_array at Lines $dse_lanes x PePerLine $dse_cols (pe_unit a black box)"
  $py "$root/synth/flow.py" --config "$root/synth/config/default.json" --out "$out/dse" --liberty "$lib" \
      --abc "$abc" $reuse --unit pe_array --params "Lines=$dse_lanes PePerLine=$dse_cols" --no-power-sim
  echo "== step 'design point glue' ($(basename "$out")): $(( $(date +%s) - t )) s wall, load average $(load)"
  if [ "$3" = 1 ]; then
    t=$(date +%s)
    echo "== small configurations (hierarchical vs flat scaling check)"
    $py "$root/synth/flow.py" --config "$root/synth/config/small.json" --out "$out/small" \
        --liberty "$lib" --abc "$abc" $reuse --jobs "$per" "${psim[@]}"
    echo "== step 'small configurations' ($(basename "$out")): $(( $(date +%s) - t )) s wall, load average $(load)"
  fi
  echo "== library $(basename "$out"): $(( $(date +%s) - a )) s wall"
}
check_of() {  # does library $1 run the small configurations?
  case "${SYNTH_CHECK:-1}" in
    0) echo 0 ;;
    all) echo 1 ;;
    *) [ "$1" = 0 ] && echo 1 || echo 0 ;;
  esac
}
# Side by side in batches of $side; each library's output goes to its run_synth.log, printed after.
i=0
while [ "$i" -lt "$nlib" ]; do
  batch=()
  for (( k = i; k < i + side && k < nlib; k++ )); do
    out="$build/${names[$k]}"
    if [ "$side" -gt 1 ]; then
      mkdir -p "$out"
      echo "== library ${libs[$k]} -> $out (log $out/run_synth.log)"
      synth_lib "${libs[$k]}" "$out" "$(check_of "$k")" >"$out/run_synth.log" 2>&1 &
      batch+=("$!:$k")
    else
      synth_lib "${libs[$k]}" "$out" "$(check_of "$k")"
    fi
  done
  for e in "${batch[@]}"; do
    k=${e#*:}
    if ! wait "${e%%:*}"; then
      echo "run_synth: ${libs[$k]} failed; the end of $build/${names[$k]}/run_synth.log:" >&2
      tail -n 20 "$build/${names[$k]}/run_synth.log" >&2
      exit 2
    fi
  done
  i=$(( i + side ))
done
if [ "$side" -gt 1 ]; then
  for i in "${!libs[@]}"; do echo; cat "$build/${names[$i]}/run_synth.log"; done
fi
step_done "synthesis ($nlib librar$([ "$nlib" = 1 ] && echo y || echo ies), $side at once)"
# On-chip buffers with CACTI 7 (synth/cacti.py; make synth builds both tools), once: they do not
# depend on the library. The design point: the evaluation's break-even answer (docs/sw.md).
cacti=() cacti_dse=()
echo
if [ -x "$cacti_bin" ] && [ -x "$access" ]; then
  c="$build/synth-cacti"
  $py "$root/synth/cacti.py" --cacti "$cacti_bin" --access "$access" --dram "${SYNTH_DRAM:-hbm2e}" \
      --out "$c" --json "$c/cacti_buffers.json" --text "$c/cacti_buffers.txt"
  echo
  echo "== design point ($dse): buffers"
  $py "$root/synth/cacti.py" --cacti "$cacti_bin" --access "$access" --dram "${SYNTH_DRAM:-hbm2e}" \
      --access-args="$dse" --out "$c" --json "$c/cacti_buffers_dse.json" --text "$c/cacti_buffers_dse.txt"
  for i in "${!libs[@]}"; do
    cp "$c"/cacti_buffers.json "$c"/cacti_buffers.txt "$c"/cacti_buffers_dse.json "$c"/cacti_buffers_dse.txt \
       "$build/${names[$i]}/"
  done
  cacti=(--cacti "$c/cacti_buffers.json") cacti_dse=(--cacti-dse "$c/cacti_buffers_dse.json")
  step_done "CACTI buffers"
else
  echo "CACTI buffers skipped: $cacti_bin or $access not built (cmake --build $build --target cacti specvla_buffer_access); the table keeps the old SRAM model"
fi
for i in "${!libs[@]}"; do
  out="$build/${names[$i]}"
  check=()
  [ -f "$out/small/units.json" ] && [ "$(check_of "$i")" = 1 ] && check=(--check "$out/small/units.json")
  echo
  $py "$root/synth/report.py" --units "$out/default/units.json" "${check[@]}" "${cacti[@]}" "${cacti_dse[@]}" \
      --dse-units "$out/dse/units.json" --sram-duty "$duty" --json "$out/synth_report.json" \
      --text "$out/synth_report.txt"
done
step_done "table"
# Energy at the operating point and the gap to the paper (synth/energy.py: the PE's label streams,
# CACTI's energies, the performance model's counts); into each library's synth_report.json.
if [ ${#cacti[@]} -gt 0 ] && [ "${SYNTH_POWER_SIM:-1}" != 0 ]; then
  for i in "${!libs[@]}"; do
    out="$build/${names[$i]}"
    echo
    $py "$root/synth/energy.py" --units "$out/default/units.json" --cacti "$out/cacti_buffers.json" \
        --report "$out/synth_report.json" --text "$out/energy.txt"
    echo
    echo "== design point ($dse): energy at its operating point (the same PE energies, its counts)"
    $py "$root/synth/energy.py" --units "$out/default/units.json" --cacti "$out/cacti_buffers_dse.json" \
        --report "$out/synth_report.json" --text "$out/energy_dse.txt" --key energy_dse --no-gap
  done
  step_done "energy"
fi
t1=$(date +%s)
reports=("$build"/synth/synth_report.json "$build"/synth-*/synth_report.json)
existing=()
for r in "${reports[@]}"; do [ -f "$r" ] && existing+=("$r"); done
if [ ${#existing[@]} -gt 1 ]; then
  echo
  $py "$root/synth/report.py" --compare "${existing[@]}" --range-json "$build/synth_range.json"
  echo "(the 28 nm range as JSON: $build/synth_range.json)"
fi
echo
for i in "${!libs[@]}"; do echo "reports: $build/${names[$i]}/synth_report.txt, .json"; done
cpu_now
echo "flow runtime $((t1 - t0)) s wall, $CPU s CPU of the tools (load average $(load); the machine has $(nproc) cores)"
