#include "lang/io/file_access.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <system_error>

namespace nsc::lang {

namespace fs = std::filesystem;

namespace {

const char* KindOf(mode_t mode) {
    if (S_ISDIR(mode)) return "a folder";
    if (S_ISFIFO(mode)) return "a FIFO";
    if (S_ISCHR(mode)) return "a character device";
    if (S_ISBLK(mode)) return "a block device";
    if (S_ISSOCK(mode)) return "a socket";
    return "not a regular file";
}

/// Reads `fd` to its end (or past maxBytes). False with errno set on a read error.
bool ReadAll(int fd, std::size_t maxBytes, std::string* text, bool* tooLarge) {
    char buffer[1 << 16];
    for (;;) {
        ssize_t n = ::read(fd, buffer, sizeof buffer);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) return false;
        if (n == 0) return true;
        if (text->size() + static_cast<std::size_t>(n) > maxBytes) {
            *tooLarge = true;
            return true;
        }
        text->append(buffer, static_cast<std::size_t>(n));
    }
}

FileRead Failed(FileRead::Status status, std::string path, std::string reason) {
    FileRead r;
    r.status = status;
    r.path = std::move(path);
    r.reason = std::move(reason);
    return r;
}

FileRead ReadFd(int fd, const std::string& path, std::size_t maxBytes) {
    FileRead r;
    bool tooLarge = false;
    if (!ReadAll(fd, maxBytes, &r.text, &tooLarge)) {
        int e = errno;
        ::close(fd);
        return Failed(FileRead::Status::Unreadable, path, std::strerror(e));
    }
    ::close(fd);
    if (tooLarge)
        return Failed(FileRead::Status::TooLarge, path,
                      "larger than " + std::to_string(maxBytes) + " bytes");
    r.status = FileRead::Status::Ok;
    r.path = path;
    return r;
}

// Opens `path` for reading without waiting: opening a FIFO that has no writer would block.
// -1 and *failed set when it cannot be opened.
int OpenWithoutWaiting(const std::string& path, FileRead* failed) {
    int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
    if (fd < 0) {
        int e = errno;
        *failed = Failed(e == ENOENT ? FileRead::Status::NotFound : FileRead::Status::Unreadable,
                         path, std::strerror(e));
    }
    return fd;
}

// Reads from here on wait for data (a pipe's writer) instead of failing with EAGAIN.
void MakeBlocking(int fd) {
    int flags = ::fcntl(fd, F_GETFL);
    if (flags >= 0) ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
}

}  // namespace

FileRead ReadRegularFile(const std::string& path, std::size_t maxBytes,
                         const std::function<bool(const fs::path&)>& mayRead) {
    FileRead failed;
    const int fd = OpenWithoutWaiting(path, &failed);
    if (fd < 0) return failed;
    if (mayRead) {
        std::error_code ec;
        const fs::path opened = fs::read_symlink("/proc/self/fd/" + std::to_string(fd), ec);
        if (ec || !mayRead(opened)) {
            ::close(fd);
            return Failed(FileRead::Status::Refused, path, "");
        }
    }
    struct stat st {};
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        ::close(fd);
        return Failed(FileRead::Status::NotRegular, path, KindOf(st.st_mode));
    }
    if (static_cast<std::uint64_t>(st.st_size) > maxBytes) {
        ::close(fd);
        return Failed(FileRead::Status::TooLarge, path,
                      std::to_string(st.st_size) + " bytes, more than the " +
                          std::to_string(maxBytes) + " allowed");
    }
    MakeBlocking(fd);
    return ReadFd(fd, path, maxBytes);
}

FileRead ReadSceneInput(const std::string& path, std::size_t maxBytes, double fifoWaitSeconds) {
    if (path == "-") return ReadFd(::dup(STDIN_FILENO), "<stdin>", maxBytes);
    FileRead failed;
    const int fd = OpenWithoutWaiting(path, &failed);
    if (fd < 0) return failed;
    struct stat st {};
    if (::fstat(fd, &st) != 0) {
        int e = errno;
        ::close(fd);
        return Failed(FileRead::Status::Unreadable, path, std::strerror(e));
    }
    if (S_ISFIFO(st.st_mode)) {
        // A pipe already open in this process (`nsc render <(generator)`) has its writer,
        // however slow it is. A named FIFO nobody writes to would block a plain read forever:
        // wait a bounded time for data.
        const bool inherited =
            path.rfind("/dev/fd/", 0) == 0 || path.rfind("/proc/self/fd/", 0) == 0;
        pollfd p{fd, POLLIN, 0};
        const int ready = inherited ? 1 : ::poll(&p, 1, static_cast<int>(fifoWaitSeconds * 1000));
        if (!inherited && (ready <= 0 || !(p.revents & (POLLIN | POLLHUP)))) {
            ::close(fd);
            return Failed(FileRead::Status::Unreadable, path,
                          "a FIFO with no writer (waited " +
                              std::to_string(static_cast<int>(fifoWaitSeconds)) + " s)");
        }
    } else if (!S_ISREG(st.st_mode)) {
        ::close(fd);
        return Failed(FileRead::Status::NotRegular, path, KindOf(st.st_mode));
    }
    MakeBlocking(fd);
    return ReadFd(fd, path, maxBytes);
}

