// The wireframe overlay: the mesh's triangle edges drawn over a frame's RGBA bytes, where the
// frame's own depth image shows them in front (the renderer's eye-space depth AOV): an edge
// hidden behind a surface is not drawn.
#pragma once

#include "phong/image/image.hpp"
#include "phong/mesh/mesh.hpp"
#include "phong/raster/render.hpp"

#include <cstdint>
#include <vector>

namespace phong::web {

// rgba: width x height pixels, top row first (the depth image's size). Each edge is walked a
// pixel at a time; a step is drawn where its eye depth is at most the depth drawn at its pixel
// or at a neighbour, plus 1% (the edges of a surface lie on it, and a pixel on a silhouette
// mixes the surface's depth with the background's 0).
void draw_wireframe(const TriangleMesh& mesh, const CameraView& camera, const Image& depth,
                    std::vector<std::uint8_t>& rgba);

}  // namespace phong::web
