// The PNG encoder's band deflate side by side (issue 32): phong's own (the run coder for 8-bit
// rows, libdeflate level 2 with the block walker for 16-bit ones) against zlib's deflate with
// Z_SYNC_FLUSH at each band's end and against libdeflate, through the same encoder: the same
// bands, Up filter, checksums and worker threads, only the deflate differs (PngDeflate,
// src/image/encoders.hpp). Every file made is decoded with libpng's row API and compared with
// the source's values, and the bytes made on 1 and 2 threads are compared.
//
// Run: build/bench/phong_png_deflate_bench [--rounds N] frame.png [more.png ...]
// with the frames made by the command line, e.g.
//   build/apps/phong/phong render -q --size 1920x1080 -o f1080.png
//   build/apps/phong/phong render -q --size 1920x1080 --16bit -o f1080_16.png
// Each round encodes with every variant in turn (the first variant rotating from round to
// round), on 1 then 2 threads; it prints the median and fastest wall time of each and the
// median process CPU time (all threads), then the file size. docs/png-deflate.md has figures.
#include "deflate_pieces.hpp"
#include "encoders.hpp"
#include "phong/image/image.hpp"

#include <libdeflate.h>
#include <png.h>
#include <zlib.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace phong {
namespace {

using Bytes = std::vector<std::uint8_t>;

struct Variant {
  const char* name;
  PngDeflate how;
};

std::vector<Variant> variants_for(PngDepth depth) {
  using K = PngDeflate::Kind;
  std::vector<Variant> v;
  if (depth == PngDepth::eight)
    v.push_back({"own: run coder", {.kind = K::standard}});
  else
    v.push_back({"own: libdeflate 2 + block walker", {.kind = K::standard}});
  v.push_back({"zlib Z_RLE, sync flush", {.kind = K::zlib, .level = 1, .strategy = Z_RLE, .mem_level = 8}});
  // zlib's default strategy at the levels whose files come near libdeflate's (16-bit rows, where
  // runs are rare and Z_RLE's files are not comparable).
  for (int level : depth == PngDepth::eight ? std::vector<int>{1} : std::vector<int>{1, 2, 3, 4, 6}) {
    static const char* names[] = {"", "zlib level 1, sync flush", "zlib level 2, sync flush", "zlib level 3, sync flush",
                                  "zlib level 4, sync flush", "", "zlib level 6, sync flush"};
    v.push_back({names[level], {.kind = K::zlib, .level = level, .strategy = Z_DEFAULT_STRATEGY, .mem_level = 8}});
  }
  v.push_back({"libdeflate 1 + block walker", {.kind = K::libdeflate, .level = 1}});
  if (depth == PngDepth::eight) v.push_back({"libdeflate 2 + block walker", {.kind = K::libdeflate, .level = 2}});
  // The one libdeflate path that needs no walker: the whole image in one call, one thread.
  v.push_back({"libdeflate 1, one band", {.kind = K::libdeflate, .level = 1, .one_band = true}});
  v.push_back({"libdeflate 2, one band", {.kind = K::libdeflate, .level = 2, .one_band = true}});
  return v;
}

Bytes read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return Bytes(std::istreambuf_iterator<char>(in), {});
}

// The source's rows as the PNG stores them (8-bit, or 16-bit big-endian), from libpng.
struct Decoded {
  int width = 0, height = 0, depth = 0;
  Bytes rows;
};

bool decode_with_libpng(const Bytes& file, Decoded& d) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  struct Source {
    const Bytes* bytes;
    std::size_t at;
  } source{&file, 0};
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_set_read_fn(png, &source, [](png_structp p, png_bytep out, png_size_t n) {
    auto* s = static_cast<Source*>(png_get_io_ptr(p));
    if (s->at + n > s->bytes->size()) png_error(p, "read past the end");
    std::memcpy(out, s->bytes->data() + s->at, n);
    s->at += n;
  });
  png_read_info(png, info);
  d.width = int(png_get_image_width(png, info));
  d.height = int(png_get_image_height(png, info));
  d.depth = png_get_bit_depth(png, info);
  std::size_t stride = png_get_rowbytes(png, info);
  d.rows.resize(stride * std::size_t(d.height));
  for (int y = 0; y < d.height; ++y) png_read_row(png, d.rows.data() + stride * std::size_t(y), nullptr);
  png_read_end(png, nullptr);  // checks the Adler-32 and the CRCs to the end
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

double seconds_now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
double cpu_seconds_now() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The rows Up-filtered into bands as the encoder makes them (about 256 KiB each), for timing
// the block walker alone.
std::vector<Bytes> filtered_bands(const Decoded& d) {
  const std::size_t stride = d.rows.size() / std::size_t(d.height);
  const int rows_per_band = int(std::max<std::size_t>(1, (256 * 1024 + stride) / (stride + 1)));
  std::vector<Bytes> bands;
  for (int first = 0; first < d.height; first += rows_per_band) {
    Bytes band;
    for (int y = first; y < std::min(d.height, first + rows_per_band); ++y) {
      band.push_back(2);
      const std::uint8_t* cur = d.rows.data() + std::size_t(y) * stride;
      for (std::size_t i = 0; i < stride; ++i) band.push_back(std::uint8_t(cur[i] - (y ? cur[i - stride] : 0)));
    }
    bands.push_back(std::move(band));
  }
  return bands;
}

