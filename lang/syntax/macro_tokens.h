// The tokens of a #macro body that only parses once its #if branches are chosen.
//
// Design note. POV-Ray replays a macro's tokens at each call, so a body may open a block in
// one #if branch and close it in another (shapes.inc's HFCreate_ writes `#if (WriteFile)
// #write(F, "mesh2 {" ... #else mesh2 { #end`). nsc parses ahead, where such a body is no
// tree; it keeps its tokens instead, and each call splices the unbalanced #if groups by their
// conditions and parses the result (lang/eval/spliced_macros.cpp).
#pragma once

#include <deque>
#include <string>
#include <vector>

#include "lang/syntax/lexer.h"

namespace nsc::lang {

struct MacroTokens {
    std::vector<Token> tokens;        ///< the body, without an End token
    std::deque<std::string> strings;  ///< the decoded strings the String tokens view
    int file = -1;                    ///< the file the body is in
};

/// One #if / #ifdef / #ifndef group of a body: where its condition and branches are, as
/// token indices.
struct ConditionalGroup {
    std::size_t condBegin = 0, condEnd = 0;  ///< the parenthesised condition, parens included
    struct Branch {
        std::size_t headBegin, bodyBegin, bodyEnd;  ///< its #if/#else/#elseif and its body
    };
    std::vector<Branch> branches;
    std::size_t end = 0;   ///< the #end
    bool balanced = true;  ///< no branch opens or closes more blocks than it closes or opens
};

bool IsDirective(const Token& t, std::string_view name);
/// #if, #ifdef or #ifndef: the directives that start a ConditionalGroup.
bool OpensGroup(const Token& t);
/// Reads the group whose #if is at `at`; false when it is not closed before `limit`.
bool ReadGroup(const std::vector<Token>& t, std::size_t at, std::size_t limit, ConditionalGroup* g);
/// True when some #if group of `t` has a branch that opens or closes a block.
bool HasUnbalancedGroup(const std::vector<Token>& t);

}  // namespace nsc::lang
