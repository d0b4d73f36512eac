#!/bin/bash
# Builds the Debian package and checks it as a user's machine sees it: installed with apt
# on a clean Debian 12 root (mmdebstrap, as ../shared/tools/cleanroom.sh makes it), where
#   - apt finds every dependency, and the programs find every library;
#   - texsketch-cli --version runs;
#   - the desktop entry and the AppStream metadata pass desktop-file-validate and
#     appstreamcli validate;
#   - xdg-mime knows demo.tsk as application/x-texsketch (by name and, renamed, by content)
#     and names the editor as its program;
#   - xdg-open demo.tsk, a double-click's path, starts the editor under Xvfb: its window
#     comes up with the project's name in its title and an icon, and shows a picture.
#
# Usage, from anywhere, as root (it mounts and chroots), with Debian's archive reachable:
#   packaging/test-deb.sh            (a few minutes; the apt output goes to the log)
# BUILD_DIR (default: build-deb, a Release build without the tests), JOBS and TEST_DISPLAY (the X
# display number inside the root, default: the first free one from 97) can be set.
# Log: /tmp/texsketch-test-deb.log. The package is left in BUILD_DIR.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${BUILD_DIR:-$here/build-deb}
log=/tmp/texsketch-test-deb.log
tarball=/tmp/cleanroom-bookworm.tar # shared with cleanroom.sh: the same minimal root
: > "$log"

fail() { echo "FAIL $*"; echo "(log: $log)"; exit 1; }
step() { echo "== $*"; echo "== $*" >> "$log"; }

[ "$(id -u)" -eq 0 ] || fail "run as root: the clean root is mounted and entered with chroot"

step "build the package in $build_dir"
"$here/packaging/dev.sh" deps >> "$log" 2>&1 || fail "installing the build's packages"
cmake -S "$here" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DTEXSKETCH_BUILD_TESTS=OFF -DTEXSKETCH_BUILD_BENCHMARKS=OFF >> "$log" 2>&1 || fail "configure"
cmake --build "$build_dir" -j "${JOBS:-$(nproc)}" >> "$log" 2>&1 || fail "build"
rm -f "$build_dir"/texsketch_*.deb
(cd "$build_dir" && cpack -G DEB) >> "$log" 2>&1 || fail "cpack -G DEB"
deb=$(ls "$build_dir"/texsketch_*.deb)
echo "$(basename "$deb"): $(du -k "$deb" | cut -f1) KiB"
dpkg-deb --field "$deb" Depends | sed 's/^/Depends: /'

step "make a clean Debian 12 root"
if [ ! -f "$tarball" ]; then
    command -v mmdebstrap > /dev/null || DEBIAN_FRONTEND=noninteractive \
        apt-get install -y -qq --no-install-recommends mmdebstrap >> "$log" 2>&1
    mmdebstrap --variant=apt --include=ca-certificates,git,xz-utils bookworm "$tarball" \
        /etc/apt/sources.list.d/debian.sources >> "$log" 2>&1 || fail "mmdebstrap"
fi
root=$(mktemp -d /tmp/texsketch-deb-root.XXXX)
cleanup() {
    umount -l "$root/tmp" "$root/dev" "$root/proc" 2> /dev/null || true
    rm -rf --one-file-system "$root"
}
trap cleanup EXIT
tar -xf "$tarball" -C "$root" || fail "untar the root"
cp /etc/resolv.conf /etc/hosts "$root/etc/" 2> /dev/null || true
mkdir -p "$root/work"
cp "$deb" "$root/work/"
cp "$here/resources/demo/demo.tsk" "$root/work/demo.tsk"
mount -t proc proc "$root/proc" && mount --rbind /dev "$root/dev" && mount -t tmpfs tmpfs "$root/tmp" \
    || fail "mounts"

# The root shares the machine's network namespace, so an X server inside it takes the
# machine's abstract socket for its display: take a number nobody uses.
display=${TEST_DISPLAY:-}
if [ -z "$display" ]; then
    display=97
    while [ -e "/tmp/.X$display-lock" ] || grep -q "X11-unix/X$display\$" /proc/net/unix; do
        display=$((display + 1))
    done
fi

cat > "$root/work/check.sh" << 'EOF'
#!/bin/bash
# Runs inside the clean root. Each check prints "ok ..." or stops with "FAIL ...".
set -u
deb=$1 display=$2
export DEBIAN_FRONTEND=noninteractive
fail() { echo "FAIL $*"; exit 1; }
quiet() { "$@" >> /work/apt.log 2>&1; }

quiet apt-get update || fail "apt-get update"
# What every desktop has: the MIME database and the desktop entries' cache, so the
# package's files go through their triggers as they would on a user's machine.
quiet apt-get install -y --no-install-recommends shared-mime-info desktop-file-utils \
    || fail "installing shared-mime-info and desktop-file-utils"

