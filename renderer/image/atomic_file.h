// Atomic file output: write to a temporary file beside the target, then rename over it.
//
// Design note. A failed or interrupted write must never leave a truncated image or clobber an
// existing one. The temporary lives in the target's folder (rename is atomic only within one
// file system); a signal handler removes a pending temporary if the process is interrupted.
#pragma once

#include <string>

#include "renderer/image/image_data.h"

namespace nsc::image {

class AtomicOutput {
  public:
    /// Picks a fresh temporary path beside `target`; nothing is created yet.
    explicit AtomicOutput(std::string target);
    ~AtomicOutput();  ///< removes the temporary unless Commit() succeeded
    AtomicOutput(const AtomicOutput&) = delete;
    AtomicOutput& operator=(const AtomicOutput&) = delete;

    const std::string& TempPath() const { return temp_; }
    const std::string& Target() const { return target_; }
    /// Checks that the target's folder exists and is writable, before any work is spent.
    IoStatus CheckWritable() const;
    /// Renames the finished temporary over the target.
    IoStatus Commit();

  private:
    std::string target_, temp_;
    bool committed_ = false;
};

/// Installs SIGINT/SIGTERM handlers that delete pending temporaries, then re-raise.
void InstallInterruptCleanup();

}  // namespace nsc::image
