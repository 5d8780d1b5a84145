/* recorder.h - writes grabbed stereo pairs as a recorded sequence (CONTRACTS.md section 4), frame by frame, so a stop at any point leaves it playable. */
#ifndef HOT_RECORD_RECORDER_H
#define HOT_RECORD_RECORDER_H

#include <hal/hal.h>

#include <csignal>
#include <fstream>
#include <functional>
#include <string>

namespace hot {

/* The sequence directory being written. Each frame's two images are written
 * first and its frames.csv row after them, flushed, so frames.csv never
 * names a frame whose images are not complete on disk. */
class SequenceWriter {
public:
    /* Creates `directory` (it must not hold a recording already) with left/,
     * right/ and frames.csv, and copies `calibFile` to calib.yml if not
     * empty. RETURN true, or false with a one-line reason in `error`. */
    bool open(const std::string &directory, const std::string &calibFile, std::string &error);

    /* Writes `pair` as the next frame (index 0, 1, ...) with its tMs.
     * RETURN true, or false with the reason (disk full, ...). */
    bool write(const halPair &pair, std::string &error);

    long framesWritten() const { return written_; }

private:
    std::string directory_;
    std::ofstream csv_;
    long written_ = 0;
};

/* How a recording ended. */
struct RecordResult {
    int code = HAL_SUCCESS;  // HAL_SUCCESS: stopped by request, time or end of source
    std::string message;     // the failure, one line
    long written = 0;        // frames in the directory
    long corrupt = 0;        // frames the source could not deliver (skipped)
};

/* Grabs with `grab` (returns a halCode, the message in its second argument)
 * and writes every pair until `stop` becomes non-zero, `maxSeconds` of
 * source time have been recorded (0: no limit), the source ends, or it
 * fails. A corrupt frame is skipped and counted. */
RecordResult record(const std::function<int(halPair &, std::string &)> &grab, SequenceWriter &writer,
                    const volatile std::sig_atomic_t *stop, double maxSeconds);

} // namespace hot

#endif
