#include "lang/lexer.h"

#include <cmath>
#include <cstdlib>

namespace nsc::lang {
namespace {

bool IsIdentStart(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}
bool IsIdentChar(char c) { return IsIdentStart(c) || (c >= '0' && c <= '9'); }
bool IsDigit(char c) { return c >= '0' && c <= '9'; }

class Lexer {
  public:
    Lexer(std::string_view text, int file) : s_(text), file_(file) {}

    std::vector<Token> Run() {
        std::vector<Token> out;
        out.reserve(s_.size() / 8 + 16);
        while (true) {
            SkipSpaceAndComments(out);
            Token t;
            t.loc = Loc();
            if (pos_ >= s_.size()) {
                t.kind = TokenKind::End;
                out.push_back(std::move(t));
                return out;
            }
            char c = s_[pos_];
            if (IsIdentStart(c)) {
                std::size_t b = pos_;
                while (pos_ < s_.size() && IsIdentChar(s_[pos_])) Advance();
                t.kind = TokenKind::Identifier;
                t.text = std::string(s_.substr(b, pos_ - b));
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
                    t.text = std::string(s_.substr(b, pos_ - b));
                }
            } else {
                LexPunct(t);
            }
            out.push_back(std::move(t));
        }
    }

  private:
    SourceLoc Loc() const { return SourceLoc{file_, line_, col_}; }
    void Advance() {
        if (s_[pos_] == '\n') {
            ++line_;
            col_ = 1;
        } else {
            ++col_;
        }
        ++pos_;
    }

    void SkipSpaceAndComments(std::vector<Token>& out) {
        while (pos_ < s_.size()) {
            char c = s_[pos_];
            if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v') {
                Advance();
            } else if (c == '/' && pos_ + 1 < s_.size() && s_[pos_ + 1] == '/') {
                while (pos_ < s_.size() && s_[pos_] != '\n') Advance();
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
                    Token t;
                    t.kind = TokenKind::Error;
                    t.text = "unterminated block comment";
                    t.loc = start;
                    out.push_back(std::move(t));
                }
            } else {
                return;
            }
        }
    }

    void LexNumber(Token& t) {
        std::size_t b = pos_;
        while (pos_ < s_.size() && IsDigit(s_[pos_])) Advance();
        if (pos_ < s_.size() && s_[pos_] == '.') {
            Advance();
            while (pos_ < s_.size() && IsDigit(s_[pos_])) Advance();
        }
        if (pos_ < s_.size() && (s_[pos_] == 'e' || s_[pos_] == 'E')) {
            std::size_t save = pos_;
            int saveLine = line_, saveCol = col_;
            Advance();
            if (pos_ < s_.size() && (s_[pos_] == '+' || s_[pos_] == '-')) Advance();
            if (pos_ < s_.size() && IsDigit(s_[pos_])) {
                while (pos_ < s_.size() && IsDigit(s_[pos_])) Advance();
            } else {
                pos_ = save;
                line_ = saveLine;
                col_ = saveCol;
            }
        }
        std::string text(s_.substr(b, pos_ - b));
        t.kind = TokenKind::Number;
        t.number = std::strtod(text.c_str(), nullptr);
        if (!std::isfinite(t.number)) {
            t.kind = TokenKind::Error;
            t.text = "number '" + text.substr(0, 40) + "' is out of range";
        }
        t.text = std::move(text);
        if (t.kind == TokenKind::Error) t.text = "number is out of range";
    }

    void LexString(Token& t) {
        Advance();  // opening quote
        std::string value;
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
                    case 'n': value += '\n'; break;
                    case 't': value += '\t'; break;
                    case 'r': value += '\r'; break;
                    case 'a': value += '\a'; break;
                    case 'b': value += '\b'; break;
                    case 'f': value += '\f'; break;
                    case 'v': value += '\v'; break;
                    case '0': value += '\0'; break;
                    case '\\': value += '\\'; break;
                    case '"': value += '"'; break;
                    case '\'': value += '\''; break;
                    default: value += '\\'; value += e; break;
                }
                continue;
            }
            value += c;
            Advance();
        }
        t.kind = TokenKind::String;
        t.text = std::move(value);
    }

    void LexPunct(Token& t) {
        char c = s_[pos_];
        char n = pos_ + 1 < s_.size() ? s_[pos_ + 1] : '\0';
        t.kind = TokenKind::Punct;
        if ((c == '<' || c == '>' || c == '!') && n == '=') {
            t.text = std::string{c, n};
            Advance();
            Advance();
            return;
        }
        static const std::string_view kSingles = "{}()[]<>,;.+-*/?:=!&|";
        if (kSingles.find(c) != std::string_view::npos) {
            t.text = std::string(1, c);
            Advance();
            return;
        }
        t.kind = TokenKind::Error;
        unsigned char u = static_cast<unsigned char>(c);
        if (u >= 32 && u < 127) {
            t.text = std::string("unexpected character '") + c + "'";
        } else {
            char buf[16];
            std::snprintf(buf, sizeof buf, "0x%02X", u);
            t.text = std::string("unexpected byte ") + buf;
        }
        Advance();
    }

    std::string_view s_;
    int file_;
    std::size_t pos_ = 0;
    int line_ = 1, col_ = 1;
};

}  // namespace

std::vector<Token> Tokenize(std::string_view text, int fileIndex) {
    return Lexer(text, fileIndex).Run();
}

}  // namespace nsc::lang
