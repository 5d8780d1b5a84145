/* locate.cpp - standard localisation (the seed's figure 5.2): colour + disparity histogram, nearest qualifying blob, optionally past excluded volumes. */
#include "tracker_internal.h"
#include "fusion_internal.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

/* Histogram resolution [px of disparity]: finer than the locate tolerance
 * (4 px) so that two surfaces a few pixels apart make separate peaks. */
static const double kLocateBinPx = 1.0;

/* Smallest blob side worth searching [px] unless the object asks for
 * another (tlObject::locateMinSidePx). Noise on dark pixels lets
 * scattered pixels of a grey wall pass the skin filter; a 2x2 clump that
 * survives the erosion comes out of the 4 px dilation as a 5x5 square, so a
 * blob of a few pixels cannot be told from speckle (a 10 cm object at 5 m
 * with a 10 cm baseline and f = 300 px is 6 px wide). */
static const int kMinBlobSidePx = 8;

/* The image window of `box` (NULL: the whole frame), clipped. */
static tlWindow _tlBoxWindow(const tlBox *box, int width, int height)
{
    if (!box)
        return tlWindow{0, 0, width, height};
    const int x0 = static_cast<int>(std::floor(box->ix - box->iwidth / 2.0));
    const int y0 = static_cast<int>(std::floor(box->iy - box->iheight / 2.0));
    const int x1 = static_cast<int>(std::ceil(box->ix + box->iwidth / 2.0));
    const int y1 = static_cast<int>(std::ceil(box->iy + box->iheight / 2.0));
    const tlWindow window{x0, y0, x1 - x0, y1 - y0};
    return _tlClipWindow(&window, width, height);
}

/* One candidate surface: a local maximum of the histogram. */
struct _tlPeak {
    double disparity; /* count-weighted centre of the peak and its neighbours [px] */
    int count;        /* pixels within the locate tolerance of it             */
};

/* The histogram's local maxima, nearest (largest disparity) first. */
static std::vector<_tlPeak> _tlPeaksNearestFirst(const std::vector<int> &histogram,
                                                 double tolerance)
{
    std::vector<_tlPeak> peaks;
    const int bins = static_cast<int>(histogram.size());
    const int reach = static_cast<int>(std::ceil(tolerance / kLocateBinPx));
    for (int bin = bins - 1; bin >= 0; --bin) {
        const int here = histogram[bin];
        const int above = bin + 1 < bins ? histogram[bin + 1] : 0;
        const int below = bin > 0 ? histogram[bin - 1] : 0;
        /* >= on the near side only, so a plateau yields one peak */
        if (here == 0 || here < above || here <= below)
            continue;
        double weighted = 0.0, weight = 0.0;
        for (int k = std::max(0, bin - 1); k <= std::min(bins - 1, bin + 1); ++k) {
            weighted += histogram[k] * (k + 0.5) * kLocateBinPx;
            weight += histogram[k];
        }
        int count = 0;
        for (int k = std::max(0, bin - reach); k <= std::min(bins - 1, bin + reach); ++k)
            count += histogram[k];
        peaks.push_back(_tlPeak{weighted / weight, count});
    }
    return peaks;
}

/* Clears the mask pixels of `window` inside any excluded volume: its image
 * window and, when it has a disparity extent, its disparity range (invalid
 * disparities are outside every range). */
