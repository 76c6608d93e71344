// Exit codes of the nsc executable (BSD sysexits where one fits).
#pragma once

namespace nsc::cli {

enum ExitCode : int {
    kExitOk = 0,
    kExitTestFailed = 1,   ///< `nsc test`: a scene did not match its golden image
    kExitUsage = 2,        ///< bad command line
    kExitSceneError = 65,  ///< EX_DATAERR: syntax or evaluation error in the scene
    kExitInternal = 70,    ///< EX_SOFTWARE: a bug or a renderer failure
    kExitIo = 74,          ///< EX_IOERR: a file could not be read or written
};

}  // namespace nsc::cli
