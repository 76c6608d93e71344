// POV-Ray's internal functions: the numbered functions that functions.inc binds with
// `#declare f_sphere = function { internal(61) }`.
//
// Design note. One table (internal_functions.cpp) maps each number to its name, its parameter
// count (x, y, z and the extra parameters functions.inc documents) and its evaluator; the
// evaluators live by family in internal/. The numbers are POV-Ray 3.7's, so functions.inc
// (and any scene that writes internal(N) itself) runs unchanged.
#pragma once

namespace nsc::function {

struct Context;

struct InternalFunction {
    int number;          ///< N of internal(N)
    const char* name;    ///< functions.inc's name, for messages: "f_sphere"
    int parameterCount;  ///< x, y, z and the extra parameters
    double (*evaluate)(const double* args, const Context& context);
    /// It keeps something from its program's first call (scene::FirstCallMemory), as POV-Ray's
    /// f_ridged_mf does: a program of this function needs a FunctionProgram::firstCall.
    bool remembersFirstCall = false;
};

/// The internal function `number`; null when POV-Ray has none of that number.
const InternalFunction* FindInternalFunction(int number);

}  // namespace nsc::function
