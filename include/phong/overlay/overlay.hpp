// Overlays drawn over a finished 8-bit frame: the mesh's edges (where the frame's own depth shows
// them in front) and an axes gizmo (the world's x, y and z as the camera turns them). Pixels
// are bytes as the files and the page hold them: top row first, the colour already encoded.
#pragma once

#include "phong/image/image.hpp"
#include "phong/mesh/mesh.hpp"
#include "phong/raster/render.hpp"

#include <cstdint>

namespace phong {

// width x height pixels of `channels` bytes each (3: RGB, the command line's Image8; 4: RGBA,
// the page's canvas), top row first; only the first three bytes of a pixel are drawn on.
struct PixelBytes {
  std::uint8_t* data = nullptr;
  int width = 0, height = 0, channels = 3;
};

// The mesh's triangle edges (world space, as the frame drew them) over pixels, the size of
// depth (the renderer's eye-space depth AOV). Each edge is walked a pixel at a time; a step is
// drawn where its eye depth is at most the depth drawn at its pixel or a neighbour's, plus 1%
// (the edges of a surface lie on it, and a pixel on a silhouette mixes the surface's depth
// with the background's 0): an edge hidden behind a surface is not drawn. Blended half and
// half with a light cyan, so the shading stays readable under it.
void draw_wireframe(const TriangleMesh& mesh, const CameraView& camera, const Image& depth,
                    PixelBytes pixels);

// The world's axes as the camera sees them, from a point in the lower-left corner: x red,
// y green, z blue (the usual convention), each as long as a tenth of the image's smaller side
// (12 to 60 pixels) when it lies across the view and shorter as it turns towards or away from
// the eye; the axis nearest the eye drawn last. Drawn opaque, with no depth test: a gizmo, not
// part of the scene.
void draw_axes(const CameraView& camera, PixelBytes pixels);

}  // namespace phong
