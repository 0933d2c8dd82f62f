#!/bin/sh
# Makes the small test textures of ri/texture's tests in the folder given (nothing binary is
# committed): make_textures.sh OUTDIR. Needs oiiotool and maketx (openimageio-tools).
set -eu
out=${1:?usage: make_textures.sh OUTDIR}
mkdir -p "$out"
cd "$out"

# checker.tx: 8×8 RGB, squares of one texel, so any leak from a neighbour shows.
oiiotool --pattern checker:width=1:height=1:color1=1,0.5,0.25:color2=0,0.25,0.75 8x8 3 \
    -d float -o checker.exr
maketx checker.exr -o checker.tx

# blocks.tx: 64×64 one-channel, squares of 8 texels, 1 and 0, periodic: blur pulls a
# square's centre from 1 toward the mean 0.5 (with black wrap the border would pull lower).
oiiotool --pattern checker:width=8:height=8:color1=1:color2=0 64x64 1 -d float -o blocks.exr
maketx --wrap periodic blocks.exr -o blocks.tx

# latlong.tx: a 64×32 lat-long environment whose red channel ramps 0 → 1 across (s) and
# green 0 → 1 down (t), so a lookup tells where a direction landed. oiiotool's fill puts
# x / (W − 1) in pixel x, so between the outer texel centres red = (s·64 − ½) / 63 and
# green = (t·32 − ½) / 31.
oiiotool --pattern fill:left=0,0,0:right=1,0,0 64x32 3 --pattern fill:top=0,0,0:bottom=0,1,0 64x32 3 \
    --add -d float -o latlong.exr
maketx --envlatl latlong.exr -o latlong.tx

# depth.tx: a 32×32 shadow map of a light at world (0, 0, −1) looking down +z with a 90°
# perspective: worldtocamera translates z by 1, worldtoscreen = worldtocamera · (x, y, z, z).
# The left half of the map (screen x < 0) sees an occluder at camera depth 2 (world z = 1),
# the right half sees depth 1000.
oiiotool --pattern constant:color=2 16x32 1 -d float --pattern constant:color=1000 32x32 1 -d float \
    --paste +0+0 \
    --attrib:type=matrix worldtocamera 1,0,0,0,0,1,0,0,0,0,1,0,0,0,1,1 \
    --attrib:type=matrix worldtoscreen 1,0,0,0,0,1,0,0,0,0,1,1,0,0,1,1 \
    -o depth.exr
maketx --shadow depth.exr -o depth.tx

# nomatrix.exr: a depth image without the matrices (not usable as a shadow map).
oiiotool --pattern constant:color=1 4x4 1 -d float -o nomatrix.exr
