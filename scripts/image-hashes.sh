#!/usr/bin/env bash
# Renders a fixed set of images with every SIMD target and prints one "target case hash" line
# each, the hash of the decoded pixels (oiiotool's SHA-1, so an encoder change does not show):
# run it before and after a change to the renderer that must not change its images, and diff
# the two outputs. The cases: the built-in scene in each shading at 1, 4, 16, 17 and 64
# samples (every resolve and coverage path), with the term images, in float, in 16 bits, under
# each rule set; the example scenes and models; the side-by-side benchmark's scenes at 1080p.
#   scripts/image-hashes.sh [BUILD_DIR] > hashes.txt
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
phong=$build/apps/phong/phong
bench=$build/bench/phong_llvmpipe_side_by_side
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# The SHA-1 of an image's pixels, as oiiotool (openimageio-tools) decodes them.
pixel_hash() { oiiotool --hash --info "$1" | sed -n 's/.*SHA-1: //p' | cut -c1-16; }

cases=()
for shading in flat gouraud phong; do
  for samples in 1 4 16 17 64; do
    cases+=("builtin_${shading}_${samples}|--shading $shading --samples $samples --size 320x180")
  done
  cases+=("builtin_${shading}_aovs|--shading $shading --samples 4 --size 320x180 --aov emissive,ambient,diffuse,specular,normal,depth")
  cases+=("builtin_${shading}_float.exr|--shading $shading --samples 1 --size 320x180")
  cases+=("builtin_${shading}_16bit|--shading $shading --samples 4 --size 320x180 --16bit")
  cases+=("builtin_${shading}_notes|--shading $shading --profile notes --specular phong --fresnel schlick --two-sided --cull none --size 320x180")
done
cases+=("cube_on_floor|examples/cube-on-floor.json --size 640x360")
cases+=("issue_example|examples/issue-example.json --size 640x360")
cases+=("two_materials|examples/two-materials.obj --size 400x300")
cases+=("bunny_phong|/usr/share/glmark2/models/bunny.obj --size 640x480 --shading phong --samples 4")
cases+=("bunny_flat|/usr/share/glmark2/models/bunny.obj --size 640x480 --shading flat")
cases+=("float_color_gouraud|/usr/share/assimp/models/PLY/float-color.ply --size 320x240 --shading gouraud --two-sided" )

for target in scalar sse4 avx2 avx512; do
  for entry in "${cases[@]}"; do
    name=${entry%%|*}
    args=${entry#*|}
    ext=png
    [[ $name == *.exr ]] && ext=exr && name=${name%.exr}
    out=$work/$target-$name.$ext
    # shellcheck disable=SC2086
    if ! PHONG_SIMD=$target "$phong" render -q $args --threads 2 -o "$out" 2>"$work/err"; then
      echo "$target $name failed: $(cat "$work/err")"
      continue
    fi
    for file in "$work/$target-$name"*; do
      echo "$target $(basename "$file" | sed "s/^$target-//") $(pixel_hash "$file")"
    done
    rm -f "$work/$target-$name"*
  done
  mkdir -p "$work/bench-$target"
  PHONG_SIMD=$target "$bench" --frames 1 --save "$work/bench-$target" > /dev/null
  for file in "$work/bench-$target"/*; do
    echo "$target bench/$(basename "$file") $(pixel_hash "$file")"
  done
done
