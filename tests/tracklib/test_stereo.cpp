// test_stereo.cpp - block-matching disparity against exact synthetic truth, Middlebury Aloe beside cv::StereoBM, and the tracker's cache.
#include <tracklib/tlOpenCV.h>
#include <tracklib/trackLib.h>

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

namespace {

tlStereoParams defaultParams()
{
    tlStereoParams params;
    tlStereoParamsDefault(&params);
    return params;
}

/* Full-frame disparity of a grey pair with our matcher. */
cv::Mat ourDisparity(cv::Mat left, cv::Mat right, int minDisp, int maxDisp,
                     const tlStereoParams &params, const tlWindow *window = nullptr)
{
    cv::Mat disparity(left.size(), CV_32F, cv::Scalar(TL_DISP_INVALID));
    tlImage l = tlImageView(left), r = tlImageView(right);
    tlDispImage d = tlDispView(disparity);
    EXPECT_EQ(tlStereoCompute(&l, &r, window, minDisp, maxDisp, &params, &d), TL_SUCCESS);
    return disparity;
}

/* A synthetic rectified pair with exact truth: a fronto-parallel background
 * plane at `backgroundDisp` and a nearer rectangle at `rectDisp` (both may be
 * fractional), each with its own band-limited random texture. */
struct SyntheticPair {
    cv::Mat left, right; /* CV_8U */
    cv::Mat truth;       /* CV_32F disparity of each left pixel   */
    cv::Mat scored;      /* CV_8U, 255 where the truth is unambiguous: not
                            occluded and at least a block from a depth edge */
};

cv::Mat randomTexture(cv::Size size, uint64_t seed)
{
    cv::RNG rng(seed);
    cv::Mat texture(size, CV_32F);
    rng.fill(texture, cv::RNG::UNIFORM, 0.0, 255.0);
    /* Blur so the texture is band-limited: a cubic resampling at a fractional
     * shift then reproduces it, and the shift is the only difference. */
    cv::GaussianBlur(texture, texture, cv::Size(0, 0), 1.2);
    cv::normalize(texture, texture, 20.0, 235.0, cv::NORM_MINMAX);
    return texture;
}

/* What the right camera of a rectified pair sees of `texture` lying on a
 * fronto-parallel plane at disparity `disp`: right pixel x shows the
 * texture's x + disp (bicubic). */
static cv::Mat seenFromTheRight(const cv::Mat &texture, double disp)
{
    cv::Mat map(texture.size(), CV_32FC2);
    for (int y = 0; y < texture.rows; ++y)
        for (int x = 0; x < texture.cols; ++x)
            map.at<cv::Vec2f>(y, x) = cv::Vec2f(static_cast<float>(x + disp), static_cast<float>(y));
    cv::Mat right;
    cv::remap(texture, right, map, cv::noArray(), cv::INTER_CUBIC, cv::BORDER_REFLECT_101);
    return right;
}

SyntheticPair makePair(cv::Size size, double backgroundDisp, double rectDisp, cv::Rect rect,
                       double noiseSigma, uint64_t seed, int blockSize = 15)
{
    const cv::Mat background = randomTexture(size, seed);
    const cv::Mat foreground = randomTexture(size, seed + 1);
    cv::Mat left(size, CV_32F), right(size, CV_32F);
    cv::Mat truth(size, CV_32F);
    /* Right pixel x_r sees the surface point that the left image shows at
     * x_r + d; the rectangle (nearer) wins where both project. */
    const cv::Mat rightFg = seenFromTheRight(foreground, rectDisp);
    const cv::Mat rightBg = seenFromTheRight(background, backgroundDisp);
    for (int y = 0; y < size.height; ++y)
        for (int x = 0; x < size.width; ++x) {
            const bool leftInRect = rect.contains(cv::Point(x, y));
            left.at<float>(y, x) = leftInRect ? foreground.at<float>(y, x) : background.at<float>(y, x);
            truth.at<float>(y, x) = static_cast<float>(leftInRect ? rectDisp : backgroundDisp);
            const double seenAt = x + rectDisp;
            const bool rightInRect = y >= rect.y && y < rect.y + rect.height &&
                                     seenAt >= rect.x && seenAt < rect.x + rect.width;
            right.at<float>(y, x) = rightInRect ? rightFg.at<float>(y, x) : rightBg.at<float>(y, x);
        }
    cv::RNG rng(seed + 2);
    cv::Mat noise(size, CV_32F);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, noiseSigma);
    left += noise;
    rng.fill(noise, cv::RNG::NORMAL, 0.0, noiseSigma);
    right += noise;

    SyntheticPair pair;
    left.convertTo(pair.left, CV_8U);
    right.convertTo(pair.right, CV_8U);
    pair.truth = truth;
    /* Not scored: a block radius plus the occlusion width around the
     * rectangle's edges, the image border, and the left band where the block
     * for the true disparity leaves the image. */
    const int radius = blockSize / 2;
    const int occlusion = static_cast<int>(std::ceil(rectDisp - backgroundDisp));
    pair.scored = cv::Mat(size, CV_8U, cv::Scalar(0));
    const int leftBand = radius + static_cast<int>(std::ceil(std::max(rectDisp, backgroundDisp))) + 1;
    pair.scored(cv::Rect(leftBand, radius, size.width - leftBand - radius, size.height - 2 * radius))
        .setTo(255);
    cv::Rect edge(rect.x - radius - occlusion - 1, rect.y - radius - 1,
                  rect.width + 2 * radius + occlusion + 2, rect.height + 2 * radius + 2);
    cv::Rect inner(rect.x + radius + 1, rect.y + radius + 1, rect.width - 2 * radius - 2,
                   rect.height - 2 * radius - 2);
    cv::Mat edgeMask(size, CV_8U, cv::Scalar(0));
    edgeMask(edge & cv::Rect(cv::Point(0, 0), size)).setTo(255);
    if (inner.width > 0 && inner.height > 0)
        edgeMask(inner).setTo(0);
    pair.scored.setTo(0, edgeMask);
    return pair;
}

struct ErrorStats {
    double medianError = 0; /* over the valid scored pixels [px]               */
    double badRate = 0;     /* invalid or |error| > badThreshold, over scored  */
    double validRate = 0;   /* valid over scored                               */
    double meanSigned = 0;  /* mean (estimate - truth) over valid scored [px]  */
};

