// Render progress on stderr: percentage, elapsed time and ETA, redrawn in place.
//
// Design note. Shown only when stderr is a terminal (a log file or CI gets nothing) and not
// with --quiet; updates are throttled so drawing never costs measurable render time.
#pragma once

#include <chrono>
#include <mutex>
#include <string>

namespace nsc::cli {

class Progress {
  public:
    /// `enabled` false makes every call a no-op.
    Progress(bool enabled, std::string label);
    ~Progress();
    void Update(double fraction);  ///< thread-safe
    void Finish();                 ///< clears the line

    /// True when progress should be shown: stderr is a terminal and not quiet.
    static bool WantedOnStderr(bool quiet);

  private:
    bool enabled_;
    bool drawn_ = false;
    std::string label_;
    std::chrono::steady_clock::time_point start_, lastDraw_;
    std::mutex mutex_;
};

}  // namespace nsc::cli
