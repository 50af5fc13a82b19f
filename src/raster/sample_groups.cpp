// Sample grouping and whole-pixel runs (sample_groups.hpp). The forms for four samples compare
// all of a pixel's (or four pixels') ids at once, with no branch per sample; the tests hold them
// to the one-by-one loops, which every other sample count takes.
#include "sample_groups.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <type_traits>

namespace phong::raster {

namespace {

#if defined(__SSE2__)
// group_samples for four samples without a branch per sample: each sample's id is compared
// with all four at once, giving every sample the count and offset sums of the samples that
// share its id; a sample leads its group where no earlier sample has that id. The leaders are
// written in sample order, so the groups are those of the loop below, in the same order.
int group_four_samples(const std::uint32_t* ids, const std::vector<std::array<int, 2>>& offsets,
                       std::array<SampleGroup, kMaxSamples>& groups) {
  const __m128i id = _mm_loadu_si128(reinterpret_cast<const __m128i*>(ids));
  const __m128i lane = _mm_setr_epi32(0, 1, 2, 3);
  __m128i count = _mm_setzero_si128(), sum_x = count, sum_y = count, follows = count;
  auto each = [&](auto t) {
    const __m128i same = _mm_cmpeq_epi32(id, _mm_shuffle_epi32(id, t.value * 0x55));
    count = _mm_sub_epi32(count, same);  // same is -1 where equal
    sum_x = _mm_add_epi32(sum_x, _mm_and_si128(same, _mm_set1_epi32(offsets[t.value][0])));
    sum_y = _mm_add_epi32(sum_y, _mm_and_si128(same, _mm_set1_epi32(offsets[t.value][1])));
    // A sample after t with t's id is not the first of its group.
    const __m128i after_t = _mm_cmpgt_epi32(lane, _mm_set1_epi32(t.value));
    follows = _mm_or_si128(follows, _mm_and_si128(same, after_t));
  };
  each(std::integral_constant<int, 0>{}), each(std::integral_constant<int, 1>{});
  each(std::integral_constant<int, 2>{}), each(std::integral_constant<int, 3>{});
  const __m128i background = _mm_cmpeq_epi32(id, _mm_set1_epi32(int(kNoTriangle)));
  const __m128i not_leading = _mm_or_si128(follows, background);
  const int leads = ~_mm_movemask_ps(_mm_castsi128_ps(not_leading)) & 0xf;
  alignas(16) std::int32_t counts[4], xs[4], ys[4];
  _mm_store_si128(reinterpret_cast<__m128i*>(counts), count);
  _mm_store_si128(reinterpret_cast<__m128i*>(xs), sum_x);
  _mm_store_si128(reinterpret_cast<__m128i*>(ys), sum_y);
  int group_count = 0;
  for (int s = 0; s < 4; ++s) {  // every sample written, the next place taken only by a leader
    groups[std::size_t(group_count)] = {ids[s], counts[s], xs[s], ys[s]};
    group_count += (leads >> s) & 1;
  }
  return group_count;
}
#endif

}  // namespace

int group_samples(const std::uint32_t* ids, const std::vector<std::array<int, 2>>& offsets,
                  std::array<SampleGroup, kMaxSamples>& groups) {
#if defined(__SSE2__)
  if (offsets.size() == 4) return group_four_samples(ids, offsets, groups);
#endif
  // Most of a frame's pixels show one triangle whole: found without a branch per sample, one
  // group of every sample, as the loop would give it (the sums of integers in any order).
  const int samples = int(offsets.size());
  if (const std::uint32_t id = whole_pixel_id(ids, samples); id != kMixedPixel) {
    if (id == kNoTriangle) return 0;
    int sum_x = 0, sum_y = 0;
    for (const auto& [x, y] : offsets) sum_x += x, sum_y += y;
    groups[0] = {id, samples, sum_x, sum_y};
    return 1;
  }
  return group_samples_one_by_one(ids, offsets, groups);
}

int group_samples_one_by_one(const std::uint32_t* ids,
                             const std::vector<std::array<int, 2>>& offsets,
                             std::array<SampleGroup, kMaxSamples>& groups) {
  int group_count = 0;
  for (std::size_t s = 0; s < offsets.size(); ++s) {
    const std::uint32_t id = ids[s];
    if (id == kNoTriangle) continue;
    int g = 0;
    while (g < group_count && groups[g].triangle != id) ++g;
    if (g == group_count) groups[group_count++] = {id, 0, 0, 0};
    groups[g].count++;
    groups[g].sum_x += offsets[s][0];
    groups[g].sum_y += offsets[s][1];
  }
  return group_count;
}

// No branch per sample: a loop that compares and branches on each sample mispredicts on every
// edge pixel, which was most of the 4-sample Gouraud resolve's time.
void whole_pixel_ids(const std::uint32_t* ids, int samples, int pixels, std::uint32_t* out) {
  int p = 0;  // the pixels the SSE2 loops leave go through the plain one
#if defined(__SSE2__)
  if (samples == 4) {
    // Four pixels at a time: their ids transposed so that each register holds one sample of
    // each pixel, compared with the first sample's.
    const __m128i mixed = _mm_set1_epi32(int(kMixedPixel));
    for (; p + 4 <= pixels; p += 4, ids += 16) {
      const __m128i* four = reinterpret_cast<const __m128i*>(ids);
      const __m128i p0 = _mm_loadu_si128(four), p1 = _mm_loadu_si128(four + 1);
      const __m128i p2 = _mm_loadu_si128(four + 2), p3 = _mm_loadu_si128(four + 3);
      const __m128i low01 = _mm_unpacklo_epi32(p0, p1), high01 = _mm_unpackhi_epi32(p0, p1);
      const __m128i low23 = _mm_unpacklo_epi32(p2, p3), high23 = _mm_unpackhi_epi32(p2, p3);
      const __m128i s0 = _mm_unpacklo_epi64(low01, low23), s1 = _mm_unpackhi_epi64(low01, low23);
      const __m128i s2 = _mm_unpacklo_epi64(high01, high23),
                    s3 = _mm_unpackhi_epi64(high01, high23);
      const __m128i same = _mm_and_si128(
          _mm_cmpeq_epi32(s0, s1), _mm_and_si128(_mm_cmpeq_epi32(s0, s2), _mm_cmpeq_epi32(s0, s3)));
      const __m128i id = _mm_or_si128(_mm_and_si128(same, s0), _mm_andnot_si128(same, mixed));
      _mm_storeu_si128(reinterpret_cast<__m128i*>(out + p), id);
    }
  }
#endif
  for (; p < pixels; ++p, ids += samples) out[p] = whole_pixel_id(ids, samples);
}

std::uint32_t whole_pixel_id(const std::uint32_t* ids, int samples) {
#if defined(__SSE2__)
  if (samples % 4 == 0) {
    const __m128i first = _mm_set1_epi32(int(ids[0]));
    __m128i differ = _mm_setzero_si128();
    for (int s = 0; s < samples; s += 4)
      differ = _mm_or_si128(
          differ, _mm_xor_si128(first, _mm_loadu_si128(reinterpret_cast<const __m128i*>(ids + s))));
    const bool same = _mm_movemask_epi8(_mm_cmpeq_epi32(differ, _mm_setzero_si128())) == 0xffff;
    return same ? ids[0] : kMixedPixel;
  }
#endif
  std::uint32_t differ = 0;
  for (int s = 1; s < samples; ++s) differ |= ids[s] ^ ids[0];
  return differ == 0 ? ids[0] : kMixedPixel;
}

// Four ids at a time: a run's length is hard to predict, so the
// one-at-a-time loop was a fifth of the Phong resolve, most of it a branch missed per run.
int run_end(const std::uint32_t* ids, int begin, int last) {
  const std::uint32_t id = ids[begin];
  int end = begin + 1;
#if defined(__SSE2__)
  const __m128i wanted = _mm_set1_epi32(int(id));
  for (; end + 4 <= last + 1; end += 4) {
    const __m128i four = _mm_loadu_si128(reinterpret_cast<const __m128i*>(ids + end));
    const int same = _mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(four, wanted)));
    if (same != 0xf) return end + __builtin_ctz(~unsigned(same));
  }
#endif
  while (end <= last && ids[end] == id) ++end;
  return end;
}

}  // namespace phong::raster