ErrorStats measure(const cv::Mat &disparity, const cv::Mat &truth, const cv::Mat &scored,
                   double badThreshold)
{
    std::vector<double> errors;
    double signedSum = 0;
    int total = 0, bad = 0;
    for (int y = 0; y < disparity.rows; ++y)
        for (int x = 0; x < disparity.cols; ++x) {
            if (!scored.at<uint8_t>(y, x))
                continue;
            ++total;
            const float d = disparity.at<float>(y, x);
            if (d == TL_DISP_INVALID) {
                ++bad;
                continue;
            }
            const double error = d - truth.at<float>(y, x);
            errors.push_back(std::abs(error));
            signedSum += error;
            if (std::abs(error) > badThreshold)
                ++bad;
        }
    ErrorStats stats;
    if (!errors.empty()) {
        std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
        stats.medianError = errors[errors.size() / 2];
        stats.meanSigned = signedSum / errors.size();
    }
    stats.badRate = total ? static_cast<double>(bad) / total : 1.0;
    stats.validRate = total ? static_cast<double>(errors.size()) / total : 0.0;
    return stats;
}

const cv::Size kSize(320, 240);
const cv::Rect kRect(120, 70, 110, 100);

} // namespace

TEST(Stereo, DefaultsAreTheDocumentedOnes)
{
    const tlStereoParams params = defaultParams();
    EXPECT_EQ(params.blockSize, 15);
    EXPECT_EQ(params.numDisparities, 64);
    EXPECT_EQ(params.minDisparity, 0);
    EXPECT_GT(params.textureThreshold, 0);
    EXPECT_GT(params.uniquenessRatio, 0);
    EXPECT_EQ(params.subpixel, 1);
    EXPECT_EQ(params.rangeGuard, 8);
}

TEST(Stereo, RejectsBadArguments)
{
    cv::Mat left(40, 60, CV_8U, cv::Scalar(0)), right(40, 60, CV_8U, cv::Scalar(0));
    cv::Mat narrow(40, 50, CV_8U, cv::Scalar(0)), colour(40, 60, CV_8UC3, cv::Scalar(0));
    cv::Mat disparity(40, 60, CV_32F);
    tlImage l = tlImageView(left), r = tlImageView(right), n = tlImageView(narrow), c = tlImageView(colour);
    tlDispImage d = tlDispView(disparity);
    tlStereoParams params = defaultParams();
    EXPECT_EQ(tlStereoCompute(nullptr, &r, nullptr, 0, 16, &params, &d), TL_EINVAL);
    EXPECT_EQ(tlStereoCompute(&l, &r, nullptr, 0, 16, nullptr, &d), TL_EINVAL);
    EXPECT_EQ(tlStereoCompute(&l, &n, nullptr, 0, 16, &params, &d), TL_EINVAL);
    EXPECT_EQ(tlStereoCompute(&c, &r, nullptr, 0, 16, &params, &d), TL_EINVAL);
    EXPECT_EQ(tlStereoCompute(&l, &r, nullptr, 10, 9, &params, &d), TL_EINVAL);
    EXPECT_EQ(tlStereoCompute(&l, &r, nullptr, -1, 9, &params, &d), TL_EINVAL);
    params.blockSize = 14;
    EXPECT_EQ(tlStereoCompute(&l, &r, nullptr, 0, 16, &params, &d), TL_EINVAL);
    params.blockSize = 23; /* its block sums could overflow the int16 costs */
    EXPECT_EQ(tlStereoCompute(&l, &r, nullptr, 0, 16, &params, &d), TL_EINVAL);
}

/* Integer disparities, noise sigma 2 grey levels: nearly every scored pixel
 * must be exact to well under a pixel. */
TEST(Stereo, IntegerPlaneAndRectangleWithNoise)
{
    const SyntheticPair pair = makePair(kSize, 9.0, 23.0, kRect, 2.0, 11);
    const cv::Mat disparity = ourDisparity(pair.left, pair.right, 0, 63, defaultParams());
    const ErrorStats stats = measure(disparity, pair.truth, pair.scored, 1.0);
    /* Measured: median 0.012 px, bad 0.0%, valid 100%. Tolerances leave room
     * for other noise draws, not for a wrong matcher (which is off by >= 1). */
    EXPECT_LT(stats.medianError, 0.15);
    EXPECT_LT(stats.badRate, 0.01);
    EXPECT_GT(stats.validRate, 0.98);
}

/* Fractional shifts: the parabola must recover the fraction. Rounding to an
 * integer would leave a median error of 0.25 (fractions .25/.5/.75). */
TEST(Stereo, SubpixelOnFractionalShifts)
{
    for (double fraction : {0.25, 0.5, 0.75}) {
        const SyntheticPair pair = makePair(kSize, 12.0 + fraction, 30.0 + fraction, kRect, 1.0, 21);
        const cv::Mat disparity = ourDisparity(pair.left, pair.right, 0, 63, defaultParams());
        const ErrorStats stats = measure(disparity, pair.truth, pair.scored, 1.0);
        SCOPED_TRACE("fraction " + std::to_string(fraction));
        std::printf("fraction %.2f: median %.4f mean signed %+.4f\n", fraction, stats.medianError, stats.meanSigned);
        /* Measured (equiangular fit): median 0.026 / 0.029 / 0.026 px, mean
         * signed +0.015 / 0.001 / -0.014 px for .25 / .5 / .75 (the parabola
         * it replaced: 0.07 / 0.05 / 0.07 and -0.07 / 0.00 / +0.07); 0.2 px
         * still proves sub-pixel. */
        EXPECT_LT(stats.medianError, 0.2);
        EXPECT_LT(std::abs(stats.meanSigned), 0.2);
        EXPECT_LT(stats.badRate, 0.01);
    }
}

/* No pixel locking: the sub-pixel step must not pull disparities towards
 * whole pixels. The mean signed error over a fronto-parallel pair at each
 * tenth of a pixel is the fit's bias there; a parabola on the SAD costs
 * measured -0.07 px at .2 and +0.07 at .8 (the estimates crowd towards 0
 * and 1), the equiangular fit at most 0.025 (+0.025 at .3, -0.023 at .7). */
TEST(Stereo, SubpixelDoesNotLockToWholePixels)
{
    for (int tenth = 1; tenth <= 9; ++tenth) {
        const double fraction = 0.1 * tenth;
        const SyntheticPair pair = makePair(kSize, 12.0 + fraction, 30.0 + fraction, kRect, 1.0, 21);
        const cv::Mat disparity = ourDisparity(pair.left, pair.right, 0, 63, defaultParams());
        const ErrorStats stats = measure(disparity, pair.truth, pair.scored, 1.0);
        SCOPED_TRACE("fraction " + std::to_string(fraction));
        std::printf("fraction %.1f: mean signed %+.4f median %.4f\n", fraction, stats.meanSigned, stats.medianError);
        EXPECT_LT(std::abs(stats.meanSigned), 0.035);
    }
}

