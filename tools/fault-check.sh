#!/usr/bin/env bash
# Fault cases that need processes, signals and file systems (issue 17):
# a run killed with SIGKILL and restarted, SIGHUP, two runs on one output
# folder, user files beside a run's output, a restart into another run's
# folder, a restart after a mesh file changed, a full disk, and a run that
# fails numerically. Prints a table of what was tried, what was expected,
# what happened and whether it held; exits 1 if any case did not hold.
#   tools/fault-check.sh [GFEM]     (default: build/app/gfem)
set -uo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
gfem=$(realpath "${1:-$here/build/app/gfem}")
[ -x "$gfem" ] || { echo "fault-check: no gfem program at $gfem (build first)" >&2; exit 2; }
work=$(mktemp -d /tmp/gfem-fault-XXXXXX)
mounted=""
cleanup() { [ -n "$mounted" ] && umount "$mounted" 2>/dev/null; rm -rf "$work"; }
trap cleanup EXIT

rows=()
failures=0
record() {  # case, expected, observed, held (yes/no/skipped)
  rows+=("| $1 | $2 | $3 | $4 |")
  [ "$4" = no ] && failures=$((failures + 1))
}

# A pour of about 200 spheres onto an STL floor inside four planes: a few
# seconds of run, probed, checkpointed, with VTK output.
write_scenario() {  # dir, dt, end_time, extra [output] lines
  mkdir -p "$1"
  cat > "$1/floor.stl" <<'STL'
solid floor
  facet normal 0 0 1
    outer loop
      vertex -0.2 -0.2 0
      vertex 0.2 -0.2 0
      vertex 0.2 0.2 0
    endloop
  endfacet
  facet normal 0 0 1
    outer loop
      vertex -0.2 -0.2 0
      vertex 0.2 0.2 0
      vertex -0.2 0.2 0
    endloop
  endfacet
endsolid floor
STL
  cat > "$1/pour.toml" <<TOML
[run]
dt = $2
end_time = $3
gravity = [0.0, 0.0, -9.81]
probe_every = 1e-4
checkpoint_every = 0.05
allow_unstable_dt = true

[[material]]
name = "ore"
young = 6.25e10
poisson = 0.2
density = 2367.0

[[material]]
name = "steel"
young = 2.1e11
poisson = 0.29
density = 7860.0

[[interaction]]
materials = ["ore", "ore"]
normal = "hertz"
restitution = 0.5
friction = 0.5

[[interaction]]
materials = ["ore", "steel"]
normal = "hertz"
restitution = 0.5
friction = 0.5

[[sphere_block]]
material = "ore"
radius = 0.01
lattice = "hcp"
min = [-0.06, -0.06, 0.012]
max = [0.06, 0.06, 0.08]
gap = 1e-4

[[sphere]]
material = "ore"
radius = 0.01
position = [0.0, 0.0, 0.12]
probe = true

[[shell_mesh]]
name = "floor"
shape = "file"
file = "floor.stl"
material = "steel"
thickness = 0.002
rigid = true

[[plane]]
material = "steel"
point = [-0.1, 0.0, 0.0]
normal = [1.0, 0.0, 0.0]

[[plane]]
material = "steel"
point = [0.1, 0.0, 0.0]
normal = [-1.0, 0.0, 0.0]

[[plane]]
material = "steel"
point = [0.0, -0.1, 0.0]
normal = [0.0, 1.0, 0.0]

[[plane]]
material = "steel"
point = [0.0, 0.1, 0.0]
normal = [0.0, -1.0, 0.0]
$4
TOML
}

