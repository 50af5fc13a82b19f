// Deflate of literals and distance-1 matches in one dynamic-Huffman block (deflate_pieces.hpp).
#include "deflate_pieces.hpp"

#include <algorithm>
#include <array>
#include <cstring>

namespace phong::deflate {

namespace {

constexpr int kMinMatch = 3, kMaxMatch = 258;
constexpr int kLiteralCodes = 286;  // 0-255 literals, 256 end of block, 257-285 match lengths
constexpr int kEndOfBlock = 256;
constexpr int kMaxCodeLength = 15, kMaxCodeLengthCodeLength = 7;

// Writes bits LSB first (RFC 1951 section 3.1.1) with 8-byte stores: the buffer needs 8 bytes
// of room past the last byte written.
class BitWriter {
 public:
  explicit BitWriter(std::uint8_t* out) : out_(out) {}
  // count <= 32 bits, given as value's low bits.
  void put(std::uint64_t value, int count) {
    bits_ |= value << count_;
    count_ += count;
    if (count_ >= 32) {
      std::memcpy(out_, &bits_, 8);  // little-endian: x86 and WebAssembly
      out_ += 4;
      bits_ >>= 32;
      count_ -= 32;
    }
  }
  // Pads to a byte with zero bits and returns one past the last byte.
  std::uint8_t* finish() {
    std::memcpy(out_, &bits_, 8);
    return out_ + (count_ + 7) / 8;
  }
  // Zero bits up to the next byte.
  void align_to_byte() { put(0, (8 - count_ % 8) % 8); }