/* Hard case: JPEG compression (quality 60) on top of noise sigma 3. */
TEST(Stereo, JpegAndNoise)
{
    SyntheticPair pair = makePair(kSize, 7.5, 19.0, kRect, 3.0, 31);
    for (cv::Mat *image : {&pair.left, &pair.right}) {
        std::vector<uchar> bytes;
        cv::imencode(".jpg", *image, bytes, {cv::IMWRITE_JPEG_QUALITY, 60});
        *image = cv::imdecode(bytes, cv::IMREAD_GRAYSCALE);
    }
    const cv::Mat disparity = ourDisparity(pair.left, pair.right, 0, 63, defaultParams());
    const ErrorStats stats = measure(disparity, pair.truth, pair.scored, 1.0);
    /* Measured: median 0.067 px, bad 0.0%; the tolerances allow for
     * heavier JPEG artefacts than this draw produced. */
    EXPECT_LT(stats.medianError, 0.3);
    EXPECT_LT(stats.badRate, 0.03);
}

/* A flat patch (uniform grey in both images) has nothing to match: invalid. */
TEST(Stereo, TexturelessAreaIsInvalid)
{
    SyntheticPair pair = makePair(kSize, 10.0, 10.0, kRect, 0.0, 41);
    const cv::Rect flat(40, 60, 80, 80);
    /* The same surface point in both images: the patch at disparity 10. */
    pair.left(flat).setTo(128);
    pair.right(flat - cv::Point(10, 0)).setTo(128);
    const cv::Mat disparity = ourDisparity(pair.left, pair.right, 0, 63, defaultParams());
    const int radius = defaultParams().blockSize / 2;
    /* Inside the patch by more than a block radius, no block sees texture. */
    const cv::Rect inner(flat.x + radius + 1, flat.y + radius + 1, flat.width - 2 * radius - 2,
                         flat.height - 2 * radius - 2);
    const int valid = cv::countNonZero(disparity(inner) != TL_DISP_INVALID);
    EXPECT_EQ(valid, 0);
    /* while the textured rest is matched */
    cv::Mat scored = pair.scored.clone();
    scored(cv::Rect(flat.x - radius - 1, flat.y - radius - 1, flat.width + 2 * radius + 2,
                    flat.height + 2 * radius + 2))
        .setTo(0);
    EXPECT_LT(measure(disparity, pair.truth, scored, 1.0).badRate, 0.01);
}

/* Hard case: a periodic pattern (stripes every 9 px, like a radiator or a
 * shirt) has several equally good matches in 64 disparities. The matcher
 * must say "don't know" there rather than pick a wrong one. */
TEST(Stereo, RepetitivePatternIsRejectedNotMismatched)
{
    const double trueDisp = 20.0;
    cv::Mat texture = randomTexture(kSize, 81);
    const cv::Rect stripes(100, 60, 140, 120);
    for (int y = stripes.y; y < stripes.y + stripes.height; ++y)
        for (int x = stripes.x; x < stripes.x + stripes.width + 64; ++x)
            texture.at<float>(y, std::min(x, kSize.width - 1)) =
                static_cast<float>(128.0 + 90.0 * std::sin(2.0 * CV_PI * x / 9.0));
    const cv::Mat rightFloat = seenFromTheRight(texture, trueDisp);
    cv::RNG rng(82);
    cv::Mat noise(kSize, CV_32F);
    cv::Mat left, right;
    rng.fill(noise, cv::RNG::NORMAL, 0.0, 1.0);
    cv::Mat(texture + noise).convertTo(left, CV_8U);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, 1.0);
    cv::Mat(rightFloat + noise).convertTo(right, CV_8U);

    const cv::Mat disparity = ourDisparity(left, right, 0, 63, defaultParams());
    const int radius = defaultParams().blockSize / 2;
    /* Blocks wholly inside the stripes. */
    const cv::Rect inner(stripes.x + radius, stripes.y + radius, stripes.width - 2 * radius,
                         stripes.height - 2 * radius);
    int valid = 0, wrong = 0;
    for (int y = inner.y; y < inner.y + inner.height; ++y)
        for (int x = inner.x; x < inner.x + inner.width; ++x) {
            const float d = disparity.at<float>(y, x);
            if (d == TL_DISP_INVALID)
                continue;
            ++valid;
            if (std::abs(d - trueDisp) > 1.0)
                ++wrong;
        }
    /* Measured: 101 of 13 356 pixels answered, none wrong; with the
     * uniqueness test off, 13 219 are wrong (a multiple of 9 px off).
     * Allow 2% of the area for ties the noise happens to break. */
    EXPECT_LT(wrong, inner.area() / 50) << valid << " valid";
}

/* The scene of the range-guard tests: a random-textured wall at d = 8
 * with a 4 px striped poster on it (every match of the poster inside a
 * range over 16 is an alias), and a random-textured near surface at
 * d = 20; with the zones the tests count in. */
struct PosterScene {
    double wallDisp = 8.0, nearDisp = 20.0;
    cv::Mat left, right;
    cv::Rect poster, nearRect;
    int radius = 0;
    cv::Rect posterZone; /* the poster and a block around it: all of it at d = 8 */
    cv::Rect nearInner;  /* blocks wholly on the near texture */
};

static PosterScene posterScene()
{
    PosterScene scene;
    const double wallDisp = scene.wallDisp, nearDisp = scene.nearDisp;
    cv::Mat wall = randomTexture(kSize, 91);
    const cv::Rect poster(40, 40, 90, 120);
    for (int y = poster.y; y < poster.y + poster.height; ++y)
        for (int x = poster.x; x < poster.x + poster.width; ++x)
            wall.at<float>(y, x) = static_cast<float>(128.0 + 100.0 * std::sin(2.0 * CV_PI * x / 4.0 + 0.7));
    const cv::Mat nearTexture = randomTexture(kSize, 92);
    const cv::Rect nearRect(190, 60, 100, 110);
    const cv::Mat rightWall = seenFromTheRight(wall, wallDisp);
    const cv::Mat rightNear = seenFromTheRight(nearTexture, nearDisp);
    cv::Mat leftFloat = wall.clone(), rightFloat = rightWall.clone();
    nearTexture(nearRect).copyTo(leftFloat(nearRect));
    for (int y = nearRect.y; y < nearRect.y + nearRect.height; ++y)
        for (int x = 0; x < kSize.width; ++x)
            if (x + nearDisp >= nearRect.x && x + nearDisp < nearRect.x + nearRect.width)
                rightFloat.at<float>(y, x) = rightNear.at<float>(y, x);
    cv::RNG rng(93);
    cv::Mat noise(kSize, CV_32F), left, right;
    rng.fill(noise, cv::RNG::NORMAL, 0.0, 1.0);
    cv::Mat(leftFloat + noise).convertTo(left, CV_8U);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, 1.0);
    cv::Mat(rightFloat + noise).convertTo(right, CV_8U);

    const int radius = defaultParams().blockSize / 2;
    /* The poster and a block around it: all of it is at d = 8, outside the
     * range, so every value there is an alias. */
    const cv::Rect posterZone(poster.x - radius, poster.y - radius, poster.width + 2 * radius,
                              poster.height + 2 * radius);
    /* Blocks wholly on the near texture. */
    const cv::Rect nearInner(nearRect.x + radius, nearRect.y + radius, nearRect.width - 2 * radius,
                             nearRect.height - 2 * radius);
    scene.left = left;
    scene.right = right;
    scene.poster = poster;
    scene.nearRect = nearRect;
    scene.radius = radius;
    scene.posterZone = posterZone;
    scene.nearInner = nearInner;
    return scene;
}

