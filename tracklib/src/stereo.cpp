/* stereo.cpp - block-matching disparity (SAD on an x-Sobel prefilter) over a window and a range: the lane and narrow matchers, the range guard and tlStereoCompute. */
#include "stereo_internal.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <type_traits>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

/* Why a hand-written matcher rather than cv::StereoBM: tracking asks for a
 * ~100x100 window with a range of ~17 disparities starting anywhere, and
 * StereoBM only does full rows with numDisparities a multiple of 16 and
 * invalidates a left band numDisparities wide. The algorithm is StereoBM's
 * (x-Sobel prefilter clipped to +-cap, SAD over a square block with running
 * sums along columns then rows, texture and uniqueness rejection,
 * equiangular sub-pixel), restricted to the window and the range asked for.
 *
 * Sub-pixel: the offset from the winning disparity d comes from the costs
 * c- at d - 1, c at d and c+ at d + 1. A SAD cost rises linearly on both
 * sides of its minimum (|L - R| grows with the shift times the gradient),
 * so the fit is two lines of opposite slopes through the three costs (the
 * equiangular fit; StereoBM's denominator p + n - 2c + |p - n| is the
 * same): offset = (c- - c+) / (2 (max(c-, c+) - c)). A parabola through a
 * V-shaped cost underestimates the offset (a true 0.25 reads 0.17) and
 * crowds the disparities towards whole pixels ("pixel locking"): on
 * fractional shifts of a band-limited texture its mean error was -0.07 px at
 * .2 and +0.07 at .8 (+0.003 and -0.002 equiangular), and on Aloe 30.6 % of
 * the valid disparities lay within 0.1 px of a whole pixel (17.6 %
 * equiangular, 20 % without locking; test_stereo measures both). Shimizu &
 * Okutomi ("Sub-pixel estimation error cancellation on area-based
 * matching", IJCV 2005) analyse the locking and which fit suits which cost:
 * the parabola SSD, the equiangular line SAD. */

