#!/usr/bin/env bash
# Rewrites the golden images from the current build (the cases of tests/render_cli_test.cpp's
# Golden test). Run after an intended change to the renderer, then open the images and check
# them before committing.
set -euo pipefail
cd "$(dirname "$0")/.."
phong=./build/apps/phong/phong
"$phong" render -q -o tests/golden/builtin_320x180.png --size 320x180
"$phong" render -q -o tests/golden/textured_primitives_320x180.png tests/scenes/textured_primitives.json
"$phong" render -q -o tests/golden/spider_320x240.png /usr/share/assimp/models/OBJ/spider.obj --size 320x240
gltf=/usr/share/assimp/models/glTF2
"$phong" render -q -o tests/golden/box_textured_glb_320x240.png "$gltf/BoxTextured-glTF-Binary/BoxTextured.glb" --size 320x240
"$phong" render -q -o tests/golden/two_cylinder_engine_320x240.png "$gltf/2CylinderEngine-glTF-Binary/2CylinderEngine.glb" --size 320x240
"$phong" render -q -o tests/golden/texture_transform_320x240.png "$gltf/textureTransform/TextureTransformTest.gltf" --view front --size 320x240
echo "wrote tests/golden/*.png: look at them before committing"