/* Counts the valid pixels of `disparity` in `zone`, and those within 1 px of `truth`. */
static void countMatches(const cv::Mat &disparity, const cv::Rect &zone, double truth, int &valid, int &right)
{
    valid = right = 0;
    for (int y = zone.y; y < zone.y + zone.height; ++y)
        for (int x = zone.x; x < zone.x + zone.width; ++x) {
            const float d = disparity.at<float>(y, x);
            if (d == TL_DISP_INVALID)
                continue;
            ++valid;
            right += std::abs(d - truth) <= 1.0;
        }
}

/* A tracking window searches a narrow range that may not hold the true
 * disparity. A striped poster on a far wall (d = 8, period 4 px: it matches
 * at 12, 16, 20 ...) searched over a hand's range [16, 28]: inside the
 * stripes every alias ties and the uniqueness test rejects them, but where
 * a block also holds the wall's random texture (the poster's edges) one
 * alias can beat the others by more than the ratio and comes out as a
 * surface 2-3 times nearer. The range guard matches 8 px past the range,
 * finds the true minimum there (6+ times cheaper) and invalidates those
 * pixels; a random texture at d = 20 inside the range keeps its disparity. */
TEST(Stereo, RangeGuardInvalidatesAliasesOfAFarPeriodicTexture)
{
    const int minDisp = 16, maxDisp = 28;
    const PosterScene scene = posterScene();
    const double wallDisp = scene.wallDisp, nearDisp = scene.nearDisp;
    const cv::Mat &left = scene.left, &right = scene.right;
    const cv::Rect &posterZone = scene.posterZone, &nearInner = scene.nearInner;
    const auto count = countMatches;
    tlStereoParams unguarded = defaultParams(), guardedParams = defaultParams();
    unguarded.rangeGuard = 0;
    guardedParams.rangeGuard = 8; /* from 16 down to the wall's 8 */
    int aliasesUnguarded = 0, aliasesGuarded = 0, nearValid = 0, nearRight = 0, ignored = 0;
    count(ourDisparity(left, right, minDisp, maxDisp, unguarded), posterZone, wallDisp, aliasesUnguarded, ignored);
    const cv::Mat guarded = ourDisparity(left, right, minDisp, maxDisp, guardedParams);
    count(guarded, posterZone, wallDisp, aliasesGuarded, ignored);
    count(guarded, nearInner, nearDisp, nearValid, nearRight);
    std::printf("poster aliases: %d unguarded, %d guarded; near texture %d of %d valid, %d right\n",
                aliasesUnguarded, aliasesGuarded, nearValid, nearInner.area(), nearRight);
    /* Measured: 966 aliases without the guard (9% of the zone, along the
     * poster's edges), 0 with it (2 before the tie rule); the near texture 8256 of 8256 valid and
     * right. The first bound shows the case exists; the guarded one allows
     * a few pixels whose true minimum the noise hides (0.5% of the zone). */
    EXPECT_GT(aliasesUnguarded, posterZone.area() / 100);
    EXPECT_LT(aliasesGuarded, posterZone.area() / 200);
    /* Random texture inside the range: the guard must not cost it (at least
     * 98% valid, all within 1 px). */
    EXPECT_GE(nearValid, nearInner.area() * 98 / 100);
    EXPECT_EQ(nearRight, nearValid);
}

/* The same poster searched over [18, 26]: inside the stripes 20 and 24 tie
 * and the range's uniqueness test rejects them, except where the block at
 * 24 reaches past the poster's left edge and 20 wins alone. Nothing past the
 * range is much cheaper there (12 and 16 tie with 20, a perfect periodic
 * match costs about 0 at every alias), so the factor rule keeps them; the
 * tie rule (a disparity past the range as good as a good match inside it)
 * removes them. Blocks straddling the near texture's edges match the wall
 * behind about as well as the near texture, but neither well: they stay. */
TEST(Stereo, RangeGuardInvalidatesAliasesThatTieWithThoseOutsideTheRange)
{
    const int minDisp = 18, maxDisp = 26;
    const PosterScene scene = posterScene();
    const double wallDisp = scene.wallDisp, nearDisp = scene.nearDisp;
    const cv::Mat &left = scene.left, &right = scene.right;
    const cv::Rect &nearRect = scene.nearRect, &posterZone = scene.posterZone, &nearInner = scene.nearInner;
    const int radius = scene.radius;
    const auto count = countMatches;
    tlStereoParams unguarded = defaultParams(), guardedParams = defaultParams();
    unguarded.rangeGuard = 0;
    guardedParams.rangeGuard = 10; /* from 18 down to the wall's 8 */
    int aliasesUnguarded = 0, aliasesGuarded = 0, nearValid = 0, nearRight = 0, ignored = 0;
    count(ourDisparity(left, right, minDisp, maxDisp, unguarded), posterZone, wallDisp, aliasesUnguarded, ignored);
    const cv::Mat guarded = ourDisparity(left, right, minDisp, maxDisp, guardedParams);
    count(guarded, posterZone, wallDisp, aliasesGuarded, ignored);
    count(guarded, nearInner, nearDisp, nearValid, nearRight);
    /* Blocks straddling the near texture's edges, at its disparity
     * unguarded: the guard is to keep them. */
    int edgeUnguarded = 0, edgeGuarded = 0;
    const cv::Mat plain = ourDisparity(left, right, minDisp, maxDisp, unguarded);
    for (int y = nearRect.y; y < nearRect.y + nearRect.height; ++y)
        for (int x = nearRect.x - radius; x < nearRect.x + nearRect.width + radius; ++x) {
            if (nearInner.contains(cv::Point(x, y)) || std::abs(plain.at<float>(y, x) - nearDisp) > 1.0)
                continue;
            ++edgeUnguarded;
            edgeGuarded += std::abs(guarded.at<float>(y, x) - nearDisp) <= 1.0;
        }
    std::printf("poster aliases: %d unguarded, %d guarded; near texture %d of %d valid, %d right; "
                "edge blocks %d of %d kept\n",
                aliasesUnguarded, aliasesGuarded, nearValid, nearInner.area(), nearRight, edgeGuarded, edgeUnguarded);
    /* Measured: 4006 aliases unguarded, 0 guarded (432 with the factor rule
     * alone); edge blocks 3811 of 3811 kept (3085 when the tie rule does not
     * ask for a good match inside). */
    EXPECT_GT(aliasesUnguarded, posterZone.area() / 100);
    EXPECT_LT(aliasesGuarded, posterZone.area() / 200);
    EXPECT_GE(nearValid, nearInner.area() * 98 / 100);
    EXPECT_EQ(nearRight, nearValid);
    EXPECT_GE(edgeGuarded, edgeUnguarded * 95 / 100);
}

