// The lexer: source text to tokens. It never prints; malformed input becomes an Error token
// whose text is the message, so the parser reports it through the one diagnostics path.
#pragma once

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
    std::string text;
    double number = 0;
    SourceLoc loc{};
};

/// Splits one file into tokens; the last token is always End.
std::vector<Token> Tokenize(std::string_view text, int fileIndex);

}  // namespace nsc::lang
