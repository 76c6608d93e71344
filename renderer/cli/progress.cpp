#include "renderer/cli/progress.h"

#include <unistd.h>

#include <cstdio>

namespace nsc::cli {

Progress::Progress(bool enabled, std::string label)
    : enabled_(enabled),
      label_(std::move(label)),
      start_(std::chrono::steady_clock::now()),
      lastDraw_(start_) {}

Progress::~Progress() {
    Finish();
}

bool Progress::WantedOnStderr(bool quiet) {
    return !quiet && isatty(STDERR_FILENO) == 1;
}

void Progress::Update(double fraction) {
    if (!enabled_) return;
    std::lock_guard<std::mutex> lock(mutex_);
    auto now = std::chrono::steady_clock::now();
    if (drawn_ && fraction < 1.0 && now - lastDraw_ < std::chrono::milliseconds(100)) return;
    lastDraw_ = now;
    double elapsed = std::chrono::duration<double>(now - start_).count();
    char eta[32] = "--";
    if (fraction > 0.01)
        std::snprintf(eta, sizeof eta, "%.1f s", elapsed * (1 - fraction) / fraction);
    std::fprintf(stderr, "\r\033[K%s %3d%%  elapsed %.1f s  ETA %s", label_.c_str(),
                 static_cast<int>(fraction * 100.0), elapsed, eta);
    std::fflush(stderr);
    drawn_ = true;
}

void Progress::Finish() {
    if (!enabled_ || !drawn_) return;
    std::lock_guard<std::mutex> lock(mutex_);
    std::fputs("\r\033[K", stderr);
    std::fflush(stderr);
    drawn_ = false;
}

}  // namespace nsc::cli
