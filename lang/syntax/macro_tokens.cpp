#include "lang/syntax/macro_tokens.h"

#include <string>

#include "lang/syntax/parser.h"

namespace nsc::lang {

namespace {

// The index just past the parenthesised expression that starts at `open`, or npos.
std::size_t SkipParens(const std::vector<Token>& t, std::size_t open, std::size_t limit) {
    if (open >= limit || t[open].kind != TokenKind::Punct || t[open].punct != '(')
        return std::string::npos;
    int depth = 0;
    for (std::size_t i = open; i < limit; ++i) {
        if (t[i].kind != TokenKind::Punct) continue;
        if (t[i].punct == '(') ++depth;
        if (t[i].punct == ')' && --depth == 0) return i + 1;
    }
    return std::string::npos;
}

int BraceBalance(const std::vector<Token>& t, std::size_t begin, std::size_t end) {
    int braces = 0;
    for (std::size_t i = begin; i < end; ++i)
        if (t[i].kind == TokenKind::Punct)
            braces += t[i].punct == '{' ? 1 : t[i].punct == '}' ? -1 : 0;
    return braces;
}

}  // namespace

bool IsDirective(const Token& t, std::string_view name) {
    return t.kind == TokenKind::Directive && t.text == name;
}

bool OpensGroup(const Token& t) {
    return IsDirective(t, "if") || IsDirective(t, "ifdef") || IsDirective(t, "ifndef");
}

bool ReadGroup(const std::vector<Token>& t, std::size_t at, std::size_t limit,
               ConditionalGroup* g) {
    g->condBegin = at + 1;
    g->condEnd = SkipParens(t, at + 1, limit);
    if (g->condEnd == std::string::npos) return false;
    g->branches.push_back({at, g->condEnd, 0});
    int depth = 0;
    for (std::size_t i = g->condEnd; i < limit; ++i) {
        if (t[i].kind != TokenKind::Directive) continue;
        if (DirectiveOpensBody(t[i].text)) {
            ++depth;
        } else if (t[i].text == "end") {
            if (depth-- > 0) continue;
            g->branches.back().bodyEnd = i;
            g->end = i;
            break;
        } else if (depth == 0 && (t[i].text == "else" || t[i].text == "elseif")) {
            g->branches.back().bodyEnd = i;
            std::size_t body = i + 1;
            if (t[i].text == "elseif") {
                body = SkipParens(t, i + 1, limit);
                if (body == std::string::npos) return false;
            }
            g->branches.push_back({i, body, 0});
        }
    }
    if (g->end == 0) return false;
    for (const ConditionalGroup::Branch& b : g->branches)
        if (BraceBalance(t, b.bodyBegin, b.bodyEnd) != 0) g->balanced = false;
    return true;
}

bool HasUnbalancedGroup(const std::vector<Token>& t) {
    for (std::size_t i = 0; i < t.size(); ++i) {
        ConditionalGroup g;
        if (OpensGroup(t[i]) && ReadGroup(t, i, t.size(), &g) && !g.balanced) return true;
    }
    return false;
}

}  // namespace nsc::lang
