#!/usr/bin/env bash
# Installs the release build into a temporary prefix and runs the installed programs, checks the
# desktop entry, AppStream metadata and man pages, builds the Debian package with CPack and, as
# root, installs that package, starts both programs from it and removes it again.
#   scripts/package.sh [BUILD-DIR]      (default build/release, built already)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
xvfb=(xvfb-run -a -s "-screen 0 1280x1024x24")
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT

echo "== cmake --install into a temporary prefix"
cmake --install "$build" --prefix "$prefix" >/dev/null
example="$prefix/share/manipulator-studio/examples/thesis-plate.json"
"$prefix/bin/manipulator-cli" --version
"$prefix/bin/manipulator-cli" analyze "$example" --robot angular-3dof >/dev/null
"$prefix/bin/manipulator-studio" --version
"${xvfb[@]}" "$prefix/bin/manipulator-studio" "$example" --screenshot "$prefix/window.png"
test -s "$prefix/window.png"
desktop-file-validate "$prefix/share/applications/org.manipulatorstudio.ManipulatorStudio.desktop"
appstreamcli validate --no-net "$prefix/share/metainfo/org.manipulatorstudio.ManipulatorStudio.metainfo.xml"
for page in "$prefix"/share/man/man1/*.1; do
  # -ww: every warning; groff prints them to stderr, which must stay empty.
  test -z "$(groff -man -Tutf8 -ww -z "$page" 2>&1)" || { echo "$page: groff warnings"; exit 1; }
done
test -f "$prefix/share/icons/hicolor/scalable/apps/manipulator-studio.svg"
test -f "$prefix/share/doc/manipulator-studio/LICENSE"

echo "== Debian package"
rm -f "$build"/manipulator-studio_*.deb
(cd "$build" && cpack -G DEB >/dev/null)
deb=$(ls "$build"/manipulator-studio_*.deb)
dpkg-deb --field "$deb" Package Version Depends
if [ "$(id -u)" -eq 0 ] && ! dpkg-query -W -f='${Status}' manipulator-studio 2>/dev/null |
    grep -q "install ok installed"; then
  env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "./$deb" >/dev/null
  trap 'dpkg -r manipulator-studio >/dev/null; rm -rf "$prefix"' EXIT
  /usr/bin/manipulator-cli --version
  /usr/bin/manipulator-cli analyze /usr/share/manipulator-studio/examples/thesis-plate.json \
    --robot angular-3dof >/dev/null
  "${xvfb[@]}" /usr/bin/manipulator-studio /usr/share/manipulator-studio/examples/thesis-plate.json \
    --screenshot "$prefix/installed.png"
  test -s "$prefix/installed.png"
  echo "package: $deb installs and starts"
else
  echo "package: $deb built (installing it is tried only as root, when not installed already)"
fi