 private:
  std::uint8_t* out_;
  std::uint64_t bits_ = 0;
  int count_ = 0;
};

// Code lengths of a Huffman code for the counts, none longer than limit (RFC 1951 section 3.2.2
// needs at most 15, and 7 for the code-length code); lengths[i] is 0 where counts[i] is 0. With
// fewer than two symbols counted, two get length 1, so the code is always complete (zlib
// refuses incomplete codes). Where the optimal code is too deep, the counts are halved
// (rounding up) and the code made again: it costs a little size in that rare case, never
// correctness.
template <std::size_t N>
std::array<std::uint8_t, N> huffman_lengths(std::array<std::uint32_t, N> counts, int limit) {
  std::array<std::uint8_t, N> lengths{};
  for (;;) {
    std::array<std::uint16_t, N> symbols;
    std::size_t used = 0;
    for (std::size_t s = 0; s < N; ++s)
      if (counts[s]) symbols[used++] = std::uint16_t(s);
    if (used < 2) {
      const std::size_t first = used == 1 ? symbols[0] : 0;
      lengths[first] = 1;
      lengths[first == 0 ? 1 : 0] = 1;
      return lengths;
    }
    std::sort(symbols.begin(), symbols.begin() + std::ptrdiff_t(used), [&](std::uint16_t a, std::uint16_t b) {
      return counts[a] != counts[b] ? counts[a] < counts[b] : a < b;
    });
    // Two-queue Huffman: leaves in count order, then internal nodes in the order they are made
    // (which is also count order). Nodes 0..used-1 are the leaves, parents follow.
    std::array<std::uint64_t, 2 * N> weight{};
    std::array<std::uint16_t, 2 * N> parent{};
    for (std::size_t i = 0; i < used; ++i) weight[i] = counts[symbols[i]];
    std::size_t next_leaf = 0, next_internal = used, made = used;
    auto take = [&] {
      if (next_leaf < used && (next_internal == made || weight[next_leaf] <= weight[next_internal]))
        return next_leaf++;
      return next_internal++;
    };
    while (made < 2 * used - 1) {
      std::size_t a = take(), b = take();
      weight[made] = weight[a] + weight[b];
      parent[a] = parent[b] = std::uint16_t(made);
      ++made;
    }
    // Depths from the root (the last node made) down: a parent is always made after its children.
    std::array<std::uint8_t, 2 * N> depth{};
    int deepest = 0;
    for (std::size_t i = made - 1; i-- > 0;) {
      depth[i] = std::uint8_t(depth[parent[i]] + 1);
      if (i < used) deepest = std::max(deepest, int(depth[i]));
    }
    if (deepest <= limit) {
      for (std::size_t i = 0; i < used; ++i) lengths[symbols[i]] = depth[i];
      return lengths;
    }
    for (auto& c : counts) c = (c + 1) / 2;
  }
}

// Canonical codes for the lengths (RFC 1951 section 3.2.2), bit-reversed for LSB-first output.
template <std::size_t N>
std::array<std::uint16_t, N> canonical_codes(const std::array<std::uint8_t, N>& lengths) {
  std::array<int, kMaxCodeLength + 1> per_length{};
  for (std::uint8_t len : lengths) ++per_length[len];
  per_length[0] = 0;
  std::array<std::uint32_t, kMaxCodeLength + 2> next{};
  for (int len = 1, code = 0; len <= kMaxCodeLength; ++len) {
    code = (code + per_length[std::size_t(len) - 1]) << 1;
    next[std::size_t(len)] = std::uint32_t(code);
  }
  std::array<std::uint16_t, N> codes{};
  for (std::size_t s = 0; s < N; ++s) {
    int len = lengths[s];
    if (!len) continue;
    std::uint32_t code = next[std::size_t(len)]++, reversed = 0;
    for (int i = 0; i < len; ++i) reversed |= ((code >> i) & 1u) << (len - 1 - i);
    codes[s] = std::uint16_t(reversed);
  }
  return codes;
}

// Match lengths 3..258 as length codes 257..285 and their extra bits (RFC 1951 section 3.2.5).
struct LengthCode {
  std::uint16_t symbol;
  std::uint8_t extra_bits;
  std::uint8_t extra_value;
};
constexpr std::array<LengthCode, kMaxMatch + 1> make_length_codes() {
  constexpr std::array<int, 29> base = {3,  4,  5,  6,  7,  8,  9,  10, 11,  13,  15,  17,  19,  23, 27,
                                        31, 35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258};
  constexpr std::array<int, 29> extra = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                         2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
  std::array<LengthCode, kMaxMatch + 1> table{};
  for (int length = kMinMatch; length <= kMaxMatch; ++length) {
    int code = 28;
    while (base[std::size_t(code)] > length) --code;
    table[std::size_t(length)] = {std::uint16_t(257 + code), std::uint8_t(extra[std::size_t(code)]),
                                  std::uint8_t(length - base[std::size_t(code)])};
  }
  return table;
}
constexpr std::array<LengthCode, kMaxMatch + 1> kLengthCodes = make_length_codes();

// How many bytes from `from` on equal b, eight at a time.
std::size_t run_length(const std::uint8_t* data, std::size_t from, std::size_t size, std::uint8_t b) {
  const std::uint64_t pattern = 0x0101010101010101ull * b;
  std::size_t i = from;
  for (; i + 8 <= size; i += 8) {
    std::uint64_t word;
    std::memcpy(&word, data + i, 8);
    if (std::uint64_t differ = word ^ pattern) return i - from + std::size_t(__builtin_ctzll(differ) >> 3);
  }
  while (i < size && data[i] == b) ++i;
  return i - from;
}

// The bytes from i on that start no run, up to 8: a byte starts one when the kMinMatch bytes
// after it are copies of it. Eight positions at once, as the bytes of words (x86 and
// WebAssembly are little-endian): the lowest zero byte of the OR of the words' differences is
// the first that starts a run (the zero-byte test may mark bytes above the first, never below).
inline std::size_t literals_before_run(const std::uint8_t* data, std::size_t i) {
  std::uint64_t first, differ = 0;
  std::memcpy(&first, data + i, 8);
  for (std::size_t k = 1; k <= std::size_t(kMinMatch); ++k) {
    std::uint64_t later;
    std::memcpy(&later, data + i + k, 8);
    differ |= first ^ later;
  }
  const std::uint64_t zero_bytes = (differ - 0x0101010101010101ull) & ~differ & 0x8080808080808080ull;
  return zero_bytes ? std::size_t(__builtin_ctzll(zero_bytes) >> 3) : 8;
}

// The piece as literals and distance-1 matches: on_literal(byte), on_match(length). A byte
// followed by at least kMinMatch copies of itself is a literal and then matches covering the
// copies (none shorter than kMinMatch).
template <class OnLiteral, class OnMatch>
void tokenize(std::span<const std::uint8_t> raw, OnLiteral&& on_literal, OnMatch&& on_match) {
  const std::uint8_t* data = raw.data();
  const std::size_t size = raw.size();
  for (std::size_t i = 0; i < size;) {
    // Where the words can be read (8 positions and the kMinMatch bytes after the last), the
    // bytes that start no run go out as literals with no search for a run after each.
    if (i + 8 + kMinMatch <= size) {
      const std::size_t literals = literals_before_run(data, i);
      for (std::size_t k = 0; k < literals; ++k) on_literal(data[i + k]);
      i += literals;
      if (literals == 8) continue;
    }
    const std::uint8_t b = data[i];
    on_literal(b);
    std::size_t run = run_length(data, i + 1, size, b);
    i += 1;
    if (run < std::size_t(kMinMatch)) continue;
    i += run;
    while (run >= std::size_t(kMinMatch)) {
      std::size_t length = std::min<std::size_t>(run, kMaxMatch);
      if (run - length > 0 && run - length < std::size_t(kMinMatch)) length = run - kMinMatch;
      on_match(int(length));
      run -= length;  // never leaves 1 or 2: the last match takes them
    }
  }
}

constexpr std::array<std::uint8_t, 19> kCodeLengthOrder = {16, 17, 18, 0, 8,  7, 9,  6, 10, 5,
                                                           11, 4,  12, 3, 13, 2, 14, 1, 15};

// The code lengths of the block's two codes, run-length coded with the code-length alphabet
// (RFC 1951 section 3.2.7): symbol << 8 | extra bits' value.
std::vector<std::uint16_t> code_length_symbols(std::span<const std::uint8_t> lengths) {
  std::vector<std::uint16_t> out;
  for (std::size_t i = 0; i < lengths.size();) {
    const std::uint8_t len = lengths[i];
    std::size_t run = 1;
    while (i + run < lengths.size() && lengths[i + run] == len) ++run;
    i += run;
    if (len == 0) {
      while (run >= 11) {
        std::size_t n = std::min<std::size_t>(run, 138);
        out.push_back(std::uint16_t(18 << 8 | (n - 11)));
        run -= n;
      }
      if (run >= 3) {
        out.push_back(std::uint16_t(17 << 8 | (run - 3)));
        run = 0;
      }
    } else {
      out.push_back(std::uint16_t(len << 8));
      --run;
      while (run >= 3) {
        std::size_t n = std::min<std::size_t>(run, 6);
        out.push_back(std::uint16_t(16 << 8 | (n - 3)));
        run -= n;
      }
    }
    for (; run > 0; --run) out.push_back(std::uint16_t(len << 8));
  }
  return out;
}

}  // namespace

void deflate_runs(std::span<const std::uint8_t> raw, PieceRole role, std::vector<std::uint8_t>& out,
                  std::size_t keep_prefix) {
  std::array<std::uint32_t, kLiteralCodes> counts{};
  tokenize(raw, [&](std::uint8_t b) { ++counts[b]; },
           [&](int length) { ++counts[kLengthCodes[std::size_t(length)].symbol]; });
  counts[kEndOfBlock] = 1;
  const auto lengths = huffman_lengths(counts, kMaxCodeLength);
  const auto codes = canonical_codes(lengths);
  // Two distance codes of one bit, a complete code, though only distance 1 (code 0) is used.
  const std::size_t literal_count = std::max<std::size_t>(
      257, std::size_t(std::find_if(lengths.rbegin(), lengths.rend(), [](std::uint8_t l) { return l != 0; }).base() -
                       lengths.begin()));
  std::array<std::uint8_t, kLiteralCodes + 2> all_lengths{};
  std::copy_n(lengths.begin(), literal_count, all_lengths.begin());
  all_lengths[literal_count] = all_lengths[literal_count + 1] = 1;
  const auto header_symbols = code_length_symbols(std::span(all_lengths).first(literal_count + 2));
  std::array<std::uint32_t, 19> header_counts{};
  for (std::uint16_t s : header_symbols) ++header_counts[s >> 8];
  const auto header_lengths = huffman_lengths(header_counts, kMaxCodeLengthCodeLength);
  const auto header_codes = canonical_codes(header_lengths);
  std::size_t header_length_count = 19;
  while (header_length_count > 4 && header_lengths[kCodeLengthOrder[header_length_count - 1]] == 0)
    --header_length_count;

  // The worst case: 15 bits a byte, the header, the empty stored block, 8 bytes for the writer.
  out.resize(keep_prefix + raw.size() * 2 + 1024);
  BitWriter bits(out.data() + keep_prefix);
  bits.put(role == PieceRole::last ? 1 : 0, 1);  // BFINAL
  bits.put(2, 2);                                // BTYPE 10: dynamic Huffman codes
  bits.put(literal_count - 257, 5);
  bits.put(2 - 1, 5);
  bits.put(header_length_count - 4, 4);
  for (std::size_t i = 0; i < header_length_count; ++i) bits.put(header_lengths[kCodeLengthOrder[i]], 3);
  for (std::uint16_t s : header_symbols) {
    const int symbol = s >> 8, extra = s & 0xff;
    bits.put(header_codes[std::size_t(symbol)], header_lengths[std::size_t(symbol)]);
    if (symbol == 16) bits.put(std::uint64_t(extra), 2);
    if (symbol == 17) bits.put(std::uint64_t(extra), 3);
    if (symbol == 18) bits.put(std::uint64_t(extra), 7);
  }
  // A match is its length code, the length's extra bits and distance code 0 (one zero bit).
  std::array<std::uint32_t, kMaxMatch + 1> match_bits{};
  std::array<std::uint8_t, kMaxMatch + 1> match_bit_count{};
  for (int length = kMinMatch; length <= kMaxMatch; ++length) {
    const LengthCode& c = kLengthCodes[std::size_t(length)];
    if (!lengths[c.symbol]) continue;
    match_bits[std::size_t(length)] = std::uint32_t(codes[c.symbol]) | std::uint32_t(c.extra_value) << lengths[c.symbol];
    match_bit_count[std::size_t(length)] = std::uint8_t(lengths[c.symbol] + c.extra_bits + 1);
  }
  tokenize(raw, [&](std::uint8_t b) { bits.put(codes[b], lengths[b]); },
           [&](int length) { bits.put(match_bits[std::size_t(length)], match_bit_count[std::size_t(length)]); });
  bits.put(codes[kEndOfBlock], lengths[kEndOfBlock]);
  if (role == PieceRole::middle) {
    bits.put(0, 3);  // BFINAL 0, BTYPE 00: a stored block, empty
    bits.align_to_byte();
    bits.put(0xffff0000u, 32);  // LEN 0, NLEN its complement
  }
  std::uint8_t* end = bits.finish();
  out.resize(std::size_t(end - out.data()));
}

}  // namespace phong::deflate
