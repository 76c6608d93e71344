#include "tests/cad/inc_reader.h"

#include <cctype>
#include <cstdlib>
#include <stdexcept>

namespace nsc::cad::test {
namespace {

class Reader {
  public:
    explicit Reader(const std::string& text) : s_(text) {}

    std::vector<Patch> All() {
        std::vector<Patch> out;
        for (size_t at = s_.find("nurbs_patch"); at != std::string::npos;
             at = s_.find("nurbs_patch", pos_)) {
            const size_t bol = s_.rfind('\n', at);
            if (s_.substr(bol + 1, at - bol - 1).find("//") != std::string::npos) {
                pos_ = at + 11;  // inside a comment
                continue;
            }
            // The writer's comment line before the patch: "// face N: KIND[, reversed ...]".
            const size_t line = s_.rfind("// face", at);
            const size_t eol = line == std::string::npos ? 0 : s_.find('\n', line);
            Patch p;
            if (line != std::string::npos) {
                const std::string comment = s_.substr(line, eol - line);
                p.reversed = comment.find("reversed") != std::string::npos;
                const size_t colon = comment.find(": ");
                p.kind = comment.substr(colon + 2, comment.find(',', colon) - colon - 2);
            }
            pos_ = at + 11;
            ReadPatch(p);
            out.push_back(std::move(p));
        }
        return out;
    }

  private:
    [[noreturn]] void Fail(const std::string& what) {
        throw std::runtime_error("inc offset " + std::to_string(pos_) + ": " + what);
    }
    void Skip() {
        while (pos_ < s_.size()) {
            if (std::isspace(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == ',') {
                ++pos_;
            } else if (s_.compare(pos_, 2, "//") == 0) {
                pos_ = s_.find('\n', pos_);
                if (pos_ == std::string::npos) pos_ = s_.size();
            } else {
                break;
            }
        }
    }
    bool Peek(const std::string& word) {
        Skip();
        return s_.compare(pos_, word.size(), word) == 0;
    }
    void Expect(const std::string& word) {
        if (!Peek(word)) Fail("expected '" + word + "'");
        pos_ += word.size();
    }
    std::string Word() {
        Skip();
        size_t end = pos_;
        while (end < s_.size() &&
               (std::isalnum(static_cast<unsigned char>(s_[end])) || s_[end] == '_'))
            ++end;
        std::string w = s_.substr(pos_, end - pos_);
        pos_ = end;
        return w;
    }
    double Number() {
        Skip();
        char* end = nullptr;
        const double v = std::strtod(s_.c_str() + pos_, &end);
        if (end == s_.c_str() + pos_) Fail("expected a number");
        pos_ = static_cast<size_t>(end - s_.c_str());
        return v;
    }
    std::vector<double> Vector() {
        Expect("<");
        std::vector<double> v;
        while (!Peek(">")) v.push_back(Number());
        Expect(">");
        return v;
    }
    std::vector<double> Numbers() {
        Expect("{");
        std::vector<double> v;
        while (!Peek("}")) v.push_back(Number());
        Expect("}");
        return v;
    }
    std::vector<std::vector<double>> Vectors() {
        Expect("{");
        std::vector<std::vector<double>> v;
        while (!Peek("}")) v.push_back(Vector());
        Expect("}");
        return v;
    }
    // Skips a balanced { ... } block (a texture).
    void SkipBlock() {
        Expect("{");
        int depth = 1;
        while (depth > 0 && pos_ < s_.size()) {
            if (s_[pos_] == '{') ++depth;
            if (s_[pos_] == '}') --depth;
            ++pos_;
        }
    }
    TrimCurve ReadCurve() {
        Expect("nurbs_curve");
        Expect("{");
        TrimCurve c;
        while (!Peek("}")) {
            const std::string w = Word();
            if (w == "order") {
                c.order = static_cast<int>(Number());
            } else if (w == "knots") {
                c.knots = Numbers();
            } else if (w == "points") {
                for (const auto& q : Vectors()) {
                    if (q.size() != 3) Fail("a trim point is not <u, v, w>");
                    c.points.push_back({q[0], q[1], q[2]});
                }
            } else {
                Fail("unknown curve field '" + w + "'");
            }
        }
        Expect("}");
        return c;
    }
    void ReadPatch(Patch& p) {
        Expect("{");
        while (!Peek("}")) {
            const std::string w = Word();
            if (w == "order") {
                const auto v = Vector();
                p.orderU = static_cast<int>(v.at(0)), p.orderV = static_cast<int>(v.at(1));
            } else if (w == "size") {
                const auto v = Vector();
                p.countU = static_cast<int>(v.at(0)), p.countV = static_cast<int>(v.at(1));
            } else if (w == "u_knots") {
                p.knotsU = Numbers();
            } else if (w == "v_knots") {
                p.knotsV = Numbers();
            } else if (w == "points") {
                for (const auto& q : Vectors()) {
                    if (q.size() != 4) Fail("a point is not <x, y, z, w>");
                    p.points.push_back({q[0], q[1], q[2], q[3]});
                }
            } else if (w == "trimmed_by") {
                Expect("{");
                while (Peek("loop")) {
                    Expect("loop");
                    Expect("{");
                    TrimLoop loop;
                    while (Peek("nurbs_curve")) loop.curves.push_back(ReadCurve());
                    Expect("}");
                    p.loops.push_back(std::move(loop));
                }
                Expect("}");
            } else if (w == "texture") {
                SkipBlock();
            } else {
                Fail("unknown patch field '" + w + "'");
            }
        }
        Expect("}");
    }

    const std::string& s_;
    size_t pos_ = 0;
};

}  // namespace

std::vector<Patch> ReadIncPatches(const std::string& text) {
    return Reader(text).All();
}

}  // namespace nsc::cad::test