// One thread: libdeflate on every band, then the walker (deflate::find_stream_end) on each
// band's output, the median over rounds of each.
void time_walker(const Decoded& d, int level, int rounds) {
  std::vector<Bytes> bands = filtered_bands(d);
  libdeflate_compressor* c = libdeflate_alloc_compressor(level);
  std::vector<Bytes> streams;
  std::vector<double> compress, walk;
  for (int round = 0; round < rounds; ++round) {
    streams.clear();
    double t0 = seconds_now();
    for (const Bytes& b : bands) {
      Bytes out(libdeflate_deflate_compress_bound(c, b.size()));
      out.resize(libdeflate_deflate_compress(c, b.data(), b.size(), out.data(), out.size()));
      streams.push_back(std::move(out));
    }
    double t1 = seconds_now();
    std::size_t found = 0;
    for (const Bytes& s : streams) found += deflate::find_stream_end(s) ? 1 : 0;
    double t2 = seconds_now();
    if (found != streams.size()) std::exit(4);
    compress.push_back(t1 - t0);
    walk.push_back(t2 - t1);
  }
  libdeflate_free_compressor(c);
  std::printf("\nlibdeflate %d alone on the %zu bands, 1 thread: %.1f ms; the block walker on its output: %.2f ms "
              "(medians)\n",
              level, bands.size(), 1e3 * median(compress), 1e3 * median(walk));
}

int run(int argc, char** argv) {
  int rounds = 15;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--rounds" && i + 1 < argc) rounds = std::max(1, std::atoi(argv[++i]));
    else files.push_back(a);
  }
  if (files.empty()) {
    std::fprintf(stderr, "usage: %s [--rounds N] frame.png [more.png ...]\n", argv[0]);
    return 2;
  }
  bool all_valid = true;
  for (const std::string& path : files) {
    Decoded source;
    if (!decode_with_libpng(read_file(path), source) || (source.depth != 8 && source.depth != 16)) {
      std::fprintf(stderr, "%s: not an 8- or 16-bit PNG\n", path.c_str());
      return 1;
    }
    auto floats = read_png(path);
    if (!floats) {
      std::fprintf(stderr, "%s\n", floats.error().message.c_str());
      return 1;
    }
    const PngDepth depth = source.depth == 8 ? PngDepth::eight : PngDepth::sixteen;
    const Image8 bytes = depth == PngDepth::eight ? to_unorm8(floats.value()) : Image8{};
    auto encode = [&](const PngDeflate& how, int threads) {
      auto r = depth == PngDepth::eight ? encode_png(bytes, threads, how)
                                        : encode_png(floats.value(), depth, threads, how);
      if (!r) {
        std::fprintf(stderr, "encode failed: %s\n", r.error().message.c_str());
        std::exit(1);
      }
      return std::move(r).value();
    };

    const std::vector<Variant> variants = variants_for(depth);
    std::vector<std::size_t> sizes;
    for (const Variant& v : variants) {
      Bytes one = encode(v.how, 1), two = encode(v.how, 2);
      Decoded back;
      bool valid = decode_with_libpng(one, back) && back.width == source.width && back.height == source.height &&
                   back.depth == source.depth && back.rows == source.rows;
      bool same = one == two;
      if (!valid || !same) {
        std::fprintf(stderr, "%s, %s: %s\n", path.c_str(), v.name,
                     !valid ? "does not decode to the source's values" : "differs between 1 and 2 threads");
        all_valid = false;
      }
      sizes.push_back(one.size());
    }

    const int thread_counts[] = {1, 2};
    // wall[t][v], cpu[t][v]: one entry per round.
    std::vector<std::vector<std::vector<double>>> wall(2, std::vector<std::vector<double>>(variants.size()));
    auto cpu = wall;
    for (int round = 0; round < rounds; ++round)
      for (int t = 0; t < 2; ++t)
        for (std::size_t k = 0; k < variants.size(); ++k) {
          std::size_t v = (k + std::size_t(round)) % variants.size();
          double w0 = seconds_now(), c0 = cpu_seconds_now();
          Bytes out = encode(variants[v].how, thread_counts[t]);
          double c1 = cpu_seconds_now(), w1 = seconds_now();
          if (out.size() != sizes[v]) std::exit(3);
          wall[std::size_t(t)][v].push_back(w1 - w0);
          cpu[std::size_t(t)][v].push_back(c1 - c0);
        }

    std::printf("\n%s: %dx%d, %d-bit, %d rounds\n\n", path.c_str(), source.width, source.height, source.depth,
                rounds);
    std::printf("| deflate | 1 thread: median (min) ms | CPU ms | 2 threads: median (min) ms | CPU ms | bytes | vs own |\n");
    std::printf("|---|---|---|---|---|---|---|\n");
    for (std::size_t v = 0; v < variants.size(); ++v) {
      std::printf("| %s | %.1f (%.1f) | %.1f | %.1f (%.1f) | %.1f | %zu | %+.1f%% |\n", variants[v].name,
                  1e3 * median(wall[0][v]), 1e3 * *std::min_element(wall[0][v].begin(), wall[0][v].end()),
                  1e3 * median(cpu[0][v]), 1e3 * median(wall[1][v]),
                  1e3 * *std::min_element(wall[1][v].begin(), wall[1][v].end()), 1e3 * median(cpu[1][v]), sizes[v],
                  100.0 * (double(sizes[v]) / double(sizes[0]) - 1));
    }
    time_walker(source, 2, rounds);
    std::fflush(stdout);
  }
  if (!all_valid) return 1;
  std::printf("\nEvery file decoded with libpng to the source's values; 1 and 2 threads made the same bytes.\n");
  return 0;
}

}  // namespace
}  // namespace phong

int main(int argc, char** argv) { return phong::run(argc, argv); }
