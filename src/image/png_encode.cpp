// PNG writing without libpng: the container is a few fixed chunks, and owning it lets the
// workers filter and deflate bands of rows at once, and keeps library messages off stderr.
#include "deflate_pieces.hpp"
#include "encoders.hpp"
#include "phong/math/srgb.hpp"
#include "workers.hpp"

#include <libdeflate.h>
#include <zlib.h>

#include <algorithm>
#include <atomic>
#include <cstring>
#include <memory>
#include <string>

namespace phong {

namespace {

std::uint16_t to_unorm16(float v) {
  float c = v > 0 ? v : 0;
  c = c < 1 ? c : 1;
  return std::uint16_t(c * 65535 + 0.5f);
}

// 8-bit rows: bands of about this many filtered bytes are compressed independently, small
// enough that two to many workers share a 1080p frame evenly, large enough that restarting the
// 32 KiB window costs under 1% of the file size (measured on the built-in scene). 16-bit rows
// are one band: libdeflate, which cannot continue a stream, deflates them in one call.
constexpr std::size_t kBandBytes = 256 * 1024;
// 8-bit rows by zlib's Z_RLE (matches at distance 1 only: the Up-filtered rows of a rendered
// frame are mostly runs of zeros); it makes the same stream at every level from 1 to 9, and
// memLevel 9 was slower for 0.1% smaller files than 8, zlib's default. 16-bit rows, whose noisy
// low bytes make runs rare, by libdeflate level 1 on one thread: less time end to end than zlib
// on two for files as small (docs/png-deflate.md has the figures).
constexpr int kEightBitZlibLevel = 1, kEightBitZlibMemLevel = 8;
constexpr int kSixteenBitLevel = 1;
// Every row uses the Up filter (PNG filter type 2): one subtraction per byte, which vectorises,
// where libpng's adaptive choice tries all five filters per row. Measured within 2% of the size
// of Paeth, the best single filter, on rendered frames.
constexpr std::uint8_t kFilterUp = 2;

void put_be32(std::uint8_t* out, std::uint32_t v) {
  out[0] = std::uint8_t(v >> 24);
  out[1] = std::uint8_t(v >> 16);
  out[2] = std::uint8_t(v >> 8);
  out[3] = std::uint8_t(v);
}

// The rows a PNG is made of: a float image's, converted to 8 or 16 bits, or an 8-bit image's.
struct RowSource {
  const Image* floats = nullptr;
  const Image8* bytes = nullptr;
  PngDepth depth = PngDepth::eight;
  int width = 0, height = 0;
  // The file's values: a float image is encoded so; an 8-bit image already is.
  ColorEncoding encoding = ColorEncoding::linear;
  // An RGBA file's alpha (its red channel), linear whatever the colour's encoding.
  const Image* alpha = nullptr;

  int channels() const { return alpha ? 4 : 3; }
  std::size_t sample_bytes() const { return depth == PngDepth::eight ? 1 : 2; }
  std::size_t row_bytes() const { return std::size_t(width) * channels() * sample_bytes(); }

  void row(int y, std::uint8_t* out) const {
    if (!alpha) return rgb_row(y, out);
    // The RGB row at the end of the RGBA one, then spread from the front (each pixel moves to a
    // place at or after its own, so no byte is overwritten before it is read).
    const std::size_t pixel = 3 * sample_bytes(), spread = 4 * sample_bytes();
    std::uint8_t* rgb = out + std::size_t(width) * sample_bytes();
    rgb_row(y, rgb);
    const Color* a = alpha->pixels.data() + std::size_t(y) * std::size_t(width);
    for (std::size_t x = 0; x < std::size_t(width); ++x) {
      std::memmove(out + x * spread, rgb + x * pixel, pixel);
      if (depth == PngDepth::eight) {
        to_unorm8(&a[x].r, out + x * spread + 3, 1);
      } else {
        const std::uint16_t v = to_unorm16(a[x].r);
        out[x * spread + 6] = std::uint8_t(v >> 8);
        out[x * spread + 7] = std::uint8_t(v & 0xff);
      }
    }
  }

