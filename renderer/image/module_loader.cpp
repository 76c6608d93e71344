#include "renderer/image/module_loader.h"

#include <dlfcn.h>

#include <cstdlib>
#include <vector>

#include "renderer/image/executable_folder.h"

namespace nsc::image {

void* OpenModule(const std::string& file, const char* envVar, std::string* tried) {
    std::vector<std::string> candidates;
    if (const char* env = std::getenv(envVar); env && *env) candidates.push_back(env);
    if (std::string dir = ExecutableFolder(); !dir.empty()) {
        candidates.push_back(dir + "/" + file);
        candidates.push_back(dir + "/../" + file);                       // test binaries
        candidates.push_back(dir + "/" NSC_MODULE_FROM_BIN "/" + file);  // installed
    }
    candidates.push_back(file);
    for (const std::string& path : candidates) {
        if (void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL)) return handle;
        *tried += "\n  " + path + ": " + dlerror();
    }
    return nullptr;
}

}  // namespace nsc::image
