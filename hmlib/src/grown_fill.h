/// @file grown_fill.h - hmLib module: a seed fill through pixels known only where asked for (the fill grows the region it asks about).
#ifndef HMLIB_GROWN_FILL_H
#define HMLIB_GROWN_FILL_H

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace hlmodule {

/// The pixels 8-connected to `seed` through non-zero pixels of `image`
/// (OpenCV's scanline fill: it costs what the component holds, where
/// labelling every component costs the whole image), marked 1 in `marks`
/// (resized to image + 1 px all round). RETURN their bounding box.
inline cv::Rect fillFrom(const cv::Mat &image, cv::Point seed, cv::Mat &marks)
{
    marks.create(image.rows + 2, image.cols + 2, CV_8U);
    marks.setTo(0);
    cv::Rect box;
    cv::Mat unchanged = image; // FLOODFILL_MASK_ONLY: only `marks` is written
    cv::floodFill(unchanged, marks, seed, cv::Scalar(255), &box, cv::Scalar(254), cv::Scalar(0),
                  8 | cv::FLOODFILL_MASK_ONLY | cv::FLOODFILL_FIXED_RANGE | (1 << 8));
    return box;
}

/// The pixels of `box` (image coordinates) 8-connected to `seed` through
/// pixels where `inside(x, y)` holds, marked 1 in `marks` as fillFrom marks
/// them over a box-sized image (marks(y - box.y + 1, x - box.x + 1)), when
/// `inside` may only be asked about pixels already prepared: `region` (in
/// `box`, holding `seed`) is, and while the fill reaches an edge of the
/// region that is not the box's, the region grows by its own size past
/// each such edge and `match(rect)` prepares each new part (false: give
/// up). A fill that reaches no inner edge of the region is the fill of all
/// of `box`, so the result is the same as preparing all of it first.
/// `mask`: box-sized scratch; `filled` (may be NULL) receives the marked
/// pixels' bounding box (image coordinates: no mark lies outside it).
/// RETURN false when `match` gave up.
template <typename Inside, typename Match>
bool grownFill(const cv::Rect &box, cv::Point seed, cv::Rect region, Inside inside, Match match, cv::Mat &mask,
               cv::Mat &marks, cv::Rect *filled = nullptr)
{
    mask.create(box.height, box.width, CV_8U);
    for (;;) {
        mask.setTo(0);
        for (int y = region.y; y < region.y + region.height; ++y) {
            unsigned char *out = mask.ptr<unsigned char>(y - box.y) - box.x;
            for (int x = region.x; x < region.x + region.width; ++x)
                out[x] = inside(x, y) ? 255 : 0;
        }
        const cv::Rect reached = fillFrom(mask, seed - box.tl(), marks) + box.tl();
        // Each inner edge the fill reaches moves out by the region's size.
        const bool left = reached.x == region.x && region.x > box.x;
        const bool top = reached.y == region.y && region.y > box.y;
        const bool right = reached.br().x == region.br().x && region.br().x < box.br().x;
        const bool bottom = reached.br().y == region.br().y && region.br().y < box.br().y;
        const cv::Point from(left ? region.x - region.width : region.x, top ? region.y - region.height : region.y);
        const cv::Point to(right ? region.br().x + region.width : region.br().x,
                           bottom ? region.br().y + region.height : region.br().y);
        const cv::Rect grown = cv::Rect(from, to) & box;
        if (grown == region) {
            if (filled)
                *filled = reached;
            return true;
        }
        // The new parts: above and below across the grown width, then left
        // and right of the old rows.
        if (!match(cv::Rect(grown.x, grown.y, grown.width, region.y - grown.y)) ||
            !match(cv::Rect(grown.x, region.br().y, grown.width, grown.br().y - region.br().y)) ||
            !match(cv::Rect(grown.x, region.y, region.x - grown.x, region.height)) ||
            !match(cv::Rect(region.br().x, region.y, grown.br().x - region.br().x, region.height)))
            return false;
        region = grown;
    }
}

} // namespace hlmodule

#endif // HMLIB_GROWN_FILL_H
