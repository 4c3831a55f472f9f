#!/usr/bin/env bash
# Keeps the user guide honest: every relative link and picture in README.md and docs/*.md points
# at a file that exists, every picture in docs/images/ is used, and every screenshot command the
# getting-started page shows is the one tools/make_docs.sh runs to take that picture.
set -euo pipefail
top="$1"
fail=0
complain() { echo "$*"; fail=1; }

for page in "$top/README.md" "$top"/docs/*.md; do
  dir="$(dirname "$page")"
  # Markdown links and images: ](target) with no scheme; anchors are dropped.
  while IFS= read -r target; do
    file="${target%%#*}"
    [ -z "$file" ] && continue
    [ -e "$dir/$file" ] || complain "$(basename "$page"): link to $target, which does not exist"
  done < <(grep -o '](\([^)]*\))' "$page" | sed 's/^](\(.*\))$/\1/' | grep -v '^[a-z]*:' || true)
done

for image in "$top"/docs/images/*.png; do
  name="$(basename "$image")"
  grep -q "images/$name" "$top/README.md" "$top"/docs/*.md || complain "docs/images/$name is not used"
done

# `rollerrig ARGS --screenshot NAME.png` in the guide must be `shoot NAME ARGS` in make_docs.sh
# (which adds --preset vt-1989 when the guide's line does not name a preset).
while IFS= read -r line; do
  name="$(sed -n 's/.*--screenshot \([^ ]*\)\.png.*/\1/p' <<<"$line")"
  args="$(sed -e 's/^`rollerrig *//' -e 's/ *--screenshot [^ ]*\.png`$//' -e 's/--preset vt-1989 *//' <<<"$line")"
  want="shoot $name${args:+ $args}"
  grep -qxF "$want" "$top/tools/make_docs.sh" ||
    complain "getting-started.md shows '$line' but tools/make_docs.sh has no line '$want'"
  [ -e "$top/docs/images/$name.png" ] || complain "docs/images/$name.png is missing"
done < <(grep '^`rollerrig .*--screenshot' "$top/docs/getting-started.md")

[ "$fail" -eq 0 ] && echo "docs: links, pictures and screenshot commands agree"
exit "$fail"
