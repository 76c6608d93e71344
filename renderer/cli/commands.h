// The subcommands of nsc. Each takes the words after its name and returns an exit code.
#pragma once

#include <string>
#include <vector>

namespace nsc::cli {

using Words = std::vector<std::string>;

int RunRender(const Words& args);
int RunCheck(const Words& args);
int RunDump(const Words& args);
int RunTest(const Words& args);
int RunValidate(const Words& args);
int RunProbe(const Words& args);
int RunImport(const Words& args);  // import_command.cpp
/// POV-Ray's command line (`nsc +Iscene.pov +Oout.png +W800 file.ini`), rendered as by render.
int RunPovray(const Words& args);

/// \brief A subcommand for the dispatcher and for `nsc --help`.
struct Command {
    const char* name;
    const char* usage;    ///< the usage line(s) after "nsc "
    const char* summary;  ///< one line for --help
    int (*run)(const Words&);
};

const std::vector<Command>& AllCommands();

/// The usage line of POV-Ray's command line, after "nsc ".
const char* PovrayUsage();

/// Prints "nsc: error: MESSAGE" and the command's usage ("povray": POV-Ray's command line);
/// returns kExitUsage.
int UsageFailure(const std::string& command, const std::string& message);

}  // namespace nsc::cli
