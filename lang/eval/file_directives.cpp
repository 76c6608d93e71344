// #fopen, #fclose, #read and #write: data files a scene reads and writes while it is parsed,
// under the I/O restrictions of file_access.h and scene_file.h.
#include <memory>
#include <string>

#include "lang/eval/evaluator.h"
#include "lang/io/scene_file.h"

namespace nsc::lang {

namespace {

/// Reads one signed number at the file's cursor, or false.
bool ReadNumber(SceneFile& f, double* out) {
    double sign = 1;
    while (f.Peek().kind == TokenKind::Punct && (f.Peek().punct == '-' || f.Peek().punct == '+')) {
        if (f.Peek().punct == '-') sign = -sign;
        f.Advance();
    }
    if (f.Peek().kind != TokenKind::Number) return false;
    *out = sign * f.Peek().number;
    f.Advance();
    return true;
}

}  // namespace

void Evaluator::RunFopen(const Item& item) {
    Value nameValue = Eval(*item.expr);
    if (nameValue.kind != ValueKind::String)
        Fail(item.expr->loc,
             std::string("#fopen expects a file name string, got ") + KindName(nameValue.kind));
    const std::string& name = nameValue.Str();
    auto file = std::make_shared<SceneFile>();
    if (item.fileMode == 0) {
        // Read as #include reads: searched in the same folders, under the same restrictions.
        FileRead read = Files().Find(name, FolderOf(item.loc.file), MaxFileBytes());
        if (read.status != FileRead::Status::Ok)
            Fail(item.expr->loc, "#fopen: " + FileReadMessage(read, "file", name, Files()));
        CheckMemory(item.loc, "file '" + name + "'", read.text.size());
        const std::string path = read.path;
        int index = sources_.Add(name, path, std::move(read.text), item.loc);
        file->SetReadText(sources_.File(index).text, index, path);
    } else {
        auto mode = item.fileMode == 1 ? SceneFile::Mode::Write : SceneFile::Mode::Append;
        std::string why = SceneFile::OpenForWriting(name, mode, *writes_, file.get());
        if (!why.empty())
            Fail(item.expr->loc, "#fopen: cannot " +
                                     std::string(item.fileMode == 1 ? "write" : "append to") +
                                     " file '" + name + "': " + why);
    }
    Value v;
    v.kind = ValueKind::File;
    v.ref = std::move(file);
    Assign(item.sym, std::move(v), false, item.loc);
}

void Evaluator::RunFclose(const Item& item) {
    // As POV-Ray: closing a file that is not open (or was read to its end) does nothing.
    Value* v = Lookup(item.sym);
    if (!v || v->kind != ValueKind::File) return;
    std::get<std::shared_ptr<SceneFile>>(v->ref)->Close();
    Undefine(item.sym);
}

std::shared_ptr<SceneFile> Evaluator::OpenFile(const Item& item, SceneFile::Mode mode) {
    Value* v = Lookup(item.sym);
    const char* what = item.kind == Item::Kind::Read ? "#read" : "#write";
    if (!v) Fail(item.loc, std::string(what) + ": '" + Name(item.sym) + "' is not an open file");
    if (v->kind != ValueKind::File)
        Fail(item.loc, std::string(what) + ": '" + Name(item.sym) + "' is " + KindName(v->kind) +
                           ", not a file opened by #fopen");
    std::shared_ptr<SceneFile> f = std::get<std::shared_ptr<SceneFile>>(v->ref);
    const bool reading = f->mode() == SceneFile::Mode::Read;
    if (reading != (mode == SceneFile::Mode::Read))
        Fail(item.loc, std::string(what) + ": '" + Name(item.sym) + "' is open for " +
                           (reading ? "reading" : "writing"));
    return f;
}

void Evaluator::RunRead(const Item& item) {
    // Held here: Undefine and Assign below may drop the scene's own reference.
    const std::shared_ptr<SceneFile> file = OpenFile(item, SceneFile::Mode::Read);
    SceneFile& f = *file;
    for (const ExprPtr& target : item.exprs) {
        const Token& t = f.Peek();
        if (t.kind == TokenKind::End) {
            // At the end of the file, POV-Ray closes it and undefines its identifier, so
            // `#while (defined(F)) #read (F, V) ... #end` stops; V keeps its last value.
            f.Close();
            Undefine(item.sym);
            return;
        }
        Value v;
        if (t.kind == TokenKind::String) {
            v = Value::String(std::string(t.text));
            f.Advance();
        } else if (t.kind == TokenKind::Punct && t.punct == '<') {
            f.Advance();
            double c[5];
            int n = 0;
            do {
                if (n == 5 || !ReadNumber(f, &c[n]))
                    Fail(f.Peek().loc, "#read: expected a number in the vector");
                ++n;
                if (f.Peek().kind == TokenKind::Punct && f.Peek().punct == ',') f.Advance();
            } while (!(f.Peek().kind == TokenKind::Punct && f.Peek().punct == '>'));
            f.Advance();
            if (n < 2) Fail(f.Peek().loc, "#read: a vector needs two to five components");
            v = Value::Vector(n, c);
        } else {
            double d;
            if (!ReadNumber(f, &d)) {
                const Token& bad = f.Peek();
                Fail(bad.loc,
                     "#read: expected a float, vector or string, found '" +
                         std::string(bad.kind == TokenKind::End ? "end of file" : bad.text) + "'");
            }
            v = Value::Float(d);
        }
        Assign(target->sym, std::move(v), false, target->loc);
        // POV-Ray then takes one token as the separator, a comma or whatever stands there;
        // when the file ends instead, it is closed at once.
        if (f.Peek().kind == TokenKind::End) {
            f.Close();
            Undefine(item.sym);
            return;
        }
        f.Advance();
    }
}

void Evaluator::RunWrite(const Item& item) {
    const std::shared_ptr<SceneFile> file = OpenFile(item, SceneFile::Mode::Write);
    SceneFile& f = *file;
    std::string text;
    for (const ExprPtr& e : item.exprs) {
        Value v = Eval(*e);
        switch (v.kind) {
            case ValueKind::String:
                text += v.Str();
                break;
            case ValueKind::Float:
                text += FormatWrittenFloat(v.num[0]);
                break;
            case ValueKind::Vector:
                // As POV-Ray writes it, a space after the '>'.
                text += '<';
                for (int i = 0; i < v.n; ++i) {
                    if (i) text += ',';
                    text += FormatWrittenFloat(v.num[i]);
                }
                text += "> ";
                break;
            default:
                Fail(e->loc, std::string("#write: expected a float, vector or string, got ") +
                                 KindName(v.kind));
        }
    }
    std::string why = f.Write(text, MaxFileBytes());
    if (!why.empty()) Fail(item.loc, "#write: cannot write file '" + f.path() + "': " + why);
}

}  // namespace nsc::lang
