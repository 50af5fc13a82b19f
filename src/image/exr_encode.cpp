// OpenEXR writing without OpenEXR: a single-part scan-line file is a header of a few fixed
// attributes, a table of chunk offsets and the chunks, and owning it lets the workers compress
// chunks with libdeflate (OpenEXR's zlib took three quarters of a 1080p render's CPU time) and
// keeps the library, and its start-up cost, out of the command line. The layout is the one
// OpenEXR's documentation gives ("OpenEXR File Layout"); the tests read it back with OpenEXR.
#include "encoders.hpp"
#include "exr_zip.hpp"
#include "workers.hpp"

#include <libdeflate.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <condition_variable>
#include <cstring>
#include <limits>
#include <memory>
#include <mutex>
#include <new>
#include <optional>
#include <span>
#include <string_view>

namespace phong {

namespace {

static_assert(std::endian::native == std::endian::little,
              "EXR is little-endian, written by memcpy");

// ZIP_COMPRESSION's chunk height: fixed by the format, a reader knows it from the compression.
constexpr int kLinesPerChunk = 16;
// libdeflate's level: 1 makes files a few percent larger than OpenEXR's own zlib in clearly less
// time than the higher levels, which gain under a tenth of a percent beyond level 2
// (docs/performance.md, "The EXR encoder").
constexpr int kZipLevel = 1;
constexpr std::uint8_t kZipCompression = 3;
// OpenEXR's pixel types: both 4 bytes a value.
constexpr std::int32_t kPixelTypeUint = 0;
constexpr std::int32_t kPixelTypeFloat = 2;
constexpr std::uint8_t kIncreasingY = 0;
// A channel as the file lists it; its values are 4 bytes each, from `offset` in each pixel.
struct Channel {
  const char* name;
  std::int32_t pixel_type;
  std::size_t offset;
};
// The two kinds of image a file is made from: the colour's three float channels in the order
// the file keeps them (alphabetical), or an id image's one.
constexpr Channel kColorChannels[3] = {{"B", kPixelTypeFloat, offsetof(Color, b)},
                                       {"G", kPixelTypeFloat, offsetof(Color, g)},
                                       {"R", kPixelTypeFloat, offsetof(Color, r)}};
constexpr Channel kIdChannels[1] = {{"id", kPixelTypeUint, 0}};
// A colour with its alpha (WriteOptions::alpha), gathered into one pixel for the chunks.
struct ColorAlpha {
  float r, g, b, a;
};
constexpr Channel kColorAlphaChannels[4] = {{"A", kPixelTypeFloat, offsetof(ColorAlpha, a)},
                                            {"B", kPixelTypeFloat, offsetof(ColorAlpha, b)},
                                            {"G", kPixelTypeFloat, offsetof(ColorAlpha, g)},
                                            {"R", kPixelTypeFloat, offsetof(ColorAlpha, r)}};
enum class Layout { color, id, color_alpha };

std::span<const Channel> channels_of(Layout layout) {
  if (layout == Layout::color) return kColorChannels;
  if (layout == Layout::color_alpha) return kColorAlphaChannels;
  return kIdChannels;
}

struct ExrPixels {
  int width = 0, height = 0;
  const std::uint8_t* bytes = nullptr;  // row-major, top row first: Color or std::uint32_t
  Layout layout = Layout::color;
};

class ByteWriter {
 public:
  explicit ByteWriter(std::vector<std::uint8_t>& out) : out_(out) {}
  template <class T>
  void put(T value) {
    std::size_t at = out_.size();
    out_.resize(at + sizeof(T));
    std::memcpy(out_.data() + at, &value, sizeof(T));
  }
  void put_name(std::string_view name) {  // a NUL-terminated string
    out_.insert(out_.end(), name.begin(), name.end());
    out_.push_back(0);
  }
  // An attribute is its name, its type's name, its value's size in bytes and the value; the
  // size is measured from what write_value puts.
  template <class WriteValue>
  void put_attribute(std::string_view name, std::string_view type, WriteValue&& write_value) {
    put_name(name);
    put_name(type);
    const std::size_t size_at = out_.size();
    put(std::int32_t{0});
    write_value();
    const auto size = std::int32_t(out_.size() - size_at - 4);
    std::memcpy(out_.data() + size_at, &size, 4);
  }