/* No result may use a right block outside the image: d <= x - radius. */
TEST(Stereo, LeftBorderNeverReadsOutsideTheImage)
{
    const SyntheticPair pair = makePair(kSize, 20.0, 30.0, kRect, 1.0, 51);
    const cv::Mat disparity = ourDisparity(pair.left, pair.right, 0, 63, defaultParams());
    const int radius = defaultParams().blockSize / 2;
    int written = 0;
    for (int y = 0; y < disparity.rows; ++y)
        for (int x = 0; x < disparity.cols; ++x) {
            const float d = disparity.at<float>(y, x);
            if (d == TL_DISP_INVALID)
                continue;
            ++written;
            ASSERT_LE(d, x - radius + 0.5f) << "at x " << x; /* +0.5: sub-pixel around an integer */
            ASSERT_GE(x, radius);
            ASSERT_LT(x, disparity.cols - radius);
            ASSERT_GE(y, radius);
            ASSERT_LT(y, disparity.rows - radius);
        }
    EXPECT_GT(written, 0);
    /* Unlike StereoBM, the band x < radius + numDisparities is still matched
     * where the true disparity fits: columns [radius + 21, radius + 63). */
    const cv::Rect band(radius + 22, radius, 40, kRect.y - 2 * radius);
    const double bandValid = cv::countNonZero(disparity(band) != TL_DISP_INVALID) / double(band.area());
    EXPECT_GT(bandValid, 0.95);
}

/* The windowed call (tracking) writes only its window and, when its range
 * holds the truth, agrees with the full-frame call (localisation). */
TEST(Stereo, WindowMatchesFullFrameAndTouchesNothingElse)
{
    const SyntheticPair pair = makePair(kSize, 9.0, 26.4, kRect, 2.0, 61);
    const tlStereoParams params = defaultParams();
    const cv::Mat full = ourDisparity(pair.left, pair.right, 0, 63, params);

    const float sentinel = 1234.5f;
    cv::Mat windowed(kSize, CV_32F, cv::Scalar(sentinel));
    const tlWindow window{125, 70, 100, 100};
    tlImage l = tlImageView(const_cast<cv::Mat &>(pair.left)), r = tlImageView(const_cast<cv::Mat &>(pair.right));
    tlDispImage d = tlDispView(windowed);
    ASSERT_EQ(tlStereoCompute(&l, &r, &window, 26 - 8, 26 + 8, &params, &d), TL_SUCCESS);

    const cv::Rect rect(window.x, window.y, window.width, window.height);
    cv::Mat outside = cv::Mat(kSize, CV_8U, cv::Scalar(255));
    outside(rect).setTo(0);
    EXPECT_EQ(cv::countNonZero((windowed != sentinel) & outside), 0);
    EXPECT_EQ(cv::countNonZero(windowed(rect) == sentinel), 0);

    int both = 0, fullValid = 0, disagree = 0;
    for (int y = rect.y; y < rect.y + rect.height; ++y)
        for (int x = rect.x; x < rect.x + rect.width; ++x) {
            const float a = full.at<float>(y, x), b = windowed.at<float>(y, x);
            if (a == TL_DISP_INVALID || std::abs(a - 26.4f) > 8.0f)
                continue;
            ++fullValid;
            if (b == TL_DISP_INVALID)
                continue;
            ++both;
            /* Same costs, same arithmetic: equal to float rounding. */
            if (std::abs(a - b) > 1e-4f)
                ++disagree;
        }
    ASSERT_GT(fullValid, 5000);
    EXPECT_EQ(disagree, 0);
    /* The narrower range can only make fewer matches ambiguous. */
    EXPECT_EQ(both, fullValid);
}

/* Middlebury Aloe at half size, 128 disparities, bad = invalid or off by more
 * than 2 px over the pixels with known truth; cv::StereoBM (block 15, its
 * default pre-filter, texture and uniqueness settings) on the same pair. */
TEST(Stereo, AloeNoWorseThanStereoBM)
{
    cv::Mat leftColour = cv::imread(std::string(HOT_DATA_DIR) + "/real/aloeL.jpg");
    cv::Mat rightColour = cv::imread(std::string(HOT_DATA_DIR) + "/real/aloeR.jpg");
    cv::Mat truthFull = cv::imread(std::string(HOT_DATA_DIR) + "/real/aloeGT.png", cv::IMREAD_GRAYSCALE);
    ASSERT_FALSE(leftColour.empty());
    ASSERT_FALSE(rightColour.empty());
    ASSERT_FALSE(truthFull.empty());
    const cv::Size half(leftColour.cols / 2, leftColour.rows / 2);
    cv::Mat left, right, truth8;
    cv::cvtColor(leftColour, left, cv::COLOR_BGR2GRAY);
    cv::cvtColor(rightColour, right, cv::COLOR_BGR2GRAY);
    cv::resize(left, left, half, 0, 0, cv::INTER_AREA);
    cv::resize(right, right, half, 0, 0, cv::INTER_AREA);
    cv::resize(truthFull, truth8, half, 0, 0, cv::INTER_NEAREST);
    cv::Mat truth;
    truth8.convertTo(truth, CV_32F, 0.5); /* disparities halve with the image */
    const cv::Mat known = truth8 > 0;

    const cv::Mat ours = ourDisparity(left, right, 0, 127, defaultParams());

    cv::Ptr<cv::StereoBM> stereoBM = cv::StereoBM::create(128, 15);
    cv::Mat bm16, bm;
    stereoBM->compute(left, right, bm16);
    bm16.convertTo(bm, CV_32F, 1.0 / 16.0);
    bm.setTo(TL_DISP_INVALID, bm16 < 0);

    const ErrorStats oursStats = measure(ours, truth, known, 2.0);
    const ErrorStats bmStats = measure(bm, truth, known, 2.0);
    std::printf("Aloe half: ours bad %.4f valid %.4f, StereoBM bad %.4f valid %.4f\n",
                oursStats.badRate, oursStats.validRate, bmStats.badRate, bmStats.validRate);
    /* Measured (block 15, texture 10, uniqueness 10): ours 25.6% bad (79.9%
     * valid), StereoBM 41.3% bad (61.7% valid). Most of the gap is StereoBM's
     * invalid left band (numDisparities wide); ours matches there with the
     * disparities whose block stays in the image. */
    EXPECT_LE(oursStats.badRate, bmStats.badRate);
}

