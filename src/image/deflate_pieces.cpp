#include "deflate_pieces.hpp"

#include <libdeflate.h>
#include <zlib.h>

#include <array>
#include <cstring>

namespace phong::deflate {

namespace {

// Reads a deflate stream's bits LSB first (RFC 1951 section 3.1.1). Bits past the end read as
// zero; the walker checks position against the size instead of checking every read.
class BitReader {
 public:
  explicit BitReader(std::span<const std::uint8_t> data) : data_(data) {}

  std::uint32_t peek(int count) const {
    std::size_t byte = position_ >> 3;
    std::uint64_t window = 0;
    if (byte + 8 <= data_.size()) {
      std::memcpy(&window, data_.data() + byte, 8);  // little-endian x86 and WebAssembly
    } else {
      for (std::size_t i = 0; i < 8 && byte + i < data_.size(); ++i)
        window |= std::uint64_t(data_[byte + i]) << (8 * i);
    }
    return std::uint32_t((window >> (position_ & 7)) & ((std::uint64_t(1) << count) - 1));
  }
  std::uint32_t take(int count) {
    std::uint32_t v = peek(count);
    position_ += std::size_t(count);
    return v;
  }
  void skip(std::size_t count) { position_ += count; }
  void align_to_byte() { position_ = (position_ + 7) & ~std::size_t(7); }
  std::size_t position() const { return position_; }
  bool past_end() const { return position_ > data_.size() * 8; }

 private:
  std::span<const std::uint8_t> data_;
  std::size_t position_ = 0;
};

// A canonical Huffman code (RFC 1951 section 3.2.2) as a table indexed by the next max_length
// bits of the stream; an entry is symbol << 4 | code length, 0 where no code lies.
struct HuffmanTable {
  std::vector<std::uint16_t> entries;
  int max_length = 0;

  // False when the lengths over-subscribe the code space (not a prefix code).
  bool build(std::span<const std::uint8_t> lengths) {
    std::array<int, 16> count{};
    max_length = 0;
    for (std::uint8_t len : lengths) {
      ++count[len];
      if (len > max_length) max_length = len;
    }
    count[0] = 0;
    std::array<std::uint32_t, 16> next_code{};
    std::uint32_t code = 0;
    for (int len = 1; len <= 15; ++len) {
      code = (code + std::uint32_t(count[std::size_t(len) - 1])) << 1;
      next_code[std::size_t(len)] = code;
      if (len <= max_length && code + std::uint32_t(count[std::size_t(len)]) > (1u << len)) return false;
    }
    entries.assign(std::size_t(1) << max_length, 0);
    for (std::size_t symbol = 0; symbol < lengths.size(); ++symbol) {
      int len = lengths[symbol];
      if (len == 0) continue;
      std::uint32_t c = next_code[std::size_t(len)]++;
      std::uint32_t reversed = 0;  // codes are packed most significant bit first
      for (int i = 0; i < len; ++i) reversed |= ((c >> i) & 1u) << (len - 1 - i);
      auto entry = std::uint16_t(symbol << 4 | std::size_t(len));
      for (std::size_t i = reversed; i < entries.size(); i += std::size_t(1) << len) entries[i] = entry;
    }
    return true;
  }

  // The next symbol, or -1 where the bits are no code.
  int decode(BitReader& bits) const {
    std::uint16_t entry = entries[bits.peek(max_length)];
    int len = entry & 15;
    if (len == 0) return -1;
    bits.skip(std::size_t(len));
    return entry >> 4;
  }
};

// Extra bits after length codes 257..285 and distance codes 0..29 (RFC 1951 section 3.2.5).
constexpr std::array<std::uint8_t, 29> kLengthExtraBits = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                                           2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
constexpr std::array<std::uint8_t, 30> kDistanceExtraBits = {0, 0, 0, 0, 1, 1, 2, 2,  3,  3,  4,  4,  5,  5,  6,
                                                             6, 7, 7, 8, 8, 9, 9, 10, 10, 11, 11, 12, 12, 13, 13};

struct Walker {
  BitReader bits;
  std::size_t size_bits;
  HuffmanTable literals, distances, code_lengths;

  bool skip_stored_block() {
    bits.align_to_byte();
    std::uint32_t len = bits.take(16), nlen = bits.take(16);
    if ((len ^ 0xffffu) != nlen) return false;
    bits.skip(std::size_t(len) * 8);
    return !bits.past_end();
  }

  bool read_fixed_codes() {
    std::array<std::uint8_t, 288> lit{};
    for (std::size_t i = 0; i < 288; ++i) lit[i] = i < 144 ? 8 : i < 256 ? 9 : i < 280 ? 7 : 8;
    std::array<std::uint8_t, 32> dist{};
    dist.fill(5);
    return literals.build(lit) && distances.build(dist);
  }

