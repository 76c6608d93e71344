// internal(77). functions.inc binds no name to it: it is the evaluator behind POV-Ray's
// `function { pattern { ... } }`, which hands it the pattern as hidden data of the function
// (POV-Ray's source calls it f_pattern). Written directly as `function { internal(77) }` it has
// no pattern, and POV-Ray then answers 0 everywhere; so does this one. A pattern function needs
// its pattern, which a FunctionProgram's Internal call cannot carry, so it cannot come through
// this entry.
#include "renderer/function/internal/families.h"

namespace nsc::function::internal {

double BarePattern(const double*, const Context&) {
    return 0.0;
}

}  // namespace nsc::function::internal