/* On real images too: Aloe's disparities spread over the whole pixel rather
 * than crowding towards integers. Share of our valid disparities (over the
 * pixels with known truth) within 0.1 px of a whole pixel: 0.2 when
 * fractions are uniform; the parabola on SAD gave 0.306, the equiangular
 * fit 0.176. */
TEST(Stereo, AloeDisparitiesDoNotCrowdWholePixels)
{
    cv::Mat left = cv::imread(std::string(HOT_DATA_DIR) + "/real/aloeL.jpg", cv::IMREAD_GRAYSCALE);
    cv::Mat right = cv::imread(std::string(HOT_DATA_DIR) + "/real/aloeR.jpg", cv::IMREAD_GRAYSCALE);
    cv::Mat truth = cv::imread(std::string(HOT_DATA_DIR) + "/real/aloeGT.png", cv::IMREAD_GRAYSCALE);
    ASSERT_FALSE(left.empty());
    ASSERT_FALSE(right.empty());
    ASSERT_FALSE(truth.empty());
    const cv::Size half(left.cols / 2, left.rows / 2);
    cv::resize(left, left, half, 0, 0, cv::INTER_AREA);
    cv::resize(right, right, half, 0, 0, cv::INTER_AREA);
    cv::resize(truth, truth, half, 0, 0, cv::INTER_NEAREST);
    const cv::Mat ours = ourDisparity(left, right, 0, 127, defaultParams());
    int valid = 0, nearWhole = 0;
    for (int y = 0; y < ours.rows; ++y)
        for (int x = 0; x < ours.cols; ++x) {
            const float d = ours.at<float>(y, x);
            if (!truth.at<uint8_t>(y, x) || d == TL_DISP_INVALID)
                continue;
            ++valid;
            const double fraction = d - std::floor(d);
            nearWhole += fraction < 0.1 || fraction >= 0.9;
        }
    ASSERT_GT(valid, 100000);
    const double share = static_cast<double>(nearWhole) / valid;
    std::printf("Aloe half: %.3f of valid disparities within 0.1 px of a whole pixel\n", share);
    EXPECT_LT(share, 0.24);
}

/* The tracker's cache over the pair tlTrackerSetImages rectified. */
TEST(Stereo, TrackerDisparityIsComputedOncePerFrame)
{
    const SyntheticPair pair = makePair(kSize, 9.0, 23.0, kRect, 2.0, 71);
    tlTracker *tracker = tlTrackerCreate(nullptr);
    ASSERT_NE(tracker, nullptr);
    tlDispImage view;
    EXPECT_EQ(tlTrackerDisparity(tracker, nullptr, 0, 63, &view), TL_ENOIMAGES);

    tlCalib calib;
    tlCalibRectifiedPair(&calib, kSize.width, kSize.height, 400.0, 12.0, 120.0, 0.0);
    ASSERT_EQ(tlTrackerSetCalib(tracker, &calib), TL_SUCCESS) << tlTrackerError(tracker);
    cv::Mat leftBgr, rightBgr;
    cv::cvtColor(pair.left, leftBgr, cv::COLOR_GRAY2BGR);
    cv::cvtColor(pair.right, rightBgr, cv::COLOR_GRAY2BGR);
    tlImage l = tlImageView(leftBgr), r = tlImageView(rightBgr);
    ASSERT_EQ(tlTrackerSetImages(tracker, &l, &r, 0.0), TL_SUCCESS) << tlTrackerError(tracker);

    ASSERT_EQ(tlTrackerDisparity(tracker, nullptr, 0, 63, &view), TL_SUCCESS);
    ASSERT_EQ(view.width, kSize.width);
    ASSERT_EQ(view.height, kSize.height);
    cv::Mat cached(view.height, view.width, CV_32F, view.data, static_cast<size_t>(view.stride));

    /* It is the matcher's result on the tracker's own rectified grey pair. */
    tlImage leftView, rightView;
    ASSERT_EQ(tlTrackerLeftImage(tracker, &leftView), TL_SUCCESS);
    ASSERT_EQ(tlTrackerRightImage(tracker, &rightView), TL_SUCCESS);
    cv::Mat leftGray, rightGray;
    cv::cvtColor(cv::Mat(leftView.height, leftView.width, CV_8UC3, leftView.data, leftView.stride), leftGray,
                 cv::COLOR_BGR2GRAY);
    cv::cvtColor(cv::Mat(rightView.height, rightView.width, CV_8UC3, rightView.data, rightView.stride),
                 rightGray, cv::COLOR_BGR2GRAY);
    const cv::Mat direct = ourDisparity(leftGray, rightGray, 0, 63, tlTrackerParams(tracker)->stereo);
    EXPECT_EQ(cv::norm(cached, direct, cv::NORM_INF), 0.0);
    EXPECT_LT(measure(cached, pair.truth, pair.scored, 1.0).badRate, 0.01);

    /* Mark a pixel through the view: a covered request must not recompute it. */
    const cv::Point probe(170, 120);
    cached.at<float>(probe) = 777.0f;
    ASSERT_EQ(tlTrackerDisparity(tracker, nullptr, 0, 63, &view), TL_SUCCESS);
    EXPECT_EQ(cached.at<float>(probe), 777.0f) << "identical request recomputed";
    const tlWindow window{probe.x - 50, probe.y - 50, 100, 100};
    ASSERT_EQ(tlTrackerDisparity(tracker, &window, 15, 31, &view), TL_SUCCESS);
    EXPECT_EQ(cached.at<float>(probe), 777.0f) << "window inside a wider request recomputed";

    /* A range the cache does not cover is computed. */
    ASSERT_EQ(tlTrackerDisparity(tracker, &window, 0, 80, &view), TL_SUCCESS);
    EXPECT_NEAR(cached.at<float>(probe), 23.0f, 0.5f);

    /* The next pair empties the cache: a window request then fills only itself. */
    ASSERT_EQ(tlTrackerSetImages(tracker, &l, &r, 66.7), TL_SUCCESS);
    ASSERT_EQ(tlTrackerDisparity(tracker, &window, 15, 31, &view), TL_SUCCESS);
    cv::Mat fresh(view.height, view.width, CV_32F, view.data, static_cast<size_t>(view.stride));
    EXPECT_NEAR(fresh.at<float>(probe), 23.0f, 0.5f);
    cv::Mat outside(kSize, CV_8U, cv::Scalar(255));
    outside(cv::Rect(window.x, window.y, window.width, window.height)).setTo(0);
    EXPECT_EQ(cv::countNonZero((fresh != TL_DISP_INVALID) & outside), 0);
    tlTrackerDestroy(tracker);
}

