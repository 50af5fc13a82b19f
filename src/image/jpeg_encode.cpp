// JPEG writing through libjpeg-turbo (the library that reads texture JPEGs), into memory. The
// library reports errors by longjmp: the setjmp lives in a function whose frame, like the
// library's own frames the jump passes over, holds nothing with a destructor; the C++ around it
// lives in the caller. Nothing is printed: the library's message becomes the Error.
#include "encoders.hpp"

#include <cstdio>  // jpeglib.h needs FILE

#include <jpeglib.h>

#include <cassert>
#include <csetjmp>
#include <cstdlib>
#include <string>

namespace phong {

namespace {

struct JpegWriteState {  // plain C data only
  jpeg_compress_struct info;
  jpeg_error_mgr errors;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX] = {};
  unsigned char* out = nullptr;  // jpeg_mem_dest's buffer, malloc'd by the library
  unsigned long out_size = 0;
  bool created = false;
};

JpegWriteState& state_of(j_common_ptr info) {
  return *static_cast<JpegWriteState*>(info->client_data);
}

// libjpeg's default error_exit calls exit().
void jpeg_write_failed(j_common_ptr info) {
  (*info->err->format_message)(info, state_of(info).message);
  std::longjmp(state_of(info).jump, 1);
}

void jpeg_write_message(j_common_ptr, int) {}  // the default prints to stderr

bool compress(JpegWriteState& s, const std::uint8_t* rgb, int width, int height, int quality) {
  if (setjmp(s.jump)) return false;
  jpeg_create_compress(&s.info);
  s.created = true;
  jpeg_mem_dest(&s.info, &s.out, &s.out_size);
  s.info.image_width = JDIMENSION(width);
  s.info.image_height = JDIMENSION(height);
  s.info.input_components = 3;
  s.info.in_color_space = JCS_RGB;
  jpeg_set_defaults(&s.info);
  jpeg_set_quality(&s.info, quality, TRUE);
  jpeg_start_compress(&s.info, TRUE);
  while (s.info.next_scanline < s.info.image_height) {
    // libjpeg's row type is not const; it only reads the rows.
    JSAMPROW row = const_cast<JSAMPROW>(rgb + std::size_t(s.info.next_scanline) * width * 3);
    jpeg_write_scanlines(&s.info, &row, 1);
  }
  jpeg_finish_compress(&s.info);
  return true;
}

}  // namespace

Result<std::vector<std::uint8_t>> encode_jpeg(const Image8& image, int quality) {
  assert(quality >= kMinJpegQuality && quality <= kMaxJpegQuality);
  JpegWriteState s;
  s.info.err = jpeg_std_error(&s.errors);
  s.errors.error_exit = jpeg_write_failed;
  s.errors.emit_message = jpeg_write_message;
  s.info.client_data = &s;
  const bool done = compress(s, image.bytes.data(), image.width, image.height, quality);
  if (s.created) jpeg_destroy_compress(&s.info);
  std::vector<std::uint8_t> bytes;
  if (done) bytes.assign(s.out, s.out + s.out_size);
  std::free(s.out);
  if (!done) return Error{std::string("cannot encode as JPEG: ") + s.message};
  return bytes;
}

}  // namespace phong
