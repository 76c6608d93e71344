// Files a scene opens with #fopen, reads with #read and writes with #write.
//
// Design note. POV-Ray's I/O restrictions apply to these as to #include: a file is read only
// under the folders a scene may read (FileAccess), and written only under the folders it may
// write: the scene's folder, the output image's folder and those allowed with --allow-write.
// A scene never clobbers a file it did not create: a name that already exists may be written
// or appended to only when an earlier run of nsc created it, which nsc records in a ledger
// (kLedgerName) in the file's folder. Files are created with O_EXCL and opened without
// following a final symbolic link, so a link planted between the check and the open cannot
// lead elsewhere.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "lang/lang.h"
#include "lang/syntax/lexer.h"

namespace nsc::lang {

/// The folders a scene may write, from the options and the scene's folder (canonical).
class WriteAccess {
  public:
    WriteAccess(const Options& options, const std::string& sceneFolder);
    /// True when `path` (which need not exist) lies under a folder a scene may write.
    bool MayWrite(const std::filesystem::path& path) const;
    std::string WritableFolders() const;
    /// Where a relative name is written: the scene's folder.
    const std::filesystem::path& Base() const { return base_; }

  private:
    std::filesystem::path base_;
    std::vector<std::filesystem::path> roots_;
};

/// The ledger of files nsc created in a folder, one name per line.
inline constexpr const char* kLedgerName = ".nsc-written";

/// \brief An open scene file: the tokens of a file opened for reading, or the descriptor of
/// one opened for writing or appending.
class SceneFile {
  public:
    enum class Mode { Read, Write, Append };

    /// Opens `path` for writing or appending under `access`. Empty error on success.
    static std::string OpenForWriting(const std::string& name, Mode mode, const WriteAccess& access,
                                      SceneFile* out);
    /// A file opened for reading: its text (already read under the read restrictions, held by
    /// the caller for as long as this file) is lexed as `fileIndex`, for messages about it.
    void SetReadText(std::string_view text, int fileIndex, std::string path);

    ~SceneFile();
    SceneFile() = default;
    SceneFile(const SceneFile&) = delete;
    SceneFile& operator=(const SceneFile&) = delete;

    Mode mode() const { return mode_; }
    const std::string& path() const { return path_; }

    /// Appends text to a file open for writing, at most `maxBytes` in all (what this scene
    /// wrote to it): a scene cannot fill the disk. Empty error on success.
    std::string Write(std::string_view text, std::size_t maxBytes);
    void Close();

    /// Reading: the next token of the file (End at its end) and a step past it.
    const Token& Peek() const { return tokens_.list[pos_]; }
    void Advance() {
        if (pos_ + 1 < tokens_.list.size()) ++pos_;
    }

  private:
    Mode mode_ = Mode::Read;
    std::string path_;
    int fd_ = -1;
    std::size_t written_ = 0;  ///< bytes this scene wrote to the file
    Tokens tokens_;
    std::size_t pos_ = 0;
};

/// How #write prints a float: as POV-Ray does (C's %g).
std::string FormatWrittenFloat(double f);

}  // namespace nsc::lang