 private:
  std::vector<std::uint8_t>& out_;
};

// The magic number, the version field (2, no flags: single part, scan lines, names of at most
// 31 bytes) and the attributes a reader requires, in OpenEXR's order (by name), then the NUL
// that ends the header.
void put_header(ByteWriter& w, const ExrPixels& pixels) {
  const int width = pixels.width, height = pixels.height;
  w.put(std::int32_t{20000630});
  w.put(std::int32_t{2});
  w.put_attribute("channels", "chlist", [&] {
    for (const Channel& c : channels_of(pixels.layout)) {
      w.put_name(c.name);
      w.put(c.pixel_type);
      w.put(std::uint8_t{0});                              // pLinear
      for (int i = 0; i < 3; ++i) w.put(std::uint8_t{0});  // reserved
      w.put(std::int32_t{1});                              // xSampling
      w.put(std::int32_t{1});                              // ySampling
    }
    w.put(std::uint8_t{0});  // the list's end
  });
  w.put_attribute("compression", "compression", [&] { w.put(kZipCompression); });
  auto put_window = [&] {
    for (std::int32_t v : {0, 0, width - 1, height - 1}) w.put(v);
  };
  w.put_attribute("dataWindow", "box2i", put_window);
  w.put_attribute("displayWindow", "box2i", put_window);
  w.put_attribute("lineOrder", "lineOrder", [&] { w.put(kIncreasingY); });
  w.put_attribute("pixelAspectRatio", "float", [&] { w.put(1.0f); });
  w.put_attribute("screenWindowCenter", "v2f", [&] {
    w.put(0.0f);
    w.put(0.0f);
  });
  w.put_attribute("screenWindowWidth", "float", [&] { w.put(1.0f); });
  w.put(std::uint8_t{0});
}

// A chunk's lines as the format keeps them uncompressed: line by line, in each line every
// channel's values for the whole line, channel after channel. The pixel's size and channels
// are constants of each layout, so the copies compile to fixed strided loads.
template <std::size_t kPixelBytes, const auto& kChannels>
void gather_lines_of(const ExrPixels& pixels, int first_line, int lines, std::uint8_t* out) {
  const std::size_t width = std::size_t(pixels.width);
  for (int y = first_line; y < first_line + lines; ++y) {
    const std::uint8_t* row = pixels.bytes + std::size_t(y) * width * kPixelBytes;
    for (const Channel& c : kChannels) {
      for (std::size_t x = 0; x < width; ++x)
        std::memcpy(out + 4 * x, row + x * kPixelBytes + c.offset, 4);
      out += 4 * width;
    }
  }
}

void gather_lines(const ExrPixels& pixels, int first_line, int lines,
                  std::vector<std::uint8_t>& raw) {
  raw.resize(std::size_t(lines) * std::size_t(pixels.width) * channels_of(pixels.layout).size() *
             4);
  if (pixels.layout == Layout::color)
    gather_lines_of<sizeof(Color), kColorChannels>(pixels, first_line, lines, raw.data());
  else if (pixels.layout == Layout::color_alpha)
    gather_lines_of<sizeof(ColorAlpha), kColorAlphaChannels>(pixels, first_line, lines, raw.data());
  else
    gather_lines_of<sizeof(std::uint32_t), kIdChannels>(pixels, first_line, lines, raw.data());
}

// A worker's buffers, reused chunk after chunk: the chunk's lines, ZIP's, and what is stored.
// `stored` is sized once, for a chunk stored raw, and keeps that size: resized to each chunk's
// own size, it was zeroed again as it grew back (about 13 MB per 1080p frame).
struct ChunkScratch {
  std::vector<std::uint8_t> raw, stored;
  ZipScratch zip;
};

// The chunk as the file stores it (its first line, its data's size, the data), in s.stored.
std::span<const std::uint8_t> encode_chunk(libdeflate_compressor* compressor,
                                           const ExrPixels& pixels, int first_line,
                                           ChunkScratch& s) {
  gather_lines(pixels, first_line, std::min(kLinesPerChunk, pixels.height - first_line), s.raw);
  if (s.stored.size() < 8 + s.raw.size()) s.stored.resize(8 + s.raw.size());
  const std::size_t size = zip_chunk(compressor, s.raw, s.zip, std::span(s.stored).subspan(8));
  const std::int32_t header[2] = {first_line, std::int32_t(size)};
  std::memcpy(s.stored.data(), header, 8);
  return {s.stored.data(), 8 + size};
}

// The chunks join the file in order, each as soon as the ones before it are in (a worker that
// finishes early waits for its turn, which is short: chunks are handed out in order and
// neighbours take about as long). So the bytes never depend on the thread count, and each chunk
// is copied once, from its worker's buffer while that is still in cache, into a file buffer
// reserved for the worst case and touched only as far as it is filled.
class ChunkSequence {
 public:
  ChunkSequence(std::vector<std::uint8_t>& file, std::size_t count)
      : file_(file), offsets_(count) {}