/* The matcher's rules one pixel at a time, written for clarity rather than
 * speed (stereo.cpp has three matchers that must give exactly this: the
 * lane matcher, the narrow one and the narrow one with the range guard in
 * the same pass): the x-Sobel prefilter clipped to +-31 (cv::Sobel,
 * BORDER_REFLECT_101), SAD over the block, the first of equal minima over
 * d in [minDisp, min(maxDisp, x - radius)], the texture, uniqueness and
 * edge rejections, the equiangular sub-pixel fit and the range guard. */
class ReferenceMatcher {
public:
    ReferenceMatcher(const cv::Mat &left, const cv::Mat &right, const tlStereoParams &params)
        : left_(prefiltered(left)), right_(prefiltered(right)), params_(params), radius_(params.blockSize / 2)
    {
    }

    /* The disparity of pixel (x, y) searched over [minDisp, maxDisp]. */
    float at(int x, int y, int minDisp, int maxDisp) const
    {
        if (x < radius_ || x >= left_.cols - radius_ || y < radius_ || y >= left_.rows - radius_)
            return TL_DISP_INVALID;
        const int numDisp = maxDisp - minDisp + 1, usable = std::min(numDisp, x - radius_ - minDisp + 1);
        if (usable <= 0 || texture(x, y) < params_.textureThreshold)
            return TL_DISP_INVALID;
        std::vector<int> costs(usable);
        int lane = 0;
        for (int k = 0; k < usable; ++k) {
            costs[k] = cost(x, y, minDisp + k);
            lane = costs[k] < costs[lane] ? k : lane;
        }
        const int best = costs[lane];
        const int threshold = std::min(best + best * params_.uniquenessRatio / 100, kExcluded - 1);
        for (int k = 0; k < usable; ++k)
            if (params_.uniquenessRatio > 0 && std::abs(k - lane) > 1 && costs[k] <= threshold)
                return TL_DISP_INVALID;
        if (numDisp > 1 && ((lane == 0 && minDisp > 0) || lane == usable - 1))
            return TL_DISP_INVALID;
        if (guardRejects(x, y, minDisp, maxDisp, best))
            return TL_DISP_INVALID;
        float offset = 0.0f;
        if (params_.subpixel && lane > 0) {
            const int before = costs[lane - 1], after = costs[lane + 1];
            const int rise = std::max(before, after) - best;
            if (rise > 0)
                offset = static_cast<float>(before - after) / (2.0f * static_cast<float>(rise));
        }
        return static_cast<float>(minDisp + lane) + offset;
    }

private:
    static constexpr int kCap = 31, kExcluded = 0x7FFF;

    static cv::Mat prefiltered(const cv::Mat &gray)
    {
        cv::Mat sobel, wide;
        cv::Sobel(gray, sobel, CV_16S, 1, 0, 3, 1.0, 0.0, cv::BORDER_REFLECT_101);
        sobel.convertTo(wide, CV_32S);
        return cv::min(cv::max(wide, -kCap), kCap) + kCap;
    }

    int cost(int x, int y, int d) const
    {
        int sum = 0;
        for (int v = y - radius_; v <= y + radius_; ++v)
            for (int u = x - radius_; u <= x + radius_; ++u)
                sum += std::abs(left_.at<int>(v, u) - right_.at<int>(v, u - d));
        return sum;
    }

    int texture(int x, int y) const
    {
        int sum = 0;
        for (int v = y - radius_; v <= y + radius_; ++v)
            for (int u = x - radius_; u <= x + radius_; ++u)
                sum += std::abs(left_.at<int>(v, u) - kCap);
        return sum;
    }

    /* The best cost past the range (rangeGuard each side, from 0, only for
     * a range from above 0), 6 times better than `inside` or as good within
     * the ratio while `inside` is a good match for the block's texture. */
    bool guardRejects(int x, int y, int minDisp, int maxDisp, int inside) const
    {
        if (minDisp == 0 || params_.rangeGuard == 0)
            return false;
        const int searchMin = std::max(0, minDisp - params_.rangeGuard);
        const int searchMax = std::min(maxDisp + params_.rangeGuard, searchMin + 1023);
        int past = kExcluded;
        for (int d = searchMin; d <= std::min(searchMax, x - radius_); ++d)
            if (d < minDisp || d > maxDisp)
                past = std::min(past, cost(x, y, d));
        const bool muchBetter = 6 * past < inside;
        const bool periodic = params_.uniquenessRatio > 0 && past <= inside + inside * params_.uniquenessRatio / 100 &&
                              4 * inside <= texture(x, y);
        return muchBetter || periodic;
    }

    cv::Mat left_, right_; /* CV_32S, 0 .. 2 cap */
    tlStereoParams params_;
    int radius_;
};

/* A random pair for the equivalence test: a textured wall, a nearer
 * textured patch, a striped patch (aliases) and a flat one (texture). */
