#include "lang/io/scene_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <system_error>

namespace nsc::lang {

namespace fs = std::filesystem;

namespace {

fs::path Canonical(const fs::path& p) {
    std::error_code ec;
    fs::path c = fs::weakly_canonical(fs::absolute(p, ec), ec);
    return ec ? fs::absolute(p, ec).lexically_normal() : c;
}

bool Under(const fs::path& root, const fs::path& p) {
    auto [r, c] = std::mismatch(root.begin(), root.end(), p.begin(), p.end());
    return r == root.end();
}

bool LedgerHas(const fs::path& folder, const std::string& leaf) {
    std::ifstream in(folder / kLedgerName);
    std::string line;
    while (std::getline(in, line))
        if (line == leaf) return true;
    return false;
}

void LedgerAdd(const fs::path& folder, const std::string& leaf) {
    if (LedgerHas(folder, leaf)) return;
    std::ofstream out(folder / kLedgerName, std::ios::app);
    out << leaf << '\n';
}

}  // namespace

WriteAccess::WriteAccess(const Options& options, const std::string& sceneFolder) {
    base_ = Canonical(sceneFolder.empty() ? "." : sceneFolder);
    roots_.push_back(base_);
    for (const std::string& d : options.writeFolders) roots_.push_back(Canonical(d));
    for (const std::string& d : options.allowWrite) roots_.push_back(Canonical(d));
}

bool WriteAccess::MayWrite(const fs::path& path) const {
    const fs::path c = Canonical(path);
    for (const fs::path& root : roots_)
        if (Under(root, c)) return true;
    return false;
}

std::string WriteAccess::WritableFolders() const {
    std::string list;
    for (const fs::path& root : roots_) list += (list.empty() ? "" : ", ") + root.string();
    return list;
}

std::string SceneFile::OpenForWriting(const std::string& name, Mode mode, const WriteAccess& access,
                                      SceneFile* out) {
    if (name.empty()) return "an empty file name";
    if (name.find('\0') != std::string::npos) return "the name contains a NUL byte";
    fs::path path = fs::path(name).is_absolute() ? fs::path(name) : access.Base() / name;
    path = path.lexically_normal();
    if (!access.MayWrite(path))
        return "it is outside the folders a scene may write (" + access.WritableFolders() +
               "); allow its folder with --allow-write DIR";
    const fs::path canonical = Canonical(path);
    const fs::path folder = canonical.parent_path();
    const std::string leaf = canonical.filename().string();
    if (leaf == kLedgerName) return "nsc keeps its own record in that file";
    std::error_code ec;
    const auto st = fs::symlink_status(canonical, ec);
    int fd = -1;
    if (!fs::exists(st)) {
        // New: created exclusively (never through a link planted meanwhile), then recorded.
        fd = ::open(canonical.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
        if (fd < 0) return std::strerror(errno);
        LedgerAdd(folder, leaf);
    } else {
        if (!fs::is_regular_file(st)) return "it exists and is not a regular file";
        if (!LedgerHas(folder, leaf))
            return "it exists and nsc did not create it: a scene never overwrites or appends to "
                   "a file it did not write (remove the file to let the scene write it)";
        int flags = O_WRONLY | O_NOFOLLOW | O_CLOEXEC | (mode == Mode::Append ? O_APPEND : O_TRUNC);
        fd = ::open(canonical.c_str(), flags);
        if (fd < 0) return std::strerror(errno);
    }
    out->mode_ = mode;
    out->path_ = canonical.string();
    out->fd_ = fd;
    return {};
}

void SceneFile::SetReadText(std::string_view text, int fileIndex, std::string path) {
    mode_ = Mode::Read;
    path_ = std::move(path);
    tokens_ = Tokenize(text, fileIndex);
    pos_ = 0;
}

std::string SceneFile::Write(std::string_view text, std::size_t maxBytes) {
    if (text.size() > maxBytes - std::min(written_, maxBytes))
        return "it would grow past " + std::to_string(maxBytes) +
               " bytes, the largest file a scene may read or write (Limits::maxFileBytes)";
    written_ += text.size();
    while (!text.empty()) {
        ssize_t n = ::write(fd_, text.data(), text.size());
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) return std::strerror(errno);
        text.remove_prefix(static_cast<std::size_t>(n));
    }
    return {};
}

void SceneFile::Close() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
}

SceneFile::~SceneFile() {
    Close();
}

std::string FormatWrittenFloat(double f) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%g", f);
    return buf;
}

}  // namespace nsc::lang