static void _tlExclude(tlImage *mask, const tlDispImage *disp, const tlWindow &window,
                       const tlBox *excluded, int excludedCount)
{
    for (int k = 0; k < excludedCount; ++k) {
        const tlBox &volume = excluded[k];
        const int x0 = std::max(window.x, static_cast<int>(std::floor(volume.ix - volume.iwidth / 2.0)));
        const int y0 = std::max(window.y, static_cast<int>(std::floor(volume.iy - volume.iheight / 2.0)));
        const int x1 = std::min(window.x + window.width, static_cast<int>(std::ceil(volume.ix + volume.iwidth / 2.0)));
        const int y1 = std::min(window.y + window.height, static_cast<int>(std::ceil(volume.iy + volume.iheight / 2.0)));
        const bool allDepths = !(volume.idisp > 0.0);
        const float low = static_cast<float>(volume.id - volume.idisp / 2.0);
        const float high = static_cast<float>(volume.id + volume.idisp / 2.0);
        for (int row = y0; row < y1; ++row) {
            unsigned char *maskRow = mask->data + static_cast<size_t>(row) * mask->stride;
            const float *dispRow = reinterpret_cast<const float *>(
                reinterpret_cast<const unsigned char *>(disp->data) + static_cast<size_t>(row) * disp->stride);
            for (int col = x0; col < x1; ++col)
                if (allDepths || (dispRow[col] >= low && dispRow[col] <= high))
                    maskRow[col] = 0;
        }
    }
}

/* A blob whose plane took in two surfaces within the locate tolerance (a
 * hand of 8-10 px resting 2.7 px in front of the shirt at 320x240: the 15
 * px stereo block gives its upper skin pixels the shirt's disparity) is
 * centred between them and measured at the other surface's disparity, and
 * its pair correlation there fails (0.42 at 18.8 px, the peak at 21.5)
 * though the peak's own pixels correlate at 0.9 around their own centroid.
 * A blob measured farther than `band` (tlObject::locateSurfaceBandPx) from its peak
 * is judged again on the peak's own surface (its mask pixels within the
 * band of the peak, inside the blob's extent): when that correlates,
 * *found moves to its centroid and median disparity (the world point with
 * it). RETURN whether it does. */
static bool _tlPeakSurfaceCorrelates(tlTracker *tracker, const tlDispImage *disp, const tlImage *mask,
                                     const tlWindow &extent, double peakDisparity, double band, int width,
                                     int height, tlPoint *found)
{
    /* a blob measured at its own peak's disparity failed on its own
     * surface (a far alias's peak: its blob reads 14.0 px, the peak 14.3) */
    if (!(band > 0.0) || std::abs(found->id - peakDisparity) <= band)
        return false;
    tlPoint surface = *found;
    if (_tlSurfaceLocation(disp, mask, &extent, peakDisparity, band, &surface) != TL_SUCCESS)
        return false;
    if (tlImage2World(tracker, &surface, &surface) != TL_SUCCESS)
        return false;
    if (_tlPairCorrelation(tracker, &surface, width, height) < _TL_MIN_PAIR_CORRELATION)
        return false;
    *found = surface;
    return true;
}

/* A hand of 8 px (a 5 cm hand at 1.8 m at 320x240) resting in front of
 * the shirt fills its blob's box with its own skin, yet the box's pair
 * correlation fails at its measured disparity (waving tilt at seed 2: 0.37,
 * the blob read 19.2 px, the skin 20.3; the 15 px stereo block gives its
 * skin the shirt's disparity beside it) while the box's central two thirds,
 * the hand's inside, read 0.88: refused in every frame, the hand was never
 * found. A patch of n pixels correlates by chance about 1 / sqrt(n) (a
 * standard deviation), so a smaller patch must correlate better to say as
 * much: the core is judged at _TL_MIN_PAIR_CORRELATION times `side` (the
 * patch side at which the plain threshold is trusted, tlObject::
 * locateCoreSidePx) over the core's geometric mean side, never under the
 * plain threshold (a 5 x 5 core needs 0.8 at 8; a 4 x 4 one, 1.0, is never
 * judged).
 * RETURN whether it correlates. */
