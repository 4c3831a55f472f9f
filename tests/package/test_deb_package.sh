#!/usr/bin/env bash
# Builds the .deb with CPack, checks its metadata and contents, unpacks it into a temporary root
# and runs the installed CLI and a headless start of the installed GUI from there.
set -euo pipefail
build_dir="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

cd "$build_dir"
cpack -G DEB -B "$work/out" > "$work/cpack.log" 2>&1 || { cat "$work/cpack.log"; exit 1; }
deb="$(ls "$work"/out/*.deb)"
echo "package: $(basename "$deb")"

depends="$(dpkg-deb -f "$deb" Depends)"
echo "Depends: $depends"
for lib in libqt6widgets6 libstdc++6 qt6-qpa-plugins; do
  grep -q "$lib" <<<"$depends" || { echo "Depends lacks $lib"; exit 1; }
done

dpkg-deb -c "$deb" > "$work/contents"
for f in ./usr/bin/rollerrig ./usr/bin/rollerrig-cli ./usr/share/applications/rollerrig.desktop \
         ./usr/share/mime/packages/rollerrig.xml ./usr/share/icons/hicolor/scalable/apps/rollerrig.svg \
         ./usr/share/icons/hicolor/48x48/apps/rollerrig.png ./usr/share/man/man1/rollerrig-cli.1; do
  grep -q " $f" "$work/contents" || { echo "package lacks $f"; exit 1; }
done

root="$work/root"
dpkg-deb -x "$deb" "$root"
if command -v desktop-file-validate > /dev/null; then
  desktop-file-validate "$root/usr/share/applications/rollerrig.desktop"
fi
man -l "$root/usr/share/man/man1/rollerrig-cli.1" > "$work/man.txt" 2>/dev/null || true
grep -q "rollerrig-cli" "$work/man.txt" || { echo "man page does not render"; exit 1; }

export ASAN_OPTIONS=detect_leaks=0 RRW_RESOURCE_DIR="$root/usr/share/rollerrig"
"$root/usr/bin/rollerrig-cli" eig --speed 19.85 --json > "$work/eig.json"
grep -q '"hunting_mode"' "$work/eig.json"
QT_QPA_PLATFORM=offscreen "$root/usr/bin/rollerrig" --preset vt-1989 --screenshot "$work/shot.png"
test -s "$work/shot.png"
echo "installed CLI and GUI ran from $root"
