#!/bin/sh
# Renders texsketch.svg to the PNG icons under hicolor/ (the desktop's icon
# theme sizes; the editor's window icon comes from them too). Run it after
# changing the SVG and commit the result: the build does not render icons.
# Needs rsvg-convert (Debian: librsvg2-bin).
set -eu
cd "$(dirname "$0")"
for size in 16 22 24 32 48 64 128 256 512; do
    dir=hicolor/${size}x${size}/apps
    mkdir -p "$dir"
    rsvg-convert --width "$size" --height "$size" --format png \
        --output "$dir/org.texsketch.TexSketch.png" texsketch.svg
done
