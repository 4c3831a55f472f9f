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

# Desktop integration as a file manager sees it (GLib's gio reads the same shared-mime-info and
# desktop-file databases): the package's MIME glob names a .rrp.json file, the desktop entry is
# its default application, and opening the file starts the installed GUI with it (`rollerrig %f`).
update-mime-database "$root/usr/share/mime" > /dev/null
update-desktop-database "$root/usr/share/applications"
export XDG_DATA_DIRS="$root/usr/share:/usr/share" XDG_DATA_HOME="$work/xdg-data"
export XDG_CONFIG_HOME="$work/xdg-config" XDG_RUNTIME_DIR="$work/xdg-runtime"
# GLib lists only entries whose Exec program is on PATH, as it is after a real install.
export PATH="$root/usr/bin:$PATH"
mkdir -p "$XDG_DATA_HOME" "$XDG_CONFIG_HOME" "$XDG_RUNTIME_DIR" && chmod 700 "$XDG_RUNTIME_DIR"
"$root/usr/bin/rollerrig-cli" params --preset vt-1989-yaw0-warp227.6 --save "$work/setup.rrp.json" > /dev/null
type="$(gio info -a standard::content-type "$work/setup.rrp.json" | sed -n 's/.*content-type: //p')"
echo "content type of setup.rrp.json: $type"
[ "$type" = "application/x-rollerrig-params+json" ] || { echo "the MIME glob does not match"; exit 1; }
# Captured first: `gio ... | grep -q` under pipefail fails when grep's early exit breaks the pipe.
handlers="$(gio mime application/x-rollerrig-params+json)"
grep -q "Default application.*rollerrig.desktop" <<<"$handlers" ||
  { echo "$handlers"; echo "rollerrig.desktop is not the default"; exit 1; }
if [ -n "${DISPLAY:-}" ]; then
  # The double-click: gio launches the entry's Exec line.
  gio open "$work/setup.rrp.json"
  for _ in $(seq 1 100); do
    pgrep -f "rollerrig $work/setup.rrp.json" > /dev/null && break
    sleep 0.1
  done
  pgrep -af "rollerrig $work/setup.rrp.json" || { echo "opening the file did not start rollerrig"; exit 1; }
  pkill -f "rollerrig $work/setup.rrp.json"
else
  echo "no DISPLAY: the double-click launch was not tried"
fi
echo "installed CLI and GUI ran from $root"
