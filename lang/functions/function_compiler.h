// Compiles a function body (`function (a, b) { expr }`) into a scene::FunctionProgram.
//
// Design note. A function is compiled once, where its declaration runs, as POV-Ray compiles
// it: the identifiers of the scene it names are read then (a float becomes a constant, a
// function becomes a call of that function's program), so redeclaring them later does not
// change the function. What the body may contain is POV-Ray's function syntax: numbers,
// parameters, + - * / ! and the comparisons and logic operators, ?:, the math built-ins,
// calls of other functions and internal(N). Everything else is an error that names it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "lang/syntax/ast.h"
#include "renderer/scene/function.h"

namespace nsc::lang {

class Evaluator;

/// The program of the function declared by `definition` (a MacroDef with isFunction), named
/// `name` in messages. Fails through the evaluator (file:line:col) on what it cannot compile.
std::shared_ptr<const scene::FunctionProgram> CompileFunction(Evaluator& evaluator,
                                                              const Item& definition,
                                                              const std::string& name);

}  // namespace nsc::lang
