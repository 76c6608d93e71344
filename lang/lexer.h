// The lexer: source text to tokens. It never prints; malformed input becomes an Error token
// whose text is the message, so the parser reports it through the one diagnostics path.
#pragma once

#include <cstdint>
#include <deque>
#include <string>
#include <string_view>
#include <vector>

#include "lang/diagnostics.h"

namespace nsc::lang {

enum class TokenKind : std::uint8_t {
    Identifier,  ///< names and keywords alike; the parser tells them apart
    Number,
    String,      ///< text holds the decoded value
    Directive,   ///< `#name`; text holds the name without '#'
    Punct,       ///< one of { } ( ) [ ] < > , ; . + - * / ? : = ! & | and <= >= !=
    Error,       ///< text holds the message
    End,
};

// A token is 40 bytes: a 1 MB scene has some 280,000 of them, and their memory (every page
// new to the process) was a large part of the parse time when each held a std::string.
struct Token {
    /// The token's characters in the source text, or (String, Error) its decoded value or
    /// message, held by the Tokens that hold the token.
    std::string_view text;
    double number = 0;
    SourceLoc loc{};
    TokenKind kind = TokenKind::End;
    /// Punct: the operator as a small code (PunctCode), so the parser compares integers.
    std::uint16_t punct = 0;
};

/// One file's tokens. They view the source text, which must stay unchanged while they are
/// used (the evaluator parses a file and drops its tokens before it loads another file).
struct Tokens {
    std::vector<Token> list;            ///< the last token is always End
    std::deque<std::string> decoded;    ///< strings with escapes decoded, built messages
};

/// The code of a punctuator: its character, plus 0x100 for the two-character forms `<=`,
/// `>=`, `!=` (so `PunctCode("<=")` is `'<' | 0x100`). Zero for anything else.
constexpr std::uint16_t PunctCode(std::string_view p) {
    if (p.size() == 1) return static_cast<unsigned char>(p[0]);
    if (p.size() == 2 && p[1] == '=') return static_cast<std::uint16_t>(static_cast<unsigned char>(p[0]) | 0x100);
    return 0;
}

/// The operator a PunctCode stands for, for messages.
inline std::string PunctText(std::uint16_t code) {
    std::string s(1, static_cast<char>(code & 0xff));
    if (code & 0x100) s += '=';
    return s;
}

/// Splits one file into tokens.
Tokens Tokenize(std::string_view text, int fileIndex);

}  // namespace nsc::lang