  void rgb_row(int y, std::uint8_t* out) const {
    const std::size_t n = 3 * std::size_t(width);
    if (bytes) {
      std::memcpy(out, bytes->row(y), n);
      return;
    }
    static_assert(sizeof(Color) == 3 * sizeof(float));
    const float* in =
        reinterpret_cast<const float*>(floats->pixels.data() + std::size_t(y) * std::size_t(width));
    const bool srgb = encoding == ColorEncoding::srgb;
    if (depth == PngDepth::eight) {
      if (srgb)
        to_srgb8(in, out, n);
      else
        to_unorm8(in, out, n);
      return;
    }
    for (std::size_t i = 0; i < n; ++i) {
      std::uint16_t v = to_unorm16(srgb ? srgb_encode(in[i]) : in[i]);
      out[2 * i] = std::uint8_t(v >> 8);  // PNG stores 16-bit samples big-endian
      out[2 * i + 1] = std::uint8_t(v & 0xff);
    }
  }
};

// One band of rows, filtered and deflated into a complete IDAT chunk.
struct Band {
  int first_row = 0, rows = 0;
  std::vector<std::uint8_t> chunk;  // length, "IDAT", data, CRC
  std::uint32_t adler = 1;
  std::size_t raw_size = 0;
  bool ok = false;
};

// A worker's buffers, reused band after band: a fresh process pays for every page it first
// touches (about 12 us per 4 KiB page on this project's VM), so the deflate output, sized for the
// worst case, is made once per worker and each band keeps only its compressed bytes.
struct BandScratch {
  std::vector<std::uint8_t> raw, previous, current, chunk;
};

// A worker's deflate, made once and used for each band it takes: zlib for 8-bit rows,
// libdeflate for 16-bit ones (the one band).
class BandDeflater {
 public:
  explicit BandDeflater(PngDepth depth) : depth_(depth) {
    if (depth_ == PngDepth::sixteen) {
      compressor_.reset(libdeflate_alloc_compressor(kSixteenBitLevel));
      ready_ = compressor_ != nullptr;
    } else {
      ready_ = deflateInit2(&zlib_, kEightBitZlibLevel, Z_DEFLATED, -15, kEightBitZlibMemLevel,
                            Z_RLE) == Z_OK;
      zlib_open_ = ready_;
    }
  }
  ~BandDeflater() {
    if (zlib_open_) deflateEnd(&zlib_);
  }
  BandDeflater(const BandDeflater&) = delete;
  BandDeflater& operator=(const BandDeflater&) = delete;

  bool ready() const { return ready_; }
  bool deflate(std::span<const std::uint8_t> raw, deflate::PieceRole role,
               std::vector<std::uint8_t>& out, std::size_t keep_prefix) {
    if (depth_ == PngDepth::eight)
      return deflate::deflate_with_zlib(&zlib_, raw, role, out, keep_prefix);
    return role == deflate::PieceRole::last &&
           deflate::deflate_whole_with_libdeflate(compressor_.get(), raw, out, keep_prefix);
  }