namespace tl_stereo {
namespace {

/* Disparity lanes are padded to a multiple of this (one SSE2 register of int16). */
constexpr int kLanes = 8;
/* A lane that may not win: above any real block cost. */
constexpr int16_t kCostExcluded = 0x7FFF;
/* The range guard rejects a pixel when a disparity past the range costs
 * less than 1/kGuardCostFactor of the best inside it (see computeDisparity):
 * the poster's edge pixels cost 23 times less at the true disparity; at 2
 * the guard also took blocks straddling the head and the wall (the walking
 * head median 2.0 -> past 2 cm), at 6 it keeps them. */
constexpr int kGuardCostFactor = 6;
/* ... and also, when the best past the range is as good as the best inside
 * (within the uniqueness ratio) and the one inside is a good match: a block
 * cost at most 1/kGuardGoodMatchFactor of the block's texture (the sum of
 * |prefiltered - cap|, which a mismatch costs about as much as). That is a
 * periodic texture, whose aliases all match well: inside a striped
 * poster's 4 px period every alias costs 0 (JPEG scenes), so no factor
 * separates them, and the range's own uniqueness test only sees the aliases
 * inside it. A block straddling the head and the wall matches the wall about
 * as well as the head, but neither well (SAD 0.8 of the texture; a face's
 * own match 0.2): those pixels stay. */
constexpr int kGuardGoodMatchFactor = 4;

/* GCC vector types, for both matchers: one source, compiled for SSE2 and
 * AVX2 where the caller has target_clones. Every vector function here has
 * internal linkage: no ABI to keep. */
#pragma GCC diagnostic ignored "-Wpsabi"
typedef int16_t I16x16 __attribute__((vector_size(32)));
typedef uint8_t U8x16 __attribute__((vector_size(16)));
typedef uint8_t U8x32 __attribute__((vector_size(32)));
typedef int32_t I32x16 __attribute__((vector_size(64)));
typedef uint32_t U32x16 __attribute__((vector_size(64)));
typedef float F32x16 __attribute__((vector_size(64)));
template <typename V> inline __attribute__((always_inline)) V loadVec(const void *from)
{
    V v;
    std::memcpy(&v, from, sizeof v);
    return v;
}
template <typename V> inline __attribute__((always_inline)) void storeVec(void *to, const V &v) { std::memcpy(to, &v, sizeof v); }

inline __attribute__((always_inline)) I16x16 absDiffWide(U8x16 a, U8x16 b)
{
    /* max - min: x86 has no unsigned byte compare, so `a > b ? a - b : b - a`
     * took 4 more instructions (sign flips, a compare and a blend) */
    const U8x16 diff = (a > b ? a : b) - (a < b ? a : b);
    /* widened as bytes interleaved with zeros: one vpmovzxbw on AVX2, where
     * GCC 12 makes __builtin_convertvector four instructions (little-endian,
     * as the x86 targets of target_clones are) */
    const U8x32 wide = __builtin_shufflevector(diff, U8x16{}, 0, 16, 1, 16, 2, 16, 3, 16, 4, 16, 5, 16, 6, 16, 7, 16,
                                               8, 16, 9, 16, 10, 16, 11, 16, 12, 16, 13, 16, 14, 16, 15, 16);
    I16x16 words;
    std::memcpy(&words, &wide, sizeof words);
    return words;
}

/* |a - b| of 32 bytes widened to two vectors of 16 words (bytes 0-15 in
 * `low`, 16-31 in `high`): the byte arithmetic once for 32 values on AVX2
 * (one register), where absDiffWide on each half takes it twice. */
inline __attribute__((always_inline)) void absDiffWide32(U8x32 a, U8x32 b, I16x16 &low, I16x16 &high)
{
    const U8x32 diff = (a > b ? a : b) - (a < b ? a : b);
    const U8x16 lowBytes = __builtin_shufflevector(diff, diff, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
    const U8x16 highBytes =
        __builtin_shufflevector(diff, diff, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31);
    const U8x32 lowWide = __builtin_shufflevector(lowBytes, U8x16{}, 0, 16, 1, 16, 2, 16, 3, 16, 4, 16, 5, 16, 6, 16,
                                                  7, 16, 8, 16, 9, 16, 10, 16, 11, 16, 12, 16, 13, 16, 14, 16, 15, 16);
    const U8x32 highWide = __builtin_shufflevector(highBytes, U8x16{}, 0, 16, 1, 16, 2, 16, 3, 16, 4, 16, 5, 16, 6,
                                                   16, 7, 16, 8, 16, 9, 16, 10, 16, 11, 16, 12, 16, 13, 16, 14, 16, 15,
                                                   16);
    std::memcpy(&low, &lowWide, sizeof low);
    std::memcpy(&high, &highWide, sizeof high);
}

/* Slides the column costs down one row: adds the absolute differences of
 * the row entering the block and removes those of the row leaving it (or,
 * with `leaveLeft` NULL, only adds). `*Left` hold the left prefiltered values
 * of columns xa .. xa+columns-1; `*Right` the right row reversed so that lane
 * k of column c is right[(columns-1 - c) + k]. 16-bit wrap-around in the
 * intermediate is harmless: the true sums fit. */
inline __attribute__((always_inline)) void slideColumns(int16_t *__restrict columnCost,
                                                        const uint8_t *__restrict enterLeft,
                                                        const uint8_t *__restrict enterRight,
                                                        const uint8_t *__restrict leaveLeft,
                                                        const uint8_t *__restrict leaveRight, int columns, int lanes)
{
    for (int c = 0; c < columns; ++c) {
        int16_t *__restrict cost = columnCost + static_cast<size_t>(c) * lanes;
        const uint8_t *in = enterRight + (columns - 1 - c);
#if defined(__SSE2__)
        const __m128i zero = _mm_setzero_si128();
        const __m128i lIn = _mm_set1_epi8(static_cast<char>(enterLeft[c]));
        /* |a - b| of uint8 is sat(a - b) | sat(b - a). */
        auto absDiff16 = [](__m128i a, __m128i b) { return _mm_or_si128(_mm_subs_epu8(a, b), _mm_subs_epu8(b, a)); };
        /* 16 lanes a step in vector types (one AVX2 register, two SSE2
         * ones), the last 8 with SSE2: the same integer sums either way. */
        const U8x16 lInWide = U8x16{} + enterLeft[c];
        if (leaveLeft) {
            const uint8_t *out = leaveRight + (columns - 1 - c);
            const __m128i lOut = _mm_set1_epi8(static_cast<char>(leaveLeft[c]));
            const U8x16 lOutWide = U8x16{} + leaveLeft[c];
            const U8x32 lIn32 = U8x32{} + enterLeft[c], lOut32 = U8x32{} + leaveLeft[c];
            int k = 0;
            for (; k + 32 <= lanes; k += 32) {
                I16x16 inLow, inHigh, outLow, outHigh;
                absDiffWide32(lIn32, loadVec<U8x32>(in + k), inLow, inHigh);
                absDiffWide32(lOut32, loadVec<U8x32>(out + k), outLow, outHigh);
                storeVec(cost + k, loadVec<I16x16>(cost + k) + inLow - outLow);
                storeVec(cost + k + 16, loadVec<I16x16>(cost + k + 16) + inHigh - outHigh);
            }
            for (; k + 16 <= lanes; k += 16)
                storeVec(cost + k, loadVec<I16x16>(cost + k) + absDiffWide(lInWide, loadVec<U8x16>(in + k)) -
                                       absDiffWide(lOutWide, loadVec<U8x16>(out + k)));
            for (; k < lanes; k += kLanes) {
                const __m128i adIn = absDiff16(lIn, _mm_loadl_epi64(reinterpret_cast<const __m128i *>(in + k)));
                const __m128i adOut = absDiff16(lOut, _mm_loadl_epi64(reinterpret_cast<const __m128i *>(out + k)));
                __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i *>(cost + k));
                v = _mm_sub_epi16(_mm_add_epi16(v, _mm_unpacklo_epi8(adIn, zero)), _mm_unpacklo_epi8(adOut, zero));
                _mm_storeu_si128(reinterpret_cast<__m128i *>(cost + k), v);
            }
        } else {
            const U8x32 lIn32 = U8x32{} + enterLeft[c];
            int k = 0;
            for (; k + 32 <= lanes; k += 32) {
                I16x16 inLow, inHigh;
                absDiffWide32(lIn32, loadVec<U8x32>(in + k), inLow, inHigh);
                storeVec(cost + k, loadVec<I16x16>(cost + k) + inLow);
                storeVec(cost + k + 16, loadVec<I16x16>(cost + k + 16) + inHigh);
            }
            for (; k + 16 <= lanes; k += 16)
                storeVec(cost + k, loadVec<I16x16>(cost + k) + absDiffWide(lInWide, loadVec<U8x16>(in + k)));
            for (; k < lanes; k += kLanes) {
                const __m128i adIn = absDiff16(lIn, _mm_loadl_epi64(reinterpret_cast<const __m128i *>(in + k)));
                __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i *>(cost + k));
                _mm_storeu_si128(reinterpret_cast<__m128i *>(cost + k),
                                 _mm_add_epi16(v, _mm_unpacklo_epi8(adIn, zero)));
            }
        }
#else
        const int lIn = enterLeft[c];
        if (leaveLeft) {
            const uint8_t *out = leaveRight + (columns - 1 - c);
            const int lOut = leaveLeft[c];
            for (int k = 0; k < lanes; ++k)
                cost[k] = static_cast<int16_t>(cost[k] + std::abs(lIn - in[k]) - std::abs(lOut - out[k]));
        } else {
            for (int k = 0; k < lanes; ++k)
                cost[k] = static_cast<int16_t>(cost[k] + std::abs(lIn - in[k]));
        }
#endif
    }
}

/* Result of the winner-take-all search over one pixel's cost lanes. */
struct Winner {
    int lane;       /* best lane (the smallest among equal costs), -1 when none */
    int cost;       /* its cost                                                 */
    bool ambiguous; /* another lane, more than one away, is within the ratio    */
};

/* Slides the block costs one column right (block += enter - leave; with
 * `enter` NULL the block is taken as it is), then returns the lowest-cost
 * lane, rejected when another lane more than one away costs within
 * uniquenessRatio % of it. With `Masked`, lanes where exclude[k] is
 * kCostExcluded never win (padding, or the left border); without, all
 * lanes are real. With `search` false only the slide is done. */
template <bool Masked>
inline __attribute__((always_inline)) Winner slideAndSearch(int16_t *__restrict block, const int16_t *__restrict enter,
                      const int16_t *__restrict leave, const int16_t *__restrict exclude,
                      int lanes, int uniquenessRatio, bool search)
{
#if defined(__SSE2__)
    /* 16 lanes a step in vector types (one AVX2 register), the last 8 with
     * SSE2; the minima of both folded together (the same minimum). */
    I16x16 minWide = I16x16{} + kCostExcluded;
    int k0 = 0;
    for (; k0 + 16 <= lanes; k0 += 16) {
        I16x16 v = loadVec<I16x16>(block + k0);
        if (enter) {
            v = v + loadVec<I16x16>(enter + k0) - loadVec<I16x16>(leave + k0);
            storeVec(block + k0, v);
        }
        if (Masked) {
            const I16x16 e = loadVec<I16x16>(exclude + k0);
            v = v > e ? v : e;
        }
        minWide = v < minWide ? v : minWide;
    }
    __m128i minCost, minHigh;
    std::memcpy(&minCost, &minWide, sizeof minCost);
    std::memcpy(&minHigh, reinterpret_cast<const char *>(&minWide) + sizeof minCost, sizeof minHigh);
    minCost = _mm_min_epi16(minCost, minHigh);
    for (int k = k0; k < lanes; k += kLanes) {
        __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i *>(block + k));
        if (enter) {
            v = _mm_add_epi16(v, _mm_loadu_si128(reinterpret_cast<const __m128i *>(enter + k)));
            v = _mm_sub_epi16(v, _mm_loadu_si128(reinterpret_cast<const __m128i *>(leave + k)));
            _mm_storeu_si128(reinterpret_cast<__m128i *>(block + k), v);
        }
        if (Masked)
            v = _mm_max_epi16(v, _mm_loadu_si128(reinterpret_cast<const __m128i *>(exclude + k)));
        minCost = _mm_min_epi16(minCost, v);
    }
    if (!search)
        return {-1, 0, false};
    /* Horizontal minimum, broadcast to all lanes. */
    __m128i m = minCost;
    m = _mm_min_epi16(m, _mm_shuffle_epi32(m, _MM_SHUFFLE(1, 0, 3, 2)));
    m = _mm_min_epi16(m, _mm_shuffle_epi32(m, _MM_SHUFFLE(2, 3, 0, 1)));
    m = _mm_min_epi16(m, _mm_shufflelo_epi16(_mm_shufflehi_epi16(m, _MM_SHUFFLE(2, 3, 0, 1)), _MM_SHUFFLE(2, 3, 0, 1)));
    const int best = static_cast<int16_t>(_mm_cvtsi128_si32(m));
    if (best >= kCostExcluded)
        return {-1, best, false};
    /* One more pass, branch-free: bitmaps of the lanes holding the minimum
     * and of the lanes within the uniqueness threshold, 16 lanes a step
     * (the block is padded to 16 with kCostExcluded). Unique when the
     * threshold lanes all lie within one lane of the first minimum. */
    const int threshold = uniquenessRatio > 0 ? std::min<int>(best + static_cast<unsigned>(best * uniquenessRatio) / 100u, kCostExcluded - 1)
                                              : best;
    const __m128i limit = _mm_set1_epi16(static_cast<short>(threshold + 1));
    if (lanes <= 64) {
        /* The common case (tracking windows, 64 disparities): one bitmap. */
        uint64_t nearBits = 0, bestBits = 0;
        for (int k = 0; k < lanes; k += 2 * kLanes) {
            __m128i v0 = _mm_loadu_si128(reinterpret_cast<const __m128i *>(block + k));
            __m128i v1 = _mm_loadu_si128(reinterpret_cast<const __m128i *>(block + k + kLanes));
            if (Masked) {
                v0 = _mm_max_epi16(v0, _mm_loadu_si128(reinterpret_cast<const __m128i *>(exclude + k)));
                v1 = _mm_max_epi16(v1, _mm_loadu_si128(reinterpret_cast<const __m128i *>(exclude + k + kLanes)));
            }
            nearBits |= uint64_t{static_cast<unsigned>(_mm_movemask_epi8(
                            _mm_packs_epi16(_mm_cmplt_epi16(v0, limit), _mm_cmplt_epi16(v1, limit))))}
                        << k;
            bestBits |= uint64_t{static_cast<unsigned>(_mm_movemask_epi8(
                            _mm_packs_epi16(_mm_cmpeq_epi16(v0, m), _mm_cmpeq_epi16(v1, m))))}
                        << k;
        }
        const int bestLane = __builtin_ctzll(bestBits);
        /* clear the winner and its neighbours: lanes bestLane-1 .. bestLane+1 */
        nearBits &= ~(bestLane > 0 ? uint64_t{7} << (bestLane - 1) : uint64_t{3});
        return {bestLane, best, uniquenessRatio > 0 && nearBits != 0};
    }
    uint64_t nearBits = 0, bestBits = 0; /* 64 lanes at a time */
    int bestLane = -1;
    bool ambiguous = false;
    int earlierNear = -1; /* lane 63 of a block before the winner's, when near */
    for (int base = 0; base < lanes; base += 64) {
        const int end = std::min(lanes, base + 64);
        for (int k = base; k < end; k += 2 * kLanes) {
            __m128i v0 = _mm_loadu_si128(reinterpret_cast<const __m128i *>(block + k));
            __m128i v1 = _mm_loadu_si128(reinterpret_cast<const __m128i *>(block + k + kLanes));
            if (Masked) {
                v0 = _mm_max_epi16(v0, _mm_loadu_si128(reinterpret_cast<const __m128i *>(exclude + k)));
                v1 = _mm_max_epi16(v1, _mm_loadu_si128(reinterpret_cast<const __m128i *>(exclude + k + kLanes)));
            }
            const uint64_t nearMask = static_cast<unsigned>(_mm_movemask_epi8(
                _mm_packs_epi16(_mm_cmplt_epi16(v0, limit), _mm_cmplt_epi16(v1, limit))));
            const uint64_t bestMask = static_cast<unsigned>(_mm_movemask_epi8(
                _mm_packs_epi16(_mm_cmpeq_epi16(v0, m), _mm_cmpeq_epi16(v1, m))));
            nearBits |= nearMask << (k - base);
            bestBits |= bestMask << (k - base);
        }
        if (bestLane < 0 && bestBits) {
            bestLane = base + __builtin_ctzll(bestBits);
            /* a threshold lane in an earlier block of 64: only the winner's
             * left neighbour may be there */
            ambiguous = ambiguous || (earlierNear >= 0 && earlierNear < bestLane - 1);
        }
        /* Threshold lanes outside the winner's +-1, in this block of 64. */
        if (uniquenessRatio > 0 && nearBits) {
            if (bestLane < 0) {
                if (earlierNear >= 0 || nearBits != (uint64_t{1} << 63))
                    ambiguous = true;
                earlierNear = base + 63;
            } else {
                const int relative = bestLane - base; /* -1: the previous block's last lane */
                if (relative >= 0) /* lanes relative-1 .. relative+1 (past 63: next block) */
                    nearBits &= ~(relative > 0 ? uint64_t{7} << (relative - 1) : uint64_t{3});
                else if (relative == -1)
                    nearBits &= ~uint64_t{1};
                ambiguous = ambiguous || nearBits != 0;
            }
        }
        nearBits = bestBits = 0;
    }
    return {bestLane, best, ambiguous};
#else
    if (enter)
        for (int k = 0; k < lanes; ++k)
            block[k] = static_cast<int16_t>(block[k] + enter[k] - leave[k]);
    if (!search)
        return {-1, 0, false};
    auto costOf = [&](int k) { return Masked ? std::max(block[k], exclude[k]) : block[k]; };
    int best = kCostExcluded, bestLane = -1;
    for (int k = 0; k < lanes; ++k)
        if (costOf(k) < best) {
            best = costOf(k);
            bestLane = k;
        }
    bool ambiguous = false;
    if (bestLane >= 0 && uniquenessRatio > 0) {
        const int threshold = std::min(best + best * uniquenessRatio / 100, kCostExcluded - 1);
        for (int k = 0; k < lanes; ++k)
            if ((k < bestLane - 1 || k > bestLane + 1) && costOf(k) <= threshold)
                ambiguous = true;
    }
    return {bestLane, best, ambiguous};
#endif
}

} // namespace

