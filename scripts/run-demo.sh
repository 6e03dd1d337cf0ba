#!/usr/bin/env bash
# The main job on the default dataset: installs dependencies, builds, generates the synthetic
# room sequence, benchmarks the bundled algorithms on it and writes an HTML report.
# Usage: scripts/run-demo.sh [outdir]   (default: build/demo)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-build/demo}
export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=1
scripts/install-deps.sh --host-only
cmake --preset host >/dev/null
cmake --build --preset host -j "$(nproc)"
slamperf=build/host/bin/slamperf
mkdir -p "$out"
[ -f "$out/room.spseq" ] || "$slamperf" generate -o "$out/room.spseq" --frames 300
algos=()
for a in opencv-rgbd kfusion-cpp kfusion-opencl sparse-orb sparse-orb-opencl; do
  [ -f "build/host/plugins/lib$a.so" ] && algos+=(-a "$a")
done
# --overwrite: a second demo replaces the first one's results and report whole.
"$slamperf" run -i "$out/room.spseq" "${algos[@]}" -o "$out/run" --overwrite
if "$slamperf" --help | grep -q '^  report '; then
  "$slamperf" report "$out/run" -o "$out/report" --overwrite
  echo "report: $out/report/index.html"
fi
