#!/usr/bin/env bash
# Regenerates the SYNTHETIC example recordings with the program itself (the thesis's own
# recordings are not available). tests/cli/test_cli_recordings.cpp runs this into a scratch
# directory and checks that the committed files are what it makes.
#
#   resources/recordings/regenerate.sh build/release/app/cli/rollerrig-cli [output-dir]
set -euo pipefail
cli="${1:?usage: $0 path/to/rollerrig-cli [output-dir]}"
out="${2:-$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)}"
mkdir -p "$out"

# Table 2 speeds with K_w 455.2 and K_theta 350 lbf ft/rad (the vt-1989 preset); a 200 Hz record
# of 5 s, released at 0.5 s from the thesis's x = -0.011 ft; 0.002 in of noise per transducer.
seed=1
for speed in 14.18 19.85 25.53; do
  "$cli" synth-recording --preset vt-1989 --speed "$speed" --sample-rate 200 --duration 5 \
    --release 0.5 --noise 0.002 --seed "$seed" --csv "$out/synthetic-vt1989-${speed}fps.csv" >/dev/null
  seed=$((seed + 1))
done
# The processed-format example: the 19.85 ft/s recording through its import profile.
"$cli" convert "$out/synthetic-vt1989-19.85fps.csv" \
  --profile "$out/synthetic-vt1989-19.85fps.profile.json" \
  --csv "$out/synthetic-vt1989-19.85fps-processed.csv"
