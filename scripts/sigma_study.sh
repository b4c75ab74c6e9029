#!/usr/bin/env bash
# The online noise estimate (noise_sigma: auto, doc/noise.md): for each rate, sigma and seed,
# noisy samples of the paper plant (60 s, scripts/noise_study.py) replayed through
# `ruio_design replay` with sigma declared exactly and with --noise-sigma=auto; prints the
# estimate (when valid, when within 10 % for good, at the end, mean over t > 30 s), the
# steady RMS of ||e|| (t > 10 s) and the resets of both runs.
#   scripts/sigma_study.sh [--rates="100 20"] [--sigmas="0 0.01 0.05 0.2"] [--seeds="1"]
#                          [--window=S] [--out=DIR]
# Needs a built workspace (./scripts/ruio build); ruio_design from build/devel.
set -eo pipefail
export PATH="/usr/bin:/bin:${PATH}"
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
RATES="100 20" SIGMAS="0 0.01 0.05 0.2" SEEDS="1" WINDOW="" OUT="$REPO/build/sigma_study"
for arg in "$@"; do
  case "$arg" in
    --rates=*) RATES="${arg#*=}" ;;
    --sigmas=*) SIGMAS="${arg#*=}" ;;
    --seeds=*) SEEDS="${arg#*=}" ;;
    --window=*) WINDOW="--noise-sigma-window=${arg#*=}" ;;
    --out=*) OUT="${arg#*=}" ;;
    *) sed -n '2,8p' "$0" >&2; exit 2 ;;
  esac
done
TOOL="$REPO/build/devel/lib/reset_uio/ruio_design"
[ -x "$TOOL" ] || { echo "sigma_study: $TOOL not built (./scripts/ruio build)" >&2; exit 1; }
OBS="$REPO/config/paper_example_observer.yaml"
PY="/usr/bin/python3 $REPO/scripts/noise_study.py"
mkdir -p "$OUT"
printf '%-5s %-6s %-4s | %-8s %-8s %-10s %-10s %-9s | %-10s %-10s %-7s | %-6s %-6s\n' rate sigma seed \
  t_valid t_10 "final" "mean>30s" "std>30s" "RMS decl" "RMS auto" ratio "resets" "auto"
for rate in $RATES; do
  for sigma in $SIGMAS; do
    for seed in $SEEDS; do
      base="$OUT/r${rate}_s${sigma}_seed${seed}"
      $PY generate "$OBS" "$base.samples.csv" "$base.truth.csv" --sigma="$sigma" --seed="$seed" --rate="$rate"
      # --xhat0=0,0,0: the paper's start (replay's default is from_output), as noise_study.sh
      common=(replay "$OBS" --samples="$base.samples.csv" --box-lower=-5,-5,10 --box-upper=-5,5,10 --xhat0=0,0,0 --json)
      "$TOOL" "${common[@]}" --noise-sigma="$sigma" --csv="$base.declared.csv" >"$base.declared.json"
      "$TOOL" "${common[@]}" --noise-sigma=auto $WINDOW --csv="$base.auto.csv" >"$base.auto.json"
      declared=$($PY metrics "$base.truth.csv" "$base.declared.csv" "$base.declared.json")
      auto=$($PY metrics "$base.truth.csv" "$base.auto.csv" "$base.auto.json")
      estimate=$($PY sigma "$base.auto.csv" --sigma="$sigma")
      /usr/bin/python3 -c '
import json, sys
rate, sigma, seed = sys.argv[1:4]
d, a, e = (json.loads(x) for x in sys.argv[4:7])
fmt = lambda v, f: "-" if v is None else f % v
ratio = a["ruio_rms_steady"] / d["ruio_rms_steady"] if d["ruio_rms_steady"] > 0 else float("nan")
print("%-5s %-6s %-4s | %-8s %-8s %-10.4g %-10.4g %-9.2g | %-10.5g %-10.5g %-7.4f | %-6d %-6d" % (
    rate, sigma, seed, fmt(e["t_valid"], "%.2f"), fmt(e.get("t_10"), "%.2f"), e["final"],
    e["mean_after_30"], e["std_after_30"], d["ruio_rms_steady"], a["ruio_rms_steady"], ratio,
    d["resets"], a["resets"]))' \
        "$rate" "$sigma" "$seed" "$declared" "$auto" "$estimate"
    done
  done
done
