#!/usr/bin/env bash
# Renders the PNG sizes of the application icon from its SVG (needs librsvg2-bin). The PNGs are
# committed so that the build needs no SVG renderer; rerun this after editing the SVG.
set -euo pipefail
cd "$(dirname "$0")/../resources/icons"
for s in 16 32 48 64 128 256; do rsvg-convert -w "$s" -h "$s" rollerrig.svg -o "rollerrig-$s.png"; done
