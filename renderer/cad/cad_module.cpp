// The CAD import module: loaded by dlopen only by `nsc import` (cad_abi.h).
#include <Standard_Failure.hxx>

#include <cstdio>
#include <string>

#include "renderer/cad/cad_abi.h"
#include "renderer/cad/cad_reader.h"
#include "renderer/cad/inc_writer.h"

namespace {

void SetError(char* err, int errLength, const std::string& message) {
    if (!err || errLength <= 0) return;
    std::snprintf(err, static_cast<size_t>(errLength), "%s", message.c_str());
}

std::string BaseName(const std::string& path) {
    const size_t slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

}  // namespace

extern "C" {

__attribute__((visibility("default"))) int nsc_cad_abi_version(void) {
    return NSC_CAD_ABI_VERSION;
}

__attribute__((visibility("default"))) int nsc_cad_import(
    const char* path, const NscCadOptions* options, NscCadTextSink text, NscCadWarningSink warning,
    void* context, NscCadSummary* summary, char* err, int errLength) {
    using namespace nsc::cad;
    *summary = NscCadSummary{};
    auto warn = [&](const std::string& message) {
        ++summary->warnings;
        warning(message.c_str(), context);
    };
    try {
        const Model model = ReadModel(path, options->name, options->colors != 0, warn);
        for (const Part& p : model.parts) {
            summary->faces += p.faceCount;
            summary->patches += static_cast<int>(p.patches.size());
            summary->notConverted += static_cast<int>(p.skipped.size());
        }
        summary->parts = static_cast<int>(model.parts.size());
        // Placed parts: each root and assembly child, expanded through the assemblies.
        std::vector<int> placed(model.assemblies.size(), 0);
        for (size_t a = 0; a < model.assemblies.size(); ++a)
            for (const Instance& i : model.assemblies[a].children)
                placed[a] += i.part >= 0 ? 1 : placed[i.assembly];
        for (const Instance& i : model.roots)
            summary->instances += i.part >= 0 ? 1 : placed[i.assembly];
        const std::string inc =
            WriteInc(model, IncOptions{options->name, BaseName(path), options->scale});
        text(inc.data(), inc.size(), context);
        return 0;
    } catch (const ReadError& e) {
        SetError(err, errLength, e.message);
        return e.malformed ? 1 : 2;
    } catch (const Standard_Failure& e) {
        SetError(err, errLength,
                 std::string(path) + ": OpenCASCADE failed: " + e.GetMessageString());
        return 1;
    }
}

}  // extern "C"
