// test_grown_fill.cpp - grownFill (the hand end's fill through lazily matched skin) marks exactly what a fill of the whole box marks, and asks only about prepared pixels.
#include "grown_fill.h"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include <vector>

namespace {

using hlmodule::fillFrom;
using hlmodule::grownFill;

/* Random blobs and thin paths (an arm, a cabinet, speckle) in boxes placed
 * anywhere in a 200x150 image, seeds on a set pixel, start regions from 1
 * px to the whole box: the marks are those of fillFrom over the whole box,
 * byte for byte, and every pixel the fill asks about was prepared first. */
TEST(GrownFill, EqualsTheFillOfTheWholeBox)
{
    cv::RNG rng(29);
    int grew = 0;
    for (int trial = 0; trial < 250; ++trial) {
        cv::Mat image(150, 200, CV_8U);
        rng.fill(image, cv::RNG::UNIFORM, 0, 100);
        const int density = rng.uniform(40, 75); // % set: below and above the 8-connected percolation point
        image = image < density;
        // a long thin arm through the image, so fills often leave the region
        cv::line(image, cv::Point(rng.uniform(0, 200), rng.uniform(0, 150)),
                 cv::Point(rng.uniform(0, 200), rng.uniform(0, 150)), cv::Scalar(255), rng.uniform(1, 4));
        const cv::Rect box = cv::Rect(rng.uniform(-20, 150), rng.uniform(-20, 100), rng.uniform(1, 220),
                                      rng.uniform(1, 170)) &
                             cv::Rect(0, 0, 200, 150);
        if (box.empty())
            continue;
        std::vector<cv::Point> set;
        for (int y = box.y; y < box.br().y; ++y)
            for (int x = box.x; x < box.br().x; ++x)
                if (image.at<unsigned char>(y, x))
                    set.push_back(cv::Point(x, y));
        if (set.empty())
            continue;
        const cv::Point seed = set[static_cast<std::size_t>(rng.uniform(0, static_cast<int>(set.size())))];
        const int half = rng.uniform(0, 40);
        const cv::Rect region = cv::Rect(seed.x - half, seed.y - half, 2 * half + 1, 2 * half + 1) & box;

        cv::Mat expected;
        fillFrom(image(box), seed - box.tl(), expected);

        cv::Mat prepared(image.size(), CV_8U, cv::Scalar(0));
        prepared(region).setTo(1);
        int parts = 0;
        bool askedUnprepared = false;
        auto inside = [&](int x, int y) {
            askedUnprepared = askedUnprepared || !prepared.at<unsigned char>(y, x);
            return image.at<unsigned char>(y, x) != 0;
        };
        auto match = [&](const cv::Rect &part) {
            if (!part.empty()) {
                EXPECT_EQ(part & box, part); // inside the box, and each new part matched once
                EXPECT_EQ(cv::countNonZero(prepared(part)), 0);
            }
            prepared(part).setTo(1);
            parts += !part.empty();
            return true;
        };
        cv::Mat mask, marks;
        cv::Rect filled;
        ASSERT_TRUE(grownFill(box, seed, region, inside, match, mask, marks, &filled));
        EXPECT_FALSE(askedUnprepared) << "trial " << trial;
        ASSERT_EQ(marks.size(), expected.size());
        EXPECT_EQ(cv::norm(marks, expected, cv::NORM_INF), 0.0) << "trial " << trial;
        // the marks' bounding box (inside floodFill's 1 px frame, which it sets)
        const cv::Mat inner = marks(cv::Rect(1, 1, box.width, box.height));
        EXPECT_EQ(filled, cv::boundingRect(inner) + box.tl()) << "trial " << trial;
        grew += parts > 0;
    }
    EXPECT_GT(grew, 60); // the growth itself was exercised, not just the first region
}

/* A failed preparation gives up at once. */
TEST(GrownFill, StopsWhenMatchingFails)
{
    cv::Mat image(50, 50, CV_8U, cv::Scalar(255));
    const cv::Rect box(0, 0, 50, 50);
    cv::Mat mask, marks;
    int calls = 0;
    auto inside = [&](int x, int y) { return image.at<unsigned char>(y, x) != 0; };
    auto refuse = [&](const cv::Rect &) { return ++calls, false; };
    EXPECT_FALSE(grownFill(box, cv::Point(25, 25), cv::Rect(20, 20, 11, 11), inside, refuse, mask, marks));
    EXPECT_EQ(calls, 1);
}

} // namespace
