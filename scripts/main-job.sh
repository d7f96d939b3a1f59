#!/usr/bin/env bash
# The main job on the built-in default: installs, builds, then runs the pipeline on a generated
# material and writes its images and reports into out/:
#   out/leather/            the generated BTF (81 x 81 PNGs), generator.json, contact_sheet.png
#   out/leather.exr         the compressed BTF (C = 5), out/compress-report.json
#   out/leather-*.png       decompressed images at a sampled direction pair
#   out/leather-tiles.exr   the Wang-tile set, out/synthesis-report.json, atlas/seams/preview PNGs
#   out/leather-tiled.exr   a 256² tiling materialised as a compressed BTF, one image of it as PNG
#   out/leather-torus.png   the tile set rendered on the built-in torus under two lights
#   out/leather-sphere.exr  the compressed BTF on a sphere, linear HDR
#   out/vase.glb            a procedural vase written as glTF by the project itself
#   out/leather-vase.png    the tile set on the vase with render's defaults (framed, lit from the
#                           camera's side, grey background), out/vase-render.json its report
#   out/sky.exr, out/studio.exr  the project's procedural environments (vkbtf generate-env)
#   out/leather-sphere-sky.png, out/leather-sphere-studio.png  the tile set on a sphere lit by each
#   out/summary.txt         what `vkbtf info` says of the compressed file
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
if [[ -z "${VK_DRIVER_FILES:-}" && -z "$(ls /usr/share/vulkan/icd.d/ 2>/dev/null | grep -v lvp)" ]]; then
  export VK_DRIVER_FILES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json
fi
vkbtf=./build/samples/vkbtf
mkdir -p out
$vkbtf generate --material leather --size 128 --seed 1 --out out/leather
$vkbtf compress out/leather --components 5 --out out/leather.exr --report out/compress-report.json
$vkbtf decompress out/leather.exr --view 45,0 --light 60,180 --out out/leather-decompressed-v45-0-l60-180.png
$vkbtf synthesize out/leather.exr --out out/leather-tiles.exr --report out/synthesis-report.json
$vkbtf tile out/leather-tiles.exr --size 256x256 --out out/leather-tiled.exr
$vkbtf decompress out/leather-tiled.exr --view 45,0 --light 60,180 --out out/leather-tiled-v45-0-l60-180.png
$vkbtf render --material out/leather-tiles.exr --mesh builtin:torus --size 640x480 --camera 30,35,4 \
  --light dir:40,50,3 --light point:-2,2,1.5,6 --uv-scale 2 --out out/leather-torus.png
$vkbtf render --material out/leather.exr --mesh builtin:sphere --size 256x256 --light dir:120,20,3 \
  --out out/leather-sphere.exr
$vkbtf generate-mesh --out out/vase.glb
$vkbtf render --material out/leather-tiles.exr --mesh out/vase.glb --size 480x640 --report out/vase-render.json \
  --out out/leather-vase.png
$vkbtf generate-env --kind sky --width 512 --out out/sky.exr
$vkbtf generate-env --kind studio --width 512 --out out/studio.exr
for env in sky studio; do
  $vkbtf render --material out/leather-tiles.exr --mesh builtin:sphere --size 384x384 --uv-scale 2 \
    --env out/$env.exr --tone-map reinhard --out out/leather-sphere-$env.png
done
$vkbtf info out/leather.exr | tee out/summary.txt
echo "main job: wrote the generated, compressed, synthesized, tiled and rendered leather into out/"
