// sequence_fixture.h - writes small recorded sequences into a unique temporary directory for the hal tests.
#ifndef TESTS_HAL_SEQUENCE_FIXTURE_H
#define TESTS_HAL_SEQUENCE_FIXTURE_H

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace hot_test {

/* A fresh directory under the system's temporary directory, removed when the
 * object goes out of scope. The name holds the process id, a counter and the
 * steady clock's tick so parallel ctest runs never share one. */
class TempDir {
public:
    TempDir()
    {
        static std::atomic<int> counter{0};
        const auto tick = std::chrono::steady_clock::now().time_since_epoch().count();
        path_ = std::filesystem::temp_directory_path() /
                ("hot_hal_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + "_" +
                 std::to_string(tick));
        std::filesystem::create_directories(path_);
    }
    ~TempDir()
    {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    TempDir(const TempDir &) = delete;
    TempDir &operator=(const TempDir &) = delete;

    const std::filesystem::path &path() const { return path_; }
    std::string str() const { return path_.string(); }

private:
    std::filesystem::path path_;
};

/* The test image of frame `index` on one side: a horizontal ramp (so JPEG
 * has structure to keep) plus a flat offset that encodes index and side, so
 * a test can tell which file it got back. */
inline cv::Mat frameImage(long index, bool right, int width = 64, int height = 48)
{
    cv::Mat image(height, width, CV_8UC3);
    const int offset = static_cast<int>(index * 7 + (right ? 3 : 0)) % 100;
    for (int v = 0; v < height; ++v)
        for (int u = 0; u < width; ++u)
            image.at<cv::Vec3b>(v, u) = cv::Vec3b(static_cast<uchar>(offset + u),
                                                  static_cast<uchar>(offset + v),
                                                  static_cast<uchar>(offset + 50));
    return image;
}

inline std::string sixDigits(long index)
{
    char name[16];
    std::snprintf(name, sizeof name, "%06ld", index);
    return name;
}

/* Writes left/ and right/ images of frame `index` with extension `ext`. */
inline void writeFrame(const std::filesystem::path &dir, long index, const std::string &ext = ".png")
{
    std::filesystem::create_directories(dir / "left");
    std::filesystem::create_directories(dir / "right");
    ASSERT_TRUE(cv::imwrite((dir / "left" / (sixDigits(index) + ext)).string(), frameImage(index, false)));
    ASSERT_TRUE(cv::imwrite((dir / "right" / (sixDigits(index) + ext)).string(), frameImage(index, true)));
}

inline void writeText(const std::filesystem::path &file, const std::string &text)
{
    std::ofstream out(file, std::ios::binary);
    out << text;
}

/* Mean absolute difference per channel value between two images of one size. */
inline double meanAbsDiff(const cv::Mat &a, const cv::Mat &b)
{
    cv::Mat diff;
    cv::absdiff(a, b, diff);
    cv::Scalar sum = cv::sum(diff);
    return (sum[0] + sum[1] + sum[2]) / (static_cast<double>(a.total()) * a.channels());
}

} // namespace hot_test

#endif