static bool _tlCoreCorrelates(tlTracker *tracker, const tlPoint *found, int width, int height, int side)
{
    if (side <= 0)
        return false;
    const int coreWidth = width * 2 / 3, coreHeight = height * 2 / 3;
    const double meanSide = std::sqrt(static_cast<double>(coreWidth) * coreHeight);
    if (meanSide < 1.0)
        return false;
    const double needed = _TL_MIN_PAIR_CORRELATION * std::max(1.0, side / meanSide);
    return needed < 1.0 && _tlPairCorrelation(tracker, found, coreWidth, coreHeight) >= needed;
}

/* A hand of 8 px resting in front of the shirt is measured at the shirt's
 * disparity (its 15 px stereo blocks reach past its outline), and its box
 * fails the pair correlation there while it correlates a whole pixel nearer
 * (waving tilt at seed 8: 0.44 at 19.26 px, 0.54 at 20.26; the skin at
 * 19.98; the left hand was never found). A wrong shift, an alias, is off by
 * many pixels; a blob whose box correlates within `shift` whole pixels of
 * its measure is a surface there (tlObject::locateShiftPx). Only a blob
 * that fills its box (kShiftMinFillPct) is judged so: a box partly of the
 * shirt may correlate on the shirt's texture a pixel off (strokes jpeg at
 * seed 2: a 61 % blob at the shirt's 19.4 px, the hand at 21.8, taken 7.8
 * cm off and a stroke misclassified). Its measure is kept: the hand's
 * depth is refined on its own skin by the caller.
 * RETURN whether it correlates at one of those shifts. */
static constexpr double kShiftMinFillPct = 90.0;

static bool _tlShiftedCorrelates(tlTracker *tracker, const tlPoint *found, int width, int height, int shift)
{
    for (int k = 1; k <= shift; ++k)
        for (const int sign : {1, -1}) {
            tlPoint shifted = *found;
            shifted.id = found->id + sign * k;
            if (shifted.id > 0.0 && _tlPairCorrelation(tracker, &shifted, width, height) >= _TL_MIN_PAIR_CORRELATION)
                return true;
        }
    return false;
}

int tlLocateStdObject(tlTracker *tracker, tlPoint *location, const tlBox *box, tlObject *object)
{
    return tlLocateStdObjectExcluding(tracker, location, box, object, nullptr, 0, nullptr);
}

