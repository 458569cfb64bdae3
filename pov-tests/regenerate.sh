#!/usr/bin/env bash
# Renders the reference images of pov-tests with Debian's POV-Ray 3.7.0.10.
# Usage: pov-tests/regenerate.sh [scene-name ...]   (default: every scene)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
cd "$here/scenes"
povray --version 2>&1 | grep -q "3.7.0.10" || { echo "needs POV-Ray 3.7.0.10 (apt-get install povray povray-includes)" >&2; exit 1; }
mkdir -p "$here/reference"
names=("$@")
if [ ${#names[@]} -eq 0 ]; then
  names=(); for f in *.pov; do names+=("${f%.pov}"); done
fi
for n in "${names[@]}"; do
  # Extra options a scene asks for on a "// render: ..." line among its first lines.
  extra=$(head -5 "$n.pov" | sed -n 's|^// render:||p')
  # The exact command line each reference is rendered with:
  # shellcheck disable=SC2086
  povray +I"$n.pov" +O"$here/reference/$n.png" +W160 +H120 -A -D +FN8 -GA \
    +L/usr/share/povray-3.7/include $extra >/dev/null 2>&1 || { echo "POV-Ray failed on $n" >&2; exit 1; }
  echo "$n"
done
