// Which files a scene may read, and how they are found and read.
//
// Design note. POV-Ray's I/O restrictions keep what a scene reads inside the scene's own folder
// and its library paths; nsc does the same. Every name a scene gives (#include, file_exists, and
// the file I/O directives and image files that come later) is resolved here against the search
// folders, and read only when its real location - symbolic links and `..` resolved - lies under
// one of the folders a scene may read: the scene file's folder, the include path (-I,
// NSC_INCLUDE_PATH), the model library, and the folders the user allows with --allow-read. A
// refused file is never opened, so nothing of it can reach a message. Files are opened without
// blocking and read only when they are regular files: a FIFO, a device or a folder named by a
// scene is an error, never a hang.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "lang/lang.h"

namespace nsc::lang {

/// \brief What reading a file gave: its text, or why there is none.
struct FileRead {
    enum class Status { Ok, NotFound, Refused, NotRegular, Unreadable, TooLarge };
    Status status = Status::NotFound;
    std::string path;    ///< where the file was found (Ok, and the errors about a found file)
    std::string text;    ///< Ok: the contents
    std::string reason;  ///< the errors: why, for the message
};

/// \brief Reads a whole regular file without blocking on FIFOs or devices. `maxBytes` caps
/// what may be read (TooLarge beyond it). With `mayRead`, the file that was opened (its real
/// location, asked of the open descriptor) must pass it, else Refused: a link swapped between
/// a check of the name and the open cannot lead elsewhere.
FileRead ReadRegularFile(const std::string& path, std::size_t maxBytes,
                         const std::function<bool(const std::filesystem::path&)>& mayRead = {});

/// \brief Reads a scene given on the command line: a regular file, a pipe or FIFO (read to its
/// end; a FIFO waits at most `fifoWaitSeconds` for a writer), or "-" for standard input.
FileRead ReadSceneInput(const std::string& path, std::size_t maxBytes, double fifoWaitSeconds);

class FileAccess {
  public:
    /// `sceneFolder`: the folder of the scene file (the working folder for text without a file).
    FileAccess(const Options& options, const std::string& sceneFolder);

    /// The folders searched for a relative name used in a file of `includingFolder`, in order:
    /// that folder, -I, NSC_INCLUDE_PATH, the model library.
    std::vector<std::string> SearchFolders(const std::string& includingFolder) const;

    /// Finds `name` (absolute, or relative to each search folder in turn) and reads it. A
    /// found file outside the readable folders is Refused unless a later folder has a readable
    /// one.
    FileRead Find(const std::string& name, const std::string& includingFolder,
                  std::size_t maxBytes) const;

    /// Find for the font of a `text` object: besides the readable folders, a font may lie in
    /// the system's font folders (/usr/share/fonts, /usr/local/share/fonts), where Debian's
    /// povray-includes links timrom.ttf and the other POV-Ray fonts from the include folder.
    FileRead FindFont(const std::string& name, const std::string& includingFolder,
                      std::size_t maxBytes) const;

    /// True when `path` (which need not exist) lies under a folder a scene may read.
    bool MayRead(const std::filesystem::path& path) const;
    /// MayRead, or under a system font folder.
    bool MayReadFont(const std::filesystem::path& path) const;

    /// The folders a scene may read, for messages.
    std::string ReadableFolders() const;

  private:
    FileRead FindWith(const std::string& name, const std::string& includingFolder,
                      std::size_t maxBytes,
                      const std::function<bool(const std::filesystem::path&)>& mayRead) const;

    std::vector<std::string> includePath_;              ///< -I, NSC_INCLUDE_PATH, stdlib
    std::vector<std::filesystem::path> readableRoots_;  ///< canonical
};

/// The message for a failed read of `name` ("include file", "file"...), naming the cause.
std::string FileReadMessage(const FileRead& r, const std::string& what, const std::string& name,
                            const FileAccess& access);

}  // namespace nsc::lang
