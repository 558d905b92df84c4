#!/usr/bin/env bash
# Time the elastic gate at water 1.25 mm to 0.4 s against SPHinXsys on this machine, the runs
# alternated (peer, FloeSPH at the peer's material, FloeSPH at the case's 12 MPa) so that the
# host's drift falls on all three alike (issue 15, target 1; docs/PERFORMANCE.md).
#
# Usage: scripts/peer-gate.sh SPHINXSYS_BIN [ROUNDS] [OUTDIR]
#   SPHINXSYS_BIN  SPHinXsys's test_2d_elastic_gate, built with its resolution read from the
#                  environment variable SPH_GATE_DIVISOR (global_resolution = Gate_width / it);
#                  how it was built: docs/PERFORMANCE.md, "The peer rebuilt on this host"
#   ROUNDS         rounds of the three runs (default 3: the medians of three)
#   OUTDIR         where the FloeSPH runs write (default /tmp/peer-gate)
# Needs build/release/floesph (scripts/setup.sh release) and both cores free. Prints each
# run's wall time and the medians; FloeSPH's own timers and Er_d are in OUTDIR/*/run.json and
# the runs' logs.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
peer="${1:?usage: scripts/peer-gate.sh SPHINXSYS_BIN [ROUNDS] [OUTDIR]}"
rounds="${2:-3}"
out="${3:-/tmp/peer-gate}"
floesph="$here/build/release/floesph"
[ -x "$peer" ] || { echo "peer-gate: $peer is not an executable" >&2; exit 2; }
[ -x "$floesph" ] || { echo "peer-gate: $floesph missing (run scripts/setup.sh release)" >&2; exit 2; }
case "$rounds" in '' | *[!0-9]* | 0) echo "peer-gate: ROUNDS must be a positive integer" >&2; exit 2 ;; esac
mkdir -p "$out"

# The opt-in levers of docs/PERFORMANCE.md, "The viscosity once per reference pair, and C_f 0.7",
# and "The δ-term's gradient from the mid-step force pass".
levers=(--fluid.cfl=0.7 --solid.cfl=0.6 --fluid.pair_loops=half --solid.pairs=reference
        --coupling.interface_stiffness=15 --coupling.spring_reaction=true
        --fluid.delta_gradient=mid_step)
gate=("$here/cases/elastic_gate/case.ini" --case.dx=0.00125 --solid.dx=0.000625 --threads 2
      --no-plots --no-progress "${levers[@]}")

median() { sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }

floesph_run() { # name, extra overrides...: prints the wall seconds of run.json
    local name="$1"; shift
    "$floesph" run "${gate[@]}" "$@" --output.dir="$out/$name" > "$out/$name.log" 2>&1 ||
        { echo "peer-gate: FloeSPH run $name failed ($out/$name.log)" >&2; exit 1; }
    /usr/bin/python3 -c "import json, sys; print(round(json.load(open(sys.argv[1]))['wall_seconds'], 1))" \
        "$out/$name/run.json"
}

: > "$out/peer.txt"; : > "$out/soft.txt"; : > "$out/hard.txt"
for k in $(seq 1 "$rounds"); do
    # SPHinXsys prints its own computation time ("Total wall time for computation: T seconds").
    # Its regression check after the timing fails at any resolution but its default one (its
    # reference data is at Gate_width / 2), so its exit code is not looked at.
    t=$(cd "$(dirname "$peer")" && SPH_GATE_DIVISOR=4 "$peer" --state_recording=0 2>&1 |
        sed -n 's/.*wall time for computation: *\([0-9.]*\).*/\1/p' | tail -n 1) || true
    [ -n "$t" ] || { echo "peer-gate: no computation time from $peer" >&2; exit 1; }
    echo "$t" >> "$out/peer.txt"
    s=$(floesph_run "soft_$k" --solid.E=7.8e6 --solid.nu=0.47); echo "$s" >> "$out/soft.txt"
    h=$(floesph_run "hard_$k"); echo "$h" >> "$out/hard.txt"
    printf 'round %s (%s UTC): SPHinXsys %.1f s, FloeSPH at its material %s s, at 12 MPa %s s\n' "$k" "$(date -u +%H:%M)" "$t" "$s" "$h"
done
mp=$(median < "$out/peer.txt"); ms=$(median < "$out/soft.txt"); mh=$(median < "$out/hard.txt")
ratio() { awk -v a="$1" -v b="$2" 'BEGIN {printf "%.2f", a / b}'; }
printf 'medians of %s rounds: SPHinXsys %.1f s; FloeSPH at its material %.1f s (%sx ahead), at 12 MPa %.1f s (the peer over it: %sx)\n' \
    "$rounds" "$mp" "$ms" "$(ratio "$mp" "$ms")" "$mh" "$(ratio "$mp" "$mh")"
