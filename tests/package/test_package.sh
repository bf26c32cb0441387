#!/usr/bin/env bash
# The package test: build the Debian package with CPack in the build folder, unpack it into a
# throw-away root, check its files and metadata, and run the installed programs there.
#   test_package.sh BUILD_DIR CPACK VERSION
set -euo pipefail
build=$1 cpack=$2 version=$3

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# The installed programs must find their data next to themselves, not through the environment
# or the source tree; nor may they touch the user's settings.
unset GAITSTUDIO_RESOURCES
export HOME=$work/home XDG_CONFIG_HOME=$work/home/.config XDG_DATA_HOME=$work/home/.local/share
export XDG_RUNTIME_DIR=$work/runtime
mkdir -p "$HOME" "$XDG_RUNTIME_DIR"
chmod 700 "$XDG_RUNTIME_DIR"

echo "== cpack"
rm -f "$build"/gaitstudio_"$version"_*.deb
(cd "$build" && "$cpack" -G DEB --config CPackConfig.cmake >"$work/cpack.log" 2>&1) ||
    { cat "$work/cpack.log"; fail "cpack"; }
debs=("$build"/gaitstudio_"$version"_*.deb)
if [ ${#debs[@]} -ne 1 ] || [ ! -s "${debs[0]}" ]; then
    fail "not one gaitstudio_${version}_*.deb in $build"
fi
deb=${debs[0]}
echo "$deb: $(du -k "$deb" | cut -f1) KiB"

echo "== control fields"
field() { dpkg-deb -f "$deb" "$1"; }
[ "$(field Package)" = gaitstudio ] || fail "Package: $(field Package)"
[ "$(field Version)" = "$version" ] || fail "Version: $(field Version)"
[ "$(field Section)" = science ] || fail "Section: $(field Section)"
[ -n "$(field Maintainer)" ] || fail "no Maintainer"
[ -n "$(field Description)" ] || fail "no Description"
depends=$(field Depends)
echo "Depends: $depends"
# From dpkg-shlibdeps (linked) and the explicit list (loaded at run time).
for dep in libc6 libqt6core6 libqt6gui6 libqt6widgets6 libqt6openglwidgets6 libode8 libosmesa6 \
    libegl-mesa0 libgl1-mesa-dri libqt6svg6; do
    grep -Eq "(^|, )$dep( |,|$)" <<<"$depends" || fail "Depends lacks $dep"
done

echo "== files"
root=$work/root
dpkg-deb -x "$deb" "$root"
share=$root/usr/share
# The desktop entry names the application id that the metainfo and the icon are named after.
desktops=("$share"/applications/*.desktop)
if [ ${#desktops[@]} -ne 1 ] || [ ! -f "${desktops[0]}" ]; then
    fail "not one desktop entry in /usr/share/applications"
fi
app_id=$(basename "${desktops[0]}" .desktop)
echo "application id: $app_id"
for f in usr/bin/gaitstudio usr/bin/gaitstudio-cli usr/bin/gaitstudio-robotd; do
    [ -x "$root/$f" ] || fail "$f missing or not executable"
    ! readelf -d "$root/$f" | grep -Eq 'R(UN)?PATH' || fail "$f has an RPATH"
done
for f in gaitstudio/robots/ragno-v1.json gaitstudio/gaits/hand-tripod.json gaitstudio/gaits/crawl.json \
    gaitstudio/examples/backlash-example/dataset.json \
    "applications/$app_id.desktop" "metainfo/$app_id.metainfo.xml" \
    "icons/hicolor/scalable/apps/$app_id.svg"; do
    [ -s "$share/$f" ] || fail "/usr/share/$f missing"
done
for p in gaitstudio gaitstudio-cli gaitstudio-robotd; do
    page=$share/man/man1/$p.1.gz
    gzip -t "$page" || fail "$page is not gzip"
    zcat "$page" | grep -q '^\.TH' || fail "$page is not a man page"
    zcat "$page" | grep -Eq -- '(\\-|-)(\\-|-)help' || fail "$page lacks the options"
done

desktop=$share/applications/$app_id.desktop
grep -qx 'Exec=gaitstudio %f' "$desktop" || fail "desktop entry: Exec"
grep -qx "Icon=$app_id" "$desktop" || fail "desktop entry: Icon"
desktop-file-validate "$desktop" || fail "desktop-file-validate"
grep -q '<svg' "$share/icons/hicolor/scalable/apps/$app_id.svg" || fail "icon is not SVG"
if command -v appstreamcli >/dev/null; then
    appstreamcli validate --no-net "$share/metainfo/$app_id.metainfo.xml" || fail "appstreamcli validate"
else
    echo "appstreamcli not installed: metainfo not validated"
fi

echo "== file associations"
mime=$share/mime/packages/$app_id.xml
[ -s "$mime" ] || fail "/usr/share/mime/packages/$app_id.xml missing"
types=$(sed -n 's/^MimeType=//p' "$desktop" | tr ';' ' ')
[ -n "$types" ] || fail "desktop entry: no MimeType"
for t in $types; do
    grep -q "<mime-type type=\"$t\">" "$mime" || fail "MIME XML does not declare $t"
    grep -q "<mediatype>$t</mediatype>" "$share/metainfo/$app_id.metainfo.xml" ||
        fail "metainfo does not list $t"
done
for t in application/x-gaitstudio-project application/x-gaitstudio-gait; do
    grep -qw "$t" <<<"$types" || fail "desktop entry lacks $t"
done
# shared-mime-info compiles it, and then knows a project by its name and a gait by its content.
mkdir -p "$work/mime/packages"
cp "$mime" "$work/mime/packages/"
update-mime-database "$work/mime" || fail "update-mime-database"
grep -q '^application/x-gaitstudio-project:\*\.gaitstudio$' "$work/mime/globs" ||
    fail "compiled globs lack *.gaitstudio"
grep -q 'gaitstudio-gait' "$work/mime/magic" || fail "compiled magic lacks the gait format"

echo "== subcommand man pages and bash completion"
[ -s "$share/man/man1/gaitstudio-cli-diagnose.1.gz" ] || fail "no gaitstudio-cli-diagnose.1.gz"
zcat "$share/man/man1/gaitstudio-cli-diagnose.1.gz" | grep -q -- 'channels' ||
    fail "gaitstudio-cli-diagnose.1 lacks --channels"
zcat "$share/man/man1/gaitstudio-cli-diagnose.1.gz" | grep -q '^\.TH GAITSTUDIO-CLI-DIAGNOSE' ||
    fail "gaitstudio-cli-diagnose.1 is not titled after the subcommand"
pages=$(ls "$share"/man/man1/gaitstudio-cli-*.1.gz | wc -l)
subs=$("$root/usr/bin/gaitstudio-cli" --list-subcommands | wc -l)
[ "$pages" -eq "$subs" ] || fail "$pages subcommand man pages for $subs subcommands"
echo "$pages subcommand man pages"
completion=$share/bash-completion/completions/gaitstudio-cli
[ -s "$completion" ] || fail "no bash completion"
bash -n "$completion" || fail "bash completion does not parse"
words=$(bash -c "source '$completion'; COMP_WORDS=(gaitstudio-cli diagnose --ch); COMP_CWORD=2;
    _gaitstudio_cli; echo \${COMPREPLY[*]}")
grep -qw -- '--channels' <<<"$words" || fail "completion of 'diagnose --ch': $words"

echo "== installed gaitstudio-cli on the installed data"
cd "$work"
cli=$root/usr/bin/gaitstudio-cli
gait=$share/gaitstudio/gaits/hand-tripod.json
# It reads the installed robot, not another copy: break that one and the simulation must fail.
robot=$share/gaitstudio/robots/ragno-v1.json
cp "$robot" "$work/robot.json"
echo '{' >"$robot"
if "$cli" simulate "$gait" --json >"$work/broken.json" 2>"$work/broken.err"; then
    fail "simulate succeeded with a broken installed robot file: it reads another copy"
fi
cp "$work/robot.json" "$robot"
"$cli" simulate "$gait" --json >"$work/sim.json" || { cat "$work/sim.json"; fail "simulate"; }
cat "$work/sim.json"
grep -Eq '"feasible": *true' "$work/sim.json" || fail "hand tripod not feasible"
speed=$(grep -Eo '"speed_mps": *[-0-9.eE+]+' "$work/sim.json" | grep -Eo '[-0-9.eE+]+$') ||
    fail "no speed_mps"
awk -v s="$speed" 'BEGIN { exit !(s > 0.05) }' || fail "speed_mps $speed"
"$root/usr/bin/gaitstudio-robotd" --help >/dev/null || fail "gaitstudio-robotd --help"

echo "== installed gaitstudio --screenshot"
QT_QPA_PLATFORM=offscreen "$root/usr/bin/gaitstudio" --screenshot "$work/out.png" ||
    fail "gaitstudio --screenshot"
[ -s "$work/out.png" ] || fail "empty screenshot"
[ "$(head -c 8 "$work/out.png" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] ||
    fail "screenshot is not a PNG"
echo "screenshot: $(du -k "$work/out.png" | cut -f1) KiB"
echo "package test passed"
