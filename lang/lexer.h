// The lexer: source text to tokens. It never prints; malformed input becomes an Error token
// whose text is the message, so the parser reports it through the one diagnostics path.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "lang/diagnostics.h"

namespace nsc::lang {

enum class TokenKind {
    Identifier,  ///< names and keywords alike; the parser tells them apart
    Number,
    String,      ///< text holds the decoded value
    Directive,   ///< `#name`; text holds the name without '#'
    Punct,       ///< one of { } ( ) [ ] < > , ; . + - * / ? : = ! & | and <= >= !=
    Error,       ///< text holds the message
    End,
};

struct Token {
    TokenKind kind = TokenKind::End;
    /// Punct: the operator as a small code (PunctCode), so the parser compares integers.
    std::uint16_t punct = 0;
    std::string text;
    double number = 0;
    SourceLoc loc{};
};

/// The code of a punctuator: its character, plus 0x100 for the two-character forms `<=`,
/// `>=`, `!=` (so `PunctCode("<=")` is `'<' | 0x100`). Zero for anything else.
constexpr std::uint16_t PunctCode(std::string_view p) {
    if (p.size() == 1) return static_cast<unsigned char>(p[0]);
    if (p.size() == 2 && p[1] == '=') return static_cast<std::uint16_t>(static_cast<unsigned char>(p[0]) | 0x100);
    return 0;
}

/// Splits one file into tokens; the last token is always End.
std::vector<Token> Tokenize(std::string_view text, int fileIndex);

}  // namespace nsc::lang
