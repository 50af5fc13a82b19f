#include "deflate_pieces.hpp"

#include <libdeflate.h>
#include <zlib.h>

namespace phong::deflate {

bool deflate_with_zlib(z_stream_s* z, std::span<const std::uint8_t> raw, PieceRole role,
                       std::vector<std::uint8_t>& out, std::size_t keep_prefix) {
  if (deflateReset(z) != Z_OK) return false;
  // deflateBound assumes Z_FINISH; a sync flush adds at most an empty stored block (5 bytes).
  const std::size_t bound = deflateBound(z, uLong(raw.size())) + 16;
  out.resize(keep_prefix + bound);
  z->next_in = const_cast<Bytef*>(raw.data());
  z->avail_in = uInt(raw.size());
  z->next_out = out.data() + keep_prefix;
  z->avail_out = uInt(bound);
  const int status = ::deflate(z, role == PieceRole::last ? Z_FINISH : Z_SYNC_FLUSH);
  const bool done =
      role == PieceRole::last ? status == Z_STREAM_END : status == Z_OK && z->avail_out > 0;
  if (!done || z->avail_in != 0) return false;
  out.resize(keep_prefix + (bound - z->avail_out));
  return true;
}

bool deflate_whole_with_libdeflate(libdeflate_compressor* compressor,
                                   std::span<const std::uint8_t> raw,
                                   std::vector<std::uint8_t>& out, std::size_t keep_prefix) {
  const std::size_t bound = libdeflate_deflate_compress_bound(compressor, raw.size());
  out.resize(keep_prefix + bound);
  const std::size_t size = libdeflate_deflate_compress(compressor, raw.data(), raw.size(),
                                                       out.data() + keep_prefix, bound);
  out.resize(keep_prefix + size);
  return size != 0;
}

std::uint32_t adler32(std::uint32_t adler, std::span<const std::uint8_t> data) {
  return libdeflate_adler32(adler, data.data(), data.size());
}

std::uint32_t adler32_combine(std::uint32_t adler_a, std::uint32_t adler_b, std::size_t size_b) {
  return std::uint32_t(::adler32_combine(adler_a, adler_b, z_off_t(size_b)));
}

std::uint32_t crc32(std::uint32_t crc, std::span<const std::uint8_t> data) {
  return libdeflate_crc32(crc, data.data(), data.size());
}

}  // namespace phong::deflate