static void randomPair(cv::RNG &rng, cv::Mat &left, cv::Mat &right, cv::Size size = cv::Size())
{
    if (size.empty())
        size = cv::Size(rng.uniform(50, 130), rng.uniform(30, 80));
    const cv::Mat wall = randomTexture(size, rng.next()), patch = randomTexture(size, rng.next());
    const double wallDisp = rng.uniform(0.0, 30.0), patchDisp = wallDisp + rng.uniform(1.0, 25.0);
    const cv::Rect near(rng.uniform(0, size.width / 2), rng.uniform(0, size.height / 2), size.width / 2,
                        size.height / 2);
    cv::Mat leftFloat = wall.clone(), rightFloat = seenFromTheRight(wall, wallDisp);
    patch(near).copyTo(leftFloat(near));
    const cv::Mat rightPatch = seenFromTheRight(patch, patchDisp);
    for (int y = near.y; y < near.y + near.height; ++y)
        for (int x = 0; x < size.width; ++x)
            if (x + patchDisp >= near.x && x + patchDisp < near.x + near.width)
                rightFloat.at<float>(y, x) = rightPatch.at<float>(y, x);
    const int period = rng.uniform(3, 7), stripeX = rng.uniform(0, size.width / 2);
    for (int y = size.height / 2; y < size.height; ++y)
        for (int x = stripeX; x < std::min(size.width, stripeX + 30); ++x) {
            leftFloat.at<float>(y, x) = static_cast<float>(128.0 + 90.0 * std::sin(2.0 * CV_PI * x / period));
            const int seen = x - static_cast<int>(std::lround(wallDisp));
            if (seen >= 0)
                rightFloat.at<float>(y, seen) = leftFloat.at<float>(y, x);
        }
    const cv::Rect flat(rng.uniform(0, size.width / 2), rng.uniform(0, size.height / 2), 20, 12);
    leftFloat(flat & cv::Rect(cv::Point(), size)).setTo(100.0);
    rightFloat(flat & cv::Rect(cv::Point(), size)).setTo(100.0);
    cv::Mat noise(size, CV_32F);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, 1.5);
    cv::Mat(leftFloat + noise).convertTo(left, CV_8U);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, 1.5);
    cv::Mat(rightFloat + noise).convertTo(right, CV_8U);
}

/* Every matcher (lane, narrow, narrow with the guard in one pass) gives the
 * reference's value to the bit on random pairs, windows (some at the image's
 * edges, some the whole frame), ranges of 1-56 disparities (some from 0),
 * block sizes, texture and uniqueness thresholds, guards and sub-pixel on or
 * off; outside the window nothing is written. */
TEST(Stereo, EveryMatcherGivesTheReferenceBits)
{
    cv::RNG rng(4501);
    int compared = 0, valid = 0;
    for (int trial = 0; trial < 160; ++trial) {
        cv::Mat left, right;
        randomPair(rng, left, right);
        tlStereoParams params = defaultParams();
        params.blockSize = 2 * rng.uniform(1, 11) + 1;
        params.textureThreshold = std::vector<int>{0, 10, 10, 200, 1500}[rng.uniform(0, 5)];
        params.uniquenessRatio = std::vector<int>{0, 5, 10, 10, 25}[rng.uniform(0, 5)];
        params.rangeGuard = std::vector<int>{0, 3, 8, 8, 16}[rng.uniform(0, 5)];
        params.subpixel = rng.uniform(0, 4) != 0;
        const int minDisp = rng.uniform(0, 3) == 0 ? 0 : rng.uniform(1, 30);
        const int maxDisp = minDisp + std::vector<int>{0, 2, 5, 6, 12, 30, 39, 40, 55}[rng.uniform(0, 9)];
        tlWindow window{rng.uniform(-5, left.cols / 2), rng.uniform(-5, left.rows / 2), 0, 0};
        window.width = rng.uniform(1, left.cols - std::max(window.x, 0) + 8);
        window.height = rng.uniform(1, left.rows - std::max(window.y, 0) + 8);
        const bool whole = rng.uniform(0, 8) == 0;
        const cv::Mat ours = ourDisparity(left, right, minDisp, maxDisp, params, whole ? nullptr : &window);
        const cv::Rect inside = whole ? cv::Rect(cv::Point(), left.size())
                                      : cv::Rect(window.x, window.y, window.width, window.height) &
                                            cv::Rect(cv::Point(), left.size());
        const ReferenceMatcher reference(left, right, params);
        for (int y = 0; y < left.rows; ++y)
            for (int x = 0; x < left.cols; ++x) {
                const float expected = inside.contains(cv::Point(x, y)) ? reference.at(x, y, minDisp, maxDisp)
                                                                         : TL_DISP_INVALID;
                const float got = ours.at<float>(y, x);
                ASSERT_EQ(std::memcmp(&got, &expected, sizeof got), 0)
                    << "trial " << trial << " pixel (" << x << ", " << y << "): " << got << " against " << expected
                    << "; range [" << minDisp << ", " << maxDisp << "], block " << params.blockSize << ", texture "
                    << params.textureThreshold << ", ratio " << params.uniquenessRatio << ", guard "
                    << params.rangeGuard << ", subpixel " << params.subpixel;
                ++compared;
                valid += expected != TL_DISP_INVALID;
            }
    }
    /* the cases are not all rejections */
    EXPECT_GT(valid, compared / 20);
}

/* The same on frames wide enough that the vector steps all run several
 * times: the narrow matcher's column sums 32 columns a step with the
 * guard bands' minimum folded in (the 16-column tail or not, bands on both
 * sides or only above the range), the lane matcher's 32 lanes a step (the
 * full 64 from 0), the prefilter's interior 16 pixels a step with the last
 * step overlapping. The ranges are the pipeline's: a tracked part's 7
 * guarded by 8, a hand's arm's 13, the full range. */
TEST(Stereo, WideWindowsGiveTheReferenceBits)
{
    cv::RNG rng(5201);
    struct Range {
        int minDisp, maxDisp, guard;
    };
    const Range ranges[] = {{24, 30, 8}, {5, 11, 8}, {20, 32, 8}, {0, 63, 8}, {14, 26, 0}, {30, 36, 16}};
    int valid = 0;
    for (const Range &range : ranges) {
        cv::Mat left, right;
        randomPair(rng, left, right, cv::Size(rng.uniform(180, 260), 44));
        tlStereoParams params = defaultParams();
        params.blockSize = std::vector<int>{15, 15, 7, 21}[rng.uniform(0, 4)];
        params.rangeGuard = range.guard;
        tlWindow window{rng.uniform(0, 20), 0, 0, left.rows};
        window.width = rng.uniform(left.cols / 2, left.cols - window.x + 1);
        const cv::Mat ours = ourDisparity(left, right, range.minDisp, range.maxDisp, params, &window);
        const ReferenceMatcher reference(left, right, params);
        for (int y = 0; y < left.rows; ++y)
            for (int x = window.x; x < window.x + window.width; ++x) {
                const float expected = reference.at(x, y, range.minDisp, range.maxDisp), got = ours.at<float>(y, x);
                ASSERT_EQ(std::memcmp(&got, &expected, sizeof got), 0)
                    << "pixel (" << x << ", " << y << "): " << got << " against " << expected << "; range ["
                    << range.minDisp << ", " << range.maxDisp << "], block " << params.blockSize << ", window "
                    << window.x << " + " << window.width << " of " << left.cols;
                valid += expected != TL_DISP_INVALID;
            }
    }
    EXPECT_GT(valid, 1000);
}