  // Appends chunk i (or, when it could not be made, fails the file) once chunks 0 to i-1 are in.
  void append(std::size_t i, std::optional<std::span<const std::uint8_t>> stored) {
    std::unique_lock lock(mutex_);
    turn_.wait(lock, [&] { return appended_ == i; });
    if (stored && !failed_) {
      offsets_[i] = file_.size();
      file_.insert(file_.end(), stored->begin(), stored->end());  // never beyond the reserve
    } else {
      failed_ = true;
    }
    ++appended_;
    turn_.notify_all();
  }
  // Every chunk in; then offsets() is the line offset table.
  bool complete() const { return !failed_ && appended_ == offsets_.size(); }
  const std::vector<std::uint64_t>& offsets() const { return offsets_; }

 private:
  std::vector<std::uint8_t>& file_;
  std::vector<std::uint64_t> offsets_;
  std::mutex mutex_;
  std::condition_variable turn_;
  std::size_t appended_ = 0;
  bool failed_ = false;
};

Result<std::vector<std::uint8_t>> encode_pixels(const ExrPixels& pixels, int threads) {
  if (pixels.width <= 0 || pixels.height <= 0) return Error{"cannot write an empty image as EXR"};
  const std::size_t line_bytes = std::size_t(pixels.width) * channels_of(pixels.layout).size() * 4;
  // A chunk's data size is a 32-bit field.
  if (line_bytes * kLinesPerChunk > std::size_t(std::numeric_limits<std::int32_t>::max()))
    return Error{"cannot write an image " + std::to_string(pixels.width) + " pixels wide as EXR"};
  const std::size_t chunk_count =
      (std::size_t(pixels.height) + kLinesPerChunk - 1) / kLinesPerChunk;
  std::vector<std::uint8_t> file;
  try {
    ByteWriter w(file);
    put_header(w, pixels);
    const std::size_t table_at = file.size();
    // The worst case: every chunk stored raw. Huge pages asked for before the first touch.
    file.reserve(table_at + 8 * chunk_count + 8 * chunk_count +
                 line_bytes * std::size_t(pixels.height));
    advise_huge_pages(file.data(), file.capacity());
    file.resize(table_at + 8 * chunk_count);  // the offset table, filled in below

    ChunkSequence sequence(file, chunk_count);
    std::atomic<std::size_t> next_chunk{0};
    auto work = [&] {
      std::unique_ptr<libdeflate_compressor, decltype(&libdeflate_free_compressor)> compressor(
          libdeflate_alloc_compressor(kZipLevel), &libdeflate_free_compressor);
      if (!compressor) return;  // the other workers take the chunks; with none, the file fails
      ChunkScratch scratch;
      for (std::size_t i; (i = next_chunk++) < chunk_count;) {
        std::optional<std::span<const std::uint8_t>> stored;
        try {
          stored = encode_chunk(compressor.get(), pixels, int(i) * kLinesPerChunk, scratch);
        } catch (const std::bad_alloc&) {
          // stored stays empty: the file fails, once the chunks before this one are in
        }
        sequence.append(i, stored);
      }
    };
    run_on_workers(std::min(encoder_threads(threads), int(chunk_count)), work);
    if (!sequence.complete()) return Error{"EXR encoder: out of memory"};
    std::memcpy(file.data() + table_at, sequence.offsets().data(), 8 * chunk_count);
    return file;
  } catch (const std::bad_alloc&) {
    return Error{"EXR encoder: out of memory"};
  }
}

}  // namespace

Result<std::vector<std::uint8_t>> encode_exr(const Image& image, int threads, const Image* alpha) {
  if (!alpha)
    return encode_pixels(
        {image.width, image.height, reinterpret_cast<const std::uint8_t*>(image.pixels.data()),
         Layout::color},
        threads);
  if (alpha->width != image.width || alpha->height != image.height)
    return Error{"the alpha image is not the colour image's size"};
  std::vector<ColorAlpha> pixels(image.pixels.size());
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    const Color& c = image.pixels[i];
    pixels[i] = {c.r, c.g, c.b, alpha->pixels[i].r};
  }
  return encode_pixels({image.width, image.height,
                        reinterpret_cast<const std::uint8_t*>(pixels.data()), Layout::color_alpha},
                       threads);
}

Result<std::vector<std::uint8_t>> encode_exr(const IdImage& image, int threads) {
  return encode_pixels({image.width, image.height,
                        reinterpret_cast<const std::uint8_t*>(image.ids.data()), Layout::id},
                       threads);
}

}  // namespace phong
