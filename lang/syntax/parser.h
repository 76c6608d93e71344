// Recursive-descent parser: tokens to an AST (Program).
//
// Design note. Errors go to Diagnostics; after one the parser resynchronises at the next
// directive or statement boundary (panic mode, as in Crafting Interpreters), so one run
// reports several independent errors. The parser resolves built-in names but never looks at
// user identifiers' values: `Foo(1)` is a macro call whatever Foo turns out to be.
#pragma once

#include <string_view>
#include <vector>

#include <memory>

#include "lang/memory_budget.h"
#include "lang/stack_guard.h"
#include "lang/syntax/ast.h"
#include "lang/syntax/lexer.h"

namespace nsc::lang {

/// Parses one file's tokens, reading them from the stream as it goes. Returns the program even
/// after errors (with what could be read). `included`: the file is read by #include (its messages
/// say what an include may hold). `stack`: the guard of the evaluation that reads the file (null:
/// measured from here), so that nesting deeper than the stack holds is an error and not an
/// overflow. `memory`: the budget a file's syntax tree may grow to (null: none).
std::unique_ptr<Program> Parse(TokenStream& tokens, int file, Interner& names, Diagnostics& diags,
                               bool included = false, const StackGuard* stack = nullptr,
                               MemoryBudget* memory = nullptr);

/// Parses a lone expression (used for -D NAME=VALUE); null after an error.
ExprPtr ParseExpression(const std::vector<Token>& tokens, Interner& names, Diagnostics& diags);

/// The directives the language runs, without their '#', in the parser's table order.
std::vector<std::string_view> DirectiveNames();

/// True for a directive closed by #end (#if, #while, #macro, ...).
bool DirectiveOpensBody(std::string_view name);

/// True for words the language reserves as keywords (not usable as identifiers).
bool IsReservedWord(std::string_view word);

}  // namespace nsc::lang
