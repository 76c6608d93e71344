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

int ReadNoiseGenerator(Evaluator& ev, BlockReader& r, int lowest, const char* where) {
    const double f = r.NextFloat("the noise_generator number");
    if (!(f >= lowest && f < 4))
        ev.Fail(r.Loc(), std::string(where) + ": noise_generator must be " +
                             (lowest == 0 ? "0, 1, 2 or 3" : "1, 2 or 3"));
    return static_cast<int>(f);
}

}  // namespace nsc::lang
