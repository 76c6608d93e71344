#include "renderer/image/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace nsc::image {
namespace {

// One pending temporary at a time is enough for nsc (images are written one after another);
// the path is kept in a static buffer so the signal handler can unlink it safely.
char gPendingTemp[4096];
std::atomic<bool> gHavePending{false};

void OnSignal(int sig) {
    if (gHavePending.load()) unlink(gPendingTemp);
    std::signal(sig, SIG_DFL);
    std::raise(sig);
}

std::string FolderOf(const std::string& path) {
    std::filesystem::path p(path);
    std::filesystem::path dir = p.parent_path();
    return dir.empty() ? std::string(".") : dir.string();
}

}  // namespace

AtomicOutput::AtomicOutput(std::string target) : target_(std::move(target)) {
    std::filesystem::path p(target_);
    std::string name = p.filename().string();
    // Keep the extension last: some writers choose the format by it.
    std::string ext = p.extension().string();
    std::string stem = name.substr(0, name.size() - ext.size());
    std::filesystem::path tmp = p.parent_path() /
        ("." + stem + ".nsc-tmp-" + std::to_string(getpid()) + ext);
    temp_ = tmp.string();
    if (temp_.size() < sizeof(gPendingTemp)) {
        std::memcpy(gPendingTemp, temp_.c_str(), temp_.size() + 1);
        gHavePending.store(true);
    }
}

AtomicOutput::~AtomicOutput() {
    if (!committed_) std::remove(temp_.c_str());
    gHavePending.store(false);
}

IoStatus AtomicOutput::CheckWritable() const {
    std::string dir = FolderOf(target_);
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec))
        return IoStatus::Error("cannot write '" + target_ + "': folder '" + dir +
                               "' does not exist");
    if (access(dir.c_str(), W_OK) != 0)
        return IoStatus::Error("cannot write '" + target_ + "': folder '" + dir +
                               "' is not writable");
    if (std::filesystem::is_directory(target_, ec))
        return IoStatus::Error("cannot write '" + target_ + "': it is a folder");
    return IoStatus::Ok();
}

IoStatus AtomicOutput::Commit() {
    if (std::rename(temp_.c_str(), target_.c_str()) != 0) {
        int e = errno;
        std::remove(temp_.c_str());
        return IoStatus::Error("cannot write '" + target_ + "': " + std::strerror(e));
    }
    committed_ = true;
    gHavePending.store(false);
    return IoStatus::Ok();
}

void InstallInterruptCleanup() {
    std::signal(SIGINT, OnSignal);
    std::signal(SIGTERM, OnSignal);
}

}  // namespace nsc::image
