// gl_check: exits 0 when the seed map's OpenGL (an OSMesa core-profile context with its shaders)
// can be created here, else prints why and exits 1. tests/support/require.sh runs it for the
// tests that need OpenGL, so that a machine without it reports them as Skipped.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "renderer/methods/seedmap/seed_rasterizer.h"

int main() {
    std::string error;
    auto rasterizer = nsc::render::SeedRasterizer::Create(&error);
    if (!rasterizer) {
        std::printf("%s\n", error.empty() ? "SeedRasterizer::Create failed" : error.c_str());
        return 1;
    }
    std::fflush(stdout);
    std::_Exit(0);  // LLVM's and Mesa's teardown is not what is being checked
}
