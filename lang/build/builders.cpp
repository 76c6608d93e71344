#include "lang/build/builders.h"

namespace nsc::lang {

// Keywords POV-Ray accepts that nsc ignores; each may be followed by one value.
bool SkipIgnored(Evaluator& ev, BlockReader& r, std::initializer_list<const char*> words) {
    if (r.AtEnd() || !r.Peek().isKeyword) return false;
    const std::string& kw = ev.Name(r.Peek().sym);
    for (const char* w : words) {
        if (kw == w) {
            SourceLoc at = r.Peek().loc;
            r.Next();
            ev.Unsupported(at, kw, "'" + kw + "' is not supported by nsc and is ignored");
            if (r.PeekNumeric()) r.Next();
            return true;
        }
    }
    return false;
}

}  // namespace nsc::lang
