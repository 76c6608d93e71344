// A #macro body kept as tokens (lang/syntax/macro_tokens.h): each call chooses the branches of
// its unbalanced #if groups, as POV-Ray's token replay does, and runs what they splice into.
//
// Only #if / #ifdef / #ifndef groups whose branches open or close blocks are chosen here, by
// their conditions as they stand when the call starts; every balanced directive stays for
// the parser and runs as usual. The parsed result is kept per macro and choice, so a macro
// called in a loop is parsed once per combination of its conditions.
#include <string>

#include "lang/eval/evaluator.h"
#include "lang/syntax/macro_tokens.h"
#include "lang/syntax/parser.h"

namespace nsc::lang {

bool Evaluator::SpliceCondition(const MacroTokens& body, std::size_t begin, std::size_t end,
                                bool definedTest) {
    const std::vector<Token>& t = body.tokens;
    if (definedTest) {
        // #ifdef (NAME) / #ifndef (NAME)
        if (end - begin != 3 || t[begin + 1].kind != TokenKind::Identifier)
            Fail(t[begin].loc, "#ifdef expects an identifier in parentheses");
        return Lookup(names_.Intern(t[begin + 1].text)) != nullptr;
    }
    std::vector<Token> cond(t.begin() + static_cast<std::ptrdiff_t>(begin),
                            t.begin() + static_cast<std::ptrdiff_t>(end));
    Token last;
    last.kind = TokenKind::End;
    last.loc = t[end - 1].loc;
    cond.push_back(last);
    ExprPtr e = ParseExpression(cond, names_, diags_);
    if (!e) throw EvalAbort{};
    const bool value = IsTrue(EvalFloat(*e));
    keepAlive_.push_back(std::move(e));
    return value;
}

void Evaluator::SpliceTokens(const MacroTokens& body, std::size_t begin, std::size_t end,
                             std::vector<Token>* out, std::string* choices) {
    const std::vector<Token>& t = body.tokens;
    for (std::size_t i = begin; i < end;) {
        ConditionalGroup g;
        if (!OpensGroup(t[i]) || !ReadGroup(t, i, end, &g)) {
            out->push_back(t[i++]);
            continue;
        }
        if (g.balanced) {
            // Kept for the parser; only its branches are searched for unbalanced groups.
            for (std::size_t k = 0; k < g.branches.size(); ++k) {
                const ConditionalGroup::Branch& b = g.branches[k];
                for (std::size_t j = b.headBegin; j < b.bodyBegin; ++j) out->push_back(t[j]);
                SpliceTokens(body, b.bodyBegin, b.bodyEnd, out, choices);
            }
            out->push_back(t[g.end]);
            i = g.end + 1;
            continue;
        }
        const bool defined = !IsDirective(t[i], "if");
        std::size_t chosen = g.branches.size();  // none
        for (std::size_t k = 0; k < g.branches.size(); ++k) {
            const ConditionalGroup::Branch& b = g.branches[k];
            const bool isElse = IsDirective(t[b.headBegin], "else");
            bool take = isElse;
            if (!isElse) {
                const std::size_t cb = k == 0 ? g.condBegin : b.headBegin + 1;
                take = SpliceCondition(body, cb, b.bodyBegin, k == 0 && defined);
                if (k == 0 && IsDirective(t[i], "ifndef")) take = !take;
            }
            if (take) {
                chosen = k;
                break;
            }
        }
        *choices += static_cast<char>('a' + std::min<std::size_t>(chosen, 25));
        if (chosen < g.branches.size())
            SpliceTokens(body, g.branches[chosen].bodyBegin, g.branches[chosen].bodyEnd, out,
                         choices);
        i = g.end + 1;
    }
}

void Evaluator::ExpandSplicedMacro(const Item& macro, std::vector<Elem>* out) {
    const MacroTokens& body = *macro.extra->tokens;
    std::vector<Token> tokens;
    std::string choices;
    SpliceTokens(body, 0, body.tokens.size(), &tokens, &choices);
    std::unique_ptr<Program>& program = splicedMacros_[{&macro, choices}];
    if (!program) {
        Token last;
        last.kind = TokenKind::End;
        last.loc = body.tokens.empty() ? macro.loc : body.tokens.back().loc;
        tokens.push_back(last);
        const int before = diags_.ErrorCount();
        TokenStream stream(tokens, names_);
        program = Parse(stream, body.file, names_, diags_, /*included=*/false, &stack_, &memory_);
        if (diags_.ErrorCount() > before) {
            program.reset();
            throw EvalAbort{};
        }
    }
    Expand(program->items, out);
}

}  // namespace nsc::lang
