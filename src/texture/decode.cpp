// Texture files, untrusted input: PNG through libpng, JPEG through libjpeg-turbo. Both report
// errors by longjmp. Each setjmp lives in a function whose frame, like every frame the jump
// passes over (the libraries' own), holds nothing with a destructor; the C++ around it (the
// pixel buffer, the clean-up of the library's state) lives in the caller, which the jump never
// crosses. Neither library prints: errors and warnings are kept as messages.
#include "phong/image/png_chunks.hpp"
#include "phong/printable.hpp"
#include "phong/texture/texture.hpp"

#include <png.h>
// jpeglib.h needs size_t and FILE declared before it.
#include <cstddef>
#include <cstdio>

#include <jpeglib.h>

#include <csetjmp>
#include <cstring>
#include <memory>
#include <optional>
#include <system_error>

namespace phong {

namespace {

constexpr std::size_t kMessageBytes = 200;
// A progressive JPEG can have any number of scans, each a pass over the whole image: a small
// file of many scans is a way to make the decoder take minutes (libjpeg-turbo's own fuzzers cap
// them the same way).
constexpr int kMaxJpegScans = 500;
// Within what the largest texture needs (a progressive 16384x4096 colour JPEG keeps 384 MiB of
// coefficients).
constexpr long kJpegMemoryBytes = 512l << 20;

void copy_message(char (&to)[kMessageBytes], const char* from) {
  std::snprintf(to, kMessageBytes, "%s", from);
}

// ---- PNG

struct PngState {  // plain C data only (see the top of the file)
  png_structp png = nullptr;
  png_infop info = nullptr;
  const std::uint8_t* data = nullptr;
  std::size_t size = 0, at = 0;
  char message[kMessageBytes] = {};
  png_uint_32 width = 0, height = 0;
  int source_channels = 0;
};

void png_failed(png_structp png, png_const_charp message) {
  copy_message(static_cast<PngState*>(png_get_error_ptr(png))->message, message);
  png_longjmp(png, 1);
}

void png_warned(png_structp, png_const_charp) {}  // ancillary damage: the image is still whole

void png_read_bytes(png_structp png, png_bytep out, png_size_t count) {
  auto* state = static_cast<PngState*>(png_get_io_ptr(png));
  if (state->size - state->at < count) png_error(png, "the file ends early");
  std::memcpy(out, state->data + state->at, count);
  state->at += count;
}

// Reads the chunks before the pixels and sets up RGBA8 output: palettes, tRNS and low bit depths
// expanded, 16 bits rounded (png_set_scale_16: round(v * 255 / 65535), GL's unorm conversion),
// grey copied to RGB, opaque alpha added. No gamma: the stored values are the texels.
bool png_read_header(PngState& s) {
  if (setjmp(png_jmpbuf(s.png))) return false;
  png_set_read_fn(s.png, &s, png_read_bytes);
  png_read_info(s.png, s.info);
  s.width = png_get_image_width(s.png, s.info);
  s.height = png_get_image_height(s.png, s.info);
  const int type = png_get_color_type(s.png, s.info);
  const bool trns = png_get_valid(s.png, s.info, PNG_INFO_tRNS) != 0;
  const bool colour = (type & PNG_COLOR_MASK_COLOR) != 0;
  const bool alpha = (type & PNG_COLOR_MASK_ALPHA) != 0 || trns;
  s.source_channels = (colour ? 3 : 1) + (alpha ? 1 : 0);
  return true;
}

bool png_read_pixels(PngState& s, png_bytep* rows) {
  if (setjmp(png_jmpbuf(s.png))) return false;
  png_set_expand(s.png);
  if (png_get_bit_depth(s.png, s.info) == 16) png_set_scale_16(s.png);
  const int type = png_get_color_type(s.png, s.info);
  if ((type & PNG_COLOR_MASK_COLOR) == 0) png_set_gray_to_rgb(s.png);
  if ((type & PNG_COLOR_MASK_ALPHA) == 0 && !png_get_valid(s.png, s.info, PNG_INFO_tRNS))
    png_set_add_alpha(s.png, 0xff, PNG_FILLER_AFTER);
  png_set_interlace_handling(s.png);
  png_read_update_info(s.png, s.info);
  if (png_get_rowbytes(s.png, s.info) != std::size_t(s.width) * 4)
    png_error(s.png, "unexpected row size after conversion to RGBA8");
  png_read_image(s.png, rows);
  png_read_end(s.png, nullptr);
  return true;
}

struct PngCleanup {
  PngState& state;
  ~PngCleanup() { png_destroy_read_struct(&state.png, &state.info, nullptr); }
};

Result<Texture> decode_png(std::span<const std::uint8_t> bytes, const std::string& name) {
  const std::string failed = name + ": cannot read as PNG: ";
  if (auto problem = find_png_chunk_past_the_end(bytes)) return Error{failed + *problem};
  // IHDR is the first chunk (libpng refuses a file where it is not): its size is checked before
  // libpng reads anything, as the chunks between it and the pixels can be large.
  if (bytes.size() >= 24 && std::memcmp(bytes.data() + 12, "IHDR", 4) == 0)
    if (auto problem = texture_size_problem(png_get_uint_32(bytes.data() + 16),
                                            png_get_uint_32(bytes.data() + 20)))
      return Error{name + ": " + *problem};
  PngState s;
  s.data = bytes.data();
  s.size = bytes.size();
  s.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &s, png_failed, png_warned);
  if (!s.png) return Error{failed + "out of memory"};
  PngCleanup cleanup{s};
  s.info = png_create_info_struct(s.png);
  if (!s.info) return Error{failed + "out of memory"};
  if (!png_read_header(s)) return Error{failed + s.message};
  if (auto problem = texture_size_problem(s.width, s.height)) return Error{name + ": " + *problem};
  std::vector<std::uint8_t> rgba(std::size_t(s.width) * s.height * 4);
  std::vector<png_bytep> rows(s.height);
  for (std::size_t j = 0; j < rows.size(); ++j) rows[j] = rgba.data() + j * s.width * 4;
  if (!png_read_pixels(s, rows.data())) return Error{failed + s.message};
  return make_texture(int(s.width), int(s.height), std::move(rgba), s.source_channels);
}

// ---- JPEG

struct JpegState {  // plain C data only (see the top of the file)
  jpeg_decompress_struct info;
  jpeg_error_mgr errors;
  jpeg_progress_mgr progress;
  std::jmp_buf jump;
  char message[kMessageBytes] = {};
  char warning[kMessageBytes] = {};
  bool created = false;
};

JpegState& jpeg_state(j_common_ptr info) { return *static_cast<JpegState*>(info->client_data); }

// libjpeg's default error_exit calls exit().
void jpeg_failed(j_common_ptr info) {
  char text[JMSG_LENGTH_MAX];
  (*info->err->format_message)(info, text);
  copy_message(jpeg_state(info).message, text);
  std::longjmp(jpeg_state(info).jump, 1);
}

// Warnings (corrupt data libjpeg decodes past, filling the rest grey) are kept: a damaged file
// is refused, not returned partly grey.
void jpeg_warned(j_common_ptr info) {
  char text[JMSG_LENGTH_MAX];
  (*info->err->format_message)(info, text);
  if (jpeg_state(info).warning[0] == '\0') copy_message(jpeg_state(info).warning, text);
}

void jpeg_progressed(j_common_ptr info) {
  auto* d = reinterpret_cast<j_decompress_ptr>(info);
  if (info->is_decompressor && d->input_scan_number > kMaxJpegScans) {
    copy_message(jpeg_state(info).message,
                 ("more than " + std::to_string(kMaxJpegScans) + " progressive scans").c_str());
    std::longjmp(jpeg_state(info).jump, 1);
  }
}

bool jpeg_read_header_of(JpegState& s, const std::uint8_t* data, std::size_t size) {
  if (setjmp(s.jump)) return false;
  jpeg_create_decompress(&s.info);
  s.created = true;
  s.info.mem->max_memory_to_use = kJpegMemoryBytes;
  s.info.progress = &s.progress;
  jpeg_mem_src(&s.info, data, static_cast<unsigned long>(size));
  jpeg_read_header(&s.info, TRUE);
  return true;
}

bool jpeg_read_pixels(JpegState& s, JSAMPROW* rows) {
  if (setjmp(s.jump)) return false;
  s.info.out_color_space = JCS_EXT_RGBA;
  jpeg_start_decompress(&s.info);
  while (s.info.output_scanline < s.info.output_height)
    jpeg_read_scanlines(&s.info, rows + s.info.output_scanline,
                        s.info.output_height - s.info.output_scanline);
  jpeg_finish_decompress(&s.info);
  return true;
}

struct JpegCleanup {
  JpegState& state;
  ~JpegCleanup() {
    if (state.created) jpeg_destroy_decompress(&state.info);
  }
};

Result<Texture> decode_jpeg(std::span<const std::uint8_t> bytes, const std::string& name) {
  const std::string failed = name + ": cannot read as JPEG: ";
  auto s = std::make_unique<JpegState>();
  s->info.err = jpeg_std_error(&s->errors);
  s->errors.error_exit = jpeg_failed;
  s->errors.output_message = jpeg_warned;
  s->progress.progress_monitor = jpeg_progressed;
  s->info.client_data = s.get();
  JpegCleanup cleanup{*s};
  if (!jpeg_read_header_of(*s, bytes.data(), bytes.size())) return Error{failed + s->message};
  const J_COLOR_SPACE space = s->info.jpeg_color_space;
  if (space == JCS_CMYK || space == JCS_YCCK)
    return Error{name + ": a CMYK JPEG, which phong does not read as a texture"};
  if (auto problem = texture_size_problem(s->info.image_width, s->info.image_height))
    return Error{name + ": " + *problem};
  const std::size_t width = s->info.image_width, height = s->info.image_height;
  std::vector<std::uint8_t> rgba(width * height * 4);
  std::vector<JSAMPROW> rows(height);
  for (std::size_t j = 0; j < height; ++j) rows[j] = rgba.data() + j * width * 4;
  if (!jpeg_read_pixels(*s, rows.data())) return Error{failed + s->message};
  if (s->errors.num_warnings > 0)
    return Error{failed + (s->warning[0] != '\0' ? s->warning : "corrupt data")};
  if (s->info.output_width != width || s->info.output_height != height ||
      s->info.output_components != 4)
    return Error{failed + "unexpected output size"};
  return make_texture(int(width), int(height), std::move(rgba), space == JCS_GRAYSCALE ? 1 : 3);
}

}  // namespace

