// A small command-line parser: long options with values, flags, positionals.
//
// Design note. Subcommands declare the options they take; anything else is a usage error that
// names the offending word. Values are checked (numbers, ranges) here so commands see only
// valid input.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace nsc::cli {

/// Thrown for a usage error; the message says what was wrong.
struct UsageError {
    std::string message;
};

class Arguments {
  public:
    /// `valued` lists options that take a value ("--width"), `flags` those that do not.
    /// Short aliases map to long names ({"-o", "--output"}). Repeated options accumulate.
    Arguments(const std::vector<std::string>& args, const std::vector<std::string>& valued,
              const std::vector<std::string>& flags,
              const std::map<std::string, std::string>& aliases = {});

    bool Has(const std::string& name) const { return values_.count(name) > 0; }
    std::optional<std::string> Value(const std::string& name) const;
    std::vector<std::string> Values(const std::string& name) const;
    const std::vector<std::string>& Positionals() const { return positionals_; }

    std::optional<int> Int(const std::string& name, int min, int max) const;
    std::optional<double> Double(const std::string& name) const;

  private:
    std::map<std::string, std::vector<std::string>> values_;
    std::vector<std::string> positionals_;
};

}  // namespace nsc::cli
