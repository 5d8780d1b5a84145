// progress.h - a progress line on stderr for long runs (frames done, rate, time left).
#pragma once

#include <chrono>
#include <cstdio>
#include <unistd.h>

namespace hot::demo {

// Prints nothing for runs shorter than a second; then, at most four times a
// second, "frame 120/450  85.3 fps  3.9 s left" — rewritten in place on a
// terminal, one line every few seconds otherwise (logs, CI).
class ProgressLine {
public:
    explicit ProgressLine(long total, bool enabled = true)
        : total_(total), enabled_(enabled), tty_(isatty(STDERR_FILENO) != 0),
          start_(Clock::now()), last_(start_)
    {
    }

    void update(long done)
    {
        if (!enabled_)
            return;
        const auto now = Clock::now();
        const double elapsed = seconds(now - start_);
        const double sinceLast = seconds(now - last_);
        if (elapsed < 1.0 || sinceLast < (tty_ ? 0.25 : 5.0))
            return;
        last_ = now;
        print(done, elapsed);
    }

    void finish(long done)
    {
        if (!enabled_)
            return;
        const double elapsed = seconds(Clock::now() - start_);
        if (elapsed < 1.0 && !printed_)
            return;
        print(done, elapsed);
        if (tty_)
            std::fputc('\n', stderr);
    }

private:
    using Clock = std::chrono::steady_clock;
    static double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

    void print(long done, double elapsed)
    {
        const double rate = elapsed > 0 ? done / elapsed : 0.0;
        if (total_ > 0) {
            const double left = rate > 0 ? (total_ - done) / rate : 0.0;
            std::fprintf(stderr, "%sframe %ld/%ld  %.1f fps  %.1f s left%s", tty_ ? "\r" : "",
                         done, total_, rate, left, tty_ ? "   " : "\n");
        } else {
            std::fprintf(stderr, "%sframe %ld  %.1f fps%s", tty_ ? "\r" : "", done, rate,
                         tty_ ? "   " : "\n");
        }
        std::fflush(stderr);
        printed_ = true;
    }

    long total_;
    bool enabled_;
    bool tty_;
    bool printed_ = false;
    Clock::time_point start_, last_;
};

} // namespace hot::demo
