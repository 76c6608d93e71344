// POV-Ray 3.7's reserved words, and which of them nsc's parser reads as block vocabulary.
//
// Design note. A POV-Ray scene cannot use a reserved word as an identifier, and POV-Ray's
// include files and scenes use every one of them as the keyword it is. nsc's parser must know
// them all: a word it took for an identifier would fail as "undefined" where POV-Ray reads a
// keyword (`agate_turb 0.5`). The list is POV-Ray 3.7.0's own: each word is one that
// `#declare WORD = 1;` makes povray 3.7 stop with a parse error (checked word by word against
// the Debian povray 3.7.0.10 binary, candidates taken from its strings, its include files and
// example scenes, and POV-Ray 3.8's list of reserved words).
#pragma once

#include <span>
#include <string_view>

namespace nsc::lang {

/// Every reserved word of POV-Ray 3.7, sorted.
std::span<const std::string_view> PovrayReservedWords();

/// True for a reserved word the parser reads as block vocabulary (an item keyword): not a
/// directive, a built-in function or constant, a colour keyword, or one of the words of
/// expressions and function bodies that nsc handles (or will) by name (`function`, `array`,
/// `sqr` ...).
bool IsPovrayBlockWord(std::string_view word);

}  // namespace nsc::lang
