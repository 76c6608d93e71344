#include "lang/syntax/lexer.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "lang/syntax/ast.h"

namespace nsc::lang {
namespace {

bool IsIdentStart(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}
bool IsIdentChar(char c) {
    return IsIdentStart(c) || (c >= '0' && c <= '9');
}
bool IsDigit(char c) {
    return c >= '0' && c <= '9';
}

// One message per byte value, made once: a file of binary junk is millions of error tokens,
// and a message of its own for each cost a string each.
std::string_view UnexpectedByteMessage(unsigned char u) {
    static const auto* messages = [] {
        auto* m = new std::array<std::string, 256>();
        for (int b = 0; b < 256; ++b) {
            char buf[40];
            if (b >= 32 && b < 127)
                std::snprintf(buf, sizeof buf, "unexpected character '%c'", b);
            else
                std::snprintf(buf, sizeof buf, "unexpected byte 0x%02X", b);
            (*m)[static_cast<std::size_t>(b)] = buf;
        }
        return m;
    }();
    return (*messages)[u];
}

}  // namespace

class TokenStream::Lexer {
  public:
    Lexer(std::string_view text, int file, std::deque<std::string>& decoded)
        : s_(text), decoded_(decoded), file_(file) {}

    /// Appends the next token (after an error token for an unterminated comment, if any) to
    /// `out`; returns false once the End token has been appended.
    template <typename Out>
    bool LexOne(Out& out) {
        for (;;) {
            SkipSpaceAndComments(out);
            // POV-Ray passes over a '#' that no name follows (`look_at <0,2,0>#` before a
            // '}' in its image_size.pov): no token.
            if (pos_ < s_.size() && s_[pos_] == '#' && LoneHash()) {
                Advance();
                continue;
            }
            break;
        }
        {
            Token& t = out.emplace_back().token;
            t.loc = Loc();
            if (pos_ >= s_.size()) {
                t.kind = TokenKind::End;
                return false;
            }
            char c = s_[pos_];
            if (IsIdentStart(c)) {
                std::size_t b = pos_;
                while (pos_ < s_.size() && IsIdentChar(s_[pos_])) ++pos_;  // no newline inside
                t.kind = TokenKind::Identifier;
                t.text = s_.substr(b, pos_ - b);
            } else if (IsDigit(c) || (c == '.' && pos_ + 1 < s_.size() && IsDigit(s_[pos_ + 1]))) {
                LexNumber(t);
            } else if (c == '"') {
                LexString(t);
            } else if (c == '#') {
                Advance();
                while (pos_ < s_.size() && (s_[pos_] == ' ' || s_[pos_] == '\t')) Advance();
                std::size_t b = pos_;
                while (pos_ < s_.size() && IsIdentChar(s_[pos_])) Advance();
                if (b == pos_) {
                    t.kind = TokenKind::Error;
                    t.text = "expected a directive name after '#'";
                } else {
                    t.kind = TokenKind::Directive;
                    t.text = s_.substr(b, pos_ - b);
                }
            } else {
                LexPunct(t);
            }
        }
        return true;
    }

  private:
    /// At a '#': true when no directive name follows it on its line.
    bool LoneHash() const {
        std::size_t p = pos_ + 1;
        while (p < s_.size() && (s_[p] == ' ' || s_[p] == '\t')) ++p;
        return p >= s_.size() || s_[p] == '\n' || s_[p] == '\r' || s_[p] == '}';
    }

    // The column is derived from where the current line starts, so scanning a run of
    // characters that cannot contain a newline is a plain index increment.
    SourceLoc Loc() const {
        return SourceLoc{file_, line_, static_cast<int>(pos_ - lineStart_) + 1};
    }
    void Advance() {
        if (s_[pos_] == '\n') {
            ++line_;
            lineStart_ = pos_ + 1;
        }
        ++pos_;
    }

