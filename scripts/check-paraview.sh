#!/usr/bin/env bash
# The real check of `cellbreak view`: writes the ParaView script of a finished pair (or run),
# installs Debian's ParaView, renders the script with pvbatch into a screenshot, checks the
# screenshot is not blank (the share of pixels that differ from the background, the corner
# pixel, must be at least MIN_SHARE) and prints its numbers, then restores the build's packages.
# Debian's paraview / python3-paraview conflict with python3-vtk9, and installing them removes
# libvtk9-dev: this script therefore ends, whatever happened, by removing ParaView and running
# scripts/install-deps.sh. It changes the machine's packages: do not run it while others build.
#
# Usage: scripts/check-paraview.sh PAIRDIR [SCREENSHOT.png]
#   CELLBREAK=path/to/cellbreak (default build/release/app/cellbreak, then build/nofem/...)
#   MIN_SHARE=0.02
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
pair="${1:?usage: check-paraview.sh PAIRDIR [SCREENSHOT.png]}"
shot="$(realpath -m "${2:-paraview-check.png}")"
min_share="${MIN_SHARE:-0.02}"
cellbreak="${CELLBREAK:-}"
if [ -z "$cellbreak" ]; then
  for c in "$here/build/release/app/cellbreak" "$here/build/nofem/app/cellbreak"; do
    if [ -x "$c" ]; then cellbreak="$c"; break; fi
  done
fi
[ -x "$cellbreak" ] || { echo "check-paraview: no cellbreak executable (set CELLBREAK)" >&2; exit 2; }

work="$(mktemp -d)"
# The script is written before ParaView replaces the VTK packages the executable was built with.
"$cellbreak" view "$pair" -o "$work/view.py"

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive

restore() {
  status=$?
  echo "check-paraview: restoring the build's packages"
  "${sudo_cmd[@]}" apt-get remove -y -q paraview python3-paraview || true
  bash "$here/scripts/install-deps.sh" > "$work/restore.log" 2>&1 ||
    { echo "check-paraview: install-deps.sh failed, see $work/restore.log" >&2; status=1; }
  exit "$status"
}
trap restore EXIT

"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends paraview python3-paraview xvfb xauth

# pvbatch renders offscreen where its build allows it; Debian's needs an X server: xvfb-run.
rm -f "$shot"
if ! pvbatch --force-offscreen-rendering "$work/view.py" "$shot" > "$work/pvbatch.log" 2>&1 ||
   [ ! -s "$shot" ]; then
  xvfb-run -a -s "-screen 0 1920x1080x24" pvbatch "$work/view.py" "$shot" > "$work/pvbatch.log" 2>&1
fi
[ -s "$shot" ] || { echo "check-paraview: pvbatch wrote no screenshot" >&2; cat "$work/pvbatch.log" >&2; exit 1; }

# The share of pixels that differ from the background (the corner pixel), with VTK's own
# PNG reader (ParaView's Python has it; no imaging package needed).
cat > "$work/share.py" <<'PY'
import sys
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.util.numpy_support import vtk_to_numpy
r = vtkPNGReader()
r.SetFileName(sys.argv[1])
r.Update()
img = r.GetOutput()
w, h, _ = img.GetDimensions()
px = vtk_to_numpy(img.GetPointData().GetScalars()).reshape(h, w, -1)[:, :, :3].astype(int)
background = px[0, 0]
differs = (abs(px - background).sum(axis=2) > 24)
print(f"{w} {h} {differs.mean():.4f}")
PY
# The last line only: ParaView may print its own messages first.
numbers="$(xvfb-run -a pvpython "$work/share.py" "$shot" 2>/dev/null || pvpython "$work/share.py" "$shot")"
read -r width height share <<< "$(printf '%s\n' "$numbers" | tail -n 1)"
bytes=$(stat -c %s "$shot")
echo "check-paraview: $shot: ${width}x${height} px, $bytes bytes, non-background share $share"
awk -v s="$share" -v m="$min_share" 'BEGIN { exit !(s >= m) }' ||
  { echo "check-paraview: the screenshot is blank (share $share < $min_share)" >&2; exit 1; }
echo "check-paraview: ok"
