// The vertex stage's batches: how the vertices of a frame are cut into tasks for the workers,
// shared by the projection (transform.cpp) and the vertex lighting (light_vertices.cpp).
#pragma once

#include "parallel.hpp"

#include <algorithm>
#include <cstddef>
#include <utility>

namespace phong::raster {

// Batches of vertices: about 8 per worker, so that the workers finish together, of at most
// kVertexBatch (the size of a worker's arrays for the lighting kernel) and at least 1024.
inline constexpr int kVertexBatch = 4096, kSmallestVertexBatch = 1024;

// Batches of n vertices (their size, and how many): about 8 per worker.
inline std::pair<std::size_t, int> vertex_batches(std::size_t n, const WorkerPool& pool) {
  const std::size_t per_worker = 8 * std::size_t(pool.threads());
  const std::size_t batch_size =
      std::clamp((n + per_worker - 1) / per_worker, std::size_t(kSmallestVertexBatch),
                 std::size_t(kVertexBatch));
  return {batch_size, int((n + batch_size - 1) / batch_size)};
}

}  // namespace phong::raster
