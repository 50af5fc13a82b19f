#include "encoders.hpp"
#include "workers.hpp"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfIO.h>
#include <ImfOutputFile.h>
#include <ImfThreading.h>

#include <cstddef>
#include <cstring>
#include <exception>
#include <mutex>

namespace phong {

namespace {

// OpenEXR writes through this into memory (it seeks back to fill in the line offsets), so the
// file itself is written by write_atomically, and an exception is all the library can report.
class MemoryStream final : public Imf::OStream {
 public:
  MemoryStream() : Imf::OStream("<memory>") {}
  void write(const char c[], int n) override {
    std::size_t end = position_ + std::size_t(n);
    if (end > bytes.size()) bytes.resize(end);
    std::memcpy(bytes.data() + position_, c, std::size_t(n));
    position_ = end;
  }
  std::uint64_t tellp() override { return position_; }
  void seekp(std::uint64_t pos) override { position_ = std::size_t(pos); }

  std::vector<std::uint8_t> bytes;

 private:
  std::size_t position_ = 0;
};

// OpenEXR compresses blocks of lines on its global thread pool; its size is process state, so
// it is set to the largest count asked for and only ever grows.
void ensure_exr_threads(int threads) {
  static std::mutex mutex;
  std::lock_guard lock(mutex);
  if (threads > 1 && Imf::globalThreadCount() < threads) Imf::setGlobalThreadCount(threads);
}

}  // namespace

Result<std::vector<std::uint8_t>> encode_exr(const Image& image, int threads) {
  if (image.width <= 0 || image.height <= 0) return Error{"cannot write an empty image as EXR"};
  int workers = encoder_threads(threads);
  try {
    ensure_exr_threads(workers);
    Imf::Header header(image.width, image.height);
    header.compression() = Imf::ZIP_COMPRESSION;
    for (const char* name : {"R", "G", "B"}) header.channels().insert(name, Imf::Channel(Imf::FLOAT));
    MemoryStream stream;
    stream.bytes.reserve(image.pixels.size() * sizeof(Color) / 2);
    {
      Imf::OutputFile file(stream, header, workers > 1 ? workers : 0);
      Imf::FrameBuffer frame;
      char* base = const_cast<char*>(reinterpret_cast<const char*>(image.pixels.data()));
      std::size_t x_stride = sizeof(Color), y_stride = sizeof(Color) * std::size_t(image.width);
      frame.insert("R", Imf::Slice(Imf::FLOAT, base + offsetof(Color, r), x_stride, y_stride));
      frame.insert("G", Imf::Slice(Imf::FLOAT, base + offsetof(Color, g), x_stride, y_stride));
      frame.insert("B", Imf::Slice(Imf::FLOAT, base + offsetof(Color, b), x_stride, y_stride));
      file.setFrameBuffer(frame);
      file.writePixels(image.height);
    }  // the destructor writes the line offset table
    return std::move(stream.bytes);
  } catch (const std::exception& e) {
    return Error{std::string("OpenEXR: ") + e.what()};
  }
}

}  // namespace phong
