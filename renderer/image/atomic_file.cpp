#include "renderer/image/atomic_file.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>
#include <random>
#include <vector>

namespace nsc::image {
namespace {

namespace fs = std::filesystem;

// One pending temporary at a time is enough for nsc (images are written one after another);
// the path is kept in a static buffer so the signal handler can unlink it safely.
char gPendingTemp[4096];
std::atomic<bool> gHavePending{false};

void OnSignal(int sig) {
    if (gHavePending.load()) unlink(gPendingTemp);
    std::signal(sig, SIG_DFL);
    std::raise(sig);
}

void RegisterPending(const std::string& temp) {
    gHavePending.store(false);
    if (temp.size() >= sizeof(gPendingTemp)) return;
    std::memcpy(gPendingTemp, temp.c_str(), temp.size() + 1);
    gHavePending.store(true);
}

void UnregisterPending(const std::string& temp) {
    if (gHavePending.load() && temp == gPendingTemp) gHavePending.store(false);
}

struct ProtectedInput {
    dev_t device;
    ino_t inode;
    std::string path, what;
};

std::vector<ProtectedInput>& ProtectedInputs() {
    static std::vector<ProtectedInput> inputs;
    return inputs;
}

std::string FolderOf(const std::string& path) {
    std::filesystem::path dir = std::filesystem::path(path).parent_path();
    return dir.empty() ? std::string(".") : dir.string();
}

IoStatus CannotWrite(const std::string& target, const std::string& why) {
    return IoStatus::Error("cannot write '" + target + "': " + why);
}

// The file a write through `path` lands in: symbolic links of the last component followed, as
// open() follows them (the folders on the way are the kernel's to follow, for rename too).
// Empty after 40 links (the kernel's own limit), a loop.
std::optional<std::string> FollowLinks(const std::string& path) {
    std::string p = path;
    for (int hops = 0; hops < 40; ++hops) {
        struct stat st;
        if (lstat(p.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return p;
        char link[4096];
        const ssize_t n = readlink(p.c_str(), link, sizeof link);
        if (n <= 0 || static_cast<size_t>(n) == sizeof link) return std::nullopt;
        const std::string to(link, static_cast<size_t>(n));
        p = to[0] == '/' ? to : (fs::path(p).parent_path() / to).string();
    }
    return std::nullopt;
}

// CheckWritable, also giving the resolved path when the target can be written.
IoStatus Check(const std::string& target, std::string* resolvedOut) {
    const std::optional<std::string> resolved = FollowLinks(target);
    if (!resolved) return CannotWrite(target, "too many levels of symbolic links");
    struct stat st;
    const bool exists = stat(resolved->c_str(), &st) == 0;
    if (exists && S_ISDIR(st.st_mode)) return CannotWrite(target, "it is a folder");
    if (exists)
        for (const ProtectedInput& in : ProtectedInputs())
            if (st.st_dev == in.device && st.st_ino == in.inode)
                return CannotWrite(target, "it is " + in.what + " '" + in.path +
                                               "' (nsc does not overwrite its input)");
    const std::string dir = FolderOf(*resolved);
    std::error_code ec;
    if (!fs::is_directory(dir, ec))
        return CannotWrite(target, *resolved == target
                                       ? "folder '" + dir + "' does not exist"
                                       : "it is a symbolic link to '" + *resolved +
                                             "', whose folder '" + dir + "' does not exist");
    // The temporary is made in the folder, so the folder must be writable, whatever the file.
    if (access(dir.c_str(), W_OK | X_OK) != 0)
        return CannotWrite(target, "folder '" + dir + "' is not writable");
    if (exists && !S_ISREG(st.st_mode)) return CannotWrite(target, "it is not a regular file");
    // As cp without -f: a file the user may not write is not replaced, though the folder
    // would allow the rename.
    if (exists && access(resolved->c_str(), W_OK) != 0)
        return CannotWrite(target,
                           "the file is write-protected (make it writable, or remove "
                           "it, to have nsc replace it)");
    if (resolvedOut) *resolvedOut = *resolved;
    return IoStatus::Ok();
}

// A temporary's name is PREFIX PID-RANDOM EXT, PREFIX = ".STEM.nsc-tmp-". The extension stays
// last (some writers choose the format by it); the stem is cut so the name fits in NAME_MAX.
struct TempName {
    std::string prefix, ext;
};

TempName TempNameOf(const std::string& resolved) {
    constexpr size_t kNameMax = 255;
    constexpr size_t kAdded = 1 + 9 + 10 + 1 + 8;  // ".", ".nsc-tmp-", PID, "-", RANDOM
    const fs::path p(resolved);
    const std::string name = p.filename().string();
    const std::string ext = p.extension().string();
    std::string stem = name.substr(0, name.size() - ext.size());
    stem.resize(std::min(
        stem.size(), kNameMax > kAdded + ext.size() ? kNameMax - kAdded - ext.size() : size_t{0}));
    return {"." + stem + ".nsc-tmp-", ext};
}

// The PID in a temporary's name, PREFIX PID[-HEX] EXT (the older form had no -HEX); 0 for any
// other file.
pid_t PidOfTemporary(const std::string& file, const TempName& n) {
    if (file.size() <= n.prefix.size() + n.ext.size() || file.rfind(n.prefix, 0) != 0 ||
        file.compare(file.size() - n.ext.size(), n.ext.size(), n.ext) != 0)
        return 0;
    const std::string middle =
        file.substr(n.prefix.size(), file.size() - n.prefix.size() - n.ext.size());
    auto is = [](int (*klass)(int)) {
        return [klass](char c) { return klass(static_cast<unsigned char>(c)) != 0; };
    };
    const size_t digits = static_cast<size_t>(
        std::find_if_not(middle.begin(), middle.end(), is(::isdigit)) - middle.begin());
    if (digits == 0 || digits > 10) return 0;
    const std::string rest = middle.substr(digits);
    if (!rest.empty() && (rest.size() < 2 || rest[0] != '-' ||
                          !std::all_of(rest.begin() + 1, rest.end(), is(::isxdigit))))
        return 0;
    const long long pid = std::stoll(middle.substr(0, digits));
    return pid > 0 && pid <= 0x7fffffff ? static_cast<pid_t>(pid) : 0;
}

// Removes this target's temporaries whose process no longer runs: a kill -9 gives nsc no
// chance to clean up, so the next write of the same file does it. A process that exists but
// is not ours to signal (EPERM) counts as running.
void RemoveStaleTemporaries(const std::string& folder, const TempName& n) {
    std::error_code ec;
    for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string file = it->path().filename().string();
        const pid_t pid = PidOfTemporary(file, n);
        if (pid == 0 || kill(pid, 0) == 0 || errno != ESRCH) continue;
        struct stat st;
        if (lstat(it->path().c_str(), &st) == 0 && S_ISREG(st.st_mode)) unlink(it->path().c_str());
    }
}

// Creates an empty temporary beside `resolved`. O_EXCL and O_NOFOLLOW: a file or link that
// someone placed at the name is never opened; the random part makes such a name unguessable.
std::string CreateTemporary(const std::string& resolved, const TempName& n, int* error) {
    std::random_device random;
    const fs::path folder = fs::path(resolved).parent_path();
    for (int attempt = 0; attempt < 16; ++attempt) {
        char suffix[16];
        std::snprintf(suffix, sizeof suffix, "-%08x", static_cast<unsigned>(random()));
        const std::string path =
            (folder / (n.prefix + std::to_string(getpid()) + suffix + n.ext)).string();
        const int fd =
            open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
        if (fd >= 0) {
            close(fd);
            return path;
        }
        if (errno != EEXIST) break;
    }
    *error = errno;
    return "";
}

}  // namespace

void ProtectInput(const std::string& path, const std::string& what) {
    struct stat st;
    if (stat(path.c_str(), &st) != 0) return;
    for (const auto& in : ProtectedInputs())
        if (in.device == st.st_dev && in.inode == st.st_ino) return;  // each frame reads it again
    ProtectedInputs().push_back({st.st_dev, st.st_ino, path, what});
}

IoStatus CheckWritable(const std::string& target) {
    return Check(target, nullptr);
}

AtomicOutput::AtomicOutput(std::string target) : target_(std::move(target)) {
    status_ = Check(target_, &resolved_);
    if (!status_.ok) return;
    const TempName name = TempNameOf(resolved_);
    RemoveStaleTemporaries(FolderOf(resolved_), name);
    int error = 0;
    temp_ = CreateTemporary(resolved_, name, &error);
    if (temp_.empty()) {
        status_ = CannotWrite(target_, std::string("no temporary file can be made beside it: ") +
                                           std::strerror(error));
        return;
    }
    RegisterPending(temp_);
}

AtomicOutput::~AtomicOutput() {
    if (temp_.empty()) return;
    if (!committed_) unlink(temp_.c_str());
    UnregisterPending(temp_);
}

IoStatus AtomicOutput::Commit() {
    if (!status_.ok) return status_;
    // Replacing a file keeps its permission bits (not set-id ones), as overwriting it would.
    struct stat st;
    if (stat(resolved_.c_str(), &st) == 0 && S_ISREG(st.st_mode))
        chmod(temp_.c_str(), st.st_mode & 0777);
    if (std::rename(temp_.c_str(), resolved_.c_str()) != 0) {
        int e = errno;
        unlink(temp_.c_str());
        return CannotWrite(target_, std::strerror(e));
    }
    committed_ = true;
    UnregisterPending(temp_);
    return IoStatus::Ok();
}

IoStatus TextOutput::Commit() {
    AtomicOutput out(target_);
    if (auto s = out.CheckWritable(); !s.ok) return s;
    auto failed = [this] {
        return IoStatus::Error("cannot write '" + target_ +
                               "': " + (errno ? std::strerror(errno) : "write failed"));
    };
    FILE* f = std::fopen(out.TempPath().c_str(), "w");
    if (!f) return failed();
    const std::string text = str();
    errno = 0;
    bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
    ok = (std::fclose(f) == 0) && ok;
    if (!ok) return failed();
    return out.Commit();
}

namespace {
void RemovePendingAtExit() {
    if (gHavePending.load()) unlink(gPendingTemp);
}
}  // namespace

void InstallInterruptCleanup() {
    // Every signal whose default is to end the process: a closed terminal (SIGHUP), a CPU or
    // file-size limit (SIGXCPU, SIGXFSZ), a broken pipe, a timer or a user's signal.
    for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE, SIGALRM, SIGVTALRM, SIGPROF, SIGUSR1,
                    SIGUSR2, SIGXCPU, SIGXFSZ})
        std::signal(sig, OnSignal);
    // A library that gives up with exit() (libjpeg on a full disk) runs the exit handlers:
    // nsc itself leaves with _Exit once its files are committed, so this runs only then.
    static const bool registered = std::atexit(RemovePendingAtExit) == 0;
    (void)registered;
}

}  // namespace nsc::image