FileAccess::FileAccess(const Options& options, const std::string& sceneFolder) {
    includePath_ = options.includePaths;
    if (options.useEnvironmentIncludePath) {
        if (const char* env = std::getenv("NSC_INCLUDE_PATH")) {
            std::string s(env);
            for (std::size_t b = 0; b <= s.size();) {
                std::size_t e = s.find(':', b);
                if (e == std::string::npos) e = s.size();
                if (e > b) includePath_.push_back(s.substr(b, e - b));
                b = e + 1;
            }
        }
    }
    if (!options.stdlibDir.empty()) includePath_.push_back(options.stdlibDir);
    auto addRoot = [this](const std::string& folder) {
        std::error_code ec;
        fs::path canonical = fs::weakly_canonical(fs::absolute(folder, ec), ec);
        if (!ec && !canonical.empty()) readableRoots_.push_back(canonical);
    };
    addRoot(sceneFolder.empty() ? "." : sceneFolder);
    for (const std::string& d : includePath_) addRoot(d);
    for (const std::string& d : options.allowRead) addRoot(d);
}

std::vector<std::string> FileAccess::SearchFolders(const std::string& includingFolder) const {
    std::vector<std::string> dirs;
    dirs.push_back(includingFolder.empty() ? "." : includingFolder);
    dirs.insert(dirs.end(), includePath_.begin(), includePath_.end());
    return dirs;
}

bool FileAccess::MayRead(const fs::path& path) const {
    std::error_code ec;
    const fs::path absolute = fs::absolute(path, ec);
    if (ec) return false;
    fs::path canonical = fs::weakly_canonical(absolute, ec);
    // A link loop cannot be resolved: judged by its name here, the open then reports the loop.
    if (ec) canonical = absolute.lexically_normal();
    for (const fs::path& root : readableRoots_) {
        auto [r, c] = std::mismatch(root.begin(), root.end(), canonical.begin(), canonical.end());
        if (r == root.end()) return true;
    }
    return false;
}

std::string FileAccess::ReadableFolders() const {
    std::string list;
    for (const fs::path& root : readableRoots_) list += (list.empty() ? "" : ", ") + root.string();
    return list;
}

FileRead FileAccess::Find(const std::string& name, const std::string& includingFolder,
                          std::size_t maxBytes) const {
    return FindWith(name, includingFolder, maxBytes,
                    [this](const fs::path& p) { return MayRead(p); });
}

bool FileAccess::MayReadFont(const fs::path& path) const {
    if (MayRead(path)) return true;
    std::error_code ec;
    const fs::path canonical = fs::weakly_canonical(fs::absolute(path, ec), ec);
    if (ec) return false;
    for (const fs::path root : {"/usr/share/fonts", "/usr/local/share/fonts"}) {
        auto [r, c] = std::mismatch(root.begin(), root.end(), canonical.begin(), canonical.end());
        if (r == root.end()) return true;
    }
    return false;
}

FileRead FileAccess::FindFont(const std::string& name, const std::string& includingFolder,
                              std::size_t maxBytes) const {
    return FindWith(name, includingFolder, maxBytes,
                    [this](const fs::path& p) { return MayReadFont(p); });
}

FileRead FileAccess::FindWith(const std::string& name, const std::string& includingFolder,
                              std::size_t maxBytes,
                              const std::function<bool(const fs::path&)>& mayRead) const {
    // A NUL ends a name where the system reads it: "a.inc\0x" would open a.inc.
    if (name.find('\0') != std::string::npos)
        return Failed(FileRead::Status::Unreadable, name, "the name contains a NUL byte");
    std::vector<std::string> candidates;
    if (fs::path(name).is_absolute()) {
        candidates.push_back(name);
    } else {
        for (const std::string& d : SearchFolders(includingFolder))
            candidates.push_back((fs::path(d) / name).lexically_normal().string());
    }
    // A name that leads outside is refused whether or not a file is there: the answer must
    // not tell the scene what exists outside its folders.
    FileRead refused;
    for (const std::string& candidate : candidates) {
        if (!mayRead(candidate)) {
            if (refused.status != FileRead::Status::Refused)
                refused = Failed(FileRead::Status::Refused, candidate, "");
            continue;
        }
        std::error_code ec;
        if (!fs::exists(fs::symlink_status(candidate, ec)) || ec) continue;
        if (!fs::exists(candidate, ec) && !ec) continue;  // a dangling link (a loop: opened)
        FileRead r = ReadRegularFile(candidate, maxBytes, mayRead);
        r.path = candidate;
        return r;
    }
    return refused.status == FileRead::Status::Refused ? refused : FileRead{};
}

std::string FileReadMessage(const FileRead& r, const std::string& what, const std::string& name,
                            const FileAccess& access) {
    switch (r.status) {
        case FileRead::Status::Ok:
            return {};
        case FileRead::Status::NotFound:
            return "cannot find " + what + " '" + name + "'";
        case FileRead::Status::Refused:
            return "cannot read " + what + " '" + name +
                   "': it is outside the folders a scene may read (" + access.ReadableFolders() +
                   "); allow its folder with --allow-read DIR";
        case FileRead::Status::NotRegular:
            return "cannot read " + what + " '" + name + "': it is " + r.reason +
                   ", not a regular file";
        case FileRead::Status::Unreadable:
        case FileRead::Status::TooLarge:
            return "cannot read " + what + " '" + name + "': " + r.reason;
    }
    return {};
}

}  // namespace nsc::lang