int tlLocateStdObjectExcluding(tlTracker *tracker, tlPoint *location, const tlBox *box,
                               tlObject *object, const tlBox *excluded, int excludedCount,
                               tlWindow *extent)
{
    if (!tracker)
        return TL_EINVAL;
    if (excludedCount < 0 || (excludedCount > 0 && !excluded))
        return _tlFail(tracker, TL_EINVAL, "tlLocateStdObjectExcluding: %d excluded volumes at %p",
                       excludedCount, static_cast<const void *>(excluded));
    if (!location || !object)
        return _tlFail(tracker, TL_EINVAL, "tlLocateStdObject: NULL location or object");
    if (!tracker->hasCalib)
        return _tlFail(tracker, TL_ENOCALIB, "tlLocateStdObject: no calibration");
    if (!tracker->hasImages)
        return _tlFail(tracker, TL_ENOIMAGES, "no stereo pair: call tlTrackerSetImages first");
    if (!(object->widthCm > 0.0) || !(object->heightCm > 0.0))
        return _tlFail(tracker, TL_EINVAL, "tlLocateStdObject: object size %gx%g cm is not positive",
                       object->widthCm, object->heightCm);

    const tlParams &params = tracker->params;
    const tlRectified &geometry = tracker->geometry;
    const tlWindow window = _tlBoxWindow(box, geometry.width, geometry.height);
    const int fullMin = params.stereo.minDisparity;
    const int fullMax = params.stereo.minDisparity + params.stereo.numDisparities - 1;
    int minDisp = fullMin, maxDisp = fullMax;
    if (box && box->idisp > 0.0) {
        minDisp = std::max(fullMin, static_cast<int>(std::floor(box->id - box->idisp / 2.0)));
        maxDisp = std::min(fullMax, static_cast<int>(std::ceil(box->id + box->idisp / 2.0)));
    }
    object->window = window;
    if (window.width == 0 || window.height == 0 || minDisp > maxDisp) {
        object->status = TL_LOST;
        return TL_LOST;
    }

    /* colour, then the opening that removes speckle */
    tracker->scratchColor.create(geometry.height, geometry.width, CV_8U);
    tracker->scratchBinary.create(geometry.height, geometry.width, CV_8U);
    tlImage binaryMask = _tlView(tracker->scratchBinary);
    const cv::Rect rect(window.x, window.y, window.width, window.height);
    const tlColorBounds &bounds = object->color;
    const tlColorBounds &cached = tracker->locateMaskColor;
    const tlWindow &cachedWindow = tracker->locateMaskWindow;
    const bool sameMask = tracker->locateMaskValid && cachedWindow.x == window.x && cachedWindow.y == window.y &&
                          cachedWindow.width == window.width && cachedWindow.height == window.height &&
                          cached.nrMin == bounds.nrMin && cached.nrMax == bounds.nrMax &&
                          cached.ngMin == bounds.ngMin && cached.ngMax == bounds.ngMax &&
                          tracker->locateMaskErode == params.locateErodeCoeff &&
                          tracker->locateMaskDilate == params.locateDilateCoeff;
    if (sameMask) {
        /* the same pixels filtered and opened earlier this frame (a copy:
         * excluded volumes below edit binaryMask) */
        tracker->locateMask(rect).copyTo(tracker->scratchBinary(rect));
    } else {
        tlImage left = _tlLeftView(tracker, &window);
        tlImage colorMask = _tlView(tracker->scratchColor);
        tlFilterColor(&left, &window, &bounds, &colorMask);
        tracker->scratchColor(rect).copyTo(tracker->scratchBinary(rect));
        tlMorph(&binaryMask, &window, params.locateErodeCoeff, params.locateDilateCoeff);
        tracker->locateMask.create(geometry.height, geometry.width, CV_8U);
        tracker->scratchBinary(rect).copyTo(tracker->locateMask(rect));
        tracker->locateMaskValid = true;
        tracker->locateMaskWindow = window;
        tracker->locateMaskColor = bounds;
        tracker->locateMaskErode = params.locateErodeCoeff;
        tracker->locateMaskDilate = params.locateDilateCoeff;
    }

    /* Stereo only where the filtered colour is (the mask's bounding box):
     * no other pixel is ever read. */
    const cv::Rect colourBox = cv::boundingRect(tracker->scratchBinary(rect)) + rect.tl();
    if (colourBox.empty()) {
        _tlTrace(tracker, "locate type %d: no pixel of its colour in the window", object->type);
        object->status = TL_LOST;
        return TL_LOST;
    }
    const tlWindow stereoWindow{colourBox.x, colourBox.y, colourBox.width, colourBox.height};
    tlDispImage disp;
    int status = tlTrackerDisparity(tracker, &stereoWindow, minDisp, maxDisp, &disp);
    if (status != TL_SUCCESS)
        return status;

    if (excludedCount > 0)
        _tlExclude(&binaryMask, &disp, stereoWindow, excluded, excludedCount);

    std::vector<int> histogram(static_cast<size_t>(std::ceil((maxDisp + 1) / kLocateBinPx)) + 1, 0);
    status = tlBuildHistogram(&binaryMask, &disp, &stereoWindow, kLocateBinPx, histogram.data(),
                              static_cast<int>(histogram.size()));
    if (status < 0) {
        object->status = TL_LOST;
        return TL_LOST;
    }

    const double tolerance = object->locateDispTolerance;
    for (const _tlPeak &peak : _tlPeaksNearestFirst(histogram, tolerance)) {
        const int blobWidth = std::max(1, static_cast<int>(std::lround(
                                              tlScaleWorld2Image(&geometry, object->widthCm, peak.disparity))));
        const int blobHeight = std::max(1, static_cast<int>(std::lround(
                                               tlScaleWorld2Image(&geometry, object->heightCm, peak.disparity))));
        const int minSide = object->locateMinSidePx > 0 ? object->locateMinSidePx : kMinBlobSidePx;
        if (std::min(blobWidth, blobHeight) < minSide) {
            _tlTrace(tracker, "locate type %d: peak d %.2f px (%d px): its %d x %d px blob is under %d px", object->type,
                     peak.disparity, peak.count, blobWidth, blobHeight, minSide);
            continue;
        }
        const int searchedWidth = std::min(blobWidth, window.width);
        const int searchedHeight = std::min(blobHeight, window.height);
        /* A surface with fewer pixels than the threshold asks of the blob
         * cannot hold it: skip it without searching. */
        if (peak.count < object->locateThreshold / 100.0 * searchedWidth * searchedHeight) {
            _tlTrace(tracker, "locate type %d: peak d %.2f px (%d px): too few pixels for a %d x %d px blob",
                     object->type, peak.disparity, peak.count, searchedWidth, searchedHeight);
            continue;
        }
        tlPoint found = *location;
        double confidence = 0.0;
        tlWindow foundExtent{};
        if (_tlFindBlobExtent(&disp, &binaryMask, blobWidth, blobHeight, peak.disparity, tolerance,
                              object->locateThreshold, &window, &found, &confidence, &foundExtent) != TL_SUCCESS) {
            _tlTrace(tracker, "locate type %d: peak d %.2f px (%d px): no %d x %d px blob filled to %.0f %%",
                     object->type, peak.disparity, peak.count, blobWidth, blobHeight, object->locateThreshold);
            continue;
        }
        if (tlImage2World(tracker, &found, &found) != TL_SUCCESS)
            continue; /* d <= 0: not in front of the rig */
        /* a surface outside [minDisp, maxDisp] matched at a wrong shift */
        const double correlation = _tlPairCorrelation(tracker, &found, searchedWidth, searchedHeight);
        const char *judge = nullptr;
        if (correlation >= _TL_MIN_PAIR_CORRELATION)
            judge = "its box";
        else if (_tlCoreCorrelates(tracker, &found, searchedWidth, searchedHeight, object->locateCoreSidePx))
            judge = "its core";
        else if (_tlPeakSurfaceCorrelates(tracker, &disp, &binaryMask, foundExtent, peak.disparity,
                                          object->locateSurfaceBandPx, searchedWidth, searchedHeight, &found))
            judge = "its peak's surface";
        else if (confidence >= kShiftMinFillPct &&
                 _tlShiftedCorrelates(tracker, &found, searchedWidth, searchedHeight, object->locateShiftPx))
            judge = "its box a pixel off";
        _tlTrace(tracker, "locate type %d: peak d %.2f px: blob (%.1f, %.1f) d %.2f px, %d x %d px filled %.0f %%, pair correlation %.2f: %s%s",
                 object->type, peak.disparity, found.ix, found.iy, found.id, searchedWidth, searchedHeight, confidence,
                 correlation, judge ? "found on " : "not a surface there", judge ? judge : "");
        if (!judge)
            continue;
        *location = found;
        object->status = TL_OK;
        object->location = found;
        object->lastLocation = found;
        object->velocity[0] = object->velocity[1] = object->velocity[2] = 0.0;
        object->timeMs = tlTrackerTime(tracker);
        object->confidence = confidence;
        object->shapeChange = 0.0;
        object->areaPx = confidence / 100.0 * searchedWidth * searchedHeight;
        object->sizePx[0] = searchedWidth;
        object->sizePx[1] = searchedHeight;
        object->missCount = 0;
        if (extent)
            *extent = foundExtent;
        return TL_OK;
    }
    object->status = TL_LOST;
    return TL_LOST;
}
