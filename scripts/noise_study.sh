#!/usr/bin/env bash
# The reset floor's noise study: for each sigma, noisy samples of the paper plant (100 Hz,
# 60 s, scripts/noise_study.py) replayed through `ruio_design replay` with the reset floor off
# (0) and auto; prints ||e||_2 over 0-10 s and the steady RMS of ||e|| (t > 10 s), R-UIO vs
# C-UIO, the reset count and the resets the floor suppressed. Observers: "paper" = the paper's
# printed design (config/paper_example_observer.yaml), "tool" = `ruio_design design` on the
# paper plant with that sigma declared (--sample-rate=100 --noise-sigma=sigma, its default
# criterion: steady_rms when sigma > 0; --trials Monte Carlo trials per grid point, default 50;
# cached in DIR/design_s<sigma>_n<trials>.yaml).
#   scripts/noise_study.sh [--sigmas="0 0.01 0.05 0.2"] [--kappas="1"] [--seeds="1"]
#                          [--observers="paper tool"] [--trials=50] [--out=DIR]
# Needs a built workspace (./scripts/ruio build); ruio_design from build/devel.
set -eo pipefail
export PATH="/usr/bin:/bin:${PATH}"
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
SIGMAS="0 0.01 0.05 0.2" KAPPAS="1" SEEDS="1" OBSERVERS="paper tool" TRIALS=50 OUT="$REPO/build/noise_study"
for arg in "$@"; do
  case "$arg" in
    --sigmas=*) SIGMAS="${arg#*=}" ;;
    --kappas=*) KAPPAS="${arg#*=}" ;;
    --seeds=*) SEEDS="${arg#*=}" ;;
    --observers=*) OBSERVERS="${arg#*=}" ;;
    --trials=*) TRIALS="${arg#*=}" ;;
    --out=*) OUT="${arg#*=}" ;;
    *) sed -n '2,13p' "$0" >&2; exit 2 ;;
  esac
done
TOOL="$REPO/build/devel/lib/reset_uio/ruio_design"
[ -x "$TOOL" ] || { echo "noise_study: $TOOL not built (./scripts/ruio build)" >&2; exit 1; }
PAPER_OBS="$REPO/config/paper_example_observer.yaml"
PY="/usr/bin/python3 $REPO/scripts/noise_study.py"
mkdir -p "$OUT"

# The observer file of one (observer, sigma): the paper's, or the design tool's pick for sigma.
observer_file() {
  local which="$1" sigma="$2" file
  if [ "$which" = paper ]; then echo "$PAPER_OBS"; return; fi
  file="$OUT/design_s${sigma}_n${TRIALS}.yaml"
  if [ ! -s "$file" ]; then
    echo "noise_study: design for sigma $sigma ($TRIALS trials per point) ..." >&2
    "$TOOL" design "$REPO/config/paper_example_plant.yaml" -o "$file" --sample-rate=100 \
      --noise-sigma="$sigma" --trials="$TRIALS" --quiet >"$file.table.txt"
    grep '^chosen' "$file.table.txt" | sed 's/^/  /' >&2
  fi
  echo "$file"
}

printf '%-5s %-6s %-5s %-9s %-6s | %-9s %-9s %-7s | %-10s %-10s %-7s | %-7s %-6s\n' obs sigma seed floor kappa \
  "L2 R-UIO" "L2 C-UIO" "L2 gain" "RMS R-UIO" "RMS C-UIO" "ratio" resets suppr
for sigma in $SIGMAS; do
  for seed in $SEEDS; do
   base="$OUT/s${sigma}_seed${seed}"
   $PY generate "$PAPER_OBS" "$base.samples.csv" "$base.truth.csv" --sigma="$sigma" --seed="$seed"
   for which in $OBSERVERS; do
    OBS="$(observer_file "$which" "$sigma")"
    for setting in "0:1" $(for k in $KAPPAS; do echo "auto:$k"; done); do
      floor="${setting%%:*}" kappa="${setting#*:}"
      run="$base.${which}.floor${floor}_k${kappa}"
      "$TOOL" replay "$OBS" --samples="$base.samples.csv" --box-lower=-5,-5,10 --box-upper=-5,5,10 --xhat0=0,0,0 \
        --noise-sigma="$sigma" --reset-floor="$floor" --reset-floor-kappa="$kappa" \
        --csv="$run.csv" --json >"$run.json"
      $PY metrics "$base.truth.csv" "$run.csv" "$run.json" | /usr/bin/python3 -c '
import json, sys
m = json.loads(sys.stdin.read())
which, sigma, seed, floor, kappa = sys.argv[1:6]
gain = 100.0 * (m["cuio_l2_0_10"] - m["ruio_l2_0_10"]) / m["cuio_l2_0_10"]
ratio = m["ruio_rms_steady"] / m["cuio_rms_steady"] if m["cuio_rms_steady"] > 0 else float("nan")
label = floor if floor == "0" else "auto=%.3g" % m["floor"]
print("%-5s %-6s %-5s %-9s %-6s | %-9.4f %-9.4f %-6.1f%% | %-10.5f %-10.5f %-7.4f | %-7d %-6d" % (
    which, sigma, seed, label, kappa if floor != "0" else "-", m["ruio_l2_0_10"], m["cuio_l2_0_10"], gain,
    m["ruio_rms_steady"], m["cuio_rms_steady"], ratio, m["resets"], m["suppressed"]))' \
        "$which" "$sigma" "$seed" "$floor" "$kappa"
    done
   done
  done
done