bool validParams(const tlStereoParams &params)
{
    return params.blockSize >= kMinBlockSize && params.blockSize <= kMaxBlockSize &&
           params.blockSize % 2 == 1 && params.textureThreshold >= 0 &&
           params.uniquenessRatio >= 0 && params.uniquenessRatio <= 1000 &&
           params.rangeGuard >= 0 && params.rangeGuard <= kMaxDisparities;
}


MatchGeometry matchGeometry(int width, int height, const tlWindow &window, int minDisp, int maxDisp,
                            int blockSize)
{
    MatchGeometry g{};
    const int radius = blockSize / 2;
    /* Pixels whose left block stays inside the image. */
    g.outX0 = std::max(window.x, radius);
    g.outX1 = std::min(window.x + window.width, width - radius);
    g.outY0 = std::max(window.y, radius);
    g.outY1 = std::min(window.y + window.height, height - radius);
    /* d <= x - radius keeps the right block inside the image: nothing to search left of that. */
    g.firstX = std::max(g.outX0, radius + minDisp);
    g.empty = g.firstX >= g.outX1 || g.outY0 >= g.outY1;
    if (g.empty)
        return g;
    g.numDisp = maxDisp - minDisp + 1;
    g.lanes = (g.numDisp + kLanes - 1) / kLanes * kLanes;
    /* Columns x' in [xa, xb) feed the block sums of pixels [firstX, outX1). */
    g.xa = g.firstX - radius;
    g.xb = g.outX1 + radius;
    g.columns = g.xb - g.xa;
    g.ya = g.outY0 - radius;
    g.yb = g.outY1 + radius;
    /* Right columns x' - d for d in [minDisp, minDisp + lanes): lanes past
     * maxDisp or left of the image read zero and are masked before the search. */
    g.rightX1 = g.xb - minDisp; /* exclusive */
    g.rightX0 = std::max(g.xa - minDisp - g.lanes + 1, 0);
    return g;
}

