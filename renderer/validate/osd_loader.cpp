// Loads nsc_osd.so (osd_module.h) for `nsc validate`.
#include <dlfcn.h>

#include <cstring>

#include "renderer/image/module_loader.h"
#include "renderer/validate/osd_module.h"

namespace nsc::validate {
namespace {

OsdModule Load() {
    OsdModule m;
    std::string tried;
    void* handle = image::OpenModule("nsc_osd.so", "NSC_OSD_MODULE", &tried);
    if (!handle) {
        m.error = "cannot load the OpenSubdiv module (nsc_osd.so):" + tried;
        return m;
    }
    auto entry = reinterpret_cast<OsdModuleEntryFn>(dlsym(handle, kOsdModuleEntry));
    const OsdModuleApi* api = entry ? entry() : nullptr;
    if (!api || std::strcmp(api->buildId, NSC_BUILD_ID) != 0) {
        m.error = "the OpenSubdiv module nsc_osd.so is not from this nsc build";
        return m;
    }
    m.api = api;
    return m;
}

}  // namespace

const OsdModule& LoadOsdModule() {
    static const OsdModule module = Load();
    return module;
}

}  // namespace nsc::validate