quiet apt-get install -y --no-install-recommends "/work/$deb" || fail "apt-get install $deb: $(tail -n 3 /work/apt.log)"
echo "ok apt-get install ./$deb (its Depends only, no Recommends)"
missing=$(ldd /usr/bin/texsketch /usr/bin/texsketch-cli | grep "not found")
[ -z "$missing" ] || fail "libraries not found: $missing"
echo "ok every library the two programs link is installed"
version=$(texsketch-cli --version) || fail "texsketch-cli --version"
echo "ok texsketch-cli --version: $version"
info=$(texsketch-cli info /work/demo.tsk) || fail "texsketch-cli info demo.tsk"
echo "ok texsketch-cli info demo.tsk: $(echo "$info" | tr -d ' \n' | cut -c1-70)..."

for size in 16x16 22x22 24x24 32x32 48x48 64x64 128x128 256x256 512x512 scalable; do
    ls /usr/share/icons/hicolor/$size/apps/org.texsketch.TexSketch.* > /dev/null 2>&1 \
        || fail "no $size icon"
done
echo "ok icons in hicolor at 16 to 512 px and scalable"

out=$(desktop-file-validate /usr/share/applications/org.texsketch.TexSketch.desktop 2>&1) \
    && [ -z "$out" ] || fail "desktop-file-validate: $out"
echo "ok desktop-file-validate: no errors, no warnings"

quiet apt-get install -y --no-install-recommends appstream xdg-utils libfile-mimeinfo-perl \
    xvfb xauth xdotool x11-utils imagemagick || fail "installing the checking tools"
out=$(appstreamcli validate --no-net /usr/share/metainfo/org.texsketch.TexSketch.metainfo.xml 2>&1) \
    || fail "appstreamcli validate: $out"
echo "ok appstreamcli validate --no-net: $(echo "$out" | tail -n 1)"

type=$(xdg-mime query filetype /work/demo.tsk)
[ "$type" = application/x-texsketch ] || fail "xdg-mime query filetype demo.tsk: $type"
echo "ok xdg-mime query filetype demo.tsk: $type"
cp /work/demo.tsk /work/project-without-extension
type=$(xdg-mime query filetype /work/project-without-extension)
[ "$type" = application/x-texsketch ] || fail "by content: $type"
echo "ok the same file without its extension (by its content): $type"
app=$(xdg-mime query default application/x-texsketch)
[ "$app" = org.texsketch.TexSketch.desktop ] || fail "xdg-mime query default: '$app'"
echo "ok xdg-mime query default application/x-texsketch: $app"

export LANG=C.UTF-8 HOME=/tmp/home DISPLAY=:$display
mkdir -p "$HOME"
Xvfb "$DISPLAY" -screen 0 1600x1000x24 -nolisten tcp > /work/xvfb.log 2>&1 &
xvfb=$!
for _ in $(seq 50); do [ -e "/tmp/.X11-unix/X$display" ] && break; sleep 0.2; done
[ -e "/tmp/.X11-unix/X$display" ] || fail "Xvfb did not start: $(tail -n 2 /work/xvfb.log)"
# What a file manager does on a double-click.
xdg-open /work/demo.tsk > /work/editor.log 2>&1 &
opener=$!
window=
for _ in $(seq 60); do
    window=$(xdotool search --name "^demo.tsk — TexSketch$" 2> /dev/null | head -n 1)
    [ -n "$window" ] && break
    sleep 0.5
done
[ -n "$window" ] || { kill "$xvfb"; fail "no editor window with demo.tsk: $(tail -n 3 /work/editor.log)"; }
editor=$(xdotool getwindowpid "$window")
sleep 3 # let it draw the project
[ "$(readlink "/proc/$editor/exe")" = /usr/bin/texsketch ] && kill -0 "$editor" \
    || { kill "$xvfb"; fail "the window's process is not the installed editor"; }
echo "ok xdg-open demo.tsk: /usr/bin/texsketch (pid $editor) shows the window '$(xdotool getwindowname "$window")'"
icon=$(xprop -id "$window" _NET_WM_ICON | head -n 1)
case "$icon" in *"Icon ("*) ;; *) kill "$editor" "$xvfb"; fail "the window has no icon: $icon" ;; esac
echo "ok the window has its icon (_NET_WM_ICON: $(xprop -id "$window" _NET_WM_ICON | grep -o 'Icon ([0-9]* x [0-9]*)' | tr '\n' ' '))"
import -window root /work/screen.png
colours=$(convert /work/screen.png -format %k info:)
kill "$editor"; wait "$opener" 2> /dev/null
kill "$xvfb"; wait "$xvfb" 2> /dev/null
[ "$colours" -gt 200 ] || fail "the screen looks blank: $colours colours"
echo "ok the screen shows the editor ($colours colours; the screenshot is left in the build directory)"
EOF
chmod +x "$root/work/check.sh"

step "install and check it in the root (display :$display)"
set +e
chroot "$root" /usr/bin/env -i PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
    HOME=/root LANG=C.UTF-8 /work/check.sh "$(basename "$deb")" "$display" | tee -a "$log"
rc=${PIPESTATUS[0]}
set -e
cat "$root/work/apt.log" >> "$log" 2> /dev/null || true
cp "$root/work/screen.png" "$build_dir/test-deb-screen.png" 2> /dev/null || true
[ "$rc" -eq 0 ] || fail "the package on a clean Debian 12 (rc=$rc)"
echo "PASS $(basename "$deb") installs and works on a clean Debian 12"
