#!/usr/bin/env bash
# Makes the small input images of the image-format pov-tests (formats.*) with
# Debian's POV-Ray 3.7.0.10, in every format POV-Ray writes: TGA, PPM, JPEG,
# OpenEXR (one plain, one with alpha and colours above 1).
# Usage: pov-tests/make-format-images.sh   (the images are committed)
set -euo pipefail
cd "$(dirname "$0")/scenes"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cat > "$tmp/plain.pov" <<'POV'
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0.5, 0.5, -1> look_at <0.5, 0.5, 0> right x up y }
plane { z, 0 pigment { gradient x color_map { [0 rgb <1,0,0>] [0.33 rgb <1,1,0>] [0.66 rgb <0,0.6,1>] [1 rgb <1,0,1>] } }
  finish { ambient 1 diffuse 0 } }
box { <0.1, 0.1, -0.1>, <0.5, 0.4, 0> pigment { checker rgb 0.1, rgb <0.9, 0.8, 0.2> scale 0.1 } finish { ambient 1 diffuse 0 } }
sphere { <0.75, 0.7, 0>, 0.2 pigment { rgb <0.2, 1, 0.4> } finish { ambient 1 diffuse 0 } }
POV
cat > "$tmp/hdr.pov" <<'POV'
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0.5, 0.5, -1> look_at <0.5, 0.5, 0> right x up y }
plane { z, 0 pigment { gradient x color_map { [0 rgb <1,0,0>] [1 rgb <0,0.4,1>] } } finish { ambient 1 diffuse 0 }
  clipped_by { box { <0,0,-1>, <0.6,0.8,1> } } }
box { <0.1, 0.1, -0.1>, <0.5, 0.4, 0> pigment { checker rgb 0.1, rgb <0.9, 0.8, 0.2> scale 0.1 } finish { ambient 1 diffuse 0 } }
sphere { <0.75, 0.7, -0.5>, 0.2 pigment { rgb <3, 1.5, 0.4> } finish { ambient 1 diffuse 0 } }
POV
for f in T:tga P:ppm E:exr J:jpg; do
  povray +I"$tmp/plain.pov" +O"formats.${f#*:}" +W40 +H30 -A -D +F"${f%%:*}" -GA >/dev/null 2>&1
done
povray +I"$tmp/hdr.pov" +Oformats_alpha.exr +W40 +H30 -A -D +FE +UA -GA >/dev/null 2>&1