namespace {

/* A guarded narrow range searched in one pass (see computeDisparity): the
 * range's lanes among the searched ones; the others are the guard's bands. */
struct NarrowGuard {
    int rangeLo, rangeHi;
};
/* ... when the guarded span is at most this many disparities. */
constexpr int kGuardedNarrowMax = 72;

#if defined(__GNUC__)
#define TL_HAVE_NARROW_MATCHER 1
/* The narrow-range matcher (tracking: a window and a handful of
 * disparities). The lane layout above keeps one pixel's disparities in a
 * register, so with 6 disparities most of every register is padding and the
 * per-pixel winner search dominates. Here the registers run along x instead
 * (16 pixels of one disparity): column sums, box sums, winner, uniqueness
 * and sub-pixel are all done 16 pixels at a time, and the work per pixel is
 * proportional to the number of disparities. Same costs and the same rules
 * as the lane matcher, so the same output to the bit (test_stereo's
 * EveryMatcherGivesTheReferenceBits checks both against a per-pixel
 * reference on random pairs, windows, ranges and settings). GCC vector
 * extensions: one source, compiled for SSE2 and AVX2 (target_clones picks
 * at load time). */
constexpr int kNarrowWidth = 16; /* pixels per vector */
/* Ranges up to this many disparities take the narrow matcher: a 120x115
 * window costs 123 us at 4 disparities, 139 at 6, 215 at 16 against the lane
 * matcher's 194, 202, 252 (AVX2 machine). A hand's search box (35
 * disparities) is about a fifth faster with it too (640x480: 12.3 against
 * 15.3 ms, 21 disparities 9.9 against 13.0, on a loaded machine); the full
 * 64 stay with the lane matcher, which is faster there (19.3 against
 * 21.5 ms). Both give the same output to the bit at any range (checked on
 * 3000 random windows, ranges of 1-64, block sizes, thresholds and guards
 * of the Aloe pair when this was raised from 16). */
constexpr int kNarrowMaxDisparities = 40;

inline __attribute__((always_inline)) bool isZero(I16x16 v)
{
    uint64_t words[sizeof v / sizeof(uint64_t)];
    std::memcpy(words, &v, sizeof v);
    uint64_t any = 0;
    for (uint64_t w : words)
        any |= w;
    return any == 0;
}

/* Sums of `length` consecutive values: out[j] = sum in[j .. j+length-1] for
 * j in [0, count), by doubling (sums of 1, 2, 4, 8 .. values, then the
 * binary digits of `length`); `work` holds 5 scratch rows of `stride`
 * int16 (stride >= count + length + kNarrowWidth). int16 wrap-around is
 * harmless: the true sums fit. */
inline __attribute__((always_inline)) void boxSums(const int16_t *in, int count, int length, int16_t *work, int stride, int16_t *out)
{
    const int16_t *level[5] = {in, nullptr, nullptr, nullptr, nullptr};
    int levels = 1, reach = count + length; /* entries needed at level 0 */
    for (int width = 1; 2 * width <= length; width *= 2, ++levels) {
        const int16_t *from = level[levels - 1];
        int16_t *to = work + static_cast<size_t>(levels - 1) * stride;
        const int n = reach - width;
        for (int j = 0; j < n; j += kNarrowWidth)
            storeVec(to + j, loadVec<I16x16>(from + j) + loadVec<I16x16>(from + j + width));
        level[levels] = to;
        reach = n;
    }
    /* The binary digits of `length`, each a level read at its offset,
     * decided once rather than for every 16 sums (the decision cost as much
     * as the adds); the sums are the same whatever their order (wrap-around
     * arithmetic), so the output is too. */
    const int16_t *terms[5];
    int termCount = 0, offset = 0;
    for (int bit = levels - 1; bit >= 0; --bit)
        if (length & (1 << bit)) {
            terms[termCount++] = level[bit] + offset;
            offset += 1 << bit;
        }
    switch (termCount) {
    case 1:
        for (int j = 0; j < count; j += kNarrowWidth)
            storeVec(out + j, loadVec<I16x16>(terms[0] + j));
        break;
    case 2:
        for (int j = 0; j < count; j += kNarrowWidth)
            storeVec(out + j, loadVec<I16x16>(terms[0] + j) + loadVec<I16x16>(terms[1] + j));
        break;
    case 3:
        for (int j = 0; j < count; j += kNarrowWidth)
            storeVec(out + j, loadVec<I16x16>(terms[0] + j) + loadVec<I16x16>(terms[1] + j) +
                                  loadVec<I16x16>(terms[2] + j));
        break;
    default:
        for (int j = 0; j < count; j += kNarrowWidth) {
            I16x16 sum = loadVec<I16x16>(terms[0] + j) + loadVec<I16x16>(terms[1] + j) +
                         loadVec<I16x16>(terms[2] + j) + loadVec<I16x16>(terms[3] + j);
            for (int t = 4; t < termCount; ++t)
                sum += loadVec<I16x16>(terms[t] + j);
            storeVec(out + j, sum);
        }
    }
}

/* min(best + best * ratio / 100, kCostExcluded - 1) for 16 costs (>= 0), in
 * two halves of 8: GCC splits a 16 x int32 vector's narrowing to int16 into
 * scalar moves on AVX2 (166 instructions, 60 this way). */
typedef int16_t I16x8 __attribute__((vector_size(16)));
typedef uint32_t U32x8 __attribute__((vector_size(32)));
inline __attribute__((always_inline)) I16x16 uniquenessThreshold(I16x16 best, unsigned ratio)
{
    auto half = [ratio](I16x8 costs) {
        U32x8 wide = __builtin_convertvector(costs, U32x8);
        wide = wide + wide * ratio / 100u;
        wide = wide < kCostExcluded - 1u ? wide : U32x8{} + (kCostExcluded - 1u);
        return __builtin_convertvector(wide, I16x8);
    };
    const I16x8 low = __builtin_shufflevector(best, best, 0, 1, 2, 3, 4, 5, 6, 7);
    const I16x8 high = __builtin_shufflevector(best, best, 8, 9, 10, 11, 12, 13, 14, 15);
    return __builtin_shufflevector(half(low), half(high), 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
}

/* The range guard's rule (computeDisparity) for 16 pixels: -1 where `past`,
 * the best cost past the range, is under 1/kGuardCostFactor of the best
 * inside (`inside`), or within the uniqueness ratio of it while that is a
 * good match for the block's `texture`. int32: the products overflow int16.
 * Both tests only get truer as `past` falls, so a lower bound of `past`
 * that fails them proves the pixel kept. */
inline __attribute__((always_inline)) I32x16 guardRule(I16x16 past, I16x16 inside, I16x16 texture, int uniquenessRatio)
{
    const I32x16 in = __builtin_convertvector(inside, I32x16), out = __builtin_convertvector(past, I32x16);
    const I32x16 muchBetter = kGuardCostFactor * out < in;
    if (uniquenessRatio <= 0)
        return muchBetter;
    const I32x16 periodic = (out <= in + in * uniquenessRatio / 100) &
                            (kGuardGoodMatchFactor * in <= __builtin_convertvector(texture, I32x16));
    return muchBetter | periodic;
}

/* The same rule in int16, exact where `threshold` (the range's uniqueness
 * threshold, min(inside + inside * ratio / 100, kCostExcluded - 1)) never
 * clamps for a real cost (computeNarrow checks): a past cost above
 * 32767 / kGuardCostFactor is never 6 times better than any cost, an
 * inside cost above 32767 / kGuardGoodMatchFactor never a good match for a
 * texture (below 21 * 21 * 31), so the products that would overflow int16
 * are masked. Half the instructions of the int32 rule. */
inline __attribute__((always_inline)) I16x16 guardRuleNarrow(I16x16 past, I16x16 inside, I16x16 threshold,
                                                             I16x16 texture, int uniquenessRatio)
{
    constexpr int16_t kPastLimit = 32767 / kGuardCostFactor, kInsideLimit = 32767 / kGuardGoodMatchFactor;
    const I16x16 muchBetter = (past <= kPastLimit) & (past * static_cast<int16_t>(kGuardCostFactor) < inside);
    if (uniquenessRatio <= 0)
        return muchBetter;
    const I16x16 periodic = (past <= threshold) & (inside <= kInsideLimit) &
                            (inside * static_cast<int16_t>(kGuardGoodMatchFactor) <= texture);
    return muchBetter | periodic;
}

/* The best cost in the guard's bands for 16 pixels (lanes k <= lastUsable
 * only, as each band's own search masks them): the lowest band cost stands
 * for both bands, as the rule only gets truer as it falls. */
inline __attribute__((always_inline)) I16x16 guardBandBest(const int16_t *blockCost, int padded, int searched,
                                                           const NarrowGuard &guard, I16x16 lastUsable)
{
    const I16x16 excludedCost = I16x16{} + kCostExcluded;
    I16x16 past = excludedCost;
    auto band = [&](int from, int to) {
        for (int k = from; k < to; ++k) {
            I16x16 cost = loadVec<I16x16>(blockCost + static_cast<size_t>(k) * padded);
            cost = static_cast<int16_t>(k) > lastUsable ? excludedCost : cost;
            past = cost < past ? cost : past;
        }
    };
    band(0, guard.rangeLo);
    band(guard.rangeHi + 1, searched);
    return past;
}

/* Half `h` (pixels 8h .. 8h+7) of 16 pixels' disparities: whole + slope /
 * (2 rise) where `refine`, whole alone elsewhere, TL_DISP_INVALID where
 * `invalid`. In 8-wide halves: one AVX2 register of float each (GCC split
 * a 16-wide float select into scalar branches, 390 instructions). */
typedef float F32x8 __attribute__((vector_size(32)));
typedef int32_t I32x8 __attribute__((vector_size(32)));
inline __attribute__((always_inline)) I32x8 halfOf(I16x16 v, int h)
{
    const I16x8 half = h == 0 ? __builtin_shufflevector(v, v, 0, 1, 2, 3, 4, 5, 6, 7)
                              : __builtin_shufflevector(v, v, 8, 9, 10, 11, 12, 13, 14, 15);
    return __builtin_convertvector(half, I32x8);
}
inline __attribute__((always_inline)) void subpixelHalf(I16x16 slope, I16x16 rise, I16x16 refine, I16x16 whole,
                                                        I16x16 invalid, int h, F32x8 &out)
{
    const F32x8 riseF = __builtin_convertvector(halfOf(rise, h), F32x8);
    const F32x8 quotient = __builtin_convertvector(halfOf(slope, h), F32x8) / (2.0f * riseF);
    const F32x8 offset = halfOf(refine, h) ? quotient : F32x8{};
    const F32x8 disparity = __builtin_convertvector(halfOf(whole, h), F32x8) + offset;
    out = halfOf(invalid, h) ? F32x8{} + TL_DISP_INVALID : disparity;
}

__attribute__((target_clones("avx2", "default")))
void computeNarrow(const cv::Mat &leftFiltered, const cv::Mat &rightPadded, const MatchGeometry &g,
                   int searchMin, const tlStereoParams &params, cv::Mat &out, cv::Mat *bestCost,
                   const NarrowGuard *guard)
{
    const int radius = params.blockSize / 2, blockSize = params.blockSize;
    /* `searched` lanes from searchMin feed the sums; the winner is chosen
     * among the range's numDisp from minDisp (all of them without a guard). */
    const int searched = g.numDisp, columns = g.columns;
    const int rangeLo = guard ? guard->rangeLo : 0;
    const int numDisp = guard ? guard->rangeHi - guard->rangeLo + 1 : searched;
    const int minDisp = searchMin + rangeLo;
    const int outputs = g.outX1 - g.firstX; /* block j covers columns j .. j + blockSize - 1 */
    /* a row's sums are read 16 at a time up to the row's columns (rounded
     * up): past that, the next row's, which no kept sum depends on */
    const int padded = (columns + kNarrowWidth - 1) / kNarrowWidth * kNarrowWidth;
    /* Column sums, one row of `padded` per lane and the texture's, laid
     * out so that the rows boxed along x are contiguous and one boxSums
     * call takes them all (the per-row set-up of 8 calls cost as much as
     * their sums): the range's lanes, the texture, the guard's band minimum,
     * then the bands' lanes. */
    const int boxed = numDisp + (guard ? 2 : 1);
    std::vector<int16_t> columnSums(static_cast<size_t>(searched + 2) * padded + padded, 0);
    auto laneColumn = [&](int k) {
        const int row = k < rangeLo ? numDisp + 2 + k : k < rangeLo + numDisp ? k - rangeLo : k + 2;
        return columnSums.data() + static_cast<size_t>(row) * padded;
    };
    std::vector<int16_t *> laneRows(searched);
    for (int k = 0; k < searched; ++k)
        laneRows[k] = laneColumn(k);
    int16_t *const columnTexture = columnSums.data() + static_cast<size_t>(numDisp) * padded;
    int16_t *const bandColumnMin = columnTexture + padded;
    const int workStride = (boxed * padded + blockSize + 2 * kNarrowWidth) / kNarrowWidth * kNarrowWidth;
    std::vector<int16_t> work(static_cast<size_t>(5) * workStride, 0);
    /* their box sums: the range's lanes, the texture, the band bound */
    std::vector<int16_t> blockSums(static_cast<size_t>(boxed) * padded + padded, 0);
    const int16_t *const blockCost = blockSums.data();
    const int16_t *const blockTexture = blockSums.data() + static_cast<size_t>(numDisp) * padded;
    const int16_t *const bandBound = blockTexture + padded;
    /* The guard's bands: per column the lowest column cost over the bands'
     * lanes, and its box sums, a lower bound of every band lane's block
     * cost (a sum of minima is at most the minimum of the sums). Where that
     * bound already keeps every valid pixel of 16 (most of them: the bands
     * lie past the object's own disparity), the bands' block costs are never
     * summed; elsewhere they are, for those 16 pixels only. The output is
     * the same to the bit. */
    std::vector<int16_t> groupCost(guard ? static_cast<size_t>(searched) * kNarrowWidth : 0);

    /* Where a band lane's new column costs go with `band` (the guard's
     * per-column minimum, taken as the lanes slide rather than in a pass of
     * its own over their stored costs): not at all, stored (the first band
     * lane), or folded in with min (the others). */
    enum BandFold { kNoBand, kFirstBand, kMoreBand };
    /* one row of |L - R| entering (and one leaving) the column sums; with
     * `band`, bandColumnMin is the bands' lowest column cost after it */
    /* always inlined: a lambda outlined from a target_clones function is
     * compiled for the default target (without AVX2), which took twice the
     * matcher's instructions when this one was */
    auto slide = [&](int enterRow, int leaveRow, bool band) __attribute__((always_inline)) {
        const uint8_t *lIn = leftFiltered.ptr<uint8_t>(enterRow);
        const uint8_t *lOut = leaveRow >= 0 ? leftFiltered.ptr<uint8_t>(leaveRow) : nullptr;
        const U8x16 cap = U8x16{} + static_cast<uint8_t>(kPrefilterCap);
        const uint8_t *rInRow = rightPadded.ptr<uint8_t>(enterRow);
        const uint8_t *rOutRow = lOut ? rightPadded.ptr<uint8_t>(leaveRow) : nullptr;
        /* the band's minimum of 16 new column costs at `at` */
        auto fold = [&](auto mode, int at, I16x16 v) __attribute__((always_inline)) {
            if constexpr (decltype(mode)::value == kFirstBand)
                storeVec(bandColumnMin + at, v);
            else if constexpr (decltype(mode)::value == kMoreBand) {
                const I16x16 low = loadVec<I16x16>(bandColumnMin + at);
                storeVec(bandColumnMin + at, v < low ? v : low);
            }
        };
        auto lane = [&](int k, auto mode) __attribute__((always_inline)) {
            const int offset = searched - 1 - k; /* right column x' - d in the padded row */
            const uint8_t *rIn = rInRow + offset;
            const uint8_t *rOut = lOut ? rOutRow + offset : nullptr;
            int16_t *cost = laneRows[k];
            /* 32 columns a step up to the row's padded end (the next
             * lane's row follows), then the last 16: the same sums */
            int c = 0;
            for (; c + 2 * kNarrowWidth <= padded; c += 2 * kNarrowWidth) {
                I16x16 inLow, inHigh;
                absDiffWide32(loadVec<U8x32>(lIn + c), loadVec<U8x32>(rIn + c), inLow, inHigh);
                I16x16 low = loadVec<I16x16>(cost + c) + inLow, high = loadVec<I16x16>(cost + c + kNarrowWidth) + inHigh;
                if (lOut) {
                    I16x16 outLow, outHigh;
                    absDiffWide32(loadVec<U8x32>(lOut + c), loadVec<U8x32>(rOut + c), outLow, outHigh);
                    low -= outLow;
                    high -= outHigh;
                }
                storeVec(cost + c, low);
                storeVec(cost + c + kNarrowWidth, high);
                fold(mode, c, low);
                fold(mode, c + kNarrowWidth, high);
            }
            for (; c < columns; c += kNarrowWidth) {
                I16x16 v = loadVec<I16x16>(cost + c) + absDiffWide(loadVec<U8x16>(lIn + c), loadVec<U8x16>(rIn + c));
                if (lOut)
                    v -= absDiffWide(loadVec<U8x16>(lOut + c), loadVec<U8x16>(rOut + c));
                storeVec(cost + c, v);
                fold(mode, c, v);
            }
        };
        bool firstBand = true;
        for (int k = 0; k < searched; ++k) {
            if (!band || (k >= rangeLo && k < rangeLo + numDisp))
                lane(k, std::integral_constant<BandFold, kNoBand>{});
            else if (firstBand) {
                lane(k, std::integral_constant<BandFold, kFirstBand>{});
                firstBand = false;
            } else
                lane(k, std::integral_constant<BandFold, kMoreBand>{});
        }
        if (band && firstBand) /* no band lane: no bound below the excluded cost */
            std::fill_n(bandColumnMin, padded, kCostExcluded);
        for (int c = 0; c < columns; c += kNarrowWidth) {
            I16x16 t = loadVec<I16x16>(columnTexture + c) + absDiffWide(loadVec<U8x16>(lIn + c), cap);
            if (lOut)
                t -= absDiffWide(loadVec<U8x16>(lOut + c), cap);
            storeVec(columnTexture + c, t);
        }
    };
    /* the band minimum after the slide that completes the first output row */
    for (int row = 0; row < blockSize; ++row)
        slide(row, -1, guard && row == blockSize - 1);

    const I16x16 excludedCost = I16x16{} + kCostExcluded;
    I16x16 laneX; /* 0 .. 15 */
    for (int i = 0; i < kNarrowWidth; ++i)
        laneX[i] = static_cast<int16_t>(i);
    /* block texture sums stay below 21 * 21 * 31: a larger threshold rejects all */
    const int16_t textureThreshold = static_cast<int16_t>(std::min(params.textureThreshold, 32767));
    /* the guard's rule in int16 when no real cost's threshold clamps */
    const bool narrowRule = static_cast<long>(blockSize) * blockSize * 2 * kPrefilterCap * (100 + params.uniquenessRatio) <=
                            100L * (kCostExcluded - 1);
    for (int y = g.outY0; y < g.outY1; ++y) {
        if (y > g.outY0)
            slide(y + radius - g.ya, y - radius - 1 - g.ya, guard != nullptr);
        /* every boxed row at once: sums across a row's end are never read */
        boxSums(columnSums.data(), (boxed - 1) * padded + outputs, blockSize, work.data(), workStride,
                blockSums.data());
        float *outRow = out.ptr<float>(y) + g.firstX;
        int16_t *costRow = bestCost ? bestCost->ptr<int16_t>(y) + g.firstX : nullptr;
        for (int j = 0; j < outputs; j += kNarrowWidth) {
            /* lanes a pixel may use: k <= x - radius - minDisp (the right block in the image) */
            const I16x16 lastUsable = laneX + static_cast<int16_t>(g.firstX + j - radius - minDisp);
            const bool border = g.firstX + j - radius - minDisp < numDisp - 1;
            /* One pass over the lanes: the winner (the first of equal
             * costs), its neighbours' costs and the lowest cost more than
             * one lane from it. When lane k becomes the winner, that is the
             * lowest of lanes 0 .. k-2 (`farBefore`); later lanes add to it
             * unless they are the winner's right neighbour. The same values
             * as a second pass over the stored costs. */
            I16x16 best = excludedCost, bestLane = I16x16{} - 1, before = {}, after = {};
            I16x16 far = excludedCost, farBefore = excludedCost, previous = excludedCost;
            I16x16 lane = I16x16{}, laneBefore = I16x16{} - 1; /* k and k - 1 */
            for (int k = 0; k < numDisp; ++k, lane += 1, laneBefore += 1) {
                I16x16 cost = loadVec<I16x16>(blockCost + static_cast<size_t>(k) * padded + j);
                if (border)
                    cost = lane > lastUsable ? excludedCost : cost;
                const I16x16 lower = cost < best;
                const I16x16 next = bestLane == laneBefore;
                const I16x16 farther = cost < far ? cost : far;
                far = lower ? farBefore : next ? far : farther;
                after = lower ? I16x16{} : next ? cost : after;
                before = lower ? previous : before;
                best = lower ? cost : best;
                bestLane = lower ? lane : bestLane;
                farBefore = previous < farBefore ? previous : farBefore;
                previous = cost;
            }
            /* threshold = best + best * ratio / 100, as the lane matcher rounds it */
            const I16x16 threshold = uniquenessThreshold(best, static_cast<unsigned>(params.uniquenessRatio));
            I16x16 ambiguous = far <= threshold;
            if (params.uniquenessRatio <= 0)
                ambiguous = I16x16{};
            /* usable lanes: min(numDisp, x - radius - minDisp + 1) */
            const I16x16 usable = lastUsable + 1 < static_cast<int16_t>(numDisp) ? lastUsable + 1 : I16x16{} + static_cast<int16_t>(numDisp);
            /* a minimum on the edge of the searched range is no minimum (d = 0 is the physical edge) */
            const I16x16 lowEdge = minDisp > 0 ? I16x16(bestLane == 0) : I16x16{};
            I16x16 onEdge = lowEdge | I16x16(bestLane == usable - 1);
            if (numDisp == 1)
                onEdge = I16x16{};
            const I16x16 textured = loadVec<I16x16>(blockTexture + j) >= textureThreshold;
            const I16x16 valid = ~ambiguous & ~onEdge & textured;
            /* the equiangular fit, as the lane matcher does it; the integer
             * differences are exact in int16 and in float */
            const I16x16 slope = before - after, rise = (before > after ? before : after) - best;
            const I16x16 refine = params.subpixel ? I16x16((bestLane > 0) & (rise > 0)) : I16x16{};
            const I16x16 whole = bestLane + static_cast<int16_t>(minDisp);
            const int n = std::min(kNarrowWidth, outputs - j);
            if (costRow) {
                const I16x16 kept = textured ? best : excludedCost;
                std::memcpy(costRow + j, &kept, static_cast<size_t>(n) * sizeof(int16_t));
            }
            I16x16 invalid = ~valid;
            if (guard) {
                const I16x16 texture = loadVec<I16x16>(blockTexture + j);
                auto rule = [&](I16x16 past) {
                    return narrowRule ? guardRuleNarrow(past, best, threshold, texture, params.uniquenessRatio)
                                      : __builtin_convertvector(guardRule(past, best, texture, params.uniquenessRatio),
                                                                I16x16);
                };
                /* Only a valid pixel's rejection shows; where the bound keeps
                 * them all, so would the bands' own costs. */
                I16x16 reject = I16x16{};
                if (!isZero(rule(loadVec<I16x16>(bandBound + j)) & valid &
                            (laneX < static_cast<int16_t>(n)))) {
                    for (int k = 0; k < searched; ++k) {
                        if (k == guard->rangeLo)
                            k = guard->rangeHi + 1;
                        if (k >= searched)
                            break;
                        const int16_t *column = laneColumn(k) + j;
                        I16x16 sum = loadVec<I16x16>(column);
                        for (int i = 1; i < blockSize; ++i)
                            sum += loadVec<I16x16>(column + i);
                        storeVec(groupCost.data() + static_cast<size_t>(k) * kNarrowWidth, sum);
                    }
                    const I16x16 past = guardBandBest(groupCost.data(), kNarrowWidth, searched, *guard,
                                                      laneX + static_cast<int16_t>(g.firstX + j - radius - searchMin));
                    reject = rule(past);
                }
                /* invalid too: no usable lane in the range (a guarded pass
                 * starts left of the range's first pixel) */
                reject |= bestLane < 0;
                invalid |= reject;
            }
            F32x8 written[2];
            subpixelHalf(slope, rise, refine, whole, invalid, 0, written[0]);
            subpixelHalf(slope, rise, refine, whole, invalid, 1, written[1]);
            if (n == kNarrowWidth)
                std::memcpy(outRow + j, written, sizeof written);
            else
                std::memcpy(outRow + j, written, static_cast<size_t>(n) * sizeof(float));
        }
    }
}
#endif

/* The matcher on cv::Mat over exactly [minDisp, maxDisp]: left/right CV_8U
 * of one size, out CV_32F of the same size; writes exactly the pixels of
 * `window` (already clipped). */
/* Compiled for SSE2 and AVX2 (target_clones picks at load time): the lane
 * matcher's column and block sums take 16 lanes a step on AVX2, 8 on
 * SSE2, integer arithmetic either way, so the same output. */
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
__attribute__((target_clones("avx2", "default")))
#endif
void computeDisparityInRange(const cv::Mat &left, const cv::Mat &right, const tlWindow &window,
                             int minDisp, int maxDisp, const tlStereoParams &params, cv::Mat &out,
                             cv::Mat *bestCost = nullptr, const NarrowGuard *narrowGuard = nullptr)
{
    for (int y = window.y; y < window.y + window.height; ++y) {
        std::fill_n(out.ptr<float>(y) + window.x, window.width, TL_DISP_INVALID);
        if (bestCost)
            std::fill_n(bestCost->ptr<int16_t>(y) + window.x, window.width, kCostExcluded);
    }
    const MatchGeometry g = matchGeometry(left.cols, left.rows, window, minDisp, maxDisp, params.blockSize);
    if (g.empty)
        return;
    const int radius = params.blockSize / 2;
    const int outX1 = g.outX1, outY0 = g.outY0, outY1 = g.outY1, firstX = g.firstX;
    const int numDisp = g.numDisp, lanes = g.lanes;
    const int xa = g.xa, columns = g.columns, ya = g.ya, yb = g.yb;
    const int rightX0 = g.rightX0, rightX1 = g.rightX1;

#if defined(TL_HAVE_NARROW_MATCHER)
    if (numDisp <= kNarrowMaxDisparities || narrowGuard) {
        /* Right rows from x' = xa - maxDisp (zero left of the image), padded
         * on the right so that 16-wide reads stay inside; both prefiltered
         * straight into their padded rows. */
        const int rightBase = xa - maxDisp;
        const int firstReal = std::max(rightBase, 0);
        const int paddedWidth = columns + numDisp - 1 + 2 * kNarrowWidth;
        cv::Mat rightPadded(yb - ya, paddedWidth, CV_8U);
        for (int row = 0; row < rightPadded.rows; ++row) {
            uint8_t *r = rightPadded.ptr<uint8_t>(row);
            std::fill(r, r + (firstReal - rightBase), uint8_t{0});
            std::fill(r + (firstReal - rightBase) + (rightX1 - firstReal), r + paddedWidth, uint8_t{0});
        }
        prefilter(right, cv::Rect(firstReal, ya, rightX1 - firstReal, yb - ya),
                  rightPadded.data + (firstReal - rightBase), rightPadded.step);
        cv::Mat leftPadded(yb - ya, columns + 2 * kNarrowWidth, CV_8U);
        for (int row = 0; row < leftPadded.rows; ++row)
            std::fill_n(leftPadded.ptr<uint8_t>(row) + columns, 2 * kNarrowWidth, static_cast<uint8_t>(kPrefilterCap));
        prefilter(left, cv::Rect(xa, ya, columns, yb - ya), leftPadded.data, leftPadded.step);
        computeNarrow(leftPadded, rightPadded, g, minDisp, params, out, bestCost,
                      narrowGuard);
        return;
    }
#endif
    const cv::Mat leftFiltered = prefilter(left, cv::Rect(xa, ya, columns, yb - ya));
    const cv::Mat rightFiltered = prefilter(right, cv::Rect(rightX0, ya, rightX1 - rightX0, yb - ya));
    /* Reversed right rows: reversed[j] = R(rightX1 - 1 - j), so lane k of
     * column x' (d = minDisp + k) is at j = (xb - 1 - x') + k, contiguous in k. */
    const int reversedLength = columns + lanes - 1;
    cv::Mat rightReversed(yb - ya, reversedLength, CV_8U, cv::Scalar(0));
    cv::flip(rightFiltered, rightReversed(cv::Rect(0, 0, rightFiltered.cols, rightFiltered.rows)), 1);

    /* Column costs [c][k]: SAD of lane k down the blockSize rows of column
     * xa + c; block costs [k] at the current pixel; exclusion masks. */
    std::vector<int16_t> columnCost(static_cast<size_t>(columns) * lanes, 0);
    /* The search reads 16 lanes a step: one spare register that never wins. */
    std::vector<int16_t> blockCost(lanes + kLanes, kCostExcluded);
    std::vector<int16_t> padExclude(lanes + kLanes, 0), borderExclude(lanes + kLanes, 0);
    std::fill(padExclude.begin() + numDisp, padExclude.end(), kCostExcluded);
    std::vector<int> columnTexture(columns, 0); /* sum of |prefiltered - cap| down a column */

    auto textureRow = [&](int row, int sign) {
        const uint8_t *in = leftFiltered.ptr<uint8_t>(row);
        for (int c = 0; c < columns; ++c)
            columnTexture[c] += sign * std::abs(in[c] - kPrefilterCap);
    };
    for (int row = 0; row < params.blockSize; ++row) {
        slideColumns(columnCost.data(), leftFiltered.ptr<uint8_t>(row), rightReversed.ptr<uint8_t>(row),
                     nullptr, nullptr, columns, lanes);
        textureRow(row, +1);
    }

    for (int y = outY0; y < outY1; ++y) {
        if (y > outY0) {
            const int enter = y + radius - ya, leave = y - radius - 1 - ya;
            slideColumns(columnCost.data(), leftFiltered.ptr<uint8_t>(enter), rightReversed.ptr<uint8_t>(enter),
                         leftFiltered.ptr<uint8_t>(leave), rightReversed.ptr<uint8_t>(leave), columns, lanes);
            textureRow(enter, +1);
            textureRow(leave, -1);
        }
        float *outRow = out.ptr<float>(y);
        std::fill_n(blockCost.begin(), lanes, 0);
        int blockTexture = 0;
        for (int c = 0; c < params.blockSize; ++c) {
            const int16_t *column = columnCost.data() + static_cast<size_t>(c) * lanes;
            for (int k = 0; k < lanes; ++k)
                blockCost[k] = static_cast<int16_t>(blockCost[k] + column[k]);
            blockTexture += columnTexture[c];
        }
        for (int x = firstX; x < outX1; ++x) {
            const int c = x - xa; /* block columns [c - radius, c + radius] */
            const int16_t *enter = nullptr, *leave = nullptr;
            if (x > firstX) {
                enter = columnCost.data() + static_cast<size_t>(c + radius) * lanes;
                leave = columnCost.data() + static_cast<size_t>(c - radius - 1) * lanes;
                blockTexture += columnTexture[c + radius] - columnTexture[c - radius - 1];
            }
            /* Lanes a pixel may use: d <= maxDisp and d <= x - radius. */
            const int usable = std::min(numDisp, x - radius - minDisp + 1);
            const int16_t *exclude = padExclude.data();
            if (usable < numDisp) {
                std::fill(borderExclude.begin(), borderExclude.begin() + usable, 0);
                std::fill(borderExclude.begin() + usable, borderExclude.end(), kCostExcluded);
                exclude = borderExclude.data();
            }
            const bool textured = blockTexture >= params.textureThreshold;
            const Winner winner =
                usable == lanes
                    ? slideAndSearch<false>(blockCost.data(), enter, leave, nullptr, lanes, params.uniquenessRatio, textured)
                    : slideAndSearch<true>(blockCost.data(), enter, leave, exclude, lanes, params.uniquenessRatio, textured);
            if (!textured)
                continue;
            if (bestCost)
                bestCost->at<int16_t>(y, x) = static_cast<int16_t>(winner.lane >= 0 ? winner.cost : kCostExcluded);
            /* Decided without branches on the outcome: rejections are
             * data-dependent and would mispredict. A minimum on the edge of
             * the searched range is no minimum (the cost may still fall
             * beyond it); d = 0 is the physical edge. */
            const int lane = winner.lane;
            const bool onEdge = numDisp > 1 && ((lane == 0 && minDisp > 0) || lane == usable - 1);
            const bool valid = lane >= 0 && !winner.ambiguous && !onEdge;
            const int before = blockCost[std::max(lane - 1, 0)], after = blockCost[lane + 1];
            /* The equiangular fit (the file's head comment says why). */
            const int rise = std::max(before, after) - winner.cost;
            const float offset = params.subpixel && lane > 0 && rise > 0
                                     ? static_cast<float>(before - after) / (2.0f * static_cast<float>(rise))
                                     : 0.0f;
            outRow[x] = valid ? static_cast<float>(minDisp + lane) + offset : TL_DISP_INVALID;
        }
    }
}

} // namespace

/* Span of the search for [minDisp, maxDisp]: rangeGuard more on each side,
 * not below 0, for a narrow range (minDisp > 0: a tracking window). A range
 * from 0 is a full-frame search, whose near end is the rig's working limit:
 * guarding it made the full frame 3 times slower (72 lanes instead of 64). */
void guardedRange(int minDisp, int maxDisp, int guard, int &searchMin, int &searchMax)
{
    searchMin = std::max(0, minDisp - guard);
    searchMax = minDisp > 0 ? std::min(maxDisp + guard, searchMin + kMaxDisparities - 1) : maxDisp;
}

/* The matcher as the API promises it: disparities in [minDisp, maxDisp],
 * and where a disparity past the range (within the guard) matches much
 * better than the best inside it, or as well as a good match inside it
 * (kGuardGoodMatchFactor), the pixel is invalid rather than given the best
 * value inside. Why: a tracking window asks for a narrow range
 * around the object, and where the true disparity is outside it the winner
 * inside is whatever matches least badly. With periodic texture that is an
 * alias d + n * period, and where the block also holds some aperiodic
 * texture (a poster's edge) one alias beats the others by more than the
 * uniqueness ratio: a striped poster 4.5 m away (d = 8, period 4 px)
 * searched over a hand's range [16, 28] gives 24 at a cost of 1846 against
 * 2455 at 20, while 8 costs 80: a skin-coloured blob 1.5 m from the rig
 * that passes every later check. The uniqueness test cannot see a minimum
 * it does not search. "Much better" (kGuardCostFactor) rather than "better":
 * a block straddling an object's edge matches the background behind about
 * as well as the object, and those pixels are part of the object's blob. */
void computeDisparity(const cv::Mat &left, const cv::Mat &right, const tlWindow &window,
                      int minDisp, int maxDisp, const tlStereoParams &params, cv::Mat &out)
{
    int searchMin = minDisp, searchMax = maxDisp;
    guardedRange(minDisp, maxDisp, params.rangeGuard, searchMin, searchMax);
    if (searchMin == minDisp && searchMax == maxDisp) {
        computeDisparityInRange(left, right, window, minDisp, maxDisp, params, out);
        return;
    }
#if defined(TL_HAVE_NARROW_MATCHER)
    /* A range the narrow matcher takes: one pass over the guarded span,
     * one prefilter and one set of column and box sums, the range's winner
     * and the bands' best from the same sums. The same output to the bit as
     * the three searches below, which cost a quarter more of the whole
     * pipeline's instructions (640x480 hard tracking frames). */
    if (maxDisp - minDisp + 1 <= kNarrowMaxDisparities && searchMax - searchMin + 1 <= kGuardedNarrowMax) {
        const NarrowGuard guard{minDisp - searchMin, maxDisp - searchMin};
        computeDisparityInRange(left, right, window, searchMin, searchMax, params, out, nullptr, &guard);
        return;
    }
#endif
    cv::Mat cost(out.size(), CV_16S), guardCost(out.size(), CV_16S), guardDisp(out.size(), CV_32F);
    computeDisparityInRange(left, right, window, minDisp, maxDisp, params, out, &cost);
    /* Block texture of the window's pixels (as the matcher sums it) from an
     * integral of |prefiltered - cap| over the window grown by the block's
     * radius (clipped to the image: the matcher leaves pixels whose block
     * leaves the image invalid). */
    const int radius = params.blockSize / 2;
    const cv::Rect grown = cv::Rect(window.x - radius, window.y - radius, window.width + 2 * radius,
                                    window.height + 2 * radius) &
                           cv::Rect(0, 0, left.cols, left.rows);
    cv::Mat magnitude;
    cv::absdiff(prefilter(left, grown), cv::Scalar(kPrefilterCap), magnitude);
    cv::Mat textureSum;
    cv::integral(magnitude, textureSum, CV_32S);
    auto texture = [&](int x, int y) {
        const int x0 = x - radius - grown.x, y0 = y - radius - grown.y;
        const int x1 = x0 + params.blockSize, y1 = y0 + params.blockSize;
        return textureSum.at<int>(y1, x1) - textureSum.at<int>(y0, x1) - textureSum.at<int>(y1, x0) +
               textureSum.at<int>(y0, x0);
    };
    auto reject = [&](int from, int to) {
        if (from > to)
            return;
        computeDisparityInRange(left, right, window, from, to, params, guardDisp, &guardCost);
        for (int y = window.y; y < window.y + window.height; ++y) {
            float *row = out.ptr<float>(y);
            const int16_t *inside = cost.ptr<int16_t>(y), *outside = guardCost.ptr<int16_t>(y);
            for (int x = window.x; x < window.x + window.width; ++x) {
                if (row[x] == TL_DISP_INVALID)
                    continue; /* a valid pixel's block lies inside the image */
                const int in = inside[x], past = outside[x];
                const bool muchBetter = kGuardCostFactor * past < in;
                const bool periodic = params.uniquenessRatio > 0 && past <= in + in * params.uniquenessRatio / 100 &&
                                      kGuardGoodMatchFactor * in <= texture(x, y);
                if (muchBetter || periodic)
                    row[x] = TL_DISP_INVALID;
            }
        }
    };
    reject(searchMin, minDisp - 1);
    reject(maxDisp + 1, searchMax);
}

} // namespace tl_stereo

