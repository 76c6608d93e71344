// nsc merge: parts (tiles, regions) of one render assembled into the whole image.
//
// Design note. Parts are refused unless they come from the same scene text (the digest), the
// same options and the same image size, and together cover every pixel exactly once; what is
// missing is named (tiles by number). EXR parts hold the render's floats, so the merged EXR has
// the whole render's pixels bit for bit and a merged PNG its bytes (the same floats, the same
// encoder); PNG parts hold the 8-bit codes, which are copied as they are.
#pragma once

#include <string>
#include <vector>

namespace nsc::farm {

struct MergeRequest {
    std::vector<std::string> parts;  ///< sidecars (.json) or part images (IMAGE: IMAGE.json)
    std::string output;              ///< the whole image
    std::string aov;                 ///< the whole AOV file (.exr), or empty
    int threads = 1;                 ///< for the PNG encoder
};

struct MergeOutcome {
    enum class Status { Ok, PartsDisagree, Io };
    Status status = Status::Ok;
    std::string message;  ///< for the user, when not Ok
};

MergeOutcome MergeParts(const MergeRequest& request);

}  // namespace nsc::farm
