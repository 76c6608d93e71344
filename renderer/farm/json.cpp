#include "renderer/farm/json.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace nsc::farm {

Json Json::Bool(bool b) {
    Json j;
    j.kind_ = Kind::Bool;
    j.bool_ = b;
    return j;
}
Json Json::Number(double n) {
    Json j;
    j.kind_ = Kind::Number;
    j.number_ = n;
    return j;
}
Json Json::String(std::string s) {
    Json j;
    j.kind_ = Kind::String;
    j.string_ = std::move(s);
    return j;
}
Json Json::Array(std::vector<Json> items) {
    Json j;
    j.kind_ = Kind::Array;
    j.items_ = std::move(items);
    return j;
}
Json Json::Object() {
    Json j;
    j.kind_ = Kind::Object;
    return j;
}

const Json* Json::Find(const std::string& key) const {
    for (const auto& [k, v] : members_)
        if (k == key) return &v;
    return nullptr;
}

Json& Json::Set(const std::string& key, Json value) {
    for (auto& [k, v] : members_)
        if (k == key) {
            v = std::move(value);
            return *this;
        }
    members_.emplace_back(key, std::move(value));
    return *this;
}

namespace {

void Quote(const std::string& s, std::string& out) {
    out += '"';
    for (unsigned char c : s) {
        if (c == '"' || c == '\\') {
            out += '\\';
            out += static_cast<char>(c);
        } else if (c < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", c);
            out += buf;
        } else {
            out += static_cast<char>(c);
        }
    }
    out += '"';
}

void DumpTo(const Json& j, std::string& out) {
    switch (j.kind()) {
        case Json::Kind::Null:
            out += "null";
            break;
        case Json::Kind::Bool:
            out += j.AsBool() ? "true" : "false";
            break;
        case Json::Kind::Number: {
            const double n = j.AsNumber();
            char buf[32];
            // Whole numbers as integers; others with enough digits to read back the same double.
            if (std::isfinite(n) && n == std::floor(n) && std::abs(n) < 1e15)
                std::snprintf(buf, sizeof buf, "%.0f", n);
            else
                std::snprintf(buf, sizeof buf, "%.17g", std::isfinite(n) ? n : 0.0);
            out += buf;
            break;
        }
        case Json::Kind::String:
            Quote(j.AsString(), out);
            break;
        case Json::Kind::Array: {
            out += '[';
            for (size_t i = 0; i < j.Items().size(); ++i) {
                if (i) out += ',';
                DumpTo(j.Items()[i], out);
            }
            out += ']';
            break;
        }
        case Json::Kind::Object: {
            out += '{';
            for (size_t i = 0; i < j.Members().size(); ++i) {
                if (i) out += ',';
                Quote(j.Members()[i].first, out);
                out += ':';
                DumpTo(j.Members()[i].second, out);
            }
            out += '}';
            break;
        }
    }
}

class Parser {
  public:
    explicit Parser(const std::string& text) : s_(text) {}

    std::optional<Json> Document(std::string* error) {
        std::optional<Json> v = Value(0);
        Blank();
        if (v && at_ != s_.size()) Fail("text after the value");
        if (!error_.empty()) {
            *error = error_;
            return std::nullopt;
        }
        return v;
    }

  private:
    static constexpr int kMaxDepth = 64;

    void Fail(const std::string& what) {
        if (!error_.empty()) return;
        int line = 1;
        for (size_t i = 0; i < at_ && i < s_.size(); ++i) line += s_[i] == '\n';
        error_ = "line " + std::to_string(line) + ": " + what;
    }
    void Blank() {
        while (at_ < s_.size() &&
               (s_[at_] == ' ' || s_[at_] == '\t' || s_[at_] == '\n' || s_[at_] == '\r'))
            ++at_;
    }
    bool Word(const char* w) {
        const std::string word(w);
        if (s_.compare(at_, word.size(), word) != 0) return false;
        at_ += word.size();
        return true;
    }