hash_of() { grep -o 'state_hash=[0-9a-f]*' "$1" | tail -1; }
# Every CSV in a folder ends with a newline and every row has the header's
# number of columns; prints the first offender.
whole_rows() {
  local f
  for f in "$1"/*.csv; do
    [ -s "$f" ] || continue
    [ "$(tail -c 1 "$f" | od -An -c | tr -d ' ')" = '\n' ] || { echo "$(basename "$f") ends mid-row"; return 1; }
    awk -F, 'NR == 1 { n = NF } NF != n { exit 1 }' "$f" || { echo "$(basename "$f") has a short row"; return 1; }
  done
}
wait_for() {  # file, seconds: until the file exists
  local i
  for ((i = 0; i < $2 * 20; ++i)); do [ -e "$1" ] && return 0; sleep 0.05; done
  return 1
}

dt=3e-6
write_scenario "$work/s" "$dt" 0.2 ""
scenario=$work/s/pour.toml

# The reference: the uninterrupted run, timed so that the kills below fall
# inside a run however fast this machine is.
ref_start=$(date +%s.%N)
"$gfem" run "$scenario" --out "$work/ref" --threads 2 > "$work/ref.out" 2> "$work/ref.err"
ref_seconds=$(awk -v a="$ref_start" -v b="$(date +%s.%N)" 'BEGIN { print b - a }')
reference=$(hash_of "$work/ref.out")
[ -n "$reference" ] || { echo "fault-check: the reference run failed:"; cat "$work/ref.err"; exit 1; }

# 1. SIGKILL mid-run (three times, at different moments: stdio would end a
# file mid-row at a buffer boundary), then --restart from the last checkpoint.
# The first checkpoint comes at a quarter of the run; the kills at 10, 25
# and 40 % of the reference's wall time after it.
rows_ok=whole
for fraction in 0.10 0.25 0.40; do
  delay=$(awk -v t="$ref_seconds" -v f="$fraction" 'BEGIN { printf "%.2f", t * f }')
  rm -rf "$work/k"
  "$gfem" run "$scenario" --out "$work/k" --threads 2 > "$work/k.out" 2>&1 &
  pid=$!
  wait_for "$work/k/checkpoint.gfem" 60; sleep "$delay"
  kill -9 "$pid" 2>/dev/null || rows_ok="the run ended before the kill after ${delay} s"; wait "$pid" 2>/dev/null
  problem=$(whole_rows "$work/k") || rows_ok="after ${delay} s: $problem"
done
"$gfem" run "$scenario" --out "$work/k" --threads 1 --restart "$work/k/checkpoint.gfem" > "$work/k2.out" 2>&1
resumed=$(hash_of "$work/k2.out")
if [ "$rows_ok" = whole ] && [ "$resumed" = "$reference" ] && whole_rows "$work/k" > /dev/null; then held=yes; else held=no; fi
record "kill -9 mid-run (x3), restart" "whole rows; restart ends on the reference state_hash" "rows $rows_ok; $resumed" $held

# 2. SIGHUP: a checkpoint and exit 129, then the same end state.
"$gfem" run "$scenario" --out "$work/h" --threads 2 > "$work/h.out" 2>&1 &
pid=$!
wait_for "$work/h/series.csv" 60; sleep 0.5
kill -HUP "$pid"; wait "$pid"; code=$?
"$gfem" run "$scenario" --out "$work/h" --threads 2 --restart "$work/h/checkpoint.gfem" > "$work/h2.out" 2>&1
resumed=$(hash_of "$work/h2.out")
stopped=$(grep -o 'stopped by signal [0-9]*' "$work/h.out")
if [ "$code" = 129 ] && [ -n "$stopped" ] && [ "$resumed" = "$reference" ]; then held=yes; else held=no; fi
record "SIGHUP mid-run, restart" "exit 129 after a checkpoint; reference state_hash" "exit $code, '${stopped:-no stop message}'; $resumed" $held

# 3. Two runs on one output folder at once.
"$gfem" run "$scenario" --out "$work/c" --threads 1 > "$work/c1.out" 2>&1 &
pid=$!
wait_for "$work/c/series.csv" 60
"$gfem" run "$scenario" --out "$work/c" --threads 1 > "$work/c2.out" 2>&1; code=$?
wait "$pid"; first=$?
first_hash=$(hash_of "$work/c1.out")
if [ "$code" = 1 ] && grep -q "$pid" "$work/c2.out" && [ "$first" = 0 ] && [ "$first_hash" = "$reference" ] &&
   cmp -s "$work/c/series.csv" "$work/ref/series.csv"; then held=yes; else held=no; fi
record "second run on a busy --out" "exit 1 naming the first's PID; the first unharmed" \
  "exit $code, $(grep -o 'PID [0-9]*' "$work/c2.out" | head -1); first exit $first, series.csv $(cmp -s "$work/c/series.csv" "$work/ref/series.csv" && echo identical || echo differs)" $held

# 4. A fresh run into a folder holding the user's files and an older run's output.
write_scenario "$work/v" "$dt" 0.003 $'[output]\nvtk_every = 0.001'
"$gfem" run "$work/v/pour.toml" --out "$work/vo" > /dev/null 2>&1
mkdir -p "$work/vo/vtk" "$work/vo/frames"
echo "my notes" > "$work/vo/vtk/notes.txt"; cp "$work/v/floor.stl" "$work/vo/vtk/mesh.stl"
echo "mine" > "$work/vo/frames/README"; echo "keep" > "$work/vo/particles_old.csv"
"$gfem" run "$work/v/pour.toml" --out "$work/vo" > /dev/null 2> "$work/vo.err"; code=$?
if [ "$code" = 0 ] && [ -f "$work/vo/vtk/notes.txt" ] && [ -f "$work/vo/vtk/mesh.stl" ] &&
   [ -f "$work/vo/frames/README" ] && [ -f "$work/vo/particles_old.csv" ]; then held=yes; else held=no; fi
record "fresh run over user files in vtk/, frames/" "the user's files kept, gfem's own replaced" \
  "exit $code; $(ls "$work/vo/vtk" | grep -vc '_0000') user files in vtk/ of 2" $held

# 5. --restart into a folder whose outputs belong to another run.
"$gfem" run "$scenario" --out "$work/o1" --until 0.051 > /dev/null 2>&1
"$gfem" run "$scenario" --out "$work/o2" --until 0.07 > /dev/null 2>&1
before=$(md5sum "$work/o2/series.csv")
"$gfem" run "$scenario" --out "$work/o2" --restart "$work/o1/checkpoint.gfem" > "$work/o.out" 2>&1; code=$?
if [ "$code" = 2 ] && [ "$before" = "$(md5sum "$work/o2/series.csv")" ]; then held=yes; else held=no; fi
record "restart with another run's checkpoint" "exit 2, the folder's CSV files untouched" \
  "exit $code; series.csv $([ "$before" = "$(md5sum "$work/o2/series.csv")" ] && echo untouched || echo changed)" $held

# 6. --restart after a mesh file the scenario reads has changed.
cp -r "$work/s" "$work/m"
"$gfem" run "$work/m/pour.toml" --out "$work/mo" --until 0.051 > /dev/null 2>&1
sed -i 's/vertex -0.2 0.2 0/vertex -0.2 0.21 0/' "$work/m/floor.stl"
"$gfem" run "$work/m/pour.toml" --out "$work/mo" --restart "$work/mo/checkpoint.gfem" > "$work/m.out" 2>&1; code=$?
if [ "$code" = 2 ] && grep -q "floor.stl" "$work/m.out"; then held=yes; else held=no; fi
record "restart after floor.stl changed" "exit 2 naming floor.stl" "exit $code: $(grep -m1 'floor.stl' "$work/m.out" | sed "s|$work/||g" | cut -c1-140 | tr '|' ' ')" $held

# 7. A full disk (a 1 MiB tmpfs; needs mount, as root).
mkdir -p "$work/full"
if mount -t tmpfs -o size=1m tmpfs "$work/full" 2>/dev/null; then
  mounted=$work/full
  write_scenario "$work/f" "$dt" 0.03 $'[output]\nvtk_every = 3e-5'
  "$gfem" run "$work/f/pour.toml" --out "$work/full/o" > "$work/f.out" 2>&1; code=$?
  named=$(grep -o "$work/full/o/[^ :]*" "$work/f.out" | head -1)
  if [ "$code" = 1 ] && [ -n "$named" ] && grep -qi "no space left" "$work/f.out"; then held=yes; else held=no; fi
  record "full disk during a run" "exit 1 naming the file and the cause" "exit $code: ${named#$work/full/} $(grep -oi 'no space left on device' "$work/f.out" | head -1)" $held
  umount "$work/full"; mounted=""
else
  record "full disk during a run" "exit 1 naming the file and the cause" "mount refused here" skipped
fi

# 8. A run that goes numerically wrong: exit 3, the last good state kept.
write_scenario "$work/u" 2e-4 0.1 ""
sed -i 's/^probe_every = .*/probe_every = 1e-3/' "$work/u/pour.toml"
"$gfem" run "$work/u/pour.toml" --out "$work/uo" > "$work/u.out" 2>&1; code=$?
"$gfem" run "$work/u/pour.toml" --out "$work/uo" --restart "$work/uo/checkpoint.gfem" --until 1e-9 > /dev/null 2>&1
readable=$?
if [ "$code" = 3 ] && [ -s "$work/uo/particles.csv" ] && [ -s "$work/uo/checkpoint.gfem" ] && [ "$readable" = 0 ] &&
   grep -q "sphere" "$work/u.out"; then held=yes; else held=no; fi
record "dt 20 times the Rayleigh step" "exit 3 naming what failed; checkpoint and particles.csv of the last good state" \
  "exit $code: $(grep -A1 'went wrong:' "$work/u.out" | tail -1 | cut -c1-110 | tr '|' ' ')...; checkpoint $([ "$readable" = 0 ] && echo reads || echo 'does not read')" $held

echo "| case | expected | observed | held |"
echo "|---|---|---|---|"
printf '%s\n' "${rows[@]}"
echo
echo "fault-check: $(( ${#rows[@]} - failures )) of ${#rows[@]} held ($(git -C "$here" rev-parse --short HEAD 2>/dev/null), $(date -u +%Y-%m-%d))"
[ "$failures" = 0 ]
