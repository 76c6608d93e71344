// The lexer: source text to tokens. It never prints; malformed input becomes an Error token
// whose text is the message, so the parser reports it through the one diagnostics path.
#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "lang/diagnostics.h"

namespace nsc::lang {

enum class TokenKind : std::uint8_t {
    Identifier,  ///< names and keywords alike; the parser tells them apart
    Number,
    String,     ///< text holds the decoded value
    Directive,  ///< `#name`; text holds the name without '#'
    Punct,      ///< one of { } ( ) [ ] < > , ; . + - * / ? : = ! & | and <= >= !=
    Error,      ///< text holds the message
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
    std::vector<Token> list;          ///< the last token is always End
    std::deque<std::string> decoded;  ///< strings with escapes decoded, built messages
};

/// The code of a punctuator: its character, plus 0x100 for the two-character forms `<=`,
/// `>=`, `!=` (so `PunctCode("<=")` is `'<' | 0x100`). Zero for anything else.
constexpr std::uint16_t PunctCode(std::string_view p) {
    if (p.size() == 1) return static_cast<unsigned char>(p[0]);
    if (p.size() == 2 && p[1] == '=')
        return static_cast<std::uint16_t>(static_cast<unsigned char>(p[0]) | 0x100);
    return 0;
}

/// The operator a PunctCode stands for, for messages.
inline std::string PunctText(std::uint16_t code) {
    std::string s(1, static_cast<char>(code & 0xff));
    if (code & 0x100) s += '=';
    return s;
}

class Interner;

using Sym = std::uint32_t;

/// \brief One file's tokens as the parser reads them: lexed on demand and dropped once the
/// parser no longer needs them, so a file's tokens never all exist at once (a 50 MB scene would
/// hold some 2 GB of them). Tokens view the source text, which must outlive the stream.
///
/// Indices are the tokens' positions in the file. At(i) lexes up to i (past the end it gives
/// the End token). Release(i) says tokens before i will not be asked for again; references to
/// tokens at or after the oldest unreleased one stay valid while tokens are lexed or released.
class TokenStream {
  public:
    /// Lexes `text`; identifiers are interned into `names` as they are lexed.
    TokenStream(std::string_view text, int file, Interner& names);
    /// Serves tokens lexed before (they must end with an End token).
    TokenStream(const std::vector<Token>& tokens, Interner& names);
    ~TokenStream();
    TokenStream(const TokenStream&) = delete;
    TokenStream& operator=(const TokenStream&) = delete;

    const Token& At(std::size_t index) {
        if (index >= base_ + window_.size()) LexThrough(index);
        return window_[index - base_ < window_.size() ? index - base_ : window_.size() - 1].token;
    }
    /// The interned name of identifier token `index` (0 for other tokens).
    Sym SymAt(std::size_t index) {
        At(index);
        std::size_t i = index - base_;
        return i < window_.size() ? window_[i].sym : 0;
    }
    void Release(std::size_t index);
    /// Tokens currently held (for tests of the streaming).
    std::size_t Held() const { return window_.size(); }
    /// Hands over the storage the tokens' decoded strings live in.
    void MoveDecodedTo(std::deque<std::string>& out) { out.swap(decoded_); }

  private:
    struct Lexed {
        Token token;
        Sym sym = 0;
    };
    void LexThrough(std::size_t index);
    class Lexer;
    std::unique_ptr<Lexer> lexer_;  ///< null for a stream of tokens lexed before
    bool ended_ = false;            ///< the End token is in the window (it is never released)
    Interner& names_;
    std::deque<Lexed> window_;
    std::size_t base_ = 0;             ///< index of window_.front()
    std::deque<std::string> decoded_;  ///< decoded strings and messages the tokens view
};

/// Splits one file into tokens.
Tokens Tokenize(std::string_view text, int fileIndex);

}  // namespace nsc::lang