    std::optional<Json> Value(int depth) {
        Blank();
        if (depth > kMaxDepth) return Fail("nested too deeply"), std::nullopt;
        if (at_ >= s_.size()) return Fail("a value expected"), std::nullopt;
        const char c = s_[at_];
        if (c == '{') return ObjectValue(depth);
        if (c == '[') return ArrayValue(depth);
        if (c == '"') {
            std::optional<std::string> str = StringValue();
            if (!str) return std::nullopt;
            return Json::String(*str);
        }
        if (Word("true")) return Json::Bool(true);
        if (Word("false")) return Json::Bool(false);
        if (Word("null")) return Json();
        if (c == '-' || (c >= '0' && c <= '9')) {
            const char* begin = s_.c_str() + at_;
            char* end = nullptr;
            const double n = std::strtod(begin, &end);
            if (end == begin || !std::isfinite(n)) return Fail("a bad number"), std::nullopt;
            at_ += static_cast<size_t>(end - begin);
            return Json::Number(n);
        }
        return Fail(std::string("unexpected '") + c + "'"), std::nullopt;
    }

    std::optional<std::string> StringValue() {
        ++at_;  // the opening quote
        std::string out;
        while (at_ < s_.size() && s_[at_] != '"') {
            char c = s_[at_++];
            if (static_cast<unsigned char>(c) < 0x20)
                return Fail("a control character in a string"), std::nullopt;
            if (c != '\\') {
                out += c;
                continue;
            }
            if (at_ >= s_.size()) break;
            c = s_[at_++];
            switch (c) {
                case '"':
                    out += '"';
                    break;
                case '\\':
                    out += '\\';
                    break;
                case '/':
                    out += '/';
                    break;
                case 'b':
                    out += '\b';
                    break;
                case 'f':
                    out += '\f';
                    break;
                case 'n':
                    out += '\n';
                    break;
                case 'r':
                    out += '\r';
                    break;
                case 't':
                    out += '\t';
                    break;
                case 'u': {
                    if (at_ + 4 > s_.size()) return Fail("a short \\u escape"), std::nullopt;
                    const unsigned long code = std::strtoul(s_.substr(at_, 4).c_str(), nullptr, 16);
                    at_ += 4;
                    // UTF-8 of the code point (the sidecars escape control characters alone).
                    if (code < 0x80) {
                        out += static_cast<char>(code);
                    } else if (code < 0x800) {
                        out += static_cast<char>(0xC0 | (code >> 6));
                        out += static_cast<char>(0x80 | (code & 0x3F));
                    } else {
                        out += static_cast<char>(0xE0 | (code >> 12));
                        out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
                        out += static_cast<char>(0x80 | (code & 0x3F));
                    }
                    break;
                }
                default:
                    return Fail("a bad escape in a string"), std::nullopt;
            }
        }
        if (at_ >= s_.size()) return Fail("an unterminated string"), std::nullopt;
        ++at_;  // the closing quote
        return out;
    }

    std::optional<Json> ArrayValue(int depth) {
        ++at_;
        Json a = Json::Array();
        Blank();
        if (at_ < s_.size() && s_[at_] == ']') return ++at_, a;
        for (;;) {
            std::optional<Json> v = Value(depth + 1);
            if (!v) return std::nullopt;
            a.Push(std::move(*v));
            Blank();
            if (at_ < s_.size() && s_[at_] == ',') {
                ++at_;
                continue;
            }
            if (at_ < s_.size() && s_[at_] == ']') return ++at_, a;
            return Fail("',' or ']' expected"), std::nullopt;
        }
    }

    std::optional<Json> ObjectValue(int depth) {
        ++at_;
        Json o = Json::Object();
        Blank();
        if (at_ < s_.size() && s_[at_] == '}') return ++at_, o;
        for (;;) {
            Blank();
            if (at_ >= s_.size() || s_[at_] != '"')
                return Fail("a member name expected"), std::nullopt;
            std::optional<std::string> key = StringValue();
            if (!key) return std::nullopt;
            Blank();
            if (at_ >= s_.size() || s_[at_] != ':') return Fail("':' expected"), std::nullopt;
            ++at_;
            std::optional<Json> v = Value(depth + 1);
            if (!v) return std::nullopt;
            o.Set(*key, std::move(*v));
            Blank();
            if (at_ < s_.size() && s_[at_] == ',') {
                ++at_;
                continue;
            }
            if (at_ < s_.size() && s_[at_] == '}') return ++at_, o;
            return Fail("',' or '}' expected"), std::nullopt;
        }
    }

    const std::string& s_;
    size_t at_ = 0;
    std::string error_;
};

}  // namespace

std::string Json::Dump() const {
    std::string out;
    DumpTo(*this, out);
    return out;
}

std::optional<Json> ParseJson(const std::string& text, std::string* error) {
    return Parser(text).Document(error);
}

}  // namespace nsc::farm
