// nsc import: a STEP or IGES model as an SDL include file of trimmed nurbs_patch objects,
// through the CAD module (renderer/cad/cad_abi.h), which only this command loads.
#include <cctype>
#include <cmath>
#include <cstdio>
#include <string>

#include "renderer/cad/cad_loader.h"
#include "renderer/cli/arguments.h"
#include "renderer/cli/commands.h"
#include "renderer/cli/exit_codes.h"
#include "renderer/image/atomic_file.h"

namespace nsc::cli {
namespace {

// A valid SDL identifier: a letter or '_' first, then letters, digits and '_'.
bool IsIdentifier(const std::string& s) {
    if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) return false;
    for (unsigned char c : s)
        if (!std::isalnum(c) && c != '_') return false;
    return true;
}

// The default object name: the model file's stem made an identifier ("nist-1.stp" -> nist_1).
std::string NameFromPath(const std::string& path) {
    std::string stem = path.substr(path.find_last_of('/') + 1);
    stem = stem.substr(0, stem.find_last_of('.'));
    std::string id;
    for (unsigned char c : stem) id += std::isalnum(c) ? static_cast<char>(c) : '_';
    if (id.empty() || std::isdigit(static_cast<unsigned char>(id[0]))) id = "Part_" + id;
    return id;
}

void AppendText(const char* text, unsigned long length, void* context) {
    static_cast<image::TextOutput*>(context)->write(text, static_cast<std::streamsize>(length));
}

void PrintWarning(const char* message, void*) {
    std::fprintf(stderr, "nsc: warning: %s\n", message);
}

}  // namespace

int RunImport(const Words& words) {
    std::string input, output, name;
    double scale = 1;
    bool colors = true;
    try {
        Arguments args(words, {"--output", "--scale", "--name"}, {"--no-color"},
                       {{"-o", "--output"}});
        if (args.Positionals().size() != 1)
            throw UsageError{args.Positionals().empty() ? "no model file given"
                                                        : "more than one model file given"};
        input = args.Positionals()[0];
        if (!args.Value("--output")) throw UsageError{"no output file given (-o MODEL.inc)"};
        output = *args.Value("--output");
        scale = args.Double("--scale").value_or(1.0);
        if (!std::isfinite(scale) || scale <= 0)
            throw UsageError{"--scale must be a positive number"};
        name = args.Value("--name").value_or(NameFromPath(input));
        if (!IsIdentifier(name))
            throw UsageError{"--name '" + name + "' is not an identifier (letters, digits, _)"};
        colors = !args.Has("--no-color");
    } catch (const UsageError& e) {
        return UsageFailure("import", e.message);
    }
    const cad::CadModule& module = cad::LoadCadModule();
    if (!module.Loaded()) {
        std::fprintf(stderr, "nsc: error: %s\n", module.error.c_str());
        return kExitInternal;
    }
    image::ProtectInput(input, "the model file");
    if (image::IoStatus s = image::CheckWritable(output); !s.ok) {
        std::fprintf(stderr, "nsc: error: %s\n", s.message.c_str());
        return kExitIo;
    }
    image::TextOutput text(output);
    NscCadOptions options{scale, name.c_str(), colors ? 1 : 0};
    NscCadSummary summary{};
    char err[2048] = "";
    const int rc = module.import(input.c_str(), &options, AppendText, PrintWarning, &text, &summary,
                                 err, sizeof err);
    if (rc != 0) {
        std::fprintf(stderr, "nsc: error: %s\n", err);
        return rc == 2 ? kExitIo : kExitSceneError;
    }
    if (image::IoStatus s = text.Commit(); !s.ok) {
        std::fprintf(stderr, "nsc: error: %s\n", s.message.c_str());
        return kExitIo;
    }
    std::fprintf(stderr,
                 "nsc: %s: %d part(s), %d placed, %d face(s): %d written as nurbs_patch, %d not "
                 "converted; %s declares %s\n",
                 input.c_str(), summary.parts, summary.instances, summary.faces, summary.patches,
                 summary.notConverted, output.c_str(), name.c_str());
    return kExitOk;
}

}  // namespace nsc::cli
