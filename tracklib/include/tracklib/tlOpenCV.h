/// @file tlOpenCV.h - C++ only: trackLib image views of cv::Mat pixels, and back, without copying.
#ifndef TRACKLIB_TLOPENCV_H
#define TRACKLIB_TLOPENCV_H

#ifndef __cplusplus
#error "tlOpenCV.h is for C++ callers that hold their images in cv::Mat"
#endif

#include <tracklib/tlTypes.h>

#include <opencv2/core.hpp>

#include <cstddef>

/// A tlImage over an 8-bit grey or BGR cv::Mat. The Mat keeps ownership and
/// must outlive the view; trackLib writes through it when it is an output.
inline tlImage tlImageView(const cv::Mat &mat)
{
    tlImage view;
    view.width = mat.cols;
    view.height = mat.rows;
    view.stride = static_cast<int>(mat.step[0]);
    view.channels = mat.channels();
    view.data = mat.data;
    return view;
}

/// A tlDispImage over a CV_32F cv::Mat (same ownership as tlImageView).
inline tlDispImage tlDispView(const cv::Mat &mat)
{
    tlDispImage view;
    view.width = mat.cols;
    view.height = mat.rows;
    view.stride = static_cast<int>(mat.step[0]);
    view.data = reinterpret_cast<float *>(mat.data);
    return view;
}

/// A cv::Mat header over a tlImage's pixels (CV_8UC1 or CV_8UC3), no copy.
inline cv::Mat tlMatView(const tlImage &image)
{
    return cv::Mat(image.height, image.width, CV_8UC(image.channels), image.data,
                   static_cast<std::size_t>(image.stride));
}

/// A CV_32F cv::Mat header over a tlDispImage's pixels, no copy.
inline cv::Mat tlMatView(const tlDispImage &image)
{
    return cv::Mat(image.height, image.width, CV_32F, image.data, static_cast<std::size_t>(image.stride));
}

#endif // TRACKLIB_TLOPENCV_H