// Messages are one line whatever the file's name or the libraries' text: control characters
// escaped.
Result<Texture> decode_texture(std::span<const std::uint8_t> bytes, const std::string& name) {
  static constexpr std::uint8_t kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  Result<Texture> texture = Error{name + ": not a PNG or JPEG file"};
  if (bytes.size() >= 8 && std::memcmp(bytes.data(), kPng, 8) == 0)
    texture = decode_png(bytes, name);
  else if (bytes.size() >= 3 && bytes[0] == 0xff && bytes[1] == 0xd8 && bytes[2] == 0xff)
    texture = decode_jpeg(bytes, name);
  if (!texture) return Error{printable(texture.error().message)};
  return texture;
}

Result<Texture> load_texture(const std::filesystem::path& path) {
  const std::string name = printable(path.string());
  struct Closer {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  std::unique_ptr<std::FILE, Closer> file(std::fopen(path.c_str(), "rb"));
  if (!file) return Error{name + ": cannot open: " + std::generic_category().message(errno)};
  // Read up to one byte past the limit, so a pipe or device of unknown size is bounded too.
  std::vector<std::uint8_t> bytes;
  constexpr std::size_t kChunk = 1 << 20;
  while (bytes.size() <= kMaxTextureFileBytes) {
    const std::size_t at = bytes.size();
    bytes.resize(at + kChunk);
    const std::size_t n = std::fread(bytes.data() + at, 1, kChunk, file.get());
    bytes.resize(at + n);
    if (n < kChunk) break;
  }
  if (std::ferror(file.get()))
    return Error{name + ": cannot read: " + std::generic_category().message(errno)};
  if (bytes.size() > kMaxTextureFileBytes)
    return Error{name + ": larger than the " + std::to_string(kMaxTextureFileBytes) +
                 " bytes phong reads as a texture"};
  return decode_texture(bytes, path.string());
}

}  // namespace phong
