// A small JSON value, reader and writer for the farm's sidecars and job records.
//
// Design note. nsc writes these files itself and reads them back (nsc merge, nsc farm
// --resume), so the reader takes standard JSON (RFC 8259) without extensions; numbers are
// doubles, object members keep their order, and a malformed file is an error that says where.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace nsc::farm {

class Json {
  public:
    enum class Kind { Null, Bool, Number, String, Array, Object };

    Json() = default;
    static Json Bool(bool b);
    static Json Number(double n);
    static Json String(std::string s);
    static Json Array(std::vector<Json> items = {});
    static Json Object();

    Kind kind() const { return kind_; }
    bool AsBool() const { return bool_; }
    double AsNumber() const { return number_; }
    const std::string& AsString() const { return string_; }
    const std::vector<Json>& Items() const { return items_; }
    const std::vector<std::pair<std::string, Json>>& Members() const { return members_; }

    /// The member named `key` of an object, or null.
    const Json* Find(const std::string& key) const;
    /// Adds (or replaces) an object member; returns *this for chaining.
    Json& Set(const std::string& key, Json value);
    void Push(Json value) { items_.push_back(std::move(value)); }

    /// Compact text, members in order (equal values give equal text).
    std::string Dump() const;

  private:
    Kind kind_ = Kind::Null;
    bool bool_ = false;
    double number_ = 0;
    std::string string_;
    std::vector<Json> items_;
    std::vector<std::pair<std::string, Json>> members_;
};

/// Parses `text`; on failure returns empty and sets *error ("line L: ...").
std::optional<Json> ParseJson(const std::string& text, std::string* error);

}  // namespace nsc::farm