  bool read_dynamic_codes() {
    std::size_t literal_count = bits.take(5) + 257, distance_count = bits.take(5) + 1;
    std::size_t length_code_count = bits.take(4) + 4;
    if (literal_count > 286 || distance_count > 30) return false;
    static constexpr std::array<std::uint8_t, 19> kOrder = {16, 17, 18, 0, 8,  7, 9,  6, 10, 5,
                                                            11, 4,  12, 3, 13, 2, 14, 1, 15};
    std::array<std::uint8_t, 19> code_length_lengths{};
    for (std::size_t i = 0; i < length_code_count; ++i) code_length_lengths[kOrder[i]] = std::uint8_t(bits.take(3));
    if (!code_lengths.build(code_length_lengths)) return false;
    std::array<std::uint8_t, 286 + 30> lengths{};
    std::size_t total = literal_count + distance_count;
    for (std::size_t i = 0; i < total;) {
      int symbol = code_lengths.decode(bits);
      if (symbol < 0 || bits.past_end()) return false;
      if (symbol < 16) {
        lengths[i++] = std::uint8_t(symbol);
        continue;
      }
      std::uint8_t value = 0;
      std::size_t repeat;
      if (symbol == 16) {
        if (i == 0) return false;
        value = lengths[i - 1];
        repeat = 3 + bits.take(2);
      } else if (symbol == 17) {
        repeat = 3 + bits.take(3);
      } else {
        repeat = 11 + bits.take(7);
      }
      if (i + repeat > total) return false;
      for (std::size_t k = 0; k < repeat; ++k) lengths[i++] = value;
    }
    if (lengths[256] == 0) return false;  // a block needs its end-of-block code
    return literals.build(std::span(lengths).first(literal_count)) &&
           distances.build(std::span(lengths).subspan(literal_count, distance_count));
  }

  // Steps over the symbols of a Huffman-coded block up to its end-of-block code.
  bool skip_coded_block() {
    for (;;) {
      int symbol = literals.decode(bits);
      if (symbol < 0 || bits.position() > size_bits) return false;
      if (symbol < 256) continue;
      if (symbol == 256) return true;
      std::size_t length_code = std::size_t(symbol) - 257;
      if (length_code >= kLengthExtraBits.size()) return false;
      bits.skip(kLengthExtraBits[length_code]);
      int distance = distances.decode(bits);
      if (distance < 0 || std::size_t(distance) >= kDistanceExtraBits.size()) return false;
      bits.skip(kDistanceExtraBits[std::size_t(distance)]);
    }
  }
};

}  // namespace

std::optional<StreamEnd> find_stream_end(std::span<const std::uint8_t> stream) {
  Walker w{BitReader(stream), stream.size() * 8, {}, {}, {}};
  for (;;) {
    std::size_t header = w.bits.position();
    std::uint32_t final_block = w.bits.take(1), type = w.bits.take(2);
    if (w.bits.past_end()) return std::nullopt;
    bool ok = type == 0   ? w.skip_stored_block()
              : type == 1 ? w.read_fixed_codes() && w.skip_coded_block()
              : type == 2 ? w.read_dynamic_codes() && w.skip_coded_block()
                          : false;
    if (!ok || w.bits.past_end()) return std::nullopt;
    if (final_block) return StreamEnd{header, w.bits.position()};
  }
}

bool deflate_with_libdeflate(libdeflate_compressor* compressor, std::span<const std::uint8_t> raw,
                             PieceRole role, std::vector<std::uint8_t>& out, std::size_t keep_prefix) {
  std::size_t bound = libdeflate_deflate_compress_bound(compressor, raw.size());
  // Room for the empty stored block: at most one byte of header bits and four of LEN, NLEN.
  out.resize(keep_prefix + bound + 5);
  std::size_t size = libdeflate_deflate_compress(compressor, raw.data(), raw.size(),
                                                 out.data() + keep_prefix, bound);
  if (size == 0) return false;
  if (role == PieceRole::last) {
    out.resize(keep_prefix + size);
    return true;
  }
  std::uint8_t* piece = out.data() + keep_prefix;
  auto end = find_stream_end(std::span<const std::uint8_t>(piece, size));
  if (!end) return false;
  auto clear_bit = [&](std::size_t bit) { piece[bit >> 3] &= std::uint8_t(~(1u << (bit & 7))); };
  clear_bit(end->final_block_bit);
  // BFINAL 0 and BTYPE 00 (stored) are three zero bits; the padding to the byte is zero too.
  std::size_t stored_header_end = end->end_bit + 3;
  std::size_t aligned = (stored_header_end + 7) / 8;
  if (aligned > size) piece[size] = 0;
  for (std::size_t bit = end->end_bit; bit < aligned * 8; ++bit) clear_bit(bit);
  const std::uint8_t empty_stored[4] = {0x00, 0x00, 0xff, 0xff};
  std::memcpy(piece + aligned, empty_stored, 4);
  out.resize(keep_prefix + aligned + 4);
  return true;
}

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
  const bool done = role == PieceRole::last ? status == Z_STREAM_END : status == Z_OK && z->avail_out > 0;
  if (!done || z->avail_in != 0) return false;
  out.resize(keep_prefix + (bound - z->avail_out));
  return true;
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
