// WriteExr and ReadExr: load nsc_exr.so (exr_writer.h) on the first .exr write or read.
#include <dlfcn.h>

#include <cstring>

#include "renderer/image/exr_writer.h"
#include "renderer/image/module_loader.h"

namespace nsc::image {
namespace {

struct ExrModule {
    const ExrModuleApi* api = nullptr;
    std::string error;
};

ExrModule Load() {
    ExrModule m;
    std::string tried;
    void* handle = OpenModule("nsc_exr.so", "NSC_EXR_MODULE", &tried);
    if (!handle) {
        m.error = "cannot load the OpenEXR module (nsc_exr.so):" + tried;
        return m;
    }
    auto entry = reinterpret_cast<ExrModuleEntryFn>(dlsym(handle, "nsc_exr_module"));
    const ExrModuleApi* api = entry ? entry() : nullptr;
    if (!api || std::strcmp(api->buildId, NSC_BUILD_ID) != 0) {
        m.error = "the OpenEXR module nsc_exr.so is not from this nsc build";
        return m;
    }
    m.api = api;
    return m;
}

const ExrModule& Module() {
    static const ExrModule module = Load();
    return module;
}

}  // namespace

IoStatus WriteExr(const std::string& path, const ImageView& view) {
    const ExrModule& module = Module();
    if (!module.api) return IoStatus::Error("cannot write '" + path + "': " + module.error);
    return module.api->write(path, view);
}

IoStatus ReadExr(const std::string& path, ExrPlanes* out) {
    const ExrModule& module = Module();
    if (!module.api) return IoStatus::Error("cannot read '" + path + "': " + module.error);
    return module.api->read(path, out);
}

}  // namespace nsc::image