    template <typename Out>
    void SkipSpaceAndComments(Out& out) {
        while (pos_ < s_.size()) {
            char c = s_[pos_];
            if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v') {
                Advance();
            } else if (c == '/' && pos_ + 1 < s_.size() && s_[pos_ + 1] == '/') {
                while (pos_ < s_.size() && s_[pos_] != '\n') ++pos_;
            } else if (c == '/' && pos_ + 1 < s_.size() && s_[pos_ + 1] == '*') {
                // POV-Ray block comments nest.
                SourceLoc start = Loc();
                int depth = 0;
                while (pos_ < s_.size()) {
                    if (s_[pos_] == '/' && pos_ + 1 < s_.size() && s_[pos_ + 1] == '*') {
                        ++depth;
                        Advance();
                        Advance();
                    } else if (s_[pos_] == '*' && pos_ + 1 < s_.size() && s_[pos_ + 1] == '/') {
                        --depth;
                        Advance();
                        Advance();
                        if (depth == 0) break;
                    } else {
                        Advance();
                    }
                }
                if (depth != 0) {
                    Token& t = out.emplace_back().token;
                    t.kind = TokenKind::Error;
                    t.text = "unterminated block comment";
                    t.loc = start;
                }
            } else {
                return;
            }
        }
    }

    void LexNumber(Token& t) {
        std::size_t b = pos_;  // a number never contains a newline: plain increments
        while (pos_ < s_.size() && IsDigit(s_[pos_])) ++pos_;
        if (pos_ < s_.size() && s_[pos_] == '.') {
            ++pos_;
            while (pos_ < s_.size() && IsDigit(s_[pos_])) ++pos_;
        }
        if (pos_ < s_.size() && (s_[pos_] == 'e' || s_[pos_] == 'E')) {
            std::size_t save = pos_;
            ++pos_;
            if (pos_ < s_.size() && (s_[pos_] == '+' || s_[pos_] == '-')) ++pos_;
            if (pos_ < s_.size() && IsDigit(s_[pos_])) {
                while (pos_ < s_.size() && IsDigit(s_[pos_])) ++pos_;
            } else {
                pos_ = save;
            }
        }
        std::string_view text = s_.substr(b, pos_ - b);
        t.kind = TokenKind::Number;
        t.number = ParseNumber(text);
        if (!std::isfinite(t.number)) {
            t.kind = TokenKind::Error;
            t.text = "number is out of range";
        } else {
            t.text = text;
        }
    }

    // Decimal literals as strtod reads them, correctly rounded. Scenes are full of short
    // literals like `0.10604`: when the digits form an integer below 2^53 and the power of ten
    // is at most 10^22, both are exact doubles and one multiplication or division rounds
    // correctly (Clinger's fast path), so only long or extreme literals go to strtod.
    static double ParseNumber(std::string_view text) {
        static constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                            1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                            1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
        std::uint64_t mantissa = 0;
        int digits = 0, exponent = 0;
        std::size_t i = 0;
        bool fraction = false;
        for (; i < text.size(); ++i) {
            char c = text[i];
            if (c == '.') {
                fraction = true;
                continue;
            }
            if (!IsDigit(c)) break;
            if (mantissa == 0 && c == '0') {
                if (fraction) --exponent;
                continue;
            }
            if (++digits > 15) return std::strtod(std::string(text).c_str(), nullptr);
            mantissa = mantissa * 10 + static_cast<std::uint64_t>(c - '0');
            if (fraction) --exponent;
        }
        if (i < text.size()) {  // exponent part: e[+-]digits
            ++i;
            bool negative = false;
            if (text[i] == '+' || text[i] == '-') negative = text[i++] == '-';
            int e = 0;
            for (; i < text.size(); ++i) {
                e = e * 10 + (text[i] - '0');
                if (e > 10000) return std::strtod(std::string(text).c_str(), nullptr);
            }
            exponent += negative ? -e : e;
        }
        double m = static_cast<double>(mantissa);
        if (mantissa == 0) return 0.0;
        if (exponent >= 0 && exponent <= 22) return m * kPow10[exponent];
        if (exponent < 0 && exponent >= -22) return m / kPow10[-exponent];
        return std::strtod(std::string(text).c_str(), nullptr);
    }