using namespace tl_stereo;

extern "C" void tlStereoParamsDefault(tlStereoParams *params)
{
    if (!params)
        return;
    params->blockSize = 15;
    params->numDisparities = 64;
    params->minDisparity = 0;
    /* Sum over the block of |clipped x-Sobel|: 10 (StereoBM's default) only
     * rejects blocks that are flat to within a few grey levels. */
    params->textureThreshold = 10;
    params->uniquenessRatio = 10;
    params->subpixel = 1;
    /* 8 px: reaches the back wall (d = 8 at 4.5 m) from a hand's range
     * d >= 16, and two periods of the JPEG scenes' 4 px striped poster.
     * With the factor rule alone it lost crossing/jpeg's left hand to the
     * poster (aliases tying with those past the range); with the
     * tie rule the hot_eval table went 53 -> 54 rows, 97 -> 91 broken. */
    params->rangeGuard = 8;
}

extern "C" int tlStereoCompute(const tlImage *left, const tlImage *right, const tlWindow *window,
                               int minDisp, int maxDisp, const tlStereoParams *params,
                               tlDispImage *out)
{
    if (!_tlValidImage(left, 1) || !_tlValidImage(right, 1) || !_tlValidDisp(out) || !params)
        return TL_EINVAL;
    if (left->width != right->width || left->height != right->height ||
        out->width != left->width || out->height != left->height)
        return TL_EINVAL;
    if (!validParams(*params) || minDisp < 0 || maxDisp < minDisp ||
        maxDisp - minDisp + 1 > kMaxDisparities)
        return TL_EINVAL;
    if (window && (window->width < 0 || window->height < 0))
        return TL_EINVAL;
    const tlWindow clipped = _tlClipWindow(window, left->width, left->height);
    if (clipped.width == 0 || clipped.height == 0)
        return TL_SUCCESS;
    const cv::Mat leftMat = _tlMat(*left), rightMat = _tlMat(*right);
    cv::Mat outMat = _tlMat(*out);
    computeDisparity(leftMat, rightMat, clipped, minDisp, maxDisp, *params, outMat);
    return TL_SUCCESS;
}
