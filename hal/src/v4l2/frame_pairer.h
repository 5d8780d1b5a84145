/* frame_pairer.h - pairs the frames of two free-running cameras by nearest timestamps (no device code, so it is unit-tested with scripted streams). */
#ifndef HAL_V4L2_FRAME_PAIRER_H
#define HAL_V4L2_FRAME_PAIRER_H

#include <cmath>
#include <cstddef>
#include <deque>
#include <optional>
#include <utility>

namespace hal {

enum class Side { Left = 0, Right = 1 };

/* Two unsynchronised cameras each deliver a stream of timestamped frames.
 * A left and a right frame form a pair when each is the other's nearest
 * frame and they are at most `toleranceMs` apart; any other frame is
 * dropped and counted. The pair's timestamp is the mean of the two.
 *
 * Frames of one side must be pushed in time order (a frame older than the
 * previous one of its side is dropped). A pair is released as soon as no
 * frame still to come can be nearer: the next frame of a side is assumed to
 * come no sooner than its measured mean interval less three mean absolute
 * deviations of it (the jitter), so most pairs leave at once and a
 * near-tie waits for one more frame. `Payload` is whatever
 * the caller needs back with the frame (an image, an id). */
template <class Payload>
class FramePairer {
public:
    struct Frame {
        double tMs;
        Payload payload;
    };
    struct Pair {
        Frame left;
        Frame right;
        double tMs; // mean of left.tMs and right.tMs
    };

    /* `nominalPeriodMs`: the expected frame interval (used until a side has
     * measured its own); `toleranceMs`: the largest left-right gap of a
     * pair; `maxQueued`: frames kept per side while the other is silent. */
    FramePairer(double nominalPeriodMs, double toleranceMs, size_t maxQueued = 8)
        : nominalPeriodMs_(nominalPeriodMs), toleranceMs_(toleranceMs), maxQueued_(maxQueued)
    {
    }

    void push(Side side, double tMs, Payload payload)
    {
        Stream &stream = streams_[index(side)];
        if (stream.hasLast && tMs < stream.lastMs) {
            ++stream.dropped;
            return;
        }
        if (stream.hasLast) {
            // Exponential mean of the interval: steady under jitter, follows
            // a camera that runs at another rate than asked.
            const double interval = tMs - stream.lastMs;
            if (stream.intervals == 0) {
                stream.meanIntervalMs = interval;
            } else {
                stream.intervalDeviationMs = 0.8 * stream.intervalDeviationMs +
                                             0.2 * std::fabs(interval - stream.meanIntervalMs);
                stream.meanIntervalMs = 0.8 * stream.meanIntervalMs + 0.2 * interval;
            }
            ++stream.intervals;
        }
        stream.lastMs = tMs;
        stream.hasLast = true;
        stream.queue.push_back(Frame{tMs, std::move(payload)});
        if (stream.queue.size() > maxQueued_) {
            stream.queue.pop_front();
            ++stream.dropped;
        }
    }

    /* The next pair that is certain, or nothing yet. */
    std::optional<Pair> pop()
    {
        for (;;) {
            std::deque<Frame> &left = streams_[0].queue;
            std::deque<Frame> &right = streams_[1].queue;
            if (left.empty() || right.empty())
                return std::nullopt;
            const double leftMs = left.front().tMs, rightMs = right.front().tMs;
            if (rightMs < leftMs - toleranceMs_) {
                dropFront(Side::Right);
                continue;
            }
            if (leftMs < rightMs - toleranceMs_) {
                dropFront(Side::Left);
                continue;
            }
            // Within tolerance. The earlier frame's nearest partner is the
            // other side's front (later frames there are further away); the
            // question is whether the earlier side has, or will have, a
            // frame nearer to that partner.
            const Side earlier = leftMs <= rightMs ? Side::Left : Side::Right;
            Stream &early = streams_[index(earlier)];
            const double partnerMs = earlier == Side::Left ? rightMs : leftMs;
            const double gapMs = std::fabs(partnerMs - early.queue.front().tMs);
            if (early.queue.size() >= 2) {
                if (std::fabs(early.queue[1].tMs - partnerMs) < gapMs) {
                    dropFront(earlier);
                    continue;
                }
            } else if (2.0 * gapMs > soonestNextMs(early)) {
                return std::nullopt; // the earlier side's next frame may be nearer: wait for it
            }
            Pair pair{std::move(left.front()), std::move(right.front()), 0.0};
            pair.tMs = 0.5 * (pair.left.tMs + pair.right.tMs);
            left.pop_front();
            right.pop_front();
            ++pairs_;
            return pair;
        }
    }

    /* Frames of a side dropped so far (unpaired, out of order or overflow). */
    long dropped(Side side) const { return streams_[index(side)].dropped; }
    long pairs() const { return pairs_; }
    size_t queued(Side side) const { return streams_[index(side)].queue.size(); }

private:
    struct Stream {
        std::deque<Frame> queue;
        double lastMs = 0.0;
        bool hasLast = false;
        double meanIntervalMs = 0.0;      // exponential mean of the frame interval
        double intervalDeviationMs = 0.0; // exponential mean of |interval - mean|
        long intervals = 0;
        long dropped = 0;
    };

    static size_t index(Side side) { return side == Side::Left ? 0 : 1; }

    /* How soon after a frame the next one of its stream can come [ms]. A
     * later frame is nearer to a partner `gap` away only if it comes within
     * 2 * gap, which is what pop() checks. */
    double soonestNextMs(const Stream &stream) const
    {
        if (stream.intervals < 3)
            return 0.8 * nominalPeriodMs_; // not measured yet: the asked rate, 20 % early at worst
        return stream.meanIntervalMs - 3.0 * stream.intervalDeviationMs;
    }

    void dropFront(Side side)
    {
        Stream &stream = streams_[index(side)];
        stream.queue.pop_front();
        ++stream.dropped;
    }

    double nominalPeriodMs_;
    double toleranceMs_;
    size_t maxQueued_;
    Stream streams_[2];
    long pairs_ = 0;
};

} // namespace hal

#endif /* HAL_V4L2_FRAME_PAIRER_H */