    void LexString(Token& t) {
        Advance();  // opening quote
        // A string without escapes is its own characters in the source: only escaped ones are
        // decoded into storage of their own.
        const std::size_t first = pos_;
        while (pos_ < s_.size() && s_[pos_] != '"' && s_[pos_] != '\\' && s_[pos_] != '\n') ++pos_;
        if (pos_ < s_.size() && s_[pos_] == '"') {
            t.kind = TokenKind::String;
            t.text = s_.substr(first, pos_ - first);
            Advance();
            return;
        }
        std::string value(s_.substr(first, pos_ - first));
        while (true) {
            if (pos_ >= s_.size() || s_[pos_] == '\n') {
                t.kind = TokenKind::Error;
                t.text = "unterminated string";
                return;
            }
            char c = s_[pos_];
            if (c == '"') {
                Advance();
                break;
            }
            if (c == '\\' && pos_ + 1 < s_.size()) {
                Advance();
                char e = s_[pos_];
                Advance();
                switch (e) {
                    case 'n':
                        value += '\n';
                        break;
                    case 't':
                        value += '\t';
                        break;
                    case 'r':
                        value += '\r';
                        break;
                    case 'a':
                        value += '\a';
                        break;
                    case 'b':
                        value += '\b';
                        break;
                    case 'f':
                        value += '\f';
                        break;
                    case 'v':
                        value += '\v';
                        break;
                    case '0':
                        value += '\0';
                        break;
                    case '\\':
                        value += '\\';
                        break;
                    case '"':
                        value += '"';
                        break;
                    case '\'':
                        value += '\'';
                        break;
                    default:
                        value += '\\';
                        value += e;
                        break;
                }
                continue;
            }
            value += c;
            Advance();
        }
        t.kind = TokenKind::String;
        t.text = decoded_.emplace_back(std::move(value));
    }

    void LexPunct(Token& t) {
        char c = s_[pos_];
        char n = pos_ + 1 < s_.size() ? s_[pos_ + 1] : '\0';
        t.kind = TokenKind::Punct;
        if ((c == '<' || c == '>' || c == '!') && n == '=') {
            t.text = s_.substr(pos_, 2);
            t.punct = PunctCode(t.text);
            Advance();
            Advance();
            return;
        }
        static const std::string_view kSingles = "{}()[]<>,;.+-*/?:=!&|";
        if (kSingles.find(c) != std::string_view::npos) {
            t.text = s_.substr(pos_, 1);
            t.punct = static_cast<unsigned char>(c);
            Advance();
            return;
        }
        t.kind = TokenKind::Error;
        t.text = UnexpectedByteMessage(static_cast<unsigned char>(c));
        Advance();
    }

    std::string_view s_;
    std::deque<std::string>& decoded_;  ///< the stream's (a deque: no moves)
    int file_;
    std::size_t pos_ = 0;
    int line_ = 1;
    std::size_t lineStart_ = 0;
};

TokenStream::TokenStream(std::string_view text, int file, Interner& names)
    : lexer_(std::make_unique<Lexer>(text, file, decoded_)), names_(names) {}

TokenStream::TokenStream(const std::vector<Token>& tokens, Interner& names)
    : ended_(true), names_(names) {
    for (const Token& t : tokens) {
        Lexed& l = window_.emplace_back();
        l.token = t;
        if (t.kind == TokenKind::Identifier) l.sym = names_.Intern(t.text);
    }
    if (window_.empty() || window_.back().token.kind != TokenKind::End) {
        window_.emplace_back();  // the End token (kind defaults to End)
    }
}

TokenStream::~TokenStream() = default;

void TokenStream::LexThrough(std::size_t index) {
    // In runs: the call per token is what the parser pays for not holding the whole file.
    constexpr std::size_t kRun = 256;
    while (!ended_ && index + kRun >= base_ + window_.size()) {
        const std::size_t before = window_.size();
        for (std::size_t n = 0; n < kRun && !ended_; ++n) ended_ = !lexer_->LexOne(window_);
        for (std::size_t i = before; i < window_.size(); ++i)
            if (window_[i].token.kind == TokenKind::Identifier)
                window_[i].sym = names_.Intern(window_[i].token.text);
        if (index < base_ + window_.size()) break;
    }
}

void TokenStream::Release(std::size_t index) {
    // Keep the End token: At() past the end gives it.
    while (!window_.empty() && base_ < index && window_.size() > 1) {
        window_.pop_front();
        ++base_;
    }
}

Tokens Tokenize(std::string_view text, int fileIndex) {
    Tokens result;
    Interner names;
    TokenStream stream(text, fileIndex, names);
    for (std::size_t i = 0;; ++i) {
        const Token& t = stream.At(i);
        result.list.push_back(t);
        if (t.kind == TokenKind::End) break;
    }
    // The tokens view the stream's decoded strings: keep them with the tokens.
    stream.MoveDecodedTo(result.decoded);
    return result;
}

}  // namespace nsc::lang