 private:
  PngDepth depth_;
  std::unique_ptr<libdeflate_compressor, decltype(&libdeflate_free_compressor)> compressor_{
      nullptr, &libdeflate_free_compressor};
  z_stream zlib_{};
  bool zlib_open_ = false, ready_ = false;
};

void encode_band(BandDeflater& deflater, const RowSource& rows, Band& band, deflate::PieceRole role,
                 BandScratch& s) {
  std::size_t stride = rows.row_bytes();
  s.raw.resize((stride + 1) * std::size_t(band.rows));
  s.previous.assign(stride, 0);
  s.current.resize(stride);
  if (band.first_row > 0) rows.row(band.first_row - 1, s.previous.data());
  for (int r = 0; r < band.rows; ++r) {
    rows.row(band.first_row + r, s.current.data());
    std::uint8_t* out = s.raw.data() + std::size_t(r) * (stride + 1);
    out[0] = kFilterUp;
    const std::uint8_t* up = s.previous.data();
    const std::uint8_t* cur = s.current.data();
    for (std::size_t i = 0; i < stride; ++i) out[1 + i] = std::uint8_t(cur[i] - up[i]);
    std::swap(s.previous, s.current);
  }
  band.raw_size = s.raw.size();
  band.adler = deflate::adler32(1, s.raw);

  bool first = band.first_row == 0;
  std::size_t prefix = 8 + (first ? 2 : 0);
  std::vector<std::uint8_t>& chunk = s.chunk;
  chunk.resize(prefix);
  std::memcpy(chunk.data() + 4, "IDAT", 4);
  if (first) std::memcpy(chunk.data() + 8, deflate::kZlibHeader, 2);
  if (!deflater.deflate(s.raw, role, chunk, prefix)) return;
  put_be32(chunk.data(), std::uint32_t(chunk.size() - 8));
  std::uint32_t crc = deflate::crc32(0, std::span(chunk).subspan(4));
  band.chunk.resize(chunk.size() + 4);
  std::memcpy(band.chunk.data(), chunk.data(), chunk.size());
  put_be32(band.chunk.data() + chunk.size(), crc);
  band.ok = true;
}

void append_chunk(std::vector<std::uint8_t>& out, const char type[4],
                  std::span<const std::uint8_t> data) {
  std::size_t at = out.size();
  out.resize(at + 12 + data.size());
  put_be32(out.data() + at, std::uint32_t(data.size()));
  std::memcpy(out.data() + at + 4, type, 4);
  if (!data.empty()) std::memcpy(out.data() + at + 8, data.data(), data.size());
  std::uint32_t crc =
      deflate::crc32(0, std::span<const std::uint8_t>(out.data() + at + 4, 4 + data.size()));
  put_be32(out.data() + at + 8 + data.size(), crc);
}

Result<std::vector<std::uint8_t>> encode_rows(const RowSource& image, int threads) {
  const PngDepth depth = image.depth;
  if (image.width <= 0 || image.height <= 0) return Error{"cannot write an empty image as PNG"};
  std::size_t stride = image.row_bytes() + 1;
  int rows_per_band = depth == PngDepth::sixteen
                          ? image.height
                          : int(std::max<std::size_t>(1, (kBandBytes + stride - 1) / stride));
  std::vector<Band> bands((std::size_t(image.height) + std::size_t(rows_per_band) - 1) /
                          std::size_t(rows_per_band));
  for (std::size_t i = 0; i < bands.size(); ++i) {
    bands[i].first_row = int(i) * rows_per_band;
    bands[i].rows = std::min(rows_per_band, image.height - bands[i].first_row);
  }

  std::atomic<std::size_t> next_band{0};
  auto work = [&] {
    BandDeflater deflater(depth);
    if (!deflater.ready()) return;  // its bands stay not ok
    BandScratch scratch;
    for (std::size_t i; (i = next_band++) < bands.size();) {
      auto role = i + 1 == bands.size() ? deflate::PieceRole::last : deflate::PieceRole::middle;
      encode_band(deflater, image, bands[i], role, scratch);
    }
  };
  run_on_workers(std::min(encoder_threads(threads), int(bands.size())), work);
  for (const Band& band : bands)
    if (!band.ok) return Error{"PNG encoder: out of memory or internal error in deflate"};
  std::vector<std::uint8_t> out;
  std::size_t total = 8 + 25 + 13 + 16 + 44 + 16 + 12;
  for (const Band& band : bands) total += band.chunk.size();
  out.reserve(total);
  const std::uint8_t signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  out.insert(out.end(), signature, signature + 8);
  std::uint8_t header[13] = {};
  put_be32(header, std::uint32_t(image.width));
  put_be32(header + 4, std::uint32_t(image.height));
  header[8] = depth == PngDepth::eight ? 8 : 16;
  header[9] = image.alpha ? 6 : 2;  // truecolour RGB or RGBA; compression, filter, interlace 0
  append_chunk(out, "IHDR", header);
  if (image.encoding == ColorEncoding::srgb) {
    // The sRGB chunk (rendering intent perceptual), with the gAMA and cHRM values the PNG
    // specification (11.3.3.5) gives for it, for readers that know only those.
    const std::uint8_t intent[1] = {0};
    append_chunk(out, "sRGB", intent);
    std::uint8_t gamma[4];
    put_be32(gamma, 45455);
    append_chunk(out, "gAMA", gamma);
    const std::uint32_t chromaticities[8] = {31270, 32900, 64000, 33000, 30000, 60000, 15000, 6000};
    std::uint8_t chrm[32];
    for (int k = 0; k < 8; ++k) put_be32(chrm + 4 * k, chromaticities[k]);
    append_chunk(out, "cHRM", chrm);
  }
  std::uint32_t adler = bands[0].adler;
  for (const Band& band : bands) {
    out.insert(out.end(), band.chunk.begin(), band.chunk.end());
    if (&band != &bands[0]) adler = deflate::adler32_combine(adler, band.adler, band.raw_size);
  }
  std::uint8_t checksum[4];
  put_be32(checksum, adler);  // the zlib stream's trailer, in an IDAT of its own
  append_chunk(out, "IDAT", checksum);
  append_chunk(out, "IEND", {});
  return out;
}

}  // namespace

Result<std::vector<std::uint8_t>> encode_png(const Image& image, PngDepth depth, int threads,
                                             ColorEncoding encoding, const Image* alpha) {
  if (alpha && (alpha->width != image.width || alpha->height != image.height))
    return Error{"the alpha image is not the colour image's size"};
  return encode_rows({.floats = &image,
                      .depth = depth,
                      .width = image.width,
                      .height = image.height,
                      .encoding = encoding,
                      .alpha = alpha},
                     threads);
}

Result<std::vector<std::uint8_t>> encode_png(const Image8& image, int threads,
                                             ColorEncoding encoding, const Image* alpha) {
  if (alpha && (alpha->width != image.width || alpha->height != image.height))
    return Error{"the alpha image is not the colour image's size"};
  return encode_rows({.bytes = &image,
                      .width = image.width,
                      .height = image.height,
                      .encoding = encoding,
                      .alpha = alpha},
                     threads);
}

}  // namespace phong
