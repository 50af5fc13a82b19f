#!/usr/bin/env bash
# Collects seed inputs for every fuzz target into OUT/<target>/ from the repository's test data
# and Debian's assimp-testmodels (/usr/share/assimp/models), which are not committed here.
# PLY seeds are split by body format and lose their "ply" and "format" lines, as the PLY targets
# add those themselves. Files over 256 KiB are skipped: they slow fuzzing and add little.
# Usage: fuzz/gather-seeds.sh OUT
set -euo pipefail
out=${1:?usage: fuzz/gather-seeds.sh OUT}
repo=$(cd "$(dirname "$0")/.." && pwd)
assimp=/usr/share/assimp/models
rm -rf "$out"
for t in obj mtl ply_ascii ply_binary_little_endian ply_binary_big_endian stl gltf glb scene png texture vector image_size; do
  mkdir -p "$out/$t"
done

sources=("$repo/tests" "$repo/examples")
if [ -d "$assimp" ]; then sources+=("$assimp"); else echo "note: $assimp not found (apt install assimp-testmodels); fewer seeds" >&2; fi

while IFS= read -r -d '' f; do
  name=${f#/}
  name=${name//\//_}  # a unique, flat file name for the source path
  case "${f,,}" in
    *.obj) cp "$f" "$out/obj/$name" ;;
    *.mtl) cp "$f" "$out/mtl/$name" ;;
    *.stl) cp "$f" "$out/stl/$name" ;;
    *.json) cp "$f" "$out/scene/$name" ;;
    *.gltf) cp "$f" "$out/gltf/$name" ;;
    *.glb) tail -c +13 "$f" > "$out/glb/$name" ;;  # the target writes the 12-byte header
    *.png) cp "$f" "$out/png/$name"; cp "$f" "$out/texture/$name" ;;
    *.jpg | *.jpeg) cp "$f" "$out/texture/$name" ;;
    *.ply)
      format=$(sed -n '2{s/\r$//;p;q}' "$f" | awk '$1 == "format" {print $2}')
      case "$format" in
        ascii | binary_little_endian | binary_big_endian) tail -n +3 "$f" > "$out/ply_$format/$name" ;;
      esac ;;
  esac
done < <(find "${sources[@]}" -type f \( \( -size -257k \( -iname '*.obj' -o -iname '*.mtl' -o \
           -iname '*.stl' -o -iname '*.json' -o -iname '*.ply' -o -iname '*.gltf' -o -iname '*.glb' \) \) -o \( -size -65k \( -iname '*.png' -o -iname '*.jpg' -o -iname '*.jpeg' \) \) \) -print0)

for t in "$out"/*; do printf '%s: %s seeds\n' "$(basename "$t")" "$(ls "$t" | wc -l)"; done
